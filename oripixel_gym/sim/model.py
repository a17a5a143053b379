"""The MuJoCo model of the Ori-Pixel surface, built with ``mujoco.MjSpec``.

One Canfield module is built once (:func:`canfield_module_spec`) and attached ``rows x cols``
times. Each module is the full closed-chain linkage: a fixed base with three leg seats; per leg an
active hinge B (servo), a lower link, a ball joint M (three hinges), an upper link, a hinge R and
a short link welded to the free-floating top plate. Only top plates, the object and the floor
collide.

Each B hinge is driven by a position servo (the ``actuation`` settings,
:class:`~oripixel_gym.core.config.ActuationPreset`): gain ``servo_kp``, and only when set MuJoCo's
native actuator ``forcerange`` (``servo_force_limit``), ``damping`` (``servo_damping``, the motor's
back-EMF), ``armature`` (``servo_armature``, the rotor through the gears) and ``delay`` with a
command history of ``MAX_SERVO_DELAY`` (``servo_delay``, linear interpolation), per servo when spread
(``servo_kp_spread``, ``servo_delay_spread`` from ``servo_spread_seed``). The ideal preset is the plain
position actuator.

The linkage is laid out in its assembled rest pose (every leg angle 45 deg, plate level), with
each hinge's ``ref`` set so that joint values read as geometric angles: the B and R hinges give the
leg angle theta of :mod:`oripixel_gym.core.kinematics`, the M fold hinge the angle between the links.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from ..core import constants as C
from ..core.config import MAX_SERVO_DELAY, SurfaceConfig
from ..core.geometry import B_JOINT_HEIGHT, REST_HEIGHT, module_grid
from ..core.objects import OBJECTS, SurfaceObject
from ..core.objects.base import NO_COLLISION, PLATE_BITS

_HINGE = mujoco.mjtJoint.mjJNT_HINGE
_BOX = mujoco.mjtGeom.mjGEOM_BOX
_CAPSULE = mujoco.mjtGeom.mjGEOM_CAPSULE
_TRUE = mujoco.mjtLimited.mjLIMITED_TRUE

INTEGRATORS = {"euler": mujoco.mjtIntegrator.mjINT_EULER, "discrete": mujoco.mjtIntegrator.mjINT_DISCRETE}
# Weld data: anchor at body2's origin, relative pose taken from the assembled rest pose (zero
# quaternion), torque scale 1.
WELD_AT_REST_POSE = np.array([0.0] * 10 + [1.0, 0.0])


@dataclass(frozen=True)
class LegGeometry:
    """Rest-pose positions [m] of one leg's joints, relative to the module centre on the floor."""

    azimuth: float  # world azimuth of the leg seat, rad
    b: np.ndarray = field(repr=False)
    m: np.ndarray = field(repr=False)
    r: np.ndarray = field(repr=False)

    @property
    def radial(self) -> np.ndarray:
        return np.array([math.cos(self.azimuth), math.sin(self.azimuth), 0.0])

    @property
    def lift_axis(self) -> np.ndarray:
        """Hinge axis whose positive rotation raises a link pointing outwards (radial x z)."""
        return np.cross(self.radial, [0.0, 0.0, 1.0])


def leg_geometry(k: int) -> LegGeometry:
    """Leg ``k`` of Eq. 1 (kinematic azimuth 120k deg) in the assembled rest pose."""
    azimuth = C.IK_LEG_AZIMUTHS[k] + C.IK_FRAME_YAW
    radial = np.array([math.cos(azimuth), math.sin(azimuth), 0.0])
    up = np.array([0.0, 0.0, 1.0])
    theta = C.SETTLE_LEG_ANGLE
    b = C.JOINT_RADIUS * radial + B_JOINT_HEIGHT * up
    m = b + C.LINK_LENGTH * (math.cos(theta) * radial + math.sin(theta) * up)
    r = b + REST_HEIGHT * up
    return LegGeometry(azimuth, b, m, r)


def _hinge(body, name: str, axis: np.ndarray, ref: float, rng, config: SurfaceConfig):
    joint = body.add_joint(type=_HINGE, name=name, axis=axis, ref=ref)
    joint.springref = ref
    joint.stiffness = [config.joint_stiffness, 0.0, 0.0]  # linear term of MuJoCo 4 polynomial spring
    joint.damping = [config.joint_damping, 0.0, 0.0]
    if rng is not None:
        joint.limited = _TRUE
        joint.range = rng
    return joint


def _link(body, start: np.ndarray, end: np.ndarray):
    body.add_geom(type=_CAPSULE, fromto=np.concatenate([start, end]), size=[C.LINK_RADIUS, 0, 0],
                  mass=C.LINK_MASS, rgba=[0.8, 0.8, 0.8, 1.0], **NO_COLLISION)


def _servo_physics(servo, config: SurfaceConfig) -> None:
    """The servo's torque limit, back-EMF damping, reflected inertia and command history (each only if set,
    so the ideal servo is the plain position actuator)."""
    if config.servo_force_limit > 0.0:
        servo.forcelimited = _TRUE
        servo.forcerange = [-config.servo_force_limit, config.servo_force_limit]
    if config.servo_damping > 0.0:
        servo.damping = [config.servo_damping, 0.0, 0.0]  # linear term, added to the B joint's damping
    if config.servo_armature > 0.0:
        servo.armature = config.servo_armature  # added to the B joint's inertia (gear 1)
    if config.has_servo_delay:
        servo.delay = config.servo_delay
        servo.nsample = history_samples(config.timestep)
        servo.interp = 1  # linear between the samples of the history


def history_samples(timestep: float) -> int:
    """Samples of command history that hold :data:`~oripixel_gym.core.config.MAX_SERVO_DELAY` at ``timestep`` [s]
    (so a latency drawn per episode fits the compiled model)."""
    return int(math.ceil(MAX_SERVO_DELAY / timestep)) + 2


def hold_command_history(model: mujoco.MjModel, data: mujoco.MjData, target: float) -> None:
    """Fill the command history of every servo that has one with ``target`` [rad], as if it had been
    commanded for ever (after ``mj_resetData`` the history holds 0 rad). Nothing for servos without latency."""
    for servo in np.flatnonzero(model.actuator_history[:, 0] > 0):
        values = np.full((int(model.actuator_history[servo, 0]), 1), float(target))
        mujoco.mj_initCtrlHistory(model, data, int(servo), None, values)


def servo_gains_and_delays(n_servos: int, kp: float, kp_spread: float, delay: float, delay_spread: float,
                           seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Each servo's gain [N m/rad] and latency [s], (n_servos,) each: ``kp (1 + kp_spread (2 u - 1))`` and
    ``delay + delay_spread u'`` with u, u' uniform in [0, 1) per servo, drawn from ``seed`` (latencies first)."""
    u = np.random.default_rng(seed).random((2, n_servos))
    return kp * (1.0 + kp_spread * (2.0 * u[1] - 1.0)), delay + delay_spread * u[0]


def _spread_servos(spec: mujoco.MjSpec, config: SurfaceConfig) -> None:
    """Per-servo gains and latencies of ``servo_kp_spread`` / ``servo_delay_spread`` (from ``servo_spread_seed``)."""
    if config.servo_kp_spread == 0.0 and config.servo_delay_spread == 0.0:
        return
    servos = list(spec.actuators)
    gains, delays = servo_gains_and_delays(len(servos), config.servo_kp, config.servo_kp_spread, config.servo_delay,
                                           config.servo_delay_spread, config.servo_spread_seed)
    for servo, kp, delay in zip(servos, gains, delays):
        servo.set_to_position(kp=float(kp))
        if config.has_servo_delay:
            servo.delay = float(delay)


def add_top_plate_geom(plate, config: SurfaceConfig) -> None:
    """The top plate's box on body ``plate`` (origin at the top joint centre O_R): the geom the object touches."""
    plate.add_geom(name="plate", type=_BOX, size=np.array(C.TOP_PLATE_SIZE) / 2,
                   pos=[0, 0, C.TOP_PLATE_SIZE[2] / 2], mass=C.TOP_PLATE_MASS, rgba=[0.95, 0.75, 0.3, 1.0],
                   friction=[config.friction, C.TORSIONAL_FRICTION, C.ROLLING_FRICTION],
                   condim=3, solref=C.CONTACT_SOLREF, solimp=C.CONTACT_SOLIMP, **PLATE_BITS)


def canfield_module_spec(config: SurfaceConfig) -> mujoco.MjSpec:
    """One Canfield module as a spec, centred at the origin, ready to be attached."""
    spec = mujoco.MjSpec()
    spec.compiler.degree = False
    world = spec.worldbody
    base = world.add_body(name="base")
    base.add_geom(type=_BOX, size=np.array(C.BASE_SIZE) / 2, pos=[0, 0, C.BASE_SIZE[2] / 2],
                  mass=C.BASE_MASS, rgba=[0.3, 0.3, 0.35, 1.0], **NO_COLLISION)
    plate_pos = np.array([0.0, 0.0, B_JOINT_HEIGHT + REST_HEIGHT])
    short_links = []
    for k in range(3):
        g = leg_geometry(k)
        seat_centre = g.b - np.array([0.0, 0.0, C.SEAT_SIZE[2] / 2])
        base.add_geom(type=_BOX, size=np.array(C.SEAT_SIZE) / 2, pos=seat_centre,
                      rgba=[0.3, 0.3, 0.35, 1.0], mass=0.0, **NO_COLLISION)
        axis = g.lift_axis
        lower = base.add_body(name=f"lower{k}", pos=g.b)
        _hinge(lower, f"B{k}", axis, C.SETTLE_LEG_ANGLE, (C.LEG_ANGLE_MIN, C.LEG_ANGLE_MAX), config)
        _link(lower, np.zeros(3), g.m - g.b)
        upper = lower.add_body(name=f"upper{k}", pos=g.m - g.b)
        _hinge(upper, f"Mx{k}", -axis, 2.0 * C.SETTLE_LEG_ANGLE, C.ELBOW_ANGLE_RANGE, config)
        _hinge(upper, f"My{k}", g.radial, 0.0, C.BALL_SIDE_RANGE, config)
        _hinge(upper, f"Mz{k}", np.array([0.0, 0.0, 1.0]), 0.0, None, config)
        _link(upper, np.zeros(3), g.r - g.m)
        short = upper.add_body(name=f"short{k}", pos=g.r - g.m)
        _hinge(short, f"R{k}", axis, C.SETTLE_LEG_ANGLE, (C.LEG_ANGLE_MIN, C.LEG_ANGLE_MAX), config)
        _link(short, np.zeros(3), plate_pos - g.r)
        short_links.append((short, g))
        servo = spec.add_actuator(name=f"servo{k}", target=f"B{k}", trntype=mujoco.mjtTrn.mjTRN_JOINT)
        servo.set_to_position(kp=config.servo_kp)
        servo.ctrllimited = _TRUE
        servo.ctrlrange = C.SERVO_CTRL_RANGE
        _servo_physics(servo, config)
    if config.plate_on_leg:
        leg0, g0 = short_links[0]
        plate = leg0.add_body(name="plate", pos=plate_pos - g0.r)
    else:
        plate = world.add_body(name="plate", pos=plate_pos)
        plate.add_freejoint(name="plate_free")
    add_top_plate_geom(plate, config)
    for k in range(1 if config.plate_on_leg else 0, 3):
        spec.add_equality(type=mujoco.mjtEq.mjEQ_WELD, name=f"weld{k}", name1=f"short{k}", name2="plate",
                          objtype=mujoco.mjtObj.mjOBJ_BODY, solref=C.WELD_SOLREF, solimp=C.WELD_SOLIMP,
                          data=WELD_AT_REST_POSE)
    return spec


def surface_spec(config: SurfaceConfig, obj: SurfaceObject | None) -> mujoco.MjSpec:
    """The whole surface with ``config.rows x config.cols`` modules and the object (if any; it adds itself,
    :meth:`~oripixel_gym.core.objects.base.SurfaceObject.build`). Under ``physics="reduced"`` each module is
    :func:`~oripixel_gym.sim.reduced.reduced_module_spec` (a free top plate welded to a mocap target, no
    linkage) and ``MjData.userdata`` holds the servo response's state."""
    spec = mujoco.MjSpec()
    spec.modelname = "oripixel"
    opt = spec.option
    opt.timestep = config.timestep
    opt.integrator = INTEGRATORS[config.preset.integrator]
    opt.solver = mujoco.mjtSolver.mjSOL_NEWTON
    opt.tolerance = C.SOLVER_TOLERANCE
    opt.ls_iterations = C.LS_ITERATIONS
    opt.gravity = [0.0, 0.0, C.GRAVITY]
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 720
    world = spec.worldbody
    extent = np.array([(config.cols - 1) * config.pitch, (config.rows - 1) * config.pitch])
    world.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[extent[0] + 1.0, extent[1] + 1.0, 0.05],
                   pos=[extent[0] / 2, extent[1] / 2, 0.0], rgba=[0.2, 0.22, 0.25, 1.0],
                   friction=[config.friction, C.TORSIONAL_FRICTION, C.ROLLING_FRICTION], contype=1, conaffinity=2)
    world.add_light(pos=[extent[0] / 2, extent[1] / 2, 1.5], dir=[0, 0, -1], diffuse=[0.8, 0.8, 0.8])
    view = np.array([0.0, 0.69, -0.82]) / np.linalg.norm([0.0, 0.69, -0.82])  # looking +y and down
    span = max(extent) + C.TOP_PLATE_SIZE[0]
    world.add_camera(name="overview", pos=np.array([extent[0] / 2, extent[1] / 2, 0.08]) - 1.7 * span * view,
                     xyaxes=[1, 0, 0, 0, -view[2], view[1]])
    if config.physics == "reduced":  # no linkage: free top plates driven through the servo response
        from .reduced import SERVO_STATE_SIZE, reduced_module_spec

        module = reduced_module_spec(config)
        spec.nuserdata = SERVO_STATE_SIZE * config.n_modules
    else:
        module = canfield_module_spec(config)
    index, centres = module_grid(config.rows, config.cols, config.pitch)
    for (ix, iy), (x, y) in zip(index, centres):
        frame = world.add_frame(pos=[x, y, 0.0])
        spec.attach(module.copy(), frame=frame, prefix=f"m{ix}_{iy}_")
    _spread_servos(spec, config)
    if obj is not None:
        obj.build(spec, config)
    return spec


def build_model(config: SurfaceConfig, obj: SurfaceObject | None) -> mujoco.MjModel:
    """Compile the surface and object (None: the bare surface) into an ``MjModel``."""
    return surface_spec(config, obj).compile()


ASSET_FILES = {"canfield_module.xml": None, "oripixel_5x5_object_i.xml": "i"}


def write_mjcf_assets(directory) -> list:
    """Write the MJCF of one module and of the default surface with object i into ``directory``.

    The package ships these files in ``envs_assets/`` (regenerate with
    ``python -c "import oripixel_gym.sim.model as m; m.write_mjcf_assets('envs_assets')"``); the env
    itself builds its model with ``MjSpec`` from the arguments it is given.
    """
    directory = Path(directory)
    written = []
    for name, obj in ASSET_FILES.items():
        spec = canfield_module_spec(SurfaceConfig()) if obj is None else surface_spec(SurfaceConfig(), OBJECTS[obj])
        spec.compile()
        path = directory / name
        path.write_text(spec.to_xml())
        written.append(path)
    return written
