"""The goal step of two objects on one surface, each with its own goal and its own command.

:class:`PairEpisode` holds one :class:`~.step.GoalEpisode` per object, each on its object's side of a runner
that runs both periods at once (:class:`~oripixel_gym.sim.pair.PairClosedLoop`): a step splits the action
into the objects' halves, lets each episode decide its command (:meth:`~.step.GoalEpisode.decide`), runs the
period once for both and lets each episode conclude (:meth:`~.step.GoalEpisode.conclude`) without its own
success reward. The pair succeeds when both objects succeed in the same period (or, with ``success_hold``,
when both have held their goals); the step's reward is the sum of both objects' terms plus
``success_reward`` once on the pair's success. The episode ends as a one-object episode ends: the pair's
success (but in the goal-conditioned form), either object leaving the surface, unhealthy physics, or the time
limit.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ..env_api import check_normalized
from ..trial import Context
from .step import GoalEpisode, PeriodResult

PREFIXES = ("first_", "second_")  # of the action and observation names of each object


def pair_summary(infos: list[dict[str, Any]]) -> dict[str, Any]:
    """The pair's info entries that name a one-object info's entries (both objects' values, first object first;
    ``distance`` the larger, ``yaw_error`` the larger in size): what a rollout of a goal env reads."""
    contexts = [i["context"] for i in infos]
    return {"distance": max(i["distance"] for i in infos), "yaw_error": max((i["yaw_error"] for i in infos), key=abs),
            **{key: [i[key] for i in infos] for key in ("object_xy", "object_yaw", "goal_xy", "goal_yaw")},
            "context": {"start_xy": [c["start_xy"] for c in contexts], "start_yaw": [c["start_yaw"] for c in contexts],
                        "objects": [c["object"] for c in contexts], "friction": contexts[0]["friction"]}}


class PairEpisode:
    """Two goal episodes (``episodes``: first object, second object; their tasks share one goal config) whose
    periods ``run_period(n_ticks)`` runs at once, returning one period result per object."""

    def __init__(self, episodes: tuple[GoalEpisode, GoalEpisode],
                 run_period: Callable[[int], tuple[PeriodResult, PeriodResult]]):
        self.episodes, self.run_period = episodes, run_period
        self.config = episodes[0].task.config
        self.action_names = tuple(p + n for p in PREFIXES for n in episodes[0].task.action_names)
        self.observation_names = tuple(p + n for p in PREFIXES for n in episodes[0].task.observation_names)

    def begin(self, contexts: tuple[Context, Context], rng: np.random.Generator, options: dict[str, Any]
              ) -> tuple[np.ndarray | dict[str, np.ndarray], dict[str, Any]]:
        """Start both objects' episodes (goals drawn from ``rng``, the first object's first; the reset
        ``options`` ``goal_xy`` / ``goal_yaw`` are pairs, the first object's and the second's)."""
        infos = []
        for i, (episode, context) in enumerate(zip(self.episodes, contexts)):
            own = {name: options[name][i] for name in ("goal_xy", "goal_yaw") if name in options}
            infos.append(episode.begin(context, rng, own)[1])
        return self.observation(), {**pair_summary(infos), "time": 0.0, "objects": infos}

    def end(self) -> None:
        for episode in self.episodes:
            episode.end()

    def observation(self) -> np.ndarray | dict[str, np.ndarray]:
        """Both objects' observations, first object first (in the goal-conditioned form each entry of the
        Dict joined so)."""
        first, second = (episode.observation() for episode in self.episodes)
        if isinstance(first, dict):
            return {key: np.concatenate([first[key], second[key]]) for key in first}
        return np.concatenate([first, second])

    def compute_reward(self, achieved_goal: np.ndarray, desired_goal: np.ndarray, info: Any) -> np.ndarray:
        """The goal-conditioned form's sparse reward, vectorised over the leading axes of the goal pairs (..., 8):
        0 where both objects are within the tolerances of their goals, -1 elsewhere."""
        a, g = np.asarray(achieved_goal), np.asarray(desired_goal)
        task = self.episodes[0].task
        return np.minimum(task.compute_reward(a[..., :4], g[..., :4], info),
                          task.compute_reward(a[..., 4:], g[..., 4:], info))

    def step(self, action: np.ndarray) -> tuple[np.ndarray | dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        """One decision period of the normalised ``action`` (:attr:`action_names`: the first object's entries, then
        the second's): Gymnasium's ``(observation, reward, terminated, truncated, info)``."""
        a = check_normalized(action, self.action_names)
        n = len(self.action_names) // 2
        decisions = [episode.decide(a[i * n:(i + 1) * n]) for i, episode in enumerate(self.episodes)]
        periods = self.run_period(decisions[0].n_ticks)
        outcomes = [episode.conclude(d, p, success_reward=False)
                    for episode, d, p in zip(self.episodes, decisions, periods)]
        problem = periods[0].problem
        success = problem is None and all(o.success for o in outcomes)
        left = any(o.left for o in outcomes)
        terminated = bool((success and not self.config.goal_conditioned) or left or problem is not None)
        time = self.episodes[0].runner.schedule.time
        truncated = bool(not terminated and time >= self.config.max_time - 1e-9)
        for episode in self.episodes:
            episode.running = not (terminated or truncated)
        infos = [o.info for o in outcomes]
        info = {**pair_summary(infos), "is_success": bool(success), "object_left_surface": left,
                "healthy": problem is None, "unhealthy_reason": problem, "time": time, "period": periods[0].duration,
                "objects": infos}
        trajectories = [i.pop("trajectory") for i in infos if "trajectory" in i]
        if trajectories:
            info["trajectory"] = {key: (trajectories[0][key] if key in ("t", "controls") else
                                        np.stack([t[key] for t in trajectories], axis=1 if key != "active" else 0))
                                  for key in trajectories[0]}
        observation = self.observation()
        if self.config.goal_conditioned:
            reward = float(self.compute_reward(observation["achieved_goal"], observation["desired_goal"], info))
        else:
            reward = float(sum(sum(o.terms.values()) for o in outcomes)) + (self.config.success_reward
                                                                          if success else 0.0)
        return observation, reward, terminated, truncated, info
