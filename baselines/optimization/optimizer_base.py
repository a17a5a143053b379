"""The batch ask/tell interface every optimiser implements, seeds derived from a run's seed, and a
random stream of its own for code that draws from numpy's global one.

Every optimiser *minimises* the cost J = -reward of the paper's Eq. 4 over a
:class:`~baselines.optimization.space.SearchSpace`. It works in its own coordinates (``coords``: physical
units for HEBO and random search, the unit cube for CMA-ES) and :meth:`Optimizer.decode` turns
them into free-parameter values. The journal stores the coordinates as asked, so a resumed run
can hand an optimiser exactly the numbers it produced (see :meth:`Optimizer.restore`).

The optimisers themselves live in :mod:`baselines.optimization.optimizers` (CMA-ES, random search and the
factory) and :mod:`baselines.optimization.hebo_agent` (HEBO); both import this module, neither the other.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from contextlib import contextmanager
from typing import Any, ClassVar, Iterator, Sequence

import numpy as np

from .space import SearchSpace


def derived_seed(*keys: int) -> int:
    """A 32-bit seed derived from integer keys (e.g. the run seed and a batch number)."""
    return int(np.random.SeedSequence([int(k) for k in keys]).generate_state(1)[0])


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


class Optimizer(ABC):
    """A batch black-box minimiser of J over ``space``.

    Protocol: ``coords = ask(n)``; evaluate ``decode(coords)``; ``tell(coords, costs)``. One batch
    is asked, then told, before the next is asked, unless :meth:`asks_ahead` says the optimiser may
    be asked for the next batch first: then ``ask(n, pending=coords)`` gets the batch still being
    evaluated, and batches are told in the order they were asked. Points the optimiser did not
    suggest (a run's warm-start sets) are shown to it with :meth:`warm` before its first ask.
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

    def asks_ahead(self) -> bool:
        """True if the next batch may be asked before the last one asked is told (its suggestion step is
        worth running while the simulations do); the answer depends on the optimiser's state only."""
        return False

    def warm(self, coords: np.ndarray, costs: np.ndarray) -> None:
        """Observe points the optimiser did not suggest (coordinates as :meth:`encode` gives them), before
        its first ask. By default it learns nothing from them."""

    def decode(self, coords: np.ndarray) -> np.ndarray:
        """Free-parameter values (n, space.dim) in the env's units of optimiser coordinates."""
        return np.clip(np.asarray(coords, float), self.space.low, self.space.high)

    def encode(self, values: np.ndarray) -> np.ndarray:
        """Optimiser coordinates of free-parameter values (the inverse of :meth:`decode` on the box)."""
        return np.clip(np.asarray(values, float), self.space.low, self.space.high)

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
