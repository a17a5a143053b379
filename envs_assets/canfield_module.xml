<mujoco model="MuJoCo Model">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base">
      <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
      <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
      <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
      <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
      <body name="lower0" pos="0.0175024 0.010105 0.04">
        <joint name="B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
        <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
        <body name="upper0" pos="0.0183712 0.0106066 0.0212132">
          <joint name="Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
          <joint name="My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
          <joint name="Mz0" stiffness="0.2" damping="0.1"/>
          <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="short0" pos="-0.0183712 -0.0106066 0.0212132">
            <joint name="R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
            <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          </body>
        </body>
      </body>
      <body name="lower1" pos="-0.0175024 0.010105 0.04">
        <joint name="B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
        <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
        <body name="upper1" pos="-0.0183712 0.0106066 0.0212132">
          <joint name="Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
          <joint name="My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
          <joint name="Mz1" stiffness="0.2" damping="0.1"/>
          <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="short1" pos="0.0183712 -0.0106066 0.0212132">
            <joint name="R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
            <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          </body>
        </body>
      </body>
      <body name="lower2" pos="0 -0.02021 0.04">
        <joint name="B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
        <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
        <body name="upper2" pos="0 -0.0212132 0.0212132">
          <joint name="Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
          <joint name="My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
          <joint name="Mz2" stiffness="0.2" damping="0.1"/>
          <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="short2" pos="0 0.0212132 0.0212132">
            <joint name="R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
            <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          </body>
        </body>
      </body>
    </body>
    <body name="plate" pos="0 0 0.0824264">
      <joint name="plate_free" type="free"/>
      <geom name="plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
    </body>
  </worldbody>

  <equality>
    <weld name="weld0" body1="short0" body2="plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="weld1" body1="short1" body2="plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="weld2" body1="short2" body2="plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
  </equality>

  <actuator>
    <general name="servo0" joint="B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="servo1" joint="B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="servo2" joint="B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
  </actuator>
</mujoco>
