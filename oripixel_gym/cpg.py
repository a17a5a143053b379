"""The 8-parameter Central Pattern Generator (paper Eqs. 2-3) and the collective motion plans.

A parameter vector is ordered as :data:`PARAM_NAMES`:
``(h_amp [m], psi_amp [rad], f [Hz], h_0 [m], psi_0 [rad], sigma [rad], phi [rad], epsilon [-])``.

A motion plan turns the parameters into a few *roles* (a group phase and a tilt azimuth each) and
assigns every module a role from the object's pose. Every servo target of an episode is the IK
of the role targets, computed in one vectorised pass (:func:`role_leg_angles`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .constants import GRID_PITCH
from .kinematics import canfield_ik

PARAM_NAMES = ("h_amp", "psi_amp", "f", "h_0", "psi_0", "sigma", "phi", "epsilon")
PARAM_UNITS = ("m", "rad", "Hz", "m", "rad", "rad", "rad", "-")
N_PARAMS = len(PARAM_NAMES)

# Table I of the paper; sigma's interval is set by the direction (see SIGMA_INTERVALS).
PARAM_BOUNDS = {
    "h_amp": (0.005, 0.04),
    "psi_amp": (0.35, 0.79),
    "f": (0.1, 0.8),
    "h_0": (0.02, 0.04),
    "psi_0": (-0.26, 0.26),
    "sigma": (0.0, 2.0 * math.pi),
    "phi": (0.0, 2.0 * math.pi),
    "epsilon": (0.1, 0.5),
}
SIGMA_INTERVALS = {+1: (0.0, math.pi), -1: (math.pi, 2.0 * math.pi)}
SIGMA_HINT = (" (sigma's interval is set by the task's direction; oripixel_gym.PUBLISHED_TASK names the task "
              "each published parameter set drives)")

# Tilt azimuth in the kinematic frame that drives along each world axis (authors' convention).
AXIS_AZIMUTH = {"x": math.radians(150.0), "y": math.radians(60.0)}
# World direction (+1 / -1 along the axis) that sigma in [0, pi] drives in our model, measured with
# the published fast sets (see oripixel_gym.published): near the top of the height cycle the tilt
# swings back, and the plate centre, which leans with the tilt, carries the object against the
# tilt azimuth (world +Y for the Y azimuth, world -X for the X azimuth).
POSITIVE_SIGMA_DRIVES = {"x": +1, "y": -1}


def parameter_bounds(sigma_sign: int | None) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds of the 8 parameters; sigma restricted to its interval if a sign is given."""
    lo = np.array([PARAM_BOUNDS[n][0] for n in PARAM_NAMES])
    hi = np.array([PARAM_BOUNDS[n][1] for n in PARAM_NAMES])
    if sigma_sign is not None:
        lo[5], hi[5] = SIGMA_INTERVALS[sigma_sign]
    return lo, hi


def validate_params(params: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Check a parameter vector; raise ``ValueError`` naming the first bad parameter and its range."""
    arr = np.asarray(params, dtype=float).reshape(-1)
    if arr.shape != (N_PARAMS,):
        raise ValueError(f"action must have {N_PARAMS} parameters {PARAM_NAMES}, got shape {np.shape(params)}")
    for i, name in enumerate(PARAM_NAMES):
        value = arr[i]
        if not np.isfinite(value) or not (low[i] <= value <= high[i]):
            hint = SIGMA_HINT if name == "sigma" else ""
            raise ValueError(
                f"parameter {name} = {value!r} {PARAM_UNITS[i]} is outside its valid range "
                f"[{low[i]:.6g}, {high[i]:.6g}]{hint}"
            )
    return arr


def cpg_height_inclination(params: np.ndarray, t: np.ndarray, group_phase: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eqs. 2-3: top-plate height H [m] and inclination psi [rad] at times ``t`` [s].

    ``t`` and ``group_phase`` [rad] broadcast against each other.
    """
    h_amp, psi_amp, f, h_0, psi_0, sigma = params[:6]
    phase = 2.0 * math.pi * f * np.asarray(t)[..., None] + np.asarray(group_phase)
    return h_amp * np.sin(phase) + h_0, psi_amp * np.sin(phase + sigma) + psi_0


@dataclass(frozen=True)
class Role:
    """One CPG stream: modules in a role share group phase and tilt azimuth."""

    group: int  # 0: phase 0, 1: phase phi
    azimuth: float  # rad, kinematic frame


def direction_azimuth(axis: str, world_sign: int, sigma_sign: int) -> float:
    """Tilt azimuth that makes a CPG with sigma of ``sigma_sign`` drive ``world_sign`` along ``axis``."""
    base = AXIS_AZIMUTH[axis]
    flips = POSITIVE_SIGMA_DRIVES[axis] * sigma_sign != world_sign
    return base + math.pi if flips else base


class TranslationPlan:
    """Fig. 3(c): two checkerboard groups (phase 0 and phi) driving along one world axis."""

    def __init__(self, axis: str, world_sign: int):
        self.axis, self.world_sign = axis, world_sign
        self.sigma_sign = world_sign * POSITIVE_SIGMA_DRIVES[axis]
        azimuth = AXIS_AZIMUTH[axis]
        self.roles = (Role(0, azimuth), Role(1, azimuth))

    def assign_roles(self, grid_index: np.ndarray, module_xy: np.ndarray, object_xy: np.ndarray) -> np.ndarray:
        """Role of every module: 0 where ix + iy is even, 1 otherwise."""
        return grid_index.sum(axis=1) % 2


class RotationPlan:
    """Fig. 3(d): quadrants around the object drive tangentially, X pairs against Y pairs (phi = pi).

    Clockwise (seen from above): top-left +X, bottom-right -X (group 0), top-right -Y,
    bottom-left +Y (group 1). Counter-clockwise reverses every direction. Modules within a
    quarter pitch of the object's centre lines sit between quadrants and stay at rest.
    """

    sigma_sign = +1

    def __init__(self, sense: int, dead_band: float = GRID_PITCH / 4.0):
        self.sense, self.dead_band = sense, dead_band  # sense: -1 clockwise, +1 counter-clockwise
        cw = sense < 0
        s = 1 if cw else -1
        self.roles = (
            Role(0, direction_azimuth("x", +s, +1)),  # top-left
            Role(0, direction_azimuth("x", -s, +1)),  # bottom-right
            Role(1, direction_azimuth("y", -s, +1)),  # top-right
            Role(1, direction_azimuth("y", +s, +1)),  # bottom-left
        )

    def assign_roles(self, grid_index: np.ndarray, module_xy: np.ndarray, object_xy: np.ndarray) -> np.ndarray:
        """Role of every module by its quadrant around the object's centre; -1 on a centre line."""
        d = module_xy - object_xy
        right, up = d[:, 0] > 0.0, d[:, 1] > 0.0
        role = np.where(up, np.where(right, 2, 0), np.where(right, 1, 3))
        on_line = (np.abs(d[:, 0]) < self.dead_band) | (np.abs(d[:, 1]) < self.dead_band)
        return np.where(on_line, -1, role)


def role_leg_angles(params: np.ndarray, roles: tuple[Role, ...], t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Leg angles [rad] of every role at times ``t``: shape (len(t), n_roles, 3), and feasibility (len(t), n_roles)."""
    group_phase = np.array([0.0 if r.group == 0 else params[6] for r in roles])
    azimuth = np.array([r.azimuth for r in roles])
    height, inclination = cpg_height_inclination(params, t, group_phase)
    return canfield_ik(height, inclination, azimuth)


def cpg_feasible(params: np.ndarray, roles: tuple[Role, ...], samples_per_cycle: int = 256) -> bool:
    """True if every role's CPG stays inside the IK workspace over one full cycle (no simulation)."""
    period = 1.0 / params[2]
    t = np.linspace(0.0, period, samples_per_cycle, endpoint=False)
    _, feasible = role_leg_angles(params, roles, t)
    return bool(feasible.all())
