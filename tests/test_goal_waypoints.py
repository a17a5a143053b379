"""A path of waypoints as the goal (the goal setting waypoints) and the waypoints rung: drawn from the reset seed,
passed in order, success at the last one, completion and tracking error in info; one waypoint is the single goal."""

import math

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.benchmark import reach, waypoints
from oripixel_gym.core.config import GoalConfig, SurfaceConfig
from oripixel_gym.core.goal.task import GoalTask, PeriodMotion

TINY = dict(**SMALL_SURFACE, physics="fast", decision_period=0.25, settle=0.2)
ACTIONS = np.random.default_rng(2).uniform(-1, 1, (3, 10)).astype(np.float32)


def test_one_waypoint_is_the_single_goal_bit_for_bit():
    single, path = gym.make("OriPixelGoal-v0", **TINY), gym.make("OriPixelGoal-v0", **TINY, waypoints=1)
    (o1, i1), (o2, i2) = single.reset(seed=6), path.reset(seed=6)
    np.testing.assert_array_equal(o1, o2)
    for action in ACTIONS:
        o1, r1, t1, _, i1 = single.step(action)
        o2, r2, t2, _, i2 = path.step(action)
        np.testing.assert_array_equal(o1, o2)
        assert (r1, t1, i1["is_success"]) == (r2, t2, i2["is_success"])
        assert i2["waypoint"] == 0 and i2["final_waypoint"] and "waypoint" not in i1
    single.close()
    path.close()


def test_the_path_is_drawn_from_the_reset_seed_each_waypoint_around_the_one_before():
    surface = SurfaceConfig()
    task = GoalTask(GoalConfig(waypoints=6, goal_distance_range=(0.06, 0.12)), surface)
    single = GoalTask(GoalConfig(goal_distance_range=(0.06, 0.12)), surface)
    start = (0.24, 0.24)
    task.draw_goal(np.random.default_rng(3), start, 0.1, {})
    single.draw_goal(np.random.default_rng(3), start, 0.1, {})
    assert task.path.shape == (6, 3) and np.array_equal(task.path[0, :2], single.goal_xy)
    assert np.array_equal(task.goal_xy, task.path[0, :2]) and task.waypoint == 0 and not task.final_waypoint
    steps = np.hypot(*np.diff(np.vstack([start, task.path[:, :2]]), axis=0).T)
    inside = (task.path[:, :2] > 0) & (task.path[:, :2] < surface.extent)
    assert (steps[inside.all(axis=1)] >= 0.06 - 1e-12).all() and (steps <= 0.12 + 1e-12).all()
    assert (np.abs(task.path[:, 2] - 0.1) <= 0.2 + 1e-12).all()  # each yaw around the start's (goal_yaw_range)
    again = GoalTask(GoalConfig(waypoints=6, goal_distance_range=(0.06, 0.12)), surface)
    again.draw_goal(np.random.default_rng(3), start, 0.1, {})
    np.testing.assert_array_equal(again.path, task.path)


def test_waypoints_are_passed_in_order_and_success_is_the_last_ones():
    """Tolerances that every pose on this 3 x 3 surface meets: each step passes one waypoint, the last succeeds."""
    env = gym.make("OriPixelGoal-v0", **TINY, waypoints=3, success_distance=0.5, success_yaw=math.pi)
    env.reset(seed=0)
    path = env.unwrapped.task.path.copy()
    for step, action in enumerate(ACTIONS, start=1):
        obs, _, terminated, _, info = env.step(action)
        assert info["is_success"] == terminated == (step == 3)
        assert info["waypoints_reached"] == step and info["completion"] == pytest.approx(step / 3)
        if step < 3:
            assert info["waypoint"] == step and info["goal_xy"] == tuple(path[step, :2])
            np.testing.assert_allclose(obs[:2], path[step, :2] - np.array(info["object_xy"]), atol=1e-6)
    env.close()


def test_the_tracking_error_is_the_distance_from_the_segment_to_the_goal():
    task = GoalTask(GoalConfig(waypoints=2), SurfaceConfig())
    task.draw_goal(np.random.default_rng(0), (0.1, 0.1), 0.0, {"goal_xy": (0.3, 0.1)})
    ticks = np.array([[0.1, 0.1], [0.2, 0.13], [0.35, 0.1], [0.05, 0.06]])
    motion = PeriodMotion(ticks[0], 0.0, ticks, np.zeros(4), np.zeros((4, 3)), np.tile([1.0, 0, 0, 0], (4, 1)), 0.03)
    np.testing.assert_allclose(task.tracking_errors(motion), [0.03, 0.05, math.hypot(0.05, 0.04)])


def test_the_waypoints_rung():
    spec = gym.spec("OriPixelWaypoints-v0")
    assert spec.kwargs == {**reach.default_config(), "waypoints": 5, "goal_distance_range": (0.06, 0.12),
                           "max_time": 60.0}
    assert spec.max_episode_steps == 240 and waypoints.RUNG.held_out.size == 30
