"""Vector entry points: ``gym.make_vec`` without a ``vectorization_mode`` builds these.

``OriPixel-v0`` ends every episode after one step, so Gymnasium's default autoreset
(``NEXT_STEP``) would spend every other call on a reset step with no reward. These build a
``SyncVectorEnv`` (or, with ``asynchronous=True``, an ``AsyncVectorEnv``: one process per env)
with ``autoreset_mode=SAME_STEP``: a finished episode is reset within the same call, its last
observation and info in ``info["final_obs"]`` / ``info["final_info"]`` (as Stable-Baselines3's
vector envs do).
"""

from __future__ import annotations

from functools import partial
from typing import Any

import gymnasium as gym
from gymnasium.vector import AsyncVectorEnv, AutoresetMode, SyncVectorEnv


def _make_vector(env_id: str, num_envs: int = 1, *, asynchronous: bool = False,
                 autoreset_mode: AutoresetMode | str = AutoresetMode.SAME_STEP, **env_kwargs: Any) -> gym.vector.VectorEnv:
    if int(num_envs) < 1:
        raise ValueError(f"num_envs must be >= 1, got {num_envs!r}")
    fns = [partial(gym.make, env_id, **env_kwargs) for _ in range(int(num_envs))]
    cls = AsyncVectorEnv if asynchronous else SyncVectorEnv
    return cls(fns, autoreset_mode=AutoresetMode(autoreset_mode))


def make_oripixel_vector(num_envs: int = 1, **kwargs: Any) -> gym.vector.VectorEnv:
    """``num_envs`` copies of ``OriPixel-v0`` (same keyword arguments), autoreset in the same step."""
    return _make_vector("OriPixel-v0", num_envs, **kwargs)


def make_goal_vector(num_envs: int = 1, **kwargs: Any) -> gym.vector.VectorEnv:
    """``num_envs`` copies of ``OriPixelGoal-v0``, autoreset in the same step."""
    return _make_vector("OriPixelGoal-v0", num_envs, **kwargs)
