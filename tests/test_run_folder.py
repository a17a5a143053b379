"""The run-folder mechanisms: atomic writes (a writer killed before its rename leaves the old file),
the JSON-lines journal (a cut last line healed, a damaged line or a repeated key refused naming the
file and the lines), and options compared with the stored run as parsed values."""

from __future__ import annotations

import json
import logging
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from oripixel_gym.run_folder.files import (
    RunFolderError,
    atomic_write,
    read_json,
    write_bytes_atomic,
    write_json_atomic,
    write_text_atomic,
)
from oripixel_gym.run_folder.journal import Journal, JournalError, read_journal
from oripixel_gym.run_folder.options import argument_parser, conflicts_message, given_options, option_conflicts

REPO = Path(__file__).resolve().parents[1]

# Writes half of a new version of the file in argv[1] through atomic_write, then is killed (SIGKILL)
# before the rename, as the system would kill it.
KILLED_MID_WRITE = """
import os, signal, sys
from oripixel_gym.run_folder.files import atomic_write
with atomic_write(sys.argv[1]) as fh:
    fh.write(b'{"version": 2, "half')
    fh.flush()
    os.kill(os.getpid(), signal.SIGKILL)
"""


def test_a_writer_killed_before_the_rename_leaves_the_old_file(tmp_path):
    path = tmp_path / "state.json"
    write_json_atomic(path, {"version": 1})
    proc = subprocess.run([sys.executable, "-c", KILLED_MID_WRITE, str(path)], cwd=REPO, timeout=60)
    assert proc.returncode == -9
    assert read_json(path) == {"version": 1}
    left = [p.name for p in tmp_path.iterdir() if p != path]
    assert len(left) == 1 and left[0].startswith(".state.json.") and left[0].endswith(".tmp")  # hidden, never read
    write_json_atomic(path, {"version": 3})
    assert read_json(path) == {"version": 3} and (tmp_path / left[0]).read_bytes() == b'{"version": 2, "half'


def test_a_failing_writer_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "arrays.npz"
    with atomic_write(path) as fh:
        np.savez(fh, a=np.arange(3))
    with pytest.raises(RuntimeError, match="disk full"):
        with atomic_write(path) as fh:
            fh.write(b"PK half a zip")
            raise RuntimeError("disk full")
    np.testing.assert_array_equal(np.load(path)["a"], np.arange(3))
    assert [p.name for p in tmp_path.iterdir()] == ["arrays.npz"]


def test_the_writes_give_what_they_say(tmp_path):
    write_text_atomic(tmp_path / "t.txt", "héllo\n")
    write_bytes_atomic(tmp_path / "b.bin", b"\x00\xff")
    write_json_atomic(tmp_path / "j.json", {"a": [1, 2.5]})
    assert (tmp_path / "t.txt").read_text(encoding="utf-8") == "héllo\n"
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\xff"
    assert (tmp_path / "j.json").read_text() == json.dumps({"a": [1, 2.5]}, indent=2) + "\n"
    with atomic_write(tmp_path / "c.csv", "w", newline="") as fh:
        fh.write("a,b\r\n")
    assert (tmp_path / "c.csv").read_bytes() == b"a,b\r\n"


def test_read_json_names_a_file_that_is_not_json(tmp_path):
    (tmp_path / "table.json").write_text('{"cases": [')
    with pytest.raises(RunFolderError, match=rf"{tmp_path / 'table.json'}: not valid JSON"):
        read_json(tmp_path / "table.json")


def episode(record):
    """A key as a command's journal may use: (controller, episode)."""
    if not isinstance(record.get("episode"), int):
        raise ValueError(f"no episode number: episode must be an integer, got {record.get('episode')!r}")
    return record.get("controller"), record["episode"]


def finite_return(record):
    if not isinstance(record.get("return"), float) or not np.isfinite(record["return"]):
        raise ValueError(f"return must be a finite number, got {record.get('return')!r}")
    return record


def lines(*records):
    return "".join(json.dumps(r) + "\n" for r in records)


def test_the_journal_heals_a_cut_last_line_and_appends_on_a_clean_one(tmp_path, caplog):
    path = tmp_path / "episodes.jsonl"
    with Journal(path, episode, validate=finite_return, what="episode") as journal:
        journal.append({"controller": "scripted", "episode": 1, "return": 2.0})
        journal.append({"controller": "scripted", "episode": 0, "return": 1.0})
        with pytest.raises(JournalError, match=r"episode \('scripted', 1\) is already in the journal"):
            journal.append({"controller": "scripted", "episode": 1, "return": 3.0})
        with pytest.raises(JournalError, match="episode .* cannot be journaled: return must be a finite number"):
            journal.append({"controller": "scripted", "episode": 2, "return": float("nan")})
    with open(path, "a") as fh:
        fh.write('{"controller": "scripted", "episode": 2, "ret')  # killed while writing
    with caplog.at_level(logging.WARNING):
        assert [r["episode"] for r in read_journal(path, episode)] == [0, 1]
    assert f"{path}: line 3 is cut short" in caplog.text and "ignored" in caplog.text
    caplog.clear()
    with caplog.at_level(logging.WARNING), Journal(path, episode, validate=finite_return) as journal:
        assert [r["episode"] for r in journal.records] == [0, 1] and ("scripted", 0) in journal and len(journal) == 2
        journal.append({"controller": "scripted", "episode": 2, "return": 0.5})
    assert f"{path}: line 3 is cut short" in caplog.text and "cut off the file" in caplog.text
    assert [json.loads(line)["episode"] for line in path.read_text().splitlines()] == [1, 0, 2]
    path.write_text(lines({"episode": 0, "return": 1.0}) + "garbage\n")  # cut short, then newline-terminated
    assert [r["episode"] for r in read_journal(path, episode, repair=True)] == [0]
    assert path.read_text() == lines({"episode": 0, "return": 1.0})


@pytest.mark.parametrize("middle,reason", [
    ("garbage", "line 2 is not valid JSON"), ("[1, 2]", "line 2: not a JSON object"),
    ('{"episode": "x"}', "line 2: no episode number"),
    ('{"episode": 5, "return": NaN}', r"line 2 \(episode \(None, 5\)\): return must be a finite number"),
])
def test_the_journal_refuses_a_damaged_line_in_the_middle_naming_the_file_and_line(tmp_path, middle, reason):
    path = tmp_path / "episodes.jsonl"
    path.write_text(lines({"episode": 0, "return": 1.0}) + middle + "\n" + lines({"episode": 1, "return": 2.0}))
    before = path.read_bytes()
    with pytest.raises(JournalError, match=f"{path}: {reason}"):
        Journal(path, episode, validate=finite_return, what="episode")
    assert path.read_bytes() == before  # nothing cut, nothing appended


def test_the_journal_refuses_a_key_on_two_lines_naming_both(tmp_path):
    path = tmp_path / "episodes.jsonl"
    path.write_text(lines({"episode": 0, "return": 1.0}, {"episode": 1, "return": 2.0}, {"episode": 0, "return": 1.0}))
    with pytest.raises(JournalError, match=rf"{path}: episode \(None, 0\) appears twice \(lines 1 and 3\)"):
        read_journal(path, episode, what="episode")


def test_given_options_are_parsed_values_and_abbreviations_are_refused(capsys):
    parser = argument_parser(prog="train")
    parser.add_argument("--timesteps", type=int, default=100)
    parser.add_argument("--algo", choices=("sac", "ppo"), default="sac")
    parser.add_argument("--no-progress", dest="progress", action="store_false")
    parser.add_argument("--env", action="append", default=[])
    for abbreviated in (["--timestep", "230"], ["--alg", "ppo"]):
        with pytest.raises(SystemExit) as info:
            parser.parse_args(abbreviated)
        assert info.value.code == 2 and f"unrecognized arguments: {' '.join(abbreviated)}" in capsys.readouterr().err
    assert given_options(parser, ["--timesteps=230", "--no-progress"]) == {"timesteps": 230, "progress": False}
    assert given_options(parser, ["--env", "a=1", "--env", "b=2"]) == {"env": ["a=1", "b=2"]}
    assert vars(parser.parse_args([])) == {"timesteps": 100, "algo": "sac", "progress": True, "env": []}
    stored = {"timesteps": 230, "algo": "sac", "progress": True}
    conflicts = option_conflicts(given_options(parser, ["--timesteps", "0230", "--algo", "ppo"]), stored)
    assert conflicts == ["--algo ppo (the run has sac)"]  # 0230 parses as the stored 230
    assert option_conflicts({"timesteps": 200}, stored, same=lambda name, value: value <= stored[name]) == []
    assert conflicts_message("runs/a", conflicts) == ("--resume: options conflict with the run in runs/a: --algo ppo "
                                                      "(the run has sac). Drop them, or start a new run in another "
                                                      "folder.")


# --- worker processes (run_folder.workers) -------------------------------------------------------------
# A run on a WorkerPool of 2: jobs of 60 s, 0 s and 60 s (each marks a file when it ends), in order or as
# completed (argv[2]); prints each result it gets, "interrupted" on a Ctrl-C (exit 130). A worker takes 2 s
# to start (it imports this script), and marks a file when it begins to.
POOL_RUN = """
import os, sys, time
from pathlib import Path
from oripixel_gym.run_folder.workers import WorkerPool, results_of

if __name__ == "__mp_main__":
    (Path(sys.argv[1]) / f"starting-{os.getpid()}").write_text("")
    time.sleep(2.0)

def job(seconds, marker):
    time.sleep(seconds)
    Path(marker).write_text("done")
    return seconds

if __name__ == "__main__":
    folder, in_order = Path(sys.argv[1]), sys.argv[2] == "in-order"
    try:
        with WorkerPool(2) as pool:
            futures = [pool.submit(job, s, folder / f"job{k}") for k, s in enumerate((60.0, 0.0, 60.0))]
            for result in results_of(futures, in_order=in_order):
                print(result, flush=True)
    except KeyboardInterrupt:
        print("interrupted", flush=True)
        sys.exit(130)
"""


def start_pool_run(tmp_path: Path, order: str) -> subprocess.Popen:
    script = tmp_path / "pool_run.py"
    script.write_text(POOL_RUN)
    return subprocess.Popen([sys.executable, str(script), str(tmp_path), order], cwd=REPO, start_new_session=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_until(condition, what: str, seconds: float = 60.0) -> None:
    deadline = time.monotonic() + seconds
    while not condition():
        assert time.monotonic() < deadline, f"no {what} within {seconds} s"
        time.sleep(0.01)


def test_ctrl_c_while_the_workers_start_reaches_only_the_run_which_ends_its_jobs_at_once(tmp_path):
    run = start_pool_run(tmp_path, "as-completed")
    try:
        wait_until(lambda: list(tmp_path.glob("starting-*")), "starting worker")
        os.killpg(run.pid, signal.SIGINT)  # as a terminal's Ctrl-C, while a worker is still starting
        out, err = run.communicate(timeout=60)  # the 60 s jobs are ended, not waited for
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
    assert run.returncode == 130 and out.splitlines()[-1] == "interrupted"
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert not (tmp_path / "job0").exists() and not (tmp_path / "job2").exists()


def test_on_ctrl_c_the_results_already_complete_come_first(tmp_path):
    run = start_pool_run(tmp_path, "in-order")  # job 1 (0 s) ends first but comes after job 0 (60 s)
    try:
        wait_until(lambda: (tmp_path / "job1").exists(), "finished job")
        time.sleep(0.5)  # its result reaches the run
        os.killpg(run.pid, signal.SIGINT)
        out, err = run.communicate(timeout=60)
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
    assert run.returncode == 130 and out.splitlines() == ["0.0", "interrupted"]
    assert "Traceback" not in err, err


def test_workers_end_without_a_word_when_their_run_is_killed(tmp_path):
    run = start_pool_run(tmp_path, "as-completed")
    try:
        wait_until(lambda: (tmp_path / "job1").exists(), "finished job")
        os.kill(run.pid, signal.SIGKILL)  # the run only: its workers are left running their 60 s jobs
        _, err = run.communicate(timeout=30)  # until the last worker has closed stderr: they are gone
    finally:
        if run.poll() is None:
            run.kill()
    assert "Traceback" not in err, err


# A worker in the manner of SB3's SubprocVecEnv: it answers on a pipe and stops on EOFError only; the parent
# is killed while the worker's answer is unread, so the worker's next recv fails with ConnectionResetError.
ORPHANED_PIPE_WORKER = """
import multiprocessing, os, signal, sys, time
from oripixel_gym.run_folder.workers import end_with_parent

def worker(remote, parent_remote):
    parent_remote.close()
    end_with_parent()
    while True:
        try:
            remote.send(remote.recv())
        except EOFError:
            break

if __name__ == "__main__":
    context = multiprocessing.get_context("forkserver")
    remote, work_remote = context.Pipe()
    process = context.Process(target=worker, args=(work_remote, remote), daemon=True)
    process.start()
    work_remote.close()
    remote.send("ping")
    remote.poll(60)  # the answer is waiting, unread
    os.kill(os.getpid(), signal.SIGKILL)
"""


def test_a_pipe_worker_whose_parent_is_killed_ends_without_a_traceback(tmp_path):
    script = tmp_path / "pipe_worker.py"
    script.write_text(ORPHANED_PIPE_WORKER)
    run = subprocess.run([sys.executable, str(script)], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert run.returncode == -9
    assert "Traceback" not in run.stderr and "ConnectionResetError" not in run.stderr, run.stderr
