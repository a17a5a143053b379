"""oripixel-calibrate end to end without hardware: the virtual Ori-Pixel runs hidden settings, the hardware
envs record episodes, the calibration recovers the settings, predicts a held-out episode better than the
default simulation, resumes from a cut journal to the same result, and writes settings any env takes."""

import json
import shutil

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.calibration import CalibrationConfig, calibrate, fitted_settings
from oripixel_gym.calibration.cli import main
from oripixel_gym.calibration.episodes import load_episode, load_episodes
from oripixel_gym.experiments.calibration_check import HIDDEN, prediction_errors, record_episodes
from oripixel_gym.virtual.replay import running_virtual_robot

SETTLE = 0.5
BASE = {"actuation": "xl320", "physics": "fast", **SMALL_SURFACE}  # what the calibration is told


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """Three 2 s episodes to fit and one held out, recorded through OriPixelReal-v0 on the virtual robot."""
    folder = tmp_path_factory.mktemp("logs")
    fit = record_episodes(folder / "fit", 3, 2.0, HIDDEN, SMALL_SURFACE, settle=SETTLE)
    held = record_episodes(folder / "held", 1, 2.0, HIDDEN, SMALL_SURFACE, settle=SETTLE, first=3)
    return fit, held


@pytest.fixture(scope="module")
def calibrated(recorded, tmp_path_factory):
    config = CalibrationConfig(tuple(map(str, recorded[0])), settings=BASE, settle=SETTLE, iterations=5, popsize=8,
                               refine=3)
    out = tmp_path_factory.mktemp("calibration")
    progress = []
    result = calibrate(config, out, progress=lambda done, total: progress.append((done, total)))
    return config, out, result, progress


def test_the_calibration_recovers_the_hidden_settings(calibrated):
    _, _, result, progress = calibrated
    fitted = {name: f["value"] for name, f in result["fitted"].items()}
    assert fitted["servo_force_limit"] == pytest.approx(HIDDEN["servo_force_limit"], rel=0.1)
    assert fitted["servo_delay"] == pytest.approx(HIDDEN["servo_delay"], abs=0.01)
    assert fitted["servo_kp"] == pytest.approx(1.97, rel=0.25)  # the xl320 preset's, not hidden
    assert 0.2 <= fitted["friction"] <= 0.9  # weakly constrained by three 2 s episodes
    assert result["loss"]["fitted"] < 0.2 * result["loss"]["start"]
    assert all(np.isfinite(f["uncertainty"]) and f["uncertainty"] > 0 for f in result["fitted"].values())
    assert progress[-1][0] == progress[-1][1] == result["evaluations"]


def test_the_fitted_simulation_predicts_a_held_out_episode_better(recorded, calibrated):
    _, out, _, _ = calibrated
    default = prediction_errors(recorded[1], {**SMALL_SURFACE, "physics": "fast"}, SETTLE)
    fitted = prediction_errors(recorded[1], fitted_settings(out / "calibration.json"), SETTLE)
    for error in ("path_mm", "readback_deg"):
        assert fitted[error] < 0.5 * default[error], error
    # one end point of a 2 s episode the virtual robot recorded in real time: its timing jitter under load is
    # of the order of the default's error here (1-2 mm), so only "better" is asked of it
    assert fitted["final_mm"] < default["final_mm"]


def test_a_cut_journal_resumes_to_the_same_result(calibrated, tmp_path):
    config, out, result, _ = calibrated
    resumed = tmp_path / "resumed"
    shutil.copytree(out, resumed)
    (resumed / "calibration.json").unlink()
    lines = (resumed / "evaluations.jsonl").read_text().splitlines(keepends=True)
    (resumed / "evaluations.jsonl").write_text("".join(lines[:-7]) + lines[-7][:20])  # a kill mid-line
    simulated = []
    again = calibrate(config, resumed, progress=lambda done, total: simulated.append(done))
    assert json.dumps(again, sort_keys=True) == json.dumps(result, sort_keys=True)
    assert len(set(simulated)) == 8  # the 7 evaluations lost, then the run's end (and the start)
    with pytest.raises(ValueError, match="holds another calibration"):
        calibrate(CalibrationConfig(config.logs, ("friction",), BASE, SETTLE, 1, 2), resumed)


def test_the_fitted_settings_go_into_any_env(calibrated):
    _, out, result, _ = calibrated
    settings = fitted_settings(out / "calibration.json")
    assert settings["servo_delay"] == result["fitted"]["servo_delay"]["value"]
    for env_id in ("OriPixel-v0", "OriPixelGoal-v0"):
        env = gym.make(env_id, **settings).unwrapped
        np.testing.assert_allclose(env.model.actuator_delay, settings["servo_delay"])
        np.testing.assert_allclose(env.model.actuator_forcerange[:, 1], settings["servo_force_limit"])
        env.close()


def test_the_command_line_resumes_and_refuses_changes(calibrated, capsys):
    config, out, _, _ = calibrated
    assert main(["--out", str(out), "--resume", "--no-progress", "--rows", "3"]) == 0
    printed = capsys.readouterr().out
    assert "servo_delay" in printed and "calibration.json" in printed and "--servo-delay" in printed
    with pytest.raises(SystemExit) as refused:
        main(["--out", str(out), "--resume", "--iterations", "6"])
    assert refused.value.code == 2
    assert "--iterations 6 (the run has 5)" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main([config.logs[0], "--out", str(out)])
    assert "already holds a calibration" in capsys.readouterr().err


def test_the_reduced_model_is_refused_by_name(tmp_path):
    with pytest.raises(ValueError, match=r"physics='reduced' has no servos to replay"):
        CalibrationConfig(logs=(str(tmp_path),), settings={"physics": "reduced"})


def test_a_file_that_is_not_a_log_is_named(tmp_path):
    bad = tmp_path / "episode_0000.npz"
    np.savez(bad, start=np.zeros(3))
    with pytest.raises(ValueError, match=r"episode_0000.npz is not a hardware episode log: it lacks"):
        load_episode(bad)
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match="empty holds no episode_"):
        load_episodes([tmp_path / "empty"])


def test_the_goal_env_writes_episode_logs_too(tmp_path):
    with running_virtual_robot(physics="fast", settle=SETTLE, **SMALL_SURFACE) as (_, port, pose_url):
        env = gym.make("OriPixelRealGoal-v0", port=port, pose_source=pose_url, log_dir=tmp_path, settle=SETTLE,
                       max_time=1.5, **SMALL_SURFACE)
        env.reset(seed=0)
        periods = 0
        while True:
            _, _, terminated, truncated, _ = env.step(np.zeros(10))
            periods += 1
            if terminated or truncated:
                break
        env.close()
    episode = load_episode(tmp_path / "episode_0000.npz")
    assert periods >= 2 and episode.n_servos == 27
    assert np.all(np.diff(episode.command_t) > 0) and episode.duration > 1.4  # every period on one clock
