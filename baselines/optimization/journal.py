"""The files of an optimisation run, written as it goes.

A run folder holds:

``run.json``
    the run's configuration (optimiser, budget, batch, seed, early stopping, env arguments,
    search space), written once at the start; ``--resume`` reads it.
``journal.jsonl``
    one JSON line per evaluation, appended and fsync'd as each evaluation finishes (within a
    batch, in completion order): ``i`` (evaluation index), ``batch``, ``params`` (the 8 CPG
    parameters by name, env units), ``x`` (the optimiser's own coordinates), ``reward``, ``J``,
    ``feasible``, ``healthy`` and ``unhealthy_reason`` (the simulation's health check; older
    journals lack them and read as healthy), ``object_left_surface``, every metric of the env's
    ``info`` (``v`` [m/s], ``speed`` [m/s], ``omega`` [rad/s], ``max_roll``, ``max_pitch`` [rad],
    ``max_z``, ``z_std`` [m], ``displacement_x``, ``displacement_y`` [m], ``yaw_change`` [rad],
    ``mean_active_modules``), ``reward_terms``, ``seed``, ``wall_time`` [s] (the evaluation's own),
    ``elapsed`` [s] (the run's clock when the line was journaled: wall time since the run started,
    summed over its sessions; older journals lack it) and ``timestamp`` (Unix s).
``pending_batch.json``
    the batch being evaluated (its coordinates and the optimiser state right after it was
    asked), replaced atomically before each batch, removed when the run completes; with the
    journal it lets a killed run finish that batch without asking again.
``next_batch.json``
    the batch an optimiser that asks ahead (``hebo-feasible``, ``hebo-cmaes``) computed while the
    pending batch ran; it becomes the pending batch when that one is told (a copy left behind by a
    kill in between is recognised by its batch number and ignored).
``best.json``, ``evaluations.csv``, ``convergence.png``
    the best evaluation, the journal as a table sorted by ``i``, and the best reward so far
    against evaluations; rewritten at the end of every batch and at the end of the run.
``run.lock``
    present while a process writes the run (:mod:`oripixel_gym.run_folder.lock`).

A line or file that is not what this module writes is a :class:`JournalError` naming the file
(and the line): no malformed or non-finite result ever reaches an optimiser.
"""

from __future__ import annotations

import csv
import math
import numbers
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable

import numpy as np

from oripixel_gym.core.cpg import PARAM_NAMES
from oripixel_gym.core.metrics import METRIC_NAMES
from oripixel_gym.core.trial import TrialResult
from oripixel_gym.run_folder import journal as run_journal
from oripixel_gym.run_folder.files import RunFolderError, atomic_write, read_json, write_json_atomic

RUN_FILE = "run.json"
JOURNAL_FILE = "journal.jsonl"
PENDING_FILE = "pending_batch.json"
NEXT_FILE = "next_batch.json"
BEST_FILE = "best.json"
CSV_FILE = "evaluations.csv"
PLOT_FILE = "convergence.png"

INFO_FIELDS = ("J", "feasible", "healthy", "unhealthy_reason", "object_left_surface", *METRIC_NAMES,
               "mean_active_modules")
# What a record holds for an info field the env did not report (the health check is newer than
# some journals): healthy, no reason; any other field 0.
INFO_DEFAULTS: dict[str, Any] = {"healthy": True, "unhealthy_reason": None}


# The optimiser's name for a run folder file that is not what this module writes (its API raises it).
JournalError = RunFolderError


def _plain(value: Any) -> Any:
    """numpy scalars and arrays as JSON-ready Python values."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def evaluation_record(i: int, batch: int, params: np.ndarray, coords: np.ndarray, result: TrialResult,
                      seed: int, wall_time: float, elapsed: float) -> dict[str, Any]:
    """The journal line of evaluation ``i`` (``wall_time`` [s]: its own; ``elapsed`` [s]: the run's clock)."""
    info = result.info
    record: dict[str, Any] = {
        "i": int(i), "batch": int(batch),
        "params": {name: float(v) for name, v in zip(PARAM_NAMES, np.asarray(params, float))},
        "x": [float(v) for v in np.asarray(coords, float)],
        "reward": float(result.reward),
    }
    record.update({name: _plain(info.get(name, INFO_DEFAULTS.get(name, 0.0))) for name in INFO_FIELDS})
    record["reward_terms"] = _plain(info.get("reward_terms", {}))
    record.update(seed=int(seed), wall_time=float(wall_time), elapsed=float(elapsed), timestamp=time.time())
    return record


def params_vector(record: dict[str, Any]) -> np.ndarray:
    """The 8 CPG parameters of a journal record, ordered as ``PARAM_NAMES``."""
    return np.array([record["params"][name] for name in PARAM_NAMES], dtype=float)


def _is_int(value: Any) -> bool:
    return isinstance(value, numbers.Integral) and not isinstance(value, bool)


def _is_finite(value: Any) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)


def checked_evaluation(record: dict[str, Any]) -> dict[str, Any]:
    """``record`` checked as a line :func:`evaluation_record` writes, the health fields filled in
    where an older journal lacks them; ``ValueError`` naming the first bad field.

    What an optimiser is told or a resume relies on must be there and finite: ``batch`` and
    ``seed`` (integers >= 0; ``i`` is checked on every line read), ``x``, every parameter,
    ``reward`` and ``J``; ``feasible`` and ``healthy`` are booleans; ``elapsed``, where present, a
    finite number of seconds >= 0 (a time limit counts with it). Metrics may be NaN (an
    unhealthy trial keeps them as measured).
    """
    for name in ("batch", "seed"):
        if not _is_int(record.get(name)) or record[name] < 0:
            raise ValueError(f"{name} must be an integer >= 0, got {record.get(name)!r}")
    x = record.get("x")
    if not isinstance(x, list) or not x or not all(_is_finite(v) for v in x):
        raise ValueError(f"x must be a non-empty list of finite numbers, got {x!r}")
    params = record.get("params")
    if not isinstance(params, dict) or not all(_is_finite(params.get(name)) for name in PARAM_NAMES):
        raise ValueError(f"params must map each of {list(PARAM_NAMES)} to a finite number, got {params!r}")
    for name in ("reward", "J"):
        if not _is_finite(record.get(name)):
            raise ValueError(f"{name} must be a finite number, got {record.get(name)!r}")
    if not isinstance(record.get("feasible"), bool):
        raise ValueError(f"feasible must be true or false, got {record.get('feasible')!r}")
    if "elapsed" in record and not (_is_finite(record["elapsed"]) and record["elapsed"] >= 0.0):
        raise ValueError(f"elapsed must be a finite number of seconds >= 0, got {record['elapsed']!r}")
    record = {**record, **{name: record.get(name, default) for name, default in INFO_DEFAULTS.items()}}
    if not isinstance(record["healthy"], bool):
        raise ValueError(f"healthy must be true or false, got {record['healthy']!r}")
    if record["unhealthy_reason"] is not None and not isinstance(record["unhealthy_reason"], str):
        raise ValueError(f"unhealthy_reason must be a string or null, got {record['unhealthy_reason']!r}")
    return record


RecordCheck = Callable[[dict[str, Any]], dict[str, Any]]


def evaluation_index(record: dict[str, Any]) -> int:
    """A journal line's key: its evaluation index ``i`` (``ValueError`` unless an integer >= 0)."""
    if not _is_int(record.get("i")) or record["i"] < 0:
        raise ValueError(f"no evaluation index: i must be an integer >= 0, got {record.get('i')!r}")
    return record["i"]


def read_journal(path: Path, repair: bool = False, check: RecordCheck | None = None) -> list[dict[str, Any]]:
    """The evaluations of a journal file in index order (none if it does not exist), as
    :func:`oripixel_gym.run_folder.journal.read_journal` reads them keyed by ``i``: a last line a
    kill left unfinished is ignored (with ``repair`` cut off the file); any other bad line (not
    JSON, not an object with an integer ``i``, or refused by ``check``, e.g.
    :func:`checked_evaluation`, which may also fill it in), or an index seen twice, is a
    :class:`JournalError` naming the file and the line."""
    return run_journal.read_journal(path, evaluation_index, validate=check, what="evaluation", repair=repair)


class Journal(run_journal.Journal):
    """Append-only JSON-lines journal of evaluations keyed by their index ``i``, one ``fsync`` per
    line (:class:`oripixel_gym.run_folder.journal.Journal`).

    Opening an existing journal reads it and cuts off a last line that a kill left unfinished
    (see :func:`read_journal`). ``check`` (e.g. :func:`checked_evaluation`) vets every record
    read and every record appended.
    """

    def __init__(self, path: Path, check: RecordCheck | None = None):
        super().__init__(path, evaluation_index, validate=check, what="evaluation")


def best_record(records: Iterable[dict[str, Any]]) -> dict[str, Any] | None:
    """The record with the highest reward (the earliest on ties), or None."""
    best = None
    for record in records:
        if best is None or record["reward"] > best["reward"]:
            best = record
    return best


def run_clock(records: Iterable[dict[str, Any]]) -> float:
    """The run's clock [s] at its last journaled evaluation (0 if none; older journals count as 0)."""
    return max((float(r.get("elapsed", 0.0)) for r in records), default=0.0)


def best_so_far(records: list[dict[str, Any]]) -> np.ndarray:
    """Best reward after each evaluation, records in index order."""
    return np.maximum.accumulate(np.array([r["reward"] for r in records], dtype=float))


CSV_COLUMNS = ("i", "batch", *PARAM_NAMES, "reward", *INFO_FIELDS, "seed", "wall_time", "elapsed", "timestamp")


def write_csv(records: list[dict[str, Any]], path: Path) -> None:
    """The journal as a CSV table, one row per evaluation in index order, parameters as columns."""
    with atomic_write(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=CSV_COLUMNS, extrasaction="ignore")
        writer.writeheader()
        for record in records:
            writer.writerow({**record, **record["params"]})


@dataclass(frozen=True)
class PendingBatch:
    """The batch being evaluated: where it starts, the optimiser's coordinates, its state after asking."""

    batch: int
    start: int
    coords: np.ndarray
    state: dict[str, Any]

    def to_json(self) -> dict[str, Any]:
        return {"batch": self.batch, "start": self.start, "x": self.coords.tolist(), "state": self.state}

    @classmethod
    def from_json(cls, data: Any) -> "PendingBatch":
        """The batch ``to_json`` wrote; ``ValueError`` naming the first field that is not what it writes."""
        if not isinstance(data, dict):
            raise ValueError(f"not a JSON object but {type(data).__name__}")
        for name in ("batch", "start"):
            if not _is_int(data.get(name)) or data[name] < 0:
                raise ValueError(f"{name} must be an integer >= 0, got {data.get(name)!r}")
        try:
            coords = np.array(data.get("x"), dtype=float)
        except (TypeError, ValueError):
            coords = np.empty(0)
        if coords.ndim != 2 or not coords.size or not np.all(np.isfinite(coords)):
            raise ValueError(f"x must be a non-empty table of finite numbers, got {data.get('x')!r}")
        if not isinstance(data.get("state"), dict):
            raise ValueError(f"state must be a JSON object, got {data.get('state')!r}")
        return cls(int(data["batch"]), int(data["start"]), coords, dict(data["state"]))

    def write(self, path: Path) -> None:
        """Save the batch in ``path``, replacing the one there atomically."""
        write_json_atomic(path, self.to_json())

    @classmethod
    def read(cls, path: Path) -> "PendingBatch":
        """The pending batch in ``path``; :class:`JournalError` naming the file if it is not one."""
        try:
            return cls.from_json(read_json(path))
        except ValueError as exc:
            raise JournalError(f"{path}: not a pending batch: {exc}") from exc
