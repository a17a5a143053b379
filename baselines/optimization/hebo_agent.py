"""The paper's optimiser: HEBO (Cowen-Rivers et al. 2022) over the CPG search space.

Built on the real ``hebo`` package: a ``DesignSpace`` with one numeric parameter per free CPG
parameter (bounds from the env's action space, narrowed per mode), ``HEBO.suggest`` for a batch
of suggestions (MACE acquisition, parallel by construction) and ``HEBO.observe`` with J = -reward
(HEBO minimises).
"""

from __future__ import annotations

import io
import logging
import warnings
from contextlib import contextmanager, redirect_stdout
from typing import Any, Iterator, Sequence

import numpy as np
import pandas as pd
import torch
from pymoo.config import Config as PymooConfig

PymooConfig.warnings["not_compiled"] = False  # HEBO's acquisition search runs pymoo's pure-Python NSGA-II

from hebo.design_space.design_space import DesignSpace  # noqa: E402
from hebo.optimizers.hebo import HEBO  # noqa: E402

from .optimizer_base import Optimizer, derived_seed  # noqa: E402
from .space import SearchSpace  # noqa: E402


@contextmanager
def seeded_global_rngs(seed: int) -> Iterator[None]:
    """Seed numpy's and torch's global generators for one block, then put their states back.

    HEBO draws from both (random selection among the acquisition's Pareto front, pymoo's
    evolution, GP initialisation); seeding per batch makes a batch a function of the run seed,
    the batch number and the observations only.
    """
    np_state, torch_state = np.random.get_state(), torch.get_rng_state()
    np.random.seed(seed)
    torch.manual_seed(seed)
    try:
        with quiet_hebo():
            yield
    finally:
        np.random.set_state(np_state)
        torch.set_rng_state(torch_state)


LOG = logging.getLogger(__name__)


@contextmanager
def quiet_hebo() -> Iterator[None]:
    """Keep HEBO 0.3.6 off the terminal: the pandas / torch deprecation warnings its own code
    triggers are dropped, and what it prints (e.g. "jitter is too large, output random
    predictions" when every cost so far is equal) goes to this module's debug log."""
    printed = io.StringIO()
    with warnings.catch_warnings(), redirect_stdout(printed):
        warnings.filterwarnings("ignore", category=FutureWarning, module=r"hebo\.")
        warnings.filterwarnings("ignore", category=UserWarning, module=r"hebo\.")
        try:
            yield
        finally:
            if printed.getvalue().strip():
                LOG.debug("HEBO: %s", printed.getvalue().strip())


def design_space(space: SearchSpace) -> DesignSpace:
    """HEBO's ``DesignSpace``: one ``num`` parameter per free CPG parameter, bounds in env units."""
    return DesignSpace().parse([{"name": name, "type": "num", "lb": float(lo), "ub": float(hi)}
                                for name, lo, hi in zip(space.names, space.low, space.high)])


class HEBOAgent(Optimizer):
    """HEBO over ``space``; coordinates are the free parameters in the env's units.

    The first ``rand_sample`` points (default: HEBO's own, 1 + number of free parameters; the paper:
    50, ``--initial 50``) come from HEBO's scrambled Sobol sequence (``scramble_seed = seed``), the
    rest from the GP model and the MACE acquisition.
    """

    name = "hebo"

    def __init__(self, space: SearchSpace, seed: int, batch: int, rand_sample: int | None = None):
        super().__init__(space, seed, batch)
        self.hebo = HEBO(design_space(space), rand_sample=rand_sample, scramble_seed=self.seed)
        self._asks = 0

    def ask(self, n: int) -> np.ndarray:
        with seeded_global_rngs(derived_seed(self.seed, self._asks)):
            suggestion = self.hebo.suggest(n_suggestions=n)
        self._asks += 1
        return suggestion[list(self.space.names)].to_numpy(dtype=float).reshape(n, self.space.dim)

    def tell(self, coords: np.ndarray, costs: np.ndarray) -> None:
        frame = pd.DataFrame(np.asarray(coords, float).reshape(-1, self.space.dim), columns=list(self.space.names))
        with quiet_hebo():
            self.hebo.observe(frame, np.asarray(costs, float).reshape(-1, 1))

    def warm(self, coords: np.ndarray, costs: np.ndarray) -> None:
        """Observe the warm-start points like suggested ones (they count towards the initial design)."""
        self.tell(coords, costs)

    def state(self) -> dict[str, Any]:
        return {"asks": self._asks, "sobol_drawn": int(self.hebo.sobol.num_generated)}

    def restore(self, told: Sequence[tuple[np.ndarray, np.ndarray]], asked: np.ndarray | None,
                state: dict[str, Any]) -> None:
        """Re-feed every observation; continue the Sobol sequence and the batch count where they were."""
        for coords, costs in told:
            self.tell(coords, costs)
        self._asks = int(state["asks"])
        self.hebo.sobol.fast_forward(int(state["sobol_drawn"]))
