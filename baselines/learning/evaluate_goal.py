"""``oripixel-evaluate-goal``: the hybrid agent and the two baselines on one fixed, seeded held-out set.

    oripixel-evaluate-goal --out runs/eval [--model runs/hybrid/final.zip | AGENT]
                           [--controllers hybrid open-loop scripted] [--objects i ii iv] [--episodes 20]
                           [--env NAME=VALUE ...] [--video] [--workers N] [--backend ray --address auto]

The held-out set (:mod:`baselines.learning.rollouts`): Table II objects i, ii and iv (sizes and
masses outside what ``oripixel-train`` draws, see docs/learning.md#the-training-distribution),
``--episodes`` per object, each episode reset with seed ``HELD_OUT_SEED + 1000 * k + episode`` for the
k-th Table II object (i: 0, ii: 1, iv: 3) (friction, start offset and yaw, goal drawn from it as
``HELD_OUT_ENV`` says), so every controller meets the same episodes. A controller succeeds when the env reports success
(within ``success_distance`` and ``success_yaw`` of the goal over a whole decision period) or, for
the open-loop controller, which stops at its expected time, when its final pose is within both
tolerances.

Writes into ``--out``: ``episodes.jsonl`` (one line per controller and episode, written and
fsync'd as it goes; a rerun skips what is there, heals a line a kill cut short and refuses a
damaged line or an episode on two lines, naming the file and the line(s)), ``summary.json`` and
``table.md`` (per controller and object, each episode once: success rate, final position and yaw
error, time to goal, the paper's smoothness terms z std and roll / pitch std,
:mod:`baselines.learning.summary`), ``paths.png`` (object paths of the first episodes); with
``--video``, ``episode.mp4`` of the first object's first hybrid episode (``MUJOCO_GL=egl`` on a
headless machine); with ``--virtual [EPISODE]``, ``virtual.json`` / ``virtual.png``: that held-out
episode of the first object run by the hybrid agent in simulation and on the in-process virtual
Ori-Pixel (``OriPixelRealGoal-v0``, real time, :mod:`baselines.learning.virtual_comparison`).
One run at a time writes ``--out`` (``run.lock``, :mod:`oripixel_gym.run_folder.lock`). The episodes run on
``--workers`` local processes, or with ``--backend ray --address ...`` as Ray tasks on a cluster
(:mod:`oripixel_gym.run_folder.cluster`; the model goes to the nodes from this process): the same records,
the files still written here.

Every option and input is checked before any worker starts: the env arguments (each object's env
built and reset once), the model (loaded once, as the algorithm its ``train.json`` names, its
observation and action spaces against the env's); a bad one, a damaged ``episodes.jsonl`` or a
folder in use is an error naming it, exit status 2.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Any

from baselines.agents import resolve_model
from oripixel_gym.core.objects import OBJECTS
from oripixel_gym.run_folder.cluster import add_backend_options, check_backend_options
from oripixel_gym.run_folder.files import RunFolderError, write_json_atomic, write_text_atomic
from oripixel_gym.run_folder.journal import Journal
from oripixel_gym.run_folder.lock import run_locked

from .env_settings import parse_env_argument
from .figures import plot_paths, write_video
from .rollouts import (
    CONTROLLERS,
    EPISODES_FILE,
    HELD_OUT_ENV,
    HELD_OUT_OBJECTS,
    check_env_settings,
    check_hybrid_model,
    episode_jobs,
    episode_key,
    episode_seed,
    open_episode_journal,
    open_loop_calibrations,
    run_jobs,
)
from .summary import summarize, table_markdown
from .virtual_comparison import virtual_comparison


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="oripixel-evaluate-goal", description=__doc__.split("\n\n")[0])
    p.add_argument("--out", required=True, help="results folder (reused: episodes already there are skipped)")
    p.add_argument("--model", help="a model saved by oripixel-train (final.zip or a checkpoint; train.json beside "
                                   "it or one folder up) or the name of a shipped agent (baselines/agents); needed "
                                   "for the hybrid controller")
    p.add_argument("--controllers", nargs="+", choices=CONTROLLERS, default=list(CONTROLLERS))
    p.add_argument("--objects", nargs="+", default=list(HELD_OUT_OBJECTS), choices=list(OBJECTS),
                   help="Table II objects (default: i ii iv)")
    p.add_argument("--episodes", type=int, default=20, help="episodes per object (default: 20)")
    p.add_argument("--first-episode", type=int, default=0,
                   help="index of the first episode (default 0; e.g. 100 for a validation set apart from the test set)")
    p.add_argument("--env", type=parse_env_argument, action="append", default=[], metavar="NAME=VALUE",
                   help="an OriPixelGoal-v0 argument over the held-out set's (repeatable)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="processes (default: all CPUs)")
    add_backend_options(p)
    p.add_argument("--video", action="store_true", help="also write episode.mp4 of the first hybrid episode")
    p.add_argument("--virtual", type=int, nargs="?", const=0, metavar="EPISODE",
                   help="also run held-out episode EPISODE (default 0) of the first object with the hybrid agent on "
                        "the in-process virtual Ori-Pixel and in simulation: virtual.json, virtual.png")
    return p


def checked_inputs(parser: argparse.ArgumentParser, args: argparse.Namespace) -> str | None:
    """Every option and input file checked in this process, before any worker starts: a parser error (exit
    status 2) naming the option or file otherwise. Returns the absolute path of ``--model`` (None without one)."""
    if args.episodes < 1 or args.workers < 1 or args.first_episode < 0 or (args.virtual or 0) < 0:
        parser.error("--episodes and --workers must be positive integers, --first-episode and --virtual at least 0")
    check_backend_options(parser, args)
    if "hybrid" in args.controllers and not args.model:
        parser.error("the hybrid controller needs --model (or leave it out of --controllers)")
    try:
        spaces = check_env_settings(args.objects, dict(args.env), args.first_episode)
    except (TypeError, ValueError) as exc:
        parser.error(f"--env: {exc}")
    if not args.model:
        return None
    try:
        model_path = str(Path(resolve_model(args.model)).resolve())
    except ValueError as exc:
        parser.error(f"--model: {exc}")
    try:
        check_hybrid_model(model_path, *spaces)
    except FileNotFoundError as exc:
        parser.error(f"--model: {exc}")
    except (ValueError, RunFolderError) as exc:
        parser.error(str(exc))
    return model_path


def evaluate(args: argparse.Namespace, model_path: str | None, journal: Journal) -> tuple[str, int, float]:
    """Run the episodes of the command line that ``journal`` lacks, appending each as it ends, and write the
    results of the command line's episodes (each once, in the order controllers, objects, episodes); returns
    the table, how many episodes were run and in how many seconds."""
    env_overrides = dict(args.env)
    calibrations = open_loop_calibrations(args.objects, env_overrides) if "open-loop" in args.controllers else {}
    episodes = range(args.first_episode, args.first_episode + args.episodes)
    jobs = episode_jobs(args.controllers, args.objects, episodes, journal)
    start = time.perf_counter()
    for record in run_jobs(jobs, env_overrides, model_path, calibrations, args.workers, args.backend, args.address):
        journal.append(record)
    wall = time.perf_counter() - start
    by_key = {episode_key(r): r for r in journal.records}
    records = [by_key[(c, obj, e)] for c in args.controllers for obj in args.objects for e in episodes]
    table = write_results(Path(args.out), records, {"calibration": calibrations,
                                                    "held_out_env": {**HELD_OUT_ENV, **env_overrides},
                                                    "model": model_path, "wall_s": wall})
    return table, sum(len(eps) for _, _, eps in jobs), wall


def write_results(out: Path, records: list[dict[str, Any]], run: dict[str, Any]) -> str:
    """``summary.json`` (the summary of ``records`` and ``run``), ``table.md`` and ``paths.png``; returns the table."""
    summary = summarize(records)
    write_json_atomic(out / "summary.json", {"summary": summary, **run})
    table = table_markdown(summary)
    write_text_atomic(out / "table.md", table)
    plot_paths(records, out / "paths.png")
    return table


def write_extras(args: argparse.Namespace, model_path: str, env_overrides: dict[str, Any], out: Path) -> None:
    """``episode.mp4`` with ``--video``, ``virtual.json`` and ``virtual.png`` with ``--virtual``."""
    first = args.objects[0]
    if args.video:
        video = write_video(out / "episode.mp4", model_path, first, episode_seed(first, args.first_episode),
                            env_overrides)
        print(f"video: {out / 'episode.mp4'} ({video})")
    if args.virtual is not None:
        v = virtual_comparison(model_path, first, args.virtual, env_overrides, out)
        for name in ("sim", "virtual"):
            r = v[name]
            print(f"{name}: success {r['is_success']}, final error {r['final_distance_mm']:.1f} mm / "
                  f"{r['final_yaw_error_deg']:.1f} deg after {r['decisions']} decisions")
        print(f"virtual robot comparison in {v['wall_s']:.0f} s: {out / 'virtual.json'}, {out / 'virtual.png'}")


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    model_path = checked_inputs(parser, args)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    def body() -> None:
        with open_episode_journal(out) as journal:
            table, run, wall = evaluate(args, model_path, journal)
            print(table)
            print(f"{run} episodes run in {wall:.0f} s; {out / 'table.md'}, {out / 'paths.png'}")
            if model_path:
                write_extras(args, model_path, dict(args.env), out)

    status, _ = run_locked("oripixel-evaluate-goal", out, body, "episode", out / EPISODES_FILE)
    return status


if __name__ == "__main__":
    sys.exit(main())
