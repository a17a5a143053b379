"""Where the independent jobs of a run go: worker processes on this machine, or a Ray cluster.

Every batch of independent jobs (the trials of a sweep or of the fidelity gate, held-out episodes, the
optimiser's evaluations) is run by a *job pool*, :func:`job_pool`, used as a context manager:

- ``submit(fn, *args, **kwargs)``: a :class:`concurrent.futures.Future` of ``fn(*args, **kwargs)`` run
  in a worker process; ``fn`` is a module-level function (the worker imports it by name), its
  arguments and result are pickled;
- ``share(value)``: what to pass to ``submit`` in place of a value many jobs take (a model file): on
  Ray it is sent to the cluster once, locally it is the value;
- ``cancel(futures)``: drop the jobs of ``futures`` that have not started (on Ray, which cannot tell
  the running ones, every one not finished: it is interrupted); their futures are cancelled;
- ``stop()``: drop every job not finished, the running ones ended at once. Leaving the ``with`` block
  on an exception (a Ctrl-C) does this; :func:`~oripixel_gym.run_folder.workers.results_of` reads the
  futures of either pool and gives the results already complete before the interrupt, so a run that
  saves each result as it comes saves all that is done.

The backends (``--backend``, :data:`BACKENDS`):

- ``local`` (default): a :class:`~oripixel_gym.run_folder.workers.WorkerPool` of ``workers`` processes;
- ``ray``: a :class:`RayPool`, each job a Ray task of 1 CPU spread over the nodes (Ray's ``"SPREAD"``
  strategy: a job is CPU-bound, so a free CPU on another node beats a busy one here), on the cluster at ``address``
  (``--address``): ``"local"`` starts a private Ray instance of ``workers`` CPUs on this machine and
  shuts it down afterwards; ``"auto"`` (the cluster this machine is a node of), ``"HOST:PORT"`` (the
  head node's GCS port, 6379 unless ``ray start --port`` said otherwise) or ``"ray://HOST:10001"`` (Ray
  Client) connect to a running cluster and leave it running; None is Ray's own choice (``RAY_ADDRESS``,
  else a cluster started on this machine by ``ray start``, else a private instance). If this process
  is connected to Ray already, the pool uses that connection and leaves it open.

Either way the process that made the pool (the driver) gets every result and writes every file of the
run folder, under its lock; a worker writes nothing there. Every Ray node needs this package and its
dependencies installed as on the driver (same versions). Ray is imported only when the ray backend is
used (the ``ray`` extra), and this process keeps its own SIGTERM handler across ``ray.init``.
"""

from __future__ import annotations

import argparse
import importlib.util
import signal
import threading
from concurrent.futures import Future, InvalidStateError
from typing import Any, Callable

from .workers import WorkerPool

BACKENDS = ("local", "ray")
DEFAULT_BACKEND = "local"
RAY_INSTALL = "pip install 'oripixel-gym[ray]'"


def check_backend(backend: str, address: str | None, options: bool = False) -> None:
    """``ValueError`` unless ``backend`` is one of :data:`BACKENDS`, ``address`` is given only with the
    ray backend and Ray is installed for it; the message names the parameters (``options``: as the
    command-line options ``--backend`` and ``--address``)."""
    name, where, ray = ("--backend", "--address", "--backend ray") if options else ("backend", "address",
                                                                                   "backend='ray'")
    if backend not in BACKENDS:
        raise ValueError(f"{name} must be one of {BACKENDS}, got {backend!r}")
    if backend == "local" and address is not None:
        raise ValueError(f"{where} is only used by the ray backend ({ray})")
    if backend == "ray":
        check_ray(f"{name} 'ray'")


def check_ray(what: str) -> None:
    """``ValueError`` saying that ``what`` (the option that asks for Ray) needs it, unless Ray is installed."""
    if importlib.util.find_spec("ray") is None:
        raise ValueError(f"{what} needs Ray installed: {RAY_INSTALL}")


def add_backend_options(parser: argparse.ArgumentParser | argparse._ArgumentGroup, workers: str = "--workers") -> None:
    """``--backend`` and ``--address`` (check them with :func:`check_backend`); ``workers``: the option that
    sizes a private Ray instance (``--address local``)."""
    parser.add_argument("--backend", choices=BACKENDS, default=DEFAULT_BACKEND,
                        help="where the jobs run: local (this machine's cores, the default) or ray (the Ray "
                             "cluster at --address)")
    parser.add_argument("--address", help="the Ray cluster of --backend ray: 'auto' (the cluster this machine is a "
                                          "node of), 'HOST:PORT' (its head node), 'ray://HOST:10001' (Ray Client), "
                                          f"or 'local' (a private instance of {workers} CPUs, shut down after); "
                                          "default: RAY_ADDRESS, else a cluster started here by 'ray start', else "
                                          "a private instance")


def check_backend_options(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """:func:`check_backend` of a command line's ``--backend`` and ``--address``: a parser error (exit 2) naming
    them otherwise."""
    try:
        check_backend(args.backend, args.address, options=True)
    except ValueError as exc:
        parser.error(str(exc))


def import_ray():
    """The ``ray`` module; ``RuntimeError`` saying how to install it if it is missing."""
    try:
        import ray
    except ImportError as exc:
        raise RuntimeError(f"the ray backend needs Ray: {RAY_INSTALL}") from exc
    return ray


class RayConnection:
    """This process's connection to Ray at ``address`` (module docstring; ``num_cpus``: the CPUs of a
    private instance, ``address="local"``), or the one it has already. :meth:`close` disconnects only
    a connection this object opened (and shuts down the private instance it started)."""

    def __init__(self, address: str | None = None, num_cpus: int | None = None):
        self.ray = ray = import_ray()
        self.address = address
        self.owned = not ray.is_initialized()
        if self.owned:
            options: dict[str, Any] = {"address": address, "configure_logging": False}
            if address == "local":
                options.update(num_cpus=num_cpus, include_dashboard=False)
            main = threading.current_thread() is threading.main_thread()
            sigterm = signal.getsignal(signal.SIGTERM) if main else None
            try:
                ray.init(**options)
            finally:
                if main:  # ray.init sets a SIGTERM handler of its own: the command's stays
                    signal.signal(signal.SIGTERM, sigterm)

    def cpus(self) -> int:
        """The CPUs of the cluster, all nodes together."""
        return int(self.ray.cluster_resources().get("CPU", 0))

    def close(self) -> None:
        if self.owned and self.ray.is_initialized():
            self.ray.shutdown()
        self.owned = False


def _run(fn: Callable, *args: Any, **kwargs: Any) -> Any:
    """The body of every Ray task of a :class:`RayPool`: ``fn(*args, **kwargs)`` (Ray gives each argument
    that is a shared value's handle as the value)."""
    return fn(*args, **kwargs)


def _settle(future: Future, ray_future: Future) -> None:
    """Give ``future`` the outcome of ``ray_future`` (a Ray task's), unless it was cancelled."""
    try:
        error = ray_future.exception()
        if error is None:
            future.set_result(ray_future.result())
        else:
            future.set_exception(error)
    except InvalidStateError:
        pass  # cancelled meanwhile


class RayPool:
    """A job pool on a Ray cluster (module docstring): each job a Ray task of 1 CPU; ``workers`` sizes a
    private instance (``address="local"``), a running cluster runs as many jobs at once as it has CPUs."""

    def __init__(self, workers: int, address: str | None = None):
        self._connection = RayConnection(address, workers)
        self._ray = self._connection.ray
        self._task = self._ray.remote(num_cpus=1, scheduling_strategy="SPREAD")(_run)
        self._refs: dict[Future, Any] = {}  # the Ray task of each future not finished

    def submit(self, fn: Callable, /, *args: Any, **kwargs: Any) -> Future:
        ref = self._task.remote(fn, *args, **kwargs)
        future: Future = Future()
        self._refs[future] = ref
        future.add_done_callback(lambda done: self._refs.pop(done, None))
        ref.future().add_done_callback(lambda ray_future: _settle(future, ray_future))
        return future

    def share(self, value: Any) -> Any:
        return self._ray.put(value)

    def cancel(self, futures, force: bool = False) -> None:
        """Cancel the futures not finished and their Ray tasks (``force``: a running one's worker is killed,
        else it is interrupted)."""
        for future in list(futures):
            ref = self._refs.get(future)
            if ref is not None and future.cancel():
                self._ray.cancel(ref, force=force)

    def stop(self) -> None:
        self.cancel(list(self._refs), force=True)
        self.close()

    def close(self) -> None:
        self._connection.close()

    def __enter__(self) -> RayPool:
        return self

    def __exit__(self, exc_type, exc, tb) -> bool:
        if exc_type is not None:
            self.stop()
        else:
            self.close()
        return False


def job_pool(backend: str, workers: int, address: str | None = None,
             start_method: str = "spawn") -> WorkerPool | RayPool:
    """The job pool of ``backend`` (module docstring): ``workers`` local processes started by
    ``start_method``, or tasks on the Ray cluster at ``address``."""
    check_backend(backend, address)
    if backend == "local":
        return WorkerPool(workers, start_method)
    return RayPool(workers, address)
