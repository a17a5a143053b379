"""One writer per run folder: an exclusive lock held by the process that writes the run.

While a process runs (or resumes) a run, it holds ``run.lock`` in the run folder: a file
locked with ``fcntl.flock`` that holds the process id. A second writer (another
``oripixel-optimize --resume``, or :func:`baselines.resume` in another process or thread) is
refused with :class:`RunLockedError` naming the folder and the holder's pid, before it reads or
writes anything. The kernel drops the lock when its holder dies, so a lock file left by a killed
process is stale: the next writer takes it over (and logs that it did). The file is removed
when the run lets go of it.
"""

from __future__ import annotations

import fcntl
import logging
import os
import sys
import time
from pathlib import Path
from typing import Callable, TypeVar

from .files import RunFolderError

LOCK_FILE = "run.lock"

LOG = logging.getLogger(__name__)


class RunLockedError(RuntimeError):
    """The run folder is being written by another process (or another writer in this one)."""

    def __init__(self, run_dir: Path, holder: int | None):
        self.run_dir, self.holder = run_dir, holder
        who = "another process" if holder is None else f"process {holder}"
        super().__init__(f"run folder {str(run_dir)!r} is in use: {who} is writing it (lock {run_dir / LOCK_FILE}). "
                         f"Wait for it to finish or stop it, then resume.")


def _pid_in(fd: int) -> int | None:
    """The pid a lock file holds, or None if it holds none (yet)."""
    text = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
    return int(text) if text.isdigit() else None


class RunLock:
    """The exclusive lock of the run folder ``run_dir``, as a context manager.

    ``stale_holder``: after :meth:`acquire`, the pid a stale lock file named (a killed writer's),
    or None.
    """

    def __init__(self, run_dir: str | os.PathLike):
        self.run_dir = Path(run_dir)
        self.path = self.run_dir / LOCK_FILE
        self.stale_holder: int | None = None
        self._fd: int | None = None

    def acquire(self) -> None:
        """Take the lock, or raise :class:`RunLockedError` at once if a live writer holds it."""
        if self._fd is not None:
            raise RuntimeError(f"{self.path} is already held by this RunLock")
        while True:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                holder = self._holder(fd)
                os.close(fd)
                raise RunLockedError(self.run_dir, holder) from None
            if self._is_current(fd):
                break
            os.close(fd)  # the previous holder removed the file between our open and lock: lock the new one
        self.stale_holder = _pid_in(fd)
        if self.stale_holder is not None:
            LOG.warning("%s: took over the lock of process %d, which no longer holds it (killed?)",
                        self.run_dir, self.stale_holder)
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode("ascii"), 0)
        os.fsync(fd)
        self._fd = fd

    def release(self) -> None:
        """Remove the lock file and let go of the lock (nothing if not held)."""
        if self._fd is None:
            return
        try:
            self.path.unlink(missing_ok=True)  # while still locked, so no one locks a file about to vanish
        finally:
            os.close(self._fd)
            self._fd = None

    def _is_current(self, fd: int) -> bool:
        """True if ``fd`` is still the file at :attr:`path` (not one a releasing holder just unlinked)."""
        try:
            on_disk = os.stat(self.path)
        except FileNotFoundError:
            return False
        held = os.fstat(fd)
        return (on_disk.st_dev, on_disk.st_ino) == (held.st_dev, held.st_ino)

    @staticmethod
    def _holder(fd: int) -> int | None:
        """The holder's pid; it writes it right after locking, so wait a moment for an empty file."""
        for _ in range(20):
            pid = _pid_in(fd)
            if pid is not None:
                return pid
            time.sleep(0.01)
        return None

    def __enter__(self) -> "RunLock":
        self.acquire()
        return self

    def __exit__(self, *exc_info) -> None:
        self.release()


T = TypeVar("T")


def run_locked(prog: str, run_dir: Path, body: Callable[[], T], finished: str, journal: Path) -> tuple[int, T | None]:
    """``body()`` run holding ``run_dir``'s :class:`RunLock`, as a command's exit status and its result:
    0 and the result; 2 when another writer holds the folder or a file of it is damaged (said as
    ``PROG: error: ...``); 130 on Ctrl-C, saying that every finished ``finished`` (episode, trial) is in
    ``journal`` and that running the same command again runs the rest."""
    try:
        with RunLock(run_dir):
            return 0, body()
    except (RunLockedError, RunFolderError) as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2, None
    except KeyboardInterrupt:
        print(f"\ninterrupted; every finished {finished} is in {journal}: rerun the same command to run the rest",
              file=sys.stderr)
        return 130, None
