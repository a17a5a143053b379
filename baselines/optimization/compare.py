"""HEBO against the classic alternatives on the same task, budget (or wall time) and seeds.

Runs every optimiser for every seed as an ordinary run folder ``OUT/<optimizer>-seed<seed>``
(so an interrupted comparison continues where it stopped: run the same command again), scores
the authors' published parameter set for the task through the same env, and prints a table:
best reward per seed, the median best-so-far curve at a few budgets, and the published reward.
``OUT/summary.json`` and ``OUT/comparison.png`` (median curves, min-max bands) hold the same.

Example (object i, task x+, fast mode, 5 s trials)::

    python -m baselines.optimization.compare --task x+ --mode fast --budget 200 --batch 8 --seeds 0 1 2 \\
        --optimizers hebo random cmaes --workers 2 --out runs/compare-x+

With ``--time`` (e.g. ``--time 30m``) every run gets the same wall time, and the curves run over the
simulated trials the longest run made. ``--initial`` goes to the HEBO optimisers only, ``--handover``
to hebo-cmaes only.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from oripixel_gym.core.config import given_arguments
from oripixel_gym.core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from oripixel_gym.run_folder.lock import RunLockedError
from oripixel_gym.sim.evaluation import BatchEvaluator

from .cli import add_env_options, add_execution_options, add_run_options, cli_message
from .journal import RUN_FILE, JournalError, best_so_far, read_json, write_json_atomic
from .optimizers import OPTIMIZER_NAMES
from .plots import plot_median_curves
from .run_config import RunConfig, options_for, same_run, validate_execution
from .runner import OptimizationResult, create_run, load_run, resume

# The run options one comparison shares across its runs (each run has its own optimizer and seed).
SHARED_RUN_OPTIONS = ("budget", "time", "batch", "early_stop", "infeasible", "max_suggestions", "initial", "handover")
DEFAULT_OPTIMIZERS = ("hebo", "random", "cmaes")

PUBLISHED_FILE = "published.json"


def published_label(task: str, mode: str) -> str | None:
    """The authors' label of the published set for ``task`` in ``mode`` (see ``PUBLISHED_TASK``), if any."""
    for (set_mode, label), _ in PUBLISHED_PARAMS.items():
        if set_mode == mode and PUBLISHED_TASK.get(label) == task:
            return label
    return None


def published_reward(env: dict[str, Any], out: Path) -> dict[str, Any] | None:
    """Reward of the published set for ``env``'s task and mode in this env (cached in ``out``)."""
    label = published_label(env["task"], env.get("mode", "custom"))
    if label is None:
        return None
    path = out / PUBLISHED_FILE
    if path.exists():
        cached = read_json(path)
        if cached["env"] == env:
            return cached
    params = PUBLISHED_PARAMS[(env["mode"], label)]
    with BatchEvaluator(workers=1, **env) as evaluator:
        result = evaluator.evaluate([params])[0]
    entry = {"env": env, "label": label, "params": params.tolist(), "reward": float(result.reward),
             "v": float(result.info["v"]), "feasible": bool(result.info["feasible"])}
    write_json_atomic(path, entry)
    return entry


def curve(result: OptimizationResult, budget: int) -> np.ndarray:
    """Best reward so far after 1..budget of what the run's budget counts (evaluations, or simulated
    trials with ``infeasible`` free / project); a run that stopped short keeps its last value
    (NaN throughout if it has none)."""
    history = best_so_far([r for r in result.records if result.config.counted(r)])[:budget]
    if len(history) == 0:
        return np.full(budget, np.nan)
    return np.concatenate([history, np.full(budget - len(history), history[-1])])


def checkpoints(budget: int) -> list[int]:
    """Budgets at which the table reports the median curve: a quarter, half and all of it, and 50 / 100."""
    points = {max(1, budget // 4), max(1, budget // 2), budget, *(b for b in (50, 100) if b < budget)}
    return sorted(points)


def summarize(results: dict[str, list[OptimizationResult]], budget: int,
              published: dict[str, Any] | None) -> dict[str, Any]:
    """Per optimiser: best reward per seed, median of the best-so-far curves at :func:`checkpoints`."""
    table: dict[str, Any] = {"budget": budget, "checkpoints": checkpoints(budget), "published": published,
                             "optimizers": {}}
    for name, runs in results.items():
        curves = np.array([curve(r, budget) for r in runs])
        table["optimizers"][name] = {
            "seeds": [r.config.seed for r in runs],
            "best": [r.best_reward for r in runs],
            "evaluations": [len(r.records) for r in runs],
            "median_curve": {str(b): float(np.median(curves[:, b - 1])) for b in table["checkpoints"]},
            "median_best": float(np.median(curves[:, -1])),
        }
    return table


def format_table(summary: dict[str, Any]) -> str:
    """The summary as a plain-text table (rewards = -J; fast mode: m/s along the task)."""
    points = summary["checkpoints"]
    head = f"{'optimizer':10s} {'best per seed':34s} " + " ".join(f"{'med@' + str(b):>10s}" for b in points)
    lines = [head, "-" * len(head)]
    for name, row in summary["optimizers"].items():
        bests = ", ".join(f"{b:.5f}" for b in row["best"])
        lines.append(f"{name:10s} {bests:34s} " + " ".join(f"{row['median_curve'][str(b)]:10.5f}" for b in points))
    published = summary["published"]
    if published is None:
        lines.append("published set: none for this task and mode")
    else:
        lines.append(f"published set {published['label']} (task via PUBLISHED_TASK): reward {published['reward']:.5f}")
    opts = summary["optimizers"]
    if "hebo" in opts and "random" in opts:
        h, r = opts["hebo"]["median_best"], opts["random"]["median_best"]
        lines.append(f"median best: hebo {h:.5f} vs random {r:.5f} -> "
                     + ("hebo better" if h > r else "hebo NOT better"))
    return "\n".join(lines)


def build_compare_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m baselines.optimization.compare",
                                description="Run several optimisers over several seeds on one task and "
                                            "compare them with the published parameter set.")
    p.add_argument("--out", required=True, type=Path, help="folder of the comparison (one run folder per run)")
    p.add_argument("--optimizers", nargs="+", choices=OPTIMIZER_NAMES, default=list(DEFAULT_OPTIMIZERS),
                   help=f"optimisers to compare (default: {' '.join(DEFAULT_OPTIMIZERS)})")
    p.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2], help="optimiser seeds (default: 0 1 2)")
    add_run_options(p, SHARED_RUN_OPTIONS)
    add_execution_options(p)
    add_env_options(p)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_compare_parser()
    args = parser.parse_args(argv)
    if len(set(args.seeds)) != len(args.seeds) or len(set(args.optimizers)) != len(args.optimizers):
        parser.error("--seeds and --optimizers must not repeat a value")
    env, shared = given_arguments(args), given_arguments(args, SHARED_RUN_OPTIONS)
    configs = {(name, seed): RunConfig(env=env, optimizer=name, seed=seed, **options_for(name, shared))
               for name in args.optimizers for seed in args.seeds}
    try:
        workers = validate_execution(args.workers, args.backend, args.address)
        configs = {key: config.for_workers(workers).validated() for key, config in configs.items()}
        args.out.mkdir(parents=True, exist_ok=True)
        for (name, seed), config in configs.items():
            folder = args.out / f"{name}-seed{seed}"
            if (folder / RUN_FILE).exists():
                if not same_run(load_run(folder), config, args.batch is not None):
                    raise ValueError(f"out {str(folder)!r} holds a run with other settings; use another --out")
            else:
                create_run(folder, config)
    except (ValueError, OSError) as exc:
        parser.error(cli_message(str(exc)))
    except JournalError as exc:
        print(f"compare: error: {exc}", file=sys.stderr)
        return 1
    first = next(iter(configs.values()))  # the env and the budget are every run's
    env_resolved, budget = first.env, first.budget
    results: dict[str, list[OptimizationResult]] = {name: [] for name in args.optimizers}
    try:
        for seed in args.seeds:
            for name in args.optimizers:
                results[name].append(resume(args.out / f"{name}-seed{seed}", workers=workers, backend=args.backend,
                                            address=args.address, progress=not args.no_progress,
                                            overlap=not args.no_overlap))
        published = published_reward(env_resolved, args.out)
    except RunLockedError as exc:
        print(f"compare: error: {exc}", file=sys.stderr)
        return 2
    except JournalError as exc:
        print(f"compare: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("\ninterrupted; run the same command again to continue", file=sys.stderr)
        return 130
    if budget is None:  # a time limit only: the curves run as far as the longest run got
        budget = max(1, *(sum(r.config.counted(x) for x in r.records) for rs in results.values() for r in rs))
    summary = summarize(results, budget, published)
    write_json_atomic(args.out / "summary.json", summary)
    plot_median_curves({n: np.array([curve(r, budget) for r in rs]) for n, rs in results.items()},
                       args.out / "comparison.png",
                       f"task {env_resolved['task']}, {env_resolved.get('mode', 'custom')} mode, "
                       f"{len(args.seeds)} seeds",
                       None if published is None else (f"published {published['label']}", published["reward"]))
    print(format_table(summary))
    print(f"runs, summary.json and comparison.png in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
