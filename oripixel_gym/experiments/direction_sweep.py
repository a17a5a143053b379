"""Direction sweep of ``OriPixelGoal-v0``: does the object go where the direction action points?

    python -m oripixel_gym.experiments.direction_sweep [--physics fast] [--obj i] [--rows 5] [--seconds 3] [--step 30]

For every commanded world direction (0, 30, ... deg) one decision period of ``--seconds`` with a
zero residual and no rotation, from the surface centre; prints a Markdown table of the object's
displacement, its direction and the error against the command, and exits 1 if any error
exceeds ``--tolerance`` (10 deg).
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import gymnasium as gym
import numpy as np

import oripixel_gym  # noqa: F401  (registers the envs)

from ..envs.oripixel_goal_v0 import ACTION_NAMES


def sweep(physics: str = "fast", obj: str = "i", rows: int = 5, seconds: float = 3.0, step_deg: int = 30,
          base_params: str = "fast/Y+") -> list[dict]:
    env = gym.make("OriPixelGoal-v0", physics=physics, obj=obj, rows=rows, cols=rows, decision_period=seconds,
                   max_time=seconds + 1.0, base_params=base_params)
    rows_out = []
    for deg in range(0, 360, step_deg):
        _, info0 = env.reset(seed=0, options={"goal_xy": tuple(env.unwrapped.config.extent / 2), "goal_yaw": 0.0})
        action = np.zeros(len(ACTION_NAMES), np.float32)
        action[8] = math.remainder(math.radians(deg), 2 * math.pi) / math.pi
        _, _, _, _, info = env.step(action)
        moved = np.subtract(info["object_xy"], info0["object_xy"])
        heading = math.degrees(math.atan2(moved[1], moved[0]))
        rows_out.append({"command_deg": deg, "moved_mm": float(np.hypot(*moved) * 1e3), "heading_deg": heading,
                         "error_deg": math.degrees(math.remainder(math.radians(heading - deg), 2 * math.pi)),
                         "yaw_change_deg": math.degrees(info["object_yaw"] - info0["object_yaw"]),
                         "healthy": info["healthy"]})
    env.close()
    return rows_out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--physics", default="fast", choices=("paper", "fast"))
    parser.add_argument("--obj", default="i")
    parser.add_argument("--rows", type=int, default=5, help="rows = cols of the surface")
    parser.add_argument("--seconds", type=float, default=3.0)
    parser.add_argument("--step", type=int, default=30, help="direction step [deg]")
    parser.add_argument("--base-params", default="fast/Y+")
    parser.add_argument("--tolerance", type=float, default=10.0, help="largest allowed error [deg]")
    args = parser.parse_args(argv)
    start = time.perf_counter()
    table = sweep(args.physics, args.obj, args.rows, args.seconds, args.step, args.base_params)
    print(f"Direction sweep: {args.rows} x {args.rows} surface, object {args.obj}, physics {args.physics}, "
          f"base {args.base_params}, {args.seconds:g} s per direction from the centre, zero residual")
    print("| command [deg] | moved [mm] | heading [deg] | error [deg] | yaw change [deg] |")
    print("|---:|---:|---:|---:|---:|")
    for r in table:
        print(f"| {r['command_deg']} | {r['moved_mm']:.1f} | {r['heading_deg']:.1f} | {r['error_deg']:+.2f} | "
              f"{r['yaw_change_deg']:+.2f} |")
    worst = max(abs(r["error_deg"]) for r in table)
    print(f"largest error {worst:.2f} deg; all healthy: {all(r['healthy'] for r in table)}; "
          f"{time.perf_counter() - start:.1f} s")
    return 0 if worst <= args.tolerance and all(r["healthy"] for r in table) else 1


if __name__ == "__main__":
    sys.exit(main())
