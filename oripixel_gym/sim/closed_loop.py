"""The simulated surface as the goal step's period runner: what ``OriPixelGoal-v0`` runs MuJoCo with.

:class:`ClosedLoopSurface` is the :class:`~oripixel_gym.core.goal.step.PeriodRunner` of the
simulation. Its :class:`~oripixel_gym.core.goal.commands.CommandSchedule` runs on the physics
step (the command logic, shared with the hardware, is in :mod:`oripixel_gym.core.goal.commands`);
a decision period is whole control ticks (``control_rate``), each with the module activation of
the object's pose at the tick (the paper's rule, as
:meth:`~oripixel_gym.sim.simulation.SurfaceSimulator.run_trial` has it) and the schedule's servo
targets at every physics step (:meth:`~oripixel_gym.sim.simulation.SurfaceSimulator.run_ticks`).
Health (:mod:`oripixel_gym.sim.health`) is measured per period, constraints at every tick. With
``record_frames`` it renders a frame every ``1 / frame_rate`` s of the episode and keeps the last
period's (:attr:`ClosedLoopSurface.frames`), the env's ``rgb_array_list`` rendering. Dead modules of
the goal env's faults that hold the rest pose get the rest pose's targets here, and no dead module
counts as active.
"""

from __future__ import annotations

from contextlib import nullcontext

import numpy as np

from ..core import constants as C
from ..core.controller import REST
from ..core.geometry import LEGS_PER_MODULE, yaw_of
from ..core.goal.commands import CommandSchedule
from ..core.goal.step import PeriodResult
from ..core.goal.task import NO_FAULTS, Faults
from .health import ConstraintMonitor, TrialHealth, warning_counts, warning_problem
from .render import Rendering
from .simulation import SurfaceSimulator, steps_per_tick


class ClosedLoopSurface:
    """Steps one :class:`SurfaceSimulator` a decision period at a time under the commands of its
    ``schedule`` (on the physics step ``dt`` [s]); shows frames on ``rendering``'s viewer at
    ``frame_rate`` [Hz] (with ``record_frames``, renders them into :attr:`frames` instead) and, with
    ``record_trajectory``, returns every physics step's pose and servo targets."""

    def __init__(self, sim: SurfaceSimulator, control_rate: float, transition: float = 0.1,
                 rendering: Rendering | None = None, frame_rate: float = 30.0, record_trajectory: bool = False,
                 record_frames: bool = False):
        self.sim = sim
        self.dt = sim.model.opt.timestep
        self.steps_per_tick = steps_per_tick(control_rate, self.dt)
        self.tick_time = self.steps_per_tick * self.dt  # s
        self.schedule = CommandSchedule(sim.layout, self.dt, transition)
        self.rendering, self.frame_rate, self.record_trajectory = rendering, frame_rate, record_trajectory
        if record_frames and rendering is None:
            raise ValueError("record_frames needs a rendering to render the frames with")
        self.record_frames = record_frames
        # The frames of the last period (None before the episode's first), one every frame_interval s.
        self.frames: list[np.ndarray] | None = None
        self.frame_interval = steps_per_tick(frame_rate, self.dt) * self.dt  # s
        self.start_pos = np.zeros(3)  # m, the object's centre at the episode's start
        self.settle_problem: str | None = None
        self.rest_modules = np.empty(0, int)  # dead modules holding the rest pose
        self.alive = np.ones(sim.layout.n_modules, bool)  # modules not dead

    def ticks_for(self, period: float) -> int:
        """Whole control ticks closest to ``period`` [s] (at least one)."""
        return max(1, int(round(period / self.tick_time)))

    def begin(self, settle_problem: str | None, faults: Faults = NO_FAULTS) -> None:
        """Start an episode from the simulator's current (settled) state; ``settle_problem``: why the
        settle is not healthy, or None; ``faults``: the dead modules (the ``rest`` ones hold the rest
        pose here, the limp ones are the model's, :meth:`~.randomization.ContextSimulator.apply`)."""
        self.schedule.begin(self.sim.obj)
        self.start_pos, _ = self.sim.object_pose()
        self.settle_problem = settle_problem
        self.frames = None
        self.rest_modules = np.array(faults.rest, int)
        self.alive = faults.mask(self.sim.layout.n_modules) == 0.0

    def pose(self) -> tuple[np.ndarray, float]:
        """The object's centre (3,) [m] and yaw [rad] from the pose sensors."""
        pos, quat = self.sim.object_pose()
        return pos, yaw_of(quat)

    def safety(self) -> nullcontext:
        """Nothing to make safe in simulation."""
        return nullcontext()

    def run_period(self, n_ticks: int) -> PeriodResult:
        """Run ``n_ticks`` control ticks of the schedule's commands."""
        sim, d = self.sim, self.sim.data
        per_tick, k0 = self.steps_per_tick, self.schedule.k
        n_steps = n_ticks * per_tick
        targets = self.schedule.period_targets(n_steps)
        warnings_before = warning_counts(d)
        constraints = ConstraintMonitor()
        start_pos, start_quat = sim.object_pose()
        tick_pos, tick_yaw = np.empty((n_ticks + 1, 3)), np.empty(n_ticks + 1)
        active = np.empty((n_ticks, sim.layout.n_modules), bool)
        controls_log = np.empty((n_steps, LEGS_PER_MODULE * sim.layout.n_modules)) if self.record_trajectory else None

        def tick_controls(tick: int, first: int, last: int, centre: np.ndarray, quat: np.ndarray) -> np.ndarray:
            yaw = yaw_of(quat)
            tick_pos[tick], tick_yaw[tick] = centre, yaw
            controls, roles = targets.module_targets(first, last, centre[:2], yaw)
            np.logical_and(roles != REST, self.alive, out=active[tick])
            if len(self.rest_modules):
                controls[:, self.rest_modules] = C.SETTLE_LEG_ANGLE
            controls = controls.reshape(last - first, -1)
            if controls_log is not None:
                controls_log[first:last] = controls
            return controls

        frame_callback = self.rendering.frame_callback(sim.model) if self.rendering is not None else None
        if self.record_frames:
            frames: list[np.ndarray] = []
            self.frames = frames

            def frame_callback(data):
                frames.append(self.rendering.rgb(sim.model, data))
        pos, quat = sim.run_ticks(n_steps, per_tick, tick_controls, constraints, watch_off_surface=True,
                                  frame_callback=frame_callback, frame_rate=self.frame_rate, steps_before=k0)
        self.schedule.advance(n_steps)
        end_pos, end_quat = sim.object_pose()
        tick_pos[n_ticks], tick_yaw[n_ticks] = end_pos, yaw_of(end_quat)
        health = TrialHealth.measure(np.vstack([start_pos, pos]), np.vstack([start_quat, quat]), self.start_pos[2],
                                     self.dt, constraints, warning_problem(warnings_before, warning_counts(d)),
                                     self.settle_problem)
        duration = n_steps * self.dt
        trajectory = None
        if controls_log is not None:
            t0 = self.schedule.time - duration
            trajectory = {"t": t0 + self.dt * np.arange(1, n_steps + 1), "pos": pos, "quat": quat,
                          "controls": controls_log, "active": active}
        return PeriodResult(tick_pos[:, :2], tick_yaw, pos, quat, duration, active, health.problem(), health.figures(),
                            trajectory)
