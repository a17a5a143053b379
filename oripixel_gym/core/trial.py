"""One CPG trial as both envs see it: settings, spaces, observation and score (Eq. 4).

Shared by the simulator (``OriPixel-v0``, :class:`~oripixel_gym.sim.evaluation.BatchEvaluator`) and
the hardware (``OriPixelReal-v0``); nothing here imports a simulator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from gymnasium import spaces

from . import constants as C
from .config import EnvConfig, SurfaceConfig
from .cpg import parameter_bounds
from .geometry import B_JOINT_HEIGHT
from .metrics import METRIC_NAMES, Trajectory, cost_terms, infeasible_cost, trajectory_metrics
from .objects import SurfaceObject
from .tasks import Task


@dataclass(frozen=True)
class TrialSettings:
    """Everything about a trial that is not physics, resolved: task, cost weights and units, timing and start pose."""

    task: Task
    weights: tuple[float, float, float, float]
    duration: float = C.TRIAL_DURATION  # s of CPG
    settle: float = C.SETTLE_DURATION  # s before the CPG starts
    start_xy: tuple[float, float] = (0.0, 0.0)  # m
    start_yaw: float = 0.0  # rad
    control_rate: float = C.CONTROL_RATE  # Hz, activation updates
    record_trajectory: bool = False
    cost_units: str = "si"  # units of J's terms (constants.COST_UNIT_SCALES); from_config: the mode's

    @classmethod
    def from_config(cls, config: EnvConfig) -> "TrialSettings":
        t = config.trial
        weights, _ = t.resolved_weights()
        return cls(t.the_task, weights, t.duration, t.settle, config.start_xy(), t.start_yaw, t.control_rate,
                   t.record_trajectory, t.resolved_cost_units())

    @property
    def action_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return parameter_bounds(self.task.sigma_sign)


@dataclass(frozen=True)
class ServoContext:
    """One episode's draw of the servo ranges (``ContextRanges.servo_*``); None: the surface's setting."""

    kp_scale: float = 1.0  # factor on every servo's gain
    force_limit: float | None = None  # N m
    delay: float | None = None  # s
    delay_spread: float | None = None  # s
    kp_spread: float | None = None
    pattern_seed: int | None = None  # seed of this episode's per-servo draws (None: servo_spread_seed's)


@dataclass(frozen=True)
class Context:
    """One episode's object, friction, start pose and (if drawn) servos."""

    obj: SurfaceObject
    friction: float
    start_xy: tuple[float, float]  # m, object centre
    start_yaw: float  # rad
    servos: ServoContext | None = None  # None: the servos as the surface settings build them

    def physics_key(self) -> tuple:
        """Everything of the context that changes the model (and so the settled state), as a hashable key."""
        key = (type(self.obj).__name__, *sorted(vars(self.obj).items()), float(self.friction))
        return key if self.servos is None else (*key, self.servos)


def context_info(context: Context) -> dict[str, Any]:
    """The context as JSON-friendly ``info`` entries (``servos`` only when drawn)."""
    info = {"start_xy": (float(context.start_xy[0]), float(context.start_xy[1])),
            "start_yaw": float(context.start_yaw), "object": context.obj.to_dict(), "friction": float(context.friction)}
    if context.servos is not None:
        info["servos"] = dict(vars(context.servos))
    return info


@dataclass
class TrialResult:
    """Reward (= -J) and the ``info`` dict of one evaluated parameter set."""

    reward: float
    info: dict[str, Any] = field(repr=False)


def trial_spaces(surface: SurfaceConfig, action_bounds: tuple[np.ndarray, np.ndarray]) -> tuple[spaces.Box, spaces.Box]:
    """Action and observation spaces of a trial on ``surface`` (see ``OriPixel-v0``'s docstring)."""
    extent = max(surface.rows, surface.cols) * surface.pitch
    obs_high = np.array([5.0, 5.0, 5.0, 100.0, extent, extent, math.pi, 10.0, 1.0, 1.0, 1.0])
    obs_low = np.array([0.0, 0.0, 0.0, 0.0, -extent, -extent, -math.pi, 0.0, -1.0, -1.0, -1.0])
    low, high = action_bounds
    return (spaces.Box(low=low, high=high, dtype=np.float64),
            spaces.Box(low=obs_low, high=obs_high, dtype=np.float64))


def context_observation(obj: SurfaceObject, settings: TrialSettings, surface: SurfaceConfig) -> np.ndarray:
    """The 11-d context of a trial: object size x, y, z [m], mass [kg], start x, y [m], start yaw
    [rad], friction, task direction x, y (0 for rotation), rotation sense."""
    task = settings.task
    direction = task.direction if task.direction is not None else np.zeros(2)
    return np.array([*obj.footprint_xy, obj.height, obj.mass, *settings.start_xy, settings.start_yaw,
                     surface.friction, *direction, float(task.rotation_sense)], dtype=np.float64)


def over_surface(surface: SurfaceConfig, pos: np.ndarray) -> np.ndarray:
    """Per position (..., 3) [m]: the object centre is over the grid's footprint, above the module bases."""
    margin = C.TOP_PLATE_SIZE[0] / 2.0
    hi = surface.extent + margin
    pos = np.asarray(pos, float)
    inside = np.all((pos[..., :2] >= -margin) & (pos[..., :2] <= hi), axis=-1)
    return inside & (pos[..., 2] >= B_JOINT_HEIGHT)


def object_left_surface(surface: SurfaceConfig, pos: np.ndarray) -> bool:
    """True if the object centre dropped to the module bases or left the grid's footprint."""
    return not bool(over_surface(surface, pos).all())


def _result(settings: TrialSettings, params: np.ndarray, metrics: dict, cost: float, terms: dict, **extra) -> TrialResult:
    info: dict[str, Any] = {"params": params.copy(), "weights": settings.weights, "cost_units": settings.cost_units,
                            "task": settings.task.name}
    info.update(metrics, **extra)
    info["J"] = cost
    info["reward_terms"] = {name: -value for name, value in terms.items()}
    return TrialResult(-cost, info)


def infeasible_result(settings: TrialSettings, params: np.ndarray) -> TrialResult:
    """The answer to a parameter set whose CPG leaves the IK workspace: nothing runs, J = the
    infeasible cost in the trial's units (``INFEASIBLE_COST`` in si)."""
    metrics = {name: 0.0 for name in METRIC_NAMES}  # not run: the object stays put
    terms = {name: 0.0 for name in cost_terms(metrics, settings.weights)}
    return _result(settings, params, metrics, infeasible_cost(settings.cost_units), terms, feasible=False, healthy=True,
                   unhealthy_reason=None, health={}, object_left_surface=False, mean_active_modules=0.0)


def score_trial(settings: TrialSettings, surface: SurfaceConfig, params: np.ndarray, trajectory: Trajectory,
                start_pos: np.ndarray, start_quat: np.ndarray, active: np.ndarray,
                problem: str | None = None, health: dict[str, float] | None = None) -> TrialResult:
    """Reward and ``info`` of a trial that ran, from the object trajectory and the activation log
    (``active``: (n_ticks, n_modules) bool).

    A trial whose simulation was not healthy (``problem``: why) is never scored: it gets the
    infeasible cost (``INFEASIBLE_COST`` in si; every reward term 0) with ``info["healthy"] = False``
    and the reason in ``info["unhealthy_reason"]``; its metrics stay in ``info`` as measured.
    ``health``: the figures the check measured (``info["health"]``; empty where none were).
    """
    metrics = trajectory_metrics(settings.task, trajectory, start_pos, start_quat, settings.duration)
    terms = cost_terms(metrics, settings.weights, settings.cost_units)
    cost = float(sum(terms.values()))
    if problem is not None:
        terms = {name: 0.0 for name in terms}
        cost = infeasible_cost(settings.cost_units)
    result = _result(settings, params, metrics, cost, terms, feasible=True, healthy=problem is None,
                     unhealthy_reason=problem, health=dict(health or {}),
                     object_left_surface=object_left_surface(surface, trajectory.pos),
                     mean_active_modules=float(active.sum(axis=1).mean()))
    if settings.record_trajectory:
        result.info["trajectory"] = {**trajectory.as_dict(), "active": active, "start_pos": start_pos,
                                     "start_quat": start_quat}
    return result
