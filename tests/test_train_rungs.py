"""oripixel-train on any rung: the hybrid agent takes its action and observation sizes and its prior from the env
it wraps (precision's amplitude entry, the faulty-modules rung's dead-module mask), the rung is stored and kept on
resume, and the model it trains is scored by oripixel-benchmark on that rung."""

import dataclasses
import json

import gymnasium as gym
import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from small_envs import SMALL_SURFACE  # noqa: E402

from baselines.learning import benchmark, train  # noqa: E402
from baselines.learning.controllers import ACTION_SIZE, ScriptedController  # noqa: E402
from baselines.learning.env_settings import TRAINING_ENV, training_env  # noqa: E402
from baselines.learning.hybrid import (  # noqa: E402
    OBSERVATION_SCALE,
    HybridConfig,
    HybridPolicy,
    ResidualPrior,
    combine_actions,
    make_hybrid_env,
    observation_scale,
    scripted_prior,
)
from oripixel_gym.benchmark import HeldOutSet, rung  # noqa: E402

# Laid over a rung's setting: 3 x 3 modules, plate ii, 1 s episodes of 4 decisions, no size or mass draws.
SMALL = {**SMALL_SURFACE, "max_time": 1.0, "settle": 0.2, "object_scale_range": None, "object_mass_range": None}
ENV_ARGS = [arg for name, value in SMALL.items() for arg in ("--env", f"{name}={json.dumps(value)}")]
PPO_ARGS = ["--algo", "ppo", "--n-envs", "1", "--no-progress", "--timesteps", "192", "--set", "n_steps=64",
            "--set", "batch_size=32", "--set", "n_epochs=1"]


def small_rung(name: str):
    """The rung ``name`` on the small surface, its held-out set one episode of plate ii."""
    r = rung(name)
    return dataclasses.replace(r, default_config=lambda: {**r.default_config(), **SMALL},
                               held_out=HeldOutSet(("ii",), 1, env=r.held_out.env))


def test_reach_is_the_default_training_setting_and_a_rung_name_is_checked():
    assert training_env() == TRAINING_ENV and training_env("reach") is not training_env("reach")
    assert training_env("precision")["amplitude_action"] is True
    with pytest.raises(ValueError, match="'flying' is not a rung of one object; the rungs are reach, precision"):
        training_env("flying")
    with pytest.raises(ValueError, match="'two-objects' is not a rung of one object"):
        training_env("two-objects")
    with pytest.raises(SystemExit):
        train.build_parser().parse_args(["--out", "x", "--rung", "OriPixelReachDict-v0"])


def test_the_observation_scale_and_the_combined_action_follow_the_envs_sizes():
    scale = observation_scale(25)  # 16 entries and a 3 x 3 dead-module mask
    np.testing.assert_array_equal(scale[:16], OBSERVATION_SCALE)
    np.testing.assert_array_equal(scale[16:], 1.0)
    with pytest.raises(ValueError, match="at least 16 entries"):
        observation_scale(12)
    config = HybridConfig(amplitude_gain=0.5)
    prior = ScriptedController(stop_distance=0.001, stop_yaw=0.01).act(np.r_[0.05, 0.0, 0.0, 1.0, np.zeros(12)])
    assert prior.shape == (ACTION_SIZE + 1,) and prior[ACTION_SIZE] == 1.0  # far: full amplitude
    policy = np.zeros(ACTION_SIZE + 1, np.float32)
    policy[ACTION_SIZE] = -1.0
    assert combine_actions(prior, policy, config)[ACTION_SIZE] == pytest.approx(0.5)
    with pytest.raises(ValueError, match=r"shape \(10,\) and the prior's \(11,\)"):
        combine_actions(prior, np.zeros(ACTION_SIZE), config)
    with pytest.raises(ValueError, match="amplitude_gain"):
        HybridConfig(amplitude_gain=3.0)


@pytest.mark.parametrize("name, n_actions, n_obs", [("precision", 11, 16), ("faulty-modules", 10, 25)])
def test_the_hybrid_env_has_the_rungs_sizes_and_prior(name, n_actions, n_obs):
    kwargs = {**training_env(name), **SMALL}
    raw_env, hybrid = gym.make("OriPixelGoal-v0", **kwargs), make_hybrid_env(kwargs, HybridConfig())
    raw, _ = raw_env.reset(seed=4)
    scaled, _ = hybrid.reset(seed=4)
    assert hybrid.observation_space.shape == (n_obs,) and hybrid.action_space.shape == (n_actions,)
    np.testing.assert_allclose(scaled, raw / observation_scale(n_obs), rtol=1e-5)
    prior = scripted_prior(raw_env.unwrapped.goal_config)  # for_goal under the shipped agents' turn rule
    assert prior == ScriptedController.for_goal(raw_env.unwrapped.goal_config, rotation_within_share=False)
    _, _, _, _, info = hybrid.step(np.zeros(n_actions, np.float32))  # the untrained policy's mean: the prior
    np.testing.assert_allclose(info["env_action"], prior.act(raw), atol=1e-6)
    raw_env.close()
    hybrid.close()
    with pytest.raises(ValueError, match="flat Box observation"):
        make_hybrid_env({**kwargs, "goal_conditioned": True}, HybridConfig())


def test_the_hybrid_policy_makes_the_prior_of_the_envs_goal_settings():
    env = gym.make("OriPixelGoal-v0", **{**training_env("precision"), **SMALL})
    obs, _ = env.reset(seed=2)
    goal = env.unwrapped.goal_config

    class Model:
        def predict(self, scaled, deterministic=False):
            return np.full(ACTION_SIZE + 1, 0.3, np.float32), None

    config = HybridConfig()
    wrapped = ResidualPrior(env, config)
    wrapped.reset(seed=2)
    np.testing.assert_allclose(HybridPolicy(Model(), config, goal)(obs), wrapped.combine(Model().predict(obs)[0]),
                               atol=1e-7)
    env.close()


@pytest.mark.parametrize("name, n_actions, n_obs", [("precision", 11, 16), ("faulty-modules", 10, 25)])
def test_ppo_trains_on_a_rung_and_oripixel_benchmark_scores_it_there(tmp_path, monkeypatch, name, n_actions, n_obs):
    from stable_baselines3 import PPO

    out = tmp_path / name
    assert train.main(["--out", str(out), "--rung", name, *PPO_ARGS, *ENV_ARGS]) == 0
    stored = json.loads((out / "train.json").read_text())
    assert stored["rung"] == name and stored["env"] == json.loads(json.dumps({**training_env(name), **SMALL}))
    model = PPO.load(out / "final.zip", device="cpu")
    assert model.num_timesteps == 192
    assert model.action_space.shape == (n_actions,) and model.observation_space.shape == (n_obs,)
    with pytest.raises(SystemExit):
        train.main(["--out", str(out), "--resume", "--rung", "reach"])  # would change what is learned
    monkeypatch.setattr(benchmark, "rung", small_rung)
    bench = tmp_path / f"bench-{name}"
    assert benchmark.main(["--rung", name, "--baseline", str(out / "final.zip"), "--workers", "1",
                           "--out", str(bench)]) == 0
    row = json.loads((bench / "row.json").read_text())
    assert row["rung"] == name and row["episodes"] == 1
    assert row["training"]["rung"] == name and row["training"]["decisions"] == 192 and row["training"]["algo"] == "ppo"
    record = json.loads((bench / "episodes.jsonl").read_text().splitlines()[0])
    assert record["controller"] == "hybrid" and record["decisions"] == 4
