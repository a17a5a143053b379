"""Scoring CPG parameter sets in simulation: feasibility check, trial, and the cost J of Eq. 4.

:func:`evaluate_trial` checks a parameter set, then runs :func:`evaluate_checked` (what
``OriPixel-v0.step`` runs on the parameters its action stands for); :class:`BatchEvaluator` checks
many parameter sets, then runs the same function over them on threads (MuJoCo releases the GIL
while it steps), each thread with its own ``MjData`` on one shared model, so a batch gives
bit-for-bit the results of sequential episodes.
"""

from __future__ import annotations

import multiprocessing
import os
import threading
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from typing import Any, Callable, Iterable, Sequence

import mujoco
import numpy as np

from ..core.config import TRIAL_PARTS, EnvConfig
from ..core.cpg import cpg_feasible, validate_params
from ..core.env_api import Configured
from ..core.trial import TrialResult, TrialSettings, infeasible_result, score_trial
from .simulation import SurfaceSimulator


def evaluate_trial(sim: SurfaceSimulator, settings: TrialSettings, action: np.ndarray) -> TrialResult:
    """Validate ``action`` (the 8 CPG parameters), then run the trial if feasible and score it
    (:func:`evaluate_checked`).

    Raises:
        ValueError: a parameter is NaN, infinite or outside its range (the message names it).
    """
    return evaluate_checked(sim, settings, validate_params(action, *settings.action_bounds))


def evaluate_checked(sim: SurfaceSimulator, settings: TrialSettings, params: np.ndarray,
                     frame_callback: Callable[[mujoco.MjData], None] | None = None,
                     frame_rate: float = 30.0) -> TrialResult:
    """Run the trial of ``params`` (checked: :func:`~oripixel_gym.core.cpg.validate_params`) if its CPG
    stays inside the IK workspace, and score it; ``frame_callback(data)`` is called at ``frame_rate``
    Hz if given (the human viewer)."""
    if not cpg_feasible(params, settings.task.plan.roles):
        return infeasible_result(settings, params)
    record = sim.run_trial(params, settings, frame_callback=frame_callback, frame_rate=frame_rate)
    return score_trial(settings, sim.config, params, record.trajectory, record.start_pos, record.start_quat,
                       record.active, record.problem, record.health.figures())


PARALLEL_MODES = ("threads", "processes")

# The simulator of a worker process of a BatchEvaluator(parallel="processes"), built once.
_WORKER: tuple[SurfaceSimulator, TrialSettings] | None = None


def _start_worker(env_kwargs: dict[str, Any]) -> None:
    global _WORKER
    config = EnvConfig.from_kwargs(TRIAL_PARTS, **env_kwargs)
    _WORKER = (SurfaceSimulator(config.surface, config.trial.obj), TrialSettings.from_config(config))


def _evaluate_in_worker(params: np.ndarray) -> TrialResult:
    sim, settings = _WORKER
    return evaluate_checked(sim, settings, params)


class BatchEvaluator(Configured):
    """Evaluate many parameter sets at once on ``workers`` threads or processes.

    Takes the trial and surface keyword arguments of ``OriPixel-v0`` (:mod:`oripixel_gym.core.config`:
    all but ``start_noise`` and rendering). Results equal those of sequential
    ``env.step`` calls bit for bit (same model, same settled state, deterministic physics).

    ``parallel="threads"`` (default): one ``MjData`` per thread on one shared model; MuJoCo
    releases the GIL while it steps, but the per-tick Python (activation, targets) does not, and
    the threads share one settle. ``parallel="processes"``: one simulator per worker process
    (started once, about 1-2 s each; every process settles each start pose once), which scales
    better over cores (``python -m oripixel_gym.experiments.bench`` measures both).

    Example::

        batch = BatchEvaluator(task="x+", mode="fast", workers=2)
        results = batch.evaluate([params_a, params_b])
        rewards = [r.reward for r in results]
    """

    def __init__(self, workers: int | None = None, parallel: str = "threads", **env_kwargs):
        self.env_config = EnvConfig.from_kwargs(TRIAL_PARTS, **env_kwargs)
        self.settings = TrialSettings.from_config(self.env_config)
        self.workers = os.cpu_count() or 1 if workers is None else workers
        if isinstance(self.workers, bool) or not isinstance(self.workers, int) or self.workers < 1:
            raise ValueError(f"workers must be an integer >= 1, got {workers!r}")
        if parallel not in PARALLEL_MODES:
            raise ValueError(f"parallel must be one of {PARALLEL_MODES}, got {parallel!r}")
        self.parallel = parallel
        if parallel == "threads":
            first = SurfaceSimulator(self.config, self.obj)
            self._free = [first] + [first.clone() for _ in range(self.workers - 1)]
            self._lock = threading.Lock()
            self._pool = ThreadPoolExecutor(max_workers=self.workers, thread_name_prefix="oripixel")
        else:
            context = multiprocessing.get_context("forkserver")
            self._pool = ProcessPoolExecutor(self.workers, mp_context=context, initializer=_start_worker,
                                             initargs=(env_kwargs,))

    def _run(self, params: np.ndarray) -> TrialResult:
        with self._lock:
            sim = self._free.pop()
        try:
            return evaluate_checked(sim, self.settings, params)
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
        run = self._run if self.parallel == "threads" else _evaluate_in_worker
        return list(self._pool.map(run, params))

    def close(self) -> None:
        self._pool.shutdown(wait=True)

    def __enter__(self) -> "BatchEvaluator":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
