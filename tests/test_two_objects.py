"""Two objects on one surface (OriPixelTwoObjects-v0): both objects in one model, touching each other; each
object moved by its own command and only by the modules under it; the one-object step's pieces give the same
motion as OriPixelGoal-v0 where the other object is far; the goal-conditioned form; refusals by name."""

import gymnasium as gym
import numpy as np
import pytest

import oripixel_gym  # noqa: F401
from oripixel_gym.core.objects import OBJECTS
from oripixel_gym.envs.oripixel_two_objects_v0 import OriPixelTwoObjectsEnv
from oripixel_gym.sim.pair import PairSimulator

SMALL = {"physics": "fast", "rows": 4, "cols": 7, "objects": ("ii", "ii"), "max_time": 2.0, "settle": 0.2}


def test_the_second_object_is_a_body_of_its_own_that_the_first_one_holds_up():
    env = OriPixelTwoObjectsEnv(**SMALL)
    sim = env.simulator
    assert sim.model.body("second_object").id != sim.model.body("object").id
    pitch = env.config.pitch
    apart = sim.reset_pair_to_settled(((1.0 * pitch, 1.5 * pitch, 0.0), (5.0 * pitch, 1.5 * pitch, 0.3)), 0.2)
    pos, quat = sim.object_poses()
    assert apart is None and np.allclose(pos[:, :2], [[pitch, 1.5 * pitch], [5 * pitch, 1.5 * pitch]], atol=1e-3)
    assert np.allclose(quat[0], [1, 0, 0, 0], atol=1e-3) and quat[1][3] == pytest.approx(np.sin(0.15), abs=1e-3)
    stacked = sim.reset_pair_to_settled(((2.0 * pitch, 1.5 * pitch, 0.0), (2.0 * pitch, 1.5 * pitch, 0.0)), 0.2)
    pos, _ = sim.object_poses()
    assert stacked.startswith("second object: the settled object is +") and pos[1, 2] - pos[0, 2] > 0.009  # on top
    with pytest.raises(TypeError, match="two poses"):
        sim.reset_to_settled((0.1, 0.1), 0.0, 0.2)


def test_each_object_follows_its_own_command_and_no_module_serves_both():
    env = OriPixelTwoObjectsEnv(**SMALL, amplitude_action=True, record_trajectory=True)
    env.reset(seed=0)
    start = [np.array(o) for o in (env.episode.episodes[i].runner.pose()[0][:2] for i in range(2))]
    action = np.zeros(22)
    action[8], action[10] = 0.5, 1.0  # first object: +y at full amplitude
    action[21] = -1.0  # second object: amplitude 0, stand still
    for _ in range(6):
        *_, info = env.step(action)
        first, second = info["trajectory"]["active"]
        assert first.any() and second.any() and not (first & second).any()
        assert info["trajectory"]["pos"].shape == (len(info["trajectory"]["t"]), 2, 3)
    moved = [np.subtract(o["object_xy"], s) for o, s in zip(info["objects"], start)]
    assert moved[0][1] > 0.005 and abs(moved[0][0]) < 0.003  # 1.5 s along +y
    assert np.hypot(*moved[1]) < 0.001  # the second plate stood still
    assert info["objects"][1]["amplitude"] == 0.0 and info["objects"][0]["amplitude"] == 1.0


def test_mirrored_commands_move_mirrored_objects_and_either_half_as_one_object_env_does():
    env = OriPixelTwoObjectsEnv(**SMALL, start_yaw=0.0)
    extent = env.config.extent
    env.reset(seed=0)
    action = np.zeros(20)
    action[8], action[18] = 0.0, 1.0  # first +x, second -x: mirror images about the surface's middle
    for _ in range(4):
        *_, info = env.step(action)
    (x0, y0), (x1, y1) = (o["object_xy"] for o in info["objects"])
    assert x0 - env.nominal_starts[0][0] > 0.005
    assert x0 + x1 == pytest.approx(extent[0], abs=1e-4) and y0 == pytest.approx(y1, abs=1e-4)
    single = gym.make("OriPixelGoal-v0", physics="fast", rows=4, cols=7, obj="ii", max_time=2.0, settle=0.2,
                      decision_period=0.25, start_xy=env.nominal_starts[0], start_yaw=0.0)
    single.reset(seed=0)
    for _ in range(4):
        *_, one = single.step(action[:10])
    assert np.allclose(one["object_xy"], (x0, y0), atol=5e-4)  # the other plate, 480 mm away, changes little


def test_the_goal_conditioned_form_rewards_both_goals_or_neither():
    env = gym.make("OriPixelTwoObjectsDict-v0", rows=4, cols=7, objects=("ii", "ii"), max_time=0.5, settle=0.2)
    obs, _ = env.reset(seed=1)
    assert {k: v.shape for k, v in obs.items()} == {"observation": (24,), "achieved_goal": (8,), "desired_goal": (8,)}
    obs, reward, *_ = env.step(env.action_space.sample() * 0)
    assert reward == env.unwrapped.compute_reward(obs["achieved_goal"], obs["desired_goal"], {}) == -1.0
    goals = np.stack([obs["achieved_goal"], obs["desired_goal"]])
    both = np.stack([obs["achieved_goal"], obs["achieved_goal"]])
    one = np.stack([obs["achieved_goal"], np.concatenate([obs["achieved_goal"][:4], obs["desired_goal"][4:]])])
    assert env.unwrapped.compute_reward(both[0], both[1], {}) == 0.0
    assert env.unwrapped.compute_reward(one[0], one[1], {}) == -1.0
    assert env.unwrapped.compute_reward(goals, goals, {}).tolist() == [0.0, 0.0]


def test_the_registered_task_is_the_rungs_setting():
    env = gym.make("OriPixelTwoObjects-v0")
    assert env.spec.max_episode_steps == 80
    assert env.action_space.shape == (22,) and env.observation_space.shape == (32,)  # with the amplitude entries
    assert [o.name for o in env.unwrapped.objects] == [OBJECTS["i"].name, OBJECTS["ii"].name]
    assert (env.unwrapped.config.rows, env.unwrapped.config.cols) == (5, 9)
    env.close()


@pytest.mark.parametrize("kwargs, named", [
    ({"obj": "i"}, r"does not take \['obj'\]"),
    ({"fault_count_range": (1, 2)}, r"does not take \['fault_count_range'\]"),
    ({"decision_period": None}, "decision_period must be a number of seconds here"),
    ({"objects": ("v", "ii")}, "objects must be two rigid objects"),
    ({"objects": ("ii",)}, "objects must be two rigid objects"),
    ({"starts": ((0.1, 0.1),)}, r"starts must be two \(x, y\) starts"),
    ({"physics": "reduced"}, "physics='reduced' has no second object"),
])
def test_bad_arguments_are_refused_by_name(kwargs, named):
    with pytest.raises((TypeError, ValueError), match=named):
        OriPixelTwoObjectsEnv(**{**SMALL, **kwargs})


def test_the_pair_simulator_takes_rigid_objects_only():
    from oripixel_gym.core.config import EnvConfig

    with pytest.raises(ValueError, match="objects must be two rigid objects"):
        PairSimulator(EnvConfig.from_kwargs(physics="fast", rows=3, cols=3).surface, (OBJECTS["i"], OBJECTS["v"]))


def test_the_default_config_builds_the_env_it_describes():
    from oripixel_gym.envs import two_objects_default_config

    config = two_objects_default_config()
    assert config["objects"] == ("ii", "ii") and config["decision_period"] == 0.25 and "obj" not in config
    env = OriPixelTwoObjectsEnv(**{**config, "rows": 4, "cols": 7, "settle": 0.2})
    obs, info = env.reset(seed=0)
    assert obs.shape == (32,) and len(info["objects"]) == 2 and info["context"]["friction"] == config["friction"]


def test_a_held_out_episode_of_the_two_object_rung_records_both_objects():
    from baselines.learning import rollouts
    from oripixel_gym.benchmark import rung

    env = {**rung("two-objects").held_out_env("ii"), "rows": 4, "cols": 7, "max_time": 1.0, "settle": 0.2}
    assert env["objects"] == ("ii", "ii") and "obj" not in env
    record, = rollouts.evaluate_object("scripted", "ii", [0], env, None, None)
    assert rollouts.check_record(record) is record and record["seed"] == rollouts.episode_seed("ii", 0)
    assert len(record["goal_xy"]) == 2 and np.shape(record["path_xy"]) == (record["decisions"] + 1, 2, 2)
    assert record["decisions"] == 4 and record["z_std_mm"] > 0  # 1 s of 0.25 s decisions


@pytest.mark.parametrize("env_id", ["OriPixelTwoObjects-v0", "OriPixelTwoObjectsDict-v0"])
def test_gymnasium_env_checker_passes(env_id):
    from gymnasium.utils.env_checker import check_env

    env = gym.make(env_id, rows=4, cols=7, objects=("ii", "ii"), settle=0.2, max_time=1.0)
    try:
        check_env(env.unwrapped, skip_render_check=True)
    finally:
        env.close()
