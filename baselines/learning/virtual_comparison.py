"""One held-out episode run by the hybrid agent in simulation and on the in-process virtual Ori-Pixel
(``oripixel-evaluate-goal --virtual``)."""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from .figures import plot_virtual
from .rollouts import CONTEXT_RANGES, episode_seed, held_out_env_kwargs, make_controller


def virtual_comparison(model_path: str, obj: str, episode: int, env_overrides: dict[str, Any],
                       out: Path) -> dict[str, Any]:
    """Held-out ``episode`` of ``obj`` with the hybrid agent in simulation and on the in-process virtual
    Ori-Pixel (the drawn friction, start and goal fixed for both; the hardware env at its 20 Hz ticks):
    ``virtual.json`` and ``virtual.png``."""
    from oripixel_gym.virtual.replay import sim_and_virtual_episode

    seed = episode_seed(obj, episode)
    kwargs = held_out_env_kwargs(obj, env_overrides)
    probe = gym.make("OriPixelGoal-v0", **kwargs)
    _, info = probe.reset(seed=seed)
    goal_config = probe.unwrapped.goal_config
    probe.close()
    context = info["context"]
    fixed = {**{k: v for k, v in kwargs.items() if k not in CONTEXT_RANGES}, "friction": context["friction"],
             "start_xy": tuple(context["start_xy"]), "start_yaw": context["start_yaw"]}
    goal = {"goal_xy": tuple(info["goal_xy"]), "goal_yaw": info["goal_yaw"]}
    period = fixed["decision_period"]
    start = time.perf_counter()
    policy = make_controller("hybrid", model_path, None, period, goal=goal_config)
    both = sim_and_virtual_episode(policy, seed, fixed, goal, max_steps=int(round(fixed["max_time"] / period)))
    wall = time.perf_counter() - start
    summary = {"object": obj, "episode": episode, "seed": seed, "goal_xy": goal["goal_xy"],
               "goal_yaw": goal["goal_yaw"], "friction": context["friction"], "wall_s": wall}
    for name, ep in both.items():
        final = ep["infos"][-1] if ep["infos"] else ep["reset_info"]
        summary[name] = {"is_success": ep["is_success"], "decisions": len(ep["infos"]),
                         "final_distance_mm": float(ep["distance"][-1] * 1e3),
                         "final_yaw_error_deg": math.degrees(abs(final["yaw_error"])), "time_s": float(ep["time"][-1]),
                         "path_xy": np.asarray(ep["object_xy"]).round(5).tolist(),
                         "path_yaw": np.asarray(ep["object_yaw"]).round(5).tolist()}
    (out / "virtual.json").write_text(json.dumps(summary, indent=2) + "\n")
    plot_virtual(summary, out / "virtual.png")
    return summary
