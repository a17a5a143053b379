"""``OriPixelRealGoal-v0``: ``OriPixelGoal-v0`` on the prototype (or the virtual Ori-Pixel).

The goal task, the spaces, the reward terms, the success test and the CPG command logic are
:mod:`oripixel_gym.core.goal`'s, the same code the simulated env runs; what differs is where the
physics happens (servo commands through :class:`~.control_loop.ControlLoop` at 20 Hz) and how the
object is seen (the pose stream).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

from ..core import constants as C
from ..core.config import TRIAL_PARTS, EnvConfig
from ..core.controller import SurfaceLayout
from ..core.env_api import check_normalized, checked_reset_options
from ..core.geometry import yaw_of
from ..core.goal.commands import CommandSchedule
from ..core.goal.task import ACTION_NAMES, GOAL_OPTIONS, GoalOfTask, GoalTask, PeriodMotion, goal_arguments
from ..core.trial import Context, context_info, object_left_surface
from .calibration import Calibration
from .control_loop import TickLog, period_command
from .env import HARDWARE_INFO_KEY, HardwareEnv
from .errors import PoseStreamError
from .pose import DEFAULT_STALE_AFTER, PoseSample, PoseSource

ENV_ID = "OriPixelRealGoal-v0"
# OriPixel-v0 trial settings that have no meaning here: the trial ones OriPixelGoal-v0 refuses, and
# the start (measured at reset).
NOT_REAL_GOAL_ARGUMENTS = ("task", "mode", "weights", "duration", "normalize_actions", "start_xy", "start_yaw")


class OriPixelRealGoalEnv(GoalOfTask, HardwareEnv):
    """Move the object to a goal pose on the Ori-Pixel prototype by modulating the CPG, one period at a time.

    ## Description
    ``OriPixelGoal-v0`` (see :class:`~oripixel_gym.envs.oripixel_goal_v0.OriPixelGoalEnv`) on the
    hardware: a policy trained in simulation runs here unchanged. Every step runs one decision
    period of servo commands through the 20 Hz control loop of ``OriPixelReal-v0``: the command
    logic (residual -> CPG parameters, plan from direction and rotation, fitting into the IK
    workspace, the phase-continuous segments and the transition blend) is
    :class:`~oripixel_gym.core.goal.commands.CommandSchedule`'s on a clock of control ticks, and every
    tick's activation comes from the latest streamed pose. The observation, reward and success
    come from the streamed poses through :class:`~oripixel_gym.core.goal.task.GoalTask`, as in
    simulation from the physics.

    ## Action space
    As ``OriPixelGoal-v0``: ``Box(-1, 1, (10,), float32)``, 8 CPG residuals, the direction of
    travel and the rotation command. The workspace fit checks the targets at the control ticks
    (the only targets sent).

    ## Observation space
    As ``OriPixelGoal-v0``: ``Box(16,)`` float32; the object's pose is the last pose streamed in
    the period (at reset: the measured start), the velocity is measured between the poses at the
    period's start and end, the context is the configured object and ``friction``. The next
    period's plan and progress start from the pose of this observation.

    ## Rewards
    As ``OriPixelGoal-v0`` (the same terms in ``info["reward_terms"]``), over the streamed poses
    of the period; the failure penalty is paid when the object leaves the surface.

    ## Starting state
    ``reset`` enables torque, holds the rest pose (every leg at 45 deg) for ``settle`` seconds and
    waits for the object; the start is the pose measured then. The goal is drawn from the reset
    seed around it as in ``OriPixelGoal-v0`` (the same three draws); reset options ``goal_xy`` /
    ``goal_yaw`` set it.

    ## Episode end
    Terminated: success (the streamed pose within ``success_distance`` and ``success_yaw`` of the
    goal at every control tick of a whole period and at its end) or the object leaving the
    surface. Truncated: ``max_time`` seconds of CPG. A stale pose stream, a bus or a servo error
    raises (after the rest pose and torque off); ``reset`` starts again.

    ## Arguments
    The hardware's, as ``OriPixelReal-v0``: ``port``, ``pose_source``, ``calibration``,
    ``stale_after`` [s], ``pose_timeout`` [s], ``rest_time`` [s], ``bus_retries``,
    ``control_rate`` [Hz, default 20]. The goal env's own (``GoalConfig``) with
    ``OriPixelGoal-v0``'s meaning and defaults: ``decision_period``, ``max_time``, ``base_params``,
    ``residual_scale``, ``fixed_task``, ``transition``, ``goal_distance_range``,
    ``goal_yaw_range``, ``success_distance``, ``success_yaw`` and the reward weights. From
    ``OriPixel-v0``: ``settle``, ``obj``, ``record_trajectory`` (``info["trajectory"]``: the
    streamed poses of the period and the commanded leg angles of every tick), ``rows``, ``cols``,
    ``pitch``, ``friction`` (the observation's context); simulator physics arguments are accepted
    and have no effect. ``start_xy`` and ``start_yaw`` are not arguments (the start is measured).

    ## Info
    ``OriPixelGoal-v0``'s keys; ``healthy`` is True and ``health`` empty (no simulator to check);
    ``time`` is CPG time (whole ticks), ``period`` [s] the ticks of the period over the control
    rate. ``info["hardware"]`` (the one extra key) holds the tick timing summary, the tick log
    (commanded and read-back positions, poses used, activation), bus retries and their causes and
    pose-stream statistics.

    ## Version History
    * v0: initial version.
    """

    metadata = {"render_modes": [], "render_fps": int(C.HARDWARE_CONTROL_RATE)}

    def __init__(self, port: str, pose_source: str | PoseSource = "udp://0.0.0.0:51001",
                 calibration: str | Path | Calibration | None = None, stale_after: float = DEFAULT_STALE_AFTER,
                 pose_timeout: float = 10.0, rest_time: float = 0.5, bus_retries: int = 2,
                 control_rate: float = C.HARDWARE_CONTROL_RATE, **kwargs):
        self.goal_config, kwargs = goal_arguments(kwargs, ENV_ID, TRIAL_PARTS, NOT_REAL_GOAL_ARGUMENTS)
        self.env_config = EnvConfig.from_kwargs(TRIAL_PARTS, control_rate=control_rate, **kwargs)
        self.config, self.obj = self.env_config.surface, self.env_config.trial.obj
        self.record_trajectory = self.env_config.trial.record_trajectory
        self.task = GoalTask(self.goal_config, self.config)
        self.action_space, self.observation_space = self.task.action_space, self.task.observation_space
        self.layout = SurfaceLayout.from_config(self.config)
        self.schedule = CommandSchedule(self.layout, 1.0 / self.env_config.trial.control_rate,
                                        self.goal_config.transition)
        self._open_hardware(port, pose_source, calibration, stale_after, pose_timeout, rest_time, bus_retries,
                            self.env_config.trial.control_rate)
        self._pose: PoseSample | None = None  # the object's pose at the end of the last period (or at reset)
        self._start = Context(self.obj, self.config.friction, (0.0, 0.0), 0.0)  # measured at reset
        self._start_z = 0.0  # m, the object's height measured at reset
        self._velocity = np.zeros(3)

    def _observation(self) -> np.ndarray:
        pose = self._pose
        return self.task.observation(pose.pos, yaw_of(pose.quat), self._velocity, self.schedule.phase(), self.obj,
                                     self.config.friction)

    # --- gym API ----------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        options = checked_reset_options(options, GOAL_OPTIONS)
        pose = self._settle(self.env_config.trial.settle)
        xy, yaw = (float(pose.pos[0]), float(pose.pos[1])), yaw_of(pose.quat)
        self._start, self._start_z = Context(self.obj, self.config.friction, xy, yaw), float(pose.pos[2])
        self.schedule.begin(self.obj)
        self.task.draw_goal(self.np_random, xy, yaw, options)
        self._pose, self._velocity = pose, np.zeros(3)
        self._ready = True
        info = {**self.task.goal_info(pose.pos, yaw), "context": context_info(self._start), "time": 0.0}
        return self._observation(), info

    def step(self, action):
        a = check_normalized(action, ACTION_NAMES)
        if not self._ready:
            raise RuntimeError("call reset() before step(): each episode starts from a reset (the object is measured "
                               "there), also after the last one ended")
        task = self.task
        with self._safety():
            start = self._pose  # the pose the policy saw
            start_yaw = yaw_of(start.quat)
            before = task.errors(start.pos, start_yaw)
            plan, direction, rotation = task.plan(a, self.layout, start.pos[:2])
            proposed = task.proposed_params(a)
            n_ticks = max(1, int(round(task.period(proposed) * self.loop.rate)))
            command, fit = self.schedule.fit_command(task.base_params, proposed, plan, n_ticks)
            self.schedule.set_command(command)
            log, samples = self._run_period(n_ticks)
        self.schedule.advance(n_ticks)
        end = samples[-1]
        yaw = yaw_of(end.quat)
        pos, quat = np.array([s.pos for s in samples]), np.array([s.quat for s in samples])
        tick_poses = [tick.pose for tick in log.ticks] + [end]
        motion = PeriodMotion(start.pos[:2], start_yaw, np.array([p.pos[:2] for p in tick_poses]),
                              np.array([yaw_of(p.quat) for p in tick_poses]), pos, quat, n_ticks / self.loop.rate)
        left = object_left_surface(self.config, pos)
        success = not left and task.success(motion)
        terms = task.reward_terms(before, task.errors(end.pos, yaw), motion, self._start_z, success, left, False)
        self._pose, self._velocity = end, motion.velocity()
        terminated = bool(success or left)
        truncated = bool(not terminated and self.schedule.time >= self.goal_config.max_time - 1e-9)
        info = {**task.goal_info(end.pos, yaw), "is_success": bool(success), "object_left_surface": bool(left),
                "healthy": True, "unhealthy_reason": None, "health": {},
                "time": self.schedule.time, "period": motion.duration,
                "params": [float(v) for v in command.params], "residual_fraction": fit.residual_fraction,
                "inclination_scale": fit.inclination_scale, "clipped": fit.clipped, "fallback": fit.fallback,
                "direction": direction, "rotation": rotation, "reward_terms": terms,
                "mean_active_modules": float(log.active.sum(axis=1).mean()),
                "context": context_info(self._start), HARDWARE_INFO_KEY: self._bus_info(log)}
        if self.record_trajectory:
            info["trajectory"] = {"t": np.array([s.t - log.t0 for s in samples]), "pos": pos, "quat": quat,
                                  "controls": np.array([tick.commanded_theta for tick in log.ticks]),
                                  "active": log.active}
        if terminated or truncated:
            self._ready = False
        return self._observation(), float(sum(terms.values())), terminated, truncated, info

    def _run_period(self, n_ticks: int) -> tuple[TickLog, list[PoseSample]]:
        """``n_ticks`` ticks of the scheduled command; the tick log and the poses streamed until the
        period's end (the last tick's command holds until then)."""
        log = self.loop.run(period_command(self.schedule.period_targets(n_ticks), self.loop.rate, n_ticks), n_ticks)
        end = log.t0 + n_ticks / self.loop.rate
        time.sleep(max(0.0, end - time.monotonic()))
        self.poses.latest()  # still streaming at the end
        samples = self.poses.between(log.t0, end)
        if not samples:
            raise PoseStreamError(f"no pose received from {self.poses.name} during the period")
        return log, samples
