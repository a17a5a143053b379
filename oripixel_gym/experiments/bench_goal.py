"""Steps per second of ``OriPixelGoal-v0``.

    python -m oripixel_gym.experiments.bench_goal [--physics paper fast] [--period default 0.25] [--steps 20]

Full 5 x 5 surface with object i (or ``--rows`` / ``--obj``), one env in this process, random
actions (seeded; residual, direction and rotation uniform in [-1, 1]); the reset (settle, once per
start pose) is timed apart. Prints the 1-minute load average with each line, since the figures
depend on what else the machine runs.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import gymnasium as gym
import numpy as np

import oripixel_gym  # noqa: F401  (registers the envs)


def bench(physics: str, period: float | None, steps: int, rows: int = 5, obj: str = "i", seed: int = 0) -> dict:
    env = gym.make("OriPixelGoal-v0", physics=physics, decision_period=period, rows=rows, cols=rows, obj=obj,
                   max_time=1e3)
    t0 = time.perf_counter()
    env.reset(seed=seed)
    reset_s = time.perf_counter() - t0
    rng = np.random.default_rng(seed)
    sim_time, done_steps, t0 = 0.0, 0, time.perf_counter()
    while done_steps < steps:
        _, _, terminated, truncated, info = env.step(rng.uniform(-1, 1, env.action_space.shape).astype(np.float32))
        sim_time += info["period"]
        done_steps += 1
        if terminated or truncated:
            env.reset()
    wall = time.perf_counter() - t0
    env.close()
    return {"physics": physics, "decision_period": period, "steps": done_steps, "wall_s": wall,
            "steps_per_s": done_steps / wall, "sim_s_per_wall_s": sim_time / wall,
            "mean_period_s": sim_time / done_steps, "first_reset_s": reset_s, "load_avg_1min": os.getloadavg()[0]}


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--physics", nargs="+", default=["paper", "fast"])
    parser.add_argument("--period", nargs="+", default=["default", "0.25"],
                        help="decision periods [s]; 'default': one CPG cycle")
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--rows", type=int, default=5)
    parser.add_argument("--obj", default="i")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    for physics in args.physics:
        for period in args.period:
            r = bench(physics, None if period == "default" else float(period), args.steps, args.rows, args.obj)
            if args.json:
                print(json.dumps(r))
            else:
                print(f"physics {physics:5s} period {period:>7s} (mean {r['mean_period_s']:.2f} s): "
                      f"{r['steps_per_s']:.2f} steps/s, {r['sim_s_per_wall_s']:.2f} sim s per wall s, "
                      f"first reset {r['first_reset_s']:.2f} s, load {r['load_avg_1min']:.2f}")


if __name__ == "__main__":
    main()
