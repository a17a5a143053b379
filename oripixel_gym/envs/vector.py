"""Vector entry points: ``gym.make_vec`` without a ``vectorization_mode`` (or with
``"vector_entry_point"``) builds these.

:class:`NativeVectorEnv` steps N envs in this process, each env's step on a thread of its own
(:class:`EnvThreads`): MuJoCo releases the GIL while it steps (the tick loop's ``mujoco.rollout``,
the settle's ``mj_step``), so the physics of the N envs runs on C threads in parallel and only
their Python runs one at a time. Every env gets its own calls in the order it would get them alone,
so the results are those of N single envs with the same seeds, bit for bit.

``OriPixel-v0`` ends every episode after one step, so Gymnasium's default autoreset
(``NEXT_STEP``) would spend every other call on a reset step with no reward. These entry points
autoreset with ``SAME_STEP`` (``autoreset_mode`` to change it): a finished episode is reset within
the same call, its last observation and info in ``info["final_obs"]`` / ``info["final_info"]``
(as Stable-Baselines3's vector envs do). ``asynchronous=True`` builds an ``AsyncVectorEnv`` (one
process per env) instead.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from copy import deepcopy
from functools import partial
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import AsyncVectorEnv, AutoresetMode, SyncVectorEnv
from gymnasium.vector.utils import concatenate, iterate


class EnvThreads:
    """One call per env of ``num_envs`` at a time, on ``threads`` threads (default: one per env, at
    most one per CPU core); no two calls of one :meth:`map` touch the same env."""

    def __init__(self, num_envs: int, threads: int | None = None):
        if threads is not None and int(threads) < 1:
            raise ValueError(f"threads must be >= 1 (or None: one per env, at most one per core), got {threads!r}")
        self.threads = int(threads) if threads is not None else min(int(num_envs), os.cpu_count() or 1)
        self._pool = ThreadPoolExecutor(self.threads, thread_name_prefix="oripixel-env") if self.threads > 1 else None

    def map(self, fn: Callable[..., Any], *iterables: Iterable) -> list:
        """``[fn(*args) for args in zip(*iterables)]``, the calls in parallel."""
        if self._pool is None:
            return list(map(fn, *iterables))
        return list(self._pool.map(fn, *iterables))

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None


class NativeVectorEnv(SyncVectorEnv):
    """A :class:`gymnasium.vector.SyncVectorEnv` whose envs are reset and stepped on threads
    (:class:`EnvThreads`, ``threads``); same arguments, same results, same ``autoreset_mode``
    behaviour (Gymnasium's documented ``NEXT_STEP``, ``SAME_STEP`` and ``DISABLED``)."""

    def __init__(self, env_fns: Sequence[Callable[[], gym.Env]], *, threads: int | None = None, copy: bool = True,
                 observation_mode: str = "same", autoreset_mode: AutoresetMode | str = AutoresetMode.SAME_STEP):
        super().__init__(env_fns, copy=copy, observation_mode=observation_mode,
                         autoreset_mode=AutoresetMode(autoreset_mode))
        self.env_threads = EnvThreads(self.num_envs, threads)

    def reset(self, *, seed: int | list[int | None] | None = None, options: dict[str, Any] | None = None):
        """As :meth:`SyncVectorEnv.reset` (``seed``: env i gets ``seed + i``; ``options["reset_mask"]``)."""
        if seed is None:
            seed = [None] * self.num_envs
        elif isinstance(seed, int):
            seed = [seed + i for i in range(self.num_envs)]
        if len(seed) != self.num_envs:
            raise ValueError(f"If seeds are passed as a list the length must match num_envs={self.num_envs} but got "
                             f"length={len(seed)}.")
        mask = np.ones(self.num_envs, bool)
        if options is not None and "reset_mask" in options:
            options = dict(options)
            mask = options.pop("reset_mask")
            if not (isinstance(mask, np.ndarray) and mask.shape == (self.num_envs,) and mask.dtype == np.bool_
                    and mask.any()):
                raise ValueError(f"options['reset_mask'] must be a bool numpy array of shape ({self.num_envs},) "
                                 f"with at least one True value, got {mask!r}")
        else:
            self._terminations = np.zeros(self.num_envs, np.bool_)
            self._truncations = np.zeros(self.num_envs, np.bool_)
            self._autoreset_envs = np.zeros(self.num_envs, np.bool_)
        self._terminations[mask] = self._truncations[mask] = self._autoreset_envs[mask] = False
        chosen = np.flatnonzero(mask)
        results = self.env_threads.map(lambda i: self.envs[i].reset(seed=seed[i], options=options), chosen)
        infos: dict[str, Any] = {}
        for i, (obs, info) in zip(chosen, results):
            self._env_obs[i] = obs
            infos = self._add_info(infos, info, i)
        self._observations = concatenate(self.single_observation_space, self._env_obs, self._observations)
        return deepcopy(self._observations) if self.copy else self._observations, infos

    def _transition(self, i: int, action: Any) -> tuple:
        """Env ``i``'s part of a vector step: (obs, reward, terminated, truncated, info, final) with
        ``final`` the ``final_obs`` / ``final_info`` of an episode reset in the same step (else None)."""
        env, mode = self.envs[i], self.autoreset_mode
        if mode == AutoresetMode.NEXT_STEP and self._autoreset_envs[i]:
            obs, info = env.reset()
            return obs, 0.0, False, False, info, None
        if mode == AutoresetMode.DISABLED and self._autoreset_envs[i]:
            raise RuntimeError(f"env {i} ended its episode: reset it (options={{'reset_mask': ...}}) before a step, "
                               f"autoreset_mode is DISABLED")
        obs, reward, terminated, truncated, info = env.step(action)
        final = None
        if mode == AutoresetMode.SAME_STEP and (terminated or truncated):
            final = {"final_obs": obs, "final_info": info}
            obs, info = env.reset()
        return obs, reward, terminated, truncated, info, final

    def step(self, actions):
        """As :meth:`SyncVectorEnv.step`, the envs' steps on threads."""
        results = self.env_threads.map(self._transition, range(self.num_envs), iterate(self.action_space, actions))
        infos: dict[str, Any] = {}
        for i, (obs, reward, terminated, truncated, info, final) in enumerate(results):
            self._env_obs[i], self._rewards[i] = obs, reward
            self._terminations[i], self._truncations[i] = terminated, truncated
            if final is not None:
                infos = self._add_info(infos, final, i)
            infos = self._add_info(infos, info, i)
        self._observations = concatenate(self.single_observation_space, self._env_obs, self._observations)
        self._autoreset_envs = np.logical_or(self._terminations, self._truncations)
        return (deepcopy(self._observations) if self.copy else self._observations, np.copy(self._rewards),
                np.copy(self._terminations), np.copy(self._truncations), infos)

    def close_extras(self, **kwargs: Any) -> None:
        self.env_threads.close()
        super().close_extras(**kwargs)


def _make_vector(env_id: str, num_envs: int = 1, *, asynchronous: bool = False, threads: int | None = None,
                 autoreset_mode: AutoresetMode | str = AutoresetMode.SAME_STEP,
                 **env_kwargs: Any) -> gym.vector.VectorEnv:
    if int(num_envs) < 1:
        raise ValueError(f"num_envs must be >= 1, got {num_envs!r}")
    fns = [partial(gym.make, env_id, **env_kwargs) for _ in range(int(num_envs))]
    if asynchronous:
        if threads is not None:
            raise ValueError("threads is for the native vector env; asynchronous=True runs one process per env")
        return AsyncVectorEnv(fns, autoreset_mode=AutoresetMode(autoreset_mode))
    return NativeVectorEnv(fns, threads=threads, autoreset_mode=autoreset_mode)


def make_oripixel_vector(num_envs: int = 1, **kwargs: Any) -> gym.vector.VectorEnv:
    """``num_envs`` copies of ``OriPixel-v0`` (same keyword arguments) in a :class:`NativeVectorEnv`,
    autoreset in the same step."""
    return _make_vector("OriPixel-v0", num_envs, **kwargs)


def make_goal_vector(num_envs: int = 1, **kwargs: Any) -> gym.vector.VectorEnv:
    """``num_envs`` copies of ``OriPixelGoal-v0`` in a :class:`NativeVectorEnv`, autoreset in the same step."""
    return _make_vector("OriPixelGoal-v0", num_envs, **kwargs)
