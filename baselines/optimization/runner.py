"""Running an optimisation: the Python API behind ``oripixel-optimize``.

:func:`optimize` starts a run in a new folder, :func:`resume` continues one; both return an
:class:`OptimizationResult`. A run asks its optimiser for a batch, evaluates the batch in
parallel on a backend, journals each evaluation as it finishes, tells the optimiser the costs
J = -reward, and repeats until the budget or the time is spent or (optionally) the best reward
has not improved for a window of evaluations.

Budget (``RunConfig.infeasible``): suggestions whose CPG leaves the IK workspace are not simulated
(the env scores them with the infeasible cost, J = 1 in si units, ``feasible`` False); they are
journaled and told to the optimiser like any other, so it learns where the feasible region is. With
``"count"`` (the default) they count towards the budget, which then bounds the number of
suggestions. With ``"free"`` the budget counts simulated trials only: each batch is cut to what is
left of the budget, so a run ends with exactly ``budget`` simulated trials, or at the cap of
``max_suggestions`` suggestions (``OptimizationResult.capped``, with a warning) if the optimiser
keeps suggesting infeasible sets. ``"project"`` counts the same way but first moves each infeasible
suggestion into the workspace (:mod:`baselines.optimization.feasibility`); the journal and the optimiser get the
projected point (``projected`` True in its line).

Time (``RunConfig.time``): the run's clock is the wall time of its sessions, summed: each journal
line carries it (``elapsed``), and a resumed run's clock starts at the last line's, so the time
between that line and an interruption is not charged (its work is redone). The run is complete
once an evaluation is journaled at or after the limit: the batch's evaluations that have not
started are dropped (never evaluated), those running are journaled as they finish, nothing more
is asked, and the run's outputs say ``complete`` and ``timed_out``. A run thus overruns its limit
by less than one trial plus the suggestion step under way, and a resumed run continues exactly
the time left.

Overlap: an optimiser that asks ahead (``hebo-feasible``, ``hebo-cmaes`` while HEBO suggests; see
:meth:`~baselines.optimization.optimizer_base.Optimizer.asks_ahead`) is asked for batch k + 1 on a thread
while batch k is simulated, given batch k as pending; batch k is told once both are done. The
optimiser's calls come in one order (ask k + 1, tell k, ask k + 2, ...) whichever finishes first,
and a trial's result depends on its parameters only, so a seed gives the same journal with or
without the overlap (``resume(..., overlap=False)`` computes each step in turn). Their simulations
run in worker processes on the local backend (the same results as threads), so that the
suggestion step has this process's interpreter to itself. Only runs whose
batch sizes are fixed before any result ask ahead (:attr:`RunConfig.fixed_layout`: the budget counts
every suggestion, or there is none). Warm-start sets (``RunConfig.warm_start``) are batch 0, shown to
the optimiser with :meth:`~baselines.optimization.optimizer_base.Optimizer.warm`.

Resume guarantees every index is evaluated exactly once: the batch being evaluated is saved
(``pending_batch.json``; the one asked ahead in ``next_batch.json``) before its first evaluation
starts, so a resumed run finishes that batch with the same parameter sets instead of asking again,
after the optimiser has been brought back to where it was
(:meth:`baselines.optimization.optimizer_base.Optimizer.restore`).

One writer per run: :func:`resume` (and so :func:`optimize`) holds the run folder's lock
(:mod:`oripixel_gym.run_folder.lock`) while it reads and writes the folder; a second writer gets
:class:`~oripixel_gym.run_folder.lock.RunLockedError` naming the folder and the holder's pid.
"""

from __future__ import annotations

import math
import os
import time
import warnings
from concurrent.futures import Future, ThreadPoolExecutor
from contextlib import closing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

import numpy as np
from tqdm import tqdm

from oripixel_gym.core.config import TrialConfig
from oripixel_gym.core.cpg import PARAM_NAMES
from oripixel_gym.core.trial import TrialResult
from oripixel_gym.run_folder.files import write_json_atomic
from oripixel_gym.run_folder.lock import RunLock

from .backends import DEFAULT_BACKEND, Backend, make_backend
from .feasibility import Workspace, feasibility_check, project
from .journal import (
    BEST_FILE,
    CSV_FILE,
    JOURNAL_FILE,
    NEXT_FILE,
    PENDING_FILE,
    PLOT_FILE,
    RUN_FILE,
    Journal,
    JournalError,
    PendingBatch,
    best_record,
    best_so_far,
    checked_evaluation,
    evaluation_record,
    params_vector,
    read_journal,
    read_json,
    run_clock,
    write_csv,
)
from .optimizer_base import Optimizer
from .optimizers import WORKSPACE_OPTIMIZERS, make_optimizer
from .plots import plot_convergence
from .run_config import RunConfig, validate_execution
from .space import SearchSpace

RUN_FORMAT = 1
OUTPUT_INTERVAL = 10.0  # s between rewrites of best.json, the CSV and the plot when infeasible suggestions are free


def early_stopped(rewards: np.ndarray, window: int | None) -> bool:
    """True if the best of the last ``window`` rewards is no better than the best before them."""
    rewards = np.asarray(rewards, float)
    if window is None or len(rewards) <= window:
        return False
    return bool(rewards[-window:].max() <= rewards[:-window].max())


def timed_out(config: RunConfig, records: list[dict[str, Any]]) -> bool:
    """True if the run has a time limit and an evaluation was journaled at or after it."""
    return config.time is not None and run_clock(records) >= config.time


@dataclass
class OptimizationResult:
    """What a run found. ``records`` are the journal's lines in index order."""

    out: Path
    config: RunConfig
    records: list[dict[str, Any]] = field(repr=False)
    complete: bool  # budget or time spent, or stopped early; False if interrupted
    stopped_early: bool
    capped: bool = False  # stopped at the cap on suggestions before the budget of simulated trials was spent

    @property
    def timed_out(self) -> bool:
        """True if the run ended at its time limit."""
        return timed_out(self.config, self.records)

    @property
    def elapsed(self) -> float:
        """The run's clock [s] at its last journaled evaluation."""
        return run_clock(self.records)

    @property
    def n_simulated(self) -> int:
        """Evaluations that were simulated (feasible ones, unhealthy included)."""
        return sum(bool(r["feasible"]) for r in self.records)

    @property
    def n_projected(self) -> int:
        """Suggestions moved into the IK workspace before evaluation (``infeasible="project"``)."""
        return sum(bool(r.get("projected", False)) for r in self.records)

    @property
    def best(self) -> dict[str, Any] | None:
        """The journal record with the highest reward."""
        return best_record(self.records)

    @property
    def best_reward(self) -> float:
        return float(self.best["reward"]) if self.records else -math.inf

    @property
    def best_params(self) -> np.ndarray:
        """The best 8 CPG parameters, ordered as ``PARAM_NAMES`` (env units)."""
        if not self.records:
            raise RuntimeError("no evaluation has been made")
        return params_vector(self.best)

    @property
    def history(self) -> np.ndarray:
        """Best reward so far after each evaluation."""
        return best_so_far(self.records)

    @property
    def n_infeasible(self) -> int:
        """Evaluations whose CPG left the IK workspace (not simulated, scored with the infeasible cost)."""
        return sum(not r["feasible"] for r in self.records)

    @property
    def n_unhealthy(self) -> int:
        """Evaluations whose simulation failed its health check (scored as infeasible)."""
        return sum(not r["healthy"] for r in self.records)


def prepare_run_dir(out: str | os.PathLike) -> Path:
    """Create the folder of a new run; ``ValueError`` if it is not empty or cannot be written."""
    path = Path(out)
    if path.exists() and not path.is_dir():
        raise ValueError(f"out {str(path)!r} is a file, not a folder")
    if path.is_dir() and any(path.iterdir()):
        raise ValueError(f"out {str(path)!r} is not empty; resume the run there or pick a new folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
        probe = path / ".write-test"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise ValueError(f"out {str(path)!r} cannot be written: {exc.strerror or exc}") from exc
    return path


def load_run(out: str | os.PathLike) -> RunConfig:
    """The configuration of the run in ``out``.

    ``ValueError`` if there is none or the folder cannot be written; :class:`JournalError` naming
    ``run.json`` if that is not a run configuration this version reads.
    """
    path = Path(out) / RUN_FILE
    if not path.is_file():
        raise ValueError(f"out {str(Path(out))!r} holds no run to resume (no {RUN_FILE})")
    if not os.access(Path(out), os.W_OK):
        raise ValueError(f"out {str(Path(out))!r} cannot be written")
    data = read_json(path)
    try:
        if not isinstance(data, dict):
            raise TypeError(f"not a JSON object but {type(data).__name__}")
        if data.get("format") != RUN_FORMAT:
            raise ValueError(f"unsupported run format {data.get('format')!r} (this version writes {RUN_FORMAT})")
        config = RunConfig.from_json(data["config"]).validated()
        if config.batch is None:
            raise ValueError("batch must be an integer >= 1, got None")
        return config
    except KeyError as exc:
        raise JournalError(f"{path}: not a run configuration: no field {exc.args[0]!r}") from exc
    except (TypeError, ValueError) as exc:
        raise JournalError(f"{path}: not a run configuration this version reads: {exc}") from exc


def write_run_file(run_dir: Path, config: RunConfig, space: SearchSpace) -> None:
    write_json_atomic(run_dir / RUN_FILE, {
        "format": RUN_FORMAT, "config": config.to_json(), "search_space": space.describe(),
        "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    })


def create_run(out: str | os.PathLike, config: RunConfig, workers: int | None = None) -> Path:
    """Check ``config`` and start a run folder ``out`` holding its ``run.json`` (no simulation); a
    default batch is fixed for ``workers`` (default: this machine's CPUs, :meth:`RunConfig.for_workers`).

    Raises ``ValueError`` for a bad argument or a folder that is not empty or cannot be written.
    """
    config = config.for_workers(workers or os.cpu_count() or 1).validated()
    space = SearchSpace.for_env(**config.env)
    run_dir = prepare_run_dir(out)
    write_run_file(run_dir, config, space)
    return run_dir


def optimize(task: str = TrialConfig.task, mode: str | None = TrialConfig.mode, *, out: str | os.PathLike,
             optimizer: str = RunConfig.optimizer, budget: int | None = RunConfig.budget,
             time: float | str | None = RunConfig.time, batch: int | None = RunConfig.batch,
             seed: int = RunConfig.seed, early_stop: int | None = RunConfig.early_stop,
             infeasible: str = RunConfig.infeasible, max_suggestions: int | None = RunConfig.max_suggestions,
             initial: int | None = RunConfig.initial, handover: int | None = RunConfig.handover,
             warm_start: list[Any] | None = RunConfig.warm_start, workers: int | None = None,
             backend: str = DEFAULT_BACKEND, address: str | None = None, progress: bool = True,
             overlap: bool = True, **env_kwargs: Any) -> OptimizationResult:
    """Optimise the 8 CPG parameters for ``task`` and ``mode`` in a new run folder ``out``.

    Example (from a notebook)::

        from baselines import optimize
        result = optimize(task="x+", mode="fast", budget=50, batch=8, out="runs/x", seed=0)
        result = optimize(task="x+", mode="fast", time="30m", optimizer="hebo-cmaes", out="runs/x30")
        result.best_reward, result.best_params

    The run options (``optimizer``, ``budget``, ``time`` [s, or a duration such as ``"30m"``],
    ``batch``, ``seed``, ``early_stop``, ``infeasible``, ``max_suggestions``, ``initial``,
    ``handover``, ``warm_start``: parameter sets, see
    :func:`baselines.optimization.warm_start.warm_start_sets`) are :class:`RunConfig`'s, with its
    defaults. ``env_kwargs`` go to ``OriPixel-v0``: any setting of a trial in
    :mod:`oripixel_gym.core.config` (obj, duration [s], settle [s], friction, servo_kp, rows, cols,
    control_rate [Hz], ...). Everything is checked before any simulation (``ValueError`` naming
    the bad argument). ``workers``: parallel evaluations (default: CPUs); ``backend``: "local"
    threads or "ray" tasks on the cluster at ``address``; ``overlap``: compute an asking-ahead
    optimiser's next batch beside the simulations (False: in turn; the same journal).
    Interrupting (``KeyboardInterrupt``) keeps every finished evaluation; :func:`resume` continues.
    """
    config = RunConfig(env={"task": task, "mode": mode, **env_kwargs}, optimizer=optimizer, budget=budget,
                       time=time, batch=batch, seed=seed, early_stop=early_stop, infeasible=infeasible,
                       max_suggestions=max_suggestions, initial=initial, handover=handover, warm_start=warm_start)
    workers = validate_execution(workers, backend, address)
    run_dir = create_run(out, config, workers)
    return resume(run_dir, workers=workers, backend=backend, address=address, progress=progress, overlap=overlap)


def resume(out: str | os.PathLike, *, workers: int | None = None, backend: str = DEFAULT_BACKEND,
           address: str | None = None, progress: bool = True, overlap: bool = True) -> OptimizationResult:
    """Run, or continue, the run in ``out``: its ``run.json`` fixes everything but how it is executed
    (``workers``, ``backend``, ``address``, ``progress``, ``overlap``: see :func:`optimize`).

    A complete run is not evaluated again; its output files are rewritten from the journal.
    Raises :class:`~oripixel_gym.run_folder.lock.RunLockedError` if another writer holds the folder, and
    :class:`JournalError` if the folder's files are inconsistent.
    """
    config = load_run(out)
    workers = validate_execution(workers, backend, address)
    with RunLock(out):
        return _execute(Path(out), config, SearchSpace.for_env(**config.env), workers, backend, address, progress,
                        overlap)


def _batch_coords(records: list[dict[str, Any]]) -> tuple[np.ndarray, np.ndarray]:
    return np.array([r["x"] for r in records], dtype=float), np.array([r["J"] for r in records], dtype=float)


def batch_layout(config: RunConfig, by_index: dict[int, dict[str, Any]], upto: int = 0
                 ) -> tuple[list[tuple[int, int]], bool]:
    """(start, size) of each batch whose place the journal fixes, and whether the layout stopped at
    an incomplete batch. It covers every journaled evaluation and at least batches 0..``upto``.

    A batch's size is :meth:`RunConfig.next_batch_size` of the budget used before it. Counting every
    suggestion, or with no budget, the layout is fixed in advance; counting simulated trials
    against a budget, a batch is placed only once every batch before it is journaled in full.
    """
    layout: list[tuple[int, int]] = []
    start = used = 0
    last = max(by_index, default=-1)
    while True:
        size = config.next_batch_size(start, used)
        if size <= 0 or (start > last and len(layout) > upto):
            return layout, False
        layout.append((start, size))
        members = [by_index.get(i) for i in range(start, start + size)]
        if not config.fixed_layout and any(m is None for m in members):
            return layout, True
        used += sum(1 if m is None else config.counted(m) for m in members)
        start += size


def resume_plan(config: RunConfig, records: list[dict[str, Any]], pending: PendingBatch | None,
                final: bool = False) -> tuple[list[tuple[np.ndarray, np.ndarray]], PendingBatch | None]:
    """Split a journal into the batches told to the optimiser and the batch still being evaluated.

    ``final``: the run is over (its time is spent), so its last batch may be incomplete.
    Raises :class:`JournalError` if the journal does not belong to ``config`` or does not match
    the pending batch.
    """
    by_index = {r["i"]: r for r in records}
    layout, stopped_incomplete = batch_layout(config, by_index, 0 if pending is None else pending.batch)
    batch_of = {i: k for k, (start, size) in enumerate(layout) for i in range(start, start + size)}
    end = layout[-1][0] + layout[-1][1] if layout else 0
    by_batch: dict[int, list[dict[str, Any]]] = {}
    for record in records:
        if record["i"] not in batch_of or record["batch"] != batch_of[record["i"]]:
            if stopped_incomplete and record["i"] >= end:
                raise JournalError(f"batch {len(layout) - 1} is incomplete although later batches were started "
                                   f"(evaluation {record['i']})")
            raise JournalError(f"evaluation {record['i']} (batch {record['batch']}) does not fit budget "
                               f"{config.budget} and batch {config.batch}")
        if record["seed"] != config.seed:
            raise JournalError(f"evaluation {record['i']} has seed {record['seed']}, the run {config.seed}")
        by_batch.setdefault(record["batch"], []).append(record)
    last = max(by_batch, default=-1)
    if pending is not None and not final:
        if pending.batch not in (last, last + 1):
            raise JournalError(f"{PENDING_FILE} holds batch {pending.batch} but the journal ends in batch {last}")
        if (pending.batch >= len(layout) or pending.start != layout[pending.batch][0]
                or len(pending.coords) != layout[pending.batch][1]):
            raise JournalError(f"{PENDING_FILE} holds batch {pending.batch} with {len(pending.coords)} suggestions "
                               f"from evaluation {pending.start}, which does not fit budget {config.budget} and "
                               f"batch {config.batch}")
    missing = [k for k in range(last) if len(by_batch.get(k, [])) != layout[k][1]]
    if missing:
        raise JournalError(f"batches {missing} are incomplete although later batches were started")
    told = [_batch_coords(by_batch[k]) for k in range(last)]
    last_complete = last >= 0 and len(by_batch[last]) == layout[last][1]
    current = None
    if pending is not None and not final and not (pending.batch == last and last_complete):
        current = pending
        for record in by_batch.get(pending.batch, []):
            if not np.array_equal(np.asarray(record["x"], float), pending.coords[record["i"] - pending.start]):
                raise JournalError(f"evaluation {record['i']} does not match the pending batch's suggestion")
    if last_complete:
        told.append(_batch_coords(by_batch[last]))
    elif last >= 0 and current is None and not final:
        raise JournalError(f"batch {last} is incomplete and {PENDING_FILE} does not hold it")
    return told, current


def ahead_plan(config: RunConfig, told: list[tuple[np.ndarray, np.ndarray]], current: PendingBatch | None,
               ahead: PendingBatch | None) -> tuple[PendingBatch | None, PendingBatch | None]:
    """(batch to evaluate, batch asked ahead) after :func:`resume_plan`, given ``next_batch.json``'s
    batch ``ahead``: it follows the current batch, or becomes the current one if the pending batch
    is told; a copy of a batch already taken up (a kill after its promotion) is dropped.
    :class:`JournalError` if it follows neither."""
    if ahead is None:
        return current, None
    following = current.batch + 1 if current is not None else len(told)
    if ahead.batch < following:
        return current, None
    start = current.start + len(current.coords) if current is not None else sum(len(c) for c, _ in told)
    size = config.next_batch_size(start, start)
    if ahead.batch != following or ahead.start != start or len(ahead.coords) != size or not config.fixed_layout:
        raise JournalError(f"{NEXT_FILE} holds batch {ahead.batch} with {len(ahead.coords)} suggestions from "
                           f"evaluation {ahead.start}, which does not follow batch {following - 1}")
    return (ahead, None) if current is None else (current, ahead)


def cap_message(config: RunConfig, records: list[dict[str, Any]]) -> str:
    """Why a run stopped at its cap on suggestions."""
    used = sum(config.counted(r) for r in records)
    return (f"stopped at the cap of {config.cap} suggestions with only {used} of the budget of {config.budget} "
            f"simulated trials spent: the other {len(records) - used} suggestions left the IK workspace. "
            f"Raise max_suggestions (--max-suggestions), or use infeasible='project' (--infeasible project)")


def _write_outputs(run_dir: Path, config: RunConfig, records: list[dict[str, Any]], complete: bool,
                   stopped: bool, capped: bool = False) -> None:
    best = best_record(records)
    write_json_atomic(run_dir / BEST_FILE, {
        "optimizer": config.optimizer, "task": config.env["task"], "mode": config.env.get("mode", "custom"),
        "seed": config.seed, "evaluations": len(records), "budget": config.budget, "time": config.time,
        "elapsed": run_clock(records), "complete": complete, "timed_out": timed_out(config, records),
        "stopped_early": stopped, "infeasible": config.infeasible,
        "simulated": sum(bool(r["feasible"]) for r in records), "capped": capped,
        "cap_message": cap_message(config, records) if capped else None, "best": best,
        "best_params": None if best is None else dict(zip(PARAM_NAMES, params_vector(best).tolist())),
    })
    write_csv(records, run_dir / CSV_FILE)
    title = f"{config.optimizer} - task {config.env['task']}, {config.env.get('mode', 'custom')} mode, seed {config.seed}"
    plot_convergence(records, run_dir / PLOT_FILE, title)


class RunLoop:
    """The batches of one run, each in steps: :meth:`ask` a batch, :meth:`evaluate` it,
    :meth:`record` each evaluation in the journal as it finishes, :meth:`tell` the optimiser;
    :meth:`ask_ahead` (when :meth:`can_ask_ahead`) asks for the next batch while one is evaluated.

    Built from the run folder, it starts where the journal, ``pending_batch.json`` and
    ``next_batch.json`` say the run stopped: the optimiser restored, an interrupted batch taken up
    again (:func:`resume_plan`, :func:`ahead_plan`). ``complete`` and ``stopped_early`` say whether
    the run is over; :meth:`clock` is the run's clock [s].
    """

    def __init__(self, run_dir: Path, config: RunConfig, space: SearchSpace, journal: Journal):
        self.config, self.space, self.journal = config, space, journal
        self.pending_path, self.next_path = run_dir / PENDING_FILE, run_dir / NEXT_FILE
        pending = PendingBatch.read(self.pending_path) if self.pending_path.exists() else None
        ahead = PendingBatch.read(self.next_path) if self.next_path.exists() else None
        self._check_dimensions(pending, ahead)
        final = timed_out(config, journal.records)
        self.told, self.current = resume_plan(config, journal.records, pending, final)
        self.current, self.ahead = (None, None) if final else ahead_plan(config, self.told, self.current, ahead)
        if self.current is not None and self.current is ahead:  # asked ahead, its predecessor told: it is pending now
            self.current.write(self.pending_path)
            self.next_path.unlink()
        workspace = Workspace.for_env(space, **config.env) if config.optimizer in WORKSPACE_OPTIMIZERS else None
        self.optimizer: Optimizer = make_optimizer(config.optimizer, space, config.seed, config.batch,
                                                   initial=config.initial, handover=config.handover,
                                                   workspace=workspace)
        self._feasible = feasibility_check(**config.env) if config.infeasible == "project" else None
        self._clock_start, self._session_start = run_clock(journal.records), time.monotonic()
        self.capped = False
        self.complete, self.stopped_early = self._status(at_batch_end=self.current is None)
        if not self.complete:
            self._restore(run_dir, pending)

    def _check_dimensions(self, *batches: PendingBatch | None) -> None:
        """Every journaled and saved suggestion has one coordinate per free parameter."""
        for record in self.journal.records:
            if len(record["x"]) != self.space.dim:
                raise JournalError(f"{self.journal.path}: evaluation {record['i']} has {len(record['x'])} "
                                   f"coordinates, the search space {self.space.dim}")
        for path, batch in zip((self.pending_path, self.next_path), batches):
            if batch is not None and batch.coords.shape[1] != self.space.dim:
                raise JournalError(f"{path}: suggestions of {batch.coords.shape[1]} coordinates, "
                                   f"the search space has {self.space.dim}")

    def _is_warm(self, batch: int) -> bool:
        return batch == 0 and self.config.n_warm > 0

    def _restore(self, run_dir: Path, pending: PendingBatch | None) -> None:
        """Show the optimiser the warm-start batch and bring it to its last ask (if any was made)."""
        told = self.told
        if told and self.config.n_warm:
            self.optimizer.warm(*told[0])
            told = told[1:]
        asked = [b for b in (self.current, self.ahead) if b is not None and not self._is_warm(b.batch)]
        last = asked[-1] if asked else None
        if not told and last is None:
            return
        if last is None and (pending is None or self._is_warm(pending.batch)):
            raise JournalError(f"{run_dir}: the journal has evaluations but {PENDING_FILE} is missing")
        state = (last or pending).state
        try:
            self.optimizer.restore(told, None if last is None else last.coords, state)
        except (KeyError, TypeError, ValueError) as exc:
            raise JournalError(f"{self.pending_path}: its optimiser state does not restore "
                               f"{self.config.optimizer}: {exc!r}") from exc

    def clock(self) -> float:
        """The run's clock [s]: the last journaled evaluation's when this session started, plus this
        session's wall time since."""
        return self._clock_start + time.monotonic() - self._session_start

    @property
    def used(self) -> int:
        """Budget used so far (evaluations, or simulated trials when infeasible ones are free)."""
        return sum(self.config.counted(r) for r in self.journal.records)

    @property
    def timed_out(self) -> bool:
        return timed_out(self.config, self.journal.records)

    def _status(self, at_batch_end: bool) -> tuple[bool, bool]:
        """(complete, stopped early); early stopping and the cap are decided at batch ends only."""
        records = self.journal.records
        rewards = np.array([r["reward"] for r in records], dtype=float)
        spent = (self.config.budget is not None and self.used >= self.config.budget) or self.timed_out
        cap = self.config.cap
        self.capped = at_batch_end and not spent and cap is not None and len(records) >= cap
        stopped = at_batch_end and not spent and early_stopped(rewards, self.config.early_stop)
        return spent or stopped or self.capped, stopped

    def ask(self) -> PendingBatch:
        """The batch to evaluate: the interrupted one, the one asked ahead, or a new one asked and saved
        before any evaluation."""
        if self.current is None:
            if self.ahead is not None:
                self.current, self.ahead = self.ahead, None
                self.current.write(self.pending_path)
                self.next_path.unlink(missing_ok=True)
            else:
                k, start = len(self.told), len(self.journal)
                self.current = self._new_batch(k, start, self.config.next_batch_size(start, self.used), None)
                self.current.write(self.pending_path)
        return self.current

    def can_ask_ahead(self) -> bool:
        """True if the optimiser may be asked for the batch after the current one now."""
        if self.current is None or self.ahead is not None or not self.config.fixed_layout:
            return False
        start = self.current.start + len(self.current.coords)
        return self.config.next_batch_size(start, start) > 0 and self.optimizer.asks_ahead()

    def ask_ahead(self) -> PendingBatch:
        """Ask for the batch after the current one (given as pending) and save it in ``next_batch.json``."""
        start = self.current.start + len(self.current.coords)
        self.ahead = self._new_batch(self.current.batch + 1, start, self.config.next_batch_size(start, start),
                                     self.current)
        self.ahead.write(self.next_path)
        return self.ahead

    def _new_batch(self, k: int, start: int, size: int, pending: PendingBatch | None) -> PendingBatch:
        """Batch ``k`` of ``size`` suggestions from evaluation ``start``: the warm-start sets, or asked."""
        if self._is_warm(k):
            free = [self.space.from_params(params_vector(s)) for s in self.config.warm_start[:size]]
            return PendingBatch(k, start, self.optimizer.encode(np.array(free)), {})
        coords = self.optimizer.ask(size) if pending is None else self.optimizer.ask(size, pending=pending.coords)
        projected = None
        if self._feasible is not None:
            coords, projected = self._project(coords)
        state = self.optimizer.state()
        if projected is not None:
            state = {**state, "projected": projected}
        return PendingBatch(k, start, coords, state)

    def _project(self, coords: np.ndarray) -> tuple[np.ndarray, list[bool]]:
        """The suggestions moved into the IK workspace, and which of them moved."""
        values = self.optimizer.decode(coords)
        moved = []
        out = np.array(coords, float)
        for j, free in enumerate(values):
            inside, was_moved = project(self.space, free, self._feasible)
            moved.append(bool(was_moved))
            if was_moved:
                out[j] = self.optimizer.encode(inside)
        return out, moved

    def evaluate(self, batch: PendingBatch, backend: Backend) -> Iterator[tuple[int, TrialResult, float]]:
        """Evaluate the batch's suggestions not journaled yet on ``backend``; yields (position in the
        batch, result, wall time [s]) as each finishes."""
        todo = [j for j in range(len(batch.coords)) if batch.start + j not in self.journal]
        for pos, result, wall in backend.evaluate([self._params(batch, j) for j in todo]):
            yield todo[pos], result, wall

    def record(self, batch: PendingBatch, j: int, result: TrialResult, wall: float) -> dict[str, Any]:
        """Journal evaluation ``j`` of ``batch`` (durable when this returns) at the run's clock; returns
        its journal line."""
        record = evaluation_record(batch.start + j, batch.batch, self._params(batch, j), batch.coords[j], result,
                                   self.config.seed, wall, self.clock())
        if "projected" in batch.state:
            record["projected"] = bool(batch.state["projected"][j])
        self.journal.append(record)
        return record

    def tell(self, batch: PendingBatch) -> None:
        """Tell the optimiser the costs of the fully journaled ``batch`` (the warm-start batch: show it);
        decide whether the run is over."""
        self.told.append(_batch_coords([r for r in self.journal.records if r["batch"] == batch.batch]))
        if self._is_warm(batch.batch):
            self.optimizer.warm(*self.told[-1])
        else:
            self.optimizer.tell(*self.told[-1])
        self.current = None
        self.complete, self.stopped_early = self._status(at_batch_end=True)

    def stop_at_time(self) -> None:
        """End the run at its time limit with the current batch as it is (its other evaluations abandoned)."""
        self.current = self.ahead = None
        self.complete, self.stopped_early = True, False

    def _params(self, batch: PendingBatch, j: int) -> np.ndarray:
        """The env's 8 parameters of suggestion ``j`` of ``batch``."""
        return self.space.to_params(self.optimizer.decode(batch.coords[j:j + 1])[0])


class ProgressBar:
    """Evaluations done out of the budget, with the best reward so far (silent if not ``enabled``)."""

    def __init__(self, config: RunConfig, records: list[dict[str, Any]], enabled: bool):
        self._config = config
        self._bar = tqdm(total=config.budget, initial=sum(config.counted(r) for r in records),
                         unit="sim" if config.counts_simulated else "eval", disable=not enabled,
                         desc=f"{config.optimizer} {config.env['task']}", dynamic_ncols=True)
        self._best: dict[str, Any] | None = None
        self._show_best(best_record(records))

    def _show_best(self, record: dict[str, Any] | None) -> None:
        if record is not None and (self._best is None or record["reward"] > self._best["reward"]):
            self._best = record
            self._bar.set_postfix_str(f"best reward {record['reward']:.5g}")

    def add(self, record: dict[str, Any]) -> None:
        """One more evaluation done."""
        self._show_best(record)
        self._bar.update(self._config.counted(record))

    def close(self) -> None:
        self._bar.close()


def _execute(run_dir: Path, config: RunConfig, space: SearchSpace, workers: int, backend_name: str,
             address: str | None, progress: bool, overlap: bool) -> OptimizationResult:
    journal = Journal(run_dir / JOURNAL_FILE, check=checked_evaluation)
    try:
        loop = RunLoop(run_dir, config, space, journal)
        _run_batches(run_dir, loop, workers, backend_name, address, progress, overlap)
    finally:
        journal.close()
    if loop.complete:
        loop.pending_path.unlink(missing_ok=True)
        loop.next_path.unlink(missing_ok=True)
    if loop.capped:
        warnings.warn(f"{run_dir}: {cap_message(config, journal.records)}", RuntimeWarning, stacklevel=3)
    return OptimizationResult(run_dir, config, journal.records, loop.complete, loop.stopped_early, loop.capped)


def _run_batches(run_dir: Path, loop: RunLoop, workers: int, backend_name: str, address: str | None,
                 progress: bool, overlap: bool) -> None:
    """Ask, evaluate, journal and tell batch after batch until ``loop`` is complete, asking ahead where
    the optimiser does (on a thread if ``overlap``); the output files always end up showing the
    journal on disk, even when interrupted."""
    config, journal = loop.config, loop.journal
    written = -1  # number of evaluations the output files show
    last_write = -math.inf
    bar = ProgressBar(config, journal.records, enabled=progress and not loop.complete)
    backend = None
    asker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="oripixel-ask") if overlap else None
    try:
        if not loop.complete:
            # An optimiser that asks ahead computes on a thread of this process: the simulations then run in
            # worker processes, so that their per-tick Python does not hold its interpreter lock.
            parallel = "processes" if config.optimizer in WORKSPACE_OPTIMIZERS else "threads"
            backend = make_backend(backend_name, config.env, workers, address, parallel=parallel)
        while not loop.complete:
            batch = loop.ask()
            ahead: Future | None = None
            if loop.can_ask_ahead():
                if asker is not None:
                    ahead = asker.submit(loop.ask_ahead)
                else:
                    loop.ask_ahead()
            try:
                with closing(loop.evaluate(batch, backend)) as results:
                    for j, result, wall in results:
                        bar.add(loop.record(batch, j, result, wall))
                        if loop.timed_out:
                            backend.cancel()  # the running evaluations still come and are journaled
            finally:
                if ahead is not None:
                    ahead.result()  # the optimiser is told only once its step is done (also when interrupted)
            if loop.timed_out and any(batch.start + j not in journal for j in range(len(batch.coords))):
                loop.stop_at_time()
            else:
                loop.tell(batch)
            # Counting simulated trials, a run may make thousands of (cheap) infeasible suggestions:
            # its outputs are then rewritten at most every OUTPUT_INTERVAL s (always at the end).
            if loop.complete or not config.counts_simulated or time.monotonic() - last_write >= OUTPUT_INTERVAL:
                _write_outputs(run_dir, config, journal.records, loop.complete, loop.stopped_early, loop.capped)
                written, last_write = len(journal), time.monotonic()
    finally:
        bar.close()
        if asker is not None:
            asker.shutdown(wait=True)
        if backend is not None:
            backend.close()
        on_disk = read_journal(journal.path, check=checked_evaluation)  # the truth if interrupted between a
        if written != len(on_disk):                                     # line's fsync and its bookkeeping
            _write_outputs(run_dir, config, on_disk, loop.complete, loop.stopped_early, loop.capped)
