"""The goal-conditioned form of the goal env (every rung's ``...Dict-v0``): Gymnasium-Robotics' Dict observation,
a vectorised sparse ``compute_reward`` that is the step's reward, success that does not end the episode, and HER."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.benchmark import RUNGS
from oripixel_gym.core.goal.task import GOAL_FREE_NAMES, OBSERVATION_NAMES

# 3 x 3 modules, object ii, 0.1 s decisions, a short settle: a step costs a few tens of ms.
TINY = dict(**SMALL_SURFACE, decision_period=0.1, settle=0.2)


def make(env_id: str = "OriPixelReachDict-v0", **kwargs) -> gym.Env:
    return gym.make(env_id, **{**TINY, **kwargs})


def test_every_rung_has_a_goal_conditioned_id():
    for r in RUNGS:
        spec = gym.spec(r.dict_env_id)
        assert spec.kwargs == {**r.default_config(), "goal_conditioned": True}
        assert spec.max_episode_steps == r.max_episode_steps
        assert "goal_conditioned" not in gym.spec(r.env_id).kwargs


def test_gymnasium_env_checker_passes():
    env = make(max_episode_steps=4)
    try:
        check_env(env.unwrapped, skip_render_check=True)
    finally:
        env.close()


def test_the_step_reward_is_compute_reward_of_its_own_goals_and_the_observation_is_the_goal_free_part():
    actions = np.random.default_rng(0).uniform(-1, 1, (5, 10)).astype(np.float32)
    env, box = make(), gym.make("OriPixelReach-v0", **TINY)
    try:
        obs, _ = env.reset(seed=4)
        box_obs, _ = box.reset(seed=4)
        free = [OBSERVATION_NAMES.index(name) for name in GOAL_FREE_NAMES]
        rewards, achieved, desired = [], [], []
        for action in actions:
            np.testing.assert_array_equal(obs["observation"], box_obs[free])
            obs, reward, terminated, truncated, info = env.step(action)
            box_obs, *_ = box.step(action)
            assert reward == env.unwrapped.compute_reward(obs["achieved_goal"], obs["desired_goal"], info)
            assert np.hypot(*(obs["achieved_goal"][:2] - obs["desired_goal"][:2])) == pytest.approx(info["distance"],
                                                                                                   abs=1e-6)
            rewards.append(reward)
            achieved.append(obs["achieved_goal"])
            desired.append(obs["desired_goal"])
        batch = env.unwrapped.compute_reward(np.array(achieved), np.array(desired), [{}] * len(achieved))
        assert batch.shape == (len(actions),) and batch.dtype == np.float32
        np.testing.assert_array_equal(batch, rewards)
        np.testing.assert_array_equal(env.unwrapped.compute_reward(np.array(achieved), np.array(achieved), None), 0.0)
    finally:
        env.close()
        box.close()


def test_compute_reward_is_0_inside_both_tolerances_and_minus_1_outside_either():
    env = make(success_distance=0.01, success_yaw=0.05)
    try:
        goal = np.array([0.1, 0.1, 1.0, 0.0])
        poses = np.array([[0.1, 0.109, 1.0, 0.0], [0.1, 0.111, 1.0, 0.0],
                          [0.1, 0.1, np.cos(0.04), np.sin(0.04)], [0.1, 0.1, np.cos(-0.06), np.sin(-0.06)]])
        np.testing.assert_array_equal(env.unwrapped.compute_reward(poses, np.tile(goal, (4, 1)), {}), [0, -1, 0, -1])
    finally:
        env.close()


def test_success_does_not_end_the_episode():
    """A goal at the start with generous tolerances: every period succeeds, none terminates."""
    env = make(success_distance=0.05, success_yaw=3.0)
    try:
        _, info = env.reset(seed=1)
        env.reset(seed=1, options={"goal_xy": info["object_xy"], "goal_yaw": info["object_yaw"]})
        for _ in range(3):
            obs, reward, terminated, truncated, info = env.step(np.zeros(10, np.float32))
            assert info["is_success"] and reward == 0.0 and not terminated
    finally:
        env.close()


def test_sb3_sac_with_her_trains_on_it():
    pytest.importorskip("stable_baselines3")
    import torch
    from stable_baselines3 import SAC, HerReplayBuffer

    torch.set_num_threads(1)
    env = make(max_episode_steps=10)
    model = SAC("MultiInputPolicy", env, replay_buffer_class=HerReplayBuffer,
                replay_buffer_kwargs={"n_sampled_goal": 4, "goal_selection_strategy": "future"},
                learning_starts=100, batch_size=32, policy_kwargs={"net_arch": [32, 32]}, seed=0, device="cpu")
    model.learn(200)
    assert model.num_timesteps == 200 and model.replay_buffer.size() == 200
    action, _ = model.predict(env.reset(seed=0)[0], deterministic=True)
    assert env.action_space.contains(action)
    env.close()


def test_only_the_goal_conditioned_form_has_compute_reward():
    """SB3 and Gymnasium-Robotics take an env with a compute_reward for a goal-conditioned one."""
    env = gym.make("OriPixelReach-v0", **TINY)
    try:
        assert not hasattr(env.unwrapped, "compute_reward")
        with pytest.raises(AttributeError, match="goal_conditioned=True"):
            env.unwrapped.compute_reward
    finally:
        env.close()
