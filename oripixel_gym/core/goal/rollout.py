"""One episode of a policy on a goal env (``OriPixelGoal-v0`` or ``OriPixelRealGoal-v0``), as arrays."""

from __future__ import annotations

from typing import Any, Callable

import gymnasium as gym
import numpy as np

Policy = Callable[[np.ndarray], "np.ndarray | None"]  # None: stop the episode here (a controller that is done)


def _angles(value: Any) -> float | np.ndarray:
    """One yaw [rad] as a float, or the two objects' of ``OriPixelTwoObjects-v0`` as an array."""
    return float(value) if np.ndim(value) == 0 else np.asarray(value, float)


def run_goal_episode(env: gym.Env, policy: Policy, seed: int | None = None, options: dict[str, Any] | None = None,
                     max_steps: int | None = None) -> dict[str, Any]:
    """One episode of ``policy(obs) -> action`` on a goal env (``OriPixelGoal-v0`` or ``OriPixelRealGoal-v0``; on
    ``OriPixelTwoObjects-v0`` every pose entry holds both objects', first object first).

    Returns arrays over the decisions: ``obs`` (n + 1, 16; a dict of such arrays for a Dict observation),
    ``action`` (n, 10), ``reward`` (n,),
    ``object_xy`` (n + 1, 2) [m], ``object_yaw`` (n + 1,) [rad], ``distance`` (n + 1,) [m] and
    ``time`` (n + 1,) [s of CPG], the reset's first; ``goal_xy``, ``goal_yaw``, ``start_xy``,
    ``start_yaw``, ``terminated``, ``truncated``, ``is_success``, ``stopped``; ``infos`` (every
    step's ``info``) and ``reset_info``. Stops at termination, truncation, after ``max_steps``
    decisions, or when the policy returns None (``stopped``).
    """
    obs, reset_info = env.reset(seed=seed, options=options)
    observations, actions, rewards, infos = [obs], [], [], []
    terminated = truncated = stopped = False
    while not (terminated or truncated) and (max_steps is None or len(actions) < max_steps):
        action = policy(obs)
        if action is None:
            stopped = True
            break
        action = np.asarray(action, np.float32)
        obs, reward, terminated, truncated, info = env.step(action)
        observations.append(obs)
        actions.append(action)
        rewards.append(reward)
        infos.append(info)
    poses = [reset_info, *infos]
    context = reset_info["context"]
    if isinstance(obs, dict):
        observations = {key: np.array([o[key] for o in observations]) for key in obs}
    else:
        observations = np.array(observations)
    return {
        "obs": observations, "action": np.array(actions).reshape(-1, env.action_space.shape[0]),
        "reward": np.array(rewards, float), "object_xy": np.array([i["object_xy"] for i in poses]),
        "object_yaw": np.array([i["object_yaw"] for i in poses]), "distance": np.array([i["distance"] for i in poses]),
        "time": np.array([i["time"] for i in poses]), "goal_xy": np.array(reset_info["goal_xy"]),
        "goal_yaw": _angles(reset_info["goal_yaw"]), "start_xy": np.array(context["start_xy"]),
        "start_yaw": _angles(context["start_yaw"]), "terminated": bool(terminated), "truncated": bool(truncated),
        "stopped": stopped, "is_success": bool(infos and infos[-1]["is_success"]), "infos": infos,
        "reset_info": reset_info,
    }
