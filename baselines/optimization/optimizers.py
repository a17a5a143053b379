"""CMA-ES, random search, and :func:`make_optimizer`, the factory of every optimiser.

All share the ask/tell interface of :class:`baselines.optimization.optimizer_base.Optimizer`; HEBO lives in
:mod:`baselines.optimization.hebo_agent` (the paper's), :mod:`baselines.optimization.workspace_hebo`
(HEBO inside the IK workspace, asking ahead) and :mod:`baselines.optimization.portfolio` (that HEBO,
then CMA-ES from its best), each imported on demand (they load torch).

Determinism: for a given seed, the proposals depend only on what was observed, never on the
global random state of the process: HEBO reseeds numpy and torch for each batch from
``(seed, batch number)`` and puts the global state back afterwards, CMA-ES runs on its own
:class:`PrivateNumpyStream`, and random search draws evaluation ``i`` from
``numpy.random.default_rng([seed, i])``. The HEBO optimisers that ask ahead are told and asked in
an order fixed by the run's layout, not by which simulation finishes first, so the journal of a
seed does not depend on timing either.
"""

from __future__ import annotations

import numpy as np

from .feasibility import Workspace
from .optimizer_base import Optimizer, PrivateNumpyStream
from .space import SearchSpace

OPTIMIZER_NAMES = ("hebo", "cmaes", "random", "hebo-feasible", "hebo-cmaes")
HEBO_OPTIMIZERS = ("hebo", "hebo-feasible", "hebo-cmaes")  # those with an initial design (``initial``)
WORKSPACE_OPTIMIZERS = ("hebo-feasible", "hebo-cmaes")  # those that keep their suggestions in the IK workspace
DEFAULT_INITIAL = 50  # hebo-feasible, hebo-cmaes: the paper's 50 random initial samples
DEFAULT_HANDOVER = 300  # hebo-cmaes: suggestions HEBO makes before CMA-ES takes over


class RandomSearch(Optimizer):
    """Uniform random search: evaluation ``i`` is drawn from ``default_rng([seed, i])``.

    Proposals therefore do not depend on the batch size, and resuming skips the draws already
    journaled by counting them.
    """

    name = "random"

    def __init__(self, space: SearchSpace, seed: int, batch: int):
        super().__init__(space, seed, batch)
        self._drawn = 0

    def ask(self, n: int) -> np.ndarray:
        span = self.space.high - self.space.low
        rows = [self.space.low + np.random.default_rng([self.seed, self._drawn + j]).random(self.space.dim) * span
                for j in range(n)]
        self._drawn += n
        return np.array(rows, dtype=float).reshape(n, self.space.dim)

    def tell(self, coords: np.ndarray, costs: np.ndarray) -> None:
        """Random search learns nothing."""

    def restore(self, told, asked, state) -> None:
        self._drawn = sum(len(c) for c, _ in told) + (0 if asked is None else len(asked))


class CMAES(Optimizer):
    """CMA-ES (the ``cma`` package) in the unit cube mapped linearly onto the search space.

    Population size = batch size, start at the centre of the box with step size ``sigma0``
    (fraction of each parameter's range). A final batch cut short by the budget is evaluated but
    not told (CMA-ES updates only on full populations, and the run ends there). ``cma`` draws
    from ``numpy.random``; it runs on its own :class:`PrivateNumpyStream`, seeded with ``seed + 1``
    (``cma`` treats a seed of 0 as "seed from the clock").
    """

    name = "cmaes"

    def __init__(self, space: SearchSpace, seed: int, batch: int, sigma0: float = 0.25):
        super().__init__(space, seed, batch)
        import cma

        if batch < 2:
            raise ValueError(f"cmaes needs batch >= 2 (its population size), got {batch}")
        if not 0.0 < sigma0 <= 1.0:
            raise ValueError(f"sigma0 must be in (0, 1] (fraction of each range), got {sigma0}")
        self._stream = PrivateNumpyStream(self.seed + 1)
        options = {"bounds": [0.0, 1.0], "seed": self.seed + 1, "popsize": self.batch, "verbose": -9,
                   "verb_disp": 0, "verb_log": 0}
        with self._stream.active():
            self._es = cma.CMAEvolutionStrategy(np.full(space.dim, 0.5), sigma0, options)

    def ask(self, n: int) -> np.ndarray:
        if not 1 <= n <= self.batch:
            raise ValueError(f"cmaes asks 1..{self.batch} points per batch, got {n}")
        with self._stream.active():
            population = self._es.ask()
        return np.array(population[:n], dtype=float)

    def tell(self, coords: np.ndarray, costs: np.ndarray) -> None:
        if len(coords) < self.batch:
            return  # the budget cut the last population short; no generation follows
        with self._stream.active():
            self._es.tell([np.asarray(c, float) for c in coords], [float(c) for c in costs])

    def decode(self, coords: np.ndarray) -> np.ndarray:
        unit = np.clip(np.asarray(coords, float), 0.0, 1.0)
        return self.space.low + unit * (self.space.high - self.space.low)

    def encode(self, values: np.ndarray) -> np.ndarray:
        values = np.clip(np.asarray(values, float), self.space.low, self.space.high)
        return (values - self.space.low) / (self.space.high - self.space.low)

    def warm(self, coords: np.ndarray, costs: np.ndarray) -> None:
        """Start the search at the best of these points instead of the box's centre (before the first ask)."""
        import cma

        best = np.clip(np.asarray(coords, float)[int(np.argmin(costs))], 0.0, 1.0)
        with self._stream.active():
            self._es = cma.CMAEvolutionStrategy(best, self._es.sigma0, self._es.opts)

    def restore(self, told, asked, state) -> None:
        """Replay: ask each generation again (same stream, same population), tell the journaled costs."""
        for coords, costs in told:
            self.ask(len(coords))
            self.tell(coords, costs)
        if asked is not None:
            self.ask(len(asked))


def make_optimizer(name: str, space: SearchSpace, seed: int, batch: int, *, initial: int | None = None,
                   handover: int | None = None, workspace: Workspace | None = None) -> Optimizer:
    """The optimiser called ``name`` (one of :data:`OPTIMIZER_NAMES`).

    ``initial``: the HEBO optimisers' initial design (default: hebo HEBO's own, the others
    :data:`DEFAULT_INITIAL`); ``handover``: hebo-cmaes's HEBO suggestions (default
    :data:`DEFAULT_HANDOVER`); ``workspace``: the task's IK workspace, which hebo-feasible and
    hebo-cmaes need.
    """
    if name in WORKSPACE_OPTIMIZERS and workspace is None:
        raise ValueError(f"optimizer {name} needs the task's IK workspace (workspace=...)")
    if name == "hebo":
        from .hebo_agent import HEBOAgent

        return HEBOAgent(space, seed, batch, rand_sample=initial)
    if name == "hebo-feasible":
        from .workspace_hebo import WorkspaceHEBO

        return WorkspaceHEBO(space, seed, batch, workspace, DEFAULT_INITIAL if initial is None else initial)
    if name == "hebo-cmaes":
        from .portfolio import HEBOThenCMAES

        return HEBOThenCMAES(space, seed, batch, workspace, DEFAULT_INITIAL if initial is None else initial,
                             DEFAULT_HANDOVER if handover is None else handover)
    if name == "cmaes":
        return CMAES(space, seed, batch)
    if name == "random":
        return RandomSearch(space, seed, batch)
    raise ValueError(f"optimizer must be one of {OPTIMIZER_NAMES}, got {name!r}")
