"""``oripixel-benchmark``: one baseline on one rung of the benchmark, over the rung's held-out set, as one row of
the table of docs/benchmark.md.

    oripixel-benchmark --rung reach --baseline scripted --out runs/bench/reach-scripted [--workers N]
    oripixel-benchmark --rung reach --baseline runs/hybrid/final.zip --out runs/bench/reach-ppo
    oripixel-benchmark --rung reach --baseline NAME --out runs/bench/reach-NAME        # a shipped agent
    oripixel-benchmark --table runs/bench/*/ [--write docs/benchmark.md]
    oripixel-benchmark --rung reach --baseline scripted --minari oripixel/reach/scripted-v0 --out DATASETS
                       (--episodes N [--seed 0] | --object i [--episodes N]) [--workers N]

``--rung``: a rung of :data:`oripixel_gym.benchmark.RUNGS` (its name or env id). ``--baseline``:
``open-loop``, ``scripted`` (the controllers of :mod:`baselines.learning.controllers`, extended to the
rung: with the amplitude entry the scripted one stops on the goal), a model saved by ``oripixel-train``
(``train.json`` beside it or one folder up) or the name of a shipped agent (:mod:`baselines.agents`). The
episodes are the rung's held-out set (its objects, episodes per object and seeds,
:class:`~oripixel_gym.benchmark.rung.HeldOutSet`), run as ``oripixel-evaluate-goal`` runs them
(:mod:`baselines.learning.rollouts`: worker processes, or with ``--backend ray --address ...`` Ray tasks on a
cluster, one record per episode).

Writes into ``--out``: ``run.json`` (the rung, the baseline and its model's SHA-256: running the same
command again continues the run, a different rung or baseline is refused, exit 2), ``episodes.jsonl``
(one line per episode as it ends; a rerun runs only what is missing, heals a line a kill cut short and
refuses a damaged one naming the file and line, exit 2), ``summary.json`` and ``table.md`` (per object,
:mod:`baselines.learning.summary`) and ``row.json``: the row (success rate, final position and yaw
error, time to goal, on a path of waypoints the fraction reached and the tracking error, the smoothness
terms, falls off the surface; for a learned baseline its training
decisions and wall time; the evaluation's wall time, workers and the machine's load). One run at a time
writes ``--out`` (``run.lock``); Ctrl-C exits 130 with every finished episode kept.

``--minari DATASET_ID`` records the baseline's episodes as a Minari dataset for offline RL instead
(:mod:`baselines.learning.minari_export`, the ``minari`` extra): ``--episodes N`` episodes of the rung's own
setting (its registered env, the training distribution) reset with seeds ``--seed`` (default 0) on, or
with ``--object OBJ`` the rung's held-out episodes of that Table II object (all of them, or the first
``--episodes``); the dataset goes below ``--out`` (default: ``$MINARI_DATASETS_PATH``; one of them must name
a folder), as ``<folder>/<DATASET_ID>/``, with the env's spec, so that ``minari.load_dataset(DATASET_ID)
.recover_environment()`` builds the env it ran on. An existing dataset is never overwritten (exit 2).

``--table`` prints the rows of the given run folders (``row.json``) or rows files as the markdown table;
with ``--write PAGE`` the rows are merged into ``PAGE``'s rows file (``benchmark_rows.json`` beside it; a
row replaces the one of the same rung and baseline) and the table of all of them is written below
``PAGE``'s marker line.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys
import time
from pathlib import Path
from typing import Any

import gymnasium as gym

from baselines.agents import resolve_model, shipped_agents
from oripixel_gym.benchmark import HELD_OUT_SEED, RUNGS, Rung, rung
from oripixel_gym.core.config import SERVO_RANGES
from oripixel_gym.core.jsonable import jsonable
from oripixel_gym.run_folder.cluster import add_backend_options, check_backend_options
from oripixel_gym.run_folder.files import RunFolderError, read_json, write_json_atomic, write_text_atomic
from oripixel_gym.run_folder.lock import run_locked
from oripixel_gym.run_folder.options import run_settings

from .env_settings import DEFAULT_RUNG
from .rollouts import (
    EPISODES_FILE,
    HELD_OUT_ENV,
    check_env_settings,
    check_hybrid_model,
    episode_jobs,
    episode_key,
    open_episode_journal,
    open_loop_calibrations,
    run_jobs,
    train_json_beside,
)
from .summary import summarize, table_markdown

CONTROLLER_BASELINES = ("open-loop", "scripted")
ROWS_FILE = "benchmark_rows.json"
MARKER = "<!-- The table below is written by `oripixel-benchmark --table ROWS --write PAGE`; do not edit it. -->"


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="oripixel-benchmark", description=__doc__.split("\n\n")[0], allow_abbrev=False)
    p.add_argument("--rung", help=f"the rung: {', '.join(r.name for r in RUNGS)} (or its env id)")
    p.add_argument("--baseline", help="open-loop, scripted, a model saved by oripixel-train or a shipped agent's name")
    p.add_argument("--out", help="run folder (running the same command again continues it); with --minari the "
                                 "datasets folder (default: $MINARI_DATASETS_PATH)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="processes (default: all CPUs)")
    add_backend_options(p)
    p.add_argument("--episodes", type=int, help="episodes per object, the first of the held-out set's (default: all "
                                                "of them; fewer for a quick look: the row says how many)")
    p.add_argument("--minari", metavar="DATASET_ID", help="record the episodes as the Minari dataset of this id "
                                                         "((namespace/)name-v<version>) below --out")
    p.add_argument("--seed", type=int,
                   help="with --minari: the first reset seed of the rung's own setting (default: 0)")
    p.add_argument("--object", help="with --minari: record the held-out episodes of this Table II object instead")
    p.add_argument("--table", nargs="+", metavar="ROWS", help="run folders (row.json) or rows files to tabulate")
    p.add_argument("--write", metavar="PAGE", help="with --table: merge the rows into PAGE's rows file and write the "
                                                   "table below PAGE's marker")
    return p


# --- one row ----------------------------------------------------------------------------------------------
def rung_env(r: Rung) -> dict[str, Any]:
    """The rung's held-out arguments but the object, laid over every argument the held-out machinery defaults."""
    from oripixel_gym.envs import goal_default_config

    defaults = goal_default_config()
    config = {name: value for name, value in r.held_out_env(r.held_out.objects[0]).items() if name != "obj"}
    return {**{name: defaults[name] for name in HELD_OUT_ENV}, **config}


def calibration_env(env: dict[str, Any]) -> dict[str, Any]:
    """``env`` at its nominal surface for the open-loop calibration: no drawn faults nor servos."""
    return {**env, "fault_count_range": None, **dict.fromkeys(SERVO_RANGES)}


def file_sha256(path: str) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def training_budget(baseline: str, model_path: str) -> dict[str, Any]:
    """The rung a learned baseline was trained on, its training decisions and wall time [s]: a shipped agent's
    index entry, or the model's ``train.json`` (a run from before ``--rung``: reach) and its own decision count
    with the wall time at it in its run's monitor (None where there is none)."""
    agents = shipped_agents()
    if baseline in agents and not Path(baseline).is_file():
        entry = agents[baseline]
        return {"algo": entry["algo"], "rung": entry["rung"], "decisions": entry["decisions"],
                "wall_s": entry["wall_s"], "machine": entry["machine"], "agent": baseline}
    from .hybrid import load_agent

    settings = read_json(train_json_beside(model_path))
    decisions = int(load_agent(model_path, settings["algo"]).num_timesteps)
    wall = None
    for monitor in sorted((train_json_beside(model_path).parent / "monitor").glob("*.monitor.csv")):
        for line in monitor.read_text().splitlines()[2:]:
            fields = line.split(",")
            if len(fields) == 5 and fields[4].isdigit() and int(fields[4]) <= decisions:
                wall = max(wall or 0.0, float(fields[2]))
    return {"algo": settings["algo"], "rung": settings.get("rung", DEFAULT_RUNG), "decisions": decisions,
            "wall_s": wall, "machine": None, "agent": None}


def checked_run(parser: argparse.ArgumentParser, args: argparse.Namespace) -> tuple[Rung, str | None]:
    """The rung and the model path (None for a hand-written controller) of a run command line, every input
    checked before any worker starts (a parser error, exit 2, naming the option otherwise)."""
    if not (args.rung and args.baseline and args.out) or args.write:
        parser.error("a run needs --rung, --baseline and --out (--write goes with --table)")
    if args.workers < 1 or (args.episodes is not None and args.episodes < 1):
        parser.error("--workers and --episodes must be positive integers")
    check_backend_options(parser, args)
    try:
        r = rung(args.rung)
    except KeyError as exc:
        parser.error(f"--rung: {exc.args[0]}")
    if r.held_out.seed != HELD_OUT_SEED:
        parser.error(f"--rung {r.name}: its held-out seeds start at {r.held_out.seed}, the episode records' at "
                     f"{HELD_OUT_SEED}")
    if args.seed is not None or args.object:
        parser.error("--seed and --object go with --minari")
    if r.two_objects and args.baseline not in CONTROLLER_BASELINES:
        parser.error(f"--rung {r.name}: its baselines are {', '.join(CONTROLLER_BASELINES)} (no learned agent acts "
                     f"on two objects yet)")
    spaces = check_env_settings(list(r.held_out.objects), rung_env(r), 0)
    return r, checked_model(parser, args.baseline, spaces)


def checked_model(parser: argparse.ArgumentParser, baseline: str, spaces: tuple) -> str | None:
    """The model path of a learned ``baseline`` checked against the env's (observation, action) ``spaces``
    (None for a hand-written controller); a parser error naming ``--baseline`` otherwise."""
    if baseline in CONTROLLER_BASELINES:
        return None
    try:
        model_path = str(Path(resolve_model(baseline)).resolve())
        check_hybrid_model(model_path, *spaces)
    except (ValueError, FileNotFoundError, RunFolderError) as exc:
        parser.error(f"--baseline: {exc}")
    return model_path


def checked_export(parser: argparse.ArgumentParser,
                   args: argparse.Namespace) -> tuple[Rung, str | None, str, list[int]]:
    """The rung, the model path, the datasets folder and the reset seeds of a ``--minari`` command line, every
    input checked before any episode runs (a parser error, exit 2, naming the option otherwise)."""
    from . import minari_export

    if not (args.rung and args.baseline) or args.table or args.write:
        parser.error("--minari needs --rung and --baseline (and goes without --table and --write)")
    datasets = args.out or os.environ.get(minari_export.DATASETS_PATH_VARIABLE)
    if not datasets:
        parser.error(f"--minari writes below the folder --out names, or ${minari_export.DATASETS_PATH_VARIABLE}: "
                     f"name one")
    if args.workers < 1:
        parser.error("--workers must be a positive integer")
    if args.backend != "local" or args.address is not None:
        parser.error("--minari records its episodes on this machine: --backend and --address go with a run")
    try:
        minari_export.import_minari()
        minari_export.check_dataset_id(args.minari, datasets)
        r = rung(args.rung)
        if r.two_objects:
            raise ValueError(f"--rung {r.name}: its episodes are not recorded as a Minari dataset (one object's "
                             f"controllers record there)")
        episodes = args.episodes or (r.held_out.episodes if args.object else None)
        if episodes is None:
            raise ValueError("--minari needs --episodes N (the rung's own setting) or --object OBJ (its held-out "
                             "episodes)")
        seeds = minari_export.export_seeds(r, episodes, 0 if args.seed is None else args.seed, args.object)
        if args.object and args.seed is not None:
            raise ValueError("--seed goes without --object: the held-out episodes have their own seeds")
    except KeyError as exc:
        parser.error(f"--rung: {exc.args[0]}")
    except (ImportError, ValueError) as exc:
        parser.error(str(exc))
    env = gym.make(r.env_id, **minari_export.export_env(r, args.object))
    try:
        env.reset(seed=seeds[0])
        spaces = env.observation_space, env.action_space
    finally:
        env.close()
    return r, checked_model(parser, args.baseline, spaces), datasets, seeds


def export(args: argparse.Namespace, r: Rung, model_path: str | None, datasets: str, seeds: list[int]) -> int:
    """Record the episodes of a checked ``--minari`` command line as its dataset; the exit status (130 on a
    Ctrl-C, nothing written)."""
    from .minari_export import export_dataset

    start = time.perf_counter()
    try:
        dataset = export_dataset(args.minari, datasets, r, "hybrid" if model_path else args.baseline, model_path,
                                 seeds, args.object, args.workers, baseline=args.baseline)
    except KeyboardInterrupt:
        print("oripixel-benchmark: interrupted: no dataset written", file=sys.stderr)
        return 130
    print(f"{dataset.total_episodes} episodes, {dataset.total_steps} decisions in "
          f"{time.perf_counter() - start:.0f} s: Minari dataset {args.minari} in {Path(datasets) / args.minari}")
    return 0


def run_row(args: argparse.Namespace, r: Rung, model_path: str | None) -> dict[str, Any]:
    """Run the held-out episodes ``out``'s journal lacks and write the results; returns the row."""
    out = Path(args.out)
    controller = "hybrid" if model_path else args.baseline
    episodes_per_object = args.episodes or r.held_out.episodes
    settings = {"rung": r.name, "env_id": r.env_id, "baseline": args.baseline, "episodes": episodes_per_object,
                "model_sha256": file_sha256(model_path) if model_path else None}
    try:
        run_settings(out / "run.json", settings, settings)
    except ValueError as exc:
        raise RunFolderError(str(exc)) from None
    env = rung_env(r)
    objects, episodes = list(r.held_out.objects), range(episodes_per_object)
    load_before = os.getloadavg()
    with open_episode_journal(out) as journal:
        calibrations = (open_loop_calibrations(objects, calibration_env(env)) if controller == "open-loop" else {})
        jobs = episode_jobs([controller], objects, episodes, journal)
        start = time.perf_counter()
        for record in run_jobs(jobs, env, model_path, calibrations, args.workers, args.backend, args.address):
            journal.append(record)
        wall = time.perf_counter() - start
        by_key = {episode_key(record): record for record in journal.records}
    records = [by_key[(controller, obj, e)] for obj in objects for e in episodes]
    summary = summarize(records)
    write_json_atomic(out / "summary.json", jsonable({"summary": summary, "env": env, "calibration": calibrations,
                                                      "model": model_path}))
    write_text_atomic(out / "table.md", table_markdown(summary))
    row = {"rung": r.name, "env_id": r.env_id, "baseline": args.baseline, **summary[controller]["all"],
        "successes": sum(rec["success"] for rec in records),
        "training": training_budget(args.baseline, model_path) if model_path else None,
        "evaluation": {"episodes_run": sum(len(eps) for _, _, eps in jobs), "wall_s": round(wall, 1),
                       "workers": args.workers, "cpus": os.cpu_count(), "load_before": load_before,
                       "load_after": os.getloadavg(), "command": " ".join(["oripixel-benchmark", *sys.argv[1:]])}}
    write_json_atomic(out / "row.json", jsonable(row))
    return row


# --- the table --------------------------------------------------------------------------------------------
def read_rows(sources: list[str]) -> list[dict[str, Any]]:
    """The rows of run folders (their ``row.json``), ``row.json`` files and rows files (a JSON list)."""
    rows = []
    for source in sources:
        path = Path(source)
        path = path / "row.json" if path.is_dir() else path
        if not path.is_file():
            raise RunFolderError(f"no file {path} (a run folder whose run has not ended?)")
        data = read_json(path)
        rows += data if isinstance(data, list) else [data]
    return rows


def row_order(row: dict[str, Any]) -> tuple:
    rungs = [r.name for r in RUNGS]
    baseline = row["baseline"]
    kind = CONTROLLER_BASELINES.index(baseline) if baseline in CONTROLLER_BASELINES else len(CONTROLLER_BASELINES)
    return rungs.index(row["rung"]) if row["rung"] in rungs else len(rungs), kind, baseline


def _fmt(value: Any, digits: int) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def path_cell(row: dict[str, Any]) -> str:
    """The mean fraction of waypoints reached and the mean tracking error of a path rung's row, else -."""
    if row.get("mean_completion") is None:
        return "-"
    return f"{row['mean_completion']:.0%} / {row['mean_tracking_error_mm']:.1f}"


def table(rows: list[dict[str, Any]]) -> str:
    """The markdown table of ``rows`` (rung order, then open loop, scripted, the learned ones)."""
    lines = ["| rung | baseline | episodes | success | final error mean / median [mm] | yaw error [deg] "
             "| time to goal [s] | waypoints reached / tracking error [mm] | z std [mm] | roll/pitch std [rad] "
             "| off the surface | training decisions | training wall [h] | evaluation wall [s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in sorted(rows, key=row_order):
        training = row.get("training") or {}
        wall = training.get("wall_s")
        lines.append(
            f"| {row['rung']} | {row['baseline']} | {row['episodes']} | {row['successes']}/{row['episodes']} "
            f"({row['success_rate']:.0%}) | {_fmt(row['mean_final_distance_mm'], 1)} / "
            f"{_fmt(row['median_final_distance_mm'], 1)} | {_fmt(row['mean_final_yaw_error_deg'], 2)} | "
            f"{_fmt(row['mean_time_to_goal_s'], 2)} | {path_cell(row)} | {_fmt(row['mean_z_std_mm'], 2)} | "
            f"{_fmt(row['mean_tilt_std_rad'], 4)} | {row['left_surface']} | {training.get('decisions', '-')} | "
            f"{_fmt(None if wall is None else wall / 3600.0, 2)} | {_fmt(row['evaluation']['wall_s'], 0)} |")
    return "\n".join(lines) + "\n"


def write_page(page: Path, rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Merge ``rows`` into the rows file beside ``page`` and write their table below the page's marker."""
    text = page.read_text()
    if MARKER not in text:
        raise RunFolderError(f"{page} has no marker line {MARKER!r} to write the table below")
    stored_path = page.parent / ROWS_FILE
    stored = read_rows([str(stored_path)]) if stored_path.exists() else []
    merged = {(row["rung"], row["baseline"]): row for row in [*stored, *rows]}
    all_rows = sorted(merged.values(), key=row_order)
    write_json_atomic(stored_path, all_rows)
    write_text_atomic(page, f"{text.partition(MARKER)[0]}{MARKER}\n\n{table(all_rows)}")
    return all_rows


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.minari:
        return export(args, *checked_export(parser, args))
    if args.table:
        if args.rung or args.baseline or args.out:
            parser.error("--table tabulates rows; --rung, --baseline and --out run one")
        try:
            rows = read_rows(args.table)
            if args.write:
                rows = write_page(Path(args.write), rows)
        except (RunFolderError, KeyError, TypeError) as exc:
            print(f"oripixel-benchmark: error: {exc}", file=sys.stderr)
            return 2
        print(table(rows), end="")
        return 0
    r, model_path = checked_run(parser, args)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    def body() -> None:
        row = run_row(args, r, model_path)
        print(table([row]), end="")
        print(f"{row['evaluation']['episodes_run']} episodes run in {row['evaluation']['wall_s']:.0f} s; "
              f"{out / 'row.json'}")

    status, _ = run_locked("oripixel-benchmark", out, body, "episode", out / EPISODES_FILE)
    return status


if __name__ == "__main__":
    sys.exit(main())
