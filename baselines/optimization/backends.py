"""Where a batch of parameter sets is evaluated: this machine's threads, or a Ray cluster.

A backend's :meth:`evaluate` yields ``(position, TrialResult, wall_time [s])`` as each
evaluation finishes, so the run can journal it at once; :meth:`cancel` drops the evaluations of the
batch that have not started (a run at its time limit), and :meth:`evaluate` then ends once the
running ones are yielded. Both backends run
:class:`oripixel_gym.sim.evaluation.BatchEvaluator`, whose results equal sequential
``OriPixel-v0.step`` calls bit for bit; infeasible parameter sets come back without simulation.
"""

from __future__ import annotations

import json
import time
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from typing import Any, Iterator, Protocol, Sequence

import numpy as np

from oripixel_gym.core.trial import TrialResult
from oripixel_gym.sim.evaluation import BatchEvaluator

BACKEND_NAMES = ("local", "ray")
DEFAULT_BACKEND = "local"  # this machine's threads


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
        pending = set(futures)
        try:
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in sorted(done, key=futures.get):
                    if not future.cancelled():
                        result, wall = future.result()
                        yield futures[future], result, wall
        finally:
            for future in pending:
                future.cancel()

    def cancel(self) -> None:
        for future in self._futures:
            future.cancel()  # only those not started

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
    """Each evaluation is a Ray task (1 CPU) on a Ray cluster.

    ``address``: that of an existing cluster (``"auto"``, ``"ray://host:10001"``, ``"host:6379"``),
    ``"local"`` to start a private local instance with ``workers`` CPUs, or None for Ray's default
    (``RAY_ADDRESS`` if set, else a new local instance). Connects only if Ray is not initialised
    already, and disconnects on :meth:`close` only what it connected. The workers need
    ``oripixel-gym`` installed (the same version) to import this module.
    """

    def __init__(self, env_kwargs: dict[str, Any], workers: int, address: str | None = None):
        try:
            import ray
        except ImportError as exc:
            raise RuntimeError("the ray backend needs Ray: pip install 'oripixel-gym[ray]'") from exc
        self._ray = ray
        self._owns_connection = not ray.is_initialized()
        if self._owns_connection:
            if address == "local":
                ray.init(num_cpus=workers, include_dashboard=False, configure_logging=False)
            else:
                ray.init(address=address, configure_logging=False)
        self._task = ray.remote(num_cpus=1)(evaluate_on_worker)
        self._env = ray.put(env_kwargs)
        self._pending: list = []

    def evaluate(self, params: Sequence[np.ndarray]) -> Iterator[tuple[int, TrialResult, float]]:
        refs = {self._task.remote(self._env, np.asarray(p, float)): j for j, p in enumerate(params)}
        self._pending = list(refs)
        try:
            while self._pending:
                done, self._pending = self._ray.wait(self._pending, num_returns=1)
                for ref in done:
                    result, wall = self._ray.get(ref)
                    yield refs[ref], result, wall
        finally:
            for ref in self._pending:
                self._ray.cancel(ref)

    def cancel(self) -> None:
        """Drop every evaluation not finished yet (Ray cannot tell those that started)."""
        for ref in self._pending:
            self._ray.cancel(ref)
        self._pending = []

    def close(self) -> None:
        if self._owns_connection and self._ray.is_initialized():
            self._ray.shutdown()


def make_backend(name: str, env_kwargs: dict[str, Any], workers: int, address: str | None = None,
                 parallel: str = "threads") -> Backend:
    """The backend called ``name`` (one of :data:`BACKEND_NAMES`); ``parallel``: the local backend's
    threads or processes."""
    if name == "local":
        if address is not None:
            raise ValueError("address is only used by the ray backend")
        return LocalBackend(env_kwargs, workers, parallel)
    if name == "ray":
        return RayBackend(env_kwargs, workers, address)
    raise ValueError(f"backend must be one of {BACKEND_NAMES}, got {name!r}")
