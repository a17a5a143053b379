"""The files of an optimisation run, written as it goes.

A run folder holds:

``run.json``
    the run's configuration (optimiser, budget, batch, seed, early stopping, env arguments,
    search space), written once at the start; ``--resume`` reads it.
``journal.jsonl``
    one JSON line per evaluation, appended and fsync'd as each evaluation finishes (within a
    batch, in completion order): ``i`` (evaluation index), ``batch``, ``params`` (the 8 CPG
    parameters by name, env units), ``x`` (the optimiser's own coordinates), ``reward``, ``J``,
    ``feasible``, ``object_left_surface``, every metric of the env's ``info`` (``v`` [m/s],
    ``speed`` [m/s], ``omega`` [rad/s], ``max_roll``, ``max_pitch`` [rad], ``max_z``, ``z_std`` [m],
    ``displacement_x``, ``displacement_y`` [m], ``yaw_change`` [rad], ``mean_active_modules``),
    ``reward_terms``, ``seed``, ``wall_time`` [s] (the evaluation's own) and ``timestamp`` (Unix s).
``pending_batch.json``
    the batch being evaluated (its coordinates and the optimiser state right after it was
    asked), replaced atomically before each batch, removed when the run completes; with the
    journal it lets a killed run finish that batch without asking again.
``best.json``, ``evaluations.csv``, ``convergence.png``
    the best evaluation, the journal as a table sorted by ``i``, and the best reward so far
    against evaluations; rewritten at the end of every batch and at the end of the run.
"""

from __future__ import annotations

import csv
import json
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

import numpy as np

from oripixel_gym.cpg import PARAM_NAMES
from oripixel_gym.trial import TrialResult
from oripixel_gym.metrics import METRIC_NAMES

RUN_FILE = "run.json"
JOURNAL_FILE = "journal.jsonl"
PENDING_FILE = "pending_batch.json"
BEST_FILE = "best.json"
CSV_FILE = "evaluations.csv"
PLOT_FILE = "convergence.png"

INFO_FIELDS = ("J", "feasible", "object_left_surface", *METRIC_NAMES, "mean_active_modules")


class JournalError(RuntimeError):
    """A run folder's files are inconsistent (a corrupt line, a duplicate index, ...)."""


def write_json_atomic(path: Path, data: Any) -> None:
    """Write ``data`` as JSON to ``path`` so that a reader sees the old or the new file, never half."""
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", encoding="utf-8") as fh:
        json.dump(data, fh, indent=2)
        fh.write("\n")
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def read_json(path: Path) -> Any:
    with open(path, encoding="utf-8") as fh:
        return json.load(fh)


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
                      seed: int, wall_time: float) -> dict[str, Any]:
    """The journal line of evaluation ``i``."""
    info = result.info
    record: dict[str, Any] = {
        "i": int(i), "batch": int(batch),
        "params": {name: float(v) for name, v in zip(PARAM_NAMES, np.asarray(params, float))},
        "x": [float(v) for v in np.asarray(coords, float)],
        "reward": float(result.reward),
    }
    record.update({name: _plain(info.get(name, 0.0)) for name in INFO_FIELDS})
    record["reward_terms"] = _plain(info.get("reward_terms", {}))
    record.update(seed=int(seed), wall_time=float(wall_time), timestamp=time.time())
    return record


def params_vector(record: dict[str, Any]) -> np.ndarray:
    """The 8 CPG parameters of a journal record, ordered as ``PARAM_NAMES``."""
    return np.array([record["params"][name] for name in PARAM_NAMES], dtype=float)


def read_journal(path: Path, repair: bool = False) -> list[dict[str, Any]]:
    """The records of a journal file in index order (none if it does not exist).

    A last line that a kill left unfinished (no newline, or not valid JSON) is ignored, and with
    ``repair`` cut off the file; any other bad line, or an index seen twice, is a :class:`JournalError`.
    """
    path = Path(path)
    if not path.exists():
        return []
    data = path.read_bytes()
    lines = data.split(b"\n")
    complete, tail = lines[:-1], lines[-1]  # tail: bytes after the last newline
    records, good_bytes = [], 0
    for n, line in enumerate(complete):
        try:
            record = json.loads(line)
        except json.JSONDecodeError as exc:
            if n == len(complete) - 1 and not tail:
                break  # a final line cut short and newline-terminated by chance: drop it
            raise JournalError(f"{path}: line {n + 1} is not valid JSON ({exc})") from exc
        records.append(record)
        good_bytes += len(line) + 1
    if repair and good_bytes != len(data):
        with open(path, "r+b") as fh:  # drop the unfinished last line before appending
            fh.truncate(good_bytes)
            fh.flush()
            os.fsync(fh.fileno())
    by_index: dict[int, dict[str, Any]] = {}
    for record in records:
        if record["i"] in by_index:
            raise JournalError(f"{path}: evaluation {record['i']} appears twice")
        by_index[record["i"]] = record
    return [by_index[i] for i in sorted(by_index)]


class Journal:
    """Append-only JSON-lines journal of evaluations, one ``fsync`` per line.

    Opening an existing journal reads it and cuts off a last line that a kill left unfinished
    (see :func:`read_journal`).
    """

    def __init__(self, path: Path):
        self.path = Path(path)
        self._by_index = {r["i"]: r for r in read_journal(self.path, repair=True)}
        self._fh = open(self.path, "a", encoding="utf-8")

    def append(self, record: dict[str, Any]) -> None:
        """Write one evaluation and make it durable before returning."""
        if record["i"] in self._by_index:
            raise JournalError(f"evaluation {record['i']} is already in the journal")
        self._fh.write(json.dumps(record) + "\n")
        self._fh.flush()
        os.fsync(self._fh.fileno())
        self._by_index[record["i"]] = record

    @property
    def records(self) -> list[dict[str, Any]]:
        """Every evaluation so far, in index order."""
        return [self._by_index[i] for i in sorted(self._by_index)]

    def __contains__(self, i: int) -> bool:
        return i in self._by_index

    def __len__(self) -> int:
        return len(self._by_index)

    def close(self) -> None:
        self._fh.close()


def best_record(records: Iterable[dict[str, Any]]) -> dict[str, Any] | None:
    """The record with the highest reward (the earliest on ties), or None."""
    best = None
    for record in records:
        if best is None or record["reward"] > best["reward"]:
            best = record
    return best


def best_so_far(records: list[dict[str, Any]]) -> np.ndarray:
    """Best reward after each evaluation, records in index order."""
    return np.maximum.accumulate(np.array([r["reward"] for r in records], dtype=float))


CSV_COLUMNS = ("i", "batch", *PARAM_NAMES, "reward", *INFO_FIELDS, "seed", "wall_time", "timestamp")


def write_csv(records: list[dict[str, Any]], path: Path) -> None:
    """The journal as a CSV table, one row per evaluation in index order, parameters as columns."""
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=CSV_COLUMNS, extrasaction="ignore")
        writer.writeheader()
        for record in records:
            writer.writerow({**record, **record["params"]})
    os.replace(tmp, path)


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
    def from_json(cls, data: dict[str, Any]) -> "PendingBatch":
        return cls(int(data["batch"]), int(data["start"]), np.array(data["x"], dtype=float), dict(data["state"]))
