"""The hardware control loop: fixed-rate ticks on the monotonic clock with deadline scheduling.

Tick ``i`` is due at ``t0 + i / rate``. At each tick the loop takes the latest object pose,
asks a *command* for every leg angle (the CPG of :mod:`oripixel_gym.core.controller`, or the rest
pose), clamps the angles to the servo range, sends them in one sync write and reads the present
positions back. A tick that has not finished by the next deadline is an *overrun*; deadlines
missed entirely are skipped (the CPG time stays the wall-clock time of the tick) and counted.
Each tick is a :class:`TickRecord` appended to the run's :class:`TickLog`.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..core import constants as C
from ..core.controller import REST, CPGController, module_targets
from ..core.geometry import LEGS_PER_MODULE, yaw_of
from ..core.goal.commands import PeriodTargets
from .bus import ServoBus
from .calibration import Calibration
from .errors import PoseStreamError
from .pose import PoseSample, PoseSource

# command(t [s since the loop started], latest pose or None) -> (leg angles (M, 3) [rad], active (M,))
Command = Callable[[float, "PoseSample | None"], tuple[np.ndarray, np.ndarray]]


def rest_command(n_modules: int, angle: float = C.SETTLE_LEG_ANGLE) -> Command:
    """Every leg at ``angle`` [rad] (default: the assembled rest pose of the model, 45 deg)."""
    theta = np.full((n_modules, LEGS_PER_MODULE), angle)
    inactive = np.zeros(n_modules, bool)
    return lambda t, pose: (theta, inactive)


def cpg_command(controller: CPGController, rate: float, duration: float) -> Command:
    """The simulator's control law at the tick instants: activation from the pose, IK of the CPG.

    Role targets of every tick of a ``duration`` [s] episode are computed up front, as the
    simulator does per physics step.
    """
    n_ticks = int(round(duration * rate))
    role_targets = controller.role_targets(np.arange(n_ticks) / rate)

    def command(t: float, pose: PoseSample | None) -> tuple[np.ndarray, np.ndarray]:
        tick = min(int(round(t * rate)), n_ticks - 1)
        roles = controller.module_roles(pose.pos[:2], yaw_of(pose.quat))
        return module_targets(role_targets[tick:tick + 1], roles)[0], roles != REST

    return command


def period_command(targets: PeriodTargets, rate: float, n_ticks: int) -> Command:
    """One decision period of the goal env's command schedule at the tick instants: each tick's
    leg angles are the schedule's at that tick (step = tick), for the activation of its pose."""

    def command(t: float, pose: PoseSample | None) -> tuple[np.ndarray, np.ndarray]:
        tick = min(int(round(t * rate)), n_ticks - 1)
        theta, roles = targets.module_targets(tick, tick + 1, pose.pos[:2], yaw_of(pose.quat))
        return theta[0], roles != REST

    return command


@dataclass(frozen=True)
class TickRecord:
    """What one tick did; times [s] from the loop start (tick 0's deadline), monotonic clock."""

    index: int  # tick number; skipped ticks leave gaps
    scheduled: float  # its deadline, index * period
    start: float  # when it began: in [scheduled, scheduled + period)
    end: float  # when its read-back was in
    commanded_theta: np.ndarray  # (n_servos,) leg angles [rad] asked for, before clamping
    commanded_raw: np.ndarray  # (n_servos,) goal positions sent [raw]
    clamped: int  # targets clamped to the servo range
    present_raw: np.ndarray  # (n_servos,) present positions read back [raw]
    pose: PoseSample | None  # the object pose the command used (None: none was needed or there)
    pose_age: float  # how old that pose was at the tick's start [s] (NaN: no pose)
    active: np.ndarray  # (M,) bool, modules driven by the CPG


@dataclass
class TickLog:
    """Every tick of one run of the loop, and its timing faults."""

    period: float  # s
    t0: float = 0.0  # monotonic time [s] of tick 0's deadline
    ticks: list[TickRecord] = field(default_factory=list)
    skipped: int = 0  # ticks whose whole period passed before they could start
    overruns: int = 0  # ticks that ended after the next deadline, plus the skipped ones

    def append(self, tick: TickRecord) -> None:
        self.ticks.append(tick)
        if tick.end > tick.scheduled + self.period:
            self.overruns += 1

    def _column(self, name: str) -> np.ndarray:
        return np.array([getattr(tick, name) for tick in self.ticks])

    @property
    def active(self) -> np.ndarray:
        """(n_ticks, M) bool: which modules each tick drove."""
        return np.array([tick.active for tick in self.ticks], bool)

    def summary(self) -> dict[str, float]:
        """Timing: tick count, mean period, max jitter (|start - deadline|), period deviation, overruns."""
        start, scheduled = self._column("start"), self._column("scheduled")
        periods = np.diff(start)
        late = start - scheduled
        return {
            "n_ticks": len(start),
            "mean_period": float(periods.mean()) if periods.size else float("nan"),
            "max_period_error": float(np.abs(periods - self.period).max()) if periods.size else float("nan"),
            "max_jitter": float(np.abs(late).max()) if late.size else float("nan"),
            "mean_jitter": float(np.abs(late).mean()) if late.size else float("nan"),
            "max_tick_duration": float((self._column("end") - start).max()) if start.size else float("nan"),
            "overruns": int(self.overruns),
            "skipped": int(self.skipped),
        }

    def as_arrays(self, calibration: Calibration) -> dict[str, np.ndarray]:
        """The log as arrays (ticks first), read-back positions also as leg angles [rad]."""
        n = calibration.n_servos
        present = self._column("present_raw").astype(float).reshape(-1, n)
        poses = [tick.pose for tick in self.ticks]
        return {
            "tick": self._column("index").astype(int), "scheduled": self._column("scheduled"),
            "start": self._column("start"), "end": self._column("end"),
            "commanded_raw": self._column("commanded_raw").astype(int).reshape(-1, n),
            "commanded_theta": self._column("commanded_theta").reshape(-1, n),
            "clamped": self._column("clamped").astype(int), "present_raw": present.astype(int),
            "present_theta": calibration.raw_to_theta(present), "pose_age": self._column("pose_age"),
            "pose_pos": np.array([p.pos if p is not None else np.full(3, np.nan) for p in poses]).reshape(-1, 3),
            "pose_quat": np.array([p.quat if p is not None else np.full(4, np.nan) for p in poses]).reshape(-1, 4),
            "active": self.active, "servo_ids": np.array(calibration.ids),
        }


class ControlLoop:
    """Runs commands on ``bus`` at ``rate`` Hz with poses from ``poses``."""

    def __init__(self, bus: ServoBus, poses: PoseSource, calibration: Calibration,
                 rate: float = C.HARDWARE_CONTROL_RATE):
        if not (np.isfinite(rate) and 0.5 <= rate <= 200.0):
            raise ValueError(f"control rate = {rate!r} Hz is outside its valid range [0.5, 200]")
        self.bus, self.poses, self.calibration, self.rate = bus, poses, calibration, float(rate)
        self.log: TickLog | None = None  # the log of the current / last run, also after an error

    def run(self, command: Command, n_ticks: int, require_pose: bool = True) -> TickLog:
        """Run ``n_ticks`` ticks of ``command``; a stale pose stream raises when ``require_pose``."""
        log = self.log = TickLog(1.0 / self.rate, t0=time.monotonic())
        tick, start = self._due_tick(log, 0, n_ticks)
        while tick < n_ticks:
            pose = self._pose(require_pose)
            theta, active = command(tick * log.period, pose)
            theta = np.asarray(theta, float).reshape(-1)
            raw, clamped = self.calibration.command(theta)
            self.bus.write_goals(raw)
            present = self.bus.read_positions()
            log.append(TickRecord(
                tick, tick * log.period, start - log.t0, time.monotonic() - log.t0, theta, raw, int(clamped.sum()),
                present, pose, start - pose.t if pose is not None else float("nan"), np.asarray(active, bool)))
            tick, start = self._due_tick(log, tick + 1, n_ticks)
        return log

    def run_streamed(self, command: Command, n_ticks: int) -> tuple[TickLog, list[PoseSample]]:
        """:meth:`run`, then the poses streamed from tick 0's deadline until the end of the last tick's
        period (its command holds until then; waits for that end). ``PoseStreamError`` if none came."""
        log = self.run(command, n_ticks)
        end = log.t0 + n_ticks / self.rate
        time.sleep(max(0.0, end - time.monotonic()))
        self.poses.latest()  # still streaming at the end
        samples = self.poses.between(log.t0, end)
        if not samples:
            raise PoseStreamError(f"no pose received from {self.poses.name} during the run of {n_ticks} ticks")
        return log, samples

    @staticmethod
    def _due_tick(log: TickLog, tick: int, n_ticks: int) -> tuple[int, float]:
        """Sleep until ``tick`` is due; the tick to run and its start [s, monotonic clock].

        When a whole period has passed since ``tick``'s deadline, the ticks missed are skipped
        (counted in ``skipped`` and ``overruns``, at most up to ``n_ticks``) and the tick due now
        runs: every tick starts within one period of its deadline.
        """
        _sleep_until(log.t0 + tick * log.period)
        now = time.monotonic()
        missed = min(int((now - log.t0) // log.period) - tick, n_ticks - tick)
        if missed > 0:
            log.skipped += missed
            log.overruns += missed
            tick += missed
        return tick, now

    def _pose(self, require_pose: bool) -> PoseSample | None:
        """The latest pose; without ``require_pose`` (the rest pose) None when the stream has none."""
        if require_pose:
            return self.poses.latest()
        try:
            return self.poses.latest()
        except PoseStreamError:
            return None

    def hold_rest(self, n_modules: int, seconds: float) -> None:
        """Best-effort rest pose: sync writes only (no read-back, no pose), one per period, and
        returns ``seconds`` after the first (at least one write, even for 0 s)."""
        raw, _ = self.calibration.command(np.full(LEGS_PER_MODULE * n_modules, C.SETTLE_LEG_ANGLE))
        period = 1.0 / self.rate
        t0 = time.monotonic()
        for i in range(max(1, math.ceil(seconds * self.rate - 1e-9))):
            _sleep_until(t0 + i * period)
            self.bus.write_goals(raw)
        _sleep_until(t0 + seconds)


def _sleep_until(instant: float) -> None:
    """Sleep until ``instant`` [s] on the monotonic clock (at once if it has passed)."""
    delay = instant - time.monotonic()
    if delay > 0.0:
        time.sleep(delay)
