"""The held-out episodes of ``oripixel-evaluate-goal`` and the record each one leaves in ``episodes.jsonl``.

The held-out set: Table II objects i, ii and iv (sizes and masses outside what ``oripixel-train``
draws), episode ``e`` of the k-th Table II object (i: 0, ii: 1, iv: 3) reset with seed
:func:`episode_seed` ``= HELD_OUT_SEED + 1000 * k + e``, which draws friction, start offset and yaw,
and goal as :data:`HELD_OUT_ENV` says; so every controller meets the same episodes.
:func:`evaluate_object` runs some episodes of one controller on one object in one process;
:func:`run_jobs` spreads such jobs over a pool of worker processes.
"""

from __future__ import annotations

import functools
import json
import math
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any, Iterator

import gymnasium as gym
import numpy as np

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.core.geometry import quat_to_rpy
from oripixel_gym.core.goal_task import run_goal_episode
from oripixel_gym.core.objects import OBJECTS

from .controllers import GoalController, OpenLoopController, ScriptedController, calibrate_open_loop
from .env_settings import TRAINING_ENV
from .hybrid import HybridConfig, HybridPolicy, load_agent

CONTROLLERS = ("hybrid", "open-loop", "scripted")
HELD_OUT_OBJECTS = ("i", "ii", "iv")
HELD_OUT_SEED = 10_000  # training resets are seeded from small numbers; none reaches this range
# The held-out episodes: the training distribution's friction, start and goal ranges, on Table II objects as they are.
HELD_OUT_ENV: dict[str, Any] = {name: value for name, value in TRAINING_ENV.items()
                                if name not in ("obj", "object_scale_range", "object_mass_range")}
CONTEXT_RANGES = ("friction_range", "start_offset_range", "start_yaw_range")  # drawn per held-out episode
EPISODES_PER_JOB = 5  # episodes one worker runs before their results are written

Job = tuple[str, str, list[int]]  # controller, object, episodes


def episode_seed(obj: str, episode: int) -> int:
    """The reset seed of held-out ``episode`` of Table II object ``obj`` (the same whatever else is evaluated)."""
    return HELD_OUT_SEED + 1000 * list(OBJECTS).index(obj) + episode


def held_out_env_kwargs(obj: str, env_overrides: dict[str, Any], **extra: Any) -> dict[str, Any]:
    """The ``OriPixelGoal-v0`` arguments of object ``obj``'s held-out episodes (``extra`` laid over them)."""
    return {**HELD_OUT_ENV, **env_overrides, "obj": obj, **extra}


def smoothness(trajectory: list[dict[str, np.ndarray]]) -> dict[str, float]:
    """The paper's smoothness terms over a whole episode: std of the object's height [mm] and the
    mean of the std of roll and of pitch [rad]; and Eq. 4's tilt term max|roll| + max|pitch| [rad]."""
    pos = np.concatenate([t["pos"] for t in trajectory])
    rpy = quat_to_rpy(np.concatenate([t["quat"] for t in trajectory]))
    return {"z_std_mm": float(pos[:, 2].std() * 1e3), "tilt_std_rad": float((rpy[:, 0].std() + rpy[:, 1].std()) / 2.0),
            "max_tilt_rad": float(np.abs(rpy[:, 0]).max() + np.abs(rpy[:, 1]).max())}


class TrajectoryLog(gym.Wrapper):
    """Keeps ``info["trajectory"]`` of every step (the env runs with ``record_trajectory=True``) out of the
    returned info, so an episode's infos stay small."""

    def reset(self, **kwargs):
        self.trajectory: list[dict[str, np.ndarray]] = []
        return self.env.reset(**kwargs)

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self.trajectory.append(info.pop("trajectory"))
        return obs, reward, terminated, truncated, info


def episode_record(controller: str, obj: str, episode: int, seed: int, result: dict[str, Any],
                   trajectory: list[dict[str, np.ndarray]], goal: dict[str, float]) -> dict[str, Any]:
    """One line of ``episodes.jsonl`` from an episode of :func:`~oripixel_gym.core.goal_task.run_goal_episode`."""
    info = {**result["reset_info"], **(result["infos"][-1] if result["infos"] else {})}
    reached = info["distance"] <= goal["success_distance"] and abs(info["yaw_error"]) <= goal["success_yaw"]
    success = bool(info.get("is_success", False) or (result["stopped"] and reached))
    record = {"controller": controller, "object": obj, "episode": episode, "seed": seed, "success": success,
              "final_distance_mm": info["distance"] * 1e3, "final_yaw_error_deg": math.degrees(abs(info["yaw_error"])),
              "time_to_goal_s": info["time"] if success else None, "time_s": info["time"],
              "decisions": len(result["infos"]), "stopped": result["stopped"], "return": float(result["reward"].sum()),
              "object_left_surface": bool(info.get("object_left_surface", False)),
              "healthy": bool(info.get("healthy", True)), "context": info.get("context"),
              "goal_xy": info["goal_xy"], "goal_yaw": info["goal_yaw"],
              "path_xy": np.asarray(result["object_xy"]).round(5).tolist(),
              "path_yaw": np.asarray(result["object_yaw"]).round(5).tolist()}
    if trajectory:
        record.update(smoothness(trajectory))
    return record


def train_json_beside(model_path: str) -> Path:
    """The ``train.json`` of a model: in its folder or the one above (checkpoints/)."""
    for folder in (Path(model_path).parent, Path(model_path).parent.parent):
        if (folder / "train.json").exists():
            return folder / "train.json"
    raise FileNotFoundError(f"no train.json beside {model_path} or one folder up")


def make_controller(controller: str, model_path: str | None, calibration: dict[str, float] | None,
                    decision_period: float, max_time: float = math.inf) -> GoalController | HybridPolicy:
    """One of :data:`CONTROLLERS`: the open-loop one runs on ``calibration``, the hybrid one is the model at
    ``model_path`` with the settings of its ``train.json``."""
    if controller == "scripted":
        return ScriptedController()
    if controller == "open-loop":
        return OpenLoopController(calibration["speed"], calibration["yaw_rate"], decision_period,
                                  max(1, int(min(max_time / decision_period, 10_000))))
    settings = json.loads(train_json_beside(model_path).read_text())
    return HybridPolicy(load_agent(model_path, settings["algo"]), HybridConfig(**settings["hybrid"]))


def open_loop_calibrations(objects: list[str], env_overrides: dict[str, Any]) -> dict[str, dict[str, float]]:
    """The open-loop controller's speed [m/s] and yaw rate [rad/s] per object, at nominal friction (printed)."""
    calibrations = {}
    for obj in objects:
        nominal = held_out_env_kwargs(obj, env_overrides, **dict.fromkeys(CONTEXT_RANGES))
        calibrations[obj] = calibrate_open_loop(functools.partial(gym.make, "OriPixelGoal-v0", **nominal))
        print(f"open loop, object {obj}: {calibrations[obj]['speed'] * 1e3:.1f} mm/s heading straight, "
              f"{calibrations[obj]['yaw_rate']:.3f} rad/s turning (nominal friction)", flush=True)
    return calibrations


def evaluate_object(controller: str, obj: str, episodes: list[int], env_overrides: dict[str, Any],
                    model_path: str | None, calibration: dict[str, float] | None) -> list[dict[str, Any]]:
    """The given episodes of one controller on one object (one process)."""
    env = TrajectoryLog(gym.make("OriPixelGoal-v0", **held_out_env_kwargs(obj, env_overrides, record_trajectory=True)))
    goal = env.unwrapped.goal_config
    period = goal.decision_period if goal.decision_period is not None else 1.0 / float(goal.params[2])
    policy = make_controller(controller, model_path, calibration, period, goal.max_time)
    act = policy.act if hasattr(policy, "act") else policy
    records = []
    for episode in episodes:
        seed = episode_seed(obj, episode)
        if hasattr(policy, "reset"):
            policy.reset()
        result = run_goal_episode(env, act, seed=seed)
        records.append(episode_record(controller, obj, episode, seed, result, env.trajectory,
                                      {"success_distance": goal.success_distance, "success_yaw": goal.success_yaw}))
    env.close()
    return records


def episode_jobs(controllers: list[str], objects: list[str], episodes: range,
                 done: set[tuple[str, str, int]]) -> list[Job]:
    """The episodes not in ``done`` (controller, object, episode), in jobs of at most :data:`EPISODES_PER_JOB`."""
    jobs = []
    for controller in controllers:
        for obj in objects:
            todo = [e for e in episodes if (controller, obj, e) not in done]
            for i in range(0, len(todo), EPISODES_PER_JOB):
                jobs.append((controller, obj, todo[i:i + EPISODES_PER_JOB]))
    return jobs


def run_jobs(jobs: list[Job], env_overrides: dict[str, Any], model_path: str | None,
             calibrations: dict[str, dict[str, float]], workers: int) -> Iterator[dict[str, Any]]:
    """The records of ``jobs`` run on ``workers`` processes, in the order of the jobs (with a progress bar)."""
    from tqdm import tqdm

    pool = ProcessPoolExecutor(max_workers=workers)
    try:
        futures = [pool.submit(evaluate_object, c, obj, eps, env_overrides, model_path if c == "hybrid" else None,
                               calibrations.get(obj)) for c, obj, eps in jobs]
        with tqdm(total=sum(len(eps) for _, _, eps in jobs), desc="held-out episodes", unit="ep") as bar:
            for future in futures:
                for record in future.result():
                    yield record
                    bar.update(1)
    finally:
        pool.shutdown(cancel_futures=True)  # on an error or interrupt, the jobs not yet started are dropped


def load_records(path: Path) -> list[dict[str, Any]]:
    if not path.exists():
        return []
    records = []
    for line in path.read_text().splitlines():
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            break  # a line cut by a kill: it is run again
    return records
