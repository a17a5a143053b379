"""Black-box optimisers behind one batch ask/tell interface: HEBO, CMA-ES and random search.

Every optimiser *minimises* the cost J = -reward of the paper's Eq. 4 over a
:class:`~baselines.space.SearchSpace`. It works in its own coordinates (``coords``: physical
units for HEBO and random search, the unit cube for CMA-ES) and :meth:`Optimizer.decode` turns
them into free-parameter values. The journal stores the coordinates as asked, so a resumed run
can hand an optimiser exactly the numbers it produced (see :meth:`Optimizer.restore`).

Determinism: for a given seed, the proposals depend only on what was observed, never on the
global random state of the process: HEBO reseeds numpy and torch for each batch from
``(seed, batch number)`` and puts the global state back afterwards, CMA-ES runs on a private
numpy stream, and random search draws evaluation ``i`` from ``numpy.random.default_rng([seed, i])``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from contextlib import contextmanager
from typing import Any, ClassVar, Iterator, Sequence

import numpy as np

from .space import SearchSpace

OPTIMIZER_NAMES = ("hebo", "cmaes", "random")


def derived_seed(*keys: int) -> int:
    """A 32-bit seed derived from integer keys (e.g. the run seed and a batch number)."""
    return int(np.random.SeedSequence([int(k) for k in keys]).generate_state(1)[0])


class Optimizer(ABC):
    """A batch black-box minimiser of J over ``space``.

    Protocol: ``coords = ask(n)``; evaluate ``decode(coords)``; ``tell(coords, costs)``. One batch
    is asked, then told, before the next is asked.
    """

    name: ClassVar[str]

    def __init__(self, space: SearchSpace, seed: int, batch: int):
        if batch < 1:
            raise ValueError(f"batch must be >= 1, got {batch}")
        self.space, self.seed, self.batch = space, int(seed), int(batch)

    @abstractmethod
    def ask(self, n: int) -> np.ndarray:
        """``n`` (<= ``batch``) new points, shape (n, d), in the optimiser's coordinates."""

    @abstractmethod
    def tell(self, coords: np.ndarray, costs: np.ndarray) -> None:
        """Observe the costs J (shape (n,)) of the points ``coords`` returned by the last ``ask``."""

    def decode(self, coords: np.ndarray) -> np.ndarray:
        """Free-parameter values (n, space.dim) in the env's units of optimiser coordinates."""
        return np.clip(np.asarray(coords, float), self.space.low, self.space.high)

    def state(self) -> dict[str, Any]:
        """JSON-serialisable state right after an ``ask`` that the observations alone do not give."""
        return {}

    @abstractmethod
    def restore(self, told: Sequence[tuple[np.ndarray, np.ndarray]], asked: np.ndarray | None,
                state: dict[str, Any]) -> None:
        """Bring a fresh optimiser to where the interrupted one was.

        ``told``: the (coords, costs) of every batch asked and told, in order; ``asked``: the
        coords of a last batch asked but not told yet (None if there is none); ``state``: what
        :meth:`state` returned right after the last ``ask``.
        """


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


@contextmanager
def private_numpy_stream(holder: "CMAES") -> Iterator[None]:
    """Run a block on ``holder``'s own global-numpy random state, leaving the process's untouched."""
    outside = np.random.get_state()
    np.random.set_state(holder._np_state)
    try:
        yield
    finally:
        holder._np_state = np.random.get_state()
        np.random.set_state(outside)


class CMAES(Optimizer):
    """CMA-ES (the ``cma`` package) in the unit cube mapped linearly onto the search space.

    Population size = batch size, start at the centre of the box with step size ``sigma0``
    (fraction of each parameter's range). A final batch cut short by the budget is evaluated but
    not told (CMA-ES updates only on full populations, and the run ends there). ``cma`` draws
    from ``numpy.random``; it runs on a private stream seeded with ``seed + 1`` (``cma`` treats a
    seed of 0 as "seed from the clock").
    """

    name = "cmaes"

    def __init__(self, space: SearchSpace, seed: int, batch: int, sigma0: float = 0.25):
        super().__init__(space, seed, batch)
        import cma

        if batch < 2:
            raise ValueError(f"cmaes needs batch >= 2 (its population size), got {batch}")
        if not 0.0 < sigma0 <= 1.0:
            raise ValueError(f"sigma0 must be in (0, 1] (fraction of each range), got {sigma0}")
        self._np_state = np.random.RandomState(self.seed + 1).get_state()
        options = {"bounds": [0.0, 1.0], "seed": self.seed + 1, "popsize": self.batch, "verbose": -9,
                   "verb_disp": 0, "verb_log": 0}
        with private_numpy_stream(self):
            self._es = cma.CMAEvolutionStrategy(np.full(space.dim, 0.5), sigma0, options)

    def ask(self, n: int) -> np.ndarray:
        if not 1 <= n <= self.batch:
            raise ValueError(f"cmaes asks 1..{self.batch} points per batch, got {n}")
        with private_numpy_stream(self):
            population = self._es.ask()
        return np.array(population[:n], dtype=float)

    def tell(self, coords: np.ndarray, costs: np.ndarray) -> None:
        if len(coords) < self.batch:
            return  # the budget cut the last population short; no generation follows
        with private_numpy_stream(self):
            self._es.tell([np.asarray(c, float) for c in coords], [float(c) for c in costs])

    def decode(self, coords: np.ndarray) -> np.ndarray:
        unit = np.clip(np.asarray(coords, float), 0.0, 1.0)
        return self.space.low + unit * (self.space.high - self.space.low)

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
