"""Batch evaluation and vector envs give exactly the results of single episodes."""

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym
from oripixel_gym import PUBLISHED_PARAMS

SMALL = dict(task="y-", **SMALL_SURFACE, duration=0.4, settle=0.2)


def _actions():
    base = PUBLISHED_PARAMS["fast", "Y+"]
    faster, higher = base.copy(), base.copy()
    faster[2] = 0.8
    higher[3] = 0.038
    infeasible = np.array([0.04, 0.79, 0.5, 0.04, 0.26, 1.0, np.pi, 0.2])
    return [base, faster, higher, infeasible]


def _sequential(actions):
    env = gym.make("OriPixel-v0", **SMALL)
    env.reset(seed=0)
    return [env.step(a)[1:] for a in actions]


def test_batch_equals_sequential_episodes_bit_for_bit():
    actions = _actions()
    sequential = _sequential(actions)
    with oripixel_gym.BatchEvaluator(workers=2, **SMALL) as batch:
        results = batch.evaluate(actions)
    for (reward, _, _, info), result in zip(sequential, results):
        assert result.reward == reward
        for key in ("v", "omega", "max_z", "z_std", "displacement_x", "displacement_y", "J", "feasible"):
            assert result.info[key] == info[key]
    assert results[-1].info["feasible"] is False


def test_batch_rejects_a_bad_set_before_simulating_any():
    actions = _actions()
    actions[1] = actions[1].copy()
    actions[1][0] = 1.0
    with oripixel_gym.BatchEvaluator(workers=1, **SMALL) as batch:
        with pytest.raises(ValueError, match="h_amp"):
            batch.evaluate(actions)
        assert len(batch._free[0].settle_cache) == 0


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_make_vec_matches_single_env(mode):
    actions = _actions()[:2]
    envs = gym.make_vec("OriPixel-v0", num_envs=2, vectorization_mode=mode, **SMALL)
    try:
        obs, _ = envs.reset(seed=0)
        assert obs.shape == (2, 11)
        _, rewards, terminated, _, infos = envs.step(np.stack(actions))
    finally:
        envs.close()
    expected = [r for r, *_ in _sequential(actions)]
    np.testing.assert_array_equal(rewards, expected)
    assert terminated.all()
    np.testing.assert_array_equal(infos["v"], [i["v"] for *_, i in _sequential(actions)])


def test_default_control_rate_matches_updating_every_step():
    """Activation at 100 Hz against every physics step (2 kHz): the same trial within 2 %."""
    action = PUBLISHED_PARAMS["fast", "Y+"]
    results = {}
    for rate in (100.0, 2000.0):
        env = gym.make("OriPixel-v0", **{**SMALL, "duration": 1.5}, control_rate=rate)
        env.reset(seed=0)
        results[rate] = env.step(action)[4]
    assert results[100.0]["v"] > 0.005
    assert results[100.0]["v"] == pytest.approx(results[2000.0]["v"], rel=0.02)
    assert results[100.0]["max_z"] == pytest.approx(results[2000.0]["max_z"], rel=0.05, abs=2e-4)
