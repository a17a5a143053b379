"""The run-folder mechanisms: atomic writes (a writer killed before its rename leaves the old file),
the JSON-lines journal (a cut last line healed, a damaged line or a repeated key refused naming the
file and the lines), and options compared with the stored run as parsed values."""

from __future__ import annotations

import json
import logging
import subprocess
import sys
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
