"""Benchmark: what a trial and a goal-env decision cost per physics preset and grid size, over bare
MuJoCo, and how envs scale over the cores.

    python -m oripixel_gym.experiments.bench [--json] [--duration 5] [--presets paper fast] [--grids 3 5]
                                             [--repeats 3] [--workers N] [--goal-decisions 20] [--goal-physics fast]

Every timing is the median of ``--repeats`` runs; a ratio is the median of the ratios of runs made
one right after the other in the same process (so other jobs on the machine slow both alike). Per
preset and grid (``OriPixel-v0``, object i, fast X+ published set, task x+):

* ``core_ms_per_step``: an episode's CPU time (this process) per physics step, settled state cached;
* ``bare_ms_per_step``: ``mujoco.rollout`` replaying the episode's controls from the same settled
  state (its servo targets; under ``reduced`` the plates' mocap poses the servo response makes of them,
  ``rollout_controls``), and ``step_cost``, the env's cost over it;
* ``trial_core_s`` and ``trials_per_core_hour``: one trial of ``--duration`` s;
* ``vector_scaling``: trials per wall second of ``gym.make_vec`` (:class:`~oripixel_gym.envs.vector.NativeVectorEnv`,
  ``--workers`` envs on as many threads) over one env's;
* ``scaling_threads`` / ``scaling_processes``: :class:`BatchEvaluator` throughput over ``--workers``
  against one worker (:func:`batch_scaling`), threads and processes side by side;
* ``peak_rss_mb``: peak resident memory of a fresh process that built the env and ran one trial.

Then ``OriPixelGoal-v0`` (``--goal-physics``, default fast; 5 x 5, object i, 0.25 s decisions, seeded random
actions, :func:`goal_figures`): decisions per core-second and per wall second, its ``step_cost`` over bare
``mujoco.rollout`` of the same targets, and the vector env's scaling. The 1-minute load average
before and after is printed with the table: the figures depend on what else the machine runs.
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

from ..core.config import PHYSICS_PRESETS
from ..core.controller import CPGController
from ..core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from ..sim.evaluation import BatchEvaluator

LABEL = "X+"
PARAMS = PUBLISHED_PARAMS["fast", LABEL]
TASK = PUBLISHED_TASK[LABEL]
FULLPHYSICS = mujoco.mjtState.mjSTATE_FULLPHYSICS


def env_kwargs(physics: str, grid: int, duration: float) -> dict[str, Any]:
    return {"task": TASK, "physics": physics, "rows": grid, "cols": grid, "duration": duration}


def rollout_start(sim) -> tuple[np.ndarray, np.ndarray]:
    """The simulator's state now (``mjSTATE_FULLPHYSICS``) and ``qacc_warmstart``, as ``mujoco.rollout`` starts."""
    state = np.empty(mujoco.mj_stateSize(sim.model, FULLPHYSICS))
    mujoco.mj_getState(sim.model, sim.data, state, FULLPHYSICS)
    return state, sim.data.qacc_warmstart.copy()


def bare_core_s(sim, start: tuple[np.ndarray, np.ndarray], controls: np.ndarray) -> float:
    """CPU seconds of ``mujoco.rollout`` over ``controls`` (the simulator's :meth:`rollout_controls` of the
    servo targets) from ``start`` (:func:`rollout_start`); the simulator's data is left at the end."""
    state, warmstart = start
    t0 = time.process_time()
    mujoco.rollout.rollout(sim.model, sim.data, state[None], controls[None], control_spec=sim.control_spec,
                           initial_warmstart=warmstart[None])
    return time.process_time() - t0


def vector_scaling(env_id: str, kwargs: dict[str, Any], action: np.ndarray, num_envs: int, calls: int,
                   repeats: int) -> float:
    """Env steps per wall second of ``gym.make_vec(env_id, num_envs)`` over one env's (the same vector env
    with 1 env), each step ``action`` from the same reset (seed 0 for every env, so every env does the
    same work); median over ``repeats`` of ``calls`` calls each, one then the other."""
    one, many = (gym.make_vec(env_id, num_envs=n, **kwargs) for n in (1, num_envs))
    for venv in (one, many):
        venv.reset(seed=[0] * venv.num_envs)
        venv.step(np.tile(action, (venv.num_envs, 1)))  # settle, warm up

    def wall(venv) -> float:
        actions = np.tile(action, (venv.num_envs, 1))
        venv.reset(seed=[0] * venv.num_envs)
        t0 = time.perf_counter()
        for _ in range(calls):
            venv.step(actions)
        return time.perf_counter() - t0

    ratios = [num_envs * wall(one) / wall(many) for _ in range(repeats)]
    one.close()
    many.close()
    return statistics.median(ratios)


def batch_scaling(kwargs: dict[str, Any], workers: int, repeats: int) -> dict[str, float]:
    """:class:`BatchEvaluator` throughput (episodes per wall second, batches of 2 identical sets per
    worker) with ``workers`` threads and with ``workers`` processes over one worker's, each the median of
    ``repeats`` ratios of batches run one right after the other (start-up and settle excluded)."""
    def rate(batch: BatchEvaluator, episodes: int) -> float:
        start = time.perf_counter()
        batch.evaluate([PARAMS] * episodes)
        return episodes / (time.perf_counter() - start)

    ratios: dict[str, list[float]] = {"threads": [], "processes": []}
    with BatchEvaluator(workers=1, parallel="threads", **kwargs) as one, \
            BatchEvaluator(workers=workers, parallel="threads", **kwargs) as threads, \
            BatchEvaluator(workers=workers, parallel="processes", **kwargs) as processes:
        for batch in (one, threads, processes):
            batch.evaluate([PARAMS] * workers)  # start and settle every worker
        for _ in range(repeats):
            for parallel, batch in (("threads", threads), ("processes", processes)):
                single = rate(one, 2)
                ratios[parallel].append(rate(batch, 2 * workers) / single)
    return {f"scaling_{parallel}": statistics.median(r) for parallel, r in ratios.items()}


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


def measure(physics: str, grid: int, duration: float, workers: int, repeats: int) -> dict[str, Any]:
    """Every figure of one preset on one grid."""
    kwargs = env_kwargs(physics, grid, duration)
    env = gym.make("OriPixel-v0", **kwargs)
    base = env.unwrapped
    sim = base.simulator
    env.reset(seed=0)
    start = rollout_start(sim)
    record = sim.run_trial(PARAMS, base.settings)  # settle, warm up, and the servo targets of the trial
    controls = record.controls(CPGController(PARAMS, base.settings.task, sim.layout, sim.obj), sim.model.opt.timestep)
    n_steps = len(controls)
    env.reset(seed=0)
    controls = sim.rollout_controls(controls)  # from the settled state
    trial, bare = [], []
    for _ in range(repeats):
        env.reset(seed=0)
        t0 = time.process_time()
        env.step(PARAMS)
        trial.append(time.process_time() - t0)
        bare.append(bare_core_s(sim, start, controls))
    trial_s = statistics.median(trial)
    row: dict[str, Any] = {"physics": physics, "grid": f"{grid}x{grid}", "timestep_s": base.config.timestep,
                           "steps_per_trial": n_steps, "core_ms_per_step": trial_s * 1e3 / n_steps,
                           "bare_ms_per_step": statistics.median(bare) * 1e3 / n_steps,
                           "step_cost": statistics.median(t / b for t, b in zip(trial, bare)),
                           "trial_core_s": trial_s, "trials_per_core_hour": 3600.0 / trial_s}
    env.close()
    row["vector_scaling"] = vector_scaling("OriPixel-v0", kwargs, PARAMS, workers, 2, repeats)
    row.update(batch_scaling(kwargs, workers, repeats))
    row["workers"] = workers
    row["peak_rss_mb"] = peak_rss_mb(kwargs)
    return row


def goal_figures(physics: str = "fast", period: float | None = 0.25, decisions: int = 20, repeats: int = 3,
                 rows: int = 5, obj: str = "i", seed: int = 0, workers: int = 0) -> dict[str, Any]:
    """``OriPixelGoal-v0`` on ``rows`` x ``rows`` modules with ``obj``, one episode of ``decisions``
    seeded random actions (fewer if it ends), ``repeats`` times: medians of decisions per core-second
    and per wall second, simulated s per wall s, the cost per physics step over ``mujoco.rollout`` of
    the same servo targets from the same settled state, the first reset (a settle) apart; with
    ``workers`` > 1 the vector env's scaling over them (:func:`vector_scaling`)."""
    kwargs = {"physics": physics, "decision_period": period, "rows": rows, "cols": rows, "obj": obj, "max_time": 1e3}
    env = gym.make("OriPixelGoal-v0", record_trajectory=True, **kwargs)
    t0 = time.perf_counter()
    env.reset(seed=seed)
    first_reset_s = time.perf_counter() - t0
    sim = env.unwrapped.simulator
    start = rollout_start(sim)
    rng = np.random.default_rng(seed)
    actions, controls, simulated = [], [], 0.0
    for _ in range(decisions):  # the episode's servo targets, recorded
        action = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32)
        *_, terminated, truncated, info = env.step(action)
        actions.append(action)
        controls.append(info["trajectory"]["controls"])
        simulated += info["period"]
        if terminated or truncated:
            break
    env.close()
    controls = np.concatenate(controls)
    env = gym.make("OriPixelGoal-v0", **kwargs)
    sim = env.unwrapped.simulator
    env.reset(seed=seed)
    physics_steps, controls = len(controls), sim.rollout_controls(controls)  # from the settled state
    core, wall, bare = [], [], []
    for _ in range(repeats):
        env.reset(seed=seed)
        w0, c0 = time.perf_counter(), time.process_time()
        for action in actions:
            env.step(action)
        core.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
        bare.append(bare_core_s(sim, start, controls))
    env.close()
    n = len(actions)
    figures = {"physics": physics, "decision_period": period, "grid": f"{rows}x{rows}", "obj": obj, "decisions": n,
               "physics_steps": physics_steps, "decisions_per_core_s": n / statistics.median(core),
               "decisions_per_s": n / statistics.median(wall), "sim_s_per_wall_s": simulated / statistics.median(wall),
               "step_cost": statistics.median(c / b for c, b in zip(core, bare)),
               "bare_ms_per_step": statistics.median(bare) * 1e3 / physics_steps, "first_reset_s": first_reset_s}
    if workers > 1:
        figures["vector_scaling"] = vector_scaling("OriPixelGoal-v0", kwargs, actions[0], workers, n, repeats)
        figures["workers"] = workers
    return figures


def format_table(rows: list[dict[str, Any]], goal: dict[str, Any] | None, load: tuple[float, float]) -> str:
    head = (f"{'physics':8s} {'grid':6s} {'step s':>8s} {'core ms/step':>12s} {'bare ms':>8s} {'cost':>6s} "
            f"{'trial core s':>12s} {'trials/core-h':>13s} {'vec scal':>8s} {'batch thr':>9s} {'batch proc':>10s} "
            f"{'RSS MB':>7s}")
    lines = [head, "-" * len(head)]
    for r in rows:
        lines.append(f"{r['physics']:8s} {r['grid']:6s} {r['timestep_s']:8.1e} {r['core_ms_per_step']:12.3f} "
                     f"{r['bare_ms_per_step']:8.3f} {r['step_cost']:6.3f} {r['trial_core_s']:12.3f} "
                     f"{r['trials_per_core_hour']:13.0f} {r['vector_scaling']:8.2f} {r['scaling_threads']:9.2f} "
                     f"{r['scaling_processes']:10.2f} {r['peak_rss_mb']:7.0f}")
    if goal is not None:
        scaling = f", vector env {goal['vector_scaling']:.2f}x on {goal['workers']}" if "vector_scaling" in goal else ""
        lines.append(f"OriPixelGoal-v0 {goal['physics']} {goal['grid']} object {goal['obj']}, "
                     f"{goal['decision_period']} s decisions: {goal['decisions_per_core_s']:.1f} decisions/core-s "
                     f"({goal['decisions_per_s']:.1f} "
                     f"per wall s), step cost {goal['step_cost']:.3f} (bare {goal['bare_ms_per_step']:.3f} ms/step)"
                     f"{scaling}")
    lines.append(f"medians of the repeats; 1-minute load average {load[0]:.2f} before, {load[1]:.2f} after")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Benchmark OriPixel-v0 per physics preset and grid size, and "
                                                 "OriPixelGoal-v0.")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    parser.add_argument("--duration", type=float, default=5.0, help="trial length [s] (default 5)")
    parser.add_argument("--presets", nargs="+", default=["paper", "fast"], choices=tuple(PHYSICS_PRESETS))
    parser.add_argument("--goal-physics", default="fast", choices=tuple(PHYSICS_PRESETS),
                        help="physics preset of the goal env's figures (default fast)")
    parser.add_argument("--grids", nargs="+", type=int, default=[3, 5], help="grid sizes N (N x N modules)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="envs / workers for the scaling figures (default: all cores)")
    parser.add_argument("--repeats", type=int, default=3, help="runs per figure (median)")
    parser.add_argument("--goal-decisions", type=int, default=20, help="decisions of the goal env (0: none)")
    args = parser.parse_args(argv)
    if args.duration <= 0 or args.workers < 1 or args.repeats < 1 or min(args.grids) < 1 or args.goal_decisions < 0:
        parser.error("--duration must be > 0 s; --workers, --repeats and --grids >= 1; --goal-decisions >= 0")
    load_before = os.getloadavg()[0]
    rows = [measure(physics, grid, args.duration, args.workers, args.repeats)
            for physics in args.presets for grid in args.grids]
    goal = goal_figures(args.goal_physics, decisions=args.goal_decisions, repeats=args.repeats, workers=args.workers) \
        if args.goal_decisions else None
    load = (load_before, os.getloadavg()[0])
    if args.json:
        print(json.dumps({"trials": rows, "goal": goal, "load_avg_1min": load}, indent=2))
    else:
        print(format_table(rows, goal, load))
    return 0


if __name__ == "__main__":
    sys.exit(main())
