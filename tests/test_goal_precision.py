"""The goal env's amplitude entry (amplitude_action) and held success (success_hold), the precision rung and the
scripted controller's stop; the defaults leave OriPixelGoal-v0 as it was."""

import math

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from baselines.learning.controllers import ScriptedController, twist_action
from oripixel_gym.benchmark import precision, reach
from oripixel_gym.core import constants as C
from oripixel_gym.core.config import GoalConfig, SurfaceConfig
from oripixel_gym.core.controller import SurfaceLayout
from oripixel_gym.core.goal.commands import CommandSchedule
from oripixel_gym.core.goal.task import GoalTask
from oripixel_gym.core.objects import resolve_object

TINY = dict(**SMALL_SURFACE, physics="fast", decision_period=0.25, settle=0.2, record_trajectory=True)


def run(env, actions, seed=0, options=None):
    env.reset(seed=seed, options=options)
    return [env.step(a) for a in actions]


def test_the_amplitude_entry_at_plus_one_is_the_cpg_as_before_bit_for_bit():
    actions = np.random.default_rng(1).uniform(-1, 1, (3, 10)).astype(np.float32)
    plain, scaled = gym.make("OriPixelGoal-v0", **TINY), gym.make("OriPixelGoal-v0", **TINY, amplitude_action=True)
    assert plain.action_space.shape == (10,) and scaled.action_space.shape == (11,)
    full = np.hstack([actions, np.ones((3, 1), np.float32)])
    for (o1, r1, *_, i1), (o2, r2, *_, i2) in zip(run(plain, actions), run(scaled, full)):
        np.testing.assert_array_equal(o1, o2)
        np.testing.assert_array_equal(i1["trajectory"]["controls"], i2["trajectory"]["controls"])
        assert r1 == r2 and i2["amplitude"] == 1.0 and "amplitude" not in i1
    with pytest.raises(ValueError):
        scaled.step(actions[0])  # 10 entries where 11 are asked
    plain.close()
    scaled.close()


def test_amplitude_minus_one_stands_still_and_the_change_is_blended_in():
    env = gym.make("OriPixelGoal-v0", **TINY, amplitude_action=True)
    go, stop = twist_action(0.0, 0.0, 1.0), twist_action(0.0, 0.0, 0.0)
    steps = run(env, [go] * 4 + [stop] * 4)
    controls = np.concatenate([s[4]["trajectory"]["controls"] for s in steps])
    xy = np.array([s[4]["object_xy"] for s in steps])
    assert np.hypot(*(xy[3] - xy[1])) > 4e-3  # moving at full amplitude (after the start-up period)
    assert np.hypot(*(xy[7] - xy[6])) < 5e-5  # standing still once the object has come to rest
    # The active modules' servos end at the rest pose, and no physics step jumps more than when moving.
    last = steps[-1][4]["trajectory"]
    np.testing.assert_allclose(last["controls"][-1][np.repeat(last["active"][-1], 3)], C.SETTLE_LEG_ANGLE, atol=1e-12)
    # Servos of the modules active throughout periods 3 and 4 (an activation change is a step by the paper's rule).
    active = np.repeat(np.vstack([steps[3][4]["trajectory"]["active"], steps[4][4]["trajectory"]["active"]]).all(0), 3)
    assert active.sum() >= 3
    jumps = np.abs(np.diff(controls[:, active], axis=0)).max(axis=1)
    # The change of amplitude at step 200 (1 s) is blended in over the 0.1 s transition (20 steps, a smoothstep of
    # slope at most 1.5 / 20), not taken at once.
    at_once = np.abs(controls[199, active] - C.SETTLE_LEG_ANGLE).max()
    assert at_once > 0.2 and jumps[199:230].max() <= 1.5 / 20 * at_once + jumps[:199].max()
    env.close()


def test_the_schedule_scales_every_role_towards_the_rest_pose():
    surface = SurfaceConfig(rows=3, cols=3)
    task = GoalTask(GoalConfig(amplitude_action=True), surface)
    plan, _, _ = task.plan(twist_action(0.3, 0.2, 1.0), SurfaceLayout.from_config(surface), np.array([0.12, 0.12]))
    theta = {}
    for amplitude in (1.0, 0.25, 0.0):
        schedule = CommandSchedule(SurfaceLayout.from_config(surface), 0.005, 0.1)
        schedule.begin(resolve_object("ii"))
        command, fit = schedule.fit_command(task.base_params, task.base_params, plan, 50, amplitude)
        assert fit.fallback is None and command.amplitude == amplitude
        schedule.set_command(command)
        theta[amplitude] = schedule.period_targets(50).targets
    np.testing.assert_allclose(theta[0.0], C.SETTLE_LEG_ANGLE, atol=1e-12)
    np.testing.assert_allclose(theta[0.25] - C.SETTLE_LEG_ANGLE, 0.25 * (theta[1.0] - C.SETTLE_LEG_ANGLE), atol=1e-12)


@pytest.mark.parametrize("hold, first_success", [(None, 1), (0.6, 3)])
def test_success_holds_the_tolerances_for_success_hold_seconds_across_decisions(hold, first_success):
    """Standing still on the goal: one period's ticks suffice by default; 0.6 s of 0.25 s periods need three."""
    env = gym.make("OriPixelGoal-v0", **TINY, amplitude_action=True, success_hold=hold, success_distance=0.01,
                   success_yaw=0.1)
    _, info = env.reset(seed=2)
    env.reset(seed=2, options={"goal_xy": info["object_xy"], "goal_yaw": info["object_yaw"]})
    for decision in range(1, 5):
        _, _, terminated, _, info = env.step(twist_action(0.0, 0.0, 0.0))
        assert info["is_success"] == terminated == (decision == first_success)
        if hold is not None:
            assert info["held"] == pytest.approx(0.25 * decision)
        if terminated:
            break
    env.close()


def test_success_hold_is_checked_by_name():
    with pytest.raises(ValueError, match=r"success_hold = -1.0 is outside its valid range"):
        GoalConfig(success_hold=-1.0)


def test_the_precision_rung_is_reach_with_the_tolerance_held_and_the_amplitude_entry():
    spec = gym.spec("OriPixelPrecision-v0")
    assert spec.kwargs == {**reach.default_config(), "success_distance": 0.002, "success_yaw": math.radians(1.0),
                           "success_hold": 1.0, "amplitude_action": True}
    assert spec.max_episode_steps == 80 and precision.RUNG.held_out.size == 30


def test_the_scripted_controller_slows_down_and_stops_inside_half_the_tolerances():
    controller = ScriptedController.for_goal(GoalConfig(**{k: v for k, v in precision.default_config().items()
                                                           if k in ("success_distance", "success_yaw",
                                                                    "success_hold", "amplitude_action")}))
    assert controller.stop_distance == 0.001 and ScriptedController.for_goal(GoalConfig()) == ScriptedController()

    def obs(dx, yaw_error):
        o = np.zeros(16, np.float32)
        o[0], o[2], o[3] = dx, math.sin(yaw_error), math.cos(yaw_error)
        return o

    far, near, inside = (controller.act(obs(d, 0.0)) for d in (0.05, 0.006, 0.0008))
    assert far.shape == (11,) and far[10] == 1.0  # full amplitude far away
    assert near[10] == pytest.approx(2 * 0.5 - 1, abs=1e-6)  # 6 mm of 12: half the amplitude
    assert inside[10] == -1.0  # stand still
    assert controller.act(obs(0.0008, math.radians(0.8)))[10] > -1.0  # the yaw still out: keep moving slowly
