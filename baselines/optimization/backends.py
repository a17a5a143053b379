"""Where a batch of parameter sets is evaluated: this machine's threads, or a Ray cluster.

A backend's :meth:`evaluate` yields ``(position, TrialResult, wall_time [s])`` as each
evaluation finishes, so the run can journal it at once; :meth:`cancel` drops the evaluations of the
batch that have not started (a run at its time limit), and :meth:`evaluate` then ends once the
running ones are yielded (on Ray, which cannot tell the running ones, it drops every evaluation not
finished). Both backends run :class:`oripixel_gym.sim.evaluation.BatchEvaluator`, whose results equal
sequential ``OriPixel-v0.step`` calls bit for bit; infeasible parameter sets come back without
simulation. The ray backend's tasks go through the Ray job pool every batch runner uses
(:class:`oripixel_gym.run_folder.cluster.RayPool`).
"""

from __future__ import annotations

import json
import time
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from typing import Any, Iterator, Protocol, Sequence

import numpy as np

from oripixel_gym.core.trial import TrialResult
from oripixel_gym.run_folder.cluster import BACKENDS, DEFAULT_BACKEND, RayPool, check_backend
from oripixel_gym.sim.evaluation import BatchEvaluator

BACKEND_NAMES = BACKENDS  # local: this machine's threads; ray: a Ray cluster
__all__ = ["BACKEND_NAMES", "DEFAULT_BACKEND", "Backend", "LocalBackend", "RayBackend", "make_backend"]


class Backend(Protocol):
    def evaluate(self, params: Sequence[np.ndarray]) -> Iterator[tuple[int, TrialResult, float]]:
        """Evaluate every parameter set; yield (position in ``params``, result, wall time [s]) as each finishes."""

    def cancel(self) -> None:
        """Drop the evaluations of the current :meth:`evaluate` that have not started."""

    def close(self) -> None:
        """Release threads, processes or the cluster connection."""


class LocalBackend:
    """``workers`` threads (or processes) on this machine, each evaluation one ``BatchEvaluator.evaluate`` call.

    The evaluator holds ``workers`` simulators; one feeder thread per simulator hands it a
    parameter set at a time, so results arrive as they finish while the whole batch runs in parallel.
    ``parallel="processes"`` runs the simulators in worker processes (the same results): the
    per-tick Python of the simulations then leaves this process's interpreter lock to an optimiser
    computing its next batch on a thread meanwhile.
    """

    def __init__(self, env_kwargs: dict[str, Any], workers: int, parallel: str = "threads"):
        self.evaluator = BatchEvaluator(workers=workers, parallel=parallel, **env_kwargs)
        self._feeders = ThreadPoolExecutor(max_workers=self.evaluator.workers, thread_name_prefix="oripixel-feed")
        self._futures: list = []

    def _one(self, params: np.ndarray) -> tuple[TrialResult, float]:
        start = time.perf_counter()
        result = self.evaluator.evaluate([params])[0]
        return result, time.perf_counter() - start

    def evaluate(self, params: Sequence[np.ndarray]) -> Iterator[tuple[int, TrialResult, float]]:
        futures = {self._feeders.submit(self._one, p): j for j, p in enumerate(params)}
        self._futures = list(futures)
        yield from as_finished(futures, cancel_each)

    def cancel(self) -> None:
        cancel_each(self._futures)  # only those not started

    def close(self) -> None:
        self._feeders.shutdown(wait=True, cancel_futures=True)
        self.evaluator.close()


# One evaluator per env configuration in each Ray worker process, built on first use.
_WORKER_EVALUATORS: dict[str, BatchEvaluator] = {}


def evaluate_on_worker(env_kwargs: dict[str, Any], params: np.ndarray) -> tuple[TrialResult, float]:
    """Body of the Ray task: one evaluation on this process's cached single-thread evaluator."""
    key = json.dumps(env_kwargs, sort_keys=True)
    if key not in _WORKER_EVALUATORS:
        _WORKER_EVALUATORS[key] = BatchEvaluator(workers=1, **env_kwargs)
    start = time.perf_counter()
    result = _WORKER_EVALUATORS[key].evaluate([params])[0]
    return result, time.perf_counter() - start


class RayBackend:
    """Each evaluation is a Ray task (1 CPU) on a Ray cluster, through a
    :class:`~oripixel_gym.run_folder.cluster.RayPool` (``address``: see :mod:`oripixel_gym.run_folder.cluster`;
    ``"local"`` starts a private instance of ``workers`` CPUs). Connects only if Ray is not initialised
    already, and disconnects on :meth:`close` only what it connected. The env settings go to the cluster
    once; each Ray worker process keeps one evaluator per env configuration (:func:`evaluate_on_worker`).
    """

    def __init__(self, env_kwargs: dict[str, Any], workers: int, address: str | None = None):
        self._pool = RayPool(workers, address)
        self._env = self._pool.share(env_kwargs)
        self._futures: list[Future] = []

    def evaluate(self, params: Sequence[np.ndarray]) -> Iterator[tuple[int, TrialResult, float]]:
        futures = {self._pool.submit(evaluate_on_worker, self._env, np.asarray(p, float)): j
                   for j, p in enumerate(params)}
        self._futures = list(futures)
        yield from as_finished(futures, self._pool.cancel)

    def cancel(self) -> None:
        """Drop every evaluation not finished yet (Ray cannot tell those that started)."""
        self._pool.cancel(self._futures)

    def close(self) -> None:
        self._pool.close()


def as_finished(futures: dict[Future, int], cancel) -> Iterator[tuple[int, TrialResult, float]]:
    """(position, result, wall time [s]) of each of ``futures`` (future -> position) as it finishes, those
    finished together in position order; cancelled ones are left out. On leaving early, ``cancel`` is
    called with the futures not finished."""
    pending = set(futures)
    try:
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for future in sorted(done, key=futures.get):
                if not future.cancelled():
                    result, wall = future.result()
                    yield futures[future], result, wall
    finally:
        if pending:
            cancel(pending)


def cancel_each(futures) -> None:
    """Cancel each of ``futures`` that has not started."""
    for future in futures:
        future.cancel()


def make_backend(name: str, env_kwargs: dict[str, Any], workers: int, address: str | None = None,
                 parallel: str = "threads") -> Backend:
    """The backend called ``name`` (one of :data:`BACKEND_NAMES`); ``parallel``: the local backend's
    threads or processes."""
    check_backend(name, address)
    if name == "local":
        return LocalBackend(env_kwargs, workers, parallel)
    return RayBackend(env_kwargs, workers, address)
