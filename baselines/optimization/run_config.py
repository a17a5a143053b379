"""What defines an optimisation run (:class:`RunConfig`) and how it is executed.

The run's own options (optimizer, budget, batch, seed, early_stop) are defined once, as the
fields of :class:`RunConfig` with their default, valid range and help text; the env's settings
are those of :mod:`oripixel_gym.core.config`. The command-line tools derive their options from both.
"""

from __future__ import annotations

import importlib.util
import math
import os
from dataclasses import asdict, dataclass, field, fields, replace
from typing import Any, ClassVar, Sequence

import numpy as np

from oripixel_gym.core.config import TRIAL_PARTS, EnvConfig, iter_settings

from .backends import BACKEND_NAMES
from .optimizers import OPTIMIZER_NAMES

# What a suggestion whose CPG leaves the IK workspace costs the run (see baselines.optimization.runner):
# "count": it is journaled, told and counts towards the budget (the budget bounds suggestions);
# "free": it is journaled and told but the budget counts simulated trials only;
# "project": it is first moved into the workspace (baselines.optimization.feasibility), the budget counts simulated trials.
INFEASIBLE_MODES = ("count", "free", "project")
# Default cap on the suggestions of a run that counts simulated trials only, as a multiple of the budget.
DEFAULT_CAP_FACTOR = 20

# OriPixel-v0 arguments a run may set: a trial's settings (what BatchEvaluator takes) but the
# recording of trajectories; objects by their Table II name.
ENV_ARGUMENTS = tuple(name for name, _, _ in iter_settings(TRIAL_PARTS) if name != "record_trajectory")


def run_option(default: Any, doc: str, *, low: int | None = None, choices: Sequence[str] | None = None,
               metavar: str | None = None):
    """A :class:`RunConfig` field carrying its help text and valid range (``low``: smallest
    integer allowed) or ``choices``; ``metavar`` names the value on the command line."""
    return field(default=default, metadata={"doc": doc, "low": low, "choices": choices, "metavar": metavar})


@dataclass(frozen=True)
class RunConfig:
    """What defines a run (and so what ``--resume`` must not change).

    ``env``: ``OriPixel-v0`` keyword arguments, any setting of a trial in :mod:`oripixel_gym.core.config`
    (task, mode, obj, duration [s], settle [s], friction, servo_kp [N m/rad], rows, cols,
    control_rate [Hz], ...); the other fields are the run's own options, each with its help text.
    """

    env: dict[str, Any]
    optimizer: str = run_option("hebo", "black-box optimiser", choices=OPTIMIZER_NAMES)
    budget: int = run_option(200, "number of evaluations, infeasible suggestions included (with --infeasible "
                                  "free or project: of simulated trials)", low=1)
    batch: int = run_option(8, "suggestions evaluated in parallel per optimiser step (cmaes: its population, "
                               ">= 2)", low=1)
    seed: int = run_option(0, "optimiser seed", low=0)
    early_stop: int | None = run_option(None, "stop when the best of the last WINDOW evaluations is no better "
                                              "than the best before them (default: never)", low=1, metavar="WINDOW")
    infeasible: str = run_option("count", "suggestions outside the IK workspace: 'count' towards the budget, "
                                          "'free' (journaled and told, the budget counts simulated trials), or "
                                          "'project' them into the workspace first", choices=INFEASIBLE_MODES)
    max_suggestions: int | None = run_option(None, "with --infeasible free/project: stop after this many "
                                                   f"suggestions even if the budget is not spent (default: "
                                                   f"{DEFAULT_CAP_FACTOR} x budget)", low=1, metavar="N")

    # Fields a run.json written before them may lack (read with their default).
    OPTIONAL_FIELDS: ClassVar[tuple[str, ...]] = ("infeasible", "max_suggestions")
    # Env settings a run.json written before them may lack, with the value those runs used.
    OPTIONAL_ENV: ClassVar[dict[str, Any]] = {"cost_units": "si"}

    def validated(self) -> "RunConfig":
        """This config checked (``ValueError`` naming the argument and its valid range) and
        normalised: the env's task, mode and cost units resolved, every value a plain JSON type.
        Starts no simulation."""
        unknown = sorted(set(self.env) - set(ENV_ARGUMENTS))
        if unknown:
            raise ValueError(f"unknown env argument(s) {unknown}; a run takes {list(ENV_ARGUMENTS)}")
        if not isinstance(self.env.get("obj", "i"), str):
            raise ValueError("obj must be an object name from Table II ('i'..'iv') so the run can be journaled")
        env = {k: v for k, v in self.env.items() if v is not None}
        for key in ("weights", "start_xy"):
            if key in env:
                env[key] = [float(v) for v in np.asarray(env[key], float).reshape(-1)]
        trial = EnvConfig.from_kwargs(TRIAL_PARTS, **env).trial  # ValueError / TypeError if bad
        env["task"] = trial.task
        mode = trial.resolved_weights()[1]
        if mode != "custom":
            env["mode"] = mode
        env["cost_units"] = trial.resolved_cost_units()
        if self.optimizer not in OPTIMIZER_NAMES:
            raise ValueError(f"optimizer must be one of {OPTIMIZER_NAMES}, got {self.optimizer!r}")
        _check_option("budget", self.budget)
        if self.optimizer == "cmaes":
            _check_int("batch", self.batch, 2, "cmaes: the batch is its population size")
        else:
            _check_option("batch", self.batch)
        _check_option("seed", self.seed)
        if self.early_stop is not None:
            _check_option("early_stop", self.early_stop)
        if self.infeasible not in INFEASIBLE_MODES:
            raise ValueError(f"infeasible must be one of {INFEASIBLE_MODES}, got {self.infeasible!r}")
        if self.max_suggestions is not None:
            _check_option("max_suggestions", self.max_suggestions)
            if self.max_suggestions < self.budget:
                raise ValueError(f"max_suggestions must be >= budget ({self.budget}), got {self.max_suggestions}")
        return replace(self, env=env, budget=int(self.budget), batch=int(self.batch), seed=int(self.seed),
                       early_stop=None if self.early_stop is None else int(self.early_stop),
                       max_suggestions=None if self.max_suggestions is None else int(self.max_suggestions))

    def batch_size(self, k: int) -> int:
        """Number of evaluations in batch ``k`` (the last one is cut by the budget)."""
        return min(self.batch, self.budget - k * self.batch)

    @property
    def n_batches(self) -> int:
        return math.ceil(self.budget / self.batch)

    @property
    def counts_simulated(self) -> bool:
        """True if the budget counts simulated trials only (infeasible suggestions are free)."""
        return self.infeasible != "count"

    @property
    def cap(self) -> int:
        """The most suggestions the run makes: the budget, or ``max_suggestions`` when only
        simulated trials count."""
        if not self.counts_simulated:
            return self.budget
        return self.max_suggestions if self.max_suggestions is not None else DEFAULT_CAP_FACTOR * self.budget

    def counted(self, record: dict[str, Any]) -> int:
        """How much of the budget one journal record used: 1, or (counting simulated trials) 1 if
        it was simulated (feasible; an unhealthy trial ran too) and 0 if not."""
        return 1 if not self.counts_simulated else int(bool(record.get("feasible", True)))

    def next_batch_size(self, start: int, used: int) -> int:
        """Size of the batch starting at evaluation ``start`` after ``used`` of the budget went:
        the batch, cut so that the budget and the cap cannot be overrun (0: the run is over)."""
        return max(0, min(self.batch, self.budget - used, self.cap - start))

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "RunConfig":
        """The config ``to_json`` wrote (``KeyError`` naming a missing field, ``TypeError`` if not a dict);
        env settings it predates (:attr:`OPTIONAL_ENV`) read as the value its run used."""
        if not isinstance(data, dict) or not isinstance(data["env"], dict):
            raise TypeError("the run configuration and its env must be JSON objects")
        values = {f.name: data[f.name] for f in fields(cls) if f.name in data or f.name not in cls.OPTIONAL_FIELDS}
        values["env"] = {**cls.OPTIONAL_ENV, **data["env"]}
        return cls(**values)


def run_option_fields() -> dict[str, Any]:
    """The run's own options (every :class:`RunConfig` field but ``env``) by name."""
    return {f.name: f for f in fields(RunConfig) if f.name != "env"}


RUN_OPTIONS = tuple(run_option_fields())


def _check_option(name: str, value: Any) -> None:
    """``ValueError`` unless ``value`` is an integer within the run option ``name``'s range."""
    _check_int(name, value, run_option_fields()[name].metadata["low"])


def _check_int(name: str, value: Any, low: int, why: str = "") -> None:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < low:
        raise ValueError(f"{name} must be an integer >= {low}{f' ({why})' if why else ''}, got {value!r}")


def validate_execution(workers: int | None, backend: str, address: str | None) -> int:
    """Check how a run is executed; returns the number of workers (default: this machine's CPUs)."""
    if workers is None:
        workers = os.cpu_count() or 1
    _check_int("workers", workers, 1)
    if backend not in BACKEND_NAMES:
        raise ValueError(f"backend must be one of {BACKEND_NAMES}, got {backend!r}")
    if backend == "local" and address is not None:
        raise ValueError("address is only used by the ray backend (backend='ray')")
    if backend == "ray" and importlib.util.find_spec("ray") is None:
        raise ValueError("backend 'ray' needs Ray installed: pip install 'oripixel-gym[ray]'")
    return int(workers)
