"""``oripixel-optimize``: find the 8 CPG parameters for a task and mode.

Example::

    oripixel-optimize --task y+ --mode fast --budget 200 --batch 8 --out runs/y-fast
    oripixel-optimize --resume --out runs/y-fast          # after an interruption
    oripixel-optimize --task x- --mode fast --time 30m --optimizer hebo-cmaes --out runs/x-minus \
        --warm-start runs/x-plus                          # x+'s best sets, mirrored, evaluated first
    oripixel-optimize --task x+ --mode fast --time 30m --optimizer hebo --initial 50 --out runs/x-hebo

Every option is derived from a definition elsewhere: the env's settings from
:mod:`oripixel_gym.core.config` (every command-line setting of a trial), the run's own from the
fields of :class:`~baselines.optimization.run_config.RunConfig`; their defaults and help text come with them.
Options are spelled out in full: an abbreviation (``--budg``) is an error, not another option.

Exit status: 0 when the run is complete, 2 on a bad argument (nothing simulated, nothing
written) or when another process is writing the run folder, 1 if the run folder's files are
inconsistent, 130 when interrupted (Ctrl-C; every finished evaluation is kept, ``--resume``
continues).
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path
from typing import Sequence

from oripixel_gym.core.config import (
    TRIAL_PARTS,
    EnvConfig,
    add_arguments,
    cli_setting_names,
    default_config,
    given_arguments,
    option_name,
)
from oripixel_gym.core.cpg import PARAM_NAMES, PARAM_UNITS
from oripixel_gym.run_folder.cluster import add_backend_options
from oripixel_gym.run_folder.lock import RunLockedError
from oripixel_gym.run_folder.options import argument_parser, conflicts_message, option_conflicts

from .journal import BEST_FILE, CSV_FILE, JOURNAL_FILE, PLOT_FILE, JournalError
from .run_config import ENV_ARGUMENTS, RUN_OPTIONS, RunConfig, run_option_fields, validate_execution
from .runner import OptimizationResult, cap_message, create_run, load_run, resume
from .warm_start import warm_start_sets

EXECUTION_OPTIONS = ("workers", "backend", "address")


def add_execution_options(p: argparse.ArgumentParser) -> None:
    """Options that say how a run is executed (they may change on --resume)."""
    g = p.add_argument_group("execution")
    g.add_argument("--workers", type=int, help="parallel evaluations / local Ray CPUs (default: all CPUs)")
    add_backend_options(g)
    g.add_argument("--no-progress", action="store_true", help="no progress bar")
    g.add_argument("--no-overlap", action="store_true",
                   help="hebo-feasible, hebo-cmaes: compute each next batch before its simulations instead of "
                        "beside the last batch's (the same journal; to measure what the overlap gains)")


def add_env_options(p: argparse.ArgumentParser) -> None:
    """One option per command-line setting of a trial (:func:`oripixel_gym.core.config.cli_setting_names`),
    with the setting's help text, unit and default; each defaults to None (not given)."""
    add_arguments(p.add_argument_group("environment (OriPixel-v0 arguments)"), cli_setting_names())


def argument_type(parse):
    """``parse`` as an argparse type: its ``ValueError`` message becomes the option's error."""
    if parse is int:
        return int

    def convert(text: str):
        try:
            return parse(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from exc

    return convert


def add_run_options(group: argparse.ArgumentParser | argparse._ArgumentGroup,
                    names: Sequence[str] = RUN_OPTIONS) -> None:
    """One option per :class:`RunConfig` field in ``names``, with its help text and default; each
    defaults to None (not given), so the config's own default applies."""
    options = run_option_fields()
    for name in names:
        meta, default = options[name].metadata, options[name].default
        help_text = meta["doc"] if default is None else f"{meta['doc']} (default: {default})"
        if meta["choices"] is not None:
            group.add_argument(option_name(name), choices=meta["choices"], help=help_text)
        else:
            group.add_argument(option_name(name), type=argument_type(meta["parse"]), nargs=meta["nargs"],
                               metavar=meta["metavar"] or name.upper(), help=help_text)


def build_parser() -> argparse.ArgumentParser:
    p = argument_parser(
        prog="oripixel-optimize",
        description="Optimise the 8 CPG parameters of Ori-Pixel for a task and mode (paper Sec. III-C) "
                    "with HEBO (the paper's, or kept inside the IK workspace and handing over to CMA-ES), CMA-ES "
                    "or random search, journaling every evaluation.",
        epilog="Infeasible suggestions (CPG outside the IK workspace) are not simulated; by default they count "
               "toward the budget (--infeasible free or project: the budget counts simulated trials). A run "
               "stops at --budget or --time, whichever comes first; its clock is in every journal line "
               "('elapsed') and --resume continues the time left. The same seed gives the same journal: "
               "hebo-feasible and hebo-cmaes compute their next batch while the last one runs, in a fixed "
               "order. Without --resume the output folder must be new or empty; with --resume, "
               "options that define the run may be repeated but not changed.")
    run = p.add_argument_group("run")
    run.add_argument("--out", required=True, type=Path, help="run folder (journal, best.json, CSV, plot)")
    run.add_argument("--resume", action="store_true", help="continue the interrupted run in --out")
    add_run_options(run)
    add_execution_options(p)
    add_env_options(p)
    return p


def cli_message(message: str) -> str:
    """An error message with its leading parameter name written as the CLI option."""
    names = sorted({*RUN_OPTIONS, *ENV_ARGUMENTS, *EXECUTION_OPTIONS, "out"}, key=len, reverse=True)
    for name in names:
        if re.match(rf"{name}\b", message):
            return option_name(name) + message[len(name):]
    return message


def resume_conflicts(args: argparse.Namespace, config: RunConfig) -> list[str]:
    """Options given on the command line that differ from the run being resumed (``config``, as
    stored in its ``run.json``).

    Options are compared as parsed values (the parser takes no abbreviation). An env setting
    conflicts when the trial it gives differs from the stored one, both resolved by
    :mod:`oripixel_gym.core.config` (so repeating a default, or the mode the run resolved, is no
    conflict). ``ValueError`` if a given setting is not valid.
    """
    run_options = {name: getattr(config, name) for name in RUN_OPTIONS}
    conflicts = option_conflicts(given_arguments(args, RUN_OPTIONS), run_options)
    given_env = given_arguments(args)
    stored = EnvConfig.from_kwargs(TRIAL_PARTS, **config.env).flat(TRIAL_PARTS)
    defaults = default_config()
    shown = {name: config.env.get(name, stored[name] if defaults[name] is None else defaults[name])
             for name in given_env}

    def same_trial(name: str, given) -> bool:
        return EnvConfig.from_kwargs(TRIAL_PARTS, **{**config.env, name: given}).flat(TRIAL_PARTS) == stored

    return conflicts + option_conflicts(given_env, shown, same_trial)


def summary(result: OptimizationResult) -> str:
    """What the run found, as printed at its end: counts, the best evaluation, the files."""
    best = result.best
    if result.config.counts_simulated:
        head = (f"{result.n_simulated} of {result.config.budget} simulated trials, {len(result.records)} suggestions "
                f"(cap {result.config.cap})")
        if result.config.infeasible == "project":
            head += f", {result.n_projected} projected into the IK workspace"
    elif result.config.budget is None:
        head = f"{len(result.records)} evaluations"
    else:
        head = f"{len(result.records)} of {result.config.budget} evaluations"
    if result.config.time is not None:
        head += (f" in {result.elapsed:.0f} s of {result.config.time:.0f} s"
                 + (" (stopped at the time limit)" if result.timed_out else ""))
    lines = [head + (" (stopped early: no improvement over the window)" if result.stopped_early else ""),
             f"{result.n_infeasible} infeasible (CPG outside the IK workspace, not simulated), "
             f"{result.n_unhealthy} unhealthy (simulation failed its health check, scored as infeasible)"]
    if result.capped:
        lines.append(cap_message(result.config, result.records))
    if best is not None:
        lines.append(f"best reward {best['reward']:.6g} (J = {best['J']:.6g}, v = {best['v']:.6g} m/s) "
                     f"at evaluation {best['i']}")
        lines += [f"  {n:8s} = {best['params'][n]:.6g} {u}" for n, u in zip(PARAM_NAMES, PARAM_UNITS)]
    lines.append("files: " + ", ".join(str(result.out / f) for f in (JOURNAL_FILE, BEST_FILE, CSV_FILE, PLOT_FILE)))
    return "\n".join(lines)


def error(message: str) -> None:
    print(f"oripixel-optimize: error: {message}", file=sys.stderr)


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        workers = validate_execution(args.workers, args.backend, args.address)
        if args.resume:
            config = load_run(args.out)
            if args.warm_start is not None:
                args.warm_start = warm_start_sets(args.warm_start, **config.env)
            conflicts = resume_conflicts(args, config)
            if conflicts:
                parser.error(conflicts_message(args.out, conflicts))
        else:  # checks every argument, then the folder
            if args.warm_start is not None:
                args.warm_start = warm_start_sets(args.warm_start, **given_arguments(args))
            create_run(args.out, RunConfig(env=given_arguments(args), **given_arguments(args, RUN_OPTIONS)), workers)
    except ValueError as exc:
        parser.error(cli_message(str(exc)))
    except JournalError as exc:
        error(str(exc))
        return 1
    try:
        result = resume(args.out, workers=args.workers, backend=args.backend, address=args.address,
                        progress=not args.no_progress, overlap=not args.no_overlap)
    except RunLockedError as exc:
        error(str(exc))
        return 2
    except JournalError as exc:
        error(str(exc))
        return 1
    except KeyboardInterrupt:
        print(f"\ninterrupted; every finished evaluation is in {args.out / JOURNAL_FILE}. "
              f"Continue with: oripixel-optimize --resume --out {args.out}", file=sys.stderr)
        return 130
    print(summary(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
