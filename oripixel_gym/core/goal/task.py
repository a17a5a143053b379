"""What an action and the object's motion mean for the goal task of ``OriPixelGoal-v0`` and
``OriPixelRealGoal-v0``, in one place for simulation and hardware.

Nothing here imports the MuJoCo simulator; both envs measure the object's pose their own way
(physics steps, or the streamed poses at the control ticks) and hand it to :class:`GoalTask`:
the spaces, the goal draw, the observation vector, the plan and CPG parameters an action asks
for, the success test and the reward terms (over a :class:`PeriodMotion`), and with
``goal_conditioned`` the Dict observation and sparse reward of Gymnasium-Robotics' form
(:meth:`GoalTask.compute_reward`). :func:`goal_arguments` splits an env's keyword arguments into the
goal's own settings and the rest.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np
from gymnasium import spaces

from ..config import GOAL_SETTINGS, GoalConfig, SurfaceConfig, field_names, validate_start_xy
from ..controller import SurfaceLayout
from ..cpg import PARAM_NAMES, CPGParams, parameter_bounds
from ..geometry import quat_to_rpy
from ..objects import SurfaceObject
from ..tasks import MotionPlan, TwistPlan, make_task

ACTION_NAMES = tuple(f"residual_{name}" for name in PARAM_NAMES) + ("direction", "rotation")
AMPLITUDE = "amplitude"  # the action's 11th entry with amplitude_action
OBSERVATION_NAMES = ("goal_dx", "goal_dy", "yaw_error_sin", "yaw_error_cos", "velocity_x", "velocity_y",
                     "yaw_rate", "object_x", "object_y", "phase_sin", "phase_cos", "size_x", "size_y",
                     "size_z", "mass", "friction")
# The goal-conditioned form: "observation" holds the entries that do not depend on the goal (so a relabelled
# goal leaves it valid), "achieved_goal" and "desired_goal" a pose each: x, y [m], cos and sin of the yaw.
GOAL_FREE_NAMES = tuple(name for name in OBSERVATION_NAMES if not name.startswith(("goal_", "yaw_error_")))
POSE_GOAL_NAMES = ("x", "y", "yaw_cos", "yaw_sin")
GOAL_OPTIONS = ("goal_xy", "goal_yaw")  # reset options that set the goal
MAX_SPEED = 1.0  # m/s, observation bound (the health limit of the object's speed)
MAX_YAW_RATE = 10.0  # rad/s, observation bound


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


# --- faulty modules -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class Faults:
    """The dead modules of an episode (module indices): ``rest`` hold the rest pose, ``limp`` exert no torque."""

    rest: tuple[int, ...] = ()
    limp: tuple[int, ...] = ()

    def mask(self, n_modules: int) -> np.ndarray:
        """(n_modules,) 1.0 where a module is dead, 0.0 elsewhere."""
        mask = np.zeros(n_modules)
        mask[list(self.rest + self.limp)] = 1.0
        return mask


NO_FAULTS = Faults()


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
        reach = float(np.hypot(*surface.extent))
        if goal_config.goal_distance_range[1] > reach:
            raise ValueError(f"goal_distance_range = {goal_config.goal_distance_range!r} m reaches beyond the surface: "
                             f"no two points over this {surface.rows} x {surface.cols} surface are more than "
                             f"{reach:.3f} m apart (the largest distance that fits it)")
        faults = goal_config.fault_count_range
        if faults is not None and faults[1] > surface.n_modules:
            raise ValueError(f"fault_count_range = {faults!r} has more dead modules than this {surface.rows} x "
                             f"{surface.cols} surface has modules ({surface.n_modules})")
        self.action_names = ACTION_NAMES + ((AMPLITUDE,) if goal_config.amplitude_action else ())
        n_mask = surface.n_modules if goal_config.faults_observed else 0
        self.observation_names = OBSERVATION_NAMES + tuple(f"dead_{m}" for m in range(n_mask))
        self.action_space, self.observation_space = goal_spaces(surface, goal_config.goal_conditioned,
                                                                len(self.action_names), n_mask)
        self.goal_xy = surface.extent / 2.0
        self.goal_yaw = 0.0
        self.path: np.ndarray | None = None  # (waypoints, 3): x, y [m], yaw [rad] of each waypoint
        self.waypoint = 0  # the waypoint that is the goal now
        self.segment_start = self.goal_xy  # m, where the path's segment to the goal starts
        self.faults = NO_FAULTS

    # --- faults ---------------------------------------------------------------------------------------
    def draw_faults(self, rng: np.random.Generator) -> Faults:
        """This episode's dead modules from ``rng`` (a count in ``fault_count_range``, the modules, with
        ``fault_kind="both"`` each one's kind), or none without ``fault_count_range`` (no draw)."""
        g = self.config
        if g.fault_count_range is None:
            self.faults = NO_FAULTS
            return self.faults
        count = int(rng.integers(g.fault_count_range[0], g.fault_count_range[1] + 1))
        modules = [int(m) for m in rng.choice(self.surface.n_modules, count, replace=False)]
        limp = rng.random(count) < 0.5 if g.fault_kind == "both" else np.full(count, g.fault_kind == "limp")
        self.faults = Faults(tuple(sorted(m for m, is_limp in zip(modules, limp) if not is_limp)),
                             tuple(sorted(m for m, is_limp in zip(modules, limp) if is_limp)))
        return self.faults

    # --- goal ---------------------------------------------------------------------------------------
    def draw_goal(self, rng: np.random.Generator, start_xy: tuple[float, float], start_yaw: float,
                  options: dict[str, Any]) -> None:
        """Set the goal from three draws of ``rng`` (distance, direction, yaw) around the start, or
        from the reset ``options`` ``goal_xy`` / ``goal_yaw``; with ``waypoints``, the path: the first
        waypoint is that goal, each next one three more draws around the one before (the yaw around
        the start's)."""
        self.goal_xy, self.goal_yaw = self._drawn_goal(rng.random(3), start_xy, start_yaw)
        self._options_goal(options)
        self.waypoint, self.segment_start = 0, np.asarray(start_xy, float)
        self.path = None
        if self.config.waypoints is not None:
            path = [(*self.goal_xy, self.goal_yaw)]
            for _ in range(self.config.waypoints - 1):
                xy, yaw = self._drawn_goal(rng.random(3), np.array(path[-1][:2]), start_yaw)
                path.append((*xy, yaw))
            self.path = np.array(path)

    def _drawn_goal(self, u: np.ndarray, start_xy: np.ndarray, start_yaw: float) -> tuple[np.ndarray, float]:
        """The goal of the uniforms ``u`` (distance, direction, yaw) around ``start_xy`` [m], ``start_yaw`` [rad]."""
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
        return np.clip(goal, 0.0, self.surface.extent), wrap_angle(start_yaw + yaw_offset)

    def _options_goal(self, options: dict[str, Any]) -> None:
        """The reset ``options`` ``goal_xy`` / ``goal_yaw`` over the drawn goal."""
        if "goal_xy" in options:
            self.goal_xy = np.array(validate_start_xy(options["goal_xy"], self.surface, "goal_xy"))
        if "goal_yaw" in options:
            value = float(options["goal_yaw"])
            if not math.isfinite(value):
                raise ValueError(f"goal_yaw must be a finite angle in rad, got {options['goal_yaw']!r}")
            self.goal_yaw = wrap_angle(value)

    # --- the path of waypoints ---------------------------------------------------------------------------
    @property
    def final_waypoint(self) -> bool:
        """True if the goal is the last waypoint (or the only goal)."""
        return self.path is None or self.waypoint == len(self.path) - 1

    def pass_waypoint(self, motion: PeriodMotion) -> bool:
        """Make the next waypoint the goal if the object's centre came within ``success_distance`` of this one
        at a tick of the period (not the last one: that is the success test's); whether it did."""
        if self.final_waypoint:
            return False
        if not (np.hypot(*(motion.tick_xy - self.goal_xy).T) <= self.config.success_distance).any():
            return False
        self.segment_start = self.goal_xy
        self.waypoint += 1
        self.goal_xy, self.goal_yaw = self.path[self.waypoint, :2].copy(), float(self.path[self.waypoint, 2])
        return True

    def tracking_errors(self, motion: PeriodMotion) -> np.ndarray:
        """Distance [m] of the object's centre at each tick of the period (and its end) from the path's segment
        to the goal (from the waypoint before, or the start)."""
        a, b, points = self.segment_start, self.goal_xy, motion.tick_xy[1:]
        length2 = float(np.dot(b - a, b - a))
        t = np.clip((points - a) @ (b - a) / length2, 0.0, 1.0) if length2 > 0.0 else np.zeros(len(points))
        return np.hypot(*(points - (a + t[:, None] * (b - a))).T)

    def errors(self, xy: np.ndarray, yaw: float) -> tuple[float, float]:
        """Distance [m] to the goal and yaw error [rad] (goal - object, wrapped)."""
        return float(np.hypot(*(self.goal_xy - xy[:2]))), wrap_angle(self.goal_yaw - yaw)

    def goal_info(self, xy: np.ndarray, yaw: float) -> dict[str, Any]:
        distance, error = self.errors(xy, yaw)
        return {"distance": distance, "yaw_error": error, "object_xy": (float(xy[0]), float(xy[1])),
                "object_yaw": float(yaw), "goal_xy": (float(self.goal_xy[0]), float(self.goal_xy[1])),
                "goal_yaw": float(self.goal_yaw)}

    def observation(self, xy: np.ndarray, yaw: float, velocity: np.ndarray, phase: float, obj: SurfaceObject,
                    friction: float) -> np.ndarray | dict[str, np.ndarray]:
        """The 16 observation entries (:data:`OBSERVATION_NAMES`) and with ``faults_observed`` the dead modules'
        mask, clipped into the space; with ``goal_conditioned`` the Dict of :data:`GOAL_FREE_NAMES` (and the
        mask) and the object's and the goal's pose (:data:`POSE_GOAL_NAMES`)."""
        error = wrap_angle(self.goal_yaw - yaw)
        centre = self.surface.extent / 2.0
        obs = np.array([*(self.goal_xy - xy[:2]), math.sin(error), math.cos(error), *velocity,
                        *(xy[:2] - centre), math.sin(phase), math.cos(phase), *obj.footprint_xy, obj.height,
                        obj.mass, friction])
        mask = self.faults.mask(self.surface.n_modules) if self.config.faults_observed else np.empty(0)
        if not self.config.goal_conditioned:
            return clipped(np.concatenate([obs, mask]) if len(mask) else obs, self.observation_space)
        free = [OBSERVATION_NAMES.index(name) for name in GOAL_FREE_NAMES]
        space = self.observation_space
        return {"observation": clipped(np.concatenate([obs[free], mask]), space["observation"]),
                "achieved_goal": clipped(pose_goal(xy, yaw), space["achieved_goal"]),
                "desired_goal": clipped(pose_goal(self.goal_xy, self.goal_yaw), space["desired_goal"])}

    def compute_reward(self, achieved_goal: np.ndarray, desired_goal: np.ndarray, info: Any) -> np.ndarray:
        """The sparse reward of the goal-conditioned form, vectorised over the leading axes of the poses
        (..., 4) (:data:`POSE_GOAL_NAMES`): 0 where the achieved pose is within ``success_distance`` and
        ``success_yaw`` of the desired one, -1 elsewhere (float32; ``info`` is not read)."""
        a, g = np.asarray(achieved_goal, np.float64), np.asarray(desired_goal, np.float64)
        distance = np.hypot(a[..., 0] - g[..., 0], a[..., 1] - g[..., 1])
        yaw_error = np.arctan2(a[..., 3] * g[..., 2] - a[..., 2] * g[..., 3],
                               a[..., 2] * g[..., 2] + a[..., 3] * g[..., 3])
        inside = (distance <= self.config.success_distance) & (np.abs(yaw_error) <= self.config.success_yaw)
        return np.where(inside, 0.0, -1.0).astype(np.float32)

    # --- what an action asks for ----------------------------------------------------------------------
    def proposed_params(self, action: np.ndarray) -> np.ndarray:
        """The CPG parameters (8,) of a normalised action's residual."""
        return residual_params(self.base_params, action[:8], self.config.residual_scale)

    def amplitude(self, action: np.ndarray) -> float:
        """The amplitude [0, 1] a normalised action asks for: ``(a + 1) / 2`` of its amplitude entry, or 1
        without ``amplitude_action``."""
        return (float(action[len(ACTION_NAMES)]) + 1.0) / 2.0 if self.config.amplitude_action else 1.0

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
        return all(self.inside(motion))

    def inside(self, motion: PeriodMotion) -> list[bool]:
        """Whether the pose is within ``success_distance`` and ``success_yaw`` of the goal at each tick of the
        period and at its end."""
        g = self.config
        return [(np.hypot(*(self.goal_xy - p[:2])) <= g.success_distance) and
                abs(wrap_angle(self.goal_yaw - y)) <= g.success_yaw for p, y in zip(motion.tick_xy, motion.tick_yaw)]

    def held(self, motion: PeriodMotion, held_before: float) -> float:
        """How long [s] the pose has been within both tolerances at every tick up to the period's end, given
        ``held_before`` [s] up to its start (0 as soon as one tick is outside): the ``success_hold`` test."""
        tick = motion.duration / (len(motion.tick_xy) - 1)
        inside = self.inside(motion)
        held = held_before if inside[0] else 0.0
        for ok in inside[1:]:
            held = held + tick if ok else 0.0
        return held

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
    """``goal_xy``, ``goal_yaw`` and ``compute_reward`` of an env that keeps its :class:`GoalTask` in ``self.task``."""

    task: GoalTask

    @property
    def compute_reward(self) -> Callable[[np.ndarray, np.ndarray, Any], np.ndarray]:
        """``compute_reward(achieved_goal, desired_goal, info)``, the goal-conditioned form's sparse reward
        (:meth:`GoalTask.compute_reward`) as HER relabels with it; only that form has it (an env with a
        ``compute_reward`` is goal-conditioned to SB3 and Gymnasium-Robotics), others raise ``AttributeError``."""
        if not self.task.config.goal_conditioned:
            raise AttributeError("compute_reward: only the goal-conditioned form (goal_conditioned=True) has one")
        return self.task.compute_reward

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


def goal_spaces(surface: SurfaceConfig, goal_conditioned: bool = False, n_actions: int = len(ACTION_NAMES),
                n_mask: int = 0) -> tuple[spaces.Box, spaces.Space]:
    """The action space ``Box(-1, 1, (n_actions,))`` and the observation space ``Box(16 + n_mask,)`` (``n_mask``
    entries in [0, 1]: the dead modules' mask) of a goal env on ``surface``; ``goal_conditioned``:
    ``Dict(observation=Box(12 + n_mask,), achieved_goal=Box(4,), desired_goal=Box(4,))``."""
    action_space = spaces.Box(-1.0, 1.0, (n_actions,), np.float32)
    span = float(max(surface.extent)) + 1.0
    high = np.array([span, span, 1, 1, MAX_SPEED, MAX_SPEED, MAX_YAW_RATE, span, span, 1, 1, 5, 5, 5, 100, 10],
                    np.float32)
    low = np.array([-span, -span, -1, -1, -MAX_SPEED, -MAX_SPEED, -MAX_YAW_RATE, -span, -span, -1, -1, 0, 0, 0, 0, 0],
                   np.float32)
    free = [OBSERVATION_NAMES.index(name) for name in GOAL_FREE_NAMES]
    if n_mask:
        free += list(range(len(low), len(low) + n_mask))
        low = np.concatenate([low, np.zeros(n_mask, np.float32)])
        high = np.concatenate([high, np.ones(n_mask, np.float32)])
    if not goal_conditioned:
        return action_space, spaces.Box(low, high, dtype=np.float32)
    pose = spaces.Box(np.array([-span, -span, -1, -1], np.float32), np.array([span, span, 1, 1], np.float32),
                      dtype=np.float32)
    return action_space, spaces.Dict({"observation": spaces.Box(low[free], high[free], dtype=np.float32),
                                      "achieved_goal": pose, "desired_goal": pose})


def pose_goal(xy: np.ndarray, yaw: float) -> np.ndarray:
    """A pose as the goal-conditioned form's goal vector: x, y [m], cos and sin of ``yaw`` [rad]."""
    return np.array([xy[0], xy[1], math.cos(yaw), math.sin(yaw)])


def clipped(values: np.ndarray, space: spaces.Box) -> np.ndarray:
    """``values`` with NaN and infinities set to 0, clipped into ``space`` (float32)."""
    values = np.nan_to_num(values, nan=0.0, posinf=0.0, neginf=0.0)
    return np.clip(values, space.low, space.high).astype(np.float32)
