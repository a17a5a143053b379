"""Benchmark: what an ``OriPixel-v0`` episode costs against the physics engine's floor.

    python -m oripixel_gym.bench [--json] [--duration 5] [--episodes 4]

Figures (all on the default 5 x 5 model with object i):

* ``bare_mj_step_ms``: MuJoCo alone, ``mujoco.rollout`` replaying the exact control sequence
  of an env episode from the same settled state (same physics work, no Python in the loop);
* ``env_ms_per_step``: a full env episode (settled state cached) per physics step;
* ``overhead_ratio``: their ratio;
* ``episodes_per_s_1`` / ``episodes_per_s_all``: :class:`BatchEvaluator` throughput with 1 worker
  and with ``workers`` (all cores), and ``scaling``, their ratio;
* ``settle_s``, ``first_episode_s``, ``later_episode_s``: the settle is paid once;
* ``peak_rss_mb``: peak resident memory of a process holding N envs that each ran one episode.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time

import gymnasium as gym
import mujoco
import mujoco.rollout
import numpy as np

from .controller import CPGController
from .evaluation import BatchEvaluator
from .published import PUBLISHED_PARAMS, PUBLISHED_TASK

LABEL = "X+"
PARAMS = PUBLISHED_PARAMS["fast", LABEL]
TASK = PUBLISHED_TASK[LABEL]


def episode_controls(env) -> np.ndarray:
    """Run one episode of ``PARAMS`` and return the servo targets applied at every physics step."""
    base = env.unwrapped
    sim, s = base.simulator, base.settings
    record = sim.run_trial(PARAMS, s)
    return record.controls(CPGController(PARAMS, s.task, sim.layout, sim.obj), sim.model.opt.timestep)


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


def throughput(workers: int, episodes: int, duration: float) -> float:
    """Episodes per second of a batch of ``episodes`` identical parameter sets (settle excluded)."""
    with BatchEvaluator(workers=workers, task=TASK, duration=duration) as batch:
        batch.evaluate([PARAMS] * workers)  # settle and warm every worker
        start = time.perf_counter()
        batch.evaluate([PARAMS] * episodes)
        return episodes / (time.perf_counter() - start)


def peak_rss_mb(n_envs: int, duration: float) -> float:
    """Peak RSS [MB] of a fresh process holding ``n_envs`` envs that each ran one episode."""
    code = (
        "import gymnasium as gym, oripixel_gym\n"
        f"envs = [gym.make('OriPixel-v0', task={TASK!r}, duration={duration}) for _ in range({n_envs})]\n"
        "for e in envs:\n"
        "    e.reset(seed=0); e.step(oripixel_gym.PUBLISHED_PARAMS['fast', " + repr(LABEL) + "])\n"
        "print([l for l in open('/proc/self/status') if l.startswith('VmHWM')][0].split()[1])\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return int(out.stdout.strip()) / 1024.0


def run(duration: float, episodes: int, workers: int, memory_envs: tuple[int, ...]) -> dict:
    env = gym.make("OriPixel-v0", task=TASK, duration=duration)
    start = time.perf_counter()
    env.reset(seed=0)
    settle_s = time.perf_counter() - start
    n_steps = int(round(duration / env.unwrapped.simulator.model.opt.timestep))
    start = time.perf_counter()
    env.step(PARAMS)
    later_s = time.perf_counter() - start
    controls = episode_controls(env)
    bare_ms = bare_step_ms(env, controls)
    start = time.perf_counter()
    env.step(PARAMS)
    env_ms = (time.perf_counter() - start) * 1e3 / n_steps
    eps_1 = throughput(1, max(1, episodes // workers), duration)
    eps_all = throughput(workers, episodes, duration)
    return {
        "bare_mj_step_ms": bare_ms,
        "env_ms_per_step": env_ms,
        "overhead_ratio": env_ms / bare_ms,
        "episodes_per_s_1": eps_1,
        "episodes_per_s_all": eps_all,
        "workers": workers,
        "scaling": eps_all / eps_1,
        "settle_s": settle_s,
        "first_episode_s": settle_s + later_s,
        "later_episode_s": later_s,
        "physics_steps_per_episode": n_steps,
        "peak_rss_mb": {str(n): peak_rss_mb(n, duration) for n in memory_envs},
        "duration_s": duration,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Benchmark OriPixel-v0 against bare MuJoCo stepping.")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    parser.add_argument("--duration", type=float, default=5.0, help="trial length [s]")
    parser.add_argument("--episodes", type=int, default=4, help="episodes per throughput measurement")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="threads for the all-cores figure")
    parser.add_argument("--memory-envs", type=int, nargs="*", default=[1, 2, 4], help="env counts for peak RSS")
    args = parser.parse_args(argv)
    if args.duration <= 0 or args.episodes < 1 or args.workers < 1:
        parser.error("--duration must be > 0 s, --episodes and --workers >= 1")
    result = run(args.duration, args.episodes, args.workers, tuple(args.memory_envs))
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        for key, value in result.items():
            print(f"{key:28s} {value:.4g}" if isinstance(value, float) else f"{key:28s} {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
