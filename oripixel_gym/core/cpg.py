"""The 8-parameter Central Pattern Generator (paper Eqs. 2-3).

A parameter vector is ordered as :class:`CPGParams` (and :data:`PARAM_NAMES`):
``(h_amp [m], psi_amp [rad], f [Hz], h_0 [m], psi_0 [rad], sigma [rad], phi [rad], epsilon [-])``.

A motion plan (:mod:`oripixel_gym.core.tasks`) turns the parameters into a few *roles* (a group phase
and a tilt azimuth each). Every servo target of an episode is the IK of the role targets,
computed in one vectorised pass (:func:`role_leg_angles`).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, NamedTuple, Sequence

import numpy as np

from .kinematics import canfield_ik

if TYPE_CHECKING:
    from .tasks import Role


class CPGParams(NamedTuple):
    """The 8 CPG parameters by name (the action is the same numbers as a ``Box(8,)`` vector)."""

    h_amp: float  # m, height amplitude
    psi_amp: float  # rad, inclination amplitude
    f: float  # Hz
    h_0: float  # m, resting height
    psi_0: float  # rad, resting inclination
    sigma: float  # rad, height-inclination phase
    phi: float  # rad, inter-group phase
    epsilon: float  # contact ratio that activates a module

    @classmethod
    def from_vector(cls, params: Sequence[float] | np.ndarray) -> "CPGParams":
        return cls(*(float(v) for v in np.asarray(params, float).reshape(len(cls._fields))))

    def as_array(self) -> np.ndarray:
        return np.array(self, dtype=float)


PARAM_NAMES = CPGParams._fields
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

def parameter_bounds(sigma_sign: int | None) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds of the 8 parameters; sigma restricted to its interval if a sign is given."""
    bounds = dict(PARAM_BOUNDS)
    if sigma_sign is not None:
        bounds["sigma"] = SIGMA_INTERVALS[sigma_sign]
    return np.array([bounds[n][0] for n in PARAM_NAMES]), np.array([bounds[n][1] for n in PARAM_NAMES])


# Rounding a bound may not make an action invalid: values this close outside a bound (relative to
# the bound's magnitude; a float32 cast moves a value by up to 6e-8 of it, an affine rescaling by
# a few float64 ulps) are clipped onto it.
BOUND_TOLERANCE = 1e-6


def validate_params(params: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Check a parameter vector; raise ``ValueError`` naming the first bad parameter and its range.

    A value outside its range by rounding noise only (:data:`BOUND_TOLERANCE`) is clipped onto the bound.
    """
    arr = np.asarray(params, dtype=float).reshape(-1)
    if arr.shape != (N_PARAMS,):
        raise ValueError(f"action must have {N_PARAMS} parameters {PARAM_NAMES}, got shape {np.shape(params)}")
    slack = BOUND_TOLERANCE * np.maximum(np.maximum(np.abs(low), np.abs(high)), 1e-3)
    for i, name in enumerate(PARAM_NAMES):
        value = arr[i]
        if not np.isfinite(value) or not (low[i] - slack[i] <= value <= high[i] + slack[i]):
            hint = SIGMA_HINT if name == "sigma" else ""
            raise ValueError(
                f"parameter {name} = {value!r} {PARAM_UNITS[i]} is outside its valid range "
                f"[{low[i]:.6g}, {high[i]:.6g}]{hint}"
            )
    return np.clip(arr, low, high)


def cpg_height_inclination(params: np.ndarray, t: np.ndarray, group_phase: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eqs. 2-3: top-plate height H [m] and inclination psi [rad] at times ``t`` [s].

    ``t`` and ``group_phase`` [rad] broadcast against each other.
    """
    p = CPGParams.from_vector(params)
    phase = 2.0 * math.pi * p.f * np.asarray(t)[..., None] + np.asarray(group_phase)
    return p.h_amp * np.sin(phase) + p.h_0, p.psi_amp * np.sin(phase + p.sigma) + p.psi_0


def group_phases(params: np.ndarray, roles: Sequence[Role]) -> np.ndarray:
    """Phase offset (n_roles,) [rad] of every role's group: 0 for group 0, the inter-group phase phi for group 1."""
    phi = CPGParams.from_vector(params).phi
    return np.array([0.0 if r.group == 0 else phi for r in roles])


def role_leg_angles(params: np.ndarray, roles: Sequence[Role], t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Leg angles [rad] of every role at times ``t``: shape (len(t), n_roles, 3), and feasibility (len(t), n_roles)."""
    azimuth = np.array([r.azimuth for r in roles])
    height, inclination = cpg_height_inclination(params, t, group_phases(params, roles))
    return canfield_ik(height, inclination, azimuth)


def cpg_feasible(params: np.ndarray, roles: Sequence[Role], samples_per_cycle: int = 256) -> bool:
    """True if every role's CPG stays inside the IK workspace over one full cycle (no simulation)."""
    period = 1.0 / CPGParams.from_vector(params).f
    t = np.linspace(0.0, period, samples_per_cycle, endpoint=False)
    _, feasible = role_leg_angles(params, roles, t)
    return bool(feasible.all())
