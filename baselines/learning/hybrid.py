"""The hybrid agent: a Stable-Baselines3 policy over the CPG of ``OriPixelGoal-v0`` (needs the ``rl`` extra).

The env already is the CPG half of the hybrid (PMTG style: the paper's CPG keeps running and every
decision period the action sets residuals on a base parameter set, from HEBO's ``best.json`` or a
published set, plus the direction of travel and a rotation command). This module adds the
learning half:

* :class:`ResidualPrior` (residual RL): the policy's action corrects a hand-written controller
  (:class:`baselines.learning.controllers.ScriptedController`, made for the env's goal settings by
  :func:`scripted_prior`, under the rotation rule the shipped agents were trained on,
  :data:`PRIOR_SETTINGS`): ``direction = prior +
  direction_gain * a`` (wrapped onto [-1, 1]), ``rotation = clip(prior + rotation_gain * a)``, with
  ``amplitude_action`` also ``amplitude = clip(prior + amplitude_gain * a)``; the CPG residuals are the
  policy's own. With ``prior="none"`` the policy drives the env's action directly.
* :class:`ScaledObservation`: the observation divided by fixed scales (no running statistics, so a
  policy runs unchanged on the hardware twin, ``OriPixelRealGoal-v0``).
* :func:`make_hybrid_env` builds one wrapped env; :func:`make_agent` the SAC or PPO learner (its
  hyperparameters are data: :mod:`baselines.learning.hyperparams`).

The action and observation sizes are the wrapped env's: 10 action entries, or 11 with
``amplitude_action`` (a rung such as ``OriPixelPrecision-v0``); 16 observation entries, or 16 plus one
per module with ``faults_observed`` (``OriPixelFaultyModules-v0``: 41 on 5 x 5), whose dead-module mask
is already in [0, 1] and is not scaled. The goal-conditioned Dict form (``...Dict-v0``) is not taken.

The same wrappers are applied at evaluation (``oripixel-evaluate-goal``) and on the hardware, so
a saved SB3 model plus its ``train.json`` (the prior, gains and env arguments) is the whole agent.
"""

from __future__ import annotations

import copy
from dataclasses import asdict, dataclass
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.core.config import GoalConfig
from oripixel_gym.core.goal.task import OBSERVATION_NAMES

from .controllers import ACTION_SIZE, DIRECTION, ROTATION, ScriptedController

ALGORITHMS = ("sac", "ppo")
PRIORS = ("scripted", "none")
# Divisor of each observation entry of the goal envs (units as the observation's: m, m/s, rad/s, kg).
OBSERVATION_SCALES = {"goal_dx": 0.1, "goal_dy": 0.1, "yaw_error_sin": 1.0, "yaw_error_cos": 1.0, "velocity_x": 0.03,
                      "velocity_y": 0.03, "yaw_rate": 0.2, "object_x": 0.1, "object_y": 0.1, "phase_sin": 1.0,
                      "phase_cos": 1.0, "size_x": 0.3, "size_y": 0.3, "size_z": 0.01, "mass": 0.3, "friction": 0.5}
OBSERVATION_SCALE = np.array([OBSERVATION_SCALES[name] for name in OBSERVATION_NAMES], np.float32)


def observation_scale(size: int) -> np.ndarray:
    """The divisors of an observation of ``size`` entries: :data:`OBSERVATION_SCALE` for the first 16
    (:data:`~oripixel_gym.core.goal.task.OBSERVATION_NAMES`), 1 for the rest (the dead-module mask of
    ``faults_observed``, in [0, 1]); ``ValueError`` for fewer than 16."""
    if size < len(OBSERVATION_SCALE):
        raise ValueError(f"a goal env observation has at least {len(OBSERVATION_SCALE)} entries "
                         f"({', '.join(OBSERVATION_NAMES)}), got {size}")
    return np.concatenate([OBSERVATION_SCALE, np.ones(size - len(OBSERVATION_SCALE), np.float32)])


@dataclass(frozen=True)
class HybridConfig:
    """How the learned policy is combined with the CPG (stored in ``train.json``)."""

    prior: str = "scripted"  # "scripted" (residual RL on ScriptedController) or "none" (the policy acts alone)
    direction_gain: float = 0.25  # policy's +-1 turns the prior's heading by +-0.25 pi rad
    rotation_gain: float = 0.5  # policy's +-1 shifts the prior's rotation command by +-0.5
    amplitude_gain: float = 0.5  # policy's +-1 shifts the prior's amplitude entry by +-0.5 (amplitude_action only)

    def __post_init__(self):
        if self.prior not in PRIORS:
            raise ValueError(f"prior must be one of {PRIORS}, got {self.prior!r}")
        for name in ("direction_gain", "rotation_gain", "amplitude_gain"):
            value = getattr(self, name)
            if not (np.isfinite(value) and 0.0 <= value <= 2.0):
                raise ValueError(f"{name} = {value!r} is outside its valid range [0, 2]")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def combine_actions(prior_action: np.ndarray, policy_action: np.ndarray, config: HybridConfig) -> np.ndarray:
    """The env's action: the policy's CPG residuals, the prior's heading turned by ``direction_gain``
    times the policy's (wrapped onto [-1, 1]), its rotation shifted by ``rotation_gain`` times the policy's
    and, with the amplitude entry (11 entries), its amplitude shifted by ``amplitude_gain`` times the
    policy's (clipped onto [-1, 1]); ``ValueError`` if the two actions differ in size."""
    a = np.clip(np.asarray(policy_action, np.float32), -1.0, 1.0)
    out = np.asarray(prior_action, np.float32).copy()
    if a.shape != out.shape or len(out) not in (ACTION_SIZE, ACTION_SIZE + 1):
        raise ValueError(f"the policy's action has shape {a.shape} and the prior's {out.shape}: both must be "
                         f"({ACTION_SIZE},), or ({ACTION_SIZE + 1},) with the amplitude entry")
    out[:DIRECTION] = a[:DIRECTION]
    out[DIRECTION] = (out[DIRECTION] + config.direction_gain * a[DIRECTION] + 1.0) % 2.0 - 1.0
    out[ROTATION] = np.clip(out[ROTATION] + config.rotation_gain * a[ROTATION], -1.0, 1.0)
    if len(out) > ACTION_SIZE:
        out[ACTION_SIZE] = np.clip(out[ACTION_SIZE] + config.amplitude_gain * a[ACTION_SIZE], -1.0, 1.0)
    return out


def scale_observation(obs: np.ndarray) -> np.ndarray:
    """A goal-env observation divided by :func:`observation_scale` of its size (float32)."""
    obs = np.asarray(obs, np.float32)
    return (obs / observation_scale(obs.shape[-1])).astype(np.float32)


PRIOR_SETTINGS = {"rotation_within_share": False}  # the scripted controller's rule the shipped agents trained on


def scripted_prior(goal: GoalConfig | None) -> ScriptedController:
    """The hybrid agent's prior for goal settings ``goal`` (None: an env without them):
    :meth:`ScriptedController.for_goal` under :data:`PRIOR_SETTINGS`."""
    if goal is None:
        return ScriptedController(**PRIOR_SETTINGS)
    return ScriptedController.for_goal(goal, **PRIOR_SETTINGS)


def prior_for(env: gym.Env) -> ScriptedController:
    """The prior of ``env``: :func:`scripted_prior` of its goal settings (``goal_config``)."""
    return scripted_prior(getattr(env.unwrapped, "goal_config", None))


class ScaledObservation(gym.ObservationWrapper):
    """The observation divided by :func:`observation_scale` (every entry of order 1); ``ValueError`` for an
    observation that is not a flat ``Box`` (the goal-conditioned Dict form)."""

    def __init__(self, env: gym.Env):
        super().__init__(env)
        space = env.observation_space
        if not isinstance(space, spaces.Box) or len(space.shape) != 1:
            raise ValueError(f"the hybrid agent takes a goal env's flat Box observation, not {space} (use a rung's "
                             f"own env id, not its goal-conditioned ...Dict-v0 form: goal_conditioned=False)")
        scale = observation_scale(space.shape[0])
        self.observation_space = spaces.Box((space.low / scale).astype(np.float32),
                                            (space.high / scale).astype(np.float32), dtype=np.float32)

    def observation(self, observation: np.ndarray) -> np.ndarray:
        return scale_observation(observation)


class ResidualPrior(gym.Wrapper):
    """The policy's action as a correction of the prior's action on the raw observation; the prior is
    :func:`prior_for` the env unless given."""

    def __init__(self, env: gym.Env, config: HybridConfig, prior: ScriptedController | None = None):
        super().__init__(env)
        self.config = config
        self.prior = prior or prior_for(env)
        self._obs: np.ndarray | None = None

    def reset(self, **kwargs):
        self._obs, info = self.env.reset(**kwargs)
        self.prior.reset()
        return self._obs, info

    def combine(self, action: np.ndarray) -> np.ndarray:
        """The env's action for the policy's ``action`` given the last observation."""
        if self._obs is None:
            raise RuntimeError("call reset() before step()")
        return combine_actions(self.prior.act(self._obs), action, self.config)

    def step(self, action):
        env_action = self.combine(action)
        self._obs, reward, terminated, truncated, info = self.env.step(env_action)
        info["env_action"] = [float(v) for v in env_action]
        return self._obs, reward, terminated, truncated, info


class HybridPolicy:
    """A trained agent as ``policy(obs) -> action`` on the raw observation and action of
    ``OriPixelGoal-v0`` / ``OriPixelRealGoal-v0`` (what :func:`wrap_hybrid` does around the env,
    done around the model instead); deterministic. ``goal``: the env's goal settings, which make the
    prior (:func:`scripted_prior`; None: an env without the amplitude entry)."""

    def __init__(self, model, config: HybridConfig, goal: GoalConfig | None = None):
        self.model, self.config = model, config
        self.prior = scripted_prior(goal)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        action, _ = self.model.predict(scale_observation(obs), deterministic=True)
        if self.config.prior == "none":
            return np.asarray(action, np.float32)
        return combine_actions(self.prior.act(obs), action, self.config)


def wrap_hybrid(env: gym.Env, config: HybridConfig) -> gym.Env:
    """``env`` (an ``OriPixelGoal-v0`` or its hardware twin) as the learner sees it."""
    if config.prior == "scripted":
        env = ResidualPrior(env, config)
    return ScaledObservation(env)


def make_hybrid_env(env_kwargs: dict[str, Any], config: dict[str, Any] | HybridConfig, env_id: str = "OriPixelGoal-v0") -> gym.Env:
    """One hybrid env (module-level, so ``SubprocVecEnv`` workers can build it)."""
    config = config if isinstance(config, HybridConfig) else HybridConfig(**config)
    return wrap_hybrid(gym.make(env_id, **env_kwargs), config)


def learner_class(algo: str):
    """SB3's class of ``algo`` (``"sac"``: ``SAC``, ``"ppo"``: ``PPO``)."""
    from stable_baselines3 import PPO, SAC

    if algo not in ALGORITHMS:
        raise ValueError(f"algo must be one of {ALGORITHMS}, got {algo!r}")
    return SAC if algo == "sac" else PPO


def make_agent(algo: str, venv, seed: int, hyperparams: dict[str, Any], tensorboard_log: str | None = None):
    """A fresh SAC or PPO learner on ``venv`` (CPU, MLP policy) with SB3 arguments ``hyperparams``
    (:mod:`baselines.learning.hyperparams`: the shipped ``sac.yaml`` / ``ppo.yaml`` by default)."""
    return learner_class(algo)("MlpPolicy", venv, seed=seed, device="cpu", verbose=0, tensorboard_log=tensorboard_log,
                               **copy.deepcopy(hyperparams))  # SB3 adds its own entries to policy_kwargs


def load_agent(path: str, algo: str, venv=None):
    """A saved SAC / PPO model (``.zip``) on ``venv`` (None: for prediction only)."""
    return learner_class(algo).load(path, env=venv, device="cpu")
