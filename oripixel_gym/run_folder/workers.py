"""Worker processes of a long run: deaf to Ctrl-C, gone with the run, and stopped at once when the run stops.

A Ctrl-C in a terminal sends SIGINT to the whole process group, the workers included; a run is
killed (SIGKILL, the OOM killer) without a chance to stop its workers. So:

- :class:`WorkerPool`: a ``ProcessPoolExecutor`` whose workers start in a fresh interpreter (``spawn``
  or ``forkserver``, never ``fork``: they hold no copy of the run folder's lock or open journal) and
  ignore SIGINT from birth (the run's process alone handles it: it saves what is done and exits);
  leaving its ``with`` block on an exception (a ``KeyboardInterrupt`` included) cancels the jobs not
  started and ends the running ones at once instead of waiting for them; it is the ``local`` job pool
  of :mod:`oripixel_gym.run_folder.cluster` (the ``ray`` one runs the same jobs on a Ray cluster);
- :func:`results_of`: the results of its jobs as they complete (or in order); on a
  ``KeyboardInterrupt`` the results already complete come first, then the interrupt, so a caller
  that saves each result as it comes saves all that is done;
- :func:`end_with_parent`: called in a worker (each :class:`WorkerPool` worker; the ``SubprocVecEnv``
  workers of ``oripixel-train``), it ends the worker once the process that started it is gone,
  without a word: what it would print then (the traceback of its broken connection to the run)
  is dropped.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import sys
import threading
from concurrent.futures import Future, ProcessPoolExecutor, as_completed
from contextlib import contextmanager
from multiprocessing.connection import wait
from typing import IO, Any, Iterator, Sequence


class _SilentWhenOrphaned:
    """A worker's ``sys.stderr``: ``stream`` while the worker's parent lives, nothing once it is gone."""

    def __init__(self, stream: IO[str], parent_sentinel: int):
        self._stream, self._parent_sentinel = stream, parent_sentinel

    def write(self, text: str) -> int:
        if wait([self._parent_sentinel], timeout=0):  # readable: the parent is gone
            return len(text)
        return self._stream.write(text)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


def end_with_parent() -> None:
    """In a worker process started by :mod:`multiprocessing`: once the process that started it is gone
    (killed), its stderr writes nothing and a thread ends it (``os._exit``) as soon as it holds the
    interpreter. Nothing if this process was not started by :mod:`multiprocessing`."""
    parent = multiprocessing.parent_process()
    if parent is None:
        return
    sys.stderr = _SilentWhenOrphaned(sys.stderr, parent.sentinel)

    def watch() -> None:
        wait([parent.sentinel])
        os._exit(1)

    threading.Thread(target=watch, name="end-with-parent", daemon=True).start()


def _start_worker() -> None:
    """A :class:`WorkerPool` worker's initializer: SIGINT ignored (also in a worker of a forkserver that
    was started before) and :func:`end_with_parent`."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    end_with_parent()


@contextmanager
def _sigint_deferred_and_ignored() -> Iterator[None]:
    """While the block runs, a process started inherits an ignored SIGINT; a SIGINT this process gets
    meanwhile is held back (blocked) and handled after the block."""
    if threading.current_thread() is not threading.main_thread():
        yield  # signal handlers belong to the main thread; a pool driven from another gets them at init
        return
    blocked = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    handler = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, handler)
        signal.pthread_sigmask(signal.SIG_SETMASK, blocked)


class WorkerPool(ProcessPoolExecutor):
    """``max_workers`` worker processes for the jobs of a long run (module docstring), as a context
    manager; ``start_method`` ``"spawn"`` (default) or ``"forkserver"``."""

    def __init__(self, max_workers: int, start_method: str = "spawn"):
        if start_method not in ("spawn", "forkserver"):
            raise ValueError(f"start_method must be 'spawn' or 'forkserver', got {start_method!r}")
        super().__init__(max_workers, mp_context=multiprocessing.get_context(start_method),
                         initializer=_start_worker)

    def submit(self, fn, /, *args, **kwargs) -> Future:
        with _sigint_deferred_and_ignored():  # the workers start here, deaf to SIGINT from their first instruction
            return super().submit(fn, *args, **kwargs)

    def share(self, value: Any) -> Any:
        """``value``, to pass to :meth:`submit` (the job pools' interface, :mod:`~oripixel_gym.run_folder.cluster`)."""
        return value

    def cancel(self, futures: Sequence[Future]) -> None:
        """Cancel the jobs of ``futures`` that have not started."""
        for future in futures:
            future.cancel()

    def stop(self) -> None:
        """Cancel the jobs not started, end the running ones (their workers get SIGTERM) and wait for the
        workers to be gone."""
        processes = list((self._processes or {}).values())  # no public API ends running jobs before Python 3.14
        self.shutdown(wait=False, cancel_futures=True)
        for process in processes:
            process.terminate()
        for process in processes:
            process.join()

    def __exit__(self, exc_type, exc, tb) -> bool:
        if exc_type is not None:
            self.stop()
            return False
        return super().__exit__(exc_type, exc, tb)


def results_of(futures: Sequence[Future], in_order: bool = False) -> Iterator[Any]:
    """The results of ``futures`` as they complete (``in_order``: in the order given); a job's exception
    is raised when its turn comes. On a ``KeyboardInterrupt`` while waiting, the results that are
    complete and not yet given come first (in the order given), then the interrupt is raised again."""
    given: set[Future] = set()
    try:
        for future in futures if in_order else as_completed(futures):
            result = future.result()
            given.add(future)
            yield result
    except KeyboardInterrupt:
        for future in futures:
            if future not in given and future.done() and not future.cancelled() and future.exception() is None:
                given.add(future)
                yield future.result()
        raise
