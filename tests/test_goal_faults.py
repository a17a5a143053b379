"""Dead modules of the goal env (fault_count_range, fault_kind, faults_observed) and the faulty-modules rungs: drawn
from the reset seed, rest ones hold the rest pose, limp ones have no servo gain for that episode only."""

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.benchmark import faulty_modules
from oripixel_gym.core import constants as C
from oripixel_gym.sim.randomization import limp_servos

TINY = dict(**SMALL_SURFACE, physics="fast", decision_period=0.25, settle=0.2, record_trajectory=True)


def test_faults_are_drawn_from_the_reset_seed_and_shown_only_when_observed():
    shown = gym.make("OriPixelGoal-v0", **TINY, fault_count_range=(2, 3), faults_observed=True)
    hidden = gym.make("OriPixelGoal-v0", **TINY, fault_count_range=(2, 3))
    assert shown.observation_space.shape == (16 + 9,) and hidden.observation_space.shape == (16,)
    drawn = []
    for seed in range(6):
        obs, info = shown.reset(seed=seed)
        hidden_obs, hidden_info = hidden.reset(seed=seed)
        faults = info["faults"]
        assert faults == hidden_info["faults"] and 2 <= len(faults["rest"]) + len(faults["limp"]) <= 3
        mask = np.zeros(9)
        mask[faults["rest"] + faults["limp"]] = 1.0
        np.testing.assert_array_equal(obs[16:], mask)
        np.testing.assert_array_equal(obs[:16], hidden_obs)
        drawn.append(faults)
    assert shown.reset(seed=3)[1]["faults"] == drawn[3]
    assert any(f["rest"] for f in drawn) and any(f["limp"] for f in drawn)  # "both": each kind drawn
    shown.close()
    hidden.close()


def test_limp_modules_have_no_servo_gain_for_their_episode_only():
    env = gym.make("OriPixelGoal-v0", **TINY, fault_count_range=(1, 1), fault_kind="limp")
    model = env.unwrapped.model
    gains, bias = model.actuator_gainprm[:, 0].copy(), model.actuator_biasprm[:, 1].copy()
    seen = set()
    for seed in range(4):
        _, info = env.reset(seed=seed)
        limp = limp_servos(tuple(info["faults"]["limp"]))
        seen.add(tuple(info["faults"]["limp"]))
        assert (model.actuator_gainprm[limp, 0] == 0).all() and (model.actuator_biasprm[limp, 1] == 0).all()
        others = np.setdiff1d(np.arange(model.nu), limp)
        np.testing.assert_array_equal(model.actuator_gainprm[others, 0], gains[others])
        np.testing.assert_array_equal(model.actuator_biasprm[others, 1], bias[others])
    assert len(seen) > 1
    env.close()


def test_rest_modules_hold_the_rest_pose_and_are_not_driven():
    env = gym.make("OriPixelGoal-v0", **TINY, fault_count_range=(2, 2), fault_kind="rest")
    _, info = env.reset(seed=5)
    rest = info["faults"]["rest"]
    assert len(rest) == 2 and info["faults"]["limp"] == []
    for _ in range(2):
        *_, step = env.step(np.random.default_rng(0).uniform(-1, 1, 10).astype(np.float32))
        controls = step["trajectory"]["controls"].reshape(-1, 9, 3)
        np.testing.assert_array_equal(controls[:, rest], C.SETTLE_LEG_ANGLE)
        assert not step["trajectory"]["active"][:, rest].any()
    env.close()


def test_fault_settings_are_checked_by_name():
    with pytest.raises(ValueError, match="more dead modules than this 3 x 3 surface has modules"):
        gym.make("OriPixelGoal-v0", **TINY, fault_count_range=(2, 10))
    with pytest.raises(ValueError, match="fault_count_range must be two whole numbers"):
        gym.make("OriPixelGoal-v0", **TINY, fault_count_range=(1.5, 2))
    with pytest.raises(ValueError, match="fault_kind must be one of"):
        gym.make("OriPixelGoal-v0", **TINY, fault_kind="broken")


def test_the_hardware_env_refuses_drawn_faults():
    pytest.importorskip("dynamixel_sdk")
    from oripixel_gym.real.goal_env import OriPixelRealGoalEnv

    with pytest.raises(ValueError, match="dead modules are drawn in simulation only"):
        OriPixelRealGoalEnv(port="/dev/null", fault_count_range=(1, 2))


def test_the_faulty_modules_rungs_show_and_hide_the_mask():
    shown, hidden = gym.spec("OriPixelFaultyModules-v0"), gym.spec("OriPixelFaultyModulesHidden-v0")
    assert shown.kwargs == {**hidden.kwargs, "faults_observed": True}
    assert hidden.kwargs["fault_count_range"] == faulty_modules.FAULT_COUNT_RANGE == (2, 4)
    assert "faults_observed" not in hidden.kwargs and shown.max_episode_steps == hidden.max_episode_steps == 80
    env = gym.make("OriPixelFaultyModulesDict-v0")
    assert env.observation_space["observation"].shape == (12 + 25,)
    env.close()
