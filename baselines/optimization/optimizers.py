"""CMA-ES, random search, and :func:`make_optimizer`, the factory of every optimiser.

All share the ask/tell interface of :class:`baselines.optimization.optimizer_base.Optimizer`; HEBO lives in
:mod:`baselines.optimization.hebo_agent` (imported on demand: it loads torch).

Determinism: for a given seed, the proposals depend only on what was observed, never on the
global random state of the process: HEBO reseeds numpy and torch for each batch from
``(seed, batch number)`` and puts the global state back afterwards, CMA-ES runs on its own
:class:`PrivateNumpyStream`, and random search draws evaluation ``i`` from
``numpy.random.default_rng([seed, i])``.
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

import numpy as np

from .optimizer_base import Optimizer
from .space import SearchSpace

OPTIMIZER_NAMES = ("hebo", "cmaes", "random")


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


class PrivateNumpyStream:
    """A random stream of its own for code that draws from the global ``numpy.random`` (as ``cma`` does).

    Inside :meth:`active` the global state is this stream's; on leaving, the stream keeps where it
    got to and the process's global state is put back as it was.
    """

    def __init__(self, seed: int):
        self._state = np.random.RandomState(seed).get_state()

    @contextmanager
    def active(self) -> Iterator[None]:
        """Run a block on this stream, leaving the process's global random state untouched."""
        outside = np.random.get_state()
        np.random.set_state(self._state)
        try:
            yield
        finally:
            self._state = np.random.get_state()
            np.random.set_state(outside)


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

    def restore(self, told, asked, state) -> None:
        """Replay: ask each generation again (same stream, same population), tell the journaled costs."""
        for coords, costs in told:
            self.ask(len(coords))
            self.tell(coords, costs)
        if asked is not None:
            self.ask(len(asked))


def make_optimizer(name: str, space: SearchSpace, seed: int, batch: int) -> Optimizer:
    """The optimiser called ``name`` (one of :data:`OPTIMIZER_NAMES`)."""
    if name == "hebo":
        from .hebo_agent import HEBOAgent

        return HEBOAgent(space, seed, batch)
    if name == "cmaes":
        return CMAES(space, seed, batch)
    if name == "random":
        return RandomSearch(space, seed, batch)
    raise ValueError(f"optimizer must be one of {OPTIMIZER_NAMES}, got {name!r}")
