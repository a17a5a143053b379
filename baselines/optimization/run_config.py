"""What defines an optimisation run (:class:`RunConfig`) and how it is executed.

The run's own options (optimizer, budget, time, batch, seed, early_stop, ...) are defined once, as
the fields of :class:`RunConfig` with their default, valid range and help text; the env's settings
are those of :mod:`oripixel_gym.core.config`. The command-line tools derive their options from both.

A run stops at whichever comes first of its ``budget`` (evaluations, or simulated trials) and its
``time`` (wall-clock seconds, counted as :mod:`baselines.optimization.runner` says); without a time
the budget defaults to :data:`DEFAULT_BUDGET`, with one to no limit. ``batch`` defaults to
:data:`BATCH_PER_WORKER` suggestions per worker, fixed (and stored in ``run.json``) when the run
is created, so a resumed run keeps its batches on any machine.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path
from typing import Any, Callable, ClassVar, Sequence

import numpy as np

from oripixel_gym.core.config import TRIAL_PARTS, EnvConfig, iter_settings
from oripixel_gym.core.cpg import PARAM_NAMES
from oripixel_gym.run_folder.cluster import check_backend

from .optimizers import DEFAULT_HANDOVER, HEBO_OPTIMIZERS, OPTIMIZER_NAMES
from .space import SearchSpace

# What a suggestion whose CPG leaves the IK workspace costs the run (see baselines.optimization.runner):
# "count": it is journaled, told and counts towards the budget (the budget bounds suggestions);
# "free": it is journaled and told but the budget counts simulated trials only;
# "project": it is first moved into the workspace (baselines.optimization.feasibility), the budget counts simulated trials.
INFEASIBLE_MODES = ("count", "free", "project")
# Default cap on the suggestions of a run that counts simulated trials only, as a multiple of the budget.
DEFAULT_CAP_FACTOR = 20
DEFAULT_BUDGET = 200  # evaluations of a run without a time limit (with one: no limit)
BATCH_PER_WORKER = 4  # default suggestions per batch and worker: the paper's 100 on 24 cores, 8 on 2


DURATION = re.compile(r"(?:(\d+(?:\.\d*)?)h)?(?:(\d+(?:\.\d*)?)m)?(?:(\d+(?:\.\d*)?)s?)?")


def parse_duration(text: str | float) -> float:
    """Seconds [s] of a duration written ``90``, ``90s``, ``2.5m``, ``30m``, ``1h`` or ``1h30m`` (or a number of
    seconds); ``ValueError`` naming the parameter otherwise."""
    if isinstance(text, (int, float, np.integer, np.floating)) and not isinstance(text, bool):
        seconds = float(text)
    else:
        match = DURATION.fullmatch(str(text).strip())
        if match is None or not any(match.groups()):
            raise ValueError(f"time must be a duration such as 90, 90s, 30m, 1h or 1h30m, got {text!r}")
        hours, minutes, secs = (float(g) if g else 0.0 for g in match.groups())
        seconds = 3600.0 * hours + 60.0 * minutes + secs
    if not math.isfinite(seconds) or seconds <= 0.0:
        raise ValueError(f"time must be a positive duration in seconds, got {text!r}")
    return seconds



# Run options that only some optimisers use, with those optimisers.
OPTIMIZER_OPTIONS: dict[str, tuple[str, ...]] = {"initial": HEBO_OPTIMIZERS, "handover": ("hebo-cmaes",)}


def options_for(optimizer: str, options: dict[str, Any]) -> dict[str, Any]:
    """``options`` (run options by name) without those ``optimizer`` does not use (:data:`OPTIMIZER_OPTIONS`),
    for commands that run several optimisers with one set of options."""
    return {k: v for k, v in options.items() if optimizer in OPTIMIZER_OPTIONS.get(k, (optimizer,))}


# OriPixel-v0 arguments a run may set: a trial's settings (what BatchEvaluator takes) but the
# recording of trajectories; objects by their Table II name.
ENV_ARGUMENTS = tuple(name for name, _, _ in iter_settings(TRIAL_PARTS) if name != "record_trajectory")


def run_option(default: Any, doc: str, *, low: int | None = None, choices: Sequence[str] | None = None,
               metavar: str | None = None, parse: Callable[[str], Any] = int, nargs: str | None = None):
    """A :class:`RunConfig` field carrying its help text and valid range (``low``: smallest
    integer allowed) or ``choices``; ``metavar`` names the value on the command line, ``parse``
    reads it (default: an integer), ``nargs`` as argparse takes it."""
    return field(default=default, metadata={"doc": doc, "low": low, "choices": choices, "metavar": metavar,
                                            "parse": parse, "nargs": nargs})


@dataclass(frozen=True)
class RunConfig:
    """What defines a run (and so what ``--resume`` must not change).

    ``env``: ``OriPixel-v0`` keyword arguments, any setting of a trial in :mod:`oripixel_gym.core.config`
    (task, mode, obj, duration [s], settle [s], friction, servo_kp [N m/rad], rows, cols,
    control_rate [Hz], ...); the other fields are the run's own options, each with its help text.
    """

    env: dict[str, Any]
    optimizer: str = run_option("hebo", "black-box optimiser: hebo (the paper's), hebo-feasible (HEBO inside the "
                                        "IK workspace, its next batch computed while the last one runs), "
                                        "hebo-cmaes (hebo-feasible, then CMA-ES from its best), cmaes, random",
                                choices=OPTIMIZER_NAMES)
    budget: int | None = run_option(None, "number of evaluations, infeasible suggestions included (with "
                                          "--infeasible free or project: of simulated trials) (default: "
                                          f"{DEFAULT_BUDGET}, no limit with --time)", low=1)
    time: float | None = run_option(None, "wall-time limit of the run, e.g. 90, 90s, 30m, 1h; the run stops at the "
                                          "first evaluation journaled past it, or at --budget if that comes first; "
                                          "--resume continues the time left (default: none)",
                                    parse=parse_duration, metavar="DURATION")
    batch: int | None = run_option(None, "suggestions evaluated in parallel per optimiser step (cmaes: its "
                                         f"population, >= 2) (default: {BATCH_PER_WORKER} x workers, fixed when "
                                         "the run is created)", low=1)
    seed: int = run_option(0, "optimiser seed", low=0)
    early_stop: int | None = run_option(None, "stop when the best of the last WINDOW evaluations is no better "
                                              "than the best before them (default: never)", low=1, metavar="WINDOW")
    infeasible: str = run_option("count", "suggestions outside the IK workspace: 'count' towards the budget, "
                                          "'free' (journaled and told, the budget counts simulated trials), or "
                                          "'project' them into the workspace first", choices=INFEASIBLE_MODES)
    max_suggestions: int | None = run_option(None, "with --infeasible free/project: stop after this many "
                                                   f"suggestions even if the budget is not spent (default: "
                                                   f"{DEFAULT_CAP_FACTOR} x budget)", low=1, metavar="N")
    initial: int | None = run_option(None, "HEBO optimisers: suggestions of the initial design (scrambled Sobol) "
                                           "before the model (default: hebo 1 + free parameters, HEBO's own; "
                                           "hebo-feasible, hebo-cmaes 50 inside the IK workspace, the paper's)",
                                     low=2, metavar="N")
    handover: int | None = run_option(None, "hebo-cmaes: suggestions HEBO makes before CMA-ES takes over from the "
                                            f"best so far (default: {DEFAULT_HANDOVER})", low=1, metavar="N")
    warm_start: list[dict[str, Any]] | None = run_option(
        None, "run folders whose best sets, mapped onto this run's task by the surface's symmetries "
              "(oripixel_gym.core.symmetry), are evaluated first (run.json keeps the sets)",
        parse=Path, nargs="+", metavar="RUN_DIR")

    # Fields a run.json written before them may lack (read with their default).
    OPTIONAL_FIELDS: ClassVar[tuple[str, ...]] = ("infeasible", "max_suggestions", "time", "initial", "handover",
                                                  "warm_start")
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
        time_limit = None if self.time is None else parse_duration(self.time)
        budget = self.budget if self.budget is not None or time_limit is not None else DEFAULT_BUDGET
        if budget is not None:
            _check_option("budget", budget)
        if self.batch is not None:
            if self.optimizer in ("cmaes", "hebo-cmaes"):
                _check_int("batch", self.batch, 2, f"{self.optimizer}: the batch is CMA-ES's population size")
            else:
                _check_option("batch", self.batch)
        _check_option("seed", self.seed)
        if self.early_stop is not None:
            _check_option("early_stop", self.early_stop)
        if self.infeasible not in INFEASIBLE_MODES:
            raise ValueError(f"infeasible must be one of {INFEASIBLE_MODES}, got {self.infeasible!r}")
        if self.max_suggestions is not None:
            _check_option("max_suggestions", self.max_suggestions)
            if budget is not None and self.max_suggestions < budget:
                raise ValueError(f"max_suggestions must be >= budget ({budget}), got {self.max_suggestions}")
        for name, users in OPTIMIZER_OPTIONS.items():
            if getattr(self, name) is not None:
                if self.optimizer not in users:
                    raise ValueError(f"{name} is only used by optimizer {' or '.join(users)}, not {self.optimizer}")
                _check_option(name, getattr(self, name))
        warm = None if self.warm_start is None else checked_warm_start(self.warm_start, SearchSpace.for_env(**env))
        return replace(self, env=env, budget=None if budget is None else int(budget), time=time_limit,
                       batch=None if self.batch is None else int(self.batch), seed=int(self.seed),
                       early_stop=None if self.early_stop is None else int(self.early_stop),
                       max_suggestions=None if self.max_suggestions is None else int(self.max_suggestions),
                       initial=None if self.initial is None else int(self.initial),
                       handover=None if self.handover is None else int(self.handover), warm_start=warm)

    def for_workers(self, workers: int) -> "RunConfig":
        """This config with its default batch fixed for ``workers`` parallel evaluations
        (:data:`BATCH_PER_WORKER` each; at least 2, CMA-ES's smallest population)."""
        if self.batch is not None:
            return self
        return replace(self, batch=max(2, BATCH_PER_WORKER * int(workers)))

    @property
    def n_warm(self) -> int:
        """Number of warm-start sets, evaluated as batch 0 before the optimiser's first suggestion."""
        return len(self.warm_start or ())

    @property
    def counts_simulated(self) -> bool:
        """True if the budget counts simulated trials only (infeasible suggestions are free)."""
        return self.infeasible != "count"

    @property
    def cap(self) -> int | None:
        """The most suggestions the run makes: the budget, or ``max_suggestions`` when only
        simulated trials count (None: no limit but the time)."""
        if not self.counts_simulated:
            return self.budget
        if self.max_suggestions is not None:
            return self.max_suggestions
        return None if self.budget is None else DEFAULT_CAP_FACTOR * self.budget

    @property
    def fixed_layout(self) -> bool:
        """True if every batch's size is known before any result: the budget counts every suggestion, or
        there is none. Only then may an optimiser ask for a batch before the one before it is told."""
        return not self.counts_simulated or (self.budget is None and self.max_suggestions is None)

    def counted(self, record: dict[str, Any]) -> int:
        """How much of the budget one journal record used: 1, or (counting simulated trials) 1 if
        it was simulated (feasible; an unhealthy trial ran too) and 0 if not."""
        return 1 if not self.counts_simulated else int(bool(record.get("feasible", True)))

    def next_batch_size(self, start: int, used: int) -> int:
        """Size of the batch starting at evaluation ``start`` after ``used`` of the budget went:
        the warm-start sets first (batch 0), then the batch, cut so that the budget and the cap
        cannot be overrun (0: the run is over)."""
        size = self.n_warm if start == 0 and self.n_warm else self.batch
        if self.budget is not None:
            size = min(size, self.budget - used)
        if self.cap is not None:
            size = min(size, self.cap - start)
        return max(0, size)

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


def checked_warm_start(sets: Sequence[Any], space: SearchSpace) -> list[dict[str, Any]]:
    """Warm-start sets as run.json keeps them: ``{"params": {name: value}, "source": text or None}`` each,
    from such dicts, a mapping of the 8 parameters or 8 numbers (``PARAM_NAMES`` order). ``ValueError``
    naming the set and the parameter unless each lies in the search space (its fixed parameters
    included, e.g. phi = pi in fast mode)."""
    out = []
    for k, entry in enumerate(sets):
        source = entry.get("source") if isinstance(entry, dict) and "params" in entry else None
        params = entry["params"] if isinstance(entry, dict) and "params" in entry else entry
        try:
            vector = np.array([params[n] for n in PARAM_NAMES] if isinstance(params, dict) else params, dtype=float)
            if vector.shape != (len(PARAM_NAMES),) or not np.all(np.isfinite(vector)):
                raise ValueError(f"not {len(PARAM_NAMES)} finite numbers")
        except (KeyError, TypeError, ValueError) as exc:
            raise ValueError(f"warm_start set {k} must give the parameters {list(PARAM_NAMES)}: {exc}") from exc
        inside = space.to_params(space.from_params(vector))
        for i, name in enumerate(PARAM_NAMES):
            if not math.isclose(inside[i], vector[i], rel_tol=1e-9, abs_tol=1e-12):
                where = (f"fixed at {space.fixed[name]:.6g}" if name in space.fixed else
                         f"in [{space.low[space.names.index(name)]:.6g}, {space.high[space.names.index(name)]:.6g}]")
                raise ValueError(f"warm_start set {k} has {name} = {vector[i]:.6g}, the search space has it {where}")
        out.append({"params": dict(zip(PARAM_NAMES, inside.tolist())),
                    "source": None if source is None else str(source)})
    return out


def same_run(stored: RunConfig, wanted: RunConfig, batch_given: bool) -> bool:
    """True if the stored run is the one ``wanted`` describes; without a batch given, the batch the
    stored run fixed when it was created is its own (it may have been made with other workers)."""
    return stored == (wanted if batch_given else replace(wanted, batch=stored.batch))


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
    check_backend(backend, address)
    return int(workers)
