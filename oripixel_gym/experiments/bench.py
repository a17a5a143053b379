"""Benchmark: what a trial costs per physics preset and grid size, and how batches scale.

    python -m oripixel_gym.experiments.bench [--json] [--duration 5] [--presets paper fast] [--grids 3 5 10]

Per preset and grid (object i, fast X+ published set, task x+):

* ``ms_per_step``: one env episode's wall time per physics step (settled state cached);
* ``trial_s`` and ``trials_per_hour_per_core``: one trial of ``--duration`` s on one core;
* ``scaling_threads`` / ``scaling_processes``: :class:`BatchEvaluator` throughput over
  ``--workers`` (all cores) against one worker, median of ``--repeats`` runs, threads and
  processes side by side in the same run;
* ``peak_rss_mb``: peak resident memory of a fresh process that built the env and ran one trial.

On the paper preset's 5 x 5 grid it also reports ``bare_mj_step_ms``, MuJoCo alone
(``mujoco.rollout`` replaying the exact control sequence of an env episode from the same
settled state), and ``overhead_ratio``, the env's cost over it.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from typing import Any

import gymnasium as gym
import mujoco
import mujoco.rollout
import numpy as np

from ..core.controller import CPGController
from ..core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from ..sim.evaluation import BatchEvaluator

LABEL = "X+"
PARAMS = PUBLISHED_PARAMS["fast", LABEL]
TASK = PUBLISHED_TASK[LABEL]


def env_kwargs(physics: str, grid: int, duration: float) -> dict[str, Any]:
    return {"task": TASK, "physics": physics, "rows": grid, "cols": grid, "duration": duration}


def episode_controls(env) -> np.ndarray:
    """Run one episode of ``PARAMS`` and return the servo targets applied at every physics step."""
    base = env.unwrapped
    sim = base.simulator
    record = sim.run_trial(PARAMS, base.settings)
    return record.controls(CPGController(PARAMS, base.settings.task, sim.layout, sim.obj), sim.model.opt.timestep)


def bare_step_ms(env, controls: np.ndarray) -> float:
    """ms per step of ``mujoco.rollout`` over ``controls`` from the env's settled state."""
    base = env.unwrapped
    sim = base.simulator
    sim.reset_to_settled(base.settings.start_xy, base.settings.start_yaw, base.settings.settle)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.empty(mujoco.mj_stateSize(sim.model, spec))
    mujoco.mj_getState(sim.model, sim.data, state, spec)
    start = time.perf_counter()
    mujoco.rollout.rollout(sim.model, sim.data, state[None], controls[None], control_spec=mujoco.mjtState.mjSTATE_CTRL,
                           initial_warmstart=sim.data.qacc_warmstart[None].copy(), skip_checks=False)
    return (time.perf_counter() - start) * 1e3 / len(controls)


def throughput(kwargs: dict[str, Any], workers: int, parallel: str, episodes: int, repeats: int) -> float:
    """Median episodes per second of batches of ``episodes`` identical sets (start-up and settle excluded)."""
    rates = []
    with BatchEvaluator(workers=workers, parallel=parallel, **kwargs) as batch:
        batch.evaluate([PARAMS] * workers)  # start and settle every worker
        for _ in range(repeats):
            start = time.perf_counter()
            batch.evaluate([PARAMS] * episodes)
            rates.append(episodes / (time.perf_counter() - start))
    return statistics.median(rates)


def peak_rss_mb(kwargs: dict[str, Any]) -> float:
    """Peak RSS [MB] of a fresh process that built the env of ``kwargs`` and ran one trial."""
    code = (
        "import gymnasium as gym, oripixel_gym\n"
        f"env = gym.make('OriPixel-v0', **{kwargs!r})\n"
        "env.reset(seed=0); env.step(oripixel_gym.PUBLISHED_PARAMS['fast', " + repr(LABEL) + "])\n"
        "print([l for l in open('/proc/self/status') if l.startswith('VmHWM')][0].split()[1])\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return int(out.stdout.strip()) / 1024.0


def measure(physics: str, grid: int, duration: float, workers: int, repeats: int, bare: bool) -> dict[str, Any]:
    """Every figure of one preset on one grid."""
    kwargs = env_kwargs(physics, grid, duration)
    env = gym.make("OriPixel-v0", **kwargs)
    env.reset(seed=0)
    env.step(PARAMS)  # settle and warm up
    n_steps = int(round(duration / env.unwrapped.simulator.model.opt.timestep))
    start = time.perf_counter()
    env.step(PARAMS)
    trial_s = time.perf_counter() - start
    row: dict[str, Any] = {"physics": physics, "grid": f"{grid}x{grid}", "timestep_s": env.unwrapped.config.timestep,
                           "steps_per_trial": n_steps, "ms_per_step": trial_s * 1e3 / n_steps, "trial_s": trial_s,
                           "trials_per_hour_per_core": 3600.0 / trial_s}
    if bare:
        row["bare_mj_step_ms"] = bare_step_ms(env, episode_controls(env))
        row["overhead_ratio"] = row["ms_per_step"] / row["bare_mj_step_ms"]
    one = throughput(kwargs, 1, "threads", 2, repeats)
    for parallel in ("threads", "processes"):
        row[f"scaling_{parallel}"] = throughput(kwargs, workers, parallel, 2 * workers, repeats) / one
    row["workers"] = workers
    row["peak_rss_mb"] = peak_rss_mb(kwargs)
    env.close()
    return row


def format_table(rows: list[dict[str, Any]]) -> str:
    head = (f"{'physics':8s} {'grid':6s} {'step s':>8s} {'ms/step':>8s} {'trial s':>8s} {'trials/h/core':>14s} "
            f"{'scal thr':>9s} {'scal proc':>9s} {'RSS MB':>7s}")
    lines = [head, "-" * len(head)]
    for r in rows:
        lines.append(f"{r['physics']:8s} {r['grid']:6s} {r['timestep_s']:8.1e} {r['ms_per_step']:8.3f} {r['trial_s']:8.2f} "
                     f"{r['trials_per_hour_per_core']:14.0f} {r['scaling_threads']:9.2f} {r['scaling_processes']:9.2f} "
                     f"{r['peak_rss_mb']:7.0f}")
        if "bare_mj_step_ms" in r:
            lines.append(f"{'':15s} bare mj_step {r['bare_mj_step_ms']:.3f} ms/step, overhead ratio {r['overhead_ratio']:.3f}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Benchmark OriPixel-v0 per physics preset and grid size.")
    parser.add_argument("--json", action="store_true", help="print one JSON list instead of a table")
    parser.add_argument("--duration", type=float, default=5.0, help="trial length [s] (default 5)")
    parser.add_argument("--presets", nargs="+", default=["paper", "fast"], choices=["paper", "fast"])
    parser.add_argument("--grids", nargs="+", type=int, default=[3, 5, 10], help="grid sizes N (N x N modules)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="workers for the scaling figures")
    parser.add_argument("--repeats", type=int, default=3, help="runs per throughput figure (median)")
    args = parser.parse_args(argv)
    if args.duration <= 0 or args.workers < 1 or args.repeats < 1 or min(args.grids) < 1:
        parser.error("--duration must be > 0 s; --workers, --repeats and --grids >= 1")
    rows = [measure(physics, grid, args.duration, args.workers, args.repeats, bare=(physics == "paper" and grid == 5))
            for physics in args.presets for grid in args.grids]
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        print(format_table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
