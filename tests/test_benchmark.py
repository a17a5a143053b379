"""The benchmark's rungs: registered lazily, each id its setting; rung 1 is the training setting, bit for bit."""

import json
import subprocess
import sys
import textwrap

import gymnasium as gym
import numpy as np
import pytest

import oripixel_gym  # noqa: F401  (registers the envs)
from baselines.learning import rollouts
from baselines.learning.env_settings import TRAINING_ENV
from oripixel_gym.benchmark import RUNGS, reach, rung

# TRAINING_ENV as it was written before the rung became its home (a PPO model is trained on these values).
TRAINING_ENV_BEFORE = {
    "physics": "fast", "obj": {"type": "box", "size": [0.25, 0.25, 0.01], "mass": 0.2, "name": "training box 250x250"},
    "decision_period": 0.25, "max_time": 20.0,
    "object_scale_range": (0.6, 1.4), "object_mass_range": (0.1, 0.4), "friction_range": (0.3, 0.7),
    "start_offset_range": (-0.03, 0.03), "start_yaw_range": (-0.5, 0.5), "goal_yaw_range": (-0.5, 0.5),
}


def test_import_registers_every_rung_without_loading_mujoco():
    code = textwrap.dedent("""
        import json, sys
        import oripixel_gym
        from gymnasium.envs.registration import registry
        print(json.dumps({"ids": sorted(k for k in registry if k.startswith("OriPixel")),
                          "mujoco": sorted(m for m in sys.modules if m == "mujoco" or m.startswith("mujoco."))}))
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-3000:]
    found = json.loads(out.stdout.strip().splitlines()[-1])
    assert found["mujoco"] == []
    assert {r.env_id for r in RUNGS} <= set(found["ids"])


def test_reach_is_the_training_setting_as_it_was():
    assert TRAINING_ENV == TRAINING_ENV_BEFORE and list(TRAINING_ENV) == list(TRAINING_ENV_BEFORE)
    spec = gym.spec("OriPixelReach-v0")
    assert spec.kwargs == TRAINING_ENV_BEFORE
    assert spec.max_episode_steps == 80 == round(TRAINING_ENV["max_time"] / TRAINING_ENV["decision_period"])
    assert spec.reward_threshold is None
    assert rung("reach") is rung("OriPixelReach-v0") is reach.RUNG
    with pytest.raises(KeyError, match="the rungs are reach"):
        rung("nonsense")


def test_reach_held_out_set_is_the_evaluation_set_of_oripixel_evaluate_goal():
    held = reach.RUNG.held_out
    assert held.objects == rollouts.HELD_OUT_OBJECTS and held.size == 60
    assert all(held.episode_seed(obj, e) == rollouts.episode_seed(obj, e) for obj in held.objects for e in (0, 19))
    for obj in held.objects:
        rung_kwargs = reach.RUNG.held_out_env(obj)
        evaluation_kwargs = rollouts.held_out_env_kwargs(obj, {})
        assert {k: v for k, v in rung_kwargs.items() if v is not None} == evaluation_kwargs


def test_reach_episodes_are_those_of_the_training_env_bit_for_bit():
    """The same seed and actions on the registered rung and on OriPixelGoal-v0 with TRAINING_ENV."""
    actions = np.random.default_rng(3).uniform(-1, 1, (4, 10)).astype(np.float32)
    runs = []
    for env in (gym.make("OriPixelReach-v0"), gym.make("OriPixelGoal-v0", **TRAINING_ENV_BEFORE)):
        obs, _ = env.reset(seed=7)
        trace = [obs]
        for action in actions:
            obs, reward, terminated, truncated, info = env.step(action)
            trace += [obs, np.array([reward, terminated, truncated, info["time"]])]
        runs.append(np.concatenate(trace))
        env.close()
    np.testing.assert_array_equal(runs[0], runs[1])


def test_docs_benchmark_maps_every_rung_id():
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "docs" / "benchmark.md").read_text()
    missing = [env_id for r in RUNGS for env_id in r.env_ids if f"`{env_id}` |" not in text]
    missing += [env_id for r in RUNGS for env_id in r.real_env_ids if f"`{env_id}`" not in text]
    assert not missing, f"docs/benchmark.md's ladder lacks {missing}"


def test_the_prototype_preset_lays_the_xl320_and_its_spreads_over_any_rung():
    from oripixel_gym.benchmark import precision, prototype

    for r, base in ((rung("reach-prototype"), reach.default_config()),
                    (rung("precision-prototype"), precision.default_config())):
        assert gym.spec(r.env_id).kwargs == {**base, **prototype.PROTOTYPE_ACTUATION}
    env = gym.make("OriPixelReachPrototype-v0", rows=3, cols=3, obj="ii", settle=0.2)
    ranges = prototype.PROTOTYPE_ACTUATION
    drawn = []
    for seed in (0, 1):
        _, info = env.reset(seed=seed)
        servos = info["context"]["servos"]
        assert ranges["servo_kp_scale_range"][0] <= servos["kp_scale"] <= ranges["servo_kp_scale_range"][1]
        assert ranges["servo_delay_range"][0] <= servos["delay"] <= ranges["servo_delay_range"][1]
        assert ranges["servo_kp_spread_range"][0] <= servos["kp_spread"] <= ranges["servo_kp_spread_range"][1]
        drawn.append(env.unwrapped.model.actuator_gainprm[:, 0].copy())
        *_, info = env.step(np.zeros(10, np.float32))
        assert info["healthy"]
    assert not np.array_equal(drawn[0], drawn[1])  # each episode its own gains, per servo
    env.close()


def test_reach_precision_and_waypoints_run_on_the_hardware_path_under_their_goal_settings():
    from oripixel_gym.core.config import GOAL_SETTINGS
    from oripixel_gym.virtual.replay import running_virtual_robot

    registered = {env_id for env_id in gym.registry if env_id.startswith("OriPixelReal")}
    real_ids = {env_id for r in RUNGS for env_id in r.real_env_ids}
    assert real_ids == {f"OriPixelReal{task}{form}-v0" for task in ("Reach", "Precision", "Waypoints")
                        for form in ("", "Dict")} and real_ids <= registered
    for r in RUNGS:
        for env_id in r.real_env_ids:
            spec = gym.spec(env_id)
            assert spec.entry_point == "oripixel_gym.real.goal_env:OriPixelRealGoalEnv"
            goal = {k: v for k, v in r.default_config().items() if k in GOAL_SETTINGS}
            assert spec.kwargs == {**goal, **({"goal_conditioned": True} if "Dict" in env_id else {})}
            assert spec.max_episode_steps == r.max_episode_steps
            assert rung(env_id) is r
    assert rung("faulty-modules").real_env_ids == () == rung("reach-prototype").real_env_ids

    small = dict(rows=3, cols=3, obj="ii", settle=0.3)
    with running_virtual_robot(start_xy=(0.12, 0.12), **small) as (_, path, pose_url):
        env = gym.make("OriPixelRealPrecisionDict-v0", port=path, pose_source=pose_url, **small)
        try:
            assert env.action_space.shape == (11,) and set(env.observation_space) == {
                "observation", "achieved_goal", "desired_goal"}
            obs, _ = env.reset(seed=3)
            stand_still = np.zeros(11, np.float32)
            stand_still[10] = -1.0  # the amplitude entry: the surface holds the rest pose
            obs, reward, terminated, truncated, info = env.step(stand_still)
        finally:
            env.close()
    assert info["amplitude"] == 0.0 and "held" in info and not terminated
    assert reward == env.unwrapped.task.compute_reward(obs["achieved_goal"], obs["desired_goal"], info)
