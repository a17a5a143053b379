"""``OriPixelReal-v0``: one episode is one CPG trial on the prototype (or the virtual Ori-Pixel).

Same spaces, CPG, activation rule, IK and cost as ``OriPixel-v0``: a parameter set found in
simulation runs unchanged here and the two rewards are comparable. What differs is where the
physics happens: 75 XL-320s commanded at 20 Hz in position mode, and the object's pose streamed
by a motion-capture system.
"""

from __future__ import annotations

import logging
import time
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from ..core import constants as C
from ..core.config import TRIAL_PARTS, EnvConfig
from ..core.controller import CPGController, SurfaceLayout
from ..core.cpg import cpg_feasible, validate_params
from ..core.env_api import Configured
from ..core.geometry import yaw_of
from ..core.metrics import Trajectory
from ..core.trial import (
    Context,
    TrialSettings,
    context_info,
    context_observation,
    infeasible_result,
    score_trial,
    trial_spaces,
)
from .bus import ServoBus
from .calibration import Calibration, resolve_calibration
from .control_loop import ControlLoop, TickLog, cpg_command, rest_command
from .pose import DEFAULT_STALE_AFTER, PoseGate, PoseSample, PoseSource, make_pose_source

logger = logging.getLogger(__name__)

HARDWARE_INFO_KEY = "hardware"  # the one info key the real env adds to OriPixel-v0's


class HardwareEnv(Configured, gym.Env):
    """What the hardware envs share: the servo bus, the pose stream, the control loop and the safety rules.

    On any exception inside :meth:`safety` (``KeyboardInterrupt`` included) the surface goes to
    its rest pose and torque is turned off before the exception propagates; :meth:`close` does
    the same, then closes the port and the pose stream.
    """

    def _open_hardware(self, port: str, pose_source: str | PoseSource, calibration: str | Path | Calibration | None,
                       stale_after: float, pose_timeout: float, rest_time: float, bus_retries: int,
                       control_rate: float) -> None:
        """Check the timing arguments, open the pose stream and the bus (verified) and make the control loop."""
        for name, value, lo, hi in (("pose_timeout", pose_timeout, 0.01, 600.0), ("rest_time", rest_time, 0.0, 10.0)):
            if not (np.isfinite(value) and lo <= value <= hi):
                raise ValueError(f"{name} = {value!r} s is outside its valid range [{lo}, {hi}]")
        self.pose_timeout, self.rest_time = float(pose_timeout), float(rest_time)
        self.calibration = resolve_calibration(calibration, self.config.rows, self.config.cols)
        gate = PoseGate.for_surface(self.config.rows, self.config.cols, self.config.pitch, self.obj.height)
        if isinstance(pose_source, PoseSource):
            self.poses = pose_source
            if self.poses.gate is None:  # a source given with a gate of its own keeps it
                self.poses.gate = gate
        else:
            self.poses = make_pose_source(pose_source, stale_after, self.calibration.pose_transform, gate)
        try:
            self.bus = ServoBus(port, self.calibration, bus_retries)
        except BaseException:
            self.poses.close()
            raise
        try:
            self.bus.verify()
        except BaseException:
            self.bus.close()
            self.poses.close()
            raise
        self.loop = ControlLoop(self.bus, self.poses, self.calibration, control_rate)
        self._closed = False

    def _end_episode(self) -> None:
        """The running episode is over (an error, the env closed): the next step needs a reset."""
        raise NotImplementedError

    # --- safety -----------------------------------------------------------------------------------
    def _safe_stop(self) -> None:
        """Rest pose for ``rest_time`` (sync writes only), then torque off; never raises."""
        try:
            self.loop.hold_rest(self.config.n_modules, self.rest_time)
        except Exception as exc:
            logger.warning("rest pose not reached before torque off: %s", exc)
        finally:
            try:
                self.bus.torque_off()
            except Exception as exc:
                logger.error("torque off failed: %s", exc)

    @contextmanager
    def safety(self):
        """The context the hardware runs in: on any exception the episode ends, the rest pose, torque off."""
        try:
            yield
        except BaseException:
            self._end_episode()
            self._safe_stop()
            raise

    def _settle(self, settle: float) -> PoseSample:
        """Torque on, the rest pose for ``settle`` [s], then the first fresh pose of the object
        (within ``pose_timeout``); fails safe."""
        if self._closed:
            raise RuntimeError("the env is closed")
        with self.safety():
            self.bus.torque_on()
            self.loop.run(rest_command(self.config.n_modules), int(round(settle * self.loop.rate)), require_pose=False)
            return self.poses.wait_fresh(self.pose_timeout)

    def _bus_info(self, log: TickLog | None) -> dict[str, Any]:
        """Tick timing and log, bus retries and their causes, pose-stream statistics."""
        return {
            "timing": log.summary() if log is not None else {},
            "log": log.as_arrays(self.calibration) if log is not None else {},
            "bus_retries": self.bus.stats.retries,
            "bus_retry_causes": dict(self.bus.stats.retry_causes),
            "pose_rejected": self.poses.rejected,
            "pose_source": self.poses.name,
        }

    def close(self):
        """Rest pose, torque off, port closed, pose stream closed (idempotent)."""
        if getattr(self, "_closed", True):
            return
        self._closed = True
        self._end_episode()
        try:
            self._safe_stop()
        finally:
            try:
                self.bus.close()
            finally:
                self.poses.close()


class OriPixelRealEnv(HardwareEnv):
    """The Ori-Pixel prototype carrying an object, driven by the paper's 8-parameter CPG.

    ``reset`` enables torque, holds the rest pose (every leg at 45 deg) for ``settle`` seconds
    and waits until the object is seen; ``step(action)`` runs ``duration`` seconds of the CPG at
    20 Hz on the hardware and returns ``terminated=True``; ``close`` brings the surface to its rest
    pose, turns torque off and closes the port. On any exception inside ``reset`` / ``step``
    (``KeyboardInterrupt`` included) the surface goes to its rest pose and torque is turned off
    before the exception propagates.

    Action and observation spaces, reward and ``info`` are those of ``OriPixel-v0`` (see
    :class:`~oripixel_gym.envs.oripixel_v0.OriPixelEnv`), with these differences:

    * the observation's start x, y [m] and yaw [rad] are the object's pose measured at ``reset``;
    * the trajectory is the streamed poses received during the episode (receive time, monotonic
      clock, from the first tick), and the CPG is sampled at the 20 Hz ticks;
    * ``info["hardware"]`` (the one extra key) holds the tick timing summary, the tick log
      (commanded and read-back positions, poses used, activation), bus retries and their causes
      (``bus_retry_causes``: "servo ...: exchange: SDK result" -> count, since the env was made),
      pose-stream statistics and the log file written (with ``log_dir``).

    Poses pass a :class:`~.pose.PoseGate` of this surface and object: a pose outside the
    surface's workspace or farther from the last one than the object can move (1 m/s) is
    rejected (counted in ``info["hardware"]["pose_rejected"]``), so it never reaches the reward.

    Arguments: ``port`` (serial device of the bus), ``pose_source`` (``udp://HOST:PORT``,
    ``vicon://HOST[:PORT]/SUBJECT`` or a :class:`~.pose.PoseSource`, which gets this surface's
    gate unless it has one), ``calibration`` (JSON file, a
    :class:`~.calibration.Calibration`, or None for the default), ``stale_after`` [s]
    (pose age that stops an episode), ``pose_timeout`` [s] (wait for the object at reset),
    ``rest_time`` [s] (rest pose held before torque off on errors and close), ``bus_retries``,
    ``log_dir`` (one ``.npz`` per episode), ``control_rate`` [Hz] (default 20), and the
    task / cost / timing / surface arguments of ``OriPixel-v0`` (``task``, ``mode``, ``weights``,
    ``duration``, ``settle``, ``obj``, ``start_xy``, ``start_yaw``, ``record_trajectory``, ``rows``,
    ``cols``, ``pitch``; simulator physics arguments are accepted and have no effect).
    """

    metadata = {"render_modes": [], "render_fps": int(C.HARDWARE_CONTROL_RATE)}

    def __init__(self, port: str, pose_source: str | PoseSource = "udp://0.0.0.0:51001",
                 calibration: str | Path | Calibration | None = None, stale_after: float = DEFAULT_STALE_AFTER,
                 pose_timeout: float = 10.0, rest_time: float = 0.5, bus_retries: int = 2,
                 log_dir: str | Path | None = None, control_rate: float = C.HARDWARE_CONTROL_RATE, **kwargs):
        self.env_config = EnvConfig.from_kwargs(TRIAL_PARTS, control_rate=control_rate, **kwargs)
        self.settings = TrialSettings.from_config(self.env_config)
        self.layout = SurfaceLayout.from_config(self.config)
        self.action_space, self.observation_space = trial_spaces(self.config, self.settings.action_bounds)
        self.log_dir = Path(log_dir) if log_dir is not None else None
        self._episode = 0
        self._ready = False  # True: a reset measured the start and no step ran since
        self._open_hardware(port, pose_source, calibration, stale_after, pose_timeout, rest_time, bus_retries,
                            self.settings.control_rate)

    @property
    def task(self):
        return self.settings.task

    def _end_episode(self) -> None:
        self._ready = False

    def _observation(self) -> np.ndarray:
        return context_observation(self.obj, self.settings, self.config)

    def _context(self) -> Context:
        """This episode's context as OriPixel-v0 reports it: the object, the friction setting and
        the start measured at ``reset``."""
        return Context(self.obj, self.config.friction, self.settings.start_xy, self.settings.start_yaw)

    # --- gym API ----------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if options:
            raise ValueError(f"OriPixelReal-v0 takes no reset options (the object's start is measured, not set), "
                             f"got {sorted(options)}")
        pose = self._settle(self.settings.settle)
        yaw = yaw_of(pose.quat)
        self.settings = replace(self.settings, start_xy=(float(pose.pos[0]), float(pose.pos[1])), start_yaw=yaw)
        self._ready = True
        return self._observation(), {**context_info(self._context()), "task": self.settings.task.name}

    def step(self, action):
        low, high = self.settings.action_bounds
        params = validate_params(action, low, high)
        if not self._ready:
            raise RuntimeError("call reset() before step(): each episode starts from a reset (the object is measured there)")
        self._ready = False
        task, settings = self.settings.task, self.settings
        log: TickLog | None = None
        if not cpg_feasible(params, task.plan.roles):
            result = infeasible_result(settings, params)
        else:
            controller = CPGController(params, task, self.layout, self.obj)
            n_ticks = int(round(settings.duration * self.loop.rate))
            try:
                with self.safety():
                    start = self.poses.latest()
                    log, samples = self.loop.run_streamed(cpg_command(controller, self.loop.rate, settings.duration),
                                                          n_ticks)
            finally:
                self._episode += 1
                if self.log_dir is not None and self.loop.log is not None:
                    self._save_log(self.loop.log, params)
            traj = Trajectory(np.array([s.t - log.t0 for s in samples]), np.array([s.pos for s in samples]),
                              np.array([s.quat for s in samples]))
            result = score_trial(settings, self.config, params, traj, start.pos, start.quat,
                                 log.active)
        info = {**result.info, "context": context_info(self._context()), HARDWARE_INFO_KEY: self._hardware_info(log)}
        return self._observation(), result.reward, True, False, info

    def _hardware_info(self, log: TickLog | None) -> dict[str, Any]:
        return {**self._bus_info(log),
                "log_file": str(self._log_path()) if (self.log_dir is not None and log is not None) else None}

    def _log_path(self) -> Path:
        return self.log_dir / f"episode_{self._episode:04d}.npz"

    def _save_log(self, log: TickLog, params: np.ndarray) -> None:
        self.log_dir.mkdir(parents=True, exist_ok=True)
        samples = self.poses.between(log.t0, time.monotonic())
        timing = log.summary()
        np.savez_compressed(
            self._log_path(), params=params, task=self.settings.task.name, period=log.period,
            **log.as_arrays(self.calibration),
            stream_t=np.array([s.t - log.t0 for s in samples]), stream_pos=np.array([s.pos for s in samples]).reshape(-1, 3),
            stream_quat=np.array([s.quat for s in samples]).reshape(-1, 4),
            **{f"timing_{k}": v for k, v in timing.items()})
