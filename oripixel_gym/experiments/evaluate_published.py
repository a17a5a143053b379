"""Evaluate the published CPG parameter sets in ``OriPixel-v0`` and print their figures.

    oripixel-evaluate [--friction 0.5] [--duration 5] [--workers 2] [--json out.json]

Each set runs on the task (world direction) it drives in our model (``PUBLISHED_TASK``) with
its mode's weights; the sets run in parallel through :class:`~oripixel_gym.sim.evaluation.BatchEvaluator`.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

from ..core.config import add_arguments, given_arguments
from ..core.metrics import METRIC_NAMES
from ..core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from ..sim.evaluation import BatchEvaluator

COLUMNS = (*METRIC_NAMES, "J")
ENV_OPTIONS = ("friction", "duration", "settle", "servo_kp", "timestep", "obj", "control_rate")


def evaluate_published(workers: int, **env_kwargs) -> list[dict]:
    """Reward and metrics of every published set, one row per set."""
    rows = []
    by_setup: dict[tuple[str, str], list[tuple[str, str]]] = {}
    for mode, label in PUBLISHED_PARAMS:
        by_setup.setdefault((PUBLISHED_TASK[label], mode), []).append((mode, label))
    for (task, mode), keys in by_setup.items():
        with BatchEvaluator(workers=min(workers, len(keys)), task=task, mode=mode, **env_kwargs) as batch:
            results = batch.evaluate([PUBLISHED_PARAMS[k] for k in keys])
        for (mode_, label), result in zip(keys, results):
            row = {"mode": mode_, "label": label, "task": task, "reward": result.reward}
            row.update({c: result.info[c] for c in COLUMNS})
            rows.append(row)
    return rows


def format_table(rows: list[dict]) -> str:
    header = f"{'mode':7s} {'label':5s} {'task':4s} {'v mm/s':>8s} {'|d| mm':>8s} {'yaw rad':>8s} " \
             f"{'max z mm':>8s} {'z std mm':>8s} {'reward':>9s}"
    lines = [header, "-" * len(header)]
    for r in rows:
        disp = (r["displacement_x"] ** 2 + r["displacement_y"] ** 2) ** 0.5
        lines.append(f"{r['mode']:7s} {r['label']:5s} {r['task']:4s} {r['v'] * 1e3:8.2f} {disp * 1e3:8.1f} "
                     f"{r['yaw_change']:8.4f} {r['max_z'] * 1e3:8.2f} {r['z_std'] * 1e3:8.2f} {r['reward']:9.5f}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_arguments(parser.add_argument_group("environment (OriPixel-v0 arguments)"), ENV_OPTIONS)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="parallel trials")
    parser.add_argument("--json", help="also write the rows to this JSON file")
    args = parser.parse_args(argv)
    env_kwargs = given_arguments(args, ENV_OPTIONS)
    start = time.perf_counter()
    try:
        rows = evaluate_published(args.workers, **env_kwargs)
    except ValueError as err:
        print(f"oripixel-evaluate: {err}", file=sys.stderr)
        return 2
    print(format_table(rows))
    given = ", ".join(f"{k} {v}" for k, v in env_kwargs.items())
    print(f"({len(rows)} trials{', ' + given if given else ''}; {time.perf_counter() - start:.1f} s wall)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
