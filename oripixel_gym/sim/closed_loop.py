"""Closed-loop stepping of the simulated surface: the CPG as a phase-integrated oscillator, one
decision period at a time (what ``OriPixelGoal-v0`` runs). The command logic is
:mod:`oripixel_gym.core.goal.commands`', shared with the hardware (``OriPixelRealGoal-v0``); this module
steps MuJoCo under it.

``OriPixel-v0`` runs a whole trial of one parameter set open loop in time. Here the command (a CPG
parameter set and a motion plan) may change at the start of every decision period:

* **Phase integration** (:class:`Segment`): each command runs on its own clock anchored where it
  started, ``phase = anchor_phase + 2 pi f (k - anchor_step) dt``, and a new command is anchored
  at the phase the old one had reached, so a change of frequency never jumps the oscillator.
* **No servo jumps**: after a change the servo targets blend from the old command's (still
  running on its own clock; where it would leave the workspace it holds its last target) to the
  new one's over ``transition`` seconds (a smoothstep), so a change of amplitude, offset, phase
  lag or tilt azimuth moves the servos continuously too. A
  command equal to the running one changes nothing (its clock keeps running), so a constant
  command reproduces ``OriPixel-v0``'s trial step for step (``tests/test_goal_env.py``).
* **Module activation** is the paper's rule at every control tick (``control_rate``), as in
  :meth:`~oripixel_gym.sim.simulation.SurfaceSimulator.run_trial`; decision periods are whole ticks.
* **IK workspace** (:meth:`ClosedLoopSurface.fit_command`): a command whose targets leave the
  workspace at any physics step of the period is pulled back towards the base parameter set
  (bisection on the residual), then, if the base set itself leaves it under this plan, its
  inclination is scaled down, and as a last resort the modules hold the rest pose; what was
  done is reported, nothing raises.
* **Health** (:mod:`oripixel_gym.sim.health`) is measured per period.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import mujoco
import numpy as np

from ..core.controller import REST
from ..core.geometry import yaw_of
from ..core.goal.commands import CommandFit, CommandSchedule, CPGCommand, Segment
from ..core.tasks import MotionPlan
from .health import ConstraintMonitor, TrialHealth, warning_counts, warning_problem
from .simulation import SurfaceSimulator


@dataclass
class PeriodRecord:
    """What one decision period did."""

    pos: np.ndarray  # (n_steps, 3) object centre after every physics step [m]
    quat: np.ndarray  # (n_steps, 4)
    start_pos: np.ndarray  # (3,) at the period's start
    start_quat: np.ndarray  # (4,)
    tick_pos: np.ndarray  # (n_ticks + 1, 3): at every control tick and at the end
    tick_yaw: np.ndarray  # (n_ticks + 1,) rad
    active: np.ndarray  # (n_ticks, M) bool
    health: TrialHealth
    duration: float  # s
    controls: np.ndarray | None = field(default=None, repr=False)  # (n_steps, nu) if recorded

    @property
    def problem(self) -> str | None:
        return self.health.problem()


class ClosedLoopSurface:
    """Steps one :class:`SurfaceSimulator` a decision period at a time under changing CPG commands
    (a :class:`~oripixel_gym.core.goal.commands.CommandSchedule` on the physics step)."""

    def __init__(self, sim: SurfaceSimulator, control_rate: float, transition: float = 0.1):
        self.sim = sim
        dt = sim.model.opt.timestep
        self.dt = dt
        self.steps_per_tick = max(1, int(round(1.0 / (control_rate * dt))))
        self.tick_time = self.steps_per_tick * dt
        self.schedule = CommandSchedule(sim.layout, dt, transition)
        self.start_pos = np.zeros(3)
        self.start_quat = np.array([1.0, 0.0, 0.0, 0.0])
        self.settle_problem: str | None = None

    @property
    def k(self) -> int:
        """Physics steps since the episode started."""
        return self.schedule.k

    @property
    def segment(self) -> Segment | None:
        """The running command."""
        return self.schedule.segment

    @property
    def time(self) -> float:
        """CPG time [s] since the episode started."""
        return self.schedule.time

    def ticks_for(self, period: float) -> int:
        """Whole control ticks closest to ``period`` [s] (at least one)."""
        return max(1, int(round(period / self.tick_time)))

    def begin(self, settle_problem: str | None) -> None:
        """Start an episode from the simulator's current (settled) state."""
        self.schedule.begin(self.sim.obj)
        self.start_pos, self.start_quat = self.sim.object_pose()
        self.settle_problem = settle_problem

    def fit_command(self, base: np.ndarray, proposed: np.ndarray, plan: MotionPlan, n_steps: int) -> tuple[CPGCommand, CommandFit]:
        """:meth:`CommandSchedule.fit_command <oripixel_gym.core.goal.commands.CommandSchedule.fit_command>` over
        ``n_steps`` physics steps."""
        return self.schedule.fit_command(base, proposed, plan, n_steps)

    def set_command(self, command: CPGCommand) -> None:
        """Run ``command`` from now on; the servo targets blend into it over the transition."""
        self.schedule.set_command(command)

    # --- one period --------------------------------------------------------------------------------
    def run(self, n_ticks: int, frame_callback: Callable[[mujoco.MjData], None] | None = None,
            frame_rate: float = 30.0, record_controls: bool = False) -> PeriodRecord:
        """Run ``n_ticks`` control ticks of the current command."""
        sim = self.sim
        m, d = sim.model, sim.data
        spt, k0 = self.steps_per_tick, self.k
        n_steps = n_ticks * spt
        targets = self.schedule.period_targets(n_steps)
        steps_per_frame = max(1, int(round(1.0 / (frame_rate * self.dt))))
        warnings_before = warning_counts(d)
        constraints = ConstraintMonitor()
        start_pos, start_quat = sim.object_pose()
        pos, quat = np.empty((n_steps, 3)), np.empty((n_steps, 4))
        tick_pos, tick_yaw = np.empty((n_ticks + 1, 3)), np.empty(n_ticks + 1)
        active = np.empty((n_ticks, sim.layout.n_modules), bool)
        controls_log = np.empty((n_steps, m.nu)) if record_controls else None
        for tick in range(n_ticks):
            first, last = tick * spt, (tick + 1) * spt
            centre, q = sim.object_pose()
            constraints.observe(d)
            yaw = yaw_of(q)
            tick_pos[tick], tick_yaw[tick] = centre, yaw
            controls, roles = targets.module_targets(first, last, centre[:2], yaw)
            active[tick] = roles != REST
            controls = controls.reshape(spt, -1)
            for i in range(spt):
                k = first + i
                d.ctrl[:] = controls[i]
                mujoco.mj_step(m, d)
                pos[k] = d.sensordata[:3]
                quat[k] = d.sensordata[3:7]
                if controls_log is not None:
                    controls_log[k] = controls[i]
                if frame_callback is not None and (k0 + k) % steps_per_frame == 0:
                    frame_callback(d)
        self.schedule.advance(n_steps)
        end_pos, end_quat = sim.object_pose()
        tick_pos[n_ticks], tick_yaw[n_ticks] = end_pos, yaw_of(end_quat)
        health = TrialHealth.measure(np.vstack([start_pos, pos]), np.vstack([start_quat, quat]), self.start_pos[2],
                                     self.dt, constraints, warning_problem(warnings_before, warning_counts(d)),
                                     self.settle_problem)
        return PeriodRecord(pos, quat, start_pos, start_quat, tick_pos, tick_yaw, active, health, n_steps * self.dt,
                            controls_log)
