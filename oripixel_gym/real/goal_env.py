"""``OriPixelRealGoal-v0``: ``OriPixelGoal-v0`` on the prototype (or the virtual Ori-Pixel).

The goal task, the spaces, the reward terms, the success test, the CPG command logic and the step
itself are :mod:`oripixel_gym.core.goal`'s (:class:`~oripixel_gym.core.goal.step.GoalEpisode`), the
same code the simulated env runs. This env is the step's
:class:`~oripixel_gym.core.goal.step.PeriodRunner`: where the physics happens (servo commands through
:class:`~.control_loop.ControlLoop` at 20 Hz) and how the object is seen (the pose stream).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..core import constants as C
from ..core.config import TRIAL_PARTS, EnvConfig
from ..core.controller import SurfaceLayout
from ..core.env_api import checked_reset_options
from ..core.geometry import yaw_of
from ..core.goal.commands import CommandSchedule
from ..core.goal.step import GoalEpisode, PeriodResult
from ..core.goal.task import GOAL_OPTIONS, GoalOfTask, GoalTask, goal_arguments
from ..core.trial import Context
from .calibration import Calibration
from .control_loop import period_command
from .env import HARDWARE_INFO_KEY, HardwareEnv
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
    period's plan and progress start from the pose of this observation. With ``goal_conditioned``
    the Dict of ``OriPixelGoal-v0``'s goal-conditioned form.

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
    raises (after the rest pose and torque off); ``reset`` starts again. A step after the end (or
    before the first ``reset``) raises ``RuntimeError``.

    ## Arguments
    The hardware's, as ``OriPixelReal-v0``: ``port``, ``pose_source``, ``calibration``,
    ``stale_after`` [s], ``pose_timeout`` [s], ``rest_time`` [s], ``bus_retries``,
    ``control_rate`` [Hz, default 20], ``log_dir`` (one ``.npz`` per episode: its periods' tick logs and
    streamed poses on one clock, as ``OriPixelReal-v0`` writes them). The goal env's own (``GoalConfig``) with
    ``OriPixelGoal-v0``'s meaning and defaults: ``decision_period``, ``max_time``, ``base_params``,
    ``residual_scale``, ``fixed_task``, ``transition``, ``goal_distance_range``,
    ``goal_yaw_range``, ``success_distance``, ``success_yaw``, the reward weights, ``amplitude_action``,
    ``success_hold``, ``waypoints`` and ``goal_conditioned`` (``fault_count_range`` is refused: faults are
    simulated). From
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
                 control_rate: float = C.HARDWARE_CONTROL_RATE, log_dir: str | Path | None = None, **kwargs):
        self.goal_config, kwargs = goal_arguments(kwargs, ENV_ID, TRIAL_PARTS, NOT_REAL_GOAL_ARGUMENTS)
        if self.goal_config.fault_count_range is not None:
            raise ValueError(f"fault_count_range = {self.goal_config.fault_count_range!r}: dead modules are drawn in "
                             f"simulation only (OriPixelGoal-v0); on the prototype a dead module is a real one")
        self.env_config = EnvConfig.from_kwargs(TRIAL_PARTS, control_rate=control_rate, **kwargs)
        self.task = GoalTask(self.goal_config, self.config)
        self.action_space, self.observation_space = self.task.action_space, self.task.observation_space
        tick = 1.0 / self.env_config.trial.control_rate  # s, the schedule's clock
        self.schedule = CommandSchedule(SurfaceLayout.from_config(self.config), tick, self.goal_config.transition)
        self.episode = GoalEpisode(self.task, self)
        self._pose: PoseSample | None = None  # the object's pose at the end of the last period (or at reset)
        self.log_dir = Path(log_dir) if log_dir is not None else None
        self._episode, self._period_logs = 0, []  # the episodes logged, the tick logs of this one's periods
        self._open_hardware(port, pose_source, calibration, stale_after, pose_timeout, rest_time, bus_retries,
                            self.env_config.trial.control_rate)

    # --- gym API ----------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        options = checked_reset_options(options, GOAL_OPTIONS)
        self._save_log()  # an episode left unfinished
        self._pose = self._settle(self.env_config.trial.settle)
        start = Context(self.obj, self.config.friction, (float(self._pose.pos[0]), float(self._pose.pos[1])),
                        yaw_of(self._pose.quat))
        self.schedule.begin(self.obj)
        return self.episode.begin(start, self.np_random, options)

    def step(self, action):
        observation, reward, terminated, truncated, info = self.episode.step(action)
        if terminated or truncated:
            self._save_log()
        return observation, reward, terminated, truncated, info

    def _end_episode(self) -> None:
        self.episode.end()
        self._save_log()

    def _save_log(self) -> None:
        """With ``log_dir``: the episode's periods as one ``episode_NNNN.npz``, as ``OriPixelReal-v0`` writes
        it (the tick logs one after the other, times from the first period's tick 0 deadline)."""
        if self.log_dir is None or not self._period_logs:
            return
        logs, self._period_logs = self._period_logs, []
        t0 = logs[0].t0
        arrays = [log.as_arrays(self.calibration) for log in logs]
        merged = {key: np.concatenate([a[key] for a in arrays]) for key in arrays[0] if key != "servo_ids"}
        for key in ("scheduled", "start", "end"):
            merged[key] = np.concatenate([a[key] + (log.t0 - t0) for a, log in zip(arrays, logs)])
        merged["tick"] = np.arange(len(merged["tick"]))
        samples = self.poses.between(t0, logs[-1].t0 + len(logs[-1].ticks) * logs[-1].period)
        self.log_dir.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(self.log_dir / f"episode_{self._episode:04d}.npz", period=logs[0].period,
                            servo_ids=arrays[0]["servo_ids"], **merged,
                            stream_t=np.array([s.t - t0 for s in samples]),
                            stream_pos=np.array([s.pos for s in samples]).reshape(-1, 3),
                            stream_quat=np.array([s.quat for s in samples]).reshape(-1, 4))
        self._episode += 1

    # --- how a period runs on the hardware (the goal step's PeriodRunner; safety is HardwareEnv's) --
    steps_per_tick = 1  # the schedule's clock is the control tick

    def ticks_for(self, period: float) -> int:
        """Whole control ticks closest to ``period`` [s] (at least one)."""
        return max(1, int(round(period * self.loop.rate)))

    def pose(self) -> tuple[np.ndarray, float]:
        """The object's centre (3,) [m] and yaw [rad]: the last pose streamed in the last period (at reset: the
        measured start)."""
        return self._pose.pos, yaw_of(self._pose.quat)

    def run_period(self, n_ticks: int) -> PeriodResult:
        """``n_ticks`` ticks of the scheduled commands, and the poses streamed until the period's end."""
        log, samples = self.loop.run_streamed(period_command(self.schedule.period_targets(n_ticks), self.loop.rate,
                                                             n_ticks), n_ticks)
        if self.log_dir is not None:
            self._period_logs.append(log)
        self.schedule.advance(n_ticks)
        self._pose = end = samples[-1]
        pos, quat = np.array([s.pos for s in samples]), np.array([s.quat for s in samples])
        tick_poses = [tick.pose for tick in log.ticks] + [end]
        trajectory = None
        if self.env_config.trial.record_trajectory:
            trajectory = {"t": np.array([s.t - log.t0 for s in samples]), "pos": pos, "quat": quat,
                          "controls": np.array([tick.commanded_theta for tick in log.ticks]), "active": log.active}
        return PeriodResult(np.array([p.pos[:2] for p in tick_poses]), np.array([yaw_of(p.quat) for p in tick_poses]),
                            pos, quat, n_ticks / self.loop.rate, log.active, trajectory=trajectory,
                            info={HARDWARE_INFO_KEY: self._bus_info(log)})
