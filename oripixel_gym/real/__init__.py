"""The real Ori-Pixel behind the ``OriPixel-v0`` and ``OriPixelGoal-v0`` interfaces; imports only
:mod:`oripixel_gym.core`, never MuJoCo (the virtual Ori-Pixel to dry-run it is :mod:`oripixel_gym.virtual`).

* :mod:`.protocol`: Dynamixel protocol 2.0 packets (CRC-16, byte stuffing, stream decoding).
* :mod:`.xl320`: the XL-320 control table and hardware-error bits.
* :mod:`.calibration`: module/leg -> servo ID, zero offset and direction; IK angle <-> raw position.
* :mod:`.bus`: the servo bus over ``dynamixel-sdk`` (verify, torque, sync write / sync read).
* :mod:`.pose`: object pose sources (UDP JSON stream, Vicon DataStream) with stale detection.
* :mod:`.control_loop`: the 20 Hz deadline-scheduled CPG loop and its tick log.
* :mod:`.env`: ``OriPixelReal-v0`` (and :class:`~.env.HardwareEnv`, what the hardware envs share).
* :mod:`.goal_env`: ``OriPixelRealGoal-v0``, the closed-loop goal env of simulation on the hardware.
* :mod:`.errors`: the errors of the real robot, each naming what failed (servo id, module, leg, port, stream).
"""
