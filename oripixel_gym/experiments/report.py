"""``oripixel-report``: this simulation next to the paper's claims, as one markdown page with figures.

    oripixel-report [--out runs/report] [--runs runs] [--run-missing] [--no-progress]

Writes ``OUT/report.md`` (a table of claims: paper figure, simulation figure, difference, whether
they agree, and where the simulation figure comes from; then one section per claim) and its PNG
figures into ``OUT``.

What it runs by default (cheap, about a minute on one core): the published fast sets and the
smooth set of every direction on object i with the paper physics (Sec. II-B), the X+ direction's
sets on objects i-iv in the modes Table II tested them in (physics ``fast``, as the deformables ran),
and the four fast sets with the authors' leg order (section "Leg assignment"). Every trial's
figures are cached in ``OUT/trials.json`` by its full description, so a second run simulates nothing;
the cache is rewritten atomically after each trial, and a damaged one is said (a warning), moved
aside to ``trials.json.damaged`` and rebuilt. One report writes ``OUT`` at a time: a second one
is refused (exit status 2) while the first holds ``OUT/run.lock``
(:class:`~oripixel_gym.run_folder.lock.RunLock`).

What it reads from ``--runs`` (each optional; a missing one gives the row "not available: run
<command>", one that is damaged or not what its command writes "not available: <file>: <reason>",
naming the field): ``sweep-mass-width/`` and ``sweep-friction/`` (``oripixel-sweep``; ``sweep-*-quick/``
if only those exist), ``paper-cases/table.json`` (``python -m baselines.optimization.paper_cases``: the
optimiser table and the rotation cases), ``deformables/results_*.json`` (objects v and vi).
``--run-missing`` also runs the cheap missing pieces into ``OUT``: the quick sweeps
(``oripixel-sweep <sweep> --quick``, a few minutes on two cores) and objects v and vi under the X+
set. It never runs an optimiser.

Agreement: a figure agrees with the paper's when it lies within :data:`RELATIVE_TOLERANCE` of it
(the paper states no tolerance; this is the report's choice); a threshold read off a
sweep agrees when the paper's value lies between the sweep's grid points either side of it.
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import numbers
import os
import shutil
import sys
import time
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator

import numpy as np
from tqdm import tqdm

from ..core import kinematics
from ..core.config import TRIAL_PARTS, EnvConfig, SurfaceConfig
from ..core.geometry import quat_to_rpy
from ..core.kinematics import canfield_ik, workspace_map
from ..core.tasks import default_start_xy, make_task
from ..core.trial import TrialSettings
from ..run_folder.files import RunFolderError, read_json, write_text_atomic
from ..run_folder.lock import RunLock, RunLockedError
from ..sim.evaluation import evaluate_trial
from ..sim.simulation import SurfaceSimulator
from . import sweeps

# --- the paper's figures (prototype, object i; Sec. IV) -------------------------------------------
PROTOTYPE_SPEED_MM_S = {("fast", "y"): 30.0, ("fast", "x"): 25.0, ("smooth", "y"): 20.0, ("smooth", "x"): 17.0}
PROTOTYPE_Z_STD_MM = {"fast": 7.05, "smooth": 3.03}
PROTOTYPE_ROTATION_STD_RAD = {"fast": 0.0133, "smooth": 0.0091}
PROTOTYPE_ROTATION_RAD_S = {"cw": 0.079, "ccw": 0.063}
PAPER_COVERAGE_SPANS = sweeps.COVERAGE_THRESHOLD_SPANS  # "3 x 3 modules or more move robustly"
PAPER_FRICTION_THRESHOLD = 0.3  # "above 0.3 the velocity stabilises"
WORKSPACE_BANDS_M = ((0.010, 0.025), (0.025, 0.040), (0.040, 0.055))  # Fig. 2(b)'s height bands
# Table II's objects and the modes it tested each in.
TABLE_II_MODES = {"i": ("fast", "smooth"), "ii": ("fast", "smooth"), "iii": ("smooth",), "iv": ("fast",),
                  "v": ("fast",), "vi": ("fast",)}
DEFORMABLES = ("v", "vi")
RIGID = ("i", "ii", "iii", "iv")
# (object, mode) trials of the Table II section: every object fast, and smooth where Table II tested it.
OBJECT_TRIALS = tuple((n, "fast") for n in TABLE_II_MODES) + (("i", "smooth"), ("ii", "smooth"), ("iii", "smooth"))

RELATIVE_TOLERANCE = 0.25  # |simulation - paper| / paper at which a figure still agrees
# The settings fitted to the prototype's figures (python -m oripixel_gym.experiments.prototype_fit), shipped.
SHIPPED_FIT = Path(__file__).resolve().parents[2] / "envs_assets" / "prototype_fit.json"
TRIAL_DURATION = 5.0  # s of CPG, as in the paper's optimiser
MOVED_MM = 10.0  # displacement along the rigid plate's direction [mm] in 5 s that counts as moved
CACHE_FILE = "trials.json"
REPORT_FILE = "report.md"
# What a trial's figures hold (run_trial's keys): a cached entry without one of them is run again.
TRIAL_FIGURES = ("v", "speed", "displacement_x", "displacement_y", "z_std", "max_z", "yaw_change", "feasible",
                 "healthy", "unhealthy_reason", "yaw_std", "tilt_std", "wall_s")

LOG = logging.getLogger(__name__)

# The authors' model drives IK leg k on the seat at world azimuth 150, 30, 270 deg (k = 0, 1, 2);
# this package drives it on the seat at 30, 150, 270 deg. Per seat of this package's model (seat
# order 30, 150, 270 deg), the kinematic azimuth of the IK leg each order puts there [rad]:
LEG_ORDERS = {
    "package": (0.0, 2.0 * math.pi / 3.0, 4.0 * math.pi / 3.0),
    "authors": (2.0 * math.pi / 3.0, 0.0, 4.0 * math.pi / 3.0),
}

COMMANDS = {
    "mass-width": "oripixel-sweep mass-width",
    "friction": "oripixel-sweep friction",
    "paper-cases": "python -m baselines.optimization.paper_cases --out runs/paper-cases",
    "rotation": "python -m baselines.optimization.paper_cases --out runs/paper-cases --cases rotation-cw rotation-ccw",
    "deformables": "oripixel-report --run-missing",
}


# --- one row of the claims table ------------------------------------------------------------------
@dataclass(frozen=True)
class Row:
    """A claim of the paper and what this simulation says about it (``agrees``: None if not compared)."""

    claim: str
    paper: str
    simulation: str
    difference: str
    agrees: bool | None
    source: str

    def markdown(self) -> str:
        verdict = {True: "yes", False: "**no**", None: "n/a"}[self.agrees]
        cells = (self.claim, self.paper, self.simulation, self.difference, verdict, self.source)
        return "| " + " | ".join(c.replace("|", "/") for c in cells) + " |"


def _num(value: float) -> str:
    return f"{value:.3g}"


def relative_row(claim: str, paper: float, simulation: float, unit: str, source: str) -> Row:
    """The row of a figure compared within :data:`RELATIVE_TOLERANCE` of the paper's."""
    difference = simulation - paper
    relative = difference / paper
    return Row(claim, f"{_num(paper)} {unit}".strip(), f"{_num(simulation)} {unit}".strip(),
               f"{difference:+.3g} {unit} ({relative:+.0%})".replace("  ", " "), abs(relative) <= RELATIVE_TOLERANCE,
               source)


def threshold_row(claim: str, paper: float, simulation: float, grid: list[float], unit: str, source: str) -> Row:
    """The row of a threshold read off a sweep over ``grid``: it agrees when the paper's value lies
    between the grid points either side of the simulated threshold (the sweep cannot tell them apart)."""
    k = int(np.argmin(np.abs(np.asarray(grid) - simulation)))
    low, high = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    difference = simulation - paper
    return Row(claim, f"{_num(paper)} {unit}".strip(), f"{_num(simulation)} {unit}".strip(),
               f"{difference:+.3g} {unit} (grid points either side: {_num(low)}, {_num(high)})".replace("  ", " "),
               low - 1e-9 <= paper <= high + 1e-9, source)


def missing_row(claim: str, paper: str, command: str) -> Row:
    return Row(claim, paper, f"not available: run `{command}`", "", None, "")


def damaged_row(claim: str, paper: str, problem: str) -> Row:
    """The row of a claim whose input is there but cannot be used (``problem``: the file and why)."""
    return Row(claim, paper, f"not available: {problem}", "", None, "")


@dataclass
class Section:
    """One claim's section of the page: its rows of the claims table and its text (markdown)."""

    title: str
    rows: list[Row]
    body: str


# --- the inputs it reads, checked before use ------------------------------------------------------
def _is_number(value: object, finite: bool = True) -> bool:
    return (isinstance(value, numbers.Real) and not isinstance(value, bool)
            and (not finite or math.isfinite(value)))


def _require(ok: bool, path: Path, field: str, what: str, value: object) -> None:
    """``RunFolderError`` naming the file and the field unless ``ok``."""
    if not ok:
        shown = repr(value)
        raise RunFolderError(f"{path}: {field} must be {what}, got {shown if len(shown) <= 60 else shown[:57] + '...'}")


def _scored(path: Path, field: str, entry: object, metric: str) -> None:
    """A scored set (a JSON object with a finite ``reward`` and ``metric``)."""
    _require(isinstance(entry, dict), path, field, "a JSON object", entry)
    for name in ("reward", metric):
        _require(_is_number(entry.get(name)), path, f"{field}.{name}", "a finite number", entry.get(name))


def check_table(table: object, path: Path) -> dict:
    """``table`` (the paper-cases table read from ``path``) checked for every field the report reads;
    ``RunFolderError`` naming the file and the first bad field."""
    _require(isinstance(table, dict), path, "the table", "a JSON object", table)
    _require(isinstance(table.get("physics"), str), path, "physics", "a physics name", table.get("physics"))
    _require(table.get("rescore_physics") is None or isinstance(table["rescore_physics"], str), path,
             "rescore_physics", "a physics name or null", table.get("rescore_physics"))
    _require("budget" in table, path, "budget", "present", None)
    _require(isinstance(table.get("cases"), list), path, "cases", "a list", table.get("cases"))
    for k, case in enumerate(table["cases"]):
        at = f"cases[{k}]"
        _require(isinstance(case, dict), path, at, "a JSON object", case)
        for name in ("case", "task"):
            _require(isinstance(case.get(name), str), path, f"{at}.{name}", "a string", case.get(name))
        metric = case.get("metric")
        _require(metric in ("v", "omega"), path, f"{at}.metric", "'v' or 'omega'", metric)
        reference = case.get("reference")
        published = reference.get("published") if isinstance(reference, dict) else None
        _require(isinstance(published, dict), path, f"{at}.reference.published", "a JSON object", published)
        for physics, entry in published.items():
            if entry is not None:
                _scored(path, f"{at}.reference.published.{physics}", entry, metric)
        optimizers = case.get("optimizers")
        _require(isinstance(optimizers, dict), path, f"{at}.optimizers", "a JSON object", optimizers)
        for name, runs in optimizers.items():
            seeds = runs.get("seeds") if isinstance(runs, dict) else None
            _require(isinstance(seeds, list), path, f"{at}.optimizers.{name}.seeds", "a list", seeds)
            for j, seed in enumerate(seeds):
                field = f"{at}.optimizers.{name}.seeds[{j}]"
                _scored(path, field, seed, metric)
                _require("seed" in seed, path, f"{field}.seed", "present", None)
                if seed.get("rescore") is not None:
                    _scored(path, f"{field}.rescore", seed["rescore"], metric)
    return table


def check_summary(summary: object, path: Path, claim: "SweepClaim") -> dict:
    """A sweep's summary (read from ``path``, or summarised from its rows) checked for the fields
    ``claim`` reads; ``RunFolderError`` naming the file and the first bad field."""
    _require(isinstance(summary, dict), path, "the summary", "a JSON object", summary)
    grid = summary.get(claim.grid)
    _require(isinstance(grid, list) and bool(grid) and all(_is_number(v) for v in grid), path, claim.grid,
             "a non-empty list of finite numbers", grid)
    _require(isinstance(summary.get("cases"), dict), path, "cases", "a JSON object", summary.get("cases"))
    for name, case in summary["cases"].items():
        _require(isinstance(case, dict), path, f"cases.{name}", "a JSON object", case)
        value = case.get(claim.key)
        _require(claim.key in case and (value is None or _is_number(value)), path, f"cases.{name}.{claim.key}",
                 "a finite number or null", value)
        _require(_is_number(case.get(claim.reference), finite=False), path, f"cases.{name}.{claim.reference}",
                 "a number", case.get(claim.reference))
    return summary


def check_deformables(rows: object, path: Path) -> list:
    """The rows of a deformables result checked for the fields the report reads (of the X+ rows of
    objects v and vi); ``RunFolderError`` naming the file and the first bad field."""
    _require(isinstance(rows, list), path, "the results", "a list of rows", rows)
    for k, row in enumerate(rows):
        _require(isinstance(row, dict), path, f"row {k}", "a JSON object", row)
        if row.get("obj") in DEFORMABLES and row.get("label") == "X+":
            for name in ("v_mm_s", "dx_mm", "dy_mm"):
                _require(_is_number(row.get(name)), path, f"row {k}.{name}", "a finite number", row.get(name))
            _require(isinstance(row.get("healthy"), bool), path, f"row {k}.healthy", "true or false",
                     row.get("healthy"))
    return rows


# --- trials, cached -------------------------------------------------------------------------------
@contextmanager
def ik_leg_order(order: str) -> Iterator[None]:
    """Within the block the IK drives the seats in ``order`` (a key of :data:`LEG_ORDERS`).

    The inverse kinematics reads :data:`oripixel_gym.core.kinematics.IK_LEG_AZIMUTHS` when it is called;
    the model's seats (built from :mod:`oripixel_gym.core.constants`) stay where they are, so ``"authors"``
    gives the authors' model: their IK leg k on their seat k. Not thread-safe.
    """
    saved = kinematics.IK_LEG_AZIMUTHS
    kinematics.IK_LEG_AZIMUTHS = LEG_ORDERS[order]
    try:
        yield
    finally:
        kinematics.IK_LEG_AZIMUTHS = saved


def trial_spec(task: str, mode: str, params: np.ndarray, obj: str = "i", physics: str = "paper",
               leg_order: str = "package", start_xy: tuple[float, float] | None = None,
               settings: dict | None = None) -> dict:
    """Everything that decides a trial, JSON-friendly: it is the trial's cache key. ``settings``: more
    ``OriPixel-v0`` surface settings (a fitted simulation's, e.g.), in the key only when given."""
    spec = {"task": task, "mode": mode, "params": [float(p) for p in params], "obj": obj, "physics": physics,
            "duration": TRIAL_DURATION, "leg_order": leg_order,
            "start_xy": None if start_xy is None else [float(v) for v in start_xy]}
    if settings:
        spec["settings"] = dict(settings)
    return spec


def trial_key(spec: dict) -> str:
    return json.dumps(spec, sort_keys=True)


def rotation_std(quat: np.ndarray) -> dict[str, float]:
    """Std [rad] over a trial of the object's yaw (unwrapped) and the mean std of its roll and pitch."""
    rpy = quat_to_rpy(quat)
    return {"yaw_std": float(np.unwrap(rpy[:, 2]).std()), "tilt_std": float(rpy[:, :2].std(axis=0).mean())}


def run_trial(spec: dict) -> dict:
    """One trial of ``spec`` (:func:`trial_spec`): the package's metrics of it and its rotation std."""
    kwargs = {k: spec[k] for k in ("task", "mode", "obj", "physics", "duration")}
    if spec["start_xy"] is not None:
        kwargs["start_xy"] = tuple(spec["start_xy"])
    config = EnvConfig.from_kwargs(TRIAL_PARTS, record_trajectory=True, **kwargs, **spec.get("settings", {}))
    simulator = SurfaceSimulator(config.surface, config.trial.obj)
    start = time.perf_counter()
    with ik_leg_order(spec["leg_order"]):
        info = evaluate_trial(simulator, TrialSettings.from_config(config), np.array(spec["params"])).info
    figures = {k: info[k] for k in ("v", "speed", "displacement_x", "displacement_y", "z_std", "max_z",
                                    "yaw_change", "feasible", "healthy", "unhealthy_reason")}
    figures.update(rotation_std(info["trajectory"]["quat"]), wall_s=time.perf_counter() - start)
    return figures


TrialRunner = Callable[[dict], dict]


def read_cache(cache_path: Path) -> dict[str, dict]:
    """The trial cache in ``cache_path`` (none if there is none). A file that is not a cache is
    said (a warning), moved aside to ``<name>.damaged`` and started again; an entry without the
    figures of a trial is dropped (its trial runs again), also with a warning."""
    if not cache_path.exists():
        return {}
    try:
        cache = read_json(cache_path)
        _require(isinstance(cache, dict), cache_path, "the cache", "a JSON object of trial figures", cache)
    except RunFolderError as exc:
        damaged = cache_path.with_name(cache_path.name + ".damaged")
        os.replace(cache_path, damaged)
        LOG.warning("%s: moved to %s; every trial runs again", exc, damaged)
        return {}
    usable = {key: t for key, t in cache.items() if isinstance(t, dict) and all(f in t for f in TRIAL_FIGURES)}
    if len(usable) < len(cache):
        LOG.warning("%s: %d of %d entries are not a trial's figures; their trials run again", cache_path,
                    len(cache) - len(usable), len(cache))
    return usable


def cached_trials(specs: list[dict], runner: TrialRunner, cache_path: Path, progress: bool) -> list[dict]:
    """The figures of every spec: from ``cache_path`` (JSON, :func:`read_cache`) where there, else run
    and stored at once (the cache rewritten atomically after each trial)."""
    cache = read_cache(cache_path)
    todo = [s for s in specs if trial_key(s) not in cache]
    for spec in tqdm(todo, desc="oripixel-report trials", unit="trial", disable=not (progress and todo)):
        cache[trial_key(spec)] = runner(spec)
        write_text_atomic(cache_path, json.dumps(cache, indent=1))
    return [cache[trial_key(s)] for s in specs]


# --- the trials each section needs ----------------------------------------------------------------
def published_specs(settings: dict | None = None) -> dict[tuple[str, str], dict]:
    """Object i, paper physics: per (mode, direction) the set ``oripixel-sweep`` runs there (published
    fast sets; smooth: the published Y+ set, sigma + pi for y+ and x-); ``settings``: see :func:`trial_spec`."""
    return {(mode, d): trial_spec(d, mode, sweeps.sweep_params(d, mode), settings=settings) for mode in sweeps.MODES
            for d in sweeps.DIRECTIONS}


def object_specs(names: tuple[str, ...], settings: dict | None = None) -> dict[tuple[str, str], dict]:
    """The Table II trials of ``names`` (:data:`OBJECT_TRIALS`): the X+ direction's set of the mode,
    physics ``fast`` (the cloth needs it; objects v and vi ran so); ``settings``: see :func:`trial_spec`."""
    return {(n, mode): trial_spec("x+", mode, sweeps.sweep_params("x+", mode), obj=n, physics="fast",
                                  settings=settings)
            for n, mode in OBJECT_TRIALS if n in names}


def mirrored_start(task: str) -> tuple[float, float]:
    """The default start of ``task`` [m] mirrored in x about the middle of the default surface."""
    surface = SurfaceConfig()
    x, y = default_start_xy(make_task(task), surface.rows, surface.cols, surface.pitch)
    return float(surface.extent[0] - x), float(y)


def authors_order_specs() -> dict[str, dict]:
    """The four fast sets on object i, paper physics, with the authors' leg order, each from the
    mirror image of the start it has here (an X set then starts with room to travel the other way)."""
    specs = {}
    for direction in sweeps.DIRECTIONS:
        start = mirrored_start(direction) if direction[0] == "x" else None
        specs[direction] = trial_spec(direction, "fast", sweeps.sweep_params(direction, "fast"),
                                      leg_order="authors", start_xy=start)
    return specs


# --- section: fast vs smooth on object i --------------------------------------------------------
def _healthy(trials: list[dict]) -> list[dict]:
    return [t for t in trials if t["healthy"] and t["feasible"]]


def axis_speed_mm_s(trials: dict[tuple[str, str], dict], mode: str, axis: str) -> float:
    """Mean signed speed along the task direction [mm/s] of the two directions of ``axis``."""
    return float(np.mean([t["v"] for t in _healthy([trials[mode, axis + s] for s in "+-"])])) * 1e3


def mode_mean(trials: dict[tuple[str, str], dict], mode: str, figure: str) -> float:
    """Mean of ``figure`` over the four directions of ``mode``."""
    return float(np.mean([t[figure] for t in _healthy([trials[mode, d] for d in sweeps.DIRECTIONS])]))


HEADLINE_SOURCE = "this report: published sets, object i, physics paper, 5 s (`oripixel-report`)"


def headline_rows(trials: dict[tuple[str, str], dict], source: str, label: str = "") -> list[Row]:
    """The prototype's figures against the published sets' ``trials`` (claims end in ``label``)."""
    rows = [relative_row(f"{mode} mode speed along {axis.upper()} (mean of {axis}+ and {axis}-){label}",
                         PROTOTYPE_SPEED_MM_S[mode, axis], axis_speed_mm_s(trials, mode, axis), "mm/s", source)
            for mode in sweeps.MODES for axis in "yx"]
    z = {mode: mode_mean(trials, mode, "z_std") * 1e3 for mode in sweeps.MODES}
    yaw = {mode: mode_mean(trials, mode, "yaw_std") for mode in sweeps.MODES}
    rows += [relative_row(f"{mode} mode z std (mean of 4 directions){label}", PROTOTYPE_Z_STD_MM[mode], z[mode], "mm",
                          source) for mode in sweeps.MODES]
    rows += [relative_row(f"{mode} mode rotation (yaw) std (mean of 4 directions){label}",
                          PROTOTYPE_ROTATION_STD_RAD[mode], yaw[mode], "rad", source)
             for mode in sweeps.MODES]
    speed = {mode: np.mean([axis_speed_mm_s(trials, mode, a) for a in "xy"]) for mode in sweeps.MODES}
    paper_speed = {mode: np.mean([PROTOTYPE_SPEED_MM_S[mode, a] for a in "xy"]) for mode in sweeps.MODES}
    rows += [
        relative_row(f"smooth / fast speed ratio{label}", paper_speed["smooth"] / paper_speed["fast"],
                     speed["smooth"] / speed["fast"], "", source),
        relative_row(f"smooth / fast z std ratio{label}", PROTOTYPE_Z_STD_MM["smooth"] / PROTOTYPE_Z_STD_MM["fast"],
                     z["smooth"] / z["fast"], "", source),
        relative_row(f"smooth / fast rotation std ratio{label}",
                     PROTOTYPE_ROTATION_STD_RAD["smooth"] / PROTOTYPE_ROTATION_STD_RAD["fast"],
                     yaw["smooth"] / yaw["fast"], "", source),
    ]
    return rows


def headline_section(trials: dict[tuple[str, str], dict]) -> Section:
    rows = headline_rows(trials, HEADLINE_SOURCE)
    lines = ["Object i (300 x 300 mm plate), paper physics (Euler, 0.5 ms), 5 s of CPG from the middle of the side",
             "opposite the travel. Fast: the published set of each direction; smooth: the published smooth Y+ set",
             "(sigma + pi for y+ and x-; only Y+ was published). Speed: signed `v` along the task direction; z std:",
             "`z_std` of `oripixel_gym.core.metrics`; rotation std: std of the unwrapped yaw over the trial (the metrics",
             "have none; the paper does not say which angle, so the mean std of roll and pitch is listed too).", "",
             "| mode | direction | v [mm/s] | dx [mm] | dy [mm] | z std [mm] | yaw std [rad] | roll/pitch std [rad] "
             "| healthy |", "|---|---|---|---|---|---|---|---|---|"]
    for (mode, direction), t in trials.items():
        lines.append(f"| {mode} | {direction} | {t['v'] * 1e3:.2f} | {t['displacement_x'] * 1e3:.1f} | "
                     f"{t['displacement_y'] * 1e3:.1f} | {t['z_std'] * 1e3:.2f} | {t['yaw_std']:.4f} | "
                     f"{t['tilt_std']:.4f} | {'yes' if t['healthy'] else t['unhealthy_reason']} |")
    return Section("Fast and smooth mode on object i", rows, "\n".join(lines))


# --- section: rotation ----------------------------------------------------------------------------
def read_table(runs: Path) -> dict | None:
    """The paper-cases table (None if there is none); ``RunFolderError`` naming the file and the
    field if it is not what ``paper_cases`` writes."""
    path = runs / "paper-cases" / "table.json"
    return check_table(read_json(path), path) if path.exists() else None


def best_run(case: dict) -> tuple[str, dict] | None:
    """(optimiser, seed entry) of the case's best complete run by search reward, or None."""
    runs = [(name, seed) for name, opt in case["optimizers"].items() for seed in opt["seeds"]]
    return max(runs, key=lambda run: run[1]["reward"], default=None)


def case_figure(case: dict, entry: dict) -> float:
    """The case's figure of a scored set, in report units (v in mm/s, omega in rad/s)."""
    return entry[case["metric"]] * (1e3 if case["metric"] == "v" else 1.0)


def rotation_section(table: dict | None, problem: str | None = None) -> Section:
    """``problem``: why the table (None) cannot be read, if it is there."""
    cases = {c["task"]: c for c in (table or {}).get("cases", [])}
    rows = []
    for sense, paper in PROTOTYPE_ROTATION_RAD_S.items():
        claim = f"pure rotation {sense} angular speed"
        best = best_run(cases[sense]) if sense in cases else None
        if best is None:
            rows.append(damaged_row(claim, f"{paper} rad/s", problem) if problem else
                        missing_row(claim, f"{paper} rad/s", COMMANDS["rotation"]))
            continue
        optimizer, seed = best
        scored = seed.get("rescore") or seed
        rows.append(relative_row(claim, paper, case_figure(cases[sense], scored), "rad/s",
                                 f"runs/paper-cases/table.json: best {optimizer} run (seed {seed['seed']})"))
    body = ("No rotation set was published; the figure is the best optimised rotation set of "
            "`baselines.optimization.paper_cases` (its paper-physics re-score where there is one). The report does not run "
            "an optimiser.")
    return Section("Pure rotation", rows, body)


# --- sections: the Fig. 6 sweeps ------------------------------------------------------------------
def sweep_folder(runs: Path, out: Path, name: str) -> Path | None:
    """The folder holding sweep ``name``: the full sweep, else a quick one (in ``runs``, then ``out``)."""
    for folder in (runs / f"sweep-{name}", runs / f"sweep-{name}-quick", out / f"sweep-{name}-quick"):
        if (folder / "summary.json").exists() or (folder / "results.jsonl").exists():
            return folder
    return None


def run_quick_sweep(out: Path, name: str, progress: bool) -> None:
    """``oripixel-sweep <name> --quick --out OUT/sweep-<name>-quick`` (resumable)."""
    sweeps.main([name, "--quick", "--out", str(out / f"sweep-{name}-quick")] + ([] if progress else ["--no-progress"]))


def load_sweep(folder: Path, c: "SweepClaim") -> tuple[dict, dict]:
    """The sweep's summary (``summary.json``, else summarised from ``results.jsonl``), checked for
    what ``c`` reads, and its first trial row; ``RunFolderError`` naming the file (and the field)
    that is not what ``oripixel-sweep`` writes."""
    rows_path, summary_path = folder / "results.jsonl", folder / "summary.json"
    try:
        done = sweeps.read_done(rows_path)
    except (KeyError, TypeError, AttributeError) as exc:
        raise RunFolderError(f"{rows_path}: a row is not a sweep trial ({exc!r})") from exc
    if summary_path.exists():
        return check_summary(read_json(summary_path), summary_path, c), next(iter(done.values()), {})
    try:
        summary = sweeps.SWEEPS[c.sweep][1](list(done.values()))
    except (KeyError, TypeError, ValueError) as exc:
        raise RunFolderError(f"{rows_path}: its rows cannot be summarised ({exc!r})") from exc
    return check_summary(summary, rows_path, c), next(iter(done.values()), {})


def sweep_figure(folder: Path, out: Path, name: str, summary: dict) -> str | None:
    """The sweep's figure copied into ``out`` (drawn from the summary if the folder has none); its
    file name, or None if the summary lacks what the figure draws."""
    target = out / f"{folder.name}.png"
    source = folder / f"{name}.png"
    if source.exists():
        shutil.copyfile(source, target)
        return target.name
    try:
        sweeps.SWEEPS[name][2](summary, target)
    except (KeyError, TypeError, ValueError) as exc:
        LOG.warning("%s: no figure drawn from the summary (%r)", folder, exc)
        return None
    return target.name


def sweep_setup(folder: Path, first: dict) -> str:
    """Where the sweep came from and how it ran, for its row's source cell."""
    how = ", ".join(f"{k} {first[k]}" for k in ("physics", "duration", "grid") if k in first)
    return f"{folder}/summary.json" + (f" ({how})" if how else "")


def threshold_table(summary: dict, key: str, reference: str, unit: str) -> str:
    lines = [f"| case | {key} [{unit}] | {reference} [mm/s] |", "|---|---|---|"]
    for name, case in summary["cases"].items():
        lines.append(f"| {name} | {case[key]} | {case[reference]:.2f} |")
    return "\n".join(lines)


def _thresholds(summary: dict, key: str) -> list[float]:
    return [c[key] for c in summary["cases"].values() if c[key] is not None]


@dataclass(frozen=True)
class SweepClaim:
    """One sweep's threshold claim: how to read it off the sweep's summary and what to say of it."""

    sweep: str  # oripixel-sweep name
    title: str
    claim: str
    paper: float
    paper_text: str
    key: str  # the per-case threshold in summary["cases"]
    grid: str  # the summary's grid of the swept value
    unit: str
    reference: str  # the per-case reference speed in summary["cases"]
    nothing: str  # the row's figure when no case has a threshold
    description: tuple[str, ...]


SWEEP_CLAIMS = (
    SweepClaim("mass-width", "Mass and width (Fig. 6a)",
               "Fig. 6(a): objects covering 3 x 3 modules or more move robustly (smallest robust width)",
               PAPER_COVERAGE_SPANS, f"{PAPER_COVERAGE_SPANS:g} module spans", "robust_from_width_spans",
               "widths_spans", "spans", "reference_mm_s", "no width is robust in any case", (
                   "Smallest width from which every mass moves at least half the median speed of the wider half of the",
                   "widths (`oripixel-sweep mass-width`), per direction and mode; the row takes the largest over the "
                   "cases.",
                   "The paper's \"3 x 3 modules\" is read as 3 module spans, as the sweep's figure draws it; a box of "
                   "2.5 spans",
                   "(300 mm, object i's size) already covers 3 x 3 module centres when centred on one.")),
    SweepClaim("friction", "Friction (Fig. 6b)",
               "Fig. 6(b): speed stable above friction 0.3, unstable below (smallest stable friction)",
               PAPER_FRICTION_THRESHOLD, f"{PAPER_FRICTION_THRESHOLD:g}", "stable_from_friction", "frictions", "",
               "band_median_mm_s", "no friction gives a stable speed in any case", (
                   "Smallest friction from which the speed stays within 5 % of its median over the 0.3-0.9 band",
                   "(`oripixel-sweep friction`), per direction and mode; the row takes the largest over the cases.")),
)


def sweep_section(runs: Path, out: Path, c: SweepClaim) -> Section:
    """The section and row of one sweep's threshold claim."""
    folder = sweep_folder(runs, out, c.sweep)
    if folder is None:
        return Section(c.title, [missing_row(c.claim, c.paper_text, COMMANDS[c.sweep])], "")
    try:
        summary, first = load_sweep(folder, c)
    except RunFolderError as exc:
        return Section(c.title, [damaged_row(c.claim, c.paper_text, str(exc))], "")
    thresholds = _thresholds(summary, c.key)
    figure = sweep_figure(folder, out, c.sweep, summary)
    if not thresholds:
        row = Row(c.claim, c.paper_text, c.nothing, "", False, sweep_setup(folder, first))
    else:
        row = threshold_row(c.claim, c.paper, max(thresholds), summary[c.grid], c.unit, sweep_setup(folder, first))
    body = "\n".join([*c.description, "", threshold_table(summary, c.key, c.reference, c.unit or "-"), "",
                      f"![{c.sweep} sweep]({figure})" if figure else "Figure not available: the summary lacks "
                      "what it draws."])
    return Section(c.title, [row], body)


# --- section: Table II objects --------------------------------------------------------------------
def read_deformables(runs: Path) -> tuple[dict[tuple[str, str], dict], list[str]]:
    """The X+ rows of objects v and vi in ``runs/deformables/results_*.json`` (newest file wins), as
    trial figures with their file, keyed by (object, mode); and a file that cannot be read, each as
    "<file>: <reason>" (it is skipped)."""
    found, problems = {}, []
    for path in sorted((runs / "deformables").glob("results_*.json"), key=lambda p: p.stat().st_mtime):
        try:
            rows = check_deformables(read_json(path), path)
        except RunFolderError as exc:
            problems.append(str(exc))
            continue
        for row in rows:
            if row.get("obj") in DEFORMABLES and row.get("label") == "X+":
                found[row["obj"], "fast"] = {"v": row["v_mm_s"] * 1e-3, "displacement_x": row["dx_mm"] * 1e-3,
                                             "displacement_y": row["dy_mm"] * 1e-3, "healthy": row["healthy"],
                                             "feasible": True, "source": str(path)}
    return found, problems


def objects_section(objects: dict[tuple[str, str], dict | None], problems: list[str] = ()) -> Section:
    """``objects``: trial figures under the X+ direction's set per (object, mode) of :data:`OBJECT_TRIALS`
    (None: not available); each compared with object i under the same set. ``problems``: result
    files that could not be read ("<file>: <reason>")."""
    unavailable = "not available: " + ("; ".join(problems) if problems else f"run `{COMMANDS['deformables']}`")
    lines = ["X+ direction (fast: the published X+ set; smooth: the published smooth Y+ set on task x+), physics",
             "fast, 5 s from the default x+ start. Along: displacement along the rigid plate's (object i, same set)",
             f"direction; moved: at least {MOVED_MM:g} mm along it. Table II's tested modes: "
             + ", ".join(f"{n} {'/'.join(m)}" for n, m in TABLE_II_MODES.items()) + ". In the paper object iii "
             "rides loose on object i (Fig. 1b(iii)); here it lies on the plates itself, where a lying cylinder "
             "can roll across the travel.", "",
             "| object | mode | source | dx [mm] | dy [mm] | along [mm] | speed along [mm/s] | vs plate "
             "| angle to plate [deg] | moved |", "|---|---|---|---|---|---|---|---|---|---|"]
    moved = {}
    for name, mode in OBJECT_TRIALS:
        t, plate = objects[name, mode], objects["i", mode]
        if t is None:
            lines.append(f"| {name} | {mode} | {unavailable} | | | | | | | |")
            continue
        ref = np.array([plate["displacement_x"], plate["displacement_y"]])
        unit = ref / np.linalg.norm(ref)
        d = np.array([t["displacement_x"], t["displacement_y"]])
        along = float(d @ unit) * 1e3
        angle = math.degrees(math.atan2(unit[0] * d[1] - unit[1] * d[0], d @ unit))
        moved[name, mode] = bool(t["healthy"] and along >= MOVED_MM)
        lines.append(f"| {name} | {mode} | {t.get('source', 'this report')} | {d[0] * 1e3:.1f} | {d[1] * 1e3:.1f} | "
                     f"{along:.1f} | {along / TRIAL_DURATION:.2f} | {along / (np.linalg.norm(ref) * 1e3):.2f} | "
                     f"{angle:+.0f} | {'yes' if moved[name, mode] else 'no'} |")
    claim = "Table II: objects i-vi are moved (in a mode Table II tested them in)"
    tested = {name: [moved[name, m] for m in modes if (name, m) in moved] for name, modes in TABLE_II_MODES.items()}
    missing = [name for name, results in tested.items() if not results]
    n_moved = sum(any(results) for results in tested.values())
    source = "this report (i-iv); runs/deformables (v, vi)"
    lines += ["", *(f"Not read: {problem}." for problem in problems)]
    if missing:
        return Section("Table II objects", [Row(claim, "6 of 6", f"{n_moved} of {6 - len(missing)} run moved; "
                       f"{', '.join(missing)} {unavailable}", "", None, source)], "\n".join(lines))
    row = Row(claim, "6 of 6", f"{n_moved} of 6 moved", f"{n_moved - 6:+d} objects", n_moved == 6, source)
    return Section("Table II objects", [row], "\n".join(lines))


# --- section: workspace ---------------------------------------------------------------------------
def height_inclination_envelope(heights: np.ndarray, inclinations: np.ndarray,
                                n_azimuth: int = 120) -> tuple[np.ndarray, np.ndarray]:
    """Per height [m]: the largest inclination [rad] reachable at every azimuth and at some azimuth
    (0 where none; NaN where not even psi = 0 is reachable)."""
    delta = np.linspace(0.0, 2.0 * np.pi, n_azimuth, endpoint=False)
    _, ok = canfield_ik(heights[:, None, None], inclinations[None, :, None], delta[None, None, :])
    every, some = ok.all(axis=2), ok.any(axis=2)
    psi = inclinations[None, :]
    unreachable = ~some[:, 0]
    return (np.where(unreachable, np.nan, np.where(every, psi, 0.0).max(axis=1)),
            np.where(unreachable, np.nan, np.where(some, psi, 0.0).max(axis=1)))


def plot_workspace(heights: np.ndarray, every: np.ndarray, some: np.ndarray, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4), constrained_layout=True)
    ax.fill_between(heights * 1e3, 0, np.degrees(some), color="C0", alpha=0.25, label="some azimuth")
    ax.fill_between(heights * 1e3, 0, np.degrees(every), color="C0", alpha=0.6, label="every azimuth")
    for k, (lo, hi) in enumerate(WORKSPACE_BANDS_M):
        ax.axvspan(lo * 1e3, hi * 1e3, fill=False, ls="--", lw=0.8, label="Fig. 2(b) height bands" if k == 0 else None)
    ax.set_xlabel("height H [mm]")
    ax.set_ylabel("largest reachable inclination psi [deg]")
    ax.set_title("Workspace of one module (Eq. 1)")
    ax.legend()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def workspace_section(out: Path) -> Section:
    heights = np.linspace(0.001, 0.070, 139)
    every, some = height_inclination_envelope(heights, np.radians(np.linspace(0.0, 90.0, 181)))
    plot_workspace(heights, every, some, out / "workspace_height_inclination.png")
    bands = workspace_map(WORKSPACE_BANDS_M)
    bands.save_plot(out / "workspace_polar.png")
    max_psi = np.degrees(bands.max_inclination())  # (band, azimuth)
    area = bands.reachable.mean(axis=(1, 2))
    text = ", ".join(f"{lo * 1e3:.0f}-{hi * 1e3:.0f} mm: {row.min():.0f}-{row.max():.0f} deg"
                     for (lo, hi), row in zip(WORKSPACE_BANDS_M, max_psi))
    expands_then_contracts = bool(area[1] > area[0] and area[1] > area[2])
    asymmetric = bool(np.all(max_psi.max(axis=1) > max_psi.min(axis=1)))
    source = "this report: `kinematics.workspace_map` (Eq. 1)"
    rows = [Row("Fig. 2(b): the workspace first expands, then contracts over H in [10,25], [25,40], [40,55] mm",
                "expands, then contracts", "reachable (psi, delta) fraction " + ", ".join(f"{a:.2f}" for a in area),
                "", expands_then_contracts, source),
            Row("Fig. 2(b): the workspace is asymmetric in delta", "asymmetric",
                f"largest psi over azimuths per band: {text}", "", asymmetric, source)]
    reach = np.isfinite(some)
    peak = int(np.nanargmax(every))
    body = "\n".join([
        f"Reachable heights: {heights[reach][0] * 1e3:.1f}-{heights[reach][-1] * 1e3:.1f} mm; the inclination reachable "
        f"at every azimuth peaks at {np.degrees(every[peak]):.1f} deg at H = {heights[peak] * 1e3:.1f} mm, at some azimuth "
        f"at {np.degrees(np.nanmax(some)):.1f} deg. Per band (psi reachable at every height of the band): {text}. The "
        "paper's figure shows the same three bands and describes the same expansion then contraction; it gives no "
        "numbers to compare.", "",
        "![workspace, height against inclination](workspace_height_inclination.png)",
        "![workspace per band, polar](workspace_polar.png)"])
    return Section("Workspace (Fig. 2b)", rows, body)


# --- section: optimiser table ---------------------------------------------------------------------
def optimiser_section(table: dict | None, problem: str | None = None) -> Section:
    """``problem``: why the table (None) cannot be read, if it is there."""
    if problem:
        return Section("Optimiser table", [], f"Not available: {problem}.")
    if table is None:
        return Section("Optimiser table", [], f"Not available: run `{COMMANDS['paper-cases']}`.")
    lines = [f"From runs/paper-cases/table.json (budget {table['budget']} simulated trials, search physics "
             f"{table['physics']}, re-score physics {table['rescore_physics']}): per case the best run over optimisers "
             "and seeds against the published set. Full table: runs/paper-cases/table.md.", "",
             "| case | published set (re-score physics) | best run | its figure (search) | its figure (re-score) "
             "| best >= published |", "|---|---|---|---|---|---|"]
    for case in table["cases"]:
        unit = "mm/s" if case["metric"] == "v" else "rad/s"
        published = case["reference"]["published"]
        ref = published.get(table["rescore_physics"]) or published.get(table["physics"])
        best = best_run(case)
        if best is None:
            lines.append(f"| {case['case']} | | no complete run | | | |")
            continue
        optimizer, seed = best
        rescored = seed.get("rescore")
        ref_text = f"{case_figure(case, ref):.2f} {unit}" if ref else "none published"
        best_text = f"{case_figure(case, rescored):.2f} {unit}" if rescored else "not re-scored"
        beats = "n/a" if not (ref and rescored) else ("yes" if rescored["reward"] >= ref["reward"] else "no")
        lines.append(f"| {case['case']} | {ref_text} | {optimizer} seed {seed['seed']} | "
                     f"{case_figure(case, seed):.2f} {unit} | {best_text} | {beats} |")
    return Section("Optimiser table", [], "\n".join(lines))


# --- section: leg assignment ----------------------------------------------------------------------
def authors_order_azimuth_error() -> float:
    """Largest leg-angle difference [rad] between the authors' order at kinematic azimuth delta and
    this package's at 120 deg - delta, over a grid of poses inside the workspace (0: the same commands)."""
    h, psi, delta = np.meshgrid(np.linspace(0.02, 0.05, 7), np.radians(np.linspace(0.0, 40.0, 9)),
                                np.linspace(0.0, 2.0 * np.pi, 24, endpoint=False), indexing="ij")
    with ik_leg_order("authors"):
        theirs, _ = canfield_ik(h, psi, delta)
    ours, _ = canfield_ik(h, psi, 2.0 * np.pi / 3.0 - delta)
    both = np.isfinite(theirs) & np.isfinite(ours)
    if not np.array_equal(np.isfinite(theirs), np.isfinite(ours)):
        return math.inf
    return float(np.abs(theirs - ours)[both].max())


def world_direction(dx: float, dy: float) -> str:
    """The world axis direction (``+x``, ``-x``, ``+y``, ``-y``) a displacement mostly points along."""
    axis = "x" if abs(dx) >= abs(dy) else "y"
    return ("+" if (dx if axis == "x" else dy) >= 0 else "-") + axis


def _drives(t: dict) -> str:
    return world_direction(t["displacement_x"], t["displacement_y"])


def leg_assignment_section(package: dict[str, dict], authors: dict[str, dict]) -> Section:
    """``package`` / ``authors``: fast-set trials by direction with this package's and the authors' leg order."""
    label = sweeps.TASK_OF_LABEL
    error = authors_order_azimuth_error()
    lines = [
        "This package drives Eq. 1's IK leg k (kinematic azimuth 120 k deg) on the leg seat at world azimuth "
        "30 + 120 k deg (`constants.IK_LEG_AZIMUTHS` + `IK_FRAME_YAW`: `model.py` places the seats so, "
        "`kinematics.canfield_ik` computes the legs so), i.e. legs 0, 1, 2 on the seats at 30, 150, 270 deg. The "
        "authors' model drives leg k on their seat k, at 150, 30, 270 deg: legs 0 and 1 swapped. Since Eq. 1 "
        "depends on cos(delta - leg azimuth), their order at kinematic azimuth delta commands every seat exactly "
        f"as this package's order at 120 deg - delta (largest leg-angle difference over a grid of poses: {error:.1g} "
        "rad). Their tilt towards delta is thus ours towards 120 deg - delta, i.e. world 150 deg - delta instead "
        "of 30 deg + delta: the mirror image in x. The Y azimuth (delta = 60 deg, which bisects legs 0 and 1) is "
        "its own image: the Y sets command the same angles in both orders and drive the same way. The X azimuth "
        "(150 deg) becomes -30 deg: the tilt reverses along x, and with the mirror-symmetric grid, checkerboard "
        "(ix + iy parity on 5 columns), activation and object, a set that drives (dx, dy) here drives (-dx, dy) "
        "in their model: the X+ / X- labels swap world directions, the Y labels keep theirs.",
        "",
        "Measured (object i, paper physics, 5 s; the authors' order emulated by `ik_leg_order(\"authors\")`, each "
        "X set started from the mirror image of its start here):", "",
        "| set | task here | drives here | dx, dy here [mm] | drives with the authors' order | dx, dy authors' "
        "[mm] | mirror error [mm] |", "|---|---|---|---|---|---|---|"]
    mirror_ok = []
    for direction in sweeps.DIRECTIONS:
        p, a = package[direction], authors[direction]
        mirror = math.hypot(a["displacement_x"] + p["displacement_x"], a["displacement_y"] - p["displacement_y"]) * 1e3
        mirror_ok.append(_drives(a) == world_direction(-p["displacement_x"], p["displacement_y"]))
        lines.append(f"| {label[direction]} | {direction} | {_drives(p)} | {p['displacement_x'] * 1e3:.1f}, "
                     f"{p['displacement_y'] * 1e3:.1f} | {_drives(a)} | {a['displacement_x'] * 1e3:.1f}, "
                     f"{a['displacement_y'] * 1e3:.1f} | {mirror:.2g} |")
    lines += ["", "Decision: this package keeps its own leg order, so that a task's name is the world direction "
              "it drives here (the X+ set drives +x, task `x+`); the published parameter sets are unchanged, and "
              "`PUBLISHED_TASK` names the task each drives here. Read a world direction of the authors' simulation "
              "as its mirror image in x."]
    authors_drive = {label[d]: _drives(authors[d]) for d in sweeps.DIRECTIONS}
    row = Row("Reference simulation: the X+ set drives -x and the Y+ set -y (authors' leg order)", "X+: -x, Y+: -y",
              f"X+: {authors_drive['X+']}, Y+: {authors_drive['Y+']} (authors' order emulated)",
              f"mirror image of this package's directions in {sum(mirror_ok)} of 4 sets",
              authors_drive["X+"] == "-x" and authors_drive["Y+"] == "-y",
              "this report: fast sets, object i, physics paper, `ik_leg_order(\"authors\")`")
    return Section("Leg assignment", [row], "\n".join(lines))


# --- section: the fitted simulation ----------------------------------------------------------------
def fitted_section(default: dict[tuple[str, str], dict], fitted: dict[tuple[str, str], dict],
                   objects_default: dict[tuple[str, str], dict], objects_fitted: dict[tuple[str, str], dict],
                   path: Path, settings: dict, friction: tuple[dict, str] | None) -> Section:
    """The published sets under the default and the fitted simulation (``settings`` from ``path``), side by
    side against the prototype; the rigid objects and (if swept) the friction threshold under both."""
    source = f"this report: published sets, object i, physics paper, 5 s, settings of `{path.name}`"
    shown = path.relative_to(Path.cwd()) if path.is_absolute() and path.is_relative_to(Path.cwd()) else path
    rows = headline_rows(fitted, source, " (fitted simulation)")
    base = {r.claim: r for r in headline_rows(default, HEADLINE_SOURCE)}
    lines = [f"The default simulation against the one `{shown}` holds: " + ", ".join(f"`{k}={v}`" for k, v in
             settings.items()) + " (fitted to the prototype's figures by "
             "`python -m oripixel_gym.experiments.prototype_fit`, or to recorded episodes by `oripixel-calibrate`). "
             "Same trials as the first section.", "",
             "| figure | prototype | default simulation | fitted simulation |", "|---|---|---|---|"]
    for row in rows:
        claim = row.claim.removesuffix(" (fitted simulation)")
        lines.append(f"| {claim} | {row.paper} | {base[claim].simulation} ({base[claim].difference.split('(')[-1]} "
                     f"| {row.simulation} ({row.difference.split('(')[-1]} |")
    lines += ["", "Table II's rigid objects under the X+ direction's set (physics fast, as in the Table II section):", "",
              "| object | mode | default: dx, dy [mm] | fitted: dx, dy [mm] |", "|---|---|---|---|"]
    for key in objects_default:
        cells = [f"{t['displacement_x'] * 1e3:.1f}, {t['displacement_y'] * 1e3:.1f}"
                 + ("" if t["healthy"] else f" ({t['unhealthy_reason']})")
                 for t in (objects_default[key], objects_fitted[key])]
        lines.append(f"| {key[0]} | {key[1]} | {cells[0]} | {cells[1]} |")
    if friction is None:
        lines += ["", f"Friction threshold of the fitted simulation: not available: run `oripixel-sweep friction "
                  f"--settings {shown} --out runs/sweep-friction-fitted`."]
    else:
        summary, folder = friction
        if "problem" in summary:
            lines += ["", f"Friction threshold of the fitted simulation: not available: {summary['problem']}."]
        else:
            thresholds = _thresholds(summary, "stable_from_friction")
            lines += ["", f"Friction threshold of the fitted simulation ({folder}): the speed is stable from friction "
                      + (f"{np.median(thresholds):.2f} (median over the cases)" if thresholds else "(none found)")
                      + f"; paper {PAPER_FRICTION_THRESHOLD}."]
    return Section("The fitted simulation", rows, "\n".join(lines))


# --- the page -------------------------------------------------------------------------------------
def run_pieces(out: Path, runs: Path, run_missing: bool, runner: TrialRunner, progress: bool,
               fitted: Path | None = None) -> list[Section]:
    """Run (or read from the cache) every trial the page needs, then build its sections (``fitted``: a
    file of settings, :func:`oripixel_gym.calibration.fitted_settings`, for the section of the fitted
    simulation)."""
    deformables, deformable_problems = read_deformables(runs)
    missing = tuple(n for n in DEFORMABLES if (n, "fast") not in deformables) if run_missing else ()
    groups = {"published": published_specs(), "objects": object_specs(RIGID), "authors": authors_order_specs(),
              "deformables": object_specs(missing)}
    if fitted is not None:
        from ..calibration.fit import fitted_settings
        settings = fitted_settings(fitted)
        groups.update(fitted=published_specs(settings), fitted_objects=object_specs(RIGID, settings))
    specs = [s for group in groups.values() for s in group.values()]
    results = dict(zip(map(trial_key, specs), cached_trials(specs, runner, out / CACHE_FILE, progress)))
    got = {name: {k: results[trial_key(s)] for k, s in group.items()} for name, group in groups.items()}
    if run_missing:
        for name in ("mass-width", "friction"):
            if sweep_folder(runs, out, name) is None:
                run_quick_sweep(out, name, progress)
    objects = {**dict.fromkeys(OBJECT_TRIALS), **got["objects"], **deformables, **got["deformables"]}
    try:
        table, table_problem = read_table(runs), None
    except RunFolderError as exc:
        table, table_problem = None, str(exc)
    package_fast = {d: got["published"]["fast", d] for d in sweeps.DIRECTIONS}
    sections = [headline_section(got["published"]), rotation_section(table, table_problem),
                *(sweep_section(runs, out, claim) for claim in SWEEP_CLAIMS),
                objects_section(objects, deformable_problems), workspace_section(out),
                leg_assignment_section(package_fast, got["authors"]), optimiser_section(table, table_problem)]
    if fitted is not None:
        sections.insert(1, fitted_section(got["published"], got["fitted"], got["objects"], got["fitted_objects"],
                                          fitted, settings, fitted_friction(runs)))
    return sections


FITTED_FRICTION_SWEEP = "sweep-friction-fitted"


def fitted_friction(runs: Path) -> tuple[dict, str] | None:
    """The friction sweep of the fitted simulation in ``runs/sweep-friction-fitted``: its summary (checked
    as the friction section's) and folder; None where there is none, the problem as the summary's
    ``problem`` where it cannot be read."""
    folder = runs / FITTED_FRICTION_SWEEP
    if not ((folder / "summary.json").exists() or (folder / "results.jsonl").exists()):
        return None
    try:
        return load_sweep(folder, next(c for c in SWEEP_CLAIMS if c.sweep == "friction"))[0], str(folder)
    except RunFolderError as exc:
        return {"problem": str(exc)}, str(folder)


def render_page(sections: list[Section], wall_s: float) -> str:
    rows = [r for s in sections for r in s.rows]
    disagree = [r.claim for r in rows if r.agrees is False]
    lines = ["# Ori-Pixel: this simulation next to the paper's claims", "",
             "Written by `oripixel-report` (`oripixel_gym/experiments/report.py`). A figure agrees when it is within "
             f"{RELATIVE_TOLERANCE:.0%} of the paper's; a threshold read off a sweep when the paper's value lies between "
             "the sweep's grid points either side of it. "
             "The paper's figures are the prototype's (Sec. IV) unless the claim names a figure of its simulation.", "",
             "| claim | paper | simulation | difference | agrees | source |", "|---|---|---|---|---|---|",
             *(r.markdown() for r in rows), "",
             f"{sum(r.agrees is True for r in rows)} agree, {len(disagree)} disagree, "
             f"{sum(r.agrees is None for r in rows)} not compared.", ""]
    if disagree:
        lines += ["Where the simulation disagrees with the paper: " + "; ".join(disagree) + ".", ""]
    for s in sections:
        lines += [f"## {s.title}", "", s.body, ""]
    lines += [f"_Built in {wall_s:.1f} s wall._", ""]
    return "\n".join(lines)


def build_report(out: Path, runs: Path, run_missing: bool = False, runner: TrialRunner = run_trial,
                 progress: bool = True, fitted: Path | None = None) -> Path:
    """Write ``out/report.md`` and its figures, holding ``out``'s lock; returns the page's path.
    :class:`~oripixel_gym.run_folder.lock.RunLockedError` (before anything runs) if another report
    writes ``out``."""
    start = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    with RunLock(out):
        sections = run_pieces(out, runs, run_missing, runner, progress, fitted)
        page = out / REPORT_FILE
        write_text_atomic(page, render_page(sections, time.perf_counter() - start))
    return page


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="oripixel-report", description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=Path("runs/report"), help="output folder (default runs/report)")
    parser.add_argument("--runs", type=Path, default=Path("runs"), help="folder of the results it reads (default runs)")
    parser.add_argument("--run-missing", action="store_true",
                        help="also run the cheap missing pieces: quick sweeps, objects v and vi (never an optimiser)")
    parser.add_argument("--fitted", default=str(SHIPPED_FIT),
                        help="settings of a fitted simulation (a prototype_fit.json or calibration.json) shown beside "
                             "the default one, or 'none' (default: the shipped fit to the prototype's figures, "
                             f"envs_assets/{SHIPPED_FIT.name})")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    fitted = None if args.fitted == "none" else Path(args.fitted)
    if fitted is not None and not fitted.is_file():
        parser.error(f"--fitted: no file {fitted}")
    start = time.perf_counter()
    try:
        page = build_report(args.out, args.runs, args.run_missing, progress=not args.no_progress, fitted=fitted)
    except RunLockedError as exc:
        print(f"oripixel-report: error: {exc}", file=sys.stderr)
        return 2
    print(f"oripixel-report: {page} ({time.perf_counter() - start:.1f} s wall)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
