"""Simulation health: a trial that went non-physical is reported, never scored.

Every simulated trial is checked against physical bounds of this surface: MuJoCo's own warnings
(a bad qacc, an automatic reset), non-finite state, the object's speed, rise and penetration
into the plates, the violation of the welds that close every linkage, and a settle that did not
settle where the object was put. The bounds sit about twice above what the published sets and
random feasible sets reach under the paper preset (measured over the published sets and 18
random sets, 5 s trials: peak object speed 0.35 m/s, rise 20.5 mm, penetration 0.8 mm, weld
error 0.052; docs/reproduction.md#simulation-health-limits), and far below what an exploding
simulation does (metres per second, tens of centimetres).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..core.geometry import top_plate_rest_z


@dataclass(frozen=True)
class HealthLimits:
    """Physical bounds a healthy trial stays within."""

    max_object_speed: float = 0.6  # m/s, object centre speed over SPEED_WINDOW
    max_rise: float = 0.03  # m, object centre above its settled height
    max_penetration: float = 0.005  # m, deepest contact between the object and a plate (an edge tipping over: 4 mm)
    max_weld_error: float = 0.1  # weld constraint violation (m and rad; MuJoCo's efc_pos of the welds)
    settle_xy_tolerance: float = 0.01  # m, settled centre from where the object was put
    settle_z_tolerance: float = 0.005  # m, settled centre from resting on the rest-pose plates
    settle_yaw_tolerance: float = 0.05  # rad


LIMITS = HealthLimits()
SPEED_WINDOW = 0.01  # s, object speed is measured over windows this long (contact jitter averages out)


def warning_counts(data: mujoco.MjData) -> np.ndarray:
    """MuJoCo's warning counters (one per ``mjtWarning``)."""
    return data.warning.number.astype(np.int64)


def warning_problem(before: np.ndarray, after: np.ndarray) -> str | None:
    """The MuJoCo warnings raised between two counter readings, named, or None."""
    raised = np.flatnonzero(after > before)
    if raised.size == 0:
        return None
    names = [mujoco.mjtWarning(int(i)).name.removeprefix("mjWARN_") for i in raised]
    return "MuJoCo warning(s) " + ", ".join(names) + " (the physics diverged)"


class ConstraintMonitor:
    """Deepest penetration and largest weld violation seen at the control ticks of a trial."""

    def __init__(self):
        self.max_penetration = 0.0
        self.max_weld_error = 0.0

    @staticmethod
    def read(data: mujoco.MjData) -> tuple[float | None, float | None]:
        """The deepest penetration [m] and the largest weld violation now (None: no contact, no weld)."""
        return (float(-data.contact.dist[:data.ncon].min()) if data.ncon else None,
                float(np.abs(data.efc_pos[:data.ne]).max()) if data.ne else None)

    def fold(self, reading: tuple[float | None, float | None]) -> None:
        """Take a :meth:`read` into the maxima."""
        penetration, weld_error = reading
        if penetration is not None:
            self.max_penetration = max(self.max_penetration, penetration)
        if weld_error is not None:
            self.max_weld_error = max(self.max_weld_error, weld_error)

    def observe(self, data: mujoco.MjData) -> None:
        self.fold(self.read(data))


@dataclass(frozen=True)
class TrialHealth:
    """What a trial's physics did, against :class:`HealthLimits` (``info["health"]``)."""

    max_object_speed: float  # m/s over SPEED_WINDOW
    max_rise: float  # m above the settled height
    max_penetration: float  # m
    max_weld_error: float  # m / rad
    finite: bool
    warnings: str | None  # MuJoCo warnings raised during the trial, named
    settle: str | None  # why the settle is not healthy

    @classmethod
    def measure(cls, pos: np.ndarray, quat: np.ndarray, start_z: float, dt: float, constraints: ConstraintMonitor,
                warnings: str | None, settle: str | None) -> "TrialHealth":
        """The figures of the poses ``pos`` / ``quat`` (one per physics step ``dt`` [s]; the caller
        leaves out what follows the object leaving the surface, a fall that is physics)."""
        finite = bool(np.isfinite(pos).all() and np.isfinite(quat).all())
        stride = max(1, int(round(SPEED_WINDOW / dt)))
        samples = pos[::stride]
        speed = float(np.linalg.norm(np.diff(samples, axis=0), axis=1).max() / (stride * dt)) if len(samples) > 1 else 0.0
        rise = float(pos[:, 2].max() - start_z) if len(pos) else 0.0
        return cls(speed, rise, constraints.max_penetration, constraints.max_weld_error, finite, warnings, settle)

    def problem(self, limits: HealthLimits = LIMITS) -> str | None:
        """Why this trial is not healthy, or None."""
        if self.settle is not None:
            return f"settle: {self.settle}"
        if self.warnings is not None:
            return self.warnings
        if not self.finite:
            return "non-finite object pose (the physics diverged)"
        if not self.max_object_speed <= limits.max_object_speed:
            return f"object moved at {self.max_object_speed:.3g} m/s (limit {limits.max_object_speed:g} m/s)"
        if not self.max_rise <= limits.max_rise:
            return (f"object rose {self.max_rise * 1e3:.0f} mm above its settled height "
                    f"(limit {limits.max_rise * 1e3:.0f} mm)")
        if not self.max_penetration <= limits.max_penetration:
            return (f"object penetrates a plate by {self.max_penetration * 1e3:.1f} mm "
                    f"(limit {limits.max_penetration * 1e3:.1f} mm)")
        if not self.max_weld_error <= limits.max_weld_error:
            return f"linkage welds violated by {self.max_weld_error:.3g} (limit {limits.max_weld_error:g})"
        return None

    def figures(self) -> dict[str, float]:
        return {"max_object_speed": self.max_object_speed, "max_rise": self.max_rise,
                "max_penetration": self.max_penetration, "max_weld_error": self.max_weld_error}


def settle_problem(pos: np.ndarray, yaw: float, start_xy: tuple[float, float], start_yaw: float,
                   object_height: float, limits: HealthLimits = LIMITS) -> str | None:
    """A settle that did not leave the object resting level where it was put."""
    if not np.isfinite(pos).all():
        return "non-finite object pose after the settle"
    off = float(np.hypot(pos[0] - start_xy[0], pos[1] - start_xy[1]))
    if off > limits.settle_xy_tolerance:
        return f"the settle moved the object {off * 1e3:.1f} mm from its start (limit {limits.settle_xy_tolerance * 1e3:.0f} mm)"
    dz = float(pos[2] - (top_plate_rest_z() + object_height / 2.0))
    if abs(dz) > limits.settle_z_tolerance:
        return (f"the settled object is {dz * 1e3:+.1f} mm from resting on the plates "
                f"(limit {limits.settle_z_tolerance * 1e3:.0f} mm)")
    turn = abs(float(np.angle(np.exp(1j * (yaw - start_yaw)))))
    if turn > limits.settle_yaw_tolerance:
        return f"the settle turned the object by {turn:.3f} rad (limit {limits.settle_yaw_tolerance} rad)"
    return None
