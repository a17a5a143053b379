"""``oripixel-optimize``: find the 8 CPG parameters for a task and mode.

Example::

    oripixel-optimize --task y+ --mode fast --budget 200 --batch 8 --out runs/y-fast
    oripixel-optimize --resume --out runs/y-fast          # after an interruption

Exit status: 0 when the run is complete, 2 on a bad argument (nothing simulated, nothing
written), 1 if the run folder's files are inconsistent, 130 when interrupted (Ctrl-C; every
finished evaluation is kept, ``--resume`` continues).
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path
from typing import Any, Sequence

from oripixel_gym import constants as C
from oripixel_gym.cpg import PARAM_NAMES, PARAM_UNITS
from oripixel_gym.config import default_config
from oripixel_gym.objects import OBJECTS
from oripixel_gym.tasks import TASK_NAMES

from .backends import BACKEND_NAMES
from .journal import BEST_FILE, CSV_FILE, JOURNAL_FILE, PLOT_FILE, JournalError
from .optimizers import OPTIMIZER_NAMES
from .runner import OptimizationResult, RunConfig, create_run, load_run, resume, validate_execution

RUN_OPTIONS = ("optimizer", "budget", "batch", "seed", "early_stop")  # RunConfig fields
ENV_OPTIONS = ("task", "mode", "obj", "duration", "settle", "friction", "servo_kp", "rows", "cols", "control_rate")
DEFAULTS: dict[str, Any] = {"task": "y+", "mode": None, "optimizer": "hebo", "budget": 200, "batch": 8, "seed": 0,
                            "early_stop": None}


def add_execution_options(p: argparse.ArgumentParser) -> None:
    """Options that say how a run is executed (they may change on --resume)."""
    g = p.add_argument_group("execution")
    g.add_argument("--workers", type=int, help="parallel evaluations / local Ray CPUs (default: all CPUs)")
    g.add_argument("--backend", choices=BACKEND_NAMES, default="local", help="where batches run (default: local)")
    g.add_argument("--address", help="Ray cluster address for --backend ray ('auto', 'host:6379', "
                                     "'ray://host:10001', or 'local' for a private local instance)")
    g.add_argument("--no-progress", action="store_true", help="no progress bar")


def add_env_options(p: argparse.ArgumentParser) -> None:
    """The OriPixel-v0 arguments a run can set."""
    g = p.add_argument_group("environment (OriPixel-v0 arguments)")
    g.add_argument("--task", choices=TASK_NAMES, help="world direction or rotation sense (default: y+)")
    g.add_argument("--mode", choices=tuple(C.MODE_WEIGHTS), help="cost weights of Eq. 4 (default: fast, "
                                                                 "rotation for cw/ccw)")
    g.add_argument("--obj", choices=tuple(OBJECTS), help="object of Table II (default: i)")
    g.add_argument("--duration", type=float, help=f"s of CPG per trial (default: {C.TRIAL_DURATION})")
    g.add_argument("--settle", type=float, help=f"s of settling before the CPG (default: {C.SETTLE_DURATION})")
    g.add_argument("--friction", type=float, help=f"sliding friction plate/object (default: {C.FRICTION})")
    g.add_argument("--servo-kp", type=float, help=f"servo gain, N m/rad (default: {C.SERVO_KP})")
    g.add_argument("--rows", type=int, help=f"modules along y (default: {C.GRID_ROWS})")
    g.add_argument("--cols", type=int, help=f"modules along x (default: {C.GRID_COLS})")
    g.add_argument("--control-rate", type=float, help=f"Hz of activation updates (default: {C.CONTROL_RATE})")


def add_budget_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--budget", type=int, help="number of evaluations (default: 200)")
    p.add_argument("--batch", type=int, help="suggestions evaluated in parallel per step (default: 8)")
    p.add_argument("--early-stop", type=int, metavar="WINDOW",
                   help="stop when the best reward has not improved over WINDOW evaluations")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="oripixel-optimize",
        description="Optimise the 8 CPG parameters of Ori-Pixel for a task and mode (paper Sec. III-C) "
                    "with HEBO, CMA-ES or random search, journaling every evaluation.",
        epilog="Infeasible suggestions (CPG outside the IK workspace) are not simulated but count toward "
               "the budget. Without --resume the output folder must be new or empty; with --resume, "
               "options that define the run may be repeated but not changed.")
    run = p.add_argument_group("run")
    run.add_argument("--out", required=True, type=Path, help="run folder (journal, best.json, CSV, plot)")
    run.add_argument("--resume", action="store_true", help="continue the interrupted run in --out")
    run.add_argument("--optimizer", choices=OPTIMIZER_NAMES, help="default: hebo")
    run.add_argument("--seed", type=int, help="optimiser seed (default: 0)")
    add_budget_options(run)
    add_execution_options(p)
    add_env_options(p)
    return p


def env_arguments(args: argparse.Namespace) -> dict[str, Any]:
    """The OriPixel-v0 arguments given on the command line (task defaults to y+)."""
    env = {name: getattr(args, name) for name in ENV_OPTIONS if getattr(args, name) is not None}
    env.setdefault("task", DEFAULTS["task"])
    return env


def _option(name: str) -> str:
    return "--" + name.replace("_", "-")


def cli_message(message: str) -> str:
    """An error message with its leading parameter name written as the CLI option."""
    names = sorted({*RUN_OPTIONS, *ENV_OPTIONS, "workers", "backend", "address", "out"}, key=len, reverse=True)
    for name in names:
        if re.match(rf"{name}\b", message):
            return _option(name) + message[len(name):]
    return message


def resume_conflicts(args: argparse.Namespace, config: RunConfig) -> list[str]:
    """Options given on the command line that differ from the run being resumed."""
    conflicts = []
    for name in RUN_OPTIONS:
        given, stored = getattr(args, name), getattr(config, name)
        if given is not None and given != stored:
            conflicts.append(f"{_option(name)} {given} (the run has {stored})")
    defaults = default_config()
    for name in ENV_OPTIONS:
        given, stored = getattr(args, name), config.env.get(name, defaults[name])
        if given is not None and given != stored:
            conflicts.append(f"{_option(name)} {given} (the run has {stored})")
    return conflicts


def summary(result: OptimizationResult) -> str:
    best = result.best
    lines = [f"{len(result.records)} of {result.config.budget} evaluations"
             + (" (stopped early: no improvement over the window)" if result.stopped_early else "")]
    if best is not None:
        lines.append(f"best reward {best['reward']:.6g} (J = {best['J']:.6g}, v = {best['v']:.6g} m/s) "
                     f"at evaluation {best['i']}")
        lines += [f"  {n:8s} = {best['params'][n]:.6g} {u}" for n, u in zip(PARAM_NAMES, PARAM_UNITS)]
    lines.append("files: " + ", ".join(str(result.out / f) for f in (JOURNAL_FILE, BEST_FILE, CSV_FILE, PLOT_FILE)))
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        validate_execution(args.workers, args.backend, args.address)
        if args.resume:
            config = load_run(args.out)
            conflicts = resume_conflicts(args, config)
            if conflicts:
                parser.error(f"--resume: options conflict with the run in {args.out}: " + "; ".join(conflicts)
                             + ". Drop them, or start a new run in another folder.")
        else:
            run = {name: DEFAULTS[name] if getattr(args, name) is None else getattr(args, name) for name in RUN_OPTIONS}
            create_run(args.out, RunConfig(env=env_arguments(args), **run))  # checks every argument, then the folder
    except ValueError as exc:
        parser.error(cli_message(str(exc)))
    try:
        result = resume(args.out, workers=args.workers, backend=args.backend, address=args.address,
                        progress=not args.no_progress)
    except JournalError as exc:
        print(f"oripixel-optimize: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"\ninterrupted; every finished evaluation is in {args.out / JOURNAL_FILE}. "
              f"Continue with: oripixel-optimize --resume --out {args.out}", file=sys.stderr)
        return 130
    print(summary(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
