"""The validation curve over kills and damage: its own folder beside the training run (RUN/validation/)
with its own lock, a journal of (checkpoint, episode) results that resumes without a repeat or a loss,
heals a cut last line and refuses a damaged one naming the file and line, and --env checked as parsed
values against the folder's."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("stable_baselines3")

from small_envs import SMALL_SURFACE  # noqa: E402

from baselines.learning import train, validation_curve  # noqa: E402
from oripixel_gym.run_folder.lock import RunLock  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
# A PPO run of 16 decisions on 3 x 3 modules, plate ii, 1 s episodes: checkpoints at 8 and 16 decisions.
TRAIN_ENV = [arg for name, value in {**SMALL_SURFACE, "obj": '"ii"', "max_time": 1.0, "settle": 0.2,
                                     "object_scale_range": "null", "object_mass_range": "null"}.items()
             for arg in ("--env", f"{name}={value}")]
TRAIN_ARGS = ["--timesteps", "16", "--checkpoint-every", "8", "--n-envs", "1", "--no-progress", "--algo", "ppo",
              "--set", "n_steps=8", "--set", "batch_size=8", "--set", "n_epochs=1", *TRAIN_ENV]
# Both checkpoints and the scripted controller on 2 validation episodes of plate ii: 3 jobs of 2 episodes.
ENV = ["--env", "max_time=1.0", "--env", "settle=0.2", "--env", f"rows={SMALL_SURFACE['rows']}",
       "--env", f"cols={SMALL_SURFACE['cols']}"]
VALIDATION_ARGS = ["--checkpoints", "2", "--episodes", "2", "--objects", "ii", "--workers", "1", *ENV]


def exit_status(run, args=VALIDATION_ARGS):
    """The validation curve's exit status on ``run``, also when it exits through the parser."""
    try:
        return validation_curve.main(["--run", str(run), *args])
    except SystemExit as exc:
        return exc.code


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """A training run without a validation (``trained``) and a copy of it with a clean one (``clean``),
    and the clean one's episodes.jsonl lines."""
    trained = tmp_path_factory.mktemp("trained") / "run"
    assert train.main(["--out", str(trained), *TRAIN_ARGS]) == 0
    clean = tmp_path_factory.mktemp("clean") / "run"
    shutil.copytree(trained, clean)
    assert exit_status(clean) == 0
    lines = (clean / "validation" / "episodes.jsonl").read_text().splitlines(keepends=True)
    assert len(lines) == 6
    return trained, clean, lines


def copy_with(runs, tmp_path, lines):
    """A copy of the clean run whose validation/episodes.jsonl holds ``lines``."""
    run = tmp_path / "run"
    shutil.copytree(runs[1], run)
    (run / "validation" / "episodes.jsonl").write_text("".join(lines))
    return run


def curve(run):
    return (run / "validation" / "validation_curve.csv").read_text()


def test_a_validation_killed_mid_way_resumes_without_repeating_or_losing_an_episode(runs, tmp_path):
    trained, clean, lines = runs
    run = tmp_path / "run"
    shutil.copytree(trained, run)
    journal = run / "validation" / "episodes.jsonl"
    proc = subprocess.Popen([sys.executable, "-m", "baselines.learning.validation_curve", "--run", str(run),
                             *VALIDATION_ARGS], cwd=REPO, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 180
        while proc.poll() is None and not (journal.exists() and journal.read_text()) and time.monotonic() < deadline:
            time.sleep(0.02)
        os.kill(proc.pid, signal.SIGKILL)
        _, err = proc.communicate(timeout=60)  # until its worker, left behind, has closed stderr
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == -9 and "Traceback" not in err, err
    assert 0 < len(journal.read_text().splitlines()) < 6
    assert exit_status(run) == 0
    assert sorted(journal.read_text().splitlines(keepends=True)) == sorted(lines)  # each episode once, as the clean's
    assert curve(run) == curve(clean)


def test_a_cut_last_line_is_healed_and_its_episode_run_once(runs, tmp_path, caplog):
    _, clean, lines = runs
    run = copy_with(runs, tmp_path, [*lines[:-1], lines[-1][:50]])
    assert exit_status(run) == 0
    assert f"{run / 'validation' / 'episodes.jsonl'}: line 6 is cut short" in caplog.text
    assert (run / "validation" / "episodes.jsonl").read_text().splitlines(keepends=True) == lines
    assert curve(run) == curve(clean)


def test_a_garbage_line_in_the_middle_is_refused_naming_the_file_and_line(runs, tmp_path, capsys):
    _, _, lines = runs
    run = copy_with(runs, tmp_path, [*lines[:2], '{"controller": "hybrid",\n', *lines[2:]])
    journal = run / "validation" / "episodes.jsonl"
    before = journal.read_bytes()
    assert exit_status(run) == 2
    assert f"{journal}: line 3 is not valid JSON" in capsys.readouterr().err
    assert journal.read_bytes() == before  # nothing appended, nothing cut
    record = json.loads(lines[0])
    record["checkpoint_sha256"] = "abc"
    journal.write_text("".join([json.dumps(record) + "\n", *lines[1:]]))
    assert exit_status(run) == 2
    assert f"{journal}: line 1: checkpoint_sha256 'abc' is not the SHA-256 of a checkpoint" in capsys.readouterr().err


def test_a_second_validation_is_refused_but_not_by_the_training_runs_lock(runs, tmp_path, capsys):
    _, _, lines = runs
    run = copy_with(runs, tmp_path, lines)
    with RunLock(run / "validation"):  # another validation of this run
        assert exit_status(run) == 2
    assert f"run folder {str(run / 'validation')!r} is in use" in capsys.readouterr().err
    with RunLock(run):  # oripixel-train still writing the run: the validation has a folder of its own
        assert exit_status(run) == 0
    assert (run / "validation" / "episodes.jsonl").read_text().splitlines(keepends=True) == lines


def test_env_arguments_are_the_folders_and_are_compared_as_parsed_values(runs, tmp_path, capsys):
    _, _, lines = runs
    run = copy_with(runs, tmp_path, lines)
    assert json.loads((run / "validation" / "run.json").read_text()) == {
        "env": {"max_time": 1.0, "settle": 0.2, "rows": SMALL_SURFACE["rows"], "cols": SMALL_SURFACE["cols"]}}
    changed = [arg if arg != "max_time=1.0" else "max_time=2.0" for arg in VALIDATION_ARGS]
    assert exit_status(run, changed) == 2
    assert "options conflict with the run in" in capsys.readouterr().err
    assert exit_status(run, ["--checkpoints", "2", "--episodes", "2", "--objects", "ii", "--workers", "1"]) == 0
    respelled = [arg if arg != "max_time=1.0" else "max_time=1" for arg in VALIDATION_ARGS]
    assert exit_status(run, respelled) == 0  # 1 is the run's 1.0
    assert exit_status(run, ["--checkpoint", "2", *ENV]) == 2
    assert "unrecognized arguments: --checkpoint 2" in capsys.readouterr().err
    assert (run / "validation" / "episodes.jsonl").read_text().splitlines(keepends=True) == lines  # nothing run


def test_a_checkpoint_saved_anew_under_its_name_is_evaluated_anew(runs, tmp_path):
    _, _, lines = runs
    run = copy_with(runs, tmp_path, lines)
    checkpoints = run / "checkpoints"
    shutil.copyfile(checkpoints / "hybrid_8_steps.zip", checkpoints / "hybrid_16_steps.zip")  # another model
    assert exit_status(run, ["--checkpoints", "1", "--episodes", "1", "--objects", "ii", "--workers", "1", *ENV]) == 0
    journal = (run / "validation" / "episodes.jsonl").read_text().splitlines(keepends=True)
    assert journal[:6] == lines and len(journal) == 7
    new = json.loads(journal[6])
    assert new["checkpoint"] == "hybrid_16_steps.zip" and new["episode"] == 100
    assert new["checkpoint_sha256"] == validation_curve.file_sha256(checkpoints / "hybrid_16_steps.zip")
    assert curve(run).splitlines()[1].startswith("hybrid,16,") and curve(run).splitlines()[1].endswith(",1")
