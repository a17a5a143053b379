"""``oripixel-optimize``: options derived from the settings, bad arguments, resume conflicts, SIGKILL
mid-batch then --resume, Ctrl-C, and one writer per run folder."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from small_envs import SMALL_SURFACE, cli_arguments

from baselines import RunLockedError, resume
from baselines.optimization.cli import build_parser, main, resume_conflicts
from baselines.optimization.journal import JOURNAL_FILE, PENDING_FILE, RUN_FILE
from baselines.optimization.run_config import RunConfig, run_option_fields
from baselines.optimization.runner import create_run, load_run, optimize
from oripixel_gym.core.config import TrialConfig, cli_setting_names, iter_settings
from oripixel_gym.run_folder.lock import LOCK_FILE
from oripixel_gym.sim.simulation import SurfaceSimulator

REPO = Path(__file__).resolve().parents[1]
TINY = ["--task", "y+", *cli_arguments(SMALL_SURFACE), "--settle", "0.1", "--workers", "1", "--no-progress"]

# Runs oripixel-optimize (arguments after the first two) and acts on itself right after the
# journal's LINES-th line is durable: "kill" (SIGKILL, as the system would), "interrupt" (SIGINT,
# as Ctrl-C would) or "hold" (go on holding the run folder until stdin closes). The act is
# triggered by the journal, so it does not race the run: the journal then has exactly LINES lines.
AFTER_LINES = """
import os, signal, sys
from baselines.optimization import cli, journal
signal.signal(signal.SIGINT, signal.default_int_handler)  # a shell's background job starts with SIGINT ignored
lines, act = int(sys.argv[1]), sys.argv[2]
append = journal.Journal.append
def append_then_act(self, record):
    append(self, record)
    if len(self) == lines:
        if act == "hold":
            sys.stdin.read()
        else:
            os.kill(os.getpid(), signal.SIGKILL if act == "kill" else signal.SIGINT)
journal.Journal.append = append_then_act
sys.exit(cli.main(sys.argv[3:]))
"""


@pytest.fixture
def no_simulation(monkeypatch):
    """Fail the test if anything is simulated."""
    def refuse(*args, **kwargs):
        raise AssertionError("a simulation started")

    monkeypatch.setattr(SurfaceSimulator, "run_trial", refuse)
    monkeypatch.setattr(SurfaceSimulator, "reset_to_settled", refuse)


def test_env_options_are_every_command_line_setting_of_a_trial():
    """Every setting config.py offers on a command line is an option, with its help and real default,
    and defaults to None (not given); nothing in baselines/ lists them."""
    actions = {a.dest: a for a in build_parser()._actions}
    env_group = next(g for g in build_parser()._action_groups if g.title.startswith("environment"))
    assert {a.dest for a in env_group._group_actions} == set(cli_setting_names())
    assert {"pitch", "start_yaw", "weights", "plate_on_leg", "joint_stiffness"} <= set(cli_setting_names())
    for name, default, meta in iter_settings():
        if name in cli_setting_names():
            assert actions[name].default is None
            assert meta["doc"] in actions[name].help
            if default is not None:
                assert f"(default: {default}" in actions[name].help


def test_run_options_come_from_runconfig():
    """The run options, their defaults and help are RunConfig's fields; optimize() shares the defaults."""
    import inspect

    actions = {a.dest: a for a in build_parser()._actions}
    signature = inspect.signature(optimize).parameters
    for name, f in run_option_fields().items():
        assert actions[name].default is None and f.metadata["doc"] in actions[name].help
        assert f.default is None or f"(default: {f.default})" in actions[name].help
        assert signature[name].default == f.default
    assert signature["task"].default == TrialConfig().task


def test_resume_compares_every_setting_with_the_stored_run(tmp_path):
    out = tmp_path / "run"
    create_run(out, RunConfig(env={"task": "y+", **SMALL_SURFACE, "pitch": 0.13, "plate_on_leg": True},
                              optimizer="random", budget=4, batch=2))
    config = load_run(out)

    def conflicts(*argv):
        return resume_conflicts(build_parser().parse_args(["--out", str(out), "--resume", *argv]), config)

    assert conflicts("--pitch", "0.13", "--mode", "fast", "--timestep", "0.0005", "--budget", "4",
                     "--task", "y+", "--plate-on-leg") == []  # the stored, resolved or default values
    assert conflicts("--pitch", "0.14", "--no-plate-on-leg", "--weights", "1", "0", "0", "0") == [
        "--weights 1.0 0.0 0.0 0.0 (the run has None)", "--pitch 0.14 (the run has 0.13)",
        "--plate-on-leg False (the run has True)"]  # in the order of the settings


def exit_code_and_error(argv, capsys) -> tuple[int, str]:
    with pytest.raises(SystemExit) as info:
        main(argv)
    return info.value.code, capsys.readouterr().err


@pytest.mark.parametrize("args,message", [
    (["--task", "z+"], "argument --task: invalid choice: 'z+'"),
    (["--budget", "0"], "--budget must be an integer >= 1, got 0"),
    (["--budget", "-3"], "--budget must be an integer >= 1, got -3"),
    (["--batch", "0"], "--batch must be an integer >= 1, got 0"),
    (["--optimizer", "cmaes", "--batch", "1"], "--batch must be an integer >= 2 (cmaes"),
    (["--early-stop", "0"], "--early-stop must be an integer >= 1, got 0"),
    (["--seed", "-1"], "--seed must be an integer >= 0"),
    (["--workers", "0"], "--workers must be an integer >= 1, got 0"),
    (["--duration", "0"], "--duration = 0.0 is outside its valid range [0.001, 600]"),
    (["--settle", "-1"], "--settle = -1.0 is outside its valid range [0.0, 60]"),
    (["--rows", "0"], "--rows = 0 is outside its valid range [1, 50]"),
    (["--friction", "-0.5"], "--friction = -0.5 is outside its valid range [0.0, 10.0]"),
    (["--control-rate", "0"], "--control-rate = 0.0 is outside its valid range"),
    (["--address", "auto"], "--address is only used by the ray backend"),
    (["--budget", "ten"], "argument --budget: invalid int value: 'ten'"),
])
def test_bad_arguments_exit_2_before_anything(tmp_path, capsys, no_simulation, args, message):
    out = tmp_path / "run"
    code, err = exit_code_and_error(["--out", str(out), *args], capsys)
    assert code == 2
    assert message in err
    assert not out.exists()


def test_unwritable_or_used_output_folder(tmp_path, capsys, no_simulation):
    blocker = tmp_path / "a-file"
    blocker.write_text("x")
    code, err = exit_code_and_error(["--out", str(blocker / "run"), "--budget", "4"], capsys)
    assert code == 2 and "--out" in err and "cannot be written" in err
    code, err = exit_code_and_error(["--out", str(blocker), "--budget", "4"], capsys)
    assert code == 2 and "is a file" in err
    used = tmp_path / "used"
    used.mkdir()
    (used / "notes.txt").write_text("keep me")
    code, err = exit_code_and_error(["--out", str(used), "--budget", "4"], capsys)
    assert code == 2 and "is not empty" in err
    assert sorted(p.name for p in used.iterdir()) == ["notes.txt"]
    code, err = exit_code_and_error(["--out", str(tmp_path / "nothing"), "--resume"], capsys)
    assert code == 2 and "holds no run to resume" in err


def test_resume_refuses_conflicting_options(tmp_path, capsys, no_simulation):
    out = tmp_path / "run"
    create_run(out, RunConfig(env={"task": "y+", **SMALL_SURFACE}, optimizer="random", budget=8, batch=4))
    code, err = exit_code_and_error(["--out", str(out), "--resume", "--budget", "20", "--task", "x+"], capsys)
    assert code == 2
    assert "--budget 20 (the run has 8)" in err and "--task x+ (the run has y+)" in err
    assert not (out / JOURNAL_FILE).exists()


def count_lines(path: Path) -> int:
    try:
        return path.read_bytes().count(b"\n")
    except FileNotFoundError:
        return 0


def cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "baselines.optimization.cli", *args]


def read_journal(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def after_lines(lines: int, act: str, *args: str) -> list[str]:
    """The command running oripixel-optimize ``args`` that acts (see AFTER_LINES) after ``lines`` journal lines."""
    return [sys.executable, "-c", AFTER_LINES, str(lines), act, *args]


def wait_for_lines(proc: subprocess.Popen, journal: Path, lines: int, timeout: float = 120) -> None:
    """Wait until ``journal`` has ``lines`` lines while ``proc`` runs (a generous timeout, not a race)."""
    deadline = time.monotonic() + timeout
    while count_lines(journal) < lines:
        assert proc.poll() is None, f"the run ended with {count_lines(journal)} of {lines} lines: {proc.communicate()}"
        assert time.monotonic() < deadline, f"no {lines} journal lines within {timeout} s"
        time.sleep(0.05)


def test_sigkill_mid_batch_then_resume_has_every_evaluation_once(tmp_path):
    """HEBO, 12 evaluations in batches of 4 on one worker; killed right after the 5th journal line,
    while batch 1 is partly journaled and its next evaluation runs.

    Batches after the first are HEBO model suggestions; the resumed journal must hold indices
    0..11 exactly once, and equal an uninterrupted run's (resume changes nothing)."""
    args = [*TINY, "--duration", "1.0", "--budget", "12", "--batch", "4"]
    killed = tmp_path / "killed"
    journal = killed / JOURNAL_FILE
    seen = 5  # journal lines when the kill comes
    proc = subprocess.run(after_lines(seen, "kill", *args, "--out", str(killed)), cwd=REPO,
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=120)
    assert proc.returncode == -signal.SIGKILL, proc.stderr
    left = read_journal(journal)
    assert seen <= len(left) < 12 and (killed / PENDING_FILE).exists()
    assert len(left) == seen
    assert (killed / LOCK_FILE).read_text().strip().isdigit()  # the dead writer's lock, stale
    with open(journal, "a") as fh:
        fh.write('{"i": 99, "batch"')  # as if the kill had hit a write

    resumed = subprocess.run(cli("--resume", "--out", str(killed), "--no-progress"), cwd=REPO,
                             capture_output=True, text=True, timeout=120)
    assert resumed.returncode == 0, resumed.stderr
    assert "12 of 12 evaluations" in resumed.stdout
    records = read_journal(journal)
    assert sorted(r["i"] for r in records) == list(range(12))
    assert len({tuple(r["params"].values()) for r in records}) == 12
    assert [r["i"] for r in records[:len(left)]] == [r["i"] for r in left]  # nothing rewritten
    assert not (killed / PENDING_FILE).exists()

    reference = tmp_path / "reference"
    done = subprocess.run(cli(*args, "--out", str(reference)), cwd=REPO, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    expected = {r["i"]: (r["params"], r["reward"]) for r in read_journal(reference / JOURNAL_FILE)}
    assert {r["i"]: (r["params"], r["reward"]) for r in records} == expected
    assert json.loads((killed / RUN_FILE).read_text())["config"]["optimizer"] == "hebo"


def test_ctrl_c_keeps_finished_evaluations_and_writes_outputs(tmp_path):
    """SIGINT right after the 3rd journal line."""
    out = tmp_path / "run"
    args = [*TINY, "--duration", "1.0", "--budget", "12", "--batch", "4", "--optimizer", "random", "--seed", "7"]
    proc = subprocess.run(after_lines(3, "interrupt", *args, "--out", str(out)), cwd=REPO, capture_output=True,
                          text=True, timeout=120)
    err = proc.stderr
    assert proc.returncode == 130, err
    assert "oripixel-optimize --resume --out" in err
    records = read_journal(out / JOURNAL_FILE)
    best = json.loads((out / "best.json").read_text())
    assert 3 <= best["evaluations"] == len(records) < 12 and not best["complete"]
    assert len((out / "evaluations.csv").read_text().splitlines()) == len(records) + 1
    done = subprocess.run(cli("--resume", "--out", str(out), "--no-progress"), cwd=REPO, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert sorted(r["i"] for r in read_journal(out / JOURNAL_FILE)) == list(range(12))


def test_a_second_writer_is_refused_while_a_run_is_written(tmp_path):
    """Two real processes: while the first writes the run, a second --resume exits 2 naming the
    folder and the writer's pid and touches nothing, and so does resume() from this process."""
    out = tmp_path / "run"
    args = [*TINY, "--duration", "0.3", "--budget", "4", "--batch", "2", "--optimizer", "random", "--seed", "7"]
    writer = subprocess.Popen(after_lines(1, "hold", *args, "--out", str(out)), cwd=REPO, stdin=subprocess.PIPE,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        wait_for_lines(writer, out / JOURNAL_FILE, 1)
        second = subprocess.run(cli("--resume", "--out", str(out), "--no-progress"), cwd=REPO, capture_output=True,
                                text=True, timeout=120)
        assert second.returncode == 2, second.stderr
        assert f"run folder {str(out)!r} is in use: process {writer.pid} is writing it" in second.stderr
        assert "Traceback" not in second.stderr
        with pytest.raises(RunLockedError, match=f"process {writer.pid}"):
            resume(out, progress=False)
        assert count_lines(out / JOURNAL_FILE) == 1
    finally:
        _, err = writer.communicate(timeout=120)  # closes the writer's stdin: it goes on
    assert writer.returncode == 0, err
    assert sorted(r["i"] for r in read_journal(out / JOURNAL_FILE)) == list(range(4))
    assert not (out / LOCK_FILE).exists()
    done = subprocess.run(cli("--resume", "--out", str(out), "--no-progress"), cwd=REPO, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0 and "4 of 4 evaluations" in done.stdout, done.stderr


@pytest.mark.parametrize("content,reason", [
    ("{not json", "not valid JSON"), ("[1, 2]", "not a JSON object"),
    ('{"format": 1, "config": {"env": {}, "budget": 4}}', "no field 'optimizer'"),
    ('{"format": 1, "config": {"env": {}, "optimizer": "random", "budget": -3, "batch": 2, "seed": 0, '
     '"early_stop": null}}', "budget must be an integer >= 1, got -3"),
])
def test_a_garbage_run_file_is_named(tmp_path, capsys, no_simulation, content, reason):
    out = tmp_path / "run"
    out.mkdir()
    (out / RUN_FILE).write_text(content)
    assert main(["--out", str(out), "--resume"]) == 1
    err = capsys.readouterr().err
    assert f"error: {out / RUN_FILE}: " in err and reason in err
