"""HEBO inside the IK workspace, computing its next batch while the last one runs (``hebo-feasible``).

The paper's HEBO (:mod:`baselines.optimization.hebo_agent`) suggests points all over Table I's box,
of which 2-12 % keep every module's CPG inside the IK workspace, and fits its GP across the cliff
between the infeasible cost (J = 1) and the simulated ones. This optimiser knows the workspace
(:class:`~baselines.optimization.feasibility.Workspace`, the env's own test, no simulation):

* **initial design**: the first ``initial`` suggestions (the paper: 50) are the points of HEBO's
  scrambled Sobol sequence (``scramble_seed = seed``) that pass the workspace test, in order;
* **constrained acquisition**: HEBO's MACE acquisition with the workspace as a constraint (the
  fraction of a cycle outside it, :meth:`~baselines.optimization.feasibility.Workspace.violation`), so
  NSGA-II searches the acquisition's Pareto front inside the workspace; a suggestion that still
  fails the exact test is replaced by the next feasible Sobol point;
* **no cliff**: infeasible points are never told to the GP;
* **asking ahead** (:meth:`~baselines.optimization.optimizer_base.Optimizer.asks_ahead`): batch k + 1 is
  computed while batch k is simulated, from the batches before k and batch k's points told with a
  constant liar (the mean cost observed so far; Ginsbourger et al. 2010), which keeps the two
  batches apart. The runner tells and asks in the order the batches were asked, so the journal of
  a seed is the same whether the suggestion step runs beside the simulations or before them.

Every batch is a function of the seed, the batch number and the observations: HEBO's numpy and
torch draws are seeded per batch (:func:`~baselines.optimization.hebo_agent.seeded_global_rngs`).
Built on HEBO 0.3.6's ``HEBO`` (its ``X``, ``y``, ``sobol`` and ``acq_cls``).
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np
import pandas as pd
import torch
from hebo.acquisitions.acq import MACE
from hebo.optimizers.hebo import HEBO

from .feasibility import Workspace
from .hebo_agent import design_space, quiet_hebo, seeded_global_rngs
from .optimizer_base import Optimizer, derived_seed
from .space import SearchSpace

SOBOL_CHUNK = 64  # Sobol points drawn at a time while looking for feasible ones
SOBOL_TRIES = 1 << 16  # Sobol points drawn at most per feasible point wanted before giving up (never seen)


class WorkspaceMACE(MACE):
    """MACE (minimise -EI, -PI and the LCB) subject to one constraint: the workspace violation <= 0."""

    def __init__(self, model, workspace: Workspace, **conf):
        super().__init__(model, **conf)
        self.workspace = workspace

    @property
    def num_constr(self) -> int:
        return 1

    def eval(self, x: torch.Tensor, xe: torch.Tensor) -> torch.Tensor:
        objectives = super().eval(x, xe)
        violation = torch.as_tensor(self.workspace.violation(x.double().numpy()), dtype=objectives.dtype)
        return torch.cat([objectives, violation.reshape(-1, 1)], dim=1)


class WorkspaceAcquisition:
    """HEBO's ``acq_cls`` for :class:`WorkspaceMACE`: HEBO builds its acquisition as
    ``acq_cls(model, best_y=..., kappa=...)`` and allows batches only when ``acq_cls == MACE``, which
    this factory of a constrained MACE answers with yes."""

    def __init__(self, workspace: Workspace):
        self.workspace = workspace

    def __call__(self, model, **conf) -> WorkspaceMACE:
        return WorkspaceMACE(model, self.workspace, **conf)

    def __eq__(self, other: object) -> bool:
        return other is MACE or other is self

    __hash__ = object.__hash__


class WorkspaceHEBO(Optimizer):
    """HEBO over ``space`` kept inside ``workspace``; coordinates are the free parameters in the env's units.

    ``initial``: suggestions of the feasible Sobol design before the GP model (>= 2).
    """

    name = "hebo-feasible"

    def __init__(self, space: SearchSpace, seed: int, batch: int, workspace: Workspace, initial: int):
        super().__init__(space, seed, batch)
        if initial < 2:
            raise ValueError(f"initial must be an integer >= 2 (the GP needs two points), got {initial}")
        self.workspace, self.initial = workspace, int(initial)
        self.hebo = HEBO(design_space(space), rand_sample=2, scramble_seed=self.seed,
                         acq_cls=WorkspaceAcquisition(workspace))
        self._asks = 0
        self._suggested = 0

    @property
    def suggested(self) -> int:
        """Suggestions made so far."""
        return self._suggested

    def asks_ahead(self) -> bool:
        return True

    def ask(self, n: int, pending: np.ndarray | None = None) -> np.ndarray:
        """``n`` feasible suggestions; ``pending``: a batch asked but not told yet (kept clear of)."""
        with seeded_global_rngs(derived_seed(self.seed, self._asks)):
            if self._suggested < self.initial or len(self.hebo.y) < 2:
                rows = self._feasible_sobol(n)
            else:
                rows = self._model_suggestions(n, pending)
        self._asks += 1
        self._suggested += n
        return rows

    def _feasible_sobol(self, n: int) -> np.ndarray:
        """The next ``n`` points of HEBO's Sobol sequence inside the workspace; the sequence then stands
        right after the last of them. If :data:`SOBOL_TRIES` points per point wanted find too few (never
        seen), the last points drawn make up the rest."""
        sobol = self.hebo.sobol
        found: list[np.ndarray] = []
        start = position = sobol.num_generated
        while len(found) < n:
            chunk = self.hebo.quasi_sample(SOBOL_CHUNK)[list(self.space.names)].to_numpy(dtype=float)
            for row in chunk:
                position += 1
                if self.workspace.contains(row) or position - start >= SOBOL_TRIES * n:
                    found.append(row)
                    if len(found) == n:
                        break
        sobol.reset()
        sobol.fast_forward(position)
        return np.array(found, dtype=float).reshape(n, self.space.dim)

    def _model_suggestions(self, n: int, pending: np.ndarray | None) -> np.ndarray:
        """HEBO's suggestions from the GP and the constrained acquisition, with ``pending`` told at the
        constant liar for the duration of the step; infeasible ones replaced by feasible Sobol points."""
        observed_x, observed_y = self.hebo.X, self.hebo.y
        if pending is not None and len(pending):
            liar = np.full((len(pending), 1), float(np.mean(observed_y)))
            self.hebo.X = pd.concat([observed_x, self._frame(pending)], axis=0, ignore_index=True)
            self.hebo.y = np.vstack([observed_y, liar])
        try:
            rows = self.hebo.suggest(n_suggestions=n)[list(self.space.names)].to_numpy(dtype=float)
        finally:
            self.hebo.X, self.hebo.y = observed_x, observed_y
        rows = np.clip(rows.reshape(n, self.space.dim), self.space.low, self.space.high)
        outside = [j for j, row in enumerate(rows) if not self.workspace.contains(row)]
        if outside:
            rows[outside] = self._feasible_sobol(len(outside))
        return rows

    def _frame(self, coords: np.ndarray) -> pd.DataFrame:
        return pd.DataFrame(np.asarray(coords, float).reshape(-1, self.space.dim), columns=list(self.space.names))

    def tell(self, coords: np.ndarray, costs: np.ndarray) -> None:
        """Observe the costs of the points inside the workspace (an infeasible point teaches the GP a cliff)."""
        coords = np.asarray(coords, float).reshape(-1, self.space.dim)
        costs = np.asarray(costs, float).reshape(-1)
        keep = [j for j, row in enumerate(coords) if np.isfinite(costs[j]) and self.workspace.contains(row)]
        if keep:
            with quiet_hebo():
                self.hebo.observe(self._frame(coords[keep]), costs[keep].reshape(-1, 1))

    def warm(self, coords: np.ndarray, costs: np.ndarray) -> None:
        self.tell(coords, costs)

    def state(self) -> dict[str, Any]:
        return {"asks": self._asks, "suggested": self._suggested, "sobol_drawn": int(self.hebo.sobol.num_generated)}

    def restore(self, told: Sequence[tuple[np.ndarray, np.ndarray]], asked: np.ndarray | None,
                state: dict[str, Any]) -> None:
        """Re-feed every observation; continue the Sobol sequence and the counts where they were."""
        for coords, costs in told:
            self.tell(coords, costs)
        self._asks, self._suggested = int(state["asks"]), int(state["suggested"])
        self.hebo.sobol.fast_forward(int(state["sobol_drawn"]))
