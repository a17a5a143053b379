"""oripixel-train over kills and resumes: one test per way a long run could lose or misreport something."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from small_envs import SMALL_SURFACE  # noqa: E402

from baselines.learning import train  # noqa: E402
from oripixel_gym.core.config import resolve_base_params  # noqa: E402
from oripixel_gym.core.cpg import PARAM_NAMES  # noqa: E402
from oripixel_gym.core.published import PUBLISHED_PARAMS  # noqa: E402
from oripixel_gym.run_folder.lock import RunLock  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
# 3 x 3 modules, plate ii, 1 s episodes of 4 decisions, no size or mass randomisation.
ENV_ARGS = [arg for name, value in {**SMALL_SURFACE, "obj": '"ii"', "max_time": 1.0, "settle": 0.2,
                                    "object_scale_range": "null", "object_mass_range": "null"}.items()
            for arg in ("--env", f"{name}={value}")]
TRAIN_ARGS = ["--n-envs", "1", "--no-progress", *ENV_ARGS]
TINY_PPO = ["--algo", "ppo", "--set", "n_steps=8", "--set", "batch_size=8", "--set", "n_epochs=1"]


def monitor_rows(out: Path) -> list[dict]:
    return sorted((e for env in train.read_monitor(out / "monitor") for e in env), key=lambda e: e["decisions"])


def steps_of(folder: Path) -> list[int]:
    return [steps for steps, _ in train.checkpoint_files(folder)]


def test_a_resume_replays_no_episode_and_continues_the_random_generators(tmp_path):
    out = tmp_path / "run"  # SAC: every action before learning_starts (1000) is drawn at random
    assert train.main(["--out", str(out), "--timesteps", "24", "--checkpoint-every", "8", *TRAIN_ARGS]) == 0
    first = [e["r"] for e in monitor_rows(out)]
    settings = json.loads((out / "train.json").read_text())
    venv = train.make_training_venv(settings)
    try:
        model, _ = train.resume_model(settings, out, venv)
        saved = model.training_state["generators"]
        np.testing.assert_array_equal(np.random.get_state()[1], saved["numpy"][1])
        import torch

        np.testing.assert_array_equal(torch.get_rng_state().numpy(), saved["torch"])
        assert model.action_space.np_random.bit_generator.state == saved["action_space"]
        assert venv._seeds == [train.segment_seed(0, 24)] != [0]  # not the first run's env seed
    finally:
        venv.close()
    assert train.main(["--out", str(out), "--resume", "--timesteps", "48"]) == 0
    rows = monitor_rows(out)
    resumed = [e["r"] for e in rows if e["decisions"] > 24]
    assert len(first) == len(resumed) == 6
    assert not set(resumed) & set(first)  # the first run's episodes are not met again
    assert [e["decisions"] for e in rows] == list(range(4, 49, 4))


def test_the_monitor_keeps_only_the_episodes_of_the_resumed_checkpoint_and_time_goes_on(tmp_path, capsys):
    out = tmp_path / "run"
    args = ["--out", str(out), "--timesteps", "24", "--checkpoint-every", "10", *TINY_PPO, *TRAIN_ARGS]
    assert train.main(args) == 0
    assert steps_of(out / "checkpoints") == [10, 20, 24]
    (out / "checkpoints" / "hybrid_24_steps.zip").unlink()  # as if killed after the checkpoint at 20
    capsys.readouterr()
    assert train.main(["--out", str(out), "--resume", "--timesteps", "36"]) == 0
    assert "dropped 1 training episode that ended after decision 20" in capsys.readouterr().err
    rows = monitor_rows(out)
    assert [e["decisions"] for e in rows] == list(range(4, 37, 4))  # an uninterrupted run's, none listed twice
    times = [e["t"] for e in rows]
    assert times == sorted(times)  # the training time goes on from the checkpoint's
    curve = (out / "learning_curve.csv").read_text().splitlines()
    assert curve[-1].startswith("36,") and len(curve) == 1 + len(rows)


def test_a_second_writer_of_a_run_folder_is_refused(tmp_path, capsys):
    out = tmp_path / "run"
    out.mkdir()
    (out / "train.json").write_text("{}")
    with RunLock(out):
        assert train.main(["--out", str(out), "--resume"]) == 2
    assert f"run folder {str(out)!r} is in use: process {os.getpid()} is writing it" in capsys.readouterr().err
    assert not (out / "checkpoints").exists()


def test_ctrl_c_to_the_process_group_saves_the_checkpoint_and_the_curve_and_exits_130(tmp_path):
    out = tmp_path / "run"
    command = [sys.executable, "-m", "baselines.learning.train", "--out", str(out), "--timesteps", "100000",
               "--checkpoint-every", "8", *TRAIN_ARGS]
    command[command.index("--n-envs") + 1] = "2"  # SubprocVecEnv workers, which the terminal's SIGINT also reaches
    run = subprocess.Popen(command, cwd=REPO, start_new_session=True, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60
        while not steps_of(out / "checkpoints") and run.poll() is None and time.monotonic() < deadline:
            time.sleep(0.2)
        assert steps_of(out / "checkpoints"), "no checkpoint within 60 s"
        os.killpg(run.pid, signal.SIGINT)
        _, err = run.communicate(timeout=60)
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
    assert run.returncode == 130, err
    assert "Traceback" not in err and "stopped by SIGINT: saved" in err
    stopped_at = steps_of(out / "checkpoints")[-1]
    assert f"hybrid_{stopped_at}_steps.zip ({stopped_at} decisions)" in err
    assert (out / "learning_curve.csv").exists() and (out / "learning_curve.png").exists()
    assert all(e["decisions"] <= stopped_at for e in monitor_rows(out))
    assert not (out / "run.lock").exists()


def test_a_damaged_newest_checkpoint_falls_back_to_the_last_good_one_out_loud(tmp_path, capsys):
    out, checkpoints = tmp_path / "run", tmp_path / "run" / "checkpoints"
    assert train.main(["--out", str(out), "--timesteps", "16", "--checkpoint-every", "8", *TRAIN_ARGS]) == 0
    assert [p.name for p in checkpoints.glob("*_replay_buffer.pkl")] == ["hybrid_16_replay_buffer.pkl"]
    zip16 = checkpoints / "hybrid_16_steps.zip"
    zip16.write_bytes(zip16.read_bytes()[: zip16.stat().st_size // 2])  # truncated
    capsys.readouterr()
    assert train.main(["--out", str(out), "--resume", "--timesteps", "24"]) == 0
    said = capsys.readouterr()
    assert "hybrid_16_steps.zip: does not load" in said.err and "set aside as hybrid_16_steps.zip.damaged" in said.err
    assert "hybrid_8_replay_buffer.pkl is missing" in said.err and "empty replay buffer" in said.err
    assert "resuming from hybrid_8_steps.zip (8 decisions)" in said.out
    assert steps_of(checkpoints) == [8, 16, 24] and (checkpoints / "hybrid_16_steps.zip.damaged").exists()
    buffer24 = checkpoints / "hybrid_24_replay_buffer.pkl"
    buffer24.write_bytes(buffer24.read_bytes()[:1000])  # truncated
    assert train.main(["--out", str(out), "--resume", "--timesteps", "32"]) == 0
    said = capsys.readouterr()
    assert "hybrid_24_replay_buffer.pkl does not load" in said.err and "empty replay buffer" in said.err
    assert "resuming from hybrid_24_steps.zip" in said.out
    assert not list(checkpoints.glob(".*.tmp")) and [p.name for p in checkpoints.glob("*_replay_buffer.pkl")] == [
        "hybrid_32_replay_buffer.pkl"]
    for path in checkpoints.glob("hybrid_[0-9]*_steps.zip"):
        path.write_bytes(b"garbage")
    assert train.main(["--out", str(out), "--resume", "--timesteps", "40"]) == 1  # nothing to resume: refused
    assert "no checkpoint in" in capsys.readouterr().err and steps_of(checkpoints) == [8, 16, 24, 32]


def test_abbreviated_or_respelled_options_are_parsed_values_and_refused_on_resume(tmp_path, capsys):
    out = tmp_path / "run"
    out.mkdir()
    stored = {"algo": "sac", "seed": 0, "hybrid": {"prior": "scripted", "direction_gain": 0.25, "rotation_gain": 0.5},
              "env": {"max_time": 1.0}, "timesteps": 10, "n_envs": 1, "checkpoint_every": 5, "progress": False}
    (out / "train.json").write_text(json.dumps(stored))
    for abbreviated in (["--timestep", "230"], ["--alg", "ppo"], ["--see", "5"]):
        with pytest.raises(SystemExit) as refused:
            train.main(["--out", str(out), "--resume", *abbreviated])
        assert refused.value.code == 2 and f"unrecognized arguments: {' '.join(abbreviated)}" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        train.main(["--out", str(out), "--resume", "--algo=ppo"])
    assert "--algo ppo (the run has sac)" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        train.main(["--out", str(out), "--resume", "--env", "max_time=2", "--set", "gamma=0.9"])
    err = capsys.readouterr().err
    assert "--env max_time=2 (the run has 1.0)" in err and "--set gamma gives gamma = 0.9 (the run has 0.98)" in err
    stored["hyperparams"] = train.default_hyperparams("sac")
    given = {"seed": 0, "env": [("max_time", 1)], "prior": "scripted", "sets": [("gamma", 0.98)], "timesteps": 20}
    assert train.resume_conflicts(stored, given) == []  # the same values, however spelled


def test_a_best_json_of_oripixel_optimize_is_a_base_parameter_set_and_a_bad_file_is_named(tmp_path):
    published = dict(zip(PARAM_NAMES, PUBLISHED_PARAMS[("fast", "Y+")]))
    best = tmp_path / "best.json"  # as oripixel-optimize writes it: the best evaluation's record under "best"
    best.write_text(json.dumps({"optimizer": "hebo", "evaluations": 3, "best": {"i": 2, "reward": 1.0,
                                                                                 "params": published},
                                "best_params": published}))
    assert resolve_base_params(str(best)) == pytest.approx(PUBLISHED_PARAMS[("fast", "Y+")])
    for name, text in (("empty.json", ""), ("garbage.json", "{not json")):
        (tmp_path / name).write_text(text)
        with pytest.raises(ValueError, match=rf"base_params file .*{name} is not valid JSON"):
            resolve_base_params(str(tmp_path / name))
    (tmp_path / "none.json").write_text(json.dumps({"best": None}))
    with pytest.raises(ValueError, match="has no 'params' entry"):
        resolve_base_params(str(tmp_path / "none.json"))
    with pytest.raises(SystemExit):
        train.main(["--out", str(tmp_path / "run"), "--env", f"base_params={json.dumps(str(tmp_path / 'empty.json'))}",
                    *TRAIN_ARGS])
    assert not (tmp_path / "run").exists()


def test_the_env_workers_of_a_killed_run_end_without_a_traceback(tmp_path):
    out = tmp_path / "run"
    command = [sys.executable, "-m", "baselines.learning.train", "--out", str(out), "--timesteps", "100000",
               "--checkpoint-every", "8", *TINY_PPO, *TRAIN_ARGS]
    command[command.index("--n-envs") + 1] = "2"  # SubprocVecEnv workers
    run = subprocess.Popen(command, cwd=REPO, start_new_session=True, stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60
        while not steps_of(out / "checkpoints") and run.poll() is None and time.monotonic() < deadline:
            time.sleep(0.1)
        assert steps_of(out / "checkpoints"), "no checkpoint within 60 s"
        os.kill(run.pid, signal.SIGKILL)  # the learner only, as kill -9 or the OOM killer would
        _, err = run.communicate(timeout=60)  # until the last worker has closed stderr
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
    assert "Traceback" not in err, err  # before: ConnectionResetError from each worker
    assert train.main(["--out", str(out), "--resume", "--timesteps", str(steps_of(out / "checkpoints")[-1] + 8)]) == 0
