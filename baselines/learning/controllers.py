"""Hand-written controllers for ``OriPixelGoal-v0`` (and its hardware twin): the baselines of the hybrid agent.

Both act on the env's observation alone (:data:`OBS`), so they run unchanged on the simulated and
the real goal env, and :class:`ScriptedController` is also the prior the hybrid agent corrects
(:class:`baselines.learning.hybrid.ResidualPrior`).

* :class:`ScriptedController` — closed loop: every decision period it heads for the goal
  (``direction`` = bearing of the goal) and turns in proportion to the yaw error, turning only
  once the position error no longer dominates. The CPG residual is zero. On an env with the
  amplitude entry (``amplitude_action``, :meth:`ScriptedController.for_goal`) it also slows down near
  the goal and stands still once well inside the success tolerances, so the pose holds (``success_hold``).
* :class:`OpenLoopController` — the CPG run without feedback, as a user of the published sets
  would: from the first observation it picks the yaw error and the direction once, turns on the
  spot for ``|yaw error| / yaw_rate`` seconds (skipped if that is more than half the episode: an
  object that hardly turns), heads along the direction for ``distance / speed`` seconds and then
  stops (returns ``None``; with the amplitude entry it stands still instead, for the env to judge the
  hold); ``speed`` and ``yaw_rate`` are calibrated in simulation with :func:`calibrate_open_loop`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Protocol

import gymnasium as gym
import numpy as np

from oripixel_gym.core.config import GoalConfig
from oripixel_gym.core.goal.task import ACTION_NAMES, OBSERVATION_NAMES

OBS = {name: i for i, name in enumerate(OBSERVATION_NAMES)}
ACTION_SIZE = len(ACTION_NAMES)  # 8 CPG residuals, direction, rotation
DIRECTION, ROTATION = ACTION_NAMES.index("direction"), ACTION_NAMES.index("rotation")


class GoalController(Protocol):
    """``reset()`` at the start of an episode, then ``act(obs)`` every decision period; ``None`` means stop."""

    def reset(self) -> None: ...

    def act(self, obs: np.ndarray) -> np.ndarray | None: ...


def goal_errors(obs: np.ndarray) -> tuple[float, float, float]:
    """Distance to the goal [m], bearing of the goal [rad, world frame] and yaw error [rad] from an observation."""
    dx, dy = float(obs[OBS["goal_dx"]]), float(obs[OBS["goal_dy"]])
    yaw_error = math.atan2(float(obs[OBS["yaw_error_sin"]]), float(obs[OBS["yaw_error_cos"]]))
    return math.hypot(dx, dy), math.atan2(dy, dx), yaw_error


def twist_action(bearing: float, rotation: float, amplitude: float | None = None) -> np.ndarray:
    """The action that heads along ``bearing`` [rad] with rotation command ``rotation`` in [-1, 1], no residual;
    with ``amplitude`` in [0, 1] also the amplitude entry of ``amplitude_action`` (``2 amplitude - 1``)."""
    action = np.zeros(ACTION_SIZE + (amplitude is not None), np.float32)
    action[DIRECTION] = bearing / math.pi
    action[ROTATION] = float(np.clip(rotation, -1.0, 1.0))
    if amplitude is not None:
        action[ACTION_SIZE] = 2.0 * float(np.clip(amplitude, 0.0, 1.0)) - 1.0
    return action


@dataclass
class ScriptedController:
    """Re-picks direction and rotation from the pose error every decision period.

    ``rotation = clip(yaw_error / yaw_full_turn, -1, 1) * w`` with ``w = 1`` once the object is within
    ``turn_distance`` [m] of the goal, falling linearly to ``min_turn_share`` at ``3 turn_distance``:
    far from the goal most of the push goes into translation.

    ``rotation_within_share=False`` is the rule of the hybrid agent's prior instead (the shipped agents were
    trained on it, :func:`baselines.learning.hybrid.prior_for`): ``clip(w * yaw_error / yaw_full_turn, -1, 1)``,
    so a yaw error over ``yaw_full_turn / w`` (0.33 rad far from the goal) commands a turn on the spot with no
    translation, which a plate over three or four modules (Table II's ii) may not follow: it can stay where it
    is, turning back and forth, for the whole episode.

    With ``stop_distance`` [m] and ``stop_yaw`` [rad] set (an env with the amplitude entry), the action
    has it too: the CPG's amplitude is ``max(distance / slow_distance, |yaw error| / slow_yaw)``, clipped
    into [``min_amplitude``, 1] (the object slows down in proportion to the error: at full amplitude it
    moves about 24 mm/s and turns 8 deg/s, linearly less below), and 0 (stand still) once within both
    ``stop_distance`` and ``stop_yaw``.
    """

    yaw_full_turn: float = 0.10  # rad of yaw error that commands a full turn
    turn_distance: float = 0.015  # m
    min_turn_share: float = 0.3
    stop_distance: float | None = None  # m; None: no amplitude entry
    stop_yaw: float | None = None  # rad
    slow_distance: float = 0.012  # m of distance error below which the amplitude falls
    slow_yaw: float = 0.05  # rad of yaw error below which the amplitude falls
    min_amplitude: float = 0.05
    rotation_within_share: bool = True  # False: the hybrid agent's prior's rule (the class docstring)

    STOP_INSIDE = 0.5  # stand still within this fraction of the success tolerances (for_goal)

    def __post_init__(self):
        if (self.stop_distance is None) != (self.stop_yaw is None):
            raise ValueError(f"stop_distance and stop_yaw are set together (an env with the amplitude entry) or "
                             f"not at all, got {self.stop_distance!r} and {self.stop_yaw!r}")

    @classmethod
    def for_goal(cls, goal: GoalConfig, **settings: Any) -> "ScriptedController":
        """The controller for a goal env of these settings (and ``settings`` of its own): with
        ``amplitude_action``, one that stands still within :data:`STOP_INSIDE` of ``success_distance`` and
        ``success_yaw``."""
        if not goal.amplitude_action:
            return cls(**settings)
        return cls(stop_distance=cls.STOP_INSIDE * goal.success_distance, stop_yaw=cls.STOP_INSIDE * goal.success_yaw,
                   **settings)

    def reset(self) -> None:
        pass

    def act(self, obs: np.ndarray) -> np.ndarray:
        distance, bearing, yaw_error = goal_errors(obs)
        share = float(np.clip(1.0 - (distance - self.turn_distance) / (2.0 * self.turn_distance), self.min_turn_share, 1.0))
        turn = yaw_error / self.yaw_full_turn
        rotation = share * (float(np.clip(turn, -1.0, 1.0)) if self.rotation_within_share else turn)
        if self.stop_distance is None:
            return twist_action(bearing, rotation)
        if distance <= self.stop_distance and abs(yaw_error) <= self.stop_yaw:
            return twist_action(bearing, rotation, 0.0)
        amplitude = max(distance / self.slow_distance, abs(yaw_error) / self.slow_yaw)
        return twist_action(bearing, rotation, max(self.min_amplitude, min(1.0, amplitude)))


@dataclass
class OpenLoopController:
    """Turn, then translate, each for the time the calibrated rates say; then stop."""

    speed: float  # m/s of the base set heading straight (calibrated)
    yaw_rate: float  # rad/s of the base set turning on the spot (calibrated)
    decision_period: float  # s
    max_decisions: int = 10_000  # longest plan (the episode's); a turn longer than half of it is skipped
    amplitude: bool = False  # the env has the amplitude entry: full amplitude, then stand still instead of stopping

    def __post_init__(self):
        for name in ("speed", "yaw_rate", "decision_period"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"{name} must be a positive number, got {value!r}")
        self._plan: list[np.ndarray] | None = None

    def reset(self) -> None:
        self._plan = None

    def plan(self, obs: np.ndarray) -> list[np.ndarray]:
        """The whole episode's actions, fixed from the first observation."""
        distance, bearing, yaw_error = goal_errors(obs)
        n_turn = int(round(abs(yaw_error) / self.yaw_rate / self.decision_period))
        if n_turn > self.max_decisions // 2:
            n_turn = 0  # a turn this slow does not fit the episode: head for the goal at once
        n_move = min(self.max_decisions - n_turn, int(round(distance / self.speed / self.decision_period)))
        full = 1.0 if self.amplitude else None
        return ([twist_action(bearing, math.copysign(1.0, yaw_error), full)] * n_turn
                + [twist_action(bearing, 0.0, full)] * n_move)

    def act(self, obs: np.ndarray) -> np.ndarray | None:
        if self._plan is None:
            self._plan = self.plan(obs)
        if self._plan:
            return self._plan.pop(0)
        return twist_action(0.0, 0.0, 0.0) if self.amplitude else None


def calibrate_open_loop(make_env: Callable[[], gym.Env], seconds: float = 4.0, seed: int = 0) -> dict[str, float]:
    """Speed [m/s] heading +X and yaw rate [rad/s] turning counter-clockwise on the spot of the env's base set,
    measured over ``seconds`` of CPG after the first decision period (the start-up transient)."""
    env = make_env()
    try:
        rates = {}
        full = 1.0 if env.action_space.shape[0] > ACTION_SIZE else None  # the amplitude entry at full amplitude
        for name, action in (("speed", twist_action(0.0, 0.0, full)), ("yaw_rate", twist_action(0.0, 1.0, full))):
            env.reset(seed=seed, options={"goal_xy": (0.0, 0.0)})
            _, _, _, _, info = env.step(action)
            t0, xy0, yaw0 = info["time"], np.array(info["object_xy"]), info["object_yaw"]
            yaws = [yaw0]
            while info["time"] - t0 < seconds - 1e-9:
                _, _, terminated, truncated, info = env.step(action)
                yaws.append(info["object_yaw"])
                if terminated or truncated:
                    break
            elapsed = info["time"] - t0
            if name == "speed":
                rates[name] = float(np.hypot(*(np.array(info["object_xy"]) - xy0)) / elapsed)
            else:
                rates[name] = float(abs(np.unwrap(yaws)[-1] - yaws[0]) / elapsed)
        return rates
    finally:
        env.close()


@dataclass
class PairController:
    """Two controllers of one object each on ``OriPixelTwoObjects-v0``: ``first`` acts on the first object's
    half of the observation, ``second`` on the second's; the action is their two actions, first first."""

    first: GoalController
    second: GoalController

    def reset(self) -> None:
        self.first.reset()
        self.second.reset()

    def act(self, obs: np.ndarray) -> np.ndarray | None:
        half = len(obs) // 2
        first, second = self.first.act(obs[:half]), self.second.act(obs[half:])
        if first is None or second is None:
            return None
        return np.concatenate([first, second])
