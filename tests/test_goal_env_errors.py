"""OriPixelGoal-v0's error paths: a step outside an episode, a bad goal option, a goal range the surface cannot hold."""

import math

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.envs.oripixel_goal_v0 import ACTION_NAMES

SMALL = dict(**SMALL_SURFACE, settle=0.3, physics="fast")
ZERO = np.zeros(len(ACTION_NAMES), np.float32)


def test_step_after_the_episode_ended_raises_until_reset():
    env = gym.make("OriPixelGoal-v0", decision_period=0.05, **SMALL)
    env.reset(seed=0, options={"goal_xy": (0.12, 0.12), "goal_yaw": 0.0})  # the goal where the object rests
    terminated = env.step(ZERO)[2]
    assert terminated
    with pytest.raises(RuntimeError, match=r"call reset\(\) before step\(\)"):
        env.step(ZERO)  # no second success reward
    env.reset(seed=0, options={"goal_xy": (0.2, 0.2)})
    assert not env.step(ZERO)[2]  # a reset starts the next episode
    truncated = gym.make("OriPixelGoal-v0", decision_period=0.05, max_time=0.05, **SMALL)
    truncated.reset(seed=0, options={"goal_xy": (0.2, 0.2)})
    assert truncated.step(ZERO)[3]
    with pytest.raises(RuntimeError, match=r"call reset\(\) before step\(\)"):
        truncated.step(ZERO)


def test_step_before_the_first_reset_raises():
    env = gym.make("OriPixelGoal-v0", decision_period=0.05, **SMALL)
    with pytest.raises(RuntimeError, match=r"call reset\(\) before step\(\)"):
        env.unwrapped.step(ZERO)


def test_a_goal_xy_off_the_surface_is_named_goal_xy():
    env = gym.make("OriPixelGoal-v0", decision_period=0.05, **SMALL)
    with pytest.raises(ValueError, match=r"^goal_xy must be a point over the surface, x in \[0, 0.240\] m"):
        env.reset(seed=0, options={"goal_xy": (0.5, 0.1)})


def test_a_goal_distance_range_beyond_the_surface_is_refused_at_construction():
    reach = math.hypot(0.24, 0.24)  # the 3 x 3 surface's diagonal [m]
    with pytest.raises(ValueError, match=rf"goal_distance_range = \(1.0, 2.0\) m .* {reach:.3f} m apart"):
        gym.make("OriPixelGoal-v0", goal_distance_range=(1.0, 2.0), **SMALL)
