"""Robustness sweeps of the paper's Fig. 6: ``oripixel-sweep mass-width`` and ``oripixel-sweep friction``.

* ``mass-width`` (Fig. 6a): square boxes 50 mm tall, mass 50-950 g in 150 g steps, width 1.25-8.75
  module spans (x 120 mm) in 1.25 steps, on a grid large enough for the widest (11 x 11 modules),
  each started with its trailing edge at the back edge of the plates (at least one module in) and
  centred across the travel axis.
* ``friction`` (Fig. 6b): object i on the 5 x 5 surface from the task's default start, sliding
  friction 0.02-1.0 in 0.02 steps.

Both run all four directions in fast and smooth mode. Fast: the published fast set of each
direction (:data:`~oripixel_gym.core.published.PUBLISHED_TASK`). Smooth: only Y+ was published; it drives
world -Y (task ``y-``). For ``x+`` the same set is used (its sigma lies in x+'s interval [0, pi] and the
task's plan turns the tilt azimuth onto X); for ``y+`` and ``x-`` the same set with sigma + pi (the
half cycle that reverses the motion, in those tasks' interval [pi, 2 pi]). Each trial is scored with
its mode's weights; the figures show the signed speed ``v`` along the task direction.

Writes into ``--out``: ``run.json`` (the sweep, ``--quick``, ``--physics`` and the trial duration),
``results.jsonl`` (one row per finished trial, appended and fsync'd as it comes: a journal,
:mod:`oripixel_gym.run_folder.journal`), then ``results.csv``, ``summary.json`` and the figure
(``<sweep>.png``) of the command line's cases, each written atomically. Running the same command
again continues the sweep: the cases already in ``results.jsonl`` are not run again, a row a kill
cut short is cut off and its case run again, and a damaged row (or a case on two rows) is an error
naming the file and the line (exit status 2, nothing run). An option left out takes the sweep's
setting from ``run.json``, one given must equal it (checked as parsed values, exit status 2
naming each that differs). One process at a time writes ``--out`` (``run.lock``: a second one
exits with status 2); Ctrl-C ends the running trials at once and exits with status 130, every
finished one kept.

Trials run on a process pool over all cores (:class:`~oripixel_gym.run_folder.workers.WorkerPool`;
one simulator per worker and object, reused), or with ``--backend ray --address ...`` as Ray tasks on a
cluster (:mod:`oripixel_gym.run_folder.cluster`: the same rows, the files still written here), each through
:func:`~oripixel_gym.sim.evaluation.evaluate_trial`, the function every
:class:`~oripixel_gym.sim.evaluation.BatchEvaluator` worker runs (a BatchEvaluator holds one fixed
object / friction / task, and every case here differs in one of them).
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import os
import sys
import time
from collections import OrderedDict
from pathlib import Path
from typing import Any

import numpy as np

from ..core.config import TRIAL_PARTS, EnvConfig
from ..core.objects import BoxObject
from ..core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from ..core.trial import TrialSettings
from ..run_folder.files import RunFolderError, atomic_write, write_json_atomic, write_text_atomic
from ..run_folder.journal import Journal, read_journal
from ..run_folder.lock import run_locked
from ..run_folder.options import argument_parser, given_options, run_settings
from ..run_folder.cluster import DEFAULT_BACKEND, add_backend_options, check_backend_options, job_pool
from ..run_folder.workers import results_of
from ..sim.evaluation import evaluate_trial
from ..sim.simulation import SurfaceSimulator

DIRECTIONS = ("x+", "x-", "y+", "y-")
MODES = ("fast", "smooth")
SPAN = 0.120  # m, one module span (the pitch)
BOX_HEIGHT = 0.050
MASSES = tuple(round(0.050 + 0.150 * k, 3) for k in range(7))  # kg, 50 .. 950 g
WIDTHS = tuple(1.25 * k for k in range(1, 8))  # module spans, 1.25 .. 8.75
FRICTIONS = tuple(round(0.02 * k, 2) for k in range(1, 51))  # 0.02 .. 1.0
MASS_WIDTH_GRID = 11  # modules per side: the widest box (1.05 m) with 2 spans of travel room
QUICK_MASSES = (0.050, 0.500, 0.950)
QUICK_WIDTHS = (1.25, 2.5, 3.75)
QUICK_GRID = 7
QUICK_FRICTIONS = (0.02, 0.1, 0.2, 0.3, 0.6, 1.0)
QUICK_DURATION = 2.0
FRICTION_BAND = (0.3, 0.9)  # the paper's "stable speed" range, shaded in the figure
COVERAGE_THRESHOLD_SPANS = 3.0  # the paper: objects covering 3 x 3 modules or more move robustly
TASK_OF_LABEL = {task: label for label, task in PUBLISHED_TASK.items()}
RESULTS_FILE = "results.jsonl"
RUN_FILE = "run.json"


def sweep_params(direction: str, mode: str) -> np.ndarray:
    """The CPG set a sweep runs for ``direction`` in ``mode`` (module docstring)."""
    if mode == "fast":
        return PUBLISHED_PARAMS["fast", TASK_OF_LABEL[direction]].copy()
    params = PUBLISHED_PARAMS["smooth", "Y+"].copy()  # drives y-
    if direction in ("y+", "x-"):
        params[5] += math.pi
    return params


def mass_width_start(direction: str, width: float, grid: int) -> tuple[float, float]:
    """Start [m]: trailing edge at the back edge of the plates (at least one module in), centred across."""
    extent = (grid - 1) * SPAN
    along = max(SPAN, -0.05 + width / 2.0)
    across = extent / 2.0
    if direction.endswith("-"):
        along = extent - along
    return (along, across) if direction[0] == "x" else (across, along)


def trial_duration(quick: bool, duration: float | None) -> float:
    """The s of CPG per trial: ``duration``, or 5 s (``quick``: :data:`QUICK_DURATION`) if it is None."""
    return duration if duration is not None else (QUICK_DURATION if quick else 5.0)


def with_settings(cases: list[dict], settings: dict[str, Any] | None) -> list[dict]:
    """``cases`` with more surface ``settings`` (a fitted simulation's), a case field only when given."""
    return [{**c, "settings": dict(settings)} for c in cases] if settings else cases


def mass_width_cases(quick: bool = False, duration: float | None = None, physics: str = "fast",
                     settings: dict[str, Any] | None = None) -> list[dict]:
    masses, widths = (QUICK_MASSES, QUICK_WIDTHS) if quick else (MASSES, WIDTHS)
    grid = QUICK_GRID if quick else MASS_WIDTH_GRID
    duration = trial_duration(quick, duration)
    cases = []
    for width in widths:
        for mass in masses:
            for mode in MODES:
                for direction in DIRECTIONS:
                    cases.append({"sweep": "mass-width", "mass": mass, "width_spans": width, "direction": direction,
                                  "mode": mode, "grid": grid, "duration": duration, "physics": physics,
                                  "start_xy": mass_width_start(direction, width * SPAN, grid)})
    return with_settings(cases, settings)


def friction_cases(quick: bool = False, duration: float | None = None, physics: str = "fast",
                   settings: dict[str, Any] | None = None) -> list[dict]:
    duration = trial_duration(quick, duration)
    return with_settings([{"sweep": "friction", "friction": mu, "direction": direction, "mode": mode,
                           "duration": duration, "physics": physics, "obj": "i"}
                          for mu in (QUICK_FRICTIONS if quick else FRICTIONS) for mode in MODES
                          for direction in DIRECTIONS], settings)


def case_key(case: dict) -> str:
    return json.dumps({k: case[k] for k in sorted(case)}, sort_keys=True)


def env_kwargs(case: dict) -> dict[str, Any]:
    kwargs = dict(task=case["direction"], mode=case["mode"], duration=case["duration"], physics=case["physics"],
                  **case.get("settings", {}))
    if case["sweep"] == "mass-width":
        w = case["width_spans"] * SPAN
        kwargs.update(obj=BoxObject((w, w, BOX_HEIGHT), case["mass"], "sweep box"), rows=case["grid"],
                      cols=case["grid"], start_xy=tuple(case["start_xy"]))
    else:
        kwargs.update(obj=case["obj"], friction=case["friction"])
    return kwargs


# --- worker ------------------------------------------------------------------------------------------
_SIMULATORS: OrderedDict = OrderedDict()


def run_case(case: dict) -> dict:
    """One trial of a sweep case; the row written to results.jsonl."""
    config = EnvConfig.from_kwargs(TRIAL_PARTS, **env_kwargs(case))
    key = (config.surface, config.trial.obj)
    if key not in _SIMULATORS:
        _SIMULATORS[key] = SurfaceSimulator(config.surface, config.trial.obj)
        while len(_SIMULATORS) > 4:
            _SIMULATORS.popitem(last=False)
    t0 = time.perf_counter()
    result = evaluate_trial(_SIMULATORS[key], TrialSettings.from_config(config), sweep_params(case["direction"], case["mode"]))
    info = result.info
    row = dict(case)
    row.update(v=info["v"], speed=info["speed"], omega=info["omega"], max_z=info["max_z"], J=info["J"],
               displacement_x=info["displacement_x"], displacement_y=info["displacement_y"],
               feasible=info["feasible"], healthy=info["healthy"], unhealthy_reason=info["unhealthy_reason"],
               object_left_surface=info["object_left_surface"], wall_s=time.perf_counter() - t0)
    return row


# --- results.jsonl ---------------------------------------------------------------------------------
# Fields of a row besides its case's that the summaries read, and their types (a float field may hold an int).
ROW_FIELDS: dict[str, tuple[type, ...]] = {"v": (float, int), "healthy": (bool,), "feasible": (bool,)}


def row_key(row: dict) -> str:
    """The :func:`case_key` of a ``results.jsonl`` row (its ``case_keys`` name its case's fields);
    ``ValueError`` naming what is wrong."""
    names = row.get("case_keys")
    if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
        raise ValueError(f"case_keys {names!r} is not a list of the names of the row's case fields")
    missing = [n for n in names if n not in row]
    if missing:
        raise ValueError(f"no field {missing[0]!r} (a case field, named in case_keys)")
    return case_key({n: row[n] for n in names})


def check_row(row: dict) -> dict:
    """``row`` if it holds what the summaries read of a trial; ``ValueError`` naming the field otherwise."""
    for name, types in ROW_FIELDS.items():
        value = row.get(name, ...)
        if value is ... or not isinstance(value, types) or (isinstance(value, bool) and bool not in types):
            raise ValueError(f"field {name!r} is {'missing' if value is ... else repr(value)}, "
                             f"not of type {' or '.join(t.__name__ for t in types)}")
    return row


def read_done(path: Path) -> dict[str, dict]:
    """The rows of a ``results.jsonl`` by case key, read as :func:`run_sweep` reads them without changing
    the file: a row a kill cut short is left out (with a warning), a damaged one or a case on two rows
    is a :class:`~oripixel_gym.run_folder.journal.JournalError` naming the file and the line(s)."""
    return {row_key(row): row for row in read_journal(path, row_key, validate=check_row, what="trial")}


# --- driver ------------------------------------------------------------------------------------------
def run_sweep(cases: list[dict], out: Path, workers: int | None = None, progress: bool = True,
              backend: str = DEFAULT_BACKEND, address: str | None = None) -> list[dict]:
    """Run every case not yet in ``out/results.jsonl``, appending each row as its trial ends; returns the
    rows of ``cases``, in case order. The trials run on ``backend``'s job pool
    (:func:`~oripixel_gym.run_folder.cluster.job_pool`: ``workers`` local processes, default all cores, or
    Ray tasks on the cluster at ``address``). The caller holds ``out``'s
    :class:`~oripixel_gym.run_folder.lock.RunLock` (:func:`main` does); a damaged ``results.jsonl`` is a
    :class:`~oripixel_gym.run_folder.journal.JournalError` before anything runs."""
    from tqdm import tqdm
    out.mkdir(parents=True, exist_ok=True)
    workers = workers or os.cpu_count() or 1
    with Journal(out / RESULTS_FILE, row_key, validate=check_row, what="trial") as journal:
        todo = [c for c in cases if case_key(c) not in journal]
        if todo:
            with tqdm(total=len(cases), initial=len(cases) - len(todo), disable=not progress,
                      desc=cases[0]["sweep"], unit="trial") as bar, job_pool(backend, min(workers, len(todo)),
                                                                             address, "forkserver") as pool:
                for row in results_of([pool.submit(run_case, c) for c in todo]):
                    row["case_keys"] = sorted(k for k in row if k in cases[0])
                    journal.append(row)
                    bar.update(1)
        done = {row_key(row): row for row in journal.records}
    return [done[case_key(c)] for c in cases]


CSV_COLUMNS = ("sweep", "direction", "mode", "mass", "width_spans", "friction", "v", "speed", "omega", "max_z",
               "J", "displacement_x", "displacement_y", "feasible", "healthy", "unhealthy_reason",
               "object_left_surface", "duration", "physics", "wall_s")


def write_csv(rows: list[dict], path: Path) -> None:
    text = io.StringIO(newline="")
    writer = csv.DictWriter(text, fieldnames=CSV_COLUMNS, extrasaction="ignore")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: row.get(k, "") for k in CSV_COLUMNS})
    write_text_atomic(path, text.getvalue())


def _speed(row: dict) -> float:
    return row["v"] if row["healthy"] and row["feasible"] else float("nan")


def mass_width_summary(rows: list[dict]) -> dict:
    """Per direction / mode: speed [mm/s] over mass x width, and the smallest width from which every
    mass moves at least half the median speed of the widest half of the widths (the robust threshold)."""
    widths = sorted({r["width_spans"] for r in rows})
    masses = sorted({r["mass"] for r in rows})
    out = {}
    for mode in MODES:
        for direction in DIRECTIONS:
            grid = np.full((len(masses), len(widths)), np.nan)
            for r in rows:
                if r["mode"] == mode and r["direction"] == direction:
                    grid[masses.index(r["mass"]), widths.index(r["width_spans"])] = _speed(r) * 1e3
            ref = np.nanmedian(grid[:, len(widths) // 2:]) if np.isfinite(grid).any() else float("nan")
            # cells not run (a sweep cut short) or unhealthy are NaN and do not count (summary["unhealthy"])
            ok = [bool(np.all(col[np.isfinite(col)] >= 0.5 * ref)) for col in grid.T]
            threshold = next((widths[j] for j in range(len(widths)) if all(ok[j:])), None)
            out[f"{mode} {direction}"] = {"speed_mm_s": grid.tolist(), "reference_mm_s": float(ref),
                                          "robust_from_width_spans": threshold}
    return {"widths_spans": widths, "masses_kg": masses, "cases": out,
            "unhealthy": sum(not r["healthy"] for r in rows), "trials": len(rows)}


def friction_summary(rows: list[dict]) -> dict:
    """Per direction / mode: speed against friction, and the smallest friction from which the speed
    stays within 5 % of its median over the 0.3-0.9 band."""
    mus = sorted({r["friction"] for r in rows})
    out = {}
    for mode in MODES:
        for direction in DIRECTIONS:
            speed = np.full(len(mus), np.nan)
            for r in rows:
                if r["mode"] == mode and r["direction"] == direction:
                    speed[mus.index(r["friction"])] = _speed(r) * 1e3
            band = [(FRICTION_BAND[0] - 1e-9) <= m <= FRICTION_BAND[1] + 1e-9 for m in mus]
            ref = float(np.nanmedian(speed[band])) if np.isfinite(speed[band]).any() else float("nan")
            ok = [bool(abs(s - ref) <= 0.05 * abs(ref)) for s in speed]
            threshold = next((mus[j] for j in range(len(mus)) if all(ok[j:])), None)
            out[f"{mode} {direction}"] = {"speed_mm_s": speed.tolist(), "band_median_mm_s": ref,
                                          "stable_from_friction": threshold}
    return {"frictions": mus, "cases": out, "unhealthy": sum(not r["healthy"] for r in rows), "trials": len(rows)}


def plot_mass_width(summary: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    widths, masses = summary["widths_spans"], np.array(summary["masses_kg"]) * 1e3
    fig, axes = plt.subplots(2, 4, figsize=(16, 7), sharex=True, sharey=True, constrained_layout=True)
    grids = [np.array(c["speed_mm_s"]) for c in summary["cases"].values()]
    vmax = max(np.nanmax(g) for g in grids if np.isfinite(g).any()) if any(np.isfinite(g).any() for g in grids) else 1
    for i, mode in enumerate(MODES):
        for j, direction in enumerate(DIRECTIONS):
            ax = axes[i, j]
            case = summary["cases"][f"{mode} {direction}"]
            im = ax.imshow(np.array(case["speed_mm_s"], float), origin="lower", aspect="auto", cmap="viridis",
                           vmin=min(0.0, np.nanmin(np.concatenate([g.ravel() for g in grids]))), vmax=vmax,
                           extent=[widths[0] - 0.625, widths[-1] + 0.625, masses[0] - 75, masses[-1] + 75])
            ax.axvline(COVERAGE_THRESHOLD_SPANS, color="w", ls="--", lw=1)
            if case["robust_from_width_spans"] is not None:
                ax.axvline(case["robust_from_width_spans"] - 0.625, color="r", lw=1.5)
            ax.set_title(f"{mode} {direction}")
            if i == 1:
                ax.set_xlabel("width [module spans, 120 mm]")
            if j == 0:
                ax.set_ylabel("mass [g]")
    fig.colorbar(im, ax=axes, label="speed along the task direction [mm/s]")
    fig.suptitle("Fig. 6(a): speed over mass x width (white dashed: 3 module spans, the paper's threshold; "
                 "red: measured robust threshold)")
    with atomic_write(path) as fh:
        fig.savefig(fh, format="png", dpi=110)
    plt.close(fig)


def plot_friction(summary: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    mus = summary["frictions"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True, constrained_layout=True)
    for ax, mode in zip(axes, MODES):
        ax.axvspan(*FRICTION_BAND, color="0.85", label="0.3-0.9")
        for direction in DIRECTIONS:
            ax.plot(mus, summary["cases"][f"{mode} {direction}"]["speed_mm_s"], marker=".", label=direction)
        ax.axvline(0.3, color="k", ls="--", lw=0.8)
        ax.set_title(f"{mode} mode")
        ax.set_xlabel("sliding friction plate/object")
        ax.legend()
    axes[0].set_ylabel("speed along the task direction [mm/s]")
    fig.suptitle("Fig. 6(b): object i, speed against friction")
    with atomic_write(path) as fh:
        fig.savefig(fh, format="png", dpi=110)
    plt.close(fig)


SWEEPS = {
    "mass-width": (mass_width_cases, mass_width_summary, plot_mass_width),
    "friction": (friction_cases, friction_summary, plot_friction),
}


def build_parser() -> argparse.ArgumentParser:
    parser = argument_parser(prog="oripixel-sweep", description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep", choices=tuple(SWEEPS))
    parser.add_argument("--out", type=Path, default=None, help="output folder (default runs/sweep-<sweep>[-quick]; "
                                                               "reused: the sweep there is continued)")
    parser.add_argument("--quick", action="store_true", help="a coarse subset with 2 s trials, for a demonstration")
    parser.add_argument("--workers", type=int, default=None, help="worker processes (default: all cores)")
    add_backend_options(parser)
    parser.add_argument("--physics", choices=("paper", "fast"), default="fast", help="physics preset (default fast)")
    parser.add_argument("--duration", type=float, default=None, help="s of CPG per trial (default 5, --quick 2)")
    parser.add_argument("--settings", type=Path, default=None,
                        help="a fitted simulation's settings (prototype_fit.json or calibration.json) for every trial")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser


def sweep_settings(parser: argparse.ArgumentParser, argv: list[str], args: argparse.Namespace,
                   out: Path) -> dict[str, Any]:
    """What the sweep in ``out`` runs (``run.json``): this command line's for a new sweep, else the stored
    settings, which the options given may repeat but not change (a parser error naming each that would)."""
    given = {name: value for name, value in given_options(parser, argv).items() if name != "sweep"}
    new = {"sweep": args.sweep, "quick": args.quick, "physics": args.physics,
           "duration": trial_duration(args.quick, args.duration)}
    if args.settings is not None:
        from ..calibration.fit import fitted_settings
        try:
            new["settings"] = fitted_settings(args.settings)
        except (OSError, RunFolderError, ValueError) as exc:
            parser.error(f"--settings: {exc}")
        given["settings"] = new["settings"]
    try:
        settings = run_settings(out / RUN_FILE, new, given)
    except ValueError as exc:
        parser.error(str(exc))
    if settings["sweep"] != args.sweep:
        parser.error(f"{out} holds the {settings['sweep']} sweep, not the {args.sweep} sweep: pick another --out")
    return settings


def write_outputs(out: Path, sweep: str, rows: list[dict], wall_s: float) -> dict:
    """``results.csv``, ``summary.json`` and the figure of ``rows``; returns the summary."""
    _, summarise, plot = SWEEPS[sweep]
    write_csv(rows, out / "results.csv")
    summary = summarise(rows)
    summary["wall_s"] = wall_s
    write_json_atomic(out / "summary.json", summary)
    plot(summary, out / f"{sweep}.png")
    return summary


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        parser.error(f"--workers must be >= 1, got {args.workers}")
    if args.duration is not None and not (0.001 <= args.duration <= 600):
        parser.error(f"--duration must be in [0.001, 600] s, got {args.duration}")
    check_backend_options(parser, args)
    out = args.out or Path("runs") / (f"sweep-{args.sweep}" + ("-quick" if args.quick else ""))
    out.mkdir(parents=True, exist_ok=True)
    def body() -> tuple[dict, list, dict]:
        settings = sweep_settings(parser, argv, args, out)
        cases = SWEEPS[settings["sweep"]][0](settings["quick"], settings["duration"], settings["physics"],
                                             settings.get("settings"))
        t0 = time.time()
        rows = run_sweep(cases, out, args.workers, progress=not args.no_progress, backend=args.backend,
                         address=args.address)
        return settings, rows, write_outputs(out, settings["sweep"], rows, time.time() - t0)

    status, result = run_locked("oripixel-sweep", out, body, "trial", out / RESULTS_FILE)
    if status:
        return status
    settings, rows, summary = result
    key = "robust_from_width_spans" if settings["sweep"] == "mass-width" else "stable_from_friction"
    print(f"{len(rows)} trials ({summary['unhealthy']} unhealthy) in {out}: results.jsonl, results.csv, "
          f"summary.json, {settings['sweep']}.png")
    for name, case in summary["cases"].items():
        print(f"  {name}: {key} = {case[key]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
