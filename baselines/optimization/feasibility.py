"""The IK workspace as the optimisers see it: a test of suggestions (:class:`Workspace`) and the
projection of ``--infeasible project``.

About 9 % of Table I's box keeps every module's CPG inside the IK workspace (fast x+: 6.5 %,
y+: 10.5 %, rotation: 2 %, uniform samples). Only the four parameters that shape the leg's path
decide it: the amplitudes ``h_amp``, ``psi_amp`` and the resting pose ``h_0``, ``psi_0``. The
frequency, phases and contact threshold never make a set infeasible on their own, and the
*anchor* (smallest amplitudes, ``h_0`` = 30 mm, ``psi_0`` = 0, the other parameters as suggested)
is inside the workspace for every task.

:func:`project` moves an infeasible suggestion along the straight line towards its anchor to the
feasible point nearest to it (bisection to 1/4096 of the segment); a feasible suggestion is left
as it is. The projection is deterministic, so a resumed run projects exactly as the first did.

:class:`Workspace` tests free-parameter values without simulating: :meth:`Workspace.contains` is the
env's own test (``cpg_feasible``, one cycle at 256 instants), :meth:`Workspace.violation` a
vectorised measure over many candidates at once (the fraction of the cycle's instants and roles
outside the workspace; 0 inside) that HEBO's constrained acquisition uses
(:mod:`baselines.optimization.workspace_hebo`). The phases of a cycle's instants do not depend on the
frequency, so neither does the measure.
"""

from __future__ import annotations

from typing import Any, Callable

import numpy as np

from oripixel_gym.core.config import TRIAL_PARTS, EnvConfig
from oripixel_gym.core.cpg import cpg_feasible
from oripixel_gym.core.kinematics import canfield_ik
from oripixel_gym.core.tasks import Role
from oripixel_gym.core.trial import TrialSettings

from .space import SearchSpace

# The anchor's values of the shape parameters (None: the parameter's lower bound).
ANCHOR: dict[str, float | None] = {"h_amp": None, "psi_amp": None, "h_0": 0.03, "psi_0": 0.0}
BISECTION_STEPS = 12


def task_roles(**env_kwargs: Any) -> tuple[Role, ...]:
    """The CPG roles of the task ``env_kwargs`` set up (what the workspace test runs over)."""
    return TrialSettings.from_config(EnvConfig.from_kwargs(TRIAL_PARTS, **env_kwargs)).task.plan.roles


def feasibility_check(**env_kwargs: Any) -> Callable[[np.ndarray], bool]:
    """``check(params)``: True if the 8 CPG parameters stay inside the IK workspace for the task of
    ``env_kwargs`` (the env's own test, no simulation)."""
    roles = task_roles(**env_kwargs)
    return lambda params: cpg_feasible(np.asarray(params, float), roles)


class Workspace:
    """The IK workspace of one task over a search space's free parameters.

    ``samples``: instants per cycle of :meth:`violation` (the exact test, :meth:`contains`, uses the env's 256).
    """

    def __init__(self, space: SearchSpace, roles: tuple[Role, ...], samples: int = 64):
        self.space, self.roles, self.samples = space, tuple(roles), int(samples)
        self._phase = 2.0 * np.pi * np.arange(self.samples) / self.samples
        self._azimuth = np.array([r.azimuth for r in self.roles])
        self._group = np.array([r.group for r in self.roles])

    @classmethod
    def for_env(cls, space: SearchSpace, **env_kwargs: Any) -> "Workspace":
        return cls(space, task_roles(**env_kwargs))

    def contains(self, free: np.ndarray) -> bool:
        """True if the CPG of ``free`` (free-parameter values) stays inside the workspace (the env's test)."""
        return cpg_feasible(self.space.to_params(free), self.roles)

    def violation(self, free: np.ndarray) -> np.ndarray:
        """Fraction (n,) of the cycle's instants and roles where the CPG of each row of ``free`` (n, dim)
        leaves the workspace: 0 inside (up to the sampling), up to 1."""
        rows = np.clip(np.atleast_2d(np.asarray(free, float)), self.space.low, self.space.high)
        p = {name: np.full((len(rows), 1, 1), value) for name, value in self.space.fixed.items()}
        p.update({name: rows[:, i, None, None] for i, name in enumerate(self.space.names)})
        phase = self._phase[None, :, None] + np.where(self._group == 1, p["phi"], 0.0)
        height = p["h_amp"] * np.sin(phase) + p["h_0"]
        inclination = p["psi_amp"] * np.sin(phase + p["sigma"]) + p["psi_0"]
        _, feasible = canfield_ik(height, inclination, self._azimuth[None, None, :])
        return 1.0 - feasible.mean(axis=(1, 2))


def anchor(space: SearchSpace, free: np.ndarray) -> np.ndarray:
    """``free`` (free-parameter values) with its shape parameters set to the anchor's."""
    out = np.array(free, float)
    for name, value in ANCHOR.items():
        if name in space.names:
            i = space.names.index(name)
            out[i] = space.low[i] if value is None else float(np.clip(value, space.low[i], space.high[i]))
    return out


def project(space: SearchSpace, free: np.ndarray, feasible: Callable[[np.ndarray], bool]) -> tuple[np.ndarray, bool]:
    """(values, moved): ``free`` if its CPG is feasible, else the feasible point on the segment
    from ``free`` to its :func:`anchor` nearest to ``free``. If the anchor itself is infeasible
    (never seen on the paper's surface) the suggestion is returned unchanged, to be scored J = 1."""
    free = np.clip(np.asarray(free, float), space.low, space.high)
    if feasible(space.to_params(free)):
        return free, False
    base = anchor(space, free)
    if not feasible(space.to_params(base)):
        return free, False
    lo, hi = 0.0, 1.0  # fraction of the way from the anchor to the suggestion: lo feasible, hi not
    for _ in range(BISECTION_STEPS):
        mid = 0.5 * (lo + hi)
        if feasible(space.to_params(base + mid * (free - base))):
            lo = mid
        else:
            hi = mid
    return base + lo * (free - base), True
