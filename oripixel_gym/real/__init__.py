"""The real Ori-Pixel behind the ``OriPixel-v0`` and ``OriPixelGoal-v0`` interfaces, and a virtual
Ori-Pixel to dry-run them.

* :mod:`.protocol`: Dynamixel protocol 2.0 packets (CRC-16, byte stuffing, stream decoding).
* :mod:`.xl320`: the XL-320 control table and hardware-error bits.
* :mod:`.calibration`: module/leg -> servo ID, zero offset and direction; IK angle <-> raw position.
* :mod:`.bus`: the servo bus over ``dynamixel-sdk`` (verify, torque, sync write / sync read).
* :mod:`.pose`: object pose sources (UDP JSON stream, Vicon DataStream) with stale detection.
* :mod:`.control_loop`: the 20 Hz deadline-scheduled CPG loop and its tick log.
* :mod:`.env`: ``OriPixelReal-v0`` (and :class:`~.env.HardwareEnv`, what the hardware envs share).
* :mod:`.goal_env`: ``OriPixelRealGoal-v0``, the closed-loop goal env of simulation on the hardware.
* :mod:`.replay`: one goal episode in simulation and on the virtual Ori-Pixel (in this process).
* :mod:`.virtual_robot`: 75 simulated XL-320s on a pseudo-terminal driving the MuJoCo model.
"""
