"""One writer per run folder: the lock file, its holder's pid, and a stale lock taken over."""

from __future__ import annotations

import logging
import os
import subprocess
import sys
from pathlib import Path

import pytest

from oripixel_gym.run_folder.lock import LOCK_FILE, RunLock, RunLockedError

REPO = Path(__file__).resolve().parents[1]
HOLD = ("import sys\nfrom oripixel_gym.run_folder.lock import RunLock\n"
        "RunLock(sys.argv[1]).acquire()\nprint('held', flush=True)\nsys.stdin.read()\n")


def test_a_second_lock_is_refused_naming_the_folder_and_the_holder(tmp_path):
    with RunLock(tmp_path):
        assert (tmp_path / LOCK_FILE).read_text() == f"{os.getpid()}\n"
        with pytest.raises(RunLockedError) as refused:
            RunLock(tmp_path).acquire()
        assert refused.value.holder == os.getpid()
        assert f"run folder {str(tmp_path)!r} is in use: process {os.getpid()} is writing it" in str(refused.value)
    assert not (tmp_path / LOCK_FILE).exists()  # released: removed
    with RunLock(tmp_path) as lock:
        assert lock.stale_holder is None


def test_the_lock_of_a_killed_process_is_stale_and_taken_over(tmp_path, caplog):
    holder = subprocess.Popen([sys.executable, "-c", HOLD, str(tmp_path)], cwd=REPO, stdin=subprocess.PIPE,
                              stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline() == "held\n"
        with pytest.raises(RunLockedError, match=f"process {holder.pid} is writing it"):
            RunLock(tmp_path).acquire()
    finally:
        holder.kill()
        holder.communicate(timeout=60)
    assert (tmp_path / LOCK_FILE).read_text() == f"{holder.pid}\n"  # left behind by the killed holder
    with caplog.at_level(logging.WARNING, logger="oripixel_gym.run_folder.lock"), RunLock(tmp_path) as lock:
        assert lock.stale_holder == holder.pid
        assert (tmp_path / LOCK_FILE).read_text() == f"{os.getpid()}\n"
    assert f"took over the lock of process {holder.pid}" in caplog.text
