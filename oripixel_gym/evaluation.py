"""Scoring one CPG parameter set: feasibility check, trial, metrics and the cost J of Eq. 4.

:func:`evaluate_trial` is what ``OriPixel-v0.step`` runs; :class:`BatchEvaluator` runs the same
function over many parameter sets on threads (MuJoCo releases the GIL while it steps), each
thread with its own ``MjData`` on one shared model, so a batch gives bit-for-bit the results of
sequential episodes.
"""

from __future__ import annotations

import math
import os
import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any, Iterable, Sequence

import numpy as np

from . import constants as C
from .cpg import cpg_feasible, parameter_bounds, validate_params
from .metrics import METRIC_NAMES, Trajectory, cost_terms, trajectory_metrics
from .model import B_JOINT_HEIGHT, SurfaceConfig
from .objects import SurfaceObject, resolve_object
from .simulation import SurfaceSimulator
from .tasks import Task, default_start_xy, make_task


@dataclass(frozen=True)
class TrialSettings:
    """Everything about a trial that is not physics: task, cost weights, timing and start pose."""

    task: Task
    weights: tuple[float, float, float, float]
    duration: float = C.TRIAL_DURATION  # s of CPG
    settle: float = C.SETTLE_DURATION  # s before the CPG starts
    start_xy: tuple[float, float] = (0.0, 0.0)  # m
    start_yaw: float = 0.0  # rad
    control_rate: float = C.CONTROL_RATE  # Hz, activation updates
    record_trajectory: bool = False

    @property
    def action_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return parameter_bounds(self.task.sigma_sign)


@dataclass
class TrialResult:
    """Reward (= -J) and the ``info`` dict of one evaluated parameter set."""

    reward: float
    info: dict[str, Any] = field(repr=False)


def resolve_weights(task: Task, mode: str | None, weights) -> tuple[tuple[float, float, float, float], str]:
    """Cost weights (alpha, beta, gamma, varsigma) from explicit ``weights`` or a ``mode`` name."""
    if weights is not None:
        w = tuple(float(x) for x in np.asarray(weights, float).reshape(-1))
        if len(w) != 4 or not all(math.isfinite(x) for x in w):
            raise ValueError(f"weights must be four finite numbers (alpha, beta, gamma, varsigma), got {weights!r}")
        return w, "custom"
    mode = mode or ("rotation" if task.is_rotation else "fast")
    if mode not in C.MODE_WEIGHTS:
        raise ValueError(f"mode must be one of {tuple(C.MODE_WEIGHTS)} or weights given explicitly, got {mode!r}")
    return C.MODE_WEIGHTS[mode], mode


def validate_start_xy(start_xy, config: SurfaceConfig) -> tuple[float, float]:
    """``start_xy`` as a float pair; ``ValueError`` unless it lies over the module centres' span."""
    start = np.asarray(start_xy, float).reshape(-1)
    limit = np.array([config.cols - 1, config.rows - 1]) * config.pitch
    if start.shape != (2,) or not np.all(np.isfinite(start)) or np.any(start < 0.0) or np.any(start > limit):
        raise ValueError(f"start_xy must be a point over the surface, x in [0, {limit[0]:.3f}] m and "
                         f"y in [0, {limit[1]:.3f}] m, got {start_xy!r}")
    return float(start[0]), float(start[1])


def make_trial_setup(
    task: str = "y+",
    mode: str | None = None,
    weights=None,
    duration: float = C.TRIAL_DURATION,
    settle: float = C.SETTLE_DURATION,
    obj: str | SurfaceObject = "i",
    start_xy=None,
    start_yaw: float = 0.0,
    control_rate: float = C.CONTROL_RATE,
    record_trajectory: bool = False,
    **physics,
) -> tuple[SurfaceConfig, SurfaceObject, TrialSettings, str]:
    """Parse the env's keyword arguments into (surface config, object, trial settings, mode name).

    ``physics`` takes the fields of :class:`~oripixel_gym.model.SurfaceConfig`.
    """
    unknown = set(physics) - set(SurfaceConfig.__dataclass_fields__)
    if unknown:
        raise TypeError(f"unknown argument(s) {sorted(unknown)}; physics arguments are {sorted(SurfaceConfig.__dataclass_fields__)}")
    config = SurfaceConfig(**physics)
    the_task = make_task(task)
    the_weights, mode_name = resolve_weights(the_task, mode, weights)
    for name, value, lo, hi in (("duration", duration, 1e-3, 600.0), ("settle", settle, 0.0, 60.0),
                                ("control_rate", control_rate, 0.1, 1.0 / config.timestep),
                                ("start_yaw", start_yaw, -math.pi, math.pi)):
        if not (np.isfinite(value) and lo <= value <= hi):
            raise ValueError(f"{name} = {value!r} is outside its valid range [{lo}, {hi:.6g}]")
    if start_xy is None:
        start_xy = default_start_xy(the_task, config.rows, config.cols, config.pitch)
    settings = TrialSettings(the_task, the_weights, float(duration), float(settle), validate_start_xy(start_xy, config),
                             float(start_yaw), float(control_rate), bool(record_trajectory))
    return config, resolve_object(obj), settings, mode_name


def object_left_surface(config: SurfaceConfig, pos: np.ndarray) -> bool:
    """True if the object centre dropped to the module bases or left the grid's footprint."""
    margin = C.TOP_PLATE_SIZE[0] / 2.0
    hi = np.array([config.cols - 1, config.rows - 1]) * config.pitch + margin
    outside = (pos[:, :2] < -margin).any() or (pos[:, :2] > hi).any()
    return bool(outside or (pos[:, 2] < B_JOINT_HEIGHT).any())


def _result(settings: TrialSettings, params: np.ndarray, metrics: dict, cost: float, terms: dict, **extra) -> TrialResult:
    info: dict[str, Any] = {"params": params.copy(), "weights": settings.weights, "task": settings.task.name}
    info.update(metrics, **extra)
    info["J"] = cost
    info["reward_terms"] = {name: -value for name, value in terms.items()}
    return TrialResult(-cost, info)


def infeasible_result(settings: TrialSettings, params: np.ndarray) -> TrialResult:
    """The answer to a parameter set whose CPG leaves the IK workspace: nothing runs, J = INFEASIBLE_COST."""
    metrics = {name: 0.0 for name in METRIC_NAMES}  # not run: the object stays put
    terms = {name: 0.0 for name in cost_terms(metrics, settings.weights)}
    return _result(settings, params, metrics, C.INFEASIBLE_COST, terms,
                   feasible=False, object_left_surface=False, mean_active_modules=0.0)


def score_trial(settings: TrialSettings, config: SurfaceConfig, params: np.ndarray, trajectory: Trajectory,
                start_pos: np.ndarray, start_quat: np.ndarray, active: np.ndarray) -> TrialResult:
    """Reward and ``info`` of a trial that ran, from the object trajectory and the activation log
    (``active``: (n_ticks, n_modules) bool). Shared by the simulator and the real robot."""
    metrics = trajectory_metrics(settings.task, trajectory, start_pos, start_quat, settings.duration)
    terms = cost_terms(metrics, settings.weights)
    result = _result(settings, params, metrics, float(sum(terms.values())), terms, feasible=True,
                     object_left_surface=object_left_surface(config, trajectory.pos),
                     mean_active_modules=float(active.sum(axis=1).mean()))
    if settings.record_trajectory:
        result.info["trajectory"] = {**trajectory.as_dict(), "active": active, "start_pos": start_pos,
                                     "start_quat": start_quat}
    return result


def evaluate_trial(sim: SurfaceSimulator, settings: TrialSettings, action: np.ndarray) -> TrialResult:
    """Validate ``action`` (the 8 CPG parameters), run the trial if feasible, and score it.

    Raises:
        ValueError: a parameter is NaN, infinite or outside its range (the message names it).
    """
    params = validate_params(action, *settings.action_bounds)
    if not cpg_feasible(params, settings.task.plan.roles):
        return infeasible_result(settings, params)
    record = sim.run_trial(params, settings.task, settings.start_xy, settings.start_yaw, settings.duration,
                           settings.settle, settings.control_rate)
    return score_trial(settings, sim.config, params, record.trajectory, record.start_pos, record.start_quat,
                       record.active)


class BatchEvaluator:
    """Evaluate many parameter sets at once on ``workers`` threads, one ``MjData`` each.

    Takes the same keyword arguments as ``OriPixel-v0``. Results equal those of sequential
    ``env.step`` calls bit for bit (same model, same settled state, deterministic physics).

    Example::

        batch = BatchEvaluator(task="x+", mode="fast", workers=2)
        results = batch.evaluate([params_a, params_b])
        rewards = [r.reward for r in results]
    """

    def __init__(self, workers: int | None = None, **env_kwargs):
        self.config, self.obj, self.settings, self.mode = make_trial_setup(**env_kwargs)
        self.workers = int(workers or os.cpu_count() or 1)
        if self.workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        first = SurfaceSimulator(self.config, self.obj)
        self._free = [first] + [first.clone() for _ in range(self.workers - 1)]
        self._lock = threading.Lock()
        self._pool = ThreadPoolExecutor(max_workers=self.workers, thread_name_prefix="oripixel")

    def _run(self, action: np.ndarray) -> TrialResult:
        with self._lock:
            sim = self._free.pop()
        try:
            return evaluate_trial(sim, self.settings, action)
        finally:
            with self._lock:
                self._free.append(sim)

    def validate(self, actions: Iterable[np.ndarray]) -> list[np.ndarray]:
        """Check every parameter set before any simulation; raises ``ValueError`` on the first bad one."""
        low, high = self.settings.action_bounds
        return [validate_params(a, low, high) for a in actions]

    def evaluate(self, actions: Sequence[np.ndarray]) -> list[TrialResult]:
        """Score every parameter set; results come back in input order."""
        params = self.validate(actions)
        return list(self._pool.map(self._run, params))

    def close(self) -> None:
        self._pool.shutdown(wait=True)

    def __enter__(self) -> "BatchEvaluator":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
