"""The training envs in the learner's process, stepped on threads: ``oripixel-train --vec native``.

:class:`NativeVecEnv` is Stable-Baselines3's ``DummyVecEnv`` with every env's step and reset on a
thread of its own (:class:`oripixel_gym.envs.vector.EnvThreads`, the threads of
:class:`~oripixel_gym.envs.vector.NativeVectorEnv`): MuJoCo steps without the GIL, so N envs use N
cores with no worker processes, pipes or pickling. Each env gets exactly the calls it gets in a
``DummyVecEnv`` (or a ``SubprocVecEnv``), so the training data are the same.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from copy import deepcopy

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env import DummyVecEnv
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn

from oripixel_gym.envs.vector import EnvThreads


class NativeVecEnv(DummyVecEnv):
    """``DummyVecEnv(env_fns)`` with the envs stepped on ``threads`` threads (default: one per env, at most
    one per core). Same auto-reset as SB3's vector envs: a finished episode's last observation in
    ``info["terminal_observation"]``, ``info["TimeLimit.truncated"]``, the reset's info in ``reset_infos``."""

    def __init__(self, env_fns: Sequence[Callable[[], gym.Env]], threads: int | None = None):
        super().__init__(list(env_fns))
        self.env_threads = EnvThreads(self.num_envs, threads)

    def _transition(self, i: int) -> tuple:
        env = self.envs[i]
        obs, reward, terminated, truncated, info = env.step(self.actions[i])
        info["TimeLimit.truncated"] = truncated and not terminated
        reset_info = None
        if terminated or truncated:
            info["terminal_observation"] = obs
            obs, reset_info = env.reset()
        return obs, reward, terminated or truncated, info, reset_info

    def step_wait(self) -> VecEnvStepReturn:
        for i, (obs, reward, done, info, reset_info) in enumerate(
                self.env_threads.map(self._transition, range(self.num_envs))):
            self.buf_rews[i], self.buf_dones[i], self.buf_infos[i] = reward, done, info
            if done:
                self.reset_infos[i] = reset_info
            self._save_obs(i, obs)
        return self._obs_from_buf(), np.copy(self.buf_rews), np.copy(self.buf_dones), deepcopy(self.buf_infos)

    def reset(self) -> VecEnvObs:
        def reset_env(i: int):
            options = {"options": self._options[i]} if self._options[i] else {}
            return self.envs[i].reset(seed=self._seeds[i], **options)

        for i, (obs, info) in enumerate(self.env_threads.map(reset_env, range(self.num_envs))):
            self.reset_infos[i] = info
            self._save_obs(i, obs)
        self._reset_seeds()
        self._reset_options()
        return self._obs_from_buf()

    def close(self) -> None:
        self.env_threads.close()
        super().close()
