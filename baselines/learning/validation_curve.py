"""The deterministic learning curve of an ``oripixel-train`` run: its checkpoints on a validation set.

    python -m baselines.learning.validation_curve --run runs/hybrid-ppo [--checkpoints 5] [--episodes 6]
                                         [--objects i ii iv] [--first-episode 100] [--env NAME=VALUE ...]
                                         [--workers N] [--backend ray --address auto]

Each of ``--checkpoints`` checkpoints spread evenly over the run (the newest always among them)
runs the held-out episodes ``--first-episode`` .. ``+ --episodes`` of each object with the
deterministic policy, apart from the test episodes of ``oripixel-evaluate-goal`` (0-19); the
scripted controller runs the same episodes as the reference line. ``--env`` passes an
``OriPixelGoal-v0`` argument over the held-out set's, as for ``oripixel-evaluate-goal``.

Writes into ``RUN/validation/``, a folder of its own beside the training run (which may go on
meanwhile): ``run.json`` (the ``--env`` arguments), ``episodes.jsonl`` (one line per checkpoint and
episode, and per scripted episode, appended and fsync'd as each job of episodes ends; a checkpoint
is named by its decisions and the SHA-256 of its file, so one saved anew under the same name is
evaluated anew), ``validation_curve.csv`` and ``validation_curve.png`` (success rate and mean final
distance against decisions, beside the training curve of the stochastic policy), both written
atomically. Running the same command again continues: the episodes already in ``episodes.jsonl``
are not run again, a line a kill cut short is cut off and its job run again, a damaged line (or an
episode on two lines) is an error naming the file and the line; ``--env`` left out takes the
run's arguments, given it must equal them (as parsed values); the other options choose the
episodes. One process at a time writes ``RUN/validation`` (its ``run.lock``; ``oripixel-train``
locks ``RUN/run.lock``), and Ctrl-C ends the running jobs at once and exits with status 130, every
finished job kept. Before any worker starts, the env arguments, the training monitor and each
checkpoint still to evaluate (loaded once as the algorithm of ``train.json``, its spaces against
the env's) are checked; a bad one, a damaged file or a folder in use is an error naming it, exit
status 2. The jobs run on ``--workers`` local processes, or with ``--backend ray --address ...`` as Ray
tasks on a cluster (:mod:`oripixel_gym.run_folder.cluster`; every node reads the checkpoints at the paths
this machine has); this process writes every file.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys
from pathlib import Path
from typing import Any

import numpy as np

from oripixel_gym.core.objects import OBJECTS
from oripixel_gym.run_folder.cluster import DEFAULT_BACKEND, add_backend_options, check_backend_options, job_pool
from oripixel_gym.run_folder.files import atomic_write, write_text_atomic
from oripixel_gym.run_folder.journal import Journal, JournalError
from oripixel_gym.run_folder.lock import run_locked
from oripixel_gym.run_folder.options import argument_parser, given_options, run_settings
from oripixel_gym.run_folder.workers import results_of

from .env_settings import parse_env_argument
from .rollouts import (
    EPISODES_FILE,
    EPISODES_PER_JOB,
    HELD_OUT_OBJECTS,
    ModelFiles,
    check_env_settings,
    check_hybrid_model,
    check_record,
    episode_key,
    evaluate_object,
)
from .train import checkpoint_files, learning_curve, read_monitor

VALIDATION_FOLDER = "validation"
RUN_FILE = "run.json"

Checkpoint = tuple[int, str, Path]  # decisions, SHA-256 of the file, path
ValidationKey = tuple[str, Any, Any, str, int]  # controller, checkpoint decisions and SHA-256 (None: scripted), ...
Job = tuple[str, Checkpoint | None, str, list[int]]  # controller, checkpoint (None: scripted), object, episodes


def spread_checkpoints(folder: Path, n: int) -> list[tuple[int, Path]]:
    """``n`` checkpoints of ``folder`` evenly spread over the decisions, the newest included."""
    found = checkpoint_files(folder)
    if not found:
        raise FileNotFoundError(f"no checkpoint in {folder}")
    if n == 1:
        return [found[-1]]
    picks = np.unique(np.linspace(0, len(found) - 1, min(n, len(found))).round().astype(int))
    return [found[i] for i in picks]


def file_sha256(path: Path) -> str:
    """The SHA-256 of the file at ``path``, in hexadecimal."""
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def validation_key(record: dict[str, Any]) -> ValidationKey:
    """The (controller, checkpoint decisions, checkpoint SHA-256, object, episode) of an ``episodes.jsonl``
    record (the checkpoint's are None for the scripted controller); ``ValueError`` naming a bad one."""
    controller, obj, episode = episode_key(record)
    decisions, sha256 = record.get("checkpoint_decisions"), record.get("checkpoint_sha256")
    if controller == "hybrid":
        if not isinstance(decisions, int) or isinstance(decisions, bool) or decisions < 0:
            raise ValueError(f"checkpoint_decisions {decisions!r} is not a decision count (an integer >= 0)")
        if not isinstance(sha256, str) or len(sha256) != 64:
            raise ValueError(f"checkpoint_sha256 {sha256!r} is not the SHA-256 of a checkpoint")
    elif controller != "scripted" or decisions is not None or sha256 is not None:
        raise ValueError(f"controller {controller!r} with checkpoint_decisions {decisions!r}: a validation "
                         f"episode is the hybrid controller's at a checkpoint or the scripted controller's")
    return controller, decisions, sha256, obj, episode


def checkpoint_fields(checkpoint: Checkpoint | None) -> dict[str, Any]:
    """What a record says of the checkpoint that ran it (all None for the scripted controller)."""
    if checkpoint is None:
        return {"checkpoint": None, "checkpoint_decisions": None, "checkpoint_sha256": None}
    decisions, sha256, path = checkpoint
    return {"checkpoint": path.name, "checkpoint_decisions": decisions, "checkpoint_sha256": sha256}


def open_journal(out: Path) -> Journal:
    """``out``'s ``episodes.jsonl`` open for appending, healed and checked."""
    try:
        return Journal(out / EPISODES_FILE, validation_key, validate=check_record, what="episode")
    except JournalError as exc:
        raise JournalError(f"{exc}. Fix or delete the line(s) it names (an episode without a line is run again) "
                           f"and rerun") from exc


def validation_jobs(checkpoints: list[Checkpoint], objects: list[str], episodes: range,
                    journal: Journal) -> list[Job]:
    """The episodes of each checkpoint (and of the scripted controller) that ``journal`` lacks, in jobs of at
    most ``EPISODES_PER_JOB``."""
    jobs = []
    for checkpoint in [*checkpoints, None]:
        controller = "scripted" if checkpoint is None else "hybrid"
        decisions, sha256 = (None, None) if checkpoint is None else checkpoint[:2]
        for obj in objects:
            todo = [e for e in episodes if (controller, decisions, sha256, obj, e) not in journal]
            for i in range(0, len(todo), EPISODES_PER_JOB):
                jobs.append((controller, checkpoint, obj, todo[i:i + EPISODES_PER_JOB]))
    return jobs


def build_parser() -> argparse.ArgumentParser:
    p = argument_parser(prog="python -m baselines.learning.validation_curve", description=__doc__.split("\n\n")[0])
    p.add_argument("--run", required=True, help="an oripixel-train run folder (results go to its validation/)")
    p.add_argument("--checkpoints", type=int, default=5, help="checkpoints to evaluate (default: 5)")
    p.add_argument("--episodes", type=int, default=6, help="validation episodes per object (default: 6)")
    p.add_argument("--first-episode", type=int, default=100, help="first validation episode (default: 100)")
    p.add_argument("--objects", nargs="+", choices=list(OBJECTS), default=list(HELD_OUT_OBJECTS),
                   help="Table II objects (default: i ii iv)")
    p.add_argument("--env", type=parse_env_argument, action="append", default=[], metavar="NAME=VALUE",
                   help="an OriPixelGoal-v0 argument over the held-out set's (repeatable)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="processes (default: all CPUs)")
    add_backend_options(p)
    return p


def checked_jobs(parser: argparse.ArgumentParser, argv: list[str], args: argparse.Namespace, run: Path, out: Path,
                 journal: Journal, checkpoints: list[Checkpoint], episodes: range) -> tuple[dict[str, Any], list[Job]]:
    """The env arguments of the validation in ``out`` (``run.json``) and the jobs ``journal`` lacks, every
    input checked: a parser error (exit status 2) naming a bad one."""
    given = given_options(parser, argv)
    if "env" in given:
        given["env"] = dict(given["env"])
    try:
        env = run_settings(out / RUN_FILE, {"env": dict(args.env)}, given)["env"]
    except ValueError as exc:
        parser.error(str(exc))
    try:
        spaces = check_env_settings(args.objects, env, args.first_episode)
    except (TypeError, ValueError) as exc:
        parser.error(f"--env: {exc}")
    read_monitor(run / "monitor")  # the training curve: a damaged monitor file is named before anything runs
    jobs = validation_jobs(checkpoints, args.objects, episodes, journal)
    for path in dict.fromkeys(str(checkpoint[2]) for _, checkpoint, _, _ in jobs if checkpoint is not None):
        try:
            check_hybrid_model(path, *spaces)
        except FileNotFoundError as exc:
            parser.error(f"--run: {exc}")
        except ValueError as exc:
            parser.error(str(exc))
    return env, jobs


def evaluate_job(controller: str, checkpoint: Checkpoint | None, obj: str, episodes: list[int],
                 env: dict[str, Any], model: ModelFiles | None) -> list[dict[str, Any]]:
    """The records of one job (in a worker, perhaps on another machine): the episodes of ``controller`` (at
    ``checkpoint``, whose file and ``train.json`` are ``model``) on ``obj``."""
    records = evaluate_object(controller, obj, episodes, env, None if model is None else model.path(), None)
    return [{**record, **checkpoint_fields(checkpoint)} for record in records]


def run_jobs(jobs: list[Job], env: dict[str, Any], workers: int, journal: Journal, backend: str = DEFAULT_BACKEND,
             address: str | None = None) -> None:
    """Run ``jobs`` on ``backend``'s job pool (``workers`` local processes, or Ray tasks on the cluster at
    ``address``), appending each job's records as it ends."""
    from tqdm import tqdm

    with job_pool(backend, workers, address) as pool, tqdm(total=sum(len(job[3]) for job in jobs),
                                                           desc="validation episodes", unit="ep") as bar:
        models = {path: pool.share(ModelFiles.read(path))
                  for path in dict.fromkeys(str(job[1][2]) for job in jobs if job[1] is not None)}
        futures = [pool.submit(evaluate_job, *job, env, None if job[1] is None else models[str(job[1][2])])
                   for job in jobs]
        for records in results_of(futures):
            for record in records:
                journal.append(record)
                bar.update(1)


def curve_rows(records: list[dict[str, Any]]) -> list[tuple[str, int, float, float, int]]:
    """Per controller and checkpoint (decisions; 0 for the scripted controller): success rate, mean final
    distance [mm] and the number of episodes, hybrid first, by decisions."""
    groups: dict[tuple[str, int], list[dict[str, Any]]] = {}
    for r in records:
        groups.setdefault((r["controller"], r["checkpoint_decisions"] or 0), []).append(r)
    return [(controller, decisions, float(np.mean([r["success"] for r in group])),
             float(np.mean([r["final_distance_mm"] for r in group])), len(group))
            for (controller, decisions), group in sorted(groups.items())]


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser()
    args = parser.parse_args(argv)
    if min(args.checkpoints, args.episodes, args.workers) < 1 or args.first_episode < 0:
        parser.error("--checkpoints, --episodes and --workers must be positive integers, --first-episode at least 0")
    check_backend_options(parser, args)
    run = Path(args.run)
    try:
        spread = spread_checkpoints(run / "checkpoints", args.checkpoints)
    except FileNotFoundError as exc:
        parser.error(f"--run: {exc}")
    checkpoints = [(steps, file_sha256(path), path.resolve()) for steps, path in spread]
    episodes = range(args.first_episode, args.first_episode + args.episodes)
    controllers = [("hybrid", decisions, sha256) for decisions, sha256, _ in checkpoints] + [("scripted", None, None)]
    wanted = {(*controller, obj, e) for controller in controllers for obj in args.objects for e in episodes}
    out = run / VALIDATION_FOLDER
    out.mkdir(exist_ok=True)
    def body() -> list:
        with open_journal(out) as journal:
            env, jobs = checked_jobs(parser, argv, args, run, out, journal, checkpoints, episodes)
            if jobs:
                run_jobs(jobs, env, min(args.workers, len(jobs)), journal, args.backend, args.address)
            rows = curve_rows([r for r in journal.records if validation_key(r) in wanted])
            write_outputs(run, out, rows, args)
            return rows

    status, rows = run_locked(parser.prog, out, body, "episode", out / EPISODES_FILE)
    if status:
        return status
    for controller, decisions, success, distance, n in rows:
        print(f"{controller:8s} {decisions:7d} decisions: success {success:.2f}, mean final distance {distance:.1f} mm "
              f"({n} episodes)")
    print(f"validation curve: {out / 'validation_curve.csv'}, {out / 'validation_curve.png'}")
    return 0


def write_outputs(run: Path, out: Path, rows: list[tuple], args: argparse.Namespace) -> None:
    """``validation_curve.csv`` and ``validation_curve.png`` of ``rows`` in ``out``."""
    lines = [f"{c},{d},{s:.4f},{m:.2f},{n}\n" for c, d, s, m, n in rows]
    write_text_atomic(out / "validation_curve.csv",
                      "controller,decisions,success_rate,mean_final_distance_mm,episodes\n" + "".join(lines))
    plot(run, out, rows, args)


def plot(run: Path, out: Path, rows: list[tuple], args: argparse.Namespace) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    hybrid = [r for r in rows if r[0] == "hybrid"]
    scripted = next(r for r in rows if r[0] == "scripted")
    training = learning_curve(read_monitor(run / "monitor"), 200)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax1.plot(training["decisions"], training["success_rate"], color="0.7", label="training episodes (stochastic)")
    ax1.plot([r[1] for r in hybrid], [r[2] for r in hybrid], "o-", label="validation, deterministic")
    ax1.axhline(scripted[2], color="tab:green", ls="--", label="scripted controller, validation")
    ax1.set_ylabel("success rate")
    ax1.set_ylim(-0.02, 1.02)
    ax1.legend(fontsize=8)
    ax2.plot([r[1] for r in hybrid], [r[3] for r in hybrid], "o-")
    ax2.axhline(scripted[3], color="tab:green", ls="--")
    ax2.set_ylabel("mean final distance [mm]")
    ax2.set_xlabel("decisions (all envs)")
    fig.suptitle(f"{run.name}: objects {' '.join(args.objects)}, validation episodes "
                 f"{args.first_episode}-{args.first_episode + args.episodes - 1}")
    fig.tight_layout()
    with atomic_write(out / "validation_curve.png") as fh:
        fig.savefig(fh, format="png", dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
