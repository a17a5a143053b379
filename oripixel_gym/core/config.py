"""Every setting of the environments, defined once.

Each setting is one dataclass field below: its default (the paper's value), unit, valid range and
help text. Everything else is derived from these definitions: the keyword arguments of
``OriPixel-v0``, :class:`~oripixel_gym.sim.evaluation.BatchEvaluator` and ``OriPixelReal-v0``,
:func:`default_config`, the argparse options of the command-line tools (:func:`add_arguments`),
and validation (one place, :func:`check_field`: a bad value raises ``ValueError`` naming the
argument and its valid range; a value of the wrong type raises one naming the expected type).

* :class:`SurfaceConfig`: the physical and numerical settings of the (simulated) surface.
* :class:`TrialConfig`: task, cost weights, timing, object and start pose of a trial.
* :class:`EnvConfig`: both, plus the settings of the gym env alone (start noise, rendering).
"""

from __future__ import annotations

import argparse
import json
import math
import numbers
from dataclasses import MISSING, dataclass, field, fields, replace
from pathlib import Path
from typing import Any, Iterator, Sequence

import numpy as np

from . import constants as C
from .checks import checked_array
from .cpg import PARAM_NAMES, parameter_bounds, validate_params
from .geometry import surface_extent
from .objects import OBJECTS, SurfaceObject, resolve_object
from .published import PUBLISHED_PARAMS
from .tasks import TASK_NAMES, Task, default_start_xy, make_task

MODE_NAMES = tuple(C.MODE_WEIGHTS)


@dataclass(frozen=True)
class PhysicsPreset:
    """A numerical formulation of the same model: MuJoCo integrator and the steps it is faithful at."""

    integrator: str  # "euler" or "discrete" (mujoco.mjtIntegrator mjINT_EULER / mjINT_DISCRETE)
    timestep: float  # s, default physics step
    max_timestep: float  # s, largest step within the fidelity measured by `python -m oripixel_gym.experiments.fidelity`


# "paper": Sec. II-B of the paper, the reference. "fast": chosen by the fidelity gate
# (docs/reproduction.md#fidelity-gate-the-physics-presets). "reduced": not the linkage but 25 free top plates
# driven through a fitted servo response (oripixel_gym.sim.reduced), gated against "fast"
# (python -m oripixel_gym.experiments.reduced_gate); for pre-training and search only.
PHYSICS_PRESETS = {
    "paper": PhysicsPreset("euler", C.TIMESTEP, C.TIMESTEP),
    "fast": PhysicsPreset("discrete", 5e-3, 1e-2),
    "reduced": PhysicsPreset("discrete", 5e-3, 5e-3),
}
# What the reduced model's servo response was fitted at (oripixel_gym.sim.reduced): it models no other value.
REDUCED_FITTED_AT = {"actuation": "ideal", "joint_stiffness": C.JOINT_STIFFNESS, "joint_damping": C.JOINT_DAMPING,
                     "plate_on_leg": False}


@dataclass(frozen=True)
class ActuationPreset:
    """A servo model: the values of the ``servo_*`` settings that are not given (``actuation``).

    Each servo is a MuJoCo position actuator on its B joint: force ``kp (target - angle)`` clipped
    to +-``force_limit`` (0: unclipped), plus the motor's back-EMF ``damping`` and its rotor's
    reflected inertia ``armature`` on the joint, the target arriving ``delay`` s after it is set
    (MuJoCo's native actuator delay, linear interpolation between physics steps). Saturated, the
    torque is ``force_limit - damping * speed``: a DC motor's torque-speed line from the stall torque
    ``force_limit`` down to zero at the no-load speed ``force_limit / damping``.
    """

    servo_kp: float  # N m/rad
    servo_force_limit: float  # N m, 0: no limit
    servo_damping: float  # N m s/rad
    servo_armature: float  # kg m^2
    servo_delay: float  # s
    servo_delay_spread: float  # s
    servo_kp_spread: float  # fraction of servo_kp


# The Dynamixel XL-320 from its maker's sheet (protocol 2.0, 7.4 V).
XL320_STALL_TORQUE = 0.39  # N m at 7.4 V
XL320_NO_LOAD_SPEED = 114.0 * 2.0 * math.pi / 60.0  # rad/s: 114 rpm = 11.9 rad/s
XL320_GEAR_RATIO = 238.0
XL320_P_GAIN = 32  # the position loop's P gain in the control table (address 29), factory value
# The rotor's inertia is not on the sheet: 1e-8 kg m^2 (0.1 g cm^2) is an estimate for a micro DC motor of
# the XL-320's size (about 12 mm across). Reflected through the 238:1 gears it gives 5.7e-4 kg m^2, and a
# mechanical time constant (armature x no-load speed / stall torque) of 17 ms, inside the 5-30 ms of
# such motors; the links it drives have about 1e-4 kg m^2 about the B joint, so the rotor dominates.
XL320_ROTOR_INERTIA = 1.0e-8  # kg m^2, estimate
# A published mapping of a Dynamixel's firmware loop onto MuJoCo (Rhoban's BAM, identified on MX
# servos) gives kp = stall torque x 0.158 x P; carried over to the XL-320 unchecked (its encoder is
# coarser: 1024 steps over 300 deg against 4096 over 360), so the least certain number of the preset.
BAM_KP_PER_P_GAIN = 0.158  # 1/rad
# One sync write of 75 goal positions (protocol 2.0: 12 bytes of header, id, length, instruction, start
# address and data length, 3 bytes per servo, 2 of CRC = 239 bytes) at 1 Mbps, 10 bits a byte: 2.39 ms
# until the servos have their goals. Their own loop latency is not on the sheet (left to oripixel-calibrate).
XL320_SYNC_WRITE_TIME = (12 + 3 * 75 + 2) * 10 / 1e6  # s

ACTUATION_PRESETS = {
    # Today's model: the authors' ideal position servo at 1 N m/rad, no limit, no delay.
    "ideal": ActuationPreset(C.SERVO_KP, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    # The prototype's XL-320s (see the constants above).
    "xl320": ActuationPreset(
        servo_kp=round(XL320_STALL_TORQUE * BAM_KP_PER_P_GAIN * XL320_P_GAIN, 2),  # 1.97 N m/rad
        servo_force_limit=XL320_STALL_TORQUE,
        servo_damping=round(XL320_STALL_TORQUE / XL320_NO_LOAD_SPEED, 4),  # 0.0327 N m s/rad
        servo_armature=round(XL320_ROTOR_INERTIA * XL320_GEAR_RATIO ** 2, 6),  # 5.66e-4 kg m^2
        servo_delay=round(XL320_SYNC_WRITE_TIME, 5),  # 2.39 ms
        servo_delay_spread=0.0,  # one broadcast packet: every servo gets its goal at once
        servo_kp_spread=0.0),
}
# Servo settings an actuation preset gives (SurfaceConfig fields of kind "preset").
PRESET_SETTINGS = tuple(f.name for f in fields(ActuationPreset))
# The largest command latency a model holds a history for (servo_delay and servo_delay_spread at their maxima).
MAX_SERVO_DELAY = 0.15  # s


def setting(default: Any, doc: str, *, unit: str = "", kind: type | str = float, low: float | None = None,
            high: float | None = None, choices: Sequence[Any] | None = None, cli: bool = True):
    """A dataclass field that carries its unit, type, range and help text.

    ``kind``: ``int``, ``float``, ``bool``, ``str`` or a name checked by its class (``"task"``,
    ``"mode"``, ``"cost_units"``, ``"weights"``, ``"obj"``, ``"start_xy"``, ``"optional_str"``);
    ``cli``: offered as a command-line option.
    """
    meta = {"doc": doc, "unit": unit, "kind": kind, "low": low, "high": high, "choices": choices, "cli": cli}
    return field(default=default, metadata=meta)


def _range_text(meta: dict[str, Any]) -> str:
    """``[low, high] unit``; bounds print as written in their definition."""
    lo, hi = meta["low"], meta["high"]
    unit = f" {meta['unit']}" if meta["unit"] else ""
    return f"[{lo!r}, {hi!r}]{unit}"


def check_field(name: str, value: Any, meta: dict[str, Any]) -> Any:
    """``value`` of setting ``name`` checked against its type and range, normalised to a plain type."""
    kind = meta["kind"]
    if kind is bool:
        if not isinstance(value, (bool, np.bool_)):
            raise ValueError(f"{name} must be a boolean (True or False), got {value!r}")
        return bool(value)
    if kind is int:
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
            raise ValueError(f"{name} must be an integer in {_range_text(meta)}, got {value!r}")
        value = int(value)
    elif kind is float:
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
            raise ValueError(f"{name} must be a number in {_range_text(meta)}, got {value!r}")
        value = float(value)
    elif kind is str:
        if not isinstance(value, str) or (meta["choices"] is not None and value not in meta["choices"]):
            raise ValueError(f"{name} must be one of {tuple(meta['choices'])}, got {value!r}")
        return value
    else:
        return value  # checked by the owning class
    lo, hi = meta["low"], meta["high"]
    if not (math.isfinite(value) and lo <= value <= hi):
        raise ValueError(f"{name} = {value!r} is outside its valid range {_range_text(meta)}")
    return value


def fields_by_name(cls) -> dict[str, Any]:
    return {f.name: f for f in fields(cls)}


def _check_fields(instance) -> None:
    for f in fields(instance):
        checked = check_field(f.name, getattr(instance, f.name), f.metadata)
        object.__setattr__(instance, f.name, checked)


@dataclass(frozen=True)
class SurfaceConfig:
    """Physical and numerical settings of the simulated surface (defaults: the paper's values)."""

    rows: int = setting(C.GRID_ROWS, "modules along y", kind=int, low=1, high=50)
    cols: int = setting(C.GRID_COLS, "modules along x", kind=int, low=1, high=50)
    pitch: float = setting(C.GRID_PITCH, "module centre spacing", unit="m", low=C.TOP_PLATE_SIZE[0], high=1.0)
    # Ranges: beyond them no trial stays healthy (measured with the published sets,
    # docs/reproduction.md#simulation-health-limits: servo_kp 100 diverges within 0.05 s and 1000 in the
    # settle, joint_stiffness 100 in the settle, joint_damping 0 throws the object at 1.7 m/s). Inside them
    # each trial is checked.
    actuation: str = setting("ideal", "servo model the servo_* settings default to: ideal (the authors' position "
                                      "servo: 1 N m/rad, no limit, no delay) or xl320 (the prototype's Dynamixel "
                                      "XL-320 from its datasheet)", kind=str, choices=tuple(ACTUATION_PRESETS))
    servo_kp: float | None = setting(None, "servo position gain (default: the actuation's, ideal 1, xl320 1.97; "
                                           "the paper states 5)", unit="N m/rad", kind="preset", low=0.01, high=50.0)
    servo_force_limit: float | None = setting(
        None, "servo torque limit, 0 for none (default: the actuation's, ideal 0, xl320 0.39: stall torque at 7.4 V)",
        unit="N m", kind="preset", low=0.0, high=10.0)
    servo_damping: float | None = setting(
        None, "servo motor's back-EMF damping on the B joint; with the torque limit the DC motor's torque-speed line "
        "(default: the actuation's, ideal 0, xl320 0.0327: stall torque / no-load speed, 0.39 / 11.9)",
        unit="N m s/rad", kind="preset", low=0.0, high=10.0)
    servo_armature: float | None = setting(
        None, "servo rotor's inertia reflected through the gears onto the B joint (default: the actuation's, ideal 0, "
        "xl320 5.66e-4: an estimated 1e-8 kg m^2 rotor x 238^2)", unit="kg m^2", kind="preset", low=0.0, high=0.1)
    servo_delay: float | None = setting(
        None, "command latency of every servo: a target acts this long after it is set (default: the actuation's, "
        "ideal 0, xl320 0.00239: one sync write of 75 goals at 1 Mbps)", unit="s", kind="preset", low=0.0, high=0.1)
    servo_delay_spread: float | None = setting(
        None, "per-servo extra latency, uniform in [0, spread] per servo from servo_spread_seed (default: the "
        "actuation's, 0)", unit="s", kind="preset", low=0.0, high=0.05)
    servo_kp_spread: float | None = setting(
        None, "per-servo gain spread: each gain is servo_kp x (1 + u), u uniform in [-spread, spread] per servo from "
        "servo_spread_seed (default: the actuation's, 0)", kind="preset", low=0.0, high=0.9)
    servo_spread_seed: int = setting(0, "seed of the per-servo latency and gain draws (one surface's servos)",
                                     kind=int, low=0, high=2**31 - 1)
    joint_stiffness: float = setting(C.JOINT_STIFFNESS, "spring of every linkage hinge", unit="N m/rad",
                                     low=0.0, high=10.0)
    joint_damping: float = setting(C.JOINT_DAMPING, "damper of every linkage hinge", unit="N m s/rad",
                                   low=0.01, high=10.0)
    friction: float = setting(C.FRICTION, "sliding friction plate/object", low=0.0, high=10.0)
    physics: str = setting("paper", "physics preset: paper (Euler, 0.5 ms), fast (discrete, 5 ms) or reduced (no "
                                    "linkage: 25 free top plates driven through a servo response fitted to fast; for "
                                    "pre-training and search only, confirm results under fast or paper)", kind=str,
                           choices=tuple(PHYSICS_PRESETS))
    timestep: float | None = setting(None, "physics step (default: the preset's; at most the preset's largest "
                                           "faithful step)", unit="s", kind="timestep", low=1e-5)
    # Reduced linkage: the top plate is part of leg 0's short link instead of a free body welded to
    # all three legs (15 DoF and 2 welds per module instead of 21 and 3); see tests/test_reduced_model.py.
    plate_on_leg: bool = setting(False, "reduced linkage: top plate part of leg 0 (about 1.4x faster)", kind=bool)

    def __post_init__(self):
        _check_fields(self)
        actuation = ACTUATION_PRESETS[self.actuation]
        for name in PRESET_SETTINGS:
            value = getattr(self, name)
            if value is None:
                value = getattr(actuation, name)
            else:
                value = check_field(name, value, {**fields_by_name(SurfaceConfig)[name].metadata, "kind": float})
            object.__setattr__(self, name, value)
        preset = self.preset
        if self.timestep is None:
            object.__setattr__(self, "timestep", preset.timestep)
        else:
            meta = {**fields_by_name(SurfaceConfig)["timestep"].metadata, "kind": float, "high": preset.max_timestep}
            value = check_field("timestep", self.timestep, meta)
            object.__setattr__(self, "timestep", value)
        if self.physics == "reduced":
            self._check_reduced()

    def _check_reduced(self) -> None:
        """``ValueError`` naming a setting the reduced model's fitted servo response does not model."""
        ideal = ACTUATION_PRESETS["ideal"]
        fitted = {**REDUCED_FITTED_AT, **{name: getattr(ideal, name) for name in PRESET_SETTINGS}}
        for name, value in fitted.items():
            if getattr(self, name) != value:
                raise ValueError(f"physics='reduced' models only {name} = {value!r} (its servo response was fitted "
                                 f"there), got {name} = {getattr(self, name)!r}")

    @property
    def preset(self) -> PhysicsPreset:
        return PHYSICS_PRESETS[self.physics]

    @property
    def n_modules(self) -> int:
        return self.rows * self.cols

    @property
    def has_servo_delay(self) -> bool:
        """True if the servos have a command latency (the model then holds a command history, so the
        latency can be drawn per episode)."""
        return self.servo_delay > 0.0 or self.servo_delay_spread > 0.0

    @property
    def extent(self) -> np.ndarray:
        """Span (2,) [m] of the module centres along x and y."""
        return surface_extent(self.rows, self.cols, self.pitch)


@dataclass(frozen=True)
class TrialConfig:
    """Task, cost weights, timing, object and start pose of a trial (everything that is not physics)."""

    task: str = setting("y+", "world direction or rotation sense", kind="task", choices=TASK_NAMES)
    mode: str | None = setting(None, "cost weights of Eq. 4 (default: fast, rotation for cw/ccw)", kind="mode",
                               choices=MODE_NAMES)
    weights: tuple[float, float, float, float] | None = setting(
        None, "explicit cost weights (alpha, beta, gamma, varsigma) instead of a mode (default: the mode's)",
        kind="weights")
    cost_units: str | None = setting(
        None, "units of Eq. 4's terms v, max z, omega, tilt: si (m/s, m, rad/s, rad), mm (mm/s, mm, rad/s, rad) "
        "or mm-deg (mm/s, mm, deg/s, deg) (default: the mode's, mm-deg for smooth, si for fast, rotation and "
        "explicit weights)", kind="cost_units",
        choices=C.COST_UNITS)
    duration: float = setting(C.TRIAL_DURATION, "CPG time per trial", unit="s", low=1e-3, high=600)
    settle: float = setting(C.SETTLE_DURATION, "settling before the CPG starts", unit="s", low=0.0, high=60)
    obj: str | SurfaceObject = setting("i", "object of Table II (in Python also a SurfaceObject or its dict)", kind="obj",
                                       choices=tuple(OBJECTS))
    start_xy: tuple[float, float] | None = setting(
        None, "object start x y (default: the middle of the side opposite the travel direction)",
        unit="m", kind="start_xy")
    start_yaw: float = setting(0.0, "object start yaw", unit="rad", low=-math.pi, high=math.pi)
    control_rate: float = setting(C.CONTROL_RATE, "module activation updates", unit="Hz", low=0.1, high=1e5)
    record_trajectory: bool = setting(False, "info holds the object pose every physics step", kind=bool, cli=False)

    def __post_init__(self):
        _check_fields(self)
        object.__setattr__(self, "task", make_task(self.task).name)
        if self.mode is not None and self.mode not in MODE_NAMES:
            raise ValueError(f"mode must be one of {MODE_NAMES} or weights given explicitly, got {self.mode!r}")
        if self.cost_units is not None and self.cost_units not in C.COST_UNITS:
            raise ValueError(f"cost_units must be one of {C.COST_UNITS} or None (the mode's), got {self.cost_units!r}")
        if self.weights is not None:
            w = checked_array(self.weights, (4,), f"weights must be four finite numbers (alpha, beta, gamma, "
                                                  f"varsigma), got {self.weights!r}")
            object.__setattr__(self, "weights", tuple(float(x) for x in w))
        object.__setattr__(self, "obj", resolve_object(self.obj))
        if self.start_xy is not None:
            start = _float_pair("start_xy", self.start_xy)
            object.__setattr__(self, "start_xy", start)

    @property
    def the_task(self) -> Task:
        return make_task(self.task)

    def resolved_weights(self) -> tuple[tuple[float, float, float, float], str]:
        """Cost weights (alpha, beta, gamma, varsigma) and the mode's name ("custom" for explicit weights)."""
        if self.weights is not None:
            return self.weights, "custom"
        mode = self.mode or ("rotation" if self.the_task.is_rotation else "fast")
        return C.MODE_WEIGHTS[mode], mode

    def resolved_cost_units(self) -> str:
        """Units of J's terms: ``cost_units``, or the mode's (``MODE_COST_UNITS``; si for explicit weights)."""
        if self.cost_units is not None:
            return self.cost_units
        return C.MODE_COST_UNITS.get(self.resolved_weights()[1], "si")


def _float_pair(name: str, value: Any) -> tuple[float, float]:
    arr = checked_array(value, (2,), f"{name} must be two finite numbers (x, y) in m, got {value!r}")
    return float(arr[0]), float(arr[1])


def validate_start_xy(start_xy: Any, surface: SurfaceConfig, name: str = "start_xy") -> tuple[float, float]:
    """``start_xy`` (the setting or option ``name``) as a float pair; ``ValueError`` naming it unless it
    lies over the module centres' span."""
    limit = surface.extent
    try:
        start = _float_pair(name, start_xy)
    except ValueError:
        start = None
    if start is None or min(start) < 0.0 or start[0] > limit[0] or start[1] > limit[1]:
        raise ValueError(f"{name} must be a point over the surface, x in [0, {limit[0]:.3f}] m and "
                         f"y in [0, {limit[1]:.3f}] m, got {start_xy!r}")
    return start


RENDER_MODES = ("rgb_array", "human")


@dataclass(frozen=True)
class EnvOptions:
    """Settings of the gym env alone (not of a trial): start randomisation and rendering."""

    start_noise: float = setting(0.0, "std of a random start offset per axis, drawn from the reset seed",
                                 unit="m", low=0.0, high=0.1, cli=False)
    render_mode: str | None = setting(None, "'rgb_array', 'human' (MuJoCo's passive viewer) or None",
                                      kind="optional_str", choices=RENDER_MODES, cli=False)
    width: int = setting(640, "rendered image width", unit="px", kind=int, low=16, high=8192, cli=False)
    height: int = setting(480, "rendered image height", unit="px", kind=int, low=16, high=8192, cli=False)
    normalize_actions: bool = setting(False, "action Box(-1, 1, (8,), float32) mapped affinely onto Table I "
                                             "(sigma onto the task's interval)", kind=bool, cli=False)

    def __post_init__(self):
        _check_fields(self)
        if self.render_mode is not None and self.render_mode not in RENDER_MODES:
            raise ValueError(f"render_mode must be one of {list(RENDER_MODES)} or None, got {self.render_mode!r}")


def check_range(name: str, value: Any, meta: dict[str, Any]) -> tuple[float, float] | None:
    """A ``(low, high)`` range setting: None, or two finite numbers ``low <= high`` inside the setting's bounds."""
    if value is None:
        return None
    lo, hi = meta["low"], meta["high"]
    arr = checked_array(value, (2,), f"{name} must be None or (low, high) with low <= high inside "
                                     f"{_range_text(meta)}, got {value!r}", valid=lambda a: lo <= a[0] <= a[1] <= hi)
    return float(arr[0]), float(arr[1])


def _check_ranges(instance) -> None:
    for f in fields(instance):
        if f.metadata["kind"] == "range":
            object.__setattr__(instance, f.name, check_range(f.name, getattr(instance, f.name), f.metadata))


@dataclass(frozen=True)
class ContextRanges:
    """Per-episode context randomisation (:mod:`oripixel_gym.sim.randomization`): uniform draws from the
    reset seed, each range None (the default: fixed at the nominal value) or ``(low, high)``."""

    object_scale_range: tuple[float, float] | None = setting(
        None, "factor on the object's footprint, drawn for x and y independently", kind="range", low=0.25,
        high=4.0, cli=False)
    object_mass_range: tuple[float, float] | None = setting(None, "object mass", unit="kg", kind="range",
                                                             low=1e-3, high=100.0, cli=False)
    friction_range: tuple[float, float] | None = setting(None, "sliding friction plate/object", kind="range",
                                                         low=0.0, high=10.0, cli=False)
    start_offset_range: tuple[float, float] | None = setting(
        None, "offset added to the nominal start, per axis (clipped onto the surface)", unit="m", kind="range",
        low=-1.0, high=1.0, cli=False)
    start_yaw_range: tuple[float, float] | None = setting(None, "object start yaw (replaces start_yaw)",
                                                          unit="rad", kind="range", low=-math.pi, high=math.pi,
                                                          cli=False)
    servo_kp_scale_range: tuple[float, float] | None = setting(
        None, "factor on every servo's position gain", kind="range", low=0.1, high=10.0, cli=False)
    servo_force_limit_range: tuple[float, float] | None = setting(
        None, "servo torque limit (replaces servo_force_limit)", unit="N m", kind="range", low=0.01, high=10.0,
        cli=False)
    servo_delay_range: tuple[float, float] | None = setting(
        None, "command latency of every servo (replaces servo_delay; the surface needs a latency: servo_delay > 0)",
        unit="s", kind="range", low=0.0, high=0.1, cli=False)
    servo_delay_spread_range: tuple[float, float] | None = setting(
        None, "per-servo latency spread, with a fresh per-servo draw each episode (the surface needs a latency)",
        unit="s", kind="range", low=0.0, high=0.05, cli=False)
    servo_kp_spread_range: tuple[float, float] | None = setting(
        None, "per-servo gain spread, with a fresh per-servo draw each episode", kind="range", low=0.0, high=0.9,
        cli=False)

    def __post_init__(self):
        _check_ranges(self)

    @property
    def active(self) -> bool:
        """True if any range is set."""
        return any(getattr(self, f.name) is not None for f in fields(self))

    @property
    def servo_active(self) -> bool:
        """True if any servo range is set."""
        return any(getattr(self, name) is not None for name in SERVO_RANGES)


# The ContextRanges of the servos, in the order of their draws.
SERVO_RANGES = ("servo_kp_scale_range", "servo_force_limit_range", "servo_delay_range", "servo_delay_spread_range",
                "servo_kp_spread_range")


PARTS = {"trial": TrialConfig, "surface": SurfaceConfig, "options": EnvOptions, "context": ContextRanges}


@dataclass(frozen=True)
class EnvConfig:
    """The whole configuration of an env: ``trial``, ``surface``, the env's own ``options`` and the
    ``context`` randomisation ranges.

    Built from the flat keyword arguments of the envs with :meth:`from_kwargs`; checked
    across parts (the start over the surface, the control rate within the physics rate).
    """

    trial: TrialConfig = field(default_factory=TrialConfig)
    surface: SurfaceConfig = field(default_factory=SurfaceConfig)
    options: EnvOptions = field(default_factory=EnvOptions)
    context: ContextRanges = field(default_factory=ContextRanges)

    def __post_init__(self):
        if self.trial.obj.is_deformable and self.surface.physics != "fast":
            raise ValueError(f"obj {self.trial.obj.name!r} is a cloth (MuJoCo flex): it needs physics='fast' "
                             f"(flex elasticity runs only under the discrete integrator), got physics="
                             f"{self.surface.physics!r}")
        if self.trial.start_xy is not None:
            validate_start_xy(self.trial.start_xy, self.surface)
        if self.surface.physics == "reduced" and self.context.servo_active:
            drawn = [name for name in SERVO_RANGES if getattr(self.context, name) is not None]
            raise ValueError(f"{', '.join(drawn)}: physics='reduced' has no servos to draw (its plates follow a "
                             f"fitted servo response); use physics='fast' or 'paper'")
        for name in ("servo_delay_range", "servo_delay_spread_range"):
            if getattr(self.context, name) is not None and not self.surface.has_servo_delay:
                raise ValueError(f"{name} needs servos with a command latency (their model then holds a command "
                                 f"history): set servo_delay > 0 or actuation='xl320', got servo_delay = 0")
        max_rate = 1.0 / self.surface.timestep
        if self.trial.control_rate > max_rate:
            raise ValueError(f"control_rate = {self.trial.control_rate!r} is outside its valid range "
                             f"[0.1, {max_rate:.6g}] Hz (at most one update per physics step)")

    @classmethod
    def from_kwargs(cls, parts: Sequence[str] = tuple(PARTS), **kwargs: Any) -> "EnvConfig":
        """The config of these flat keyword arguments; only settings of ``parts`` are accepted."""
        allowed = {name: part for part in parts for name in field_names(part)}
        unknown = sorted(set(kwargs) - set(allowed))
        if unknown:
            raise TypeError(f"unknown argument(s) {unknown}; the arguments are {sorted(allowed)}")
        grouped: dict[str, dict[str, Any]] = {part: {} for part in PARTS}
        for name, value in kwargs.items():
            grouped[allowed[name]][name] = value
        return cls(**{part: PARTS[part](**values) for part, values in grouped.items()})

    def start_xy(self) -> tuple[float, float]:
        """The nominal start [m]: ``trial.start_xy`` or the task's default on this surface."""
        if self.trial.start_xy is not None:
            return self.trial.start_xy
        s = self.surface
        start = default_start_xy(self.trial.the_task, s.rows, s.cols, s.pitch)
        return float(start[0]), float(start[1])

    def flat(self, parts: Sequence[str] = tuple(PARTS)) -> dict[str, Any]:
        """Every setting of ``parts`` by name."""
        return {name: getattr(getattr(self, part), name) for part in parts for name in field_names(part)}

    def replace(self, **kwargs: Any) -> "EnvConfig":
        """A copy with these flat settings changed (checked again)."""
        by_part: dict[str, dict[str, Any]] = {}
        for name, value in kwargs.items():
            by_part.setdefault(part_of(name), {})[name] = value
        return replace(self, **{part: replace(getattr(self, part), **values) for part, values in by_part.items()})


def field_names(part: str) -> tuple[str, ...]:
    return tuple(f.name for f in fields(PARTS[part]))


def part_of(name: str) -> str:
    for part in PARTS:
        if name in field_names(part):
            return part
    raise TypeError(f"unknown argument {name!r}")


def iter_settings(parts: Sequence[str] = tuple(PARTS)) -> Iterator[tuple[str, Any, dict[str, Any]]]:
    """(name, default, metadata) of every setting of ``parts``."""
    for part in parts:
        for f in fields(PARTS[part]):
            default = f.default if f.default is not MISSING else f.default_factory()
            yield f.name, default, f.metadata


def check_setting(name: str, value: Any) -> Any:
    """``value`` checked as the setting ``name`` is checked (type and range; see :func:`check_field`)."""
    for setting_name, _, meta in iter_settings():
        if setting_name == name:
            return check_field(name, value, meta)
    raise TypeError(f"unknown argument {name!r}")


# Settings of a trial: what BatchEvaluator takes (and a journaled optimisation run, less the recording).
TRIAL_PARTS = ("trial", "surface")


def default_config() -> dict[str, Any]:
    """Keyword arguments of ``OriPixel-v0`` and their defaults (the paper's values)."""
    return {name: default for name, default, _ in iter_settings()}


# --- command-line options ----------------------------------------------------------------------
def option_name(name: str) -> str:
    return "--" + name.replace("_", "-")


def _help(default: Any, meta: dict[str, Any]) -> str:
    """The help text of a setting; settings whose default is None say their default in their doc."""
    if default is None:
        return meta["doc"].replace("%", "%%")
    unit = f" {meta['unit']}" if meta["unit"] else ""
    return f"{meta['doc']} (default: {default}{unit})".replace("%", "%%")


def add_arguments(parser: argparse.ArgumentParser | argparse._ArgumentGroup, names: Sequence[str] | None = None,
                  overrides: dict[str, Any] | None = None) -> None:
    """Add one ``--option`` per setting in ``names`` (default: every command-line setting of a trial).

    Options default to None, so a caller can tell what was given (:func:`given_arguments`); the
    help text shows the setting's real default (or ``overrides[name]``).
    """
    overrides = overrides or {}
    wanted = None if names is None else set(names)
    for name, default, meta in iter_settings():
        if (wanted is None and not meta["cli"]) or (wanted is not None and name not in wanted):
            continue
        default = overrides.get(name, default)
        kind, flag = meta["kind"], option_name(name)
        help_text = _help(default, meta)
        if kind is bool:
            parser.add_argument(flag, action=argparse.BooleanOptionalAction, default=None, help=help_text)
        elif kind in (int, float, "timestep", "preset"):
            parser.add_argument(flag, type=int if kind is int else float, help=help_text, metavar=name.upper())
        elif kind == "weights":
            parser.add_argument(flag, type=float, nargs=4, metavar=("ALPHA", "BETA", "GAMMA", "VARSIGMA"),
                                help=help_text)
        elif kind == "start_xy":
            parser.add_argument(flag, type=float, nargs=2, metavar=("X", "Y"), help=help_text)
        else:
            parser.add_argument(flag, choices=tuple(meta["choices"]), help=help_text)


def cli_setting_names() -> tuple[str, ...]:
    """The settings a command line can give (those of a trial)."""
    return tuple(name for name, _, meta in iter_settings(TRIAL_PARTS) if meta["cli"])


def given_arguments(args: argparse.Namespace, names: Sequence[str] | None = None) -> dict[str, Any]:
    """The settings among ``names`` (default: :func:`cli_setting_names`) given on the command line."""
    names = cli_setting_names() if names is None else names
    return {name: getattr(args, name) for name in names if getattr(args, name, None) is not None}


# --- OriPixelGoal-v0 (the closed-loop env) ------------------------------------------------------
DEFAULT_BASE_PARAMS = "fast/Y+"  # the published set that stays inside the IK workspace at every tilt azimuth


def resolve_base_params(value: Any) -> tuple[float, ...]:
    """The 8 CPG parameters of ``base_params``: a published label ``"mode/label"`` (e.g. ``"fast/Y+"``),
    the path of an ``oripixel-optimize`` ``best.json`` (the parameters of its ``best`` evaluation, by name)
    or of a JSON file with such a ``params`` entry, or 8 numbers. ``ValueError`` naming the problem otherwise."""
    value = DEFAULT_BASE_PARAMS if value is None else value
    labels = sorted(f"{mode}/{label}" for mode, label in PUBLISHED_PARAMS)
    if isinstance(value, str) and value in labels:
        params = PUBLISHED_PARAMS[tuple(value.split("/"))]
    elif isinstance(value, (str, Path)):
        path = Path(value)
        if not path.is_file():
            raise ValueError(f"base_params must be one of {labels}, the path of a best.json or 8 numbers, "
                             f"got {value!r}")
        try:
            record = json.loads(path.read_text())
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise ValueError(f"base_params file {path} is not valid JSON ({exc})") from None
        if isinstance(record, dict) and "params" not in record and isinstance(record.get("best"), dict):
            record = record["best"]  # an oripixel-optimize best.json: the best evaluation's record
        entry = record.get("params") if isinstance(record, dict) else None
        if isinstance(entry, dict):
            missing = [n for n in PARAM_NAMES if n not in entry]
            if missing:
                raise ValueError(f"base_params file {path} lacks parameter(s) {missing}")
            entry = [entry[n] for n in PARAM_NAMES]
        if entry is None:
            raise ValueError(f"base_params file {path} has no 'params' entry (nor a 'best' evaluation with one)")
        params = entry
    else:
        params = value
    arr = checked_array(params, (len(PARAM_NAMES),), f"base_params must give {len(PARAM_NAMES)} parameters "
                        f"{PARAM_NAMES}, got {value!r}", flatten=True, finite=False)
    return tuple(float(v) for v in validate_params(arr, *parameter_bounds(None)))


FAULT_KINDS = ("rest", "limp", "both")  # what a dead module does (GoalConfig.fault_kind)


@dataclass(frozen=True)
class GoalConfig:
    """Settings of ``OriPixelGoal-v0`` alone: decision period, CPG modulation, goal, reward and episode end."""

    decision_period: float | None = setting(
        None, "time per step (default: one CPG cycle at the commanded frequency); rounded to whole control ticks",
        unit="s", kind="period", low=1e-3, high=60.0, cli=False)
    max_time: float = setting(30.0, "time limit of an episode (then truncated)", unit="s", low=0.01, high=3600.0,
                              cli=False)
    base_params: Any = setting(None, "CPG parameters the residual modulates: a published 'mode/label', a "
                                     "best.json path or 8 numbers (default: fast/Y+)", kind="base_params", cli=False)
    residual_scale: float = setting(0.1, "residual of +-1 moves a parameter by this fraction of its Table I width",
                                    low=0.0, high=1.0, cli=False)
    fixed_task: str | None = setting(None, "drive this task's plan of OriPixel-v0 (the direction and rotation "
                                           "actions are ignored)", kind="optional_task", choices=TASK_NAMES,
                                     cli=False)
    transition: float = setting(0.1, "servo targets blend from the old to the new command over this time",
                                unit="s", low=0.0, high=10.0, cli=False)
    goal_distance_range: tuple[float, float] = setting((0.03, 0.10), "distance of a drawn goal from the start",
                                                       unit="m", kind="range", low=0.0, high=5.0, cli=False)
    goal_yaw_range: tuple[float, float] = setting((-0.2, 0.2), "yaw of a drawn goal relative to the start yaw",
                                                  unit="rad", kind="range", low=-math.pi, high=math.pi, cli=False)
    success_distance: float = setting(0.010, "success: object centre this close to the goal", unit="m",
                                      low=1e-4, high=1.0, cli=False)
    success_yaw: float = setting(math.radians(3.0), "success: yaw this close to the goal's", unit="rad",
                                 low=1e-4, high=math.pi, cli=False)
    position_weight: float = setting(100.0, "reward per metre of progress towards the goal", unit="1/m",
                                     low=0.0, high=1e4, cli=False)
    yaw_weight: float = setting(10.0, "reward per radian of yaw progress towards the goal", unit="1/rad",
                                low=0.0, high=1e4, cli=False)
    tilt_weight: float = setting(0.0, "penalty on max|roll| + max|pitch| in a step (Eq. 4's gamma)", unit="1/rad",
                                 low=0.0, high=1e4, cli=False)
    z_weight: float = setting(0.0, "penalty on max|z - z0| in a step (Eq. 4's varsigma)", unit="1/m",
                              low=0.0, high=1e4, cli=False)
    success_reward: float = setting(10.0, "reward on success", low=0.0, high=1e6, cli=False)
    failure_penalty: float = setting(10.0, "penalty when the object leaves the surface or the physics is unhealthy",
                                     low=0.0, high=1e6, cli=False)
    amplitude_action: bool = setting(
        False, "the action has an 11th entry, amplitude: every active module's leg angles are moved towards the rest "
        "pose (45 deg) to (a + 1) / 2 of the CPG's swing (-1: stand still at rest, +1: the CPG as asked), a "
        "command blended in over the transition like the others", kind=bool, cli=False)
    success_hold: float | None = setting(
        None, "success: the object within success_distance and success_yaw at every control tick for this long, "
        "across decisions (default: at every tick of one decision period)", unit="s", kind="period", low=1e-3,
        high=600.0, cli=False)
    waypoints: int | None = setting(
        None, "the goal is a path of this many waypoints, each drawn from the one before as a single goal is from the "
        "start; the object's centre passing within success_distance of one makes the next the goal, success is the "
        "last one's (default: one goal)", kind="optional_int", low=1, high=100, cli=False)
    fault_count_range: tuple[int, int] | None = setting(
        None, "dead modules per episode: a whole number drawn uniformly in [low, high] from the reset seed, then "
        "which modules (simulation only)", kind="range", low=0, high=2500, cli=False)
    fault_kind: str = setting("both", "what a dead module does: rest (its servos hold the rest pose), limp (its "
                                      "servos exert no torque for the episode) or both (each dead module one of the "
                                      "two, drawn)", kind=str, choices=FAULT_KINDS, cli=False)
    faults_observed: bool = setting(False, "the observation ends with one entry per module (the modules' index "
                                           "order), 1 where it is dead, 0 elsewhere", kind=bool, cli=False)
    goal_conditioned: bool = setting(
        False, "Gymnasium-Robotics' goal-conditioned form: a Dict observation (observation, achieved_goal, "
        "desired_goal), the sparse reward of compute_reward (0 within success_distance and success_yaw, -1 "
        "otherwise), and success does not end the episode", kind=bool, cli=False)

    def __post_init__(self):
        _check_fields(self)
        _check_ranges(self)
        for name in ("goal_distance_range", "goal_yaw_range"):
            if getattr(self, name) is None:
                raise ValueError(f"{name} must be (low, high), got None")
        if self.fault_count_range is not None:
            if any(v != int(v) for v in self.fault_count_range):
                raise ValueError(f"fault_count_range must be two whole numbers of modules, got "
                                 f"{self.fault_count_range!r}")
            object.__setattr__(self, "fault_count_range", tuple(int(v) for v in self.fault_count_range))
        for name, kind in (("decision_period", float), ("success_hold", float), ("waypoints", int)):
            if getattr(self, name) is not None:
                meta = {**fields_by_name(GoalConfig)[name].metadata, "kind": kind}
                object.__setattr__(self, name, check_field(name, getattr(self, name), meta))
        if self.fixed_task is not None:
            object.__setattr__(self, "fixed_task", make_task(self.fixed_task).name)
        resolve_base_params(self.base_params)  # ValueError early

    @property
    def params(self) -> np.ndarray:
        """The base parameter set (8,)."""
        return np.array(resolve_base_params(self.base_params))


GOAL_SETTINGS = tuple(f.name for f in fields(GoalConfig))
