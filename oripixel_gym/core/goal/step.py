"""One decision step of ``OriPixelGoal-v0`` and ``OriPixelRealGoal-v0``, written once (:class:`GoalEpisode`).

A step checks the action; takes the goal errors before it and the plan the action asks for from
the pose the policy saw; turns the proposed CPG parameters' period into whole control ticks; fits
the command into the IK workspace over them and sets it on the schedule
(:class:`~.commands.CommandSchedule`); runs the period; and from the object's motion
(:class:`~.task.PeriodMotion`) finds whether it left the surface or succeeded, the reward terms,
the velocity of the next observation, the episode's end and ``info``. In the goal-conditioned form
(``goal_conditioned``) the reward is :meth:`~.task.GoalTask.compute_reward` of the observation's own
achieved and desired goal, and success does not end the episode. On a path of ``waypoints`` the
progress is towards the waypoint that was the goal when the step began, success is the last
waypoint's, and a waypoint passed in the period makes the next one the goal of the observation.

The envs differ only in their :class:`PeriodRunner`: how a period runs (MuJoCo physics steps,
:class:`~oripixel_gym.sim.closed_loop.ClosedLoopSurface`, or the hardware's control ticks,
:class:`~oripixel_gym.real.goal_env.OriPixelRealGoalEnv`) and how the object is seen (the pose
sensors, or the streamed poses).
"""

from __future__ import annotations

from contextlib import AbstractContextManager
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from ..env_api import check_normalized
from ..trial import Context, context_info, object_left_surface
from .commands import CommandFit, CommandSchedule, CPGCommand
from .task import GoalTask, PeriodMotion


@dataclass(frozen=True)
class PeriodResult:
    """What one decision period did, however it ran: the object's poses, the activation and the health."""

    tick_xy: np.ndarray  # (n_ticks + 1, 2) m, the object's centre at every control tick and at the end
    tick_yaw: np.ndarray  # (n_ticks + 1,) rad
    pos: np.ndarray  # (n, 3) m, every pose sample of the period (physics steps, streamed poses), the last at its end
    quat: np.ndarray  # (n, 4)
    duration: float  # s
    active: np.ndarray  # (n_ticks, M) bool, the modules the CPG drove at each tick
    problem: str | None = None  # why the physics is not healthy (None: healthy, or nothing checks it)
    health: dict[str, float] = field(default_factory=dict)  # the health check's figures (info["health"])
    trajectory: dict[str, np.ndarray] | None = None  # info["trajectory"], when recorded
    info: dict[str, Any] = field(default_factory=dict)  # info keys of the runner's own


@dataclass(frozen=True)
class Decision:
    """What a step decided before its period ran (:meth:`GoalEpisode.decide`)."""

    start_pos: np.ndarray  # (3,) m, the object's centre the policy saw
    start_yaw: float  # rad
    before: tuple[float, float]  # the goal errors then: distance [m], yaw error [rad]
    command: CPGCommand  # as fitted into the workspace and set on the schedule
    fit: CommandFit
    direction: float  # rad, the world direction of travel asked for
    rotation: float  # the rotation command
    n_ticks: int  # control ticks of the period


@dataclass(frozen=True)
class Outcome:
    """What a period did to the object (:meth:`GoalEpisode.conclude`)."""

    success: bool
    left: bool  # the object left the surface
    terms: dict[str, float]  # the reward terms
    info: dict[str, Any]  # the step's info


class PeriodRunner(Protocol):
    """How an env runs a decision period and sees the object (what :meth:`GoalEpisode.step` asks of it)."""

    schedule: CommandSchedule  # the CPG commands, on this runner's clock
    steps_per_tick: int  # steps of the schedule's clock per control tick

    def ticks_for(self, period: float) -> int:
        """Whole control ticks closest to ``period`` [s] (at least one)."""

    def pose(self) -> tuple[np.ndarray, float]:
        """The object's centre (3,) [m] and yaw [rad] as the policy sees it now."""

    def safety(self) -> AbstractContextManager:
        """The context a period is decided and run in (on the hardware: any exception brings the rest
        pose and torque off before it propagates)."""

    def run_period(self, n_ticks: int) -> PeriodResult:
        """Run ``n_ticks`` control ticks of the schedule's commands and advance the schedule by them."""


class GoalEpisode:
    """A goal env's episode on ``runner``: the task, and what one step hands the next (the context,
    the start height, the object's velocity over the last period, whether the episode runs)."""

    def __init__(self, task: GoalTask, runner: PeriodRunner):
        self.task, self.runner = task, runner
        self.context: Context | None = None
        self.start_z = 0.0  # m, the object's height at the episode's start
        self.velocity = np.zeros(3)  # vx, vy [m/s], yaw rate [rad/s] over the last period
        self.held = 0.0  # s the pose has stayed within the success tolerances (with success_hold)
        self.tracking: list[np.ndarray] = []  # m, the tracking errors of the periods so far (with waypoints)
        self.running = False

    def begin(self, context: Context, rng: np.random.Generator, options: dict[str, Any]
              ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start an episode of ``context`` from the object's pose now (the runner's schedule begun):
        the goal drawn around the context's start from ``rng`` or set by the reset ``options``
        (:meth:`~.task.GoalTask.draw_goal`). Returns the observation and the reset's ``info``."""
        self.running = False
        self.task.draw_goal(rng, context.start_xy, context.start_yaw, options)
        pos, yaw = self.runner.pose()
        self.context, self.start_z, self.velocity, self.running = context, float(pos[2]), np.zeros(3), True
        self.held, self.tracking = 0.0, []
        return self.observation(), {**self.task.goal_info(pos, yaw), "context": context_info(context), "time": 0.0}

    def end(self) -> None:
        """Stop the episode (an error, the env closed): the next step needs a reset."""
        self.running = False

    def observation(self) -> np.ndarray | dict[str, np.ndarray]:
        """The observation of the object's pose now (:meth:`~.task.GoalTask.observation`)."""
        pos, yaw = self.runner.pose()
        return self.task.observation(pos, yaw, self.velocity, self.runner.schedule.phase(), self.context.obj,
                                     self.context.friction)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """One decision period of the normalised ``action`` (:data:`~.task.ACTION_NAMES`, and ``amplitude`` with
        ``amplitude_action``): Gymnasium's
        ``(observation, reward, terminated, truncated, info)``."""
        a = check_normalized(action, self.task.action_names)
        with self.runner.safety():
            decision = self.decide(a)
            period = self.runner.run_period(decision.n_ticks)
        outcome = self.conclude(decision, period)
        task, problem = self.task, period.problem
        goal_conditioned = task.config.goal_conditioned
        terminated = bool((outcome.success and not goal_conditioned) or outcome.left or problem is not None)
        truncated = bool(not terminated and self.runner.schedule.time >= task.config.max_time - 1e-9)
        self.running = not (terminated or truncated)
        observation = self.observation()
        if goal_conditioned:
            reward = float(task.compute_reward(observation["achieved_goal"], observation["desired_goal"], outcome.info))
        else:
            reward = float(sum(outcome.terms.values()))
        return observation, reward, terminated, truncated, outcome.info

    def decide(self, a: np.ndarray) -> Decision:
        """The command of the checked normalised action ``a`` from the pose now, fitted into the workspace over
        the period's whole control ticks and set on the schedule (the caller runs the period, in the runner's
        :meth:`~PeriodRunner.safety`)."""
        if not self.running:
            raise RuntimeError("call reset() before step(): every episode starts from a reset, also after the last "
                               "one ended (terminated, truncated or stopped by an error)")
        task: GoalTask = self.task
        runner: PeriodRunner = self.runner
        schedule: CommandSchedule = runner.schedule
        start_pos, start_yaw = runner.pose()
        before = task.errors(start_pos, start_yaw)
        plan, direction, rotation = task.plan(a, schedule.layout, start_pos[:2])
        proposed = task.proposed_params(a)
        n_ticks = runner.ticks_for(task.period(proposed))
        command, fit = schedule.fit_command(task.base_params, proposed, plan, n_ticks * runner.steps_per_tick,
                                            task.amplitude(a))
        schedule.set_command(command)
        return Decision(start_pos, start_yaw, before, command, fit, direction, rotation, n_ticks)

    def conclude(self, decision: Decision, period: PeriodResult, success_reward: bool = True) -> Outcome:
        """What the period of ``decision`` did to the object: success, whether it left the surface, the reward
        terms (with ``success_reward`` the task's reward for a success among them) and the step's ``info``;
        the velocity, hold time and tracking that the next step sees are updated."""
        task: GoalTask = self.task
        schedule: CommandSchedule = self.runner.schedule
        command, fit = decision.command, decision.fit
        pos, yaw = self.runner.pose()
        motion = PeriodMotion(decision.start_pos[:2], decision.start_yaw, period.tick_xy, period.tick_yaw,
                              period.pos, period.quat, period.duration)
        problem = period.problem
        left = problem is None and object_left_surface(task.surface, period.pos)
        hold = task.config.success_hold
        if hold is None:
            success = problem is None and not left and task.final_waypoint and task.success(motion)
        else:
            self.held = task.held(motion, self.held)
            success = problem is None and not left and task.final_waypoint and self.held >= hold - 1e-9
        terms = task.reward_terms(decision.before, task.errors(pos, yaw), motion, self.start_z,
                                  success and success_reward, left or problem is not None, problem is not None)
        if task.path is not None:
            self.tracking.append(task.tracking_errors(motion))
            if problem is None and not left and task.pass_waypoint(motion):
                self.held = 0.0
        self.velocity = motion.velocity()
        info = {**task.goal_info(pos, yaw), "is_success": bool(success), "object_left_surface": bool(left),
                "healthy": problem is None, "unhealthy_reason": problem, "health": period.health,
                "time": schedule.time, "period": period.duration,
                "params": [float(v) for v in command.params], "residual_fraction": fit.residual_fraction,
                "inclination_scale": fit.inclination_scale, "clipped": fit.clipped, "fallback": fit.fallback,
                "direction": decision.direction, "rotation": decision.rotation, "reward_terms": terms,
                "mean_active_modules": float(period.active.sum(axis=1).mean()),
                "context": context_info(self.context), **period.info}
        if task.config.amplitude_action:
            info["amplitude"] = command.amplitude
        if hold is not None:
            info["held"] = self.held
        if task.path is not None:
            reached = task.waypoint + bool(success)
            info.update(waypoint=task.waypoint, final_waypoint=task.final_waypoint, waypoints_reached=reached,
                        completion=reached / len(task.path),
                        tracking_error=float(np.concatenate(self.tracking).mean()))
        if period.trajectory is not None:
            info["trajectory"] = period.trajectory
        return Outcome(bool(success), bool(left), terms, info)
