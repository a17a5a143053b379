"""oripixel-benchmark --minari: a baseline's episodes on a rung as a Minari dataset that loads back with the rollout's
observations, actions and rewards, recovers its env, and goes only into the folder named."""

import dataclasses
import json

import gymnasium as gym
import numpy as np
import pytest

minari = pytest.importorskip("minari")

from small_envs import SMALL_SURFACE  # noqa: E402

from baselines.learning import benchmark  # noqa: E402
from baselines.learning.controllers import ScriptedController  # noqa: E402
from baselines.learning.minari_export import INFO_KEYS, datasets_path_set  # noqa: E402
from oripixel_gym.benchmark import HeldOutSet, rung  # noqa: E402
from oripixel_gym.core.goal.rollout import run_goal_episode  # noqa: E402

# Laid over a rung's setting: 3 x 3 modules, plate ii, 1 s episodes of 4 decisions, no size or mass draws.
SMALL = {**SMALL_SURFACE, "max_time": 1.0, "settle": 0.2, "object_scale_range": None, "object_mass_range": None}


def small_rung(name: str):
    r = rung(name)
    return dataclasses.replace(r, default_config=lambda: {**r.default_config(), **SMALL},
                               held_out=HeldOutSet(("ii",), 2, env=r.held_out.env))


@pytest.fixture
def small_rungs(monkeypatch):
    monkeypatch.setattr(benchmark, "rung", small_rung)


def test_scripted_episodes_load_back_as_the_rollout_and_recover_their_env(tmp_path, small_rungs, monkeypatch):
    monkeypatch.delenv("MINARI_DATASETS_PATH", raising=False)
    out = tmp_path / "datasets"
    dataset_id = "oripixel/reach/scripted-v0"
    assert benchmark.main(["--rung", "reach", "--baseline", "scripted", "--minari", dataset_id, "--out", str(out),
                           "--episodes", "2", "--seed", "7", "--workers", "1"]) == 0
    assert (out / dataset_id / "data" / "main_data.hdf5").exists()
    with datasets_path_set(out):
        dataset = minari.load_dataset(dataset_id)
        assert dataset.total_episodes == 2 and dataset.storage.metadata["algorithm_name"] == "scripted"
        env = gym.make("OriPixelReach-v0", **small_rung("reach").default_config())
        controller = ScriptedController.for_goal(env.unwrapped.goal_config)
        for episode, seed in zip(dataset.iterate_episodes(), (7, 8)):
            result = run_goal_episode(env, controller.act, seed=seed)
            assert episode.id in (0, 1) and len(episode) == 4 == len(result["reward"])
            np.testing.assert_array_equal(episode.observations, result["obs"])
            np.testing.assert_array_equal(episode.actions, result["action"])
            np.testing.assert_array_equal(episode.rewards, result["reward"])
            assert episode.terminations.tolist() == [False, False, False, result["terminated"]]
            assert episode.truncations.tolist() == [False, False, False, result["truncated"]]
            assert set(INFO_KEYS) <= set(episode.infos) and "is_success" in episode.infos
            np.testing.assert_array_equal(episode.infos["distance"], result["distance"])
            np.testing.assert_array_equal(episode.infos["object_xy"], result["object_xy"])
            assert not episode.infos["is_success"][0]  # the reset's entry
        metadata = list(dataset.storage.get_episode_metadata([0, 1]))
        assert [m["seed"] for m in metadata] == [7, 8]
        recovered = dataset.recover_environment()
        assert recovered.spec.id == "OriPixelReach-v0" and recovered.unwrapped.config.rows == 3
        obs, _ = recovered.reset(seed=7)
        np.testing.assert_array_equal(obs, next(dataset.iterate_episodes([0])).observations[0])
        recovered.close()
        env.close()
    assert not (tmp_path / "home").exists()


def test_the_held_out_episodes_of_an_object_keep_their_seeds_and_the_amplitude_entry(tmp_path, small_rungs):
    out = tmp_path / "datasets"
    assert benchmark.main(["--rung", "precision", "--baseline", "open-loop", "--minari", "precision/open-loop-v1",
                           "--out", str(out), "--object", "ii", "--episodes", "1", "--workers", "1"]) == 0
    with datasets_path_set(out):
        dataset = minari.load_dataset("precision/open-loop-v1")
        episode = next(dataset.iterate_episodes())
        assert list(dataset.storage.get_episode_metadata([0]))[0]["seed"] == 11000  # held-out episode 0 of ii
        assert episode.actions.shape == (4, 11) and np.all(episode.actions[:, 10] == 1.0)  # full amplitude
        assert "held" in episode.infos and episode.infos["held"][0] == 0.0
        assert json.loads(dataset.storage.metadata["env_spec"])["kwargs"]["obj"] == "ii"


@pytest.mark.parametrize("argv, named", [
    (["--minari", "no version"], "is not a Minari dataset id"),
    (["--minari", "reach/x-v0", "--object", "ii", "--seed", "1"], "--seed goes without --object"),
    (["--minari", "reach/x-v0"], "--minari needs --episodes N"),
    (["--minari", "reach/x-v0", "--object", "iv", "--episodes", "1"], "'iv' is not a held-out object of rung reach"),
    (["--minari", "reach/x-v0", "--object", "ii", "--episodes", "3"], "holds 2 held-out episodes per object"),
    (["--seed", "3", "--out", "OUT"], "--seed and --object go with --minari"),
])
def test_bad_export_options_are_refused_by_name(tmp_path, small_rungs, capsys, argv, named):
    argv = [a.replace("OUT", str(tmp_path / "run")) for a in argv]
    with pytest.raises(SystemExit) as exit_:
        benchmark.main(["--rung", "reach", "--baseline", "scripted", *argv,
                        *([] if "--out" in argv else ["--out", str(tmp_path / "datasets")])])
    assert exit_.value.code == 2 and named in capsys.readouterr().err


def test_an_export_names_a_folder_and_never_overwrites_a_dataset(tmp_path, small_rungs, capsys, monkeypatch):
    monkeypatch.delenv("MINARI_DATASETS_PATH", raising=False)
    with pytest.raises(SystemExit):
        benchmark.main(["--rung", "reach", "--baseline", "scripted", "--minari", "reach/x-v0", "--episodes", "1"])
    assert "name one" in capsys.readouterr().err
    (tmp_path / "reach" / "x-v0").mkdir(parents=True)
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(tmp_path))
    with pytest.raises(SystemExit):
        benchmark.main(["--rung", "reach", "--baseline", "scripted", "--minari", "reach/x-v0", "--episodes", "1"])
    assert "holds a dataset already" in capsys.readouterr().err


def test_a_trained_model_exports_the_actions_it_takes_on_the_env(tmp_path, small_rungs):
    pytest.importorskip("stable_baselines3")
    from baselines.learning import train
    from baselines.learning.rollouts import make_controller

    run = tmp_path / "run"
    env_args = [arg for name, value in SMALL.items() for arg in ("--env", f"{name}={json.dumps(value)}")]
    assert train.main(["--out", str(run), "--rung", "precision", "--algo", "ppo", "--timesteps", "8", "--n-envs", "1",
                       "--no-progress", "--set", "n_steps=8", "--set", "batch_size=8", "--set", "n_epochs=1",
                       *env_args]) == 0
    out = tmp_path / "datasets"
    assert benchmark.main(["--rung", "precision", "--baseline", str(run / "final.zip"), "--minari", "precision/ppo-v0",
                           "--out", str(out), "--object", "ii", "--episodes", "1", "--workers", "1"]) == 0
    env = gym.make("OriPixelPrecision-v0", **small_rung("precision").held_out_env("ii"))
    goal = env.unwrapped.goal_config
    result = run_goal_episode(env, make_controller("hybrid", str(run / "final.zip"), None, 0.25, goal.max_time, goal),
                              seed=11000)
    env.close()
    with datasets_path_set(out):
        dataset = minari.load_dataset("precision/ppo-v0")
        episode = next(dataset.iterate_episodes())
        assert dataset.storage.metadata["algorithm_name"] == str(run / "final.zip")
    np.testing.assert_array_equal(episode.actions, result["action"])
    np.testing.assert_array_equal(episode.observations, result["obs"])
