"""The deterministic learning curve of an ``oripixel-train`` run: its checkpoints on a validation set.

    python -m baselines.learning.validation_curve --run runs/hybrid-ppo [--checkpoints 5] [--episodes 6]
                                         [--objects i ii iv] [--first-episode 100] [--workers N]

Each of ``--checkpoints`` checkpoints spread evenly over the run (the newest always among them)
runs the held-out episodes ``--first-episode`` .. ``+ --episodes`` of each object with the
deterministic policy, apart from the test episodes of ``oripixel-evaluate-goal`` (0-19); the
scripted controller runs the same episodes as the reference line. Writes ``validation_curve.csv``
and ``validation_curve.png`` (success rate and mean final distance against decisions, beside the
training curve of the stochastic policy) into the run folder.
"""

from __future__ import annotations

import argparse
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from .rollouts import HELD_OUT_OBJECTS, evaluate_object
from .train import CHECKPOINT_RE, learning_curve, read_monitor


def spread_checkpoints(folder: Path, n: int) -> list[tuple[int, Path]]:
    """``n`` checkpoints of ``folder`` evenly spread over the decisions, the newest included."""
    found = sorted((int(m.group(1)), p) for p in folder.glob("*_steps.zip") if (m := CHECKPOINT_RE.search(p.name)))
    if not found:
        raise FileNotFoundError(f"no checkpoint in {folder}")
    if n == 1:
        return [found[-1]]
    picks = np.unique(np.linspace(0, len(found) - 1, min(n, len(found))).round().astype(int))
    return [found[i] for i in picks]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m baselines.learning.validation_curve", description=__doc__.split("\n\n")[0])
    p.add_argument("--run", required=True, help="an oripixel-train run folder")
    p.add_argument("--checkpoints", type=int, default=5, help="checkpoints to evaluate (default: 5)")
    p.add_argument("--episodes", type=int, default=6, help="validation episodes per object (default: 6)")
    p.add_argument("--first-episode", type=int, default=100, help="first validation episode (default: 100)")
    p.add_argument("--objects", nargs="+", default=list(HELD_OUT_OBJECTS))
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    args = p.parse_args(argv)
    if min(args.checkpoints, args.episodes, args.workers) < 1 or args.first_episode < 0:
        p.error("--checkpoints, --episodes and --workers must be positive integers, --first-episode at least 0")
    run = Path(args.run)
    checkpoints = spread_checkpoints(run / "checkpoints", args.checkpoints)
    episodes = list(range(args.first_episode, args.first_episode + args.episodes))
    jobs = [(steps, "hybrid", str(path.resolve()), obj) for steps, path in checkpoints for obj in args.objects]
    jobs += [(0, "scripted", None, obj) for obj in args.objects]
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        futures = [pool.submit(evaluate_object, controller, obj, episodes, {}, path, None)
                   for _, controller, path, obj in jobs]
        results: dict[tuple[str, int], list[dict]] = {}
        for (steps, controller, _, _), future in zip(jobs, futures):
            results.setdefault((controller, steps), []).extend(future.result())
    rows = []
    for (controller, steps), records in sorted(results.items()):
        rows.append((controller, steps, float(np.mean([r["success"] for r in records])),
                     float(np.mean([r["final_distance_mm"] for r in records])), len(records)))
    with open(run / "validation_curve.csv", "w") as f:
        f.write("controller,decisions,success_rate,mean_final_distance_mm,episodes\n")
        for row in rows:
            f.write(f"{row[0]},{row[1]},{row[2]:.4f},{row[3]:.2f},{row[4]}\n")
            print(f"{row[0]:8s} {row[1]:7d} decisions: success {row[2]:.2f}, mean final distance {row[3]:.1f} mm "
                  f"({row[4]} episodes)")
    plot(run, rows, args)
    return 0


def plot(run: Path, rows: list[tuple], args: argparse.Namespace) -> None:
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
    fig.savefig(run / "validation_curve.png", dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
