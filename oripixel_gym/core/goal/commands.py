"""How the goal envs' CPG commands run: the command logic on a clock of fixed steps ``dt`` (the
simulator's physics step, or the hardware's control tick), shared by simulation and hardware.

* **Phase integration** (:class:`Segment`): each command (:class:`CPGCommand`, a CPG parameter
  set under a motion plan) runs on its own clock anchored where it started,
  ``phase = anchor_phase + 2 pi f (k - anchor_step) dt``, and a new command is anchored at the
  phase the old one had reached, so a change of frequency never jumps the oscillator. A command
  equal to the running one changes nothing (its clock keeps running), so a constant command
  reproduces ``OriPixel-v0``'s open-loop trial step for step.
* **No servo jumps** (:class:`PeriodTargets`): after a change the servo targets blend from the old
  command's (still running on its own clock; where it leaves the workspace it holds its last
  target, :func:`hold_last_finite`) to the new one's over the transition (a :func:`smoothstep`).
* **Amplitude** (:attr:`CPGCommand.amplitude`): a command may move every role's leg angles towards the
  rest pose, down to standing still; a change of amplitude is a new command like any other, so it is
  blended in over the transition from the phase reached.
* **IK workspace** (:meth:`CommandSchedule.fit_command`): a command that leaves the workspace at
  any step of the period is pulled back towards the base set (bisection on the residual), then
  the base set's inclination is scaled down, and as a last resort the modules hold the rest pose;
  what was done is a :class:`CommandFit`, nothing raises.

:class:`CommandSchedule` holds the running command and the one it blends from.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .. import constants as C
from ..controller import REST, CPGController, SurfaceLayout, module_targets
from ..cpg import CPGParams, cpg_height_inclination, group_phases
from ..kinematics import canfield_ik
from ..objects import SurfaceObject
from ..tasks import NO_ROLE, MotionPlan, Task, TranslationPlan, TwistPlan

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
    """A CPG parameter set (8,) under a motion plan; ``rest``: every module holds the rest pose instead;
    ``amplitude`` in [0, 1]: every role's leg angles moved towards the rest pose to this fraction of the
    CPG's swing about it (0: stand still at rest, 1: the CPG)."""

    params: np.ndarray
    plan: MotionPlan
    rest: bool = False
    amplitude: float = 1.0

    def same_as(self, other: "CPGCommand | None") -> bool:
        return (other is not None and self.rest == other.rest and np.array_equal(self.params, other.params)
                and plan_key(self.plan) == plan_key(other.plan) and self.amplitude == other.amplitude)


@dataclass(frozen=True)
class CommandFit:
    """How a proposed command was fitted into the IK workspace (``info`` of the goal envs)."""

    residual_fraction: float  # 1: the proposed residual as asked; less: pulled back towards the base set
    inclination_scale: float  # 1 unless the base set itself left the workspace under this plan
    fallback: str | None  # None, "base" (residual dropped), "inclination" or "rest"

    @property
    def clipped(self) -> bool:
        return self.residual_fraction < 1.0 or self.fallback is not None


class RoleAssignment:
    """``plan.assign_roles`` of the modules of ``layout`` for the object's centre, bit for bit, at a fraction of
    its cost per control tick.

    A plan that does not look at the centre (:class:`~oripixel_gym.core.tasks.TranslationPlan`, a
    :class:`~oripixel_gym.core.tasks.TwistPlan` without rotation) is asked once, any plan but a twisting one at
    every call. A twisting plan's rule (every module the role of its group nearest in angle to its push, no
    tangent inside ``dead_band``, at rest below ``min_drive``) is computed here from the plan's constants in a
    few array operations, and the plan's own :meth:`~oripixel_gym.core.tasks.TwistPlan.assign_roles` decides
    instead wherever a module lies within :data:`ROLE_ROUNDING` of a decision (its distance from the centre
    at ``dead_band``, its push's length at ``min_drive``, the gaps to its two nearest roles equal): both
    computations agree to rounding errors far below that. After such a computation it keeps how far the
    centre may move before any role can change (:meth:`_free_move`); a centre that moved less has the same
    roles.
    """

    def __init__(self, plan: MotionPlan, layout: SurfaceLayout):
        self.plan, self.layout = plan, layout
        self._fixed: np.ndarray | None = None  # the roles of a plan that does not look at the centre
        self._twist: tuple | None = None  # a twisting plan's constants, made at the first call
        self._xy = (math.nan, math.nan)  # m, the centre of the last computation
        self._roles = np.empty(0, int)
        self._free = 0.0  # m

    def __call__(self, centre_xy: np.ndarray) -> np.ndarray:
        """Role index (M,) of every module (``NO_ROLE``: at rest) for the object at ``centre_xy`` [m] (do not
        modify)."""
        plan = self.plan
        if self._fixed is not None:
            return self._fixed
        if math.hypot(centre_xy[0] - self._xy[0], centre_xy[1] - self._xy[1]) < self._free:
            return self._roles
        if type(plan) is TranslationPlan or (type(plan) is TwistPlan and plan.rotation == 0.0):
            self._fixed = plan.assign_roles(self.layout.grid_index, self.layout.module_xy, centre_xy)
            return self._fixed
        if type(plan) is not TwistPlan:
            return plan.assign_roles(self.layout.grid_index, self.layout.module_xy, centre_xy)
        if self._twist is None:
            self._twist = self._twist_constants()
        z, push, role_angles, other_group, has_role = self._twist
        r = z - complex(centre_xy[0], centre_xy[1])
        dist = np.abs(r)
        turn = plan.rotation / np.maximum(dist, 1e-12)
        turn[dist < plan.dead_band] = 0.0
        d = push + r * 1j * turn
        length = np.abs(d)
        off = np.abs(np.arctan2(d.imag, d.real)[:, None] - role_angles)
        gap = np.minimum(off, TWO_PI - off) + other_group
        drive = length >= plan.min_drive
        separation = np.full(len(z), math.inf)
        if len(role_angles) > 1:
            nearest = np.partition(gap, 1, axis=1)
            separation = nearest[:, 1] - nearest[:, 0]
        sure = ((np.abs(dist - plan.dead_band) > ROLE_ROUNDING) & (np.abs(length - plan.min_drive) > ROLE_ROUNDING)
                & ((separation > ROLE_ROUNDING) | ~drive))
        self._xy = (float(centre_xy[0]), float(centre_xy[1]))
        if np.count_nonzero(sure) < len(sure):
            self._roles, self._free = plan.assign_roles(self.layout.grid_index, self.layout.module_xy, centre_xy), 0.0
        else:
            self._roles = np.where(drive & has_role, gap.argmin(axis=1), NO_ROLE)
            self._free = self._free_move(dist, length, drive, separation)
        return self._roles

    def _free_move(self, dist: np.ndarray, length: np.ndarray, drive: np.ndarray, separation: np.ndarray) -> float:
        """How far [m] the centre may move while every module keeps its role, from each module's distance to the
        centre (M,) [m], its push's length (M,), whether it drives (M,) and the separation (M,) [rad] of the gaps
        to its two nearest roles (all more than :data:`ROLE_ROUNDING` from a decision).

        With the centre moved by m, a module at distance r stays on its side of ``dead_band`` while m < |r -
        dead_band|. Outside it the direction to the centre turns by beta <= asin(m / r), the unit tangent moves
        by 2 sin(beta / 2) and the push by e <= |rotation| 2 sin(beta / 2) (inside, the push is fixed). Whether
        the module drives holds while e < ||d| - min_drive|; the push's direction turns by at most asin(e / |d|)
        and each gap to a role by no more, so the nearest role holds while that is below half the separation:
        e < |d| sin(separation / 2). Every margin is cut by :data:`ROLE_ROUNDING`.
        """
        plan = self.plan
        margin = np.abs(length - plan.min_drive) - ROLE_ROUNDING
        margin = np.where(drive, np.minimum(margin, length * np.sin(np.minimum(separation - ROLE_ROUNDING, math.pi) / 2.0)),
                          margin)
        beta = 2.0 * np.arcsin(np.minimum(margin / (2.0 * abs(plan.rotation)), 1.0))
        move = np.where(dist >= plan.dead_band, dist * np.sin(np.minimum(beta, math.pi / 2.0)), math.inf)
        least = float(np.minimum(move, np.abs(dist - plan.dead_band) - ROLE_ROUNDING).min())
        return least if least > 0.0 else 0.0

    def _twist_constants(self) -> tuple:
        """The modules' centres as complex numbers [m], the translation part of every push (complex), the role
        angles [rad], a penalty [rad] (M, n_roles) that puts every role of another group than the module's
        behind its own group's (0 for its group's, 4 pi for the others) and whether its group has a role (M,)."""
        plan, layout = self.plan, self.layout
        z = layout.module_xy[:, 0] + 1j * layout.module_xy[:, 1]
        share = 1.0 - abs(plan.rotation)
        push = complex(share * math.cos(plan.direction), share * math.sin(plan.direction))
        groups = layout.grid_index.sum(axis=1) % 2
        same = np.array([role.group for role in plan.roles])[None, :] == groups[:, None]
        return z, push, np.asarray(plan.role_angles, float), np.where(same, 0.0, 4.0 * math.pi), same.any(axis=1)


ROLE_ROUNDING = 1e-9  # m, rad and push lengths: far above the rounding errors of either computation


class Segment:
    """One command running from step ``anchor_step`` (steps of ``dt`` [s]) at CPG phase ``anchor_phase`` [rad]."""

    def __init__(self, command: CPGCommand, controller: CPGController, anchor_step: int, anchor_phase: float, dt: float):
        self.command, self.controller = command, controller
        self.anchor_step, self.anchor_phase, self.dt = int(anchor_step), float(anchor_phase), dt
        self.f = CPGParams.from_vector(command.params).f
        roles = command.plan.roles
        self._group_phase = group_phases(command.params, roles) + self.anchor_phase
        self._azimuth = np.array([r.azimuth for r in roles])
        self._last_targets: tuple[int, int, np.ndarray] | None = None  # the workspace check's, for the period
        self.roles = RoleAssignment(command.plan, controller.layout)
        # the last activation and plan roles asked for, and the module roles made of them
        self._module_roles: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    def phase(self, k: int) -> float:
        """Group-0 phase [rad] (not wrapped) at step ``k``."""
        return self.anchor_phase + TWO_PI * self.f * (k - self.anchor_step) * self.dt

    def role_targets(self, k0: int, k1: int) -> np.ndarray:
        """Leg angles (k1 - k0, n_roles, 3) [rad] of every role at steps k0 .. k1 - 1 (NaN outside the
        workspace; the same array for the same steps asked twice in a row: do not modify)."""
        if self._last_targets is not None and self._last_targets[:2] == (k0, k1):
            return self._last_targets[2]
        if self.command.rest:
            theta = np.full((k1 - k0, len(self._azimuth), 3), C.SETTLE_LEG_ANGLE)
        else:
            t = np.arange(k0 - self.anchor_step, k1 - self.anchor_step) * self.dt
            height, inclination = cpg_height_inclination(self.command.params, t, self._group_phase)
            theta, _ = canfield_ik(height, inclination, self._azimuth)
            if self.command.amplitude != 1.0:
                theta = C.SETTLE_LEG_ANGLE + self.command.amplitude * (theta - C.SETTLE_LEG_ANGLE)
        self._last_targets = (k0, k1, theta)
        return theta

    def module_targets(self, targets: np.ndarray, centre_xy: np.ndarray, yaw: float) -> tuple[np.ndarray, np.ndarray]:
        """Leg angles (n, M, 3) of every module for role targets (n, n_roles, 3) and this object pose,
        and the modules' roles (M,) (:data:`REST` where inactive)."""
        n_modules = self.controller.layout.n_modules
        if self.command.rest:
            return np.full((len(targets), n_modules, 3), C.SETTLE_LEG_ANGLE), np.full(n_modules, REST)
        active, plan_roles = self.controller.activation(centre_xy, yaw), self.roles(centre_xy)
        last = self._module_roles
        if last is None or last[0] is not active or last[1] is not plan_roles:  # either one computed anew
            last = self._module_roles = (active, plan_roles, np.where(active, plan_roles, REST))
        return module_targets(targets, last[2]), last[2]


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


@dataclass(frozen=True)
class PeriodTargets:
    """The role targets of one period from step ``k0``: the running command's, and the old command's
    with the blend weights over the first ``len(weight)`` steps (the rest of the transition)."""

    k0: int
    segment: Segment
    targets: np.ndarray  # (n_steps, n_roles, 3) rad
    previous: Segment | None
    old_targets: np.ndarray | None  # (n_blend, n_old_roles, 3) rad
    weight: np.ndarray  # (n_blend,) of the new command

    def module_targets(self, first: int, last: int, centre_xy: np.ndarray, yaw: float) -> tuple[np.ndarray, np.ndarray]:
        """Leg angles (last - first, M, 3) [rad] of every module at the period's steps ``first`` .. ``last - 1``
        for the object at ``centre_xy`` [m], ``yaw`` [rad] (one activation for them all), and the roles (M,)."""
        controls, roles = self.segment.module_targets(self.targets[first:last], centre_xy, yaw)
        n_blend = len(self.weight)
        if first < n_blend:
            upto = min(last, n_blend)
            old, _ = self.previous.module_targets(self.old_targets[first:upto], centre_xy, yaw)
            w = self.weight[first:upto, None, None]
            new = controls[:upto - first]
            controls[:upto - first] = np.where(np.isfinite(old), old + w * (new - old), new)
        return controls, roles


class CommandSchedule:
    """The running CPG command on a clock of steps of ``dt`` [s], and the one it blends from.

    ``layout``: where the modules are; :meth:`begin` names the episode's object (its footprint
    sets the activation).
    """

    def __init__(self, layout: SurfaceLayout, dt: float, transition: float):
        self.layout, self.dt = layout, float(dt)
        self.transition_steps = int(round(transition / dt))
        self.obj: SurfaceObject | None = None
        self.begin(None)

    @property
    def time(self) -> float:
        """CPG time [s] since the episode started."""
        return self.k * self.dt

    def phase(self) -> float:
        """The running command's group-0 phase [rad] now (0 before the first command)."""
        return 0.0 if self.segment is None else self.segment.phase(self.k)

    def begin(self, obj: SurfaceObject | None) -> None:
        """Start an episode with ``obj`` on the surface: no command, step 0."""
        self.obj = obj
        self.k, self.segment, self.previous = 0, None, None
        self.blend_start = self.blend_end = 0
        self._feasible: tuple[Segment | None, Segment] | None = None  # (running then, segment) last found feasible

    def _segment(self, command: CPGCommand) -> Segment:
        if self._feasible is not None:  # the segment the workspace check built for this command, now
            running, segment = self._feasible
            if running is self.segment and segment.anchor_step == self.k and command.same_as(segment.command):
                return segment
        task = Task("closed-loop", command.plan, None, 0)
        controller = CPGController(command.params, task, self.layout, self.obj)
        phase = 0.0 if self.segment is None else self.segment.phase(self.k) % TWO_PI
        return Segment(command, controller, self.k, phase, self.dt)

    def feasible(self, command: CPGCommand, n_steps: int) -> bool:
        """True if every role's targets stay inside the IK workspace over the next ``n_steps`` steps."""
        running = self.segment is not None and command.same_as(self.segment.command)
        segment = self.segment if running else self._segment(command)
        ok = bool(np.isfinite(segment.role_targets(self.k, self.k + n_steps)).all())
        if ok and not running:
            self._feasible = (self.segment, segment)
        return ok

    def fit_command(self, base: np.ndarray, proposed: np.ndarray, plan: MotionPlan, n_steps: int,
                    amplitude: float = 1.0) -> tuple[CPGCommand, CommandFit]:
        """The command closest to ``proposed`` on the segment from ``base`` that stays inside the
        workspace for ``n_steps`` steps (see the module docstring for the fallbacks), at ``amplitude``
        (:class:`CPGCommand`; a scaled swing is inside the workspace where the CPG's is)."""
        base, proposed = np.asarray(base, float), np.asarray(proposed, float)
        command = CPGCommand(proposed, plan, amplitude=amplitude)
        if self.feasible(command, n_steps):
            return command, CommandFit(1.0, 1.0, None)
        delta = proposed - base
        if self.feasible(CPGCommand(base, plan, amplitude=amplitude), n_steps):
            lo = self._bisect(lambda x: CPGCommand(base + x * delta, plan, amplitude=amplitude), n_steps)
            return (CPGCommand(base + lo * delta, plan, amplitude=amplitude),
                    CommandFit(lo, 1.0, "base" if lo == 0.0 else None))

        def tilted(scale: float) -> CPGCommand:
            p = base.copy()
            p[1] *= scale  # psi_amp
            p[4] *= scale  # psi_0
            return CPGCommand(p, plan, amplitude=amplitude)

        if self.feasible(tilted(0.0), n_steps):
            lo = self._bisect(tilted, n_steps)
            return tilted(lo), CommandFit(0.0, lo, "inclination")
        return CPGCommand(base, plan, rest=True, amplitude=amplitude), CommandFit(0.0, 0.0, "rest")

    def _bisect(self, command_at: Callable[[float], CPGCommand], n_steps: int) -> float:
        """The largest x in [0, 1] found in :data:`N_BISECTION` halvings with ``command_at(x)`` feasible
        (``command_at(0)`` is)."""
        lo, hi = 0.0, 1.0
        for _ in range(N_BISECTION):
            mid = (lo + hi) / 2.0
            lo, hi = (mid, hi) if self.feasible(command_at(mid), n_steps) else (lo, mid)
        return lo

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

    def period_targets(self, n_steps: int) -> PeriodTargets:
        """The role targets of the next ``n_steps`` steps (see :class:`PeriodTargets`)."""
        if self.segment is None:
            raise RuntimeError("set_command before running a period")
        k0 = self.k
        targets = self.segment.role_targets(k0, k0 + n_steps)
        old_targets, weight = None, np.empty(0)
        if self.previous is not None and self.blend_end > k0:
            n_blend = min(self.blend_end, k0 + n_steps) - k0
            old_targets = hold_last_finite(self.previous.role_targets(k0, k0 + n_blend))
            weight = smoothstep((np.arange(k0, k0 + n_blend) - self.blend_start + 1) / self.transition_steps)
        return PeriodTargets(k0, self.segment, targets, self.previous, old_targets, weight)

    def advance(self, n_steps: int) -> None:
        """The clock ``n_steps`` steps on (a period has run); a finished blend is dropped."""
        self.k += n_steps
        if self.previous is not None and self.k >= self.blend_end:
            self.previous = None
