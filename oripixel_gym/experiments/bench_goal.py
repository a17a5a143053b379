"""Decisions per core-second of ``OriPixelGoal-v0`` per physics preset and decision period.

    python -m oripixel_gym.experiments.bench_goal [--physics paper fast] [--period default 0.25] [--decisions 20]
                                                  [--repeats 3] [--workers N] [--json]

Full 5 x 5 surface with object i (or ``--rows`` / ``--obj``), one env in this process, one episode of
seeded random actions (residual, direction and rotation uniform in [-1, 1]), medians of ``--repeats``
runs (:func:`oripixel_gym.experiments.bench.goal_figures`): decisions per core-second and per wall
second, simulated seconds per wall second, the cost per physics step over bare ``mujoco.rollout`` of
the same servo targets, the first reset (a settle) apart, and with ``--workers`` N > 1 the scaling of
``gym.make_vec`` over N envs. Prints the 1-minute load average with each line, since the figures
depend on what else the machine runs.
"""

from __future__ import annotations

import argparse
import json
import os

import oripixel_gym  # noqa: F401  (registers the envs)

from ..core.config import PHYSICS_PRESETS

from .bench import goal_figures


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--physics", nargs="+", default=["paper", "fast"], choices=tuple(PHYSICS_PRESETS))
    parser.add_argument("--period", nargs="+", default=["default", "0.25"],
                        help="decision periods [s]; 'default': one CPG cycle")
    parser.add_argument("--decisions", type=int, default=20, help="decisions of the episode (fewer if it ends)")
    parser.add_argument("--repeats", type=int, default=3, help="runs per figure (median)")
    parser.add_argument("--workers", type=int, default=0, help="envs for the vector env's scaling (0: not measured)")
    parser.add_argument("--rows", type=int, default=5)
    parser.add_argument("--obj", default="i")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if args.decisions < 1 or args.repeats < 1 or args.workers < 0:
        parser.error("--decisions and --repeats must be >= 1, --workers >= 0")
    for physics in args.physics:
        for period in args.period:
            r = goal_figures(physics, None if period == "default" else float(period), args.decisions, args.repeats,
                             args.rows, args.obj, workers=args.workers)
            r["load_avg_1min"] = os.getloadavg()[0]
            if args.json:
                print(json.dumps(r))
            else:
                scaling = f", vector env {r['vector_scaling']:.2f}x on {args.workers}" if "vector_scaling" in r else ""
                print(f"physics {physics:5s} period {period:>7s}: {r['decisions_per_core_s']:.2f} decisions/core-s, "
                      f"{r['decisions_per_s']:.2f} per wall s, {r['sim_s_per_wall_s']:.2f} sim s per wall s, "
                      f"step cost {r['step_cost']:.3f} over bare mj_step{scaling}, "
                      f"first reset {r['first_reset_s']:.2f} s, load {r['load_avg_1min']:.2f}")


if __name__ == "__main__":
    main()
