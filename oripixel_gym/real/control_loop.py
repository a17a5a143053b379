"""The hardware control loop: fixed-rate ticks on the monotonic clock with deadline scheduling.

Tick ``i`` is due at ``t0 + i / rate``. At each tick the loop takes the latest object pose,
asks a *command* for every leg angle (the CPG of :mod:`oripixel_gym.controller`, or the rest
pose), clamps the angles to the servo range, sends them in one sync write and reads the present
positions back. A tick that has not finished by the next deadline is an *overrun*; deadlines
missed entirely are skipped (the CPG time stays the wall-clock time of the tick) and counted.
Everything is logged in a :class:`TickLog`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .. import constants as C
from ..controller import REST, CPGController, module_targets
from ..geometry import yaw_of
from .bus import ServoBus
from .calibration import Calibration
from .pose import PoseSample, PoseSource

# command(t [s since the loop started], latest pose or None) -> (leg angles (M, 3) [rad], active (M,))
Command = Callable[[float, "PoseSample | None"], tuple[np.ndarray, np.ndarray]]


def rest_command(n_modules: int, angle: float = C.SETTLE_LEG_ANGLE) -> Command:
    """Every leg at ``angle`` [rad] (default: the assembled rest pose of the model, 45 deg)."""
    theta = np.full((n_modules, 3), angle)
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


@dataclass
class TickLog:
    """What every tick did; times [s] relative to the loop start on the monotonic clock."""

    period: float
    t0: float = 0.0  # monotonic time of tick 0's deadline
    index: list[int] = field(default_factory=list)  # tick index (skipped ticks leave gaps)
    scheduled: list[float] = field(default_factory=list)
    start: list[float] = field(default_factory=list)
    end: list[float] = field(default_factory=list)
    commanded_raw: list[np.ndarray] = field(default_factory=list)  # (n_servos,) sent goal positions
    commanded_theta: list[np.ndarray] = field(default_factory=list)  # (n_servos,) rad, before clamping
    clamped: list[int] = field(default_factory=list)  # targets clamped to the servo range
    present_raw: list[np.ndarray] = field(default_factory=list)  # (n_servos,) read back
    pose_age: list[float] = field(default_factory=list)  # age of the pose used [s] (NaN: none)
    pose_pos: list[np.ndarray] = field(default_factory=list)
    pose_quat: list[np.ndarray] = field(default_factory=list)
    active: list[np.ndarray] = field(default_factory=list)  # (M,) bool
    skipped: int = 0
    overruns: int = 0

    def summary(self) -> dict[str, float]:
        """Timing: tick count, mean period, max jitter (|start - deadline|), period deviation, overruns."""
        start, scheduled = np.asarray(self.start), np.asarray(self.scheduled)
        periods = np.diff(start)
        late = start - scheduled
        return {
            "n_ticks": len(start),
            "mean_period": float(periods.mean()) if periods.size else float("nan"),
            "max_period_error": float(np.abs(periods - self.period).max()) if periods.size else float("nan"),
            "max_jitter": float(np.abs(late).max()) if late.size else float("nan"),
            "mean_jitter": float(np.abs(late).mean()) if late.size else float("nan"),
            "max_tick_duration": float((np.asarray(self.end) - start).max()) if start.size else float("nan"),
            "overruns": int(self.overruns),
            "skipped": int(self.skipped),
        }

    def as_arrays(self, calibration: Calibration) -> dict[str, np.ndarray]:
        """The log as arrays (ticks first), read-back positions also as leg angles [rad]."""
        n = calibration.n_servos
        present = np.array(self.present_raw, float).reshape(-1, n)
        return {
            "tick": np.array(self.index, int), "scheduled": np.array(self.scheduled), "start": np.array(self.start),
            "end": np.array(self.end), "commanded_raw": np.array(self.commanded_raw, int).reshape(-1, n),
            "commanded_theta": np.array(self.commanded_theta).reshape(-1, n),
            "clamped": np.array(self.clamped, int), "present_raw": present.astype(int),
            "present_theta": calibration.raw_to_theta(present), "pose_age": np.array(self.pose_age),
            "pose_pos": np.array(self.pose_pos).reshape(-1, 3), "pose_quat": np.array(self.pose_quat).reshape(-1, 4),
            "active": np.array(self.active, bool), "servo_ids": np.array(calibration.ids),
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
        period = 1.0 / self.rate
        log = self.log = TickLog(period)
        t0 = log.t0 = time.monotonic()
        i = 0
        while i < n_ticks:
            deadline = t0 + i * period
            now = time.monotonic()
            if now < deadline:
                time.sleep(deadline - now)
            elif now >= deadline + period:  # deadlines missed entirely: skip to the current tick
                missed = int((now - t0) // period) - i
                log.skipped += missed
                log.overruns += missed
                i += missed
                if i >= n_ticks:
                    break
                deadline = t0 + i * period
            start = time.monotonic()
            if require_pose:
                pose = self.poses.latest()
            else:
                try:
                    pose = self.poses.latest()
                except Exception:  # the rest pose does not need the object
                    pose = None
            theta, active = command(i * period, pose)
            theta = np.asarray(theta, float).reshape(-1)
            raw, clamped = self.calibration.command(theta)
            self.bus.write_goals(raw)
            present = self.bus.read_positions()
            end = time.monotonic()
            if end > deadline + period:
                log.overruns += 1
            log.index.append(i)
            log.scheduled.append(deadline - t0)
            log.start.append(start - t0)
            log.end.append(end - t0)
            log.commanded_raw.append(raw)
            log.commanded_theta.append(theta)
            log.clamped.append(int(clamped.sum()))
            log.present_raw.append(present)
            log.pose_age.append(start - pose.t if pose is not None else float("nan"))
            log.pose_pos.append(pose.pos if pose is not None else np.full(3, np.nan))
            log.pose_quat.append(pose.quat if pose is not None else np.full(4, np.nan))
            log.active.append(np.asarray(active, bool))
            i += 1
        return log

    def hold_rest(self, n_modules: int, seconds: float) -> None:
        """Best-effort rest pose: sync writes only (no read-back, no pose) for ``seconds``."""
        raw, _ = self.calibration.command(np.full(3 * n_modules, C.SETTLE_LEG_ANGLE))
        period = 1.0 / self.rate
        t0 = time.monotonic()
        for i in range(max(1, int(round(seconds * self.rate)))):
            delay = t0 + i * period - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            self.bus.write_goals(raw)
