<mujoco model="oripixel">
  <compiler angle="radian"/>

  <option timestep="0.0005" tolerance="1e-06" ls_iterations="30"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>

  <default>
    <default class="m0_0_main"/>
    <default class="m0_1_main"/>
    <default class="m0_2_main"/>
    <default class="m0_3_main"/>
    <default class="m0_4_main"/>
    <default class="m1_0_main"/>
    <default class="m1_1_main"/>
    <default class="m1_2_main"/>
    <default class="m1_3_main"/>
    <default class="m1_4_main"/>
    <default class="m2_0_main"/>
    <default class="m2_1_main"/>
    <default class="m2_2_main"/>
    <default class="m2_3_main"/>
    <default class="m2_4_main"/>
    <default class="m3_0_main"/>
    <default class="m3_1_main"/>
    <default class="m3_2_main"/>
    <default class="m3_3_main"/>
    <default class="m3_4_main"/>
    <default class="m4_0_main"/>
    <default class="m4_1_main"/>
    <default class="m4_2_main"/>
    <default class="m4_3_main"/>
    <default class="m4_4_main"/>
  </default>

  <worldbody>
    <geom name="floor" size="1.48 1.48 0.05" pos="0.24 0.24 0" type="plane" conaffinity="2" friction="0.5 0.01 0.01" rgba="0.2 0.22 0.25 1"/>
    <camera name="overview" quat="0.939455 0.342671 0 0" pos="0.24 -0.394834 0.834441"/>
    <light pos="0.24 0.24 1.5" diffuse="0.8 0.8 0.8"/>
    <body name="m0_0_base">
      <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
      <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
      <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
      <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
      <body name="m0_0_lower0" pos="0.0175024 0.010105 0.04">
        <joint name="m0_0_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
        <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
        <body name="m0_0_upper0" pos="0.0183712 0.0106066 0.0212132">
          <joint name="m0_0_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
          <joint name="m0_0_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
          <joint name="m0_0_Mz0" stiffness="0.2" damping="0.1"/>
          <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_0_short0" pos="-0.0183712 -0.0106066 0.0212132">
            <joint name="m0_0_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
            <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          </body>
        </body>
      </body>
      <body name="m0_0_lower1" pos="-0.0175024 0.010105 0.04">
        <joint name="m0_0_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
        <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
        <body name="m0_0_upper1" pos="-0.0183712 0.0106066 0.0212132">
          <joint name="m0_0_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
          <joint name="m0_0_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
          <joint name="m0_0_Mz1" stiffness="0.2" damping="0.1"/>
          <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_0_short1" pos="0.0183712 -0.0106066 0.0212132">
            <joint name="m0_0_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
            <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          </body>
        </body>
      </body>
      <body name="m0_0_lower2" pos="0 -0.02021 0.04">
        <joint name="m0_0_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
        <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
        <body name="m0_0_upper2" pos="0 -0.0212132 0.0212132">
          <joint name="m0_0_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
          <joint name="m0_0_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
          <joint name="m0_0_Mz2" stiffness="0.2" damping="0.1"/>
          <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_0_short2" pos="0 0.0212132 0.0212132">
            <joint name="m0_0_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
            <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          </body>
        </body>
      </body>
    </body>
    <body name="m0_0_plate" pos="0 0 0.0824264">
      <joint name="m0_0_plate_free" type="free"/>
      <geom name="m0_0_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
    </body>
    <frame pos="0 0.12 0">
      <body name="m0_1_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m0_1_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m0_1_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_1_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m0_1_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m0_1_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m0_1_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_1_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m0_1_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m0_1_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m0_1_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_1_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m0_1_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m0_1_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m0_1_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_1_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m0_1_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m0_1_lower2" pos="0 -0.02021 0.04">
          <joint name="m0_1_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_1_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m0_1_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m0_1_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m0_1_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_1_short2" pos="0 0.0212132 0.0212132">
              <joint name="m0_1_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m0_1_plate" pos="0 0 0.0824264">
        <joint name="m0_1_plate_free" type="free"/>
        <geom name="m0_1_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0 0.24 0">
      <body name="m0_2_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m0_2_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m0_2_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_2_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m0_2_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m0_2_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m0_2_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_2_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m0_2_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m0_2_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m0_2_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_2_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m0_2_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m0_2_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m0_2_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_2_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m0_2_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m0_2_lower2" pos="0 -0.02021 0.04">
          <joint name="m0_2_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_2_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m0_2_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m0_2_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m0_2_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_2_short2" pos="0 0.0212132 0.0212132">
              <joint name="m0_2_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m0_2_plate" pos="0 0 0.0824264">
        <joint name="m0_2_plate_free" type="free"/>
        <geom name="m0_2_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0 0.36 0">
      <body name="m0_3_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m0_3_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m0_3_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_3_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m0_3_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m0_3_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m0_3_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_3_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m0_3_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m0_3_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m0_3_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_3_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m0_3_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m0_3_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m0_3_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_3_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m0_3_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m0_3_lower2" pos="0 -0.02021 0.04">
          <joint name="m0_3_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_3_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m0_3_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m0_3_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m0_3_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_3_short2" pos="0 0.0212132 0.0212132">
              <joint name="m0_3_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m0_3_plate" pos="0 0 0.0824264">
        <joint name="m0_3_plate_free" type="free"/>
        <geom name="m0_3_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0 0.48 0">
      <body name="m0_4_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m0_4_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m0_4_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_4_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m0_4_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m0_4_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m0_4_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_4_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m0_4_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m0_4_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m0_4_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_4_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m0_4_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m0_4_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m0_4_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_4_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m0_4_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m0_4_lower2" pos="0 -0.02021 0.04">
          <joint name="m0_4_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m0_4_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m0_4_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m0_4_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m0_4_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m0_4_short2" pos="0 0.0212132 0.0212132">
              <joint name="m0_4_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m0_4_plate" pos="0 0 0.0824264">
        <joint name="m0_4_plate_free" type="free"/>
        <geom name="m0_4_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.12 0 0">
      <body name="m1_0_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m1_0_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m1_0_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_0_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m1_0_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m1_0_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m1_0_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_0_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m1_0_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m1_0_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m1_0_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_0_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m1_0_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m1_0_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m1_0_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_0_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m1_0_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m1_0_lower2" pos="0 -0.02021 0.04">
          <joint name="m1_0_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_0_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m1_0_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m1_0_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m1_0_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_0_short2" pos="0 0.0212132 0.0212132">
              <joint name="m1_0_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m1_0_plate" pos="0 0 0.0824264">
        <joint name="m1_0_plate_free" type="free"/>
        <geom name="m1_0_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.12 0.12 0">
      <body name="m1_1_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m1_1_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m1_1_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_1_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m1_1_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m1_1_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m1_1_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_1_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m1_1_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m1_1_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m1_1_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_1_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m1_1_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m1_1_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m1_1_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_1_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m1_1_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m1_1_lower2" pos="0 -0.02021 0.04">
          <joint name="m1_1_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_1_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m1_1_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m1_1_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m1_1_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_1_short2" pos="0 0.0212132 0.0212132">
              <joint name="m1_1_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m1_1_plate" pos="0 0 0.0824264">
        <joint name="m1_1_plate_free" type="free"/>
        <geom name="m1_1_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.12 0.24 0">
      <body name="m1_2_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m1_2_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m1_2_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_2_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m1_2_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m1_2_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m1_2_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_2_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m1_2_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m1_2_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m1_2_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_2_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m1_2_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m1_2_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m1_2_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_2_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m1_2_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m1_2_lower2" pos="0 -0.02021 0.04">
          <joint name="m1_2_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_2_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m1_2_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m1_2_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m1_2_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_2_short2" pos="0 0.0212132 0.0212132">
              <joint name="m1_2_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m1_2_plate" pos="0 0 0.0824264">
        <joint name="m1_2_plate_free" type="free"/>
        <geom name="m1_2_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.12 0.36 0">
      <body name="m1_3_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m1_3_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m1_3_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_3_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m1_3_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m1_3_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m1_3_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_3_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m1_3_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m1_3_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m1_3_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_3_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m1_3_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m1_3_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m1_3_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_3_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m1_3_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m1_3_lower2" pos="0 -0.02021 0.04">
          <joint name="m1_3_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_3_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m1_3_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m1_3_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m1_3_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_3_short2" pos="0 0.0212132 0.0212132">
              <joint name="m1_3_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m1_3_plate" pos="0 0 0.0824264">
        <joint name="m1_3_plate_free" type="free"/>
        <geom name="m1_3_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.12 0.48 0">
      <body name="m1_4_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m1_4_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m1_4_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_4_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m1_4_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m1_4_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m1_4_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_4_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m1_4_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m1_4_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m1_4_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_4_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m1_4_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m1_4_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m1_4_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_4_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m1_4_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m1_4_lower2" pos="0 -0.02021 0.04">
          <joint name="m1_4_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m1_4_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m1_4_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m1_4_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m1_4_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m1_4_short2" pos="0 0.0212132 0.0212132">
              <joint name="m1_4_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m1_4_plate" pos="0 0 0.0824264">
        <joint name="m1_4_plate_free" type="free"/>
        <geom name="m1_4_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.24 0 0">
      <body name="m2_0_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m2_0_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m2_0_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_0_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m2_0_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m2_0_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m2_0_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_0_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m2_0_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m2_0_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m2_0_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_0_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m2_0_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m2_0_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m2_0_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_0_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m2_0_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m2_0_lower2" pos="0 -0.02021 0.04">
          <joint name="m2_0_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_0_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m2_0_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m2_0_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m2_0_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_0_short2" pos="0 0.0212132 0.0212132">
              <joint name="m2_0_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m2_0_plate" pos="0 0 0.0824264">
        <joint name="m2_0_plate_free" type="free"/>
        <geom name="m2_0_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.24 0.12 0">
      <body name="m2_1_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m2_1_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m2_1_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_1_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m2_1_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m2_1_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m2_1_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_1_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m2_1_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m2_1_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m2_1_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_1_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m2_1_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m2_1_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m2_1_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_1_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m2_1_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m2_1_lower2" pos="0 -0.02021 0.04">
          <joint name="m2_1_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_1_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m2_1_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m2_1_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m2_1_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_1_short2" pos="0 0.0212132 0.0212132">
              <joint name="m2_1_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m2_1_plate" pos="0 0 0.0824264">
        <joint name="m2_1_plate_free" type="free"/>
        <geom name="m2_1_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.24 0.24 0">
      <body name="m2_2_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m2_2_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m2_2_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_2_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m2_2_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m2_2_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m2_2_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_2_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m2_2_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m2_2_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m2_2_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_2_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m2_2_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m2_2_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m2_2_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_2_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m2_2_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m2_2_lower2" pos="0 -0.02021 0.04">
          <joint name="m2_2_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_2_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m2_2_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m2_2_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m2_2_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_2_short2" pos="0 0.0212132 0.0212132">
              <joint name="m2_2_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m2_2_plate" pos="0 0 0.0824264">
        <joint name="m2_2_plate_free" type="free"/>
        <geom name="m2_2_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.24 0.36 0">
      <body name="m2_3_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m2_3_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m2_3_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_3_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m2_3_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m2_3_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m2_3_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_3_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m2_3_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m2_3_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m2_3_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_3_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m2_3_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m2_3_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m2_3_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_3_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m2_3_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m2_3_lower2" pos="0 -0.02021 0.04">
          <joint name="m2_3_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_3_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m2_3_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m2_3_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m2_3_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_3_short2" pos="0 0.0212132 0.0212132">
              <joint name="m2_3_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m2_3_plate" pos="0 0 0.0824264">
        <joint name="m2_3_plate_free" type="free"/>
        <geom name="m2_3_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.24 0.48 0">
      <body name="m2_4_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m2_4_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m2_4_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_4_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m2_4_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m2_4_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m2_4_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_4_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m2_4_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m2_4_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m2_4_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_4_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m2_4_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m2_4_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m2_4_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_4_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m2_4_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m2_4_lower2" pos="0 -0.02021 0.04">
          <joint name="m2_4_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m2_4_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m2_4_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m2_4_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m2_4_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m2_4_short2" pos="0 0.0212132 0.0212132">
              <joint name="m2_4_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m2_4_plate" pos="0 0 0.0824264">
        <joint name="m2_4_plate_free" type="free"/>
        <geom name="m2_4_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.36 0 0">
      <body name="m3_0_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m3_0_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m3_0_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_0_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m3_0_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m3_0_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m3_0_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_0_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m3_0_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m3_0_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m3_0_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_0_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m3_0_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m3_0_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m3_0_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_0_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m3_0_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m3_0_lower2" pos="0 -0.02021 0.04">
          <joint name="m3_0_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_0_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m3_0_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m3_0_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m3_0_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_0_short2" pos="0 0.0212132 0.0212132">
              <joint name="m3_0_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m3_0_plate" pos="0 0 0.0824264">
        <joint name="m3_0_plate_free" type="free"/>
        <geom name="m3_0_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.36 0.12 0">
      <body name="m3_1_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m3_1_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m3_1_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_1_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m3_1_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m3_1_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m3_1_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_1_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m3_1_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m3_1_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m3_1_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_1_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m3_1_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m3_1_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m3_1_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_1_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m3_1_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m3_1_lower2" pos="0 -0.02021 0.04">
          <joint name="m3_1_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_1_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m3_1_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m3_1_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m3_1_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_1_short2" pos="0 0.0212132 0.0212132">
              <joint name="m3_1_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m3_1_plate" pos="0 0 0.0824264">
        <joint name="m3_1_plate_free" type="free"/>
        <geom name="m3_1_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.36 0.24 0">
      <body name="m3_2_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m3_2_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m3_2_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_2_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m3_2_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m3_2_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m3_2_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_2_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m3_2_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m3_2_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m3_2_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_2_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m3_2_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m3_2_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m3_2_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_2_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m3_2_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m3_2_lower2" pos="0 -0.02021 0.04">
          <joint name="m3_2_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_2_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m3_2_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m3_2_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m3_2_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_2_short2" pos="0 0.0212132 0.0212132">
              <joint name="m3_2_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m3_2_plate" pos="0 0 0.0824264">
        <joint name="m3_2_plate_free" type="free"/>
        <geom name="m3_2_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.36 0.36 0">
      <body name="m3_3_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m3_3_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m3_3_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_3_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m3_3_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m3_3_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m3_3_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_3_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m3_3_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m3_3_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m3_3_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_3_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m3_3_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m3_3_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m3_3_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_3_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m3_3_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m3_3_lower2" pos="0 -0.02021 0.04">
          <joint name="m3_3_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_3_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m3_3_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m3_3_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m3_3_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_3_short2" pos="0 0.0212132 0.0212132">
              <joint name="m3_3_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m3_3_plate" pos="0 0 0.0824264">
        <joint name="m3_3_plate_free" type="free"/>
        <geom name="m3_3_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.36 0.48 0">
      <body name="m3_4_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m3_4_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m3_4_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_4_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m3_4_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m3_4_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m3_4_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_4_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m3_4_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m3_4_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m3_4_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_4_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m3_4_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m3_4_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m3_4_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_4_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m3_4_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m3_4_lower2" pos="0 -0.02021 0.04">
          <joint name="m3_4_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m3_4_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m3_4_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m3_4_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m3_4_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m3_4_short2" pos="0 0.0212132 0.0212132">
              <joint name="m3_4_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m3_4_plate" pos="0 0 0.0824264">
        <joint name="m3_4_plate_free" type="free"/>
        <geom name="m3_4_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.48 0 0">
      <body name="m4_0_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m4_0_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m4_0_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_0_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m4_0_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m4_0_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m4_0_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_0_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m4_0_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m4_0_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m4_0_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_0_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m4_0_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m4_0_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m4_0_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_0_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m4_0_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m4_0_lower2" pos="0 -0.02021 0.04">
          <joint name="m4_0_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_0_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m4_0_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m4_0_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m4_0_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_0_short2" pos="0 0.0212132 0.0212132">
              <joint name="m4_0_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m4_0_plate" pos="0 0 0.0824264">
        <joint name="m4_0_plate_free" type="free"/>
        <geom name="m4_0_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.48 0.12 0">
      <body name="m4_1_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m4_1_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m4_1_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_1_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m4_1_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m4_1_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m4_1_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_1_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m4_1_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m4_1_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m4_1_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_1_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m4_1_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m4_1_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m4_1_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_1_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m4_1_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m4_1_lower2" pos="0 -0.02021 0.04">
          <joint name="m4_1_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_1_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m4_1_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m4_1_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m4_1_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_1_short2" pos="0 0.0212132 0.0212132">
              <joint name="m4_1_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m4_1_plate" pos="0 0 0.0824264">
        <joint name="m4_1_plate_free" type="free"/>
        <geom name="m4_1_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.48 0.24 0">
      <body name="m4_2_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m4_2_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m4_2_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_2_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m4_2_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m4_2_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m4_2_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_2_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m4_2_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m4_2_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m4_2_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_2_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m4_2_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m4_2_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m4_2_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_2_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m4_2_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m4_2_lower2" pos="0 -0.02021 0.04">
          <joint name="m4_2_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_2_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m4_2_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m4_2_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m4_2_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_2_short2" pos="0 0.0212132 0.0212132">
              <joint name="m4_2_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m4_2_plate" pos="0 0 0.0824264">
        <joint name="m4_2_plate_free" type="free"/>
        <geom name="m4_2_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.48 0.36 0">
      <body name="m4_3_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m4_3_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m4_3_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_3_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m4_3_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m4_3_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m4_3_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_3_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m4_3_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m4_3_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m4_3_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_3_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m4_3_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m4_3_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m4_3_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_3_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m4_3_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m4_3_lower2" pos="0 -0.02021 0.04">
          <joint name="m4_3_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_3_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m4_3_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m4_3_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m4_3_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_3_short2" pos="0 0.0212132 0.0212132">
              <joint name="m4_3_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m4_3_plate" pos="0 0 0.0824264">
        <joint name="m4_3_plate_free" type="free"/>
        <geom name="m4_3_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <frame pos="0.48 0.48 0">
      <body name="m4_4_base">
        <geom size="0.03 0.03 0.0015" pos="0 0 0.0015" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0.1"/>
        <geom size="0.005 0.005 0.02" pos="0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="-0.0175024 0.010105 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <geom size="0.005 0.005 0.02" pos="0 -0.02021 0.02" type="box" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1" mass="0"/>
        <body name="m4_4_lower0" pos="0.0175024 0.010105 0.04">
          <joint name="m4_4_B0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_4_upper0" pos="0.0183712 0.0106066 0.0212132">
            <joint name="m4_4_Mx0" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 0.866025 0" limited="true"/>
            <joint name="m4_4_My0" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0.866025 0.5 0" limited="true"/>
            <joint name="m4_4_Mz0" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="-0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_4_short0" pos="-0.0183712 -0.0106066 0.0212132">
              <joint name="m4_4_R0" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 -0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="-0.00875119 -0.0050525 0" quat="0.707107 -0.353553 0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m4_4_lower1" pos="-0.0175024 0.010105 0.04">
          <joint name="m4_4_B1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
          <geom size="0.0015 0.015" pos="-0.00918559 0.0053033 0.0106066" quat="0.382683 0.46194 0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_4_upper1" pos="-0.0183712 0.0106066 0.0212132">
            <joint name="m4_4_Mx1" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="-0.5 -0.866025 0" limited="true"/>
            <joint name="m4_4_My1" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="-0.866025 0.5 0" limited="true"/>
            <joint name="m4_4_Mz1" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0.00918559 -0.0053033 0.0106066" quat="0.382683 -0.46194 -0.800103 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_4_short1" pos="0.0183712 -0.0106066 0.0212132">
              <joint name="m4_4_R1" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="0.5 0.866025 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0.00875119 -0.0050525 0" quat="0.707107 -0.353553 -0.612372 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
        <body name="m4_4_lower2" pos="0 -0.02021 0.04">
          <joint name="m4_4_B2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
          <geom size="0.0015 0.015" pos="0 -0.0106066 0.0106066" quat="0.382683 -0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
          <body name="m4_4_upper2" pos="0 -0.0212132 0.0212132">
            <joint name="m4_4_Mx2" stiffness="0.2" range="0.0174533 3.12414" ref="1.5708" springref="1.5708" damping="0.1" axis="1 0 0" limited="true"/>
            <joint name="m4_4_My2" stiffness="0.2" range="-0.785398 0.785398" damping="0.1" axis="0 -1 0" limited="true"/>
            <joint name="m4_4_Mz2" stiffness="0.2" damping="0.1"/>
            <geom size="0.0015 0.015" pos="0 0.0106066 0.0106066" quat="0.382683 0.92388 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            <body name="m4_4_short2" pos="0 0.0212132 0.0212132">
              <joint name="m4_4_R2" stiffness="0.2" range="0.0174533 1.55334" ref="0.785398" springref="0.785398" damping="0.1" axis="-1 0 0" limited="true"/>
              <geom size="0.0015 0.010105" pos="0 0.010105 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" mass="0.005"/>
            </body>
          </body>
        </body>
      </body>
      <body name="m4_4_plate" pos="0 0 0.0824264">
        <joint name="m4_4_plate_free" type="free"/>
        <geom name="m4_4_plate" size="0.05 0.05 0.002" pos="0 0 0.002" type="box" conaffinity="2" friction="0.5 0.01 0.01" solref="0.01" solimp="0.95 0.99 0.0001" rgba="0.95 0.75 0.3 1" mass="0.1"/>
      </body>
    </frame>
    <body name="object" pos="0 0 0.111426">
      <joint name="object_free" type="free"/>
      <geom name="object" size="0.15 0.15 0.005" type="box" contype="2" friction="0.5 0.01 0.01" rgba="0.3 0.6 0.9 0.9" mass="0.254"/>
      <site name="object_centre"/>
    </body>
  </worldbody>

  <equality>
    <weld name="m0_0_weld0" body1="m0_0_short0" body2="m0_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_0_weld1" body1="m0_0_short1" body2="m0_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_0_weld2" body1="m0_0_short2" body2="m0_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_1_weld0" body1="m0_1_short0" body2="m0_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_1_weld1" body1="m0_1_short1" body2="m0_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_1_weld2" body1="m0_1_short2" body2="m0_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_2_weld0" body1="m0_2_short0" body2="m0_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_2_weld1" body1="m0_2_short1" body2="m0_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_2_weld2" body1="m0_2_short2" body2="m0_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_3_weld0" body1="m0_3_short0" body2="m0_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_3_weld1" body1="m0_3_short1" body2="m0_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_3_weld2" body1="m0_3_short2" body2="m0_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_4_weld0" body1="m0_4_short0" body2="m0_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_4_weld1" body1="m0_4_short1" body2="m0_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m0_4_weld2" body1="m0_4_short2" body2="m0_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_0_weld0" body1="m1_0_short0" body2="m1_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_0_weld1" body1="m1_0_short1" body2="m1_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_0_weld2" body1="m1_0_short2" body2="m1_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_1_weld0" body1="m1_1_short0" body2="m1_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_1_weld1" body1="m1_1_short1" body2="m1_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_1_weld2" body1="m1_1_short2" body2="m1_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_2_weld0" body1="m1_2_short0" body2="m1_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_2_weld1" body1="m1_2_short1" body2="m1_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_2_weld2" body1="m1_2_short2" body2="m1_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_3_weld0" body1="m1_3_short0" body2="m1_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_3_weld1" body1="m1_3_short1" body2="m1_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_3_weld2" body1="m1_3_short2" body2="m1_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_4_weld0" body1="m1_4_short0" body2="m1_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_4_weld1" body1="m1_4_short1" body2="m1_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m1_4_weld2" body1="m1_4_short2" body2="m1_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_0_weld0" body1="m2_0_short0" body2="m2_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_0_weld1" body1="m2_0_short1" body2="m2_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_0_weld2" body1="m2_0_short2" body2="m2_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_1_weld0" body1="m2_1_short0" body2="m2_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_1_weld1" body1="m2_1_short1" body2="m2_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_1_weld2" body1="m2_1_short2" body2="m2_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_2_weld0" body1="m2_2_short0" body2="m2_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_2_weld1" body1="m2_2_short1" body2="m2_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_2_weld2" body1="m2_2_short2" body2="m2_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_3_weld0" body1="m2_3_short0" body2="m2_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_3_weld1" body1="m2_3_short1" body2="m2_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_3_weld2" body1="m2_3_short2" body2="m2_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_4_weld0" body1="m2_4_short0" body2="m2_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_4_weld1" body1="m2_4_short1" body2="m2_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m2_4_weld2" body1="m2_4_short2" body2="m2_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_0_weld0" body1="m3_0_short0" body2="m3_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_0_weld1" body1="m3_0_short1" body2="m3_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_0_weld2" body1="m3_0_short2" body2="m3_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_1_weld0" body1="m3_1_short0" body2="m3_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_1_weld1" body1="m3_1_short1" body2="m3_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_1_weld2" body1="m3_1_short2" body2="m3_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_2_weld0" body1="m3_2_short0" body2="m3_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_2_weld1" body1="m3_2_short1" body2="m3_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_2_weld2" body1="m3_2_short2" body2="m3_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_3_weld0" body1="m3_3_short0" body2="m3_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_3_weld1" body1="m3_3_short1" body2="m3_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_3_weld2" body1="m3_3_short2" body2="m3_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_4_weld0" body1="m3_4_short0" body2="m3_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_4_weld1" body1="m3_4_short1" body2="m3_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m3_4_weld2" body1="m3_4_short2" body2="m3_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_0_weld0" body1="m4_0_short0" body2="m4_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_0_weld1" body1="m4_0_short1" body2="m4_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_0_weld2" body1="m4_0_short2" body2="m4_0_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_1_weld0" body1="m4_1_short0" body2="m4_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_1_weld1" body1="m4_1_short1" body2="m4_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_1_weld2" body1="m4_1_short2" body2="m4_1_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_2_weld0" body1="m4_2_short0" body2="m4_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_2_weld1" body1="m4_2_short1" body2="m4_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_2_weld2" body1="m4_2_short2" body2="m4_2_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_3_weld0" body1="m4_3_short0" body2="m4_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_3_weld1" body1="m4_3_short1" body2="m4_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_3_weld2" body1="m4_3_short2" body2="m4_3_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_4_weld0" body1="m4_4_short0" body2="m4_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_4_weld1" body1="m4_4_short1" body2="m4_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
    <weld name="m4_4_weld2" body1="m4_4_short2" body2="m4_4_plate" solref="1e-08 3" solimp="1 1 0.0001 0.95 6"/>
  </equality>

  <actuator>
    <general name="m0_0_servo0" joint="m0_0_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_0_servo1" joint="m0_0_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_0_servo2" joint="m0_0_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_1_servo0" joint="m0_1_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_1_servo1" joint="m0_1_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_1_servo2" joint="m0_1_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_2_servo0" joint="m0_2_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_2_servo1" joint="m0_2_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_2_servo2" joint="m0_2_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_3_servo0" joint="m0_3_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_3_servo1" joint="m0_3_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_3_servo2" joint="m0_3_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_4_servo0" joint="m0_4_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_4_servo1" joint="m0_4_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m0_4_servo2" joint="m0_4_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_0_servo0" joint="m1_0_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_0_servo1" joint="m1_0_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_0_servo2" joint="m1_0_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_1_servo0" joint="m1_1_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_1_servo1" joint="m1_1_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_1_servo2" joint="m1_1_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_2_servo0" joint="m1_2_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_2_servo1" joint="m1_2_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_2_servo2" joint="m1_2_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_3_servo0" joint="m1_3_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_3_servo1" joint="m1_3_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_3_servo2" joint="m1_3_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_4_servo0" joint="m1_4_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_4_servo1" joint="m1_4_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m1_4_servo2" joint="m1_4_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_0_servo0" joint="m2_0_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_0_servo1" joint="m2_0_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_0_servo2" joint="m2_0_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_1_servo0" joint="m2_1_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_1_servo1" joint="m2_1_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_1_servo2" joint="m2_1_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_2_servo0" joint="m2_2_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_2_servo1" joint="m2_2_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_2_servo2" joint="m2_2_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_3_servo0" joint="m2_3_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_3_servo1" joint="m2_3_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_3_servo2" joint="m2_3_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_4_servo0" joint="m2_4_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_4_servo1" joint="m2_4_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m2_4_servo2" joint="m2_4_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_0_servo0" joint="m3_0_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_0_servo1" joint="m3_0_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_0_servo2" joint="m3_0_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_1_servo0" joint="m3_1_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_1_servo1" joint="m3_1_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_1_servo2" joint="m3_1_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_2_servo0" joint="m3_2_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_2_servo1" joint="m3_2_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_2_servo2" joint="m3_2_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_3_servo0" joint="m3_3_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_3_servo1" joint="m3_3_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_3_servo2" joint="m3_3_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_4_servo0" joint="m3_4_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_4_servo1" joint="m3_4_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m3_4_servo2" joint="m3_4_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_0_servo0" joint="m4_0_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_0_servo1" joint="m4_0_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_0_servo2" joint="m4_0_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_1_servo0" joint="m4_1_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_1_servo1" joint="m4_1_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_1_servo2" joint="m4_1_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_2_servo0" joint="m4_2_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_2_servo1" joint="m4_2_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_2_servo2" joint="m4_2_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_3_servo0" joint="m4_3_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_3_servo1" joint="m4_3_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_3_servo2" joint="m4_3_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_4_servo0" joint="m4_4_B0" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_4_servo1" joint="m4_4_B1" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
    <general name="m4_4_servo2" joint="m4_4_B2" ctrlrange="0.1 1.57" ctrllimited="true" input="pos" biastype="affine" biasprm="0 -1"/>
  </actuator>

  <sensor>
    <framepos objtype="site" objname="object_centre"/>
    <framequat objtype="site" objname="object_centre"/>
  </sensor>
</mujoco>
