"""The training envs of ``oripixel-train`` on threads of the learner's process (``--vec native``) or in Ray
actors on a cluster (``--vec ray``).

:class:`NativeVecEnv` is Stable-Baselines3's ``DummyVecEnv`` with every env's step and reset on a
thread of its own (:class:`oripixel_gym.envs.vector.EnvThreads`, the threads of
:class:`~oripixel_gym.envs.vector.NativeVectorEnv`): MuJoCo steps without the GIL, so N envs use N
cores with no worker processes, pipes or pickling.

:class:`RayVecEnv` is SB3's ``SubprocVecEnv`` with each env in a Ray actor (:class:`EnvWorker`, 1 CPU)
instead of a worker process: its pipe to a worker is a queue of calls of the actor, which answers
each command as ``SubprocVecEnv``'s worker does. The actors run on the Ray cluster at ``address``
(:mod:`oripixel_gym.run_folder.cluster`); the learner stays in this process.

Each env gets exactly the calls it gets in a ``DummyVecEnv`` or a ``SubprocVecEnv``
(:func:`auto_reset_step`), so the training data are the same.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Sequence
from copy import deepcopy
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.env_util import is_wrapped
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecEnv
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn
from stable_baselines3.common.vec_env.patch_gym import _patch_env

from oripixel_gym.envs.vector import EnvThreads
from oripixel_gym.run_folder.cluster import RayConnection


def auto_reset_step(env: gym.Env, action: np.ndarray) -> tuple[Any, float, bool, dict, dict | None]:
    """One step of ``env`` as SB3's vector envs take it: (observation, reward, done, info, reset info or None).
    A finished episode's last observation goes into ``info["terminal_observation"]`` and the env is reset
    (the observation is the reset's); ``info["TimeLimit.truncated"]``: truncated, not terminated."""
    obs, reward, terminated, truncated, info = env.step(action)
    info["TimeLimit.truncated"] = truncated and not terminated
    reset_info = None
    if terminated or truncated:
        info["terminal_observation"] = obs
        obs, reset_info = env.reset()
    return obs, reward, terminated or truncated, info, reset_info


class NativeVecEnv(DummyVecEnv):
    """``DummyVecEnv(env_fns)`` with the envs stepped on ``threads`` threads (default: one per env, at most
    one per core). Same auto-reset as SB3's vector envs: a finished episode's last observation in
    ``info["terminal_observation"]``, ``info["TimeLimit.truncated"]``, the reset's info in ``reset_infos``."""

    def __init__(self, env_fns: Sequence[Callable[[], gym.Env]], threads: int | None = None):
        super().__init__(list(env_fns))
        self.env_threads = EnvThreads(self.num_envs, threads)

    def _transition(self, i: int) -> tuple:
        return auto_reset_step(self.envs[i], self.actions[i])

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


class EnvWorker:
    """One env of a :class:`RayVecEnv`, in a Ray actor: :meth:`call` answers each command of
    ``SubprocVecEnv``'s pipe as its worker process does (``close`` answers None)."""

    def __init__(self, env_fn: Callable[[], gym.Env]):
        self.env = _patch_env(env_fn())
        self.reset_info: dict[str, Any] = {}  # the last reset's, sent with every step as SubprocVecEnv's worker does

    def call(self, command: str, data: Any) -> Any:
        env = self.env
        if command == "step":
            obs, reward, done, info, reset_info = auto_reset_step(env, data)
            if reset_info is not None:
                self.reset_info = reset_info
            return obs, reward, done, info, self.reset_info
        if command == "reset":
            obs, self.reset_info = env.reset(seed=data[0], **({"options": data[1]} if data[1] else {}))
            return obs, self.reset_info
        if command == "render":
            return env.render()
        if command == "close":
            return env.close()
        if command == "get_spaces":
            return env.observation_space, env.action_space
        if command == "env_method":
            return env.get_wrapper_attr(data[0])(*data[1], **data[2])
        if command == "get_attr":
            return env.get_wrapper_attr(data)
        if command == "has_attr":
            try:
                env.get_wrapper_attr(data)
            except AttributeError:
                return False
            return True
        if command == "set_attr":
            return setattr(env, data[0], data[1])
        if command == "is_wrapped":
            return is_wrapped(env, data)
        raise NotImplementedError(f"`{command}` is not a command of SubprocVecEnv's workers")


class _ActorPipe:
    """``SubprocVecEnv``'s pipe to one worker, as calls of an :class:`EnvWorker` actor: ``send`` starts a
    call, ``recv`` waits for the oldest one's answer (a failed call raises its error here)."""

    def __init__(self, ray, actor):
        self._ray, self.actor, self._calls = ray, actor, deque()

    def send(self, message: tuple[str, Any]) -> None:
        self._calls.append(self.actor.call.remote(*message))

    def recv(self) -> Any:
        return self._ray.get(self._calls.popleft())

    def close(self) -> None:
        self._calls.clear()


class RayVecEnv(SubprocVecEnv):
    """``SubprocVecEnv(env_fns)`` with each env in a Ray actor of 1 CPU on the cluster at ``address``
    (:class:`~oripixel_gym.run_folder.cluster.RayConnection`: ``"local"`` starts a private instance of
    one CPU per env; None: Ray's own choice); ``ValueError`` if the cluster has fewer CPUs than envs.
    :meth:`close` ends the actors and the connection it opened."""

    def __init__(self, env_fns: Sequence[Callable[[], gym.Env]], address: str | None = None):
        self.connection = RayConnection(address, num_cpus=len(env_fns))
        ray = self.connection.ray
        try:
            if self.connection.cpus() < len(env_fns):
                raise ValueError(f"{len(env_fns)} envs need as many CPUs on the Ray cluster, which has "
                                 f"{self.connection.cpus()}")
            worker = ray.remote(num_cpus=1)(EnvWorker)
            self.actors = [worker.remote(fn) for fn in env_fns]
            self.remotes = [_ActorPipe(ray, actor) for actor in self.actors]
            self.processes: list = []
            self.waiting = self.closed = False
            self.remotes[0].send(("get_spaces", None))
            observation_space, action_space = self.remotes[0].recv()
        except BaseException:
            self.connection.close()
            raise
        VecEnv.__init__(self, len(env_fns), observation_space, action_space)

    def close(self) -> None:
        if self.closed:
            return
        if self.waiting:
            for remote in self.remotes:
                remote.recv()
        try:
            for remote in self.remotes:
                remote.send(("close", None))
            for remote in self.remotes:
                remote.recv()
        finally:
            for actor in self.actors:
                self.connection.ray.kill(actor)
            self.connection.close()
            self.closed = True
