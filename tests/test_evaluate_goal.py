"""oripixel-evaluate-goal keeps a true episodes.jsonl: a kill heals, damage and a second run are refused
with a named error, and every bad input is refused before any worker starts."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

from baselines.learning import evaluate_goal, rollouts
from oripixel_gym.run_folder.lock import RunLock

SMALL = ["--env", "max_time=1.0", "--env", "settle=0.2", "--env", f"rows={SMALL_SURFACE['rows']}",
         "--env", f"cols={SMALL_SURFACE['cols']}"]
SCRIPTED = ["--controllers", "scripted", "--objects", SMALL_SURFACE["obj"], "--episodes", "2", "--workers", "1", *SMALL]


def exit_status(args):
    """``main``'s exit status, also when it exits through the parser."""
    try:
        return evaluate_goal.main(args)
    except SystemExit as exc:
        return exc.code


@pytest.fixture(scope="module")
def clean(tmp_path_factory):
    """A clean run of SCRIPTED: its folder, episodes.jsonl lines and table."""
    out = tmp_path_factory.mktemp("clean") / "eval"
    assert evaluate_goal.main(["--out", str(out), *SCRIPTED]) == 0
    lines = (out / "episodes.jsonl").read_text().splitlines(keepends=True)
    assert len(lines) == 2
    return out, lines, (out / "table.md").read_text()


def damaged(clean, tmp_path, lines):
    """A copy of the clean run's folder whose episodes.jsonl holds ``lines``."""
    out = tmp_path / "eval"
    shutil.copytree(clean[0], out)
    (out / "episodes.jsonl").write_text("".join(lines))
    return out


def rerun(out):
    return evaluate_goal.main(["--out", str(out), *SCRIPTED])


# Finding 8: a cut last line is healed, a garbage line in the middle is refused.
def test_a_cut_last_line_is_healed_and_its_episode_run_once(clean, tmp_path, caplog):
    _, lines, table = clean
    out = damaged(clean, tmp_path, [lines[0], lines[1][:40]])  # killed while writing the second episode
    assert rerun(out) == 0
    assert "line 2 is cut short" in caplog.text and "episodes.jsonl" in caplog.text
    assert (out / "episodes.jsonl").read_text().splitlines(keepends=True) == lines  # healed, the episode run again
    assert (out / "table.md").read_text() == table
    assert rerun(out) == 0  # nothing left to run, nothing appended
    assert (out / "episodes.jsonl").read_text().splitlines(keepends=True) == lines


def test_a_garbage_line_in_the_middle_is_refused_naming_the_file_and_line(clean, tmp_path, capsys):
    _, lines, table = clean
    out = damaged(clean, tmp_path, [lines[0], "{garbage\n", lines[1]])
    before = (out / "episodes.jsonl").read_bytes()
    assert rerun(out) == 2
    err = capsys.readouterr().err
    assert f"{out / 'episodes.jsonl'}: line 2 is not valid JSON" in err
    assert (out / "episodes.jsonl").read_bytes() == before  # nothing appended, nothing cut
    (out / "episodes.jsonl").write_text(lines[0] + lines[1])  # the line deleted, as the error says
    assert rerun(out) == 0 and (out / "table.md").read_text() == table


def test_a_run_killed_mid_way_resumes_at_once_to_the_clean_table(tmp_path):
    args = ["--controllers", "scripted", "--objects", "ii", "--episodes", "6", "--workers", "1", *SMALL]
    assert evaluate_goal.main(["--out", str(tmp_path / "clean"), *args]) == 0
    out = tmp_path / "killed"
    run = subprocess.Popen([sys.executable, "-m", "baselines.learning.evaluate_goal", "--out", str(out), *args],
                           cwd=Path(__file__).parents[1], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    journal = out / "episodes.jsonl"
    while run.poll() is None and not (journal.exists() and journal.read_text()):
        time.sleep(0.05)  # until the first episodes are written (5, one job), then SIGKILL
    run.kill()
    run.wait()
    assert evaluate_goal.main(["--out", str(out), *args]) == 0  # at once: the killed run's workers hold no lock
    clean = tmp_path / "clean"
    assert (out / "table.md").read_text() == (clean / "table.md").read_text()
    assert sorted(journal.read_text().splitlines()) == sorted((clean / "episodes.jsonl").read_text().splitlines())


# Finding 9: a duplicate line and a second run on one --out are refused; the summary counts each episode once.
def test_a_duplicate_line_is_refused_naming_both_lines(clean, tmp_path, capsys):
    _, lines, table = clean
    out = damaged(clean, tmp_path, [lines[0], lines[1], lines[0]])
    assert rerun(out) == 2
    err = capsys.readouterr().err
    assert f"{out / 'episodes.jsonl'}: episode ('scripted', 'ii', 0) appears twice (lines 1 and 3)" in err
    assert len((out / "episodes.jsonl").read_text().splitlines()) == 3
    (out / "episodes.jsonl").write_text(lines[0] + lines[1])
    assert rerun(out) == 0 and (out / "table.md").read_text() == table
    assert json.loads((out / "summary.json").read_text())["summary"]["scripted"]["ii"]["episodes"] == 2


def test_a_second_run_on_one_out_is_refused_and_reruns_give_the_clean_table(clean, tmp_path, capsys):
    _, lines, table = clean
    out = tmp_path / "eval"
    out.mkdir()
    with RunLock(out):  # another run writing the folder
        assert rerun(out) == 2
    assert "is in use" in capsys.readouterr().err
    assert not (out / "episodes.jsonl").exists()
    assert rerun(out) == 0 and rerun(out) == 0  # one after the other: the second has nothing to run
    assert (out / "episodes.jsonl").read_text().splitlines(keepends=True) == lines
    assert (out / "table.md").read_text() == table and not (out / "run.lock").exists()


# Finding 10: every bad input is refused before any worker starts; a stored NaN is refused when read.
def test_a_nan_in_a_stored_result_is_refused_naming_file_line_and_field(clean, tmp_path, capsys):
    _, lines, _ = clean
    record = json.loads(lines[1])
    record["final_distance_mm"] = float("nan")
    out = damaged(clean, tmp_path, [lines[0], json.dumps(record) + "\n"])
    assert rerun(out) == 2
    err = capsys.readouterr().err
    assert f"{out / 'episodes.jsonl'}: line 2" in err and "final_distance_mm is not a finite number" in err
    with pytest.raises(ValueError, match="path_xy\\[1\\]\\[0\\] is not a finite number"):
        rollouts.check_record({**record, "final_distance_mm": 1.0, "path_xy": [[0.0, 0.0], [float("inf"), 0.0]]})
    with pytest.raises(ValueError, match="seed"):
        rollouts.check_record({**record, "final_distance_mm": 1.0, "seed": 3})


class Observes5(gym.Env):
    """A goal env with another observation shape, for a model that does not fit the held-out env."""

    observation_space = gym.spaces.Box(-1, 1, (5,), np.float32)
    action_space = gym.spaces.Box(-1, 1, (10,), np.float32)

    def reset(self, *, seed=None, options=None):
        return np.zeros(5, np.float32), {}

    def step(self, action):
        return np.zeros(5, np.float32), 0.0, False, False, {}


@pytest.fixture(scope="module")
def models(tmp_path_factory):
    """Untrained models, each in a folder whose train.json says SAC: ``good`` fits the held-out env,
    ``ppo`` is of another algorithm, ``shape`` of another observation shape, ``garbage`` is no zip."""
    pytest.importorskip("stable_baselines3")
    from stable_baselines3 import PPO, SAC
    from stable_baselines3.common.vec_env import DummyVecEnv

    from baselines.learning.hybrid import HybridConfig, make_hybrid_env

    env = {"physics": "fast", "decision_period": 0.25, "max_time": 1.0, "settle": 0.2, **SMALL_SURFACE}
    venv = DummyVecEnv([lambda: make_hybrid_env(env, HybridConfig())])
    makers = {"good": lambda: SAC("MlpPolicy", venv, buffer_size=100, device="cpu"),
              "ppo": lambda: PPO("MlpPolicy", venv, n_steps=8, batch_size=8, device="cpu"),
              "shape": lambda: SAC("MlpPolicy", DummyVecEnv([Observes5]), buffer_size=100, device="cpu")}
    paths = {}
    for name in (*makers, "garbage"):
        folder = tmp_path_factory.mktemp(name)
        (folder / "train.json").write_text(json.dumps({"algo": "sac", "hybrid": HybridConfig().to_dict(), "env": env}))
        paths[name] = folder / "final.zip"
        if name == "garbage":
            paths[name].write_bytes(b"not a zip file")
        else:
            makers[name]().save(paths[name])
    return paths


def no_workers(*args, **kwargs):
    raise AssertionError("a worker pool was started")


@pytest.mark.parametrize("case, named", [
    ("--env foo=1", "--env: unknown argument(s) ['foo']"),
    ("--env decision_period=nan", "--env: decision_period must be a number"),  # a bare word is a string
    ("--env decision_period=NaN", "--env: decision_period = nan is outside its valid range"),
    ("--model ppo", "is a ppo model, but"),
    ("--model shape", "its observation space has shape (5,), the held-out OriPixelGoal-v0's has (16,)"),
    ("--model garbage", "is not a sac model"),
    ("--model missing", "--model: no file"),
])
def test_bad_inputs_are_refused_by_name_before_any_worker_starts(case, named, models, tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(rollouts, "job_pool", no_workers)
    option, value = case.split(" ")
    if option == "--model":
        extra = ["--controllers", "hybrid", "--model", str(models.get(value, tmp_path / "missing.zip"))]
    else:
        extra = ["--controllers", "scripted", "--env", value]
    out = tmp_path / "eval"
    assert exit_status(["--out", str(out), "--objects", "ii", "--episodes", "1", "--workers", "1", *SMALL,
                        *extra]) == 2
    err = capsys.readouterr().err
    assert named in err
    if option == "--model" and value != "missing":
        assert str(models[value]) in err  # the file is named
    assert not out.exists()  # refused before the folder was made


def test_a_model_that_fits_runs_its_episodes(models, tmp_path):
    out = tmp_path / "eval"
    assert evaluate_goal.main(["--out", str(out), "--controllers", "hybrid", "--model", str(models["good"]),
                               "--objects", "ii", "--episodes", "1", "--workers", "1", *SMALL]) == 0
    (record,) = rollouts.load_records(out / "episodes.jsonl")
    assert record["controller"] == "hybrid" and record["seed"] == rollouts.episode_seed("ii", 0)


def spawned_workers_of(pid: int) -> int:
    """How many spawned worker processes ``pid`` has (their parent is ``pid``)."""
    count = 0
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            if int(stat.read_text().rpartition(")")[2].split()[1]) == pid and b"spawn_main" in (
                    stat.parent / "cmdline").read_bytes():
                count += 1
        except (OSError, ValueError, IndexError):
            continue  # gone meanwhile
    return count


def test_ctrl_c_while_the_workers_start_exits_130_without_a_traceback_and_reruns_to_the_clean_table(tmp_path):
    args = ["--controllers", "scripted", "--objects", "ii", "--episodes", "6", "--workers", "2", *SMALL]
    assert evaluate_goal.main(["--out", str(tmp_path / "clean"), *args]) == 0
    out = tmp_path / "interrupted"
    run = subprocess.Popen([sys.executable, "-m", "baselines.learning.evaluate_goal", "--out", str(out), *args],
                           cwd=Path(__file__).parents[1], start_new_session=True, stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 120
        while spawned_workers_of(run.pid) < 2 and run.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(1.0)  # the workers import the evaluation's modules (torch among them: seconds)
        os.killpg(run.pid, signal.SIGINT)  # a terminal's Ctrl-C reaches the workers too
        _, err = run.communicate(timeout=120)
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
    assert run.returncode == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert "interrupted; every finished episode is in" in err and not (out / "run.lock").exists()
    assert evaluate_goal.main(["--out", str(out), *args]) == 0
    assert (out / "table.md").read_text() == (tmp_path / "clean" / "table.md").read_text()
