"""Closed-loop stepping of the simulated surface: the CPG as a phase-integrated oscillator, one
decision period at a time (what ``OriPixelGoal-v0`` runs).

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
  :meth:`~oripixel_gym.simulation.SurfaceSimulator.run_trial`; decision periods are whole ticks.
* **IK workspace** (:meth:`ClosedLoopSurface.fit_command`): a command whose targets leave the
  workspace at any physics step of the period is pulled back towards the base parameter set
  (bisection on the residual), then, if the base set itself leaves it under this plan, its
  inclination is scaled down, and as a last resort the modules hold the rest pose; what was
  done is reported, nothing raises.
* **Health** (:mod:`oripixel_gym.health`) is measured per period.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import mujoco
import numpy as np

from . import constants as C
from .controller import REST, CPGController, module_targets
from .cpg import CPGParams, cpg_height_inclination, parameter_bounds
from .geometry import yaw_of
from .health import ConstraintMonitor, TrialHealth, warning_counts, warning_problem
from .kinematics import canfield_ik
from .simulation import SurfaceSimulator
from .tasks import MotionPlan, Task, TranslationPlan, TwistPlan

TWO_PI = 2.0 * math.pi
N_BISECTION = 8  # halvings of the residual (and of the inclination) when a command leaves the workspace


def plan_key(plan: MotionPlan) -> tuple:
    """What makes two plans drive the same way (same roles, same assignment rule)."""
    extra = ()
    if isinstance(plan, TwistPlan):
        extra = (plan.direction, plan.rotation, tuple(plan.role_angles.tolist()))
    elif isinstance(plan, TranslationPlan):
        extra = (plan.axis, plan.world_sign)
    return (type(plan).__name__, plan.sigma_sign, tuple(plan.roles), *extra)


@dataclass(frozen=True)
class CPGCommand:
    """A CPG parameter set (8,) under a motion plan; ``rest``: every module holds the rest pose instead."""

    params: np.ndarray
    plan: MotionPlan
    rest: bool = False

    def same_as(self, other: "CPGCommand | None") -> bool:
        return (other is not None and self.rest == other.rest and np.array_equal(self.params, other.params)
                and plan_key(self.plan) == plan_key(other.plan))


@dataclass(frozen=True)
class CommandFit:
    """How a proposed command was fitted into the IK workspace (``info`` of the goal env)."""

    residual_fraction: float  # 1: the proposed residual as asked; less: pulled back towards the base set
    inclination_scale: float  # 1 unless the base set itself left the workspace under this plan
    fallback: str | None  # None, "base" (residual dropped), "inclination" or "rest"

    @property
    def clipped(self) -> bool:
        return self.residual_fraction < 1.0 or self.fallback is not None


class Segment:
    """One command running from physics step ``anchor_step`` at CPG phase ``anchor_phase`` [rad]."""

    def __init__(self, command: CPGCommand, controller: CPGController, anchor_step: int, anchor_phase: float, dt: float):
        self.command, self.controller = command, controller
        self.anchor_step, self.anchor_phase, self.dt = int(anchor_step), float(anchor_phase), dt
        p = CPGParams.from_vector(command.params)
        self.f = p.f
        roles = command.plan.roles
        self._group_phase = np.array([0.0 if r.group == 0 else p.phi for r in roles]) + self.anchor_phase
        self._azimuth = np.array([r.azimuth for r in roles])

    def phase(self, k: int) -> float:
        """Group-0 phase [rad] (not wrapped) at physics step ``k``."""
        return self.anchor_phase + TWO_PI * self.f * (k - self.anchor_step) * self.dt

    def role_targets(self, k0: int, k1: int) -> np.ndarray:
        """Leg angles (k1 - k0, n_roles, 3) [rad] of every role at steps k0 .. k1 - 1 (NaN outside the workspace)."""
        if self.command.rest:
            return np.full((k1 - k0, len(self._azimuth), 3), C.SETTLE_LEG_ANGLE)
        t = np.arange(k0 - self.anchor_step, k1 - self.anchor_step) * self.dt
        height, inclination = cpg_height_inclination(self.command.params, t, self._group_phase)
        theta, _ = canfield_ik(height, inclination, self._azimuth)
        return theta

    def module_targets(self, targets: np.ndarray, centre_xy: np.ndarray, yaw: float) -> tuple[np.ndarray, np.ndarray]:
        """Leg angles (n, M, 3) of every module for role targets (n, n_roles, 3) and this object pose,
        and the modules' roles (M,) (:data:`REST` where inactive)."""
        n_modules = self.controller.layout.n_modules
        if self.command.rest:
            return np.full((len(targets), n_modules, 3), C.SETTLE_LEG_ANGLE), np.full(n_modules, REST)
        roles = self.controller.module_roles(centre_xy, yaw)
        return module_targets(targets, roles), roles


def hold_last_finite(x: np.ndarray) -> np.ndarray:
    """``x`` (n, ...) with every non-finite entry replaced by the last finite one before it along axis 0
    (the old command of a blend may leave the workspace after its own period: it holds its last target)."""
    ok = np.isfinite(x)
    steps = np.arange(len(x)).reshape(-1, *([1] * (x.ndim - 1)))
    last = np.maximum.accumulate(np.where(ok, steps, 0), axis=0)
    return np.take_along_axis(x, last, axis=0)


def smoothstep(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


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
    """Steps one :class:`SurfaceSimulator` a decision period at a time under changing CPG commands."""

    def __init__(self, sim: SurfaceSimulator, control_rate: float, transition: float = 0.1):
        self.sim = sim
        dt = sim.model.opt.timestep
        self.dt = dt
        self.steps_per_tick = max(1, int(round(1.0 / (control_rate * dt))))
        self.tick_time = self.steps_per_tick * dt
        self.transition_steps = int(round(transition / dt))
        self.k = 0
        self.segment: Segment | None = None
        self.previous: Segment | None = None
        self.blend_start = self.blend_end = 0
        self.start_pos = np.zeros(3)
        self.start_quat = np.array([1.0, 0.0, 0.0, 0.0])
        self.settle_problem: str | None = None

    @property
    def time(self) -> float:
        """CPG time [s] since the episode started."""
        return self.k * self.dt

    def ticks_for(self, period: float) -> int:
        """Whole control ticks closest to ``period`` [s] (at least one)."""
        return max(1, int(round(period / self.tick_time)))

    def begin(self, settle_problem: str | None) -> None:
        """Start an episode from the simulator's current (settled) state."""
        self.k, self.segment, self.previous = 0, None, None
        self.blend_start = self.blend_end = 0
        self.start_pos, self.start_quat = self.sim.object_pose()
        self.settle_problem = settle_problem

    # --- commands ----------------------------------------------------------------------------------
    def _segment(self, command: CPGCommand) -> Segment:
        task = Task("closed-loop", command.plan, None, 0)
        controller = CPGController(command.params, task, self.sim.layout, self.sim.obj)
        phase = 0.0 if self.segment is None else self.segment.phase(self.k) % TWO_PI
        return Segment(command, controller, self.k, phase, self.dt)

    def feasible(self, command: CPGCommand, n_steps: int) -> bool:
        """True if every role's targets stay inside the IK workspace over the next ``n_steps`` steps."""
        running = self.segment is not None and command.same_as(self.segment.command)
        segment = self.segment if running else self._segment(command)
        return bool(np.isfinite(segment.role_targets(self.k, self.k + n_steps)).all())

    def fit_command(self, base: np.ndarray, proposed: np.ndarray, plan: MotionPlan, n_steps: int) -> tuple[CPGCommand, CommandFit]:
        """The command closest to ``proposed`` on the segment from ``base`` that stays inside the
        workspace for ``n_steps`` steps (see the module docstring for the fallbacks)."""
        base, proposed = np.asarray(base, float), np.asarray(proposed, float)
        command = CPGCommand(proposed, plan)
        if self.feasible(command, n_steps):
            return command, CommandFit(1.0, 1.0, None)
        delta = proposed - base
        if self.feasible(CPGCommand(base, plan), n_steps):
            lo, hi = 0.0, 1.0  # lo feasible, hi not
            for _ in range(N_BISECTION):
                mid = (lo + hi) / 2.0
                lo, hi = (mid, hi) if self.feasible(CPGCommand(base + mid * delta, plan), n_steps) else (lo, mid)
            return CPGCommand(base + lo * delta, plan), CommandFit(lo, 1.0, "base" if lo == 0.0 else None)

        def tilted(scale: float) -> np.ndarray:
            p = base.copy()
            p[1] *= scale  # psi_amp
            p[4] *= scale  # psi_0
            return p

        if self.feasible(CPGCommand(tilted(0.0), plan), n_steps):
            lo, hi = 0.0, 1.0
            for _ in range(N_BISECTION):
                mid = (lo + hi) / 2.0
                lo, hi = (mid, hi) if self.feasible(CPGCommand(tilted(mid), plan), n_steps) else (lo, mid)
            return CPGCommand(tilted(lo), plan), CommandFit(0.0, lo, "inclination")
        return CPGCommand(base, plan, rest=True), CommandFit(0.0, 0.0, "rest")

    def set_command(self, command: CPGCommand) -> None:
        """Run ``command`` from now on; the servo targets blend into it over the transition."""
        if command.same_as(self.segment.command if self.segment is not None else None):
            return
        new = self._segment(command)
        if self.segment is not None and self.transition_steps > 0:
            self.previous, self.blend_start, self.blend_end = self.segment, self.k, self.k + self.transition_steps
        else:
            self.previous = None
        self.segment = new

    # --- one period --------------------------------------------------------------------------------
    def run(self, n_ticks: int, frame_callback: Callable[[mujoco.MjData], None] | None = None,
            frame_rate: float = 30.0, record_controls: bool = False) -> PeriodRecord:
        """Run ``n_ticks`` control ticks of the current command."""
        if self.segment is None:
            raise RuntimeError("set_command before run")
        sim, seg = self.sim, self.segment
        m, d = sim.model, sim.data
        spt, k0 = self.steps_per_tick, self.k
        n_steps = n_ticks * spt
        targets = seg.role_targets(k0, k0 + n_steps)
        n_blend = 0
        if self.previous is not None and self.blend_end > k0:
            n_blend = min(self.blend_end, k0 + n_steps) - k0
            old_targets = hold_last_finite(self.previous.role_targets(k0, k0 + n_blend))
            weight = smoothstep((np.arange(k0, k0 + n_blend) - self.blend_start + 1) / self.transition_steps)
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
            controls, roles = seg.module_targets(targets[first:last], centre[:2], yaw)
            active[tick] = roles != REST
            if first < n_blend:
                upto = min(last, n_blend)
                old, _ = self.previous.module_targets(old_targets[first:upto], centre[:2], yaw)
                w = weight[first:upto, None, None]
                new = controls[:upto - first]
                controls[:upto - first] = np.where(np.isfinite(old), old + w * (new - old), new)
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
        self.k = k0 + n_steps
        if self.previous is not None and self.k >= self.blend_end:
            self.previous = None
        end_pos, end_quat = sim.object_pose()
        tick_pos[n_ticks], tick_yaw[n_ticks] = end_pos, yaw_of(end_quat)
        health = TrialHealth.measure(np.vstack([start_pos, pos]), np.vstack([start_quat, quat]), self.start_pos[2],
                                     self.dt, constraints, warning_problem(warnings_before, warning_counts(d)),
                                     self.settle_problem)
        return PeriodRecord(pos, quat, start_pos, start_quat, tick_pos, tick_yaw, active, health, n_steps * self.dt,
                            controls_log)


def residual_params(base: np.ndarray, residual: np.ndarray, scale: float) -> np.ndarray:
    """``base`` moved by ``residual`` (8,) in [-1, 1] times ``scale`` of each parameter's Table I width,
    clipped onto Table I with sigma kept in the base set's interval (its sign sets the direction rule)."""
    low, high = parameter_bounds(sigma_sign(base))
    width = np.array(parameter_bounds(None)[1]) - np.array(parameter_bounds(None)[0])
    width[5] = math.pi  # sigma's interval
    return np.clip(np.asarray(base, float) + np.asarray(residual, float) * scale * width, low, high)


def sigma_sign(params: np.ndarray) -> int:
    """+1 if sigma lies in [0, pi], -1 if in (pi, 2 pi]."""
    return +1 if float(np.asarray(params, float)[5]) <= math.pi else -1
