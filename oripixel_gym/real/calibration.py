"""Calibration of the prototype: which servo drives which leg, and how its angle maps to raw units.

Angles
------
* ``theta`` [rad]: the IK / simulator leg angle (B joint elevation above the horizontal).
* servo map angle ``s`` [deg]: the prototype's calibration of the kinematic model onto the servo,
  :func:`~oripixel_gym.core.kinematics.servo_calibration_deg` ([0, 90] deg of theta -> [6, 60] deg).
* raw position ``p`` [0 .. 1023, 300/1023 deg per unit]: what the XL-320 is sent and reports,
  ``p = zero + direction * s / (300/1023)``. ``zero`` is the raw position at map angle 0 deg and
  ``direction`` (+1 / -1) the sense in which the horn turns as the leg rises.

File format (JSON; :data:`DEFAULT_CALIBRATION_PATH` is the documented default)::

    {"format": "oripixel-calibration/1", "rows": 5, "cols": 5, "baudrate": 1000000,
     "pose_transform": {"translation": [0, 0, 0], "yaw": 0.0},
     "servos": [{"module": [ix, iy], "leg": k, "id": 1, "zero": 512.0, "direction": 1}, ...]}

Servos are listed per module (ix, iy) and leg k (0..2, Eq. 1's leg order); the controller's
servo order is ``3 * module + k`` with the module index of :func:`~oripixel_gym.core.geometry.module_index`,
the actuator order of the MuJoCo model.
``pose_transform`` maps motion-capture coordinates into the surface frame (module (0, 0) at the
origin, x along columns): ``p_surface = Rz(yaw) p_mocap + translation`` [m, rad].
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..core import constants as C
from ..core.config import check_setting
from ..core.geometry import LEGS_PER_MODULE, module_index, module_position, quat_multiply, rotate_z, yaw_quat
from ..core.kinematics import servo_calibration_deg, servo_calibration_inverse
from . import xl320

FORMAT = "oripixel-calibration/1"
DEFAULT_CALIBRATION_PATH = Path(__file__).resolve().parents[2] / "envs_assets" / "default_calibration.json"
DEFAULT_ZERO = 512.0  # raw position at map angle 0 deg in the default calibration (servo centre)
MAX_SERVO_ID = 252  # highest Dynamixel ID (253.. are reserved, 254 is broadcast)


def _field(spec: dict, name: str, where: str) -> Any:
    if name not in spec:
        raise ValueError(f"{where}: {name!r} is missing")
    return spec[name]


def _json_number(value: Any, what: str) -> float:
    """``value`` of a JSON file as a float (NaN and infinities pass: the checks of the dataclasses
    name them); ``ValueError`` naming ``what`` for anything but a number."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{what} must be a number, got {value!r}")
    return float(value)


def _json_integer(value: Any, what: str) -> int:
    """``value`` of a JSON file as an int (1.0 passes, 1.5 does not)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not float(value).is_integer():
        raise ValueError(f"{what} must be an integer, got {value!r}")
    return int(value)


def servo_index(ix: int, iy: int, leg: int, rows: int) -> int:
    """Controller index ``3 k + leg`` of leg ``leg`` of module (ix, iy), ``k`` as in
    :func:`~oripixel_gym.core.geometry.module_index`."""
    return LEGS_PER_MODULE * module_index(ix, iy, rows) + int(leg)


def servo_place(index: int, rows: int) -> tuple[tuple[int, int], int]:
    """Module (ix, iy) and leg of controller index ``index`` (inverse of :func:`servo_index`)."""
    k, leg = divmod(int(index), LEGS_PER_MODULE)
    return module_position(k, rows), leg


@dataclass(frozen=True)
class PoseTransform:
    """Rigid transform from the motion-capture frame to the surface frame: yaw [rad], translation [m]."""

    translation: tuple[float, float, float] = (0.0, 0.0, 0.0)
    yaw: float = 0.0

    def __post_init__(self):
        translation = np.asarray(self.translation, float)
        if translation.shape != (3,) or not np.isfinite(translation).all():
            raise ValueError(f"pose_transform translation must be three finite lengths (x, y, z) [m], "
                             f"got {self.translation!r}")
        if not np.isfinite(self.yaw):
            raise ValueError(f"pose_transform yaw must be a finite angle [rad], got {self.yaw!r}")
        object.__setattr__(self, "translation", tuple(float(v) for v in translation))
        object.__setattr__(self, "yaw", float(self.yaw))

    def apply(self, pos: np.ndarray, quat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Position (3,) [m] and quaternion (4,) (w, x, y, z) of a mocap pose in the surface frame."""
        return rotate_z(pos, self.yaw) + np.asarray(self.translation), quat_multiply(yaw_quat(self.yaw), quat)


@dataclass(frozen=True)
class Calibration:
    """Servo map of a ``rows x cols`` surface; arrays are in controller order (3 k + leg)."""

    rows: int
    cols: int
    ids: np.ndarray  # (n,) int, Dynamixel IDs
    zero: np.ndarray  # (n,) raw position at map angle 0 deg
    direction: np.ndarray  # (n,) +1 / -1
    baudrate: int = xl320.DEFAULT_BAUDRATE
    pose_transform: PoseTransform = PoseTransform()

    def __post_init__(self):
        n = LEGS_PER_MODULE * self.rows * self.cols
        for name in ("ids", "zero", "direction"):
            if np.shape(getattr(self, name)) != (n,):
                raise ValueError(f"calibration {name} must have {n} entries ({self.rows} x {self.cols} modules x 3 legs)")
            object.__setattr__(self, name, np.asarray(getattr(self, name), float))
        for i, sid in enumerate(self.ids):
            if not (float(sid).is_integer() and 0 <= sid <= MAX_SERVO_ID):
                raise ValueError(f"{self.describe_index(i, with_id=False)}: id must be an integer in "
                                 f"[0, {MAX_SERVO_ID}], got {sid:g}")
        object.__setattr__(self, "ids", self.ids.astype(np.int64))
        for i, value in enumerate(self.direction):
            if value not in (-1, 1):
                raise ValueError(f"{self.describe_index(i)}: direction must be +1 or -1, got {value:g}")
        object.__setattr__(self, "direction", self.direction.astype(np.int64))
        ids, counts = np.unique(self.ids, return_counts=True)
        if (counts > 1).any():
            dup = int(ids[counts > 1][0])
            where = ", ".join(self.describe_index(int(i), with_id=False) for i in np.flatnonzero(self.ids == dup))
            raise ValueError(f"servo id {dup} is assigned twice: {where}")
        for i in range(n):
            if not np.isfinite(self.zero[i]):
                raise ValueError(f"{self.describe_index(i)}: zero must be a finite raw position, got {self.zero[i]:g}")
        lo, hi = np.sort(self.theta_to_raw(np.array(C.SERVO_CTRL_RANGE)[:, None]), axis=0)
        bad = np.flatnonzero((lo < 0) | (hi > xl320.POSITION_MAX))
        if bad.size:
            i = int(bad[0])
            raise ValueError(f"{self.describe_index(i)}: the leg range {C.SERVO_CTRL_RANGE} rad maps to raw "
                             f"[{lo[i]:.1f}, {hi[i]:.1f}], outside the servo's [0, {xl320.POSITION_MAX}]; check its zero")
        if self.baudrate not in xl320.BAUD_CODES.values():
            raise ValueError(f"baudrate must be one of the XL-320's {sorted(xl320.BAUD_CODES.values())}, got {self.baudrate}")

    # --- naming -----------------------------------------------------------------------------------
    @property
    def n_servos(self) -> int:
        return len(self.ids)

    def module_leg(self, index: int) -> tuple[tuple[int, int], int]:
        """Module (ix, iy) and leg k of controller index ``index``."""
        return servo_place(index, self.rows)

    def describe_index(self, index: int, with_id: bool = True) -> str:
        """E.g. ``"servo id 14 (module (1, 1), leg 1)"``."""
        (ix, iy), leg = self.module_leg(index)
        where = f"module ({ix}, {iy}), leg {leg}"
        return f"servo id {int(self.ids[index])} ({where})" if with_id else where

    def describe_id(self, servo_id: int) -> str:
        """Description of a Dynamixel ID; IDs not in the map are named as such."""
        index = np.flatnonzero(self.ids == servo_id)
        return self.describe_index(int(index[0])) if index.size else f"servo id {servo_id} (not in the calibration)"

    # --- angle conversions ------------------------------------------------------------------------
    def theta_to_raw(self, theta: np.ndarray) -> np.ndarray:
        """Raw position (float, ..., n) of leg angles ``theta`` [rad] (..., n), unclamped."""
        return self.zero + self.direction * servo_calibration_deg(theta) / xl320.DEG_PER_UNIT

    def raw_to_theta(self, raw: np.ndarray) -> np.ndarray:
        """Leg angle [rad] (..., n) of raw positions (..., n)."""
        return servo_calibration_inverse(self.direction * (np.asarray(raw, float) - self.zero) * xl320.DEG_PER_UNIT)

    def command(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Goal positions for leg angles ``theta`` [rad] (..., n): clamped to the servo range.

        Returns ``(raw, clamped)``: integer raw positions in [0, 1023] of the angles clamped to
        :data:`~oripixel_gym.core.constants.SERVO_CTRL_RANGE`, and where a target had to be clamped.
        """
        theta = np.asarray(theta, float)
        lo, hi = C.SERVO_CTRL_RANGE
        safe = np.clip(np.nan_to_num(theta, nan=C.RETRACTED_LEG_ANGLE), lo, hi)
        raw = np.clip(np.rint(self.theta_to_raw(safe)), 0, xl320.POSITION_MAX).astype(np.int64)
        return raw, (safe != theta)

    # --- files ------------------------------------------------------------------------------------
    def to_dict(self) -> dict:
        servos = []
        for i in range(self.n_servos):
            (ix, iy), leg = self.module_leg(i)
            servos.append({"module": [ix, iy], "leg": leg, "id": int(self.ids[i]),
                           "zero": float(self.zero[i]), "direction": int(self.direction[i])})
        return {"format": FORMAT, "rows": self.rows, "cols": self.cols, "baudrate": self.baudrate,
                "pose_transform": {"translation": list(self.pose_transform.translation), "yaw": self.pose_transform.yaw},
                "servos": servos}

    def save(self, path: str | Path) -> Path:
        """Write the calibration as JSON, one servo per line."""
        spec = self.to_dict()
        servos = spec.pop("servos")
        head = json.dumps(spec, indent=1)[:-2]
        lines = ",\n  ".join(json.dumps(entry) for entry in servos)
        path = Path(path)
        path.write_text(f'{head},\n "servos": [\n  {lines}\n ]\n}}\n')
        return path

    @classmethod
    def from_dict(cls, spec: Any, source: str = "calibration") -> "Calibration":
        """The calibration of a parsed file; every error is a ``ValueError`` naming ``source`` and the field."""
        if not isinstance(spec, dict):
            raise ValueError(f"{source}: a calibration file holds one JSON object "
                             f'{{"format": {json.dumps(FORMAT)}, "rows": ..., "servos": [...]}}, got a {type(spec).__name__}')
        if spec.get("format") != FORMAT:
            raise ValueError(f"{source}: format must be {FORMAT!r}, got {spec.get('format')!r}")
        try:
            rows, cols = (check_setting(name, _field(spec, name, source)) for name in ("rows", "cols"))
        except ValueError as exc:
            raise ValueError(f"{source}: {exc}") from None
        n = LEGS_PER_MODULE * rows * cols
        ids, zero, direction = np.full(n, -1.0), np.zeros(n), np.zeros(n)
        seen = np.zeros(n, bool)
        servos = _field(spec, "servos", source)
        if not isinstance(servos, list):
            raise ValueError(f"{source}: servos must be a list of entries, got {type(servos).__name__}")
        for number, entry in enumerate(servos):
            where = f"{source}: servos[{number}]"
            if not isinstance(entry, dict):
                raise ValueError(f'{where} must be an object {{"module": [ix, iy], "leg": k, "id": ..., "zero": ..., '
                                 f'"direction": ...}}, got {entry!r}')
            module = _field(entry, "module", where)
            if not (isinstance(module, list) and len(module) == 2):
                raise ValueError(f"{where}: module must be [ix, iy], got {module!r}")
            ix, iy = (_json_integer(v, f"{where}: module") for v in module)
            leg = _json_integer(_field(entry, "leg", where), f"{where}: leg")
            if not (0 <= ix < cols and 0 <= iy < rows and 0 <= leg < LEGS_PER_MODULE):
                raise ValueError(f"{where} names module ({ix}, {iy}), leg {leg}, outside the {rows} x {cols} grid "
                                 f"(ix in [0, {cols - 1}], iy in [0, {rows - 1}], leg in [0, {LEGS_PER_MODULE - 1}])")
            i = servo_index(ix, iy, leg, rows)
            if seen[i]:
                raise ValueError(f"{source}: module ({ix}, {iy}), leg {leg} is listed twice")
            seen[i] = True
            place = f"{source}: module ({ix}, {iy}), leg {leg}"
            ids[i], zero[i], direction[i] = (_json_number(_field(entry, name, where), f"{place}: {name}")
                                             for name in ("id", "zero", "direction"))
        if not seen.all():
            (ix, iy), leg = servo_place(int(np.flatnonzero(~seen)[0]), rows)
            raise ValueError(f"{source}: no servo for module ({ix}, {iy}), leg {leg} ({int((~seen).sum())} missing)")
        pt = spec.get("pose_transform", {})
        if not isinstance(pt, dict):
            raise ValueError(f'{source}: pose_transform must be an object {{"translation": [x, y, z], "yaw": rad}}, '
                             f"got {pt!r}")
        translation = pt.get("translation", [0.0, 0.0, 0.0])
        if not isinstance(translation, list):
            raise ValueError(f"{source}: pose_transform translation must be [x, y, z] [m], got {translation!r}")
        baudrate = _json_integer(spec.get("baudrate", xl320.DEFAULT_BAUDRATE), f"{source}: baudrate")
        try:
            transform = PoseTransform(tuple(_json_number(v, "pose_transform translation") for v in translation),
                                      _json_number(pt.get("yaw", 0.0), "pose_transform yaw"))
            return cls(rows, cols, ids, zero, direction, baudrate, transform)
        except ValueError as exc:
            raise ValueError(f"{source}: {exc}") from None

    @classmethod
    def load(cls, path: str | Path) -> "Calibration":
        """The calibration of a JSON file; ``ValueError`` naming the file and the field if it is not one."""
        path = Path(path)
        try:
            spec = json.loads(path.read_text())
        except (OSError, ValueError, RecursionError) as exc:  # JSONDecodeError and UnicodeDecodeError are ValueErrors
            raise ValueError(f"cannot read calibration file {path}: {exc}") from exc
        return cls.from_dict(spec, str(path))

    @classmethod
    def default(cls, rows: int = C.GRID_ROWS, cols: int = C.GRID_COLS) -> "Calibration":
        """The default map: id = 3 k + leg + 1, zero at the servo centre (raw 512), direction +1."""
        n = LEGS_PER_MODULE * rows * cols
        return cls(rows, cols, np.arange(1, n + 1), np.full(n, DEFAULT_ZERO), np.ones(n, int))


def resolve_calibration(calibration: "str | Path | Calibration | None", rows: int, cols: int) -> Calibration:
    """The calibration of a ``rows x cols`` surface from a file, an object, or the default (None)."""
    if calibration is None:
        calib = Calibration.load(DEFAULT_CALIBRATION_PATH) if (rows, cols) == (C.GRID_ROWS, C.GRID_COLS) \
            else Calibration.default(rows, cols)
    elif isinstance(calibration, Calibration):
        calib = calibration
    else:
        calib = Calibration.load(calibration)
    if (calib.rows, calib.cols) != (rows, cols):
        raise ValueError(f"calibration is for a {calib.rows} x {calib.cols} surface, the env has {rows} x {cols} "
                         "(rows x cols)")
    return calib
