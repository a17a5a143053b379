"""The goal task of ``OriPixelGoal-v0`` and ``OriPixelRealGoal-v0``, in one place for simulation and hardware.

Nothing here imports the MuJoCo simulator; both envs measure the object's pose their own way
(physics steps, or the streamed poses at the control ticks) and hand it to:

* :class:`GoalTask`: the spaces, the goal draw, the observation vector, the plan and CPG
  parameters an action asks for, the success test and the reward terms;
* :class:`CommandSchedule`: the CPG command logic on a clock of fixed steps ``dt`` (the
  simulator's physics step, or the hardware's control tick). Each command is a
  :class:`Segment` anchored at the phase the old one had reached (a change of frequency never
  jumps the oscillator); after a change the servo targets blend from the old command's to the
  new one's over the transition (a smoothstep; where the old one leaves the workspace it holds
  its last target); :meth:`CommandSchedule.fit_command` pulls a command that leaves the IK
  workspace at any step of the period back towards the base set (bisection on the residual),
  then scales the base set's inclination down, and as a last resort holds the rest pose;
* :func:`run_goal_episode`: one episode of a policy on either env, as arrays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import constants as C
from .config import GOAL_SETTINGS, GoalConfig, SurfaceConfig, field_names, validate_start_xy
from .controller import REST, CPGController, SurfaceLayout, module_targets
from .cpg import PARAM_NAMES, CPGParams, cpg_height_inclination, parameter_bounds
from .geometry import quat_to_rpy
from .kinematics import canfield_ik
from .objects import SurfaceObject
from .tasks import MotionPlan, Task, TranslationPlan, TwistPlan, make_task

ACTION_NAMES = tuple(f"residual_{name}" for name in PARAM_NAMES) + ("direction", "rotation")
OBSERVATION_NAMES = ("goal_dx", "goal_dy", "yaw_error_sin", "yaw_error_cos", "velocity_x", "velocity_y",
                     "yaw_rate", "object_x", "object_y", "phase_sin", "phase_cos", "size_x", "size_y",
                     "size_z", "mass", "friction")
GOAL_OPTIONS = ("goal_xy", "goal_yaw")  # reset options that set the goal
MAX_SPEED = 1.0  # m/s, observation bound (the health limit of the object's speed)
MAX_YAW_RATE = 10.0  # rad/s, observation bound
TWO_PI = 2.0 * math.pi
N_BISECTION = 8  # halvings of the residual (and of the inclination) when a command leaves the workspace


def wrap_angle(angle: float) -> float:
    """``angle`` [rad] wrapped into (-pi, pi]."""
    return float(np.angle(np.exp(1j * angle)))


# --- CPG parameters of an action ----------------------------------------------------------------------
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


# --- the goal task ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class PeriodMotion:
    """The object's motion over one decision period, however it was measured.

    ``tick_xy`` / ``tick_yaw`` hold the pose at every control tick of the period and at its end;
    ``pos`` / ``quat`` every pose sample of the period (after every physics step, or the streamed
    poses), the last one at its end.
    """

    start_xy: np.ndarray  # (2,) m, at the period's start
    start_yaw: float  # rad
    tick_xy: np.ndarray  # (n_ticks + 1, 2) m
    tick_yaw: np.ndarray  # (n_ticks + 1,) rad
    pos: np.ndarray  # (n, 3) m
    quat: np.ndarray  # (n, 4)
    duration: float  # s

    def velocity(self) -> np.ndarray:
        """vx, vy [m/s] and yaw rate [rad/s] over the period."""
        yaws = np.unwrap(np.concatenate([[self.start_yaw], self.tick_yaw]))
        return np.array([*((self.pos[-1, :2] - self.start_xy) / self.duration), (yaws[-1] - yaws[0]) / self.duration])


class GoalTask:
    """The goal of one env and what actions and the object's motion mean for it.

    ``fixed_task`` (a task name of ``OriPixel-v0``, or None): drive that task's plan; its sigma
    interval must be the base set's.
    """

    def __init__(self, goal_config: GoalConfig, surface: SurfaceConfig):
        self.config, self.surface = goal_config, surface
        self.base_params = goal_config.params
        self.sigma_sign = sigma_sign(self.base_params)
        self.fixed_task = None
        if goal_config.fixed_task is not None:
            self.fixed_task = make_task(goal_config.fixed_task)
            if self.fixed_task.sigma_sign != self.sigma_sign:
                raise ValueError(f"base_params has sigma = {self.base_params[5]:.4g} rad, outside the interval task "
                                 f"{self.fixed_task.name} drives with (oripixel_gym.PUBLISHED_TASK names the task of "
                                 f"each published set)")
        self.action_space, self.observation_space = goal_spaces(surface)
        self.goal_xy = surface.extent / 2.0
        self.goal_yaw = 0.0

    # --- goal ---------------------------------------------------------------------------------------
    def draw_goal(self, rng: np.random.Generator, start_xy: tuple[float, float], start_yaw: float,
                  options: dict[str, Any]) -> None:
        """Set the goal from three draws of ``rng`` (distance, direction, yaw) around the start, or
        from the reset ``options`` ``goal_xy`` / ``goal_yaw``."""
        u = rng.random(3)  # always three draws: distance, direction, yaw
        g = self.config
        distance = g.goal_distance_range[0] + u[0] * (g.goal_distance_range[1] - g.goal_distance_range[0])
        yaw_offset = g.goal_yaw_range[0] + u[2] * (g.goal_yaw_range[1] - g.goal_yaw_range[0])
        angle = -math.pi + 2.0 * math.pi * u[1]
        task = self.fixed_task
        if task is not None and task.is_rotation:
            distance, yaw_offset = 0.0, task.rotation_sense * abs(yaw_offset)
        elif task is not None:
            angle = math.atan2(task.direction[1], task.direction[0])
        goal = np.asarray(start_xy) + distance * np.array([math.cos(angle), math.sin(angle)])
        self.goal_xy = np.clip(goal, 0.0, self.surface.extent)
        self.goal_yaw = wrap_angle(start_yaw + yaw_offset)
        if "goal_xy" in options:
            self.goal_xy = np.array(validate_start_xy(options["goal_xy"], self.surface))
        if "goal_yaw" in options:
            value = float(options["goal_yaw"])
            if not math.isfinite(value):
                raise ValueError(f"goal_yaw must be a finite angle in rad, got {options['goal_yaw']!r}")
            self.goal_yaw = wrap_angle(value)

    def errors(self, xy: np.ndarray, yaw: float) -> tuple[float, float]:
        """Distance [m] to the goal and yaw error [rad] (goal - object, wrapped)."""
        return float(np.hypot(*(self.goal_xy - xy[:2]))), wrap_angle(self.goal_yaw - yaw)

    def goal_info(self, xy: np.ndarray, yaw: float) -> dict[str, Any]:
        distance, error = self.errors(xy, yaw)
        return {"distance": distance, "yaw_error": error, "object_xy": (float(xy[0]), float(xy[1])),
                "object_yaw": float(yaw), "goal_xy": (float(self.goal_xy[0]), float(self.goal_xy[1])),
                "goal_yaw": float(self.goal_yaw)}

    def observation(self, xy: np.ndarray, yaw: float, velocity: np.ndarray, phase: float, obj: SurfaceObject,
                    friction: float) -> np.ndarray:
        """The 16 observation entries (:data:`OBSERVATION_NAMES`), clipped into the space."""
        error = wrap_angle(self.goal_yaw - yaw)
        centre = self.surface.extent / 2.0
        obs = np.array([*(self.goal_xy - xy[:2]), math.sin(error), math.cos(error), *velocity,
                        *(xy[:2] - centre), math.sin(phase), math.cos(phase), *obj.footprint_xy, obj.height,
                        obj.mass, friction])
        obs = np.nan_to_num(obs, nan=0.0, posinf=0.0, neginf=0.0)
        return np.clip(obs, self.observation_space.low, self.observation_space.high).astype(np.float32)

    # --- what an action asks for ----------------------------------------------------------------------
    def proposed_params(self, action: np.ndarray) -> np.ndarray:
        """The CPG parameters (8,) of a normalised action's residual."""
        return residual_params(self.base_params, action[:8], self.config.residual_scale)

    def period(self, params: np.ndarray) -> float:
        """The decision period [s]: ``decision_period``, or one cycle at ``params``' frequency."""
        d = self.config.decision_period
        return d if d is not None else 1.0 / CPGParams.from_vector(params).f

    def plan(self, action: np.ndarray, layout: SurfaceLayout, centre_xy: np.ndarray
             ) -> tuple[MotionPlan, float | None, float]:
        """The motion plan, direction [rad] (None with ``fixed_task``) and rotation a normalised action asks for."""
        if self.fixed_task is not None:
            return self.fixed_task.plan, None, 0.0
        direction, rotation = math.pi * float(action[8]), float(action[9])
        plan = TwistPlan(direction, rotation, self.sigma_sign, layout.grid_index, layout.module_xy, centre_xy)
        return plan, direction, rotation

    # --- scoring ------------------------------------------------------------------------------------
    def success(self, motion: PeriodMotion) -> bool:
        """Within ``success_distance`` and ``success_yaw`` of the goal at every tick of the period and at its end."""
        g = self.config
        inside = [(np.hypot(*(self.goal_xy - p[:2])) <= g.success_distance) and
                  abs(wrap_angle(self.goal_yaw - y)) <= g.success_yaw for p, y in zip(motion.tick_xy, motion.tick_yaw)]
        return all(inside)

    def reward_terms(self, before: tuple[float, float], after: tuple[float, float], motion: PeriodMotion,
                     start_z: float, success: bool, failed: bool, unhealthy: bool) -> dict[str, float]:
        """The reward's terms: progress of (distance [m], yaw error [rad]) from ``before`` to ``after``,
        smoothness over ``motion`` (``start_z`` [m]: the episode's start height), success, failure
        (``failed``: left the surface or unhealthy; ``unhealthy`` zeroes every other term)."""
        g = self.config
        (d_before, e_before), (d_after, e_after) = before, after
        rpy = quat_to_rpy(motion.quat)
        terms = {
            "position_progress": g.position_weight * (d_before - d_after),
            "yaw_progress": g.yaw_weight * (abs(e_before) - abs(e_after)),
            "tilt": -g.tilt_weight * float(np.abs(rpy[:, 0]).max() + np.abs(rpy[:, 1]).max()),
            "z": -g.z_weight * float(np.abs(motion.pos[:, 2] - start_z).max()),
            "success": g.success_reward if success else 0.0,
            "failure": -g.failure_penalty if failed else 0.0,
        }
        if unhealthy:
            terms = {name: (value if name == "failure" else 0.0) for name, value in terms.items()}
        return terms


class GoalOfTask:
    """``goal_xy`` and ``goal_yaw`` of an env that keeps its :class:`GoalTask` in ``self.task``."""

    task: GoalTask

    @property
    def goal_xy(self) -> np.ndarray:
        """The goal's centre x, y [m]."""
        return self.task.goal_xy

    @property
    def goal_yaw(self) -> float:
        """The goal's yaw [rad]."""
        return self.task.goal_yaw


def goal_arguments(kwargs: dict[str, Any], env_id: str, parts: tuple[str, ...], excluded: tuple[str, ...]
                   ) -> tuple[GoalConfig, dict[str, Any]]:
    """``kwargs`` split into the goal env's own settings (a :class:`GoalConfig`) and the rest; a
    ``TypeError`` naming ``env_id`` and its arguments (the settings of ``parts`` but ``excluded``)
    for any other name."""
    goal_kwargs = {name: value for name, value in kwargs.items() if name in GOAL_SETTINGS}
    rest = {name: value for name, value in kwargs.items() if name not in GOAL_SETTINGS}
    rejected = sorted(set(rest) & set(excluded))
    allowed = sorted(set(GOAL_SETTINGS) | {n for part in parts for n in field_names(part)} - set(excluded))
    unknown = sorted(set(rest) - set(allowed) - set(rejected))
    if rejected or unknown:
        raise TypeError(f"unknown argument(s) {rejected + unknown} for {env_id}; the arguments are {allowed}")
    return GoalConfig(**goal_kwargs), rest


def goal_spaces(surface: SurfaceConfig) -> tuple[spaces.Box, spaces.Box]:
    """The action space ``Box(-1, 1, (10,))`` and the observation space ``Box(16,)`` of a goal env on ``surface``."""
    action_space = spaces.Box(-1.0, 1.0, (len(ACTION_NAMES),), np.float32)
    span = float(max(surface.extent)) + 1.0
    high = np.array([span, span, 1, 1, MAX_SPEED, MAX_SPEED, MAX_YAW_RATE, span, span, 1, 1, 5, 5, 5, 100, 10],
                    np.float32)
    low = np.array([-span, -span, -1, -1, -MAX_SPEED, -MAX_SPEED, -MAX_YAW_RATE, -span, -span, -1, -1, 0, 0, 0, 0, 0],
                   np.float32)
    return action_space, spaces.Box(low, high, dtype=np.float32)


# --- CPG commands ---------------------------------------------------------------------------------------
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
    """How a proposed command was fitted into the IK workspace (``info`` of the goal envs)."""

    residual_fraction: float  # 1: the proposed residual as asked; less: pulled back towards the base set
    inclination_scale: float  # 1 unless the base set itself left the workspace under this plan
    fallback: str | None  # None, "base" (residual dropped), "inclination" or "rest"

    @property
    def clipped(self) -> bool:
        return self.residual_fraction < 1.0 or self.fallback is not None


class Segment:
    """One command running from step ``anchor_step`` (steps of ``dt`` [s]) at CPG phase ``anchor_phase`` [rad]."""

    def __init__(self, command: CPGCommand, controller: CPGController, anchor_step: int, anchor_phase: float, dt: float):
        self.command, self.controller = command, controller
        self.anchor_step, self.anchor_phase, self.dt = int(anchor_step), float(anchor_phase), dt
        p = CPGParams.from_vector(command.params)
        self.f = p.f
        roles = command.plan.roles
        self._group_phase = np.array([0.0 if r.group == 0 else p.phi for r in roles]) + self.anchor_phase
        self._azimuth = np.array([r.azimuth for r in roles])

    def phase(self, k: int) -> float:
        """Group-0 phase [rad] (not wrapped) at step ``k``."""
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

    def _segment(self, command: CPGCommand) -> Segment:
        task = Task("closed-loop", command.plan, None, 0)
        controller = CPGController(command.params, task, self.layout, self.obj)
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
            lo = self._bisect(lambda x: CPGCommand(base + x * delta, plan), n_steps)
            return CPGCommand(base + lo * delta, plan), CommandFit(lo, 1.0, "base" if lo == 0.0 else None)

        def tilted(scale: float) -> CPGCommand:
            p = base.copy()
            p[1] *= scale  # psi_amp
            p[4] *= scale  # psi_0
            return CPGCommand(p, plan)

        if self.feasible(tilted(0.0), n_steps):
            lo = self._bisect(tilted, n_steps)
            return tilted(lo), CommandFit(0.0, lo, "inclination")
        return CPGCommand(base, plan, rest=True), CommandFit(0.0, 0.0, "rest")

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


# --- one episode --------------------------------------------------------------------------------------
Policy = Callable[[np.ndarray], "np.ndarray | None"]  # None: stop the episode here (a controller that is done)


def run_goal_episode(env: gym.Env, policy: Policy, seed: int | None = None, options: dict[str, Any] | None = None,
                     max_steps: int | None = None) -> dict[str, Any]:
    """One episode of ``policy(obs) -> action`` on a goal env (``OriPixelGoal-v0`` or ``OriPixelRealGoal-v0``).

    Returns arrays over the decisions: ``obs`` (n + 1, 16), ``action`` (n, 10), ``reward`` (n,),
    ``object_xy`` (n + 1, 2) [m], ``object_yaw`` (n + 1,) [rad], ``distance`` (n + 1,) [m] and
    ``time`` (n + 1,) [s of CPG], the reset's first; ``goal_xy``, ``goal_yaw``, ``start_xy``,
    ``start_yaw``, ``terminated``, ``truncated``, ``is_success``, ``stopped``; ``infos`` (every
    step's ``info``) and ``reset_info``. Stops at termination, truncation, after ``max_steps``
    decisions, or when the policy returns None (``stopped``).
    """
    obs, reset_info = env.reset(seed=seed, options=options)
    observations, actions, rewards, infos = [obs], [], [], []
    terminated = truncated = stopped = False
    while not (terminated or truncated) and (max_steps is None or len(actions) < max_steps):
        action = policy(obs)
        if action is None:
            stopped = True
            break
        action = np.asarray(action, np.float32)
        obs, reward, terminated, truncated, info = env.step(action)
        observations.append(obs)
        actions.append(action)
        rewards.append(reward)
        infos.append(info)
    poses = [reset_info, *infos]
    context = reset_info["context"]
    return {
        "obs": np.array(observations), "action": np.array(actions).reshape(-1, len(ACTION_NAMES)),
        "reward": np.array(rewards, float), "object_xy": np.array([i["object_xy"] for i in poses]),
        "object_yaw": np.array([i["object_yaw"] for i in poses]), "distance": np.array([i["distance"] for i in poses]),
        "time": np.array([i["time"] for i in poses]), "goal_xy": np.array(reset_info["goal_xy"]),
        "goal_yaw": float(reset_info["goal_yaw"]), "start_xy": np.array(context["start_xy"]),
        "start_yaw": float(context["start_yaw"]), "terminated": bool(terminated), "truncated": bool(truncated),
        "stopped": stopped, "is_success": bool(infos and infos[-1]["is_success"]), "infos": infos,
        "reset_info": reset_info,
    }
