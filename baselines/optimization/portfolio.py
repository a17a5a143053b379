"""HEBO for the first suggestions, then CMA-ES from the best so far (``hebo-cmaes``).

A portfolio for a run with a time limit: the GP model finds the promising region in a few hundred
trials but its suggestion step grows with the data (seconds a batch), while CMA-ES asks in
microseconds and refines a good point with every core busy. So:

1. :class:`~baselines.optimization.workspace_hebo.WorkspaceHEBO` (the paper's 50-point initial design,
   the constrained acquisition, asking ahead) makes the first ``handover`` suggestions;
2. then a local CMA-ES (:class:`LocalCMAES`) starts at the best point told so far (warm-start sets
   included) with step :data:`LOCAL_SIGMA` of each parameter's range, population = batch, and
   resamples a candidate outside the IK workspace (up to :data:`RESAMPLES` times) before it is
   suggested; when it converges (step below :data:`LOCAL_TOLX`, or no better point in
   :data:`STALL_GENERATIONS` generations, or ``cma``'s own criteria) it restarts at the best point
   so far, alternately with :data:`LOCAL_SIGMA` and four times it, on a stream of its own.

The handover is a number of suggestions, not a time, so a seed gives the same journal on any
machine: the time limit only decides where the run stops. Batches are told in the order they were
asked; the last HEBO batch is told before CMA-ES asks, so CMA-ES never asks ahead.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from .feasibility import Workspace
from .optimizer_base import Optimizer, PrivateNumpyStream, derived_seed
from .space import SearchSpace
from .workspace_hebo import WorkspaceHEBO

LOCAL_SIGMA = 0.05  # CMA-ES's first step, as a fraction of each parameter's range
LOCAL_TOLX = 1e-3  # a restart when the step falls below this fraction of the ranges
STALL_GENERATIONS = 25  # a restart after this many generations without a better point
RESAMPLES = 100  # draws per candidate to find one inside the IK workspace


class LocalCMAES:
    """CMA-ES in the unit cube (mapped linearly onto ``space``) from ``x0`` with step ``sigma0``,
    population ``popsize``, candidates resampled into ``workspace``; draws from a stream seeded with ``seed``."""

    def __init__(self, space: SearchSpace, workspace: Workspace, x0: np.ndarray, sigma0: float, popsize: int,
                 seed: int):
        import cma

        self.space, self.workspace = space, workspace
        self._stream = PrivateNumpyStream(seed)
        options = {"bounds": [0.0, 1.0], "seed": seed, "popsize": popsize, "verbose": -9, "verb_disp": 0,
                   "verb_log": 0}
        with self._stream.active():
            self.es = cma.CMAEvolutionStrategy(np.clip(x0, 0.0, 1.0), sigma0, options)
        self.best = np.inf
        self.stalled = 0

    def ask(self, n: int) -> np.ndarray:
        """A population (its first ``n`` members), each inside the workspace unless :data:`RESAMPLES`
        draws found none."""
        with self._stream.active():
            population = [np.asarray(x, float) for x in self.es.ask()]
            for j, x in enumerate(population):
                tries = 0
                while tries < RESAMPLES and not self.workspace.contains(self._free(x)):
                    x = np.asarray(self.es.ask(1)[0], float)
                    tries += 1
                population[j] = x
        return np.array(population[:n])

    def _free(self, unit: np.ndarray) -> np.ndarray:
        return self.space.low + np.clip(unit, 0.0, 1.0) * (self.space.high - self.space.low)

    def tell(self, coords: np.ndarray, costs: np.ndarray) -> None:
        """Update on a full population (a shorter one, cut by the budget, ends the run untold)."""
        if len(coords) < self.es.popsize:
            return
        with self._stream.active():
            self.es.tell([np.asarray(c, float) for c in coords], [float(c) for c in costs])
        better = float(np.min(costs)) < self.best
        self.best = min(self.best, float(np.min(costs)))
        self.stalled = 0 if better else self.stalled + 1

    @property
    def converged(self) -> bool:
        return (bool(self.es.stop()) or self.stalled >= STALL_GENERATIONS
                or self.es.sigma * float(np.max(self.es.sm.variances) ** 0.5) < LOCAL_TOLX)


class HEBOThenCMAES(Optimizer):
    """``hebo-feasible`` for the first ``handover`` suggestions, then restarted local CMA-ES.

    Coordinates are the free parameters in the env's units throughout (CMA-ES's unit cube is
    mapped on and off inside).
    """

    name = "hebo-cmaes"

    def __init__(self, space: SearchSpace, seed: int, batch: int, workspace: Workspace, initial: int,
                 handover: int):
        super().__init__(space, seed, batch)
        if batch < 2:
            raise ValueError(f"hebo-cmaes needs batch >= 2 (CMA-ES's population size), got {batch}")
        self.workspace, self.handover = workspace, int(handover)
        self.hebo = WorkspaceHEBO(space, seed, batch, workspace, initial)
        self.local: LocalCMAES | None = None
        self._restarts = 0
        self._hebo_told = 0  # suggestions of HEBO's told so far (its batches come first, in order)
        self._best: tuple[float, np.ndarray] | None = None

    @property
    def in_hebo_phase(self) -> bool:
        """True while HEBO makes the suggestions (fewer than ``handover`` so far)."""
        return self.hebo.suggested < self.handover

    def asks_ahead(self) -> bool:
        return self.in_hebo_phase

    def ask(self, n: int, pending: np.ndarray | None = None) -> np.ndarray:
        if self.in_hebo_phase:
            return self.hebo.ask(n, pending)
        if self.local is None or self.local.converged:
            self._start_local()
        return self._from_unit(self.local.ask(n))

    def _start_local(self) -> None:
        """A CMA-ES at the best point told so far, every other restart with a four times wider step."""
        if self._best is None:
            raise RuntimeError("hebo-cmaes: CMA-ES starts at the best point told, and none was")
        sigma = LOCAL_SIGMA * (4.0 if self._restarts % 2 else 1.0)
        self.local = LocalCMAES(self.space, self.workspace, self._to_unit(self._best[1]), sigma, self.batch,
                                derived_seed(self.seed, 1 << 20, self._restarts))
        self._restarts += 1

    def _to_unit(self, free: np.ndarray) -> np.ndarray:
        return (np.asarray(free, float) - self.space.low) / (self.space.high - self.space.low)

    def _from_unit(self, unit: np.ndarray) -> np.ndarray:
        return self.space.low + np.clip(unit, 0.0, 1.0) * (self.space.high - self.space.low)

    def _observe(self, coords: np.ndarray, costs: np.ndarray) -> None:
        j = int(np.argmin(costs))
        if self._best is None or costs[j] < self._best[0]:
            self._best = (float(costs[j]), np.asarray(coords[j], float).copy())

    def tell(self, coords: np.ndarray, costs: np.ndarray) -> None:
        coords, costs = np.asarray(coords, float), np.asarray(costs, float).reshape(-1)
        self._observe(coords, costs)
        if self._hebo_told < self.hebo.suggested:
            self._hebo_told += len(coords)
            self.hebo.tell(coords, costs)
        else:
            self.local.tell(self._to_unit(coords), costs)

    def warm(self, coords: np.ndarray, costs: np.ndarray) -> None:
        coords, costs = np.asarray(coords, float), np.asarray(costs, float).reshape(-1)
        self._observe(coords, costs)
        self.hebo.warm(coords, costs)

    def state(self) -> dict[str, Any]:
        return {"hebo": self.hebo.state()}

    def restore(self, told: Sequence[tuple[np.ndarray, np.ndarray]], asked: np.ndarray | None,
                state: dict[str, Any]) -> None:
        """HEBO's counters from ``state``; HEBO's batches told again; CMA-ES's generations asked and told
        again on their streams (and its pending one asked again)."""
        self.hebo.restore([], None, state["hebo"])
        for coords, costs in told:
            if self._hebo_told >= self.hebo.suggested:
                self.ask(len(coords))
            self.tell(coords, costs)
        if asked is not None and not self.in_hebo_phase and self._hebo_told >= self.hebo.suggested:
            self.ask(len(asked))
