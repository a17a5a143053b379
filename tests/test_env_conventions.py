"""OriPixel-v0 for learning agents: Gymnasium / SB3 conventions (one test per point of the issue)."""

import copy
import json
import math
import pickle
import warnings

import gymnasium as gym
import mujoco
import mujoco.viewer
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym
from oripixel_gym import PUBLISHED_PARAMS, BoxObject, CylinderObject
from oripixel_gym.core.cpg import parameter_bounds
from oripixel_gym.core.env_api import to_normalized
from oripixel_gym.sim import render as rendering

SMALL = dict(**SMALL_SURFACE, duration=0.2, settle=0.3, physics="fast")
Y_SET = PUBLISHED_PARAMS["fast", "Y+"]  # drives world -Y in our model: task y-


def no_warnings(fn):
    """Run ``fn`` and return the warnings it raised (as strings)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fn()
    return [f"{w.category.__name__}: {w.message}" for w in caught]


def test_rescale_action_end_to_end_accepts_the_bounds_and_refuses_real_excess():
    env = gym.wrappers.RescaleAction(gym.make("OriPixel-v0", task="y-", **SMALL), -1.0, 1.0)
    env.reset(seed=0)
    for corner in (-1.0, 1.0):  # the affine map lands a few ulps outside Table I at both ends
        action = np.full(8, corner)
        action[5] = 0.0  # sigma mid-interval (both ends of [0, pi] are legal too)
        _, reward, terminated, _, info = env.step(action)
        assert terminated and np.isfinite(reward)
        low, high = parameter_bounds(+1)
        assert np.all(info["params"] >= low) and np.all(info["params"] <= high)
        env.reset()
    env.unwrapped.reset(seed=0)
    too_far = parameter_bounds(+1)[1].copy()
    too_far[0] *= 1.01  # a real out-of-range value still raises
    with pytest.raises(ValueError, match=r"parameter h_amp = 0.0404 m is outside its valid range"):
        env.unwrapped.step(too_far)


def test_normalized_actions_map_onto_table_1_and_share_one_space_across_tasks():
    spaces_ = {}
    for task in ("x+", "y+", "y-", "cw"):
        env = gym.make("OriPixel-v0", task=task, normalize_actions=True, **SMALL).unwrapped
        spaces_[task] = env.action_space
        low, high = env.settings.action_bounds
        np.testing.assert_allclose(env.physical_action(-np.ones(8, np.float32)), low)
        np.testing.assert_allclose(env.physical_action(np.ones(8, np.float32)), high)
        assert (low[5], high[5]) == ((math.pi, 2 * math.pi) if task == "y+" else (0.0, math.pi))
    assert all(s == gym.spaces.Box(-1.0, 1.0, (8,), np.float32) for s in spaces_.values())
    # a normalised step is the physical step of the mapped parameters, bit for bit
    physical = gym.make("OriPixel-v0", task="y-", **SMALL)
    normal = gym.make("OriPixel-v0", task="y-", normalize_actions=True, **SMALL)
    low, high = physical.unwrapped.settings.action_bounds
    a = to_normalized(Y_SET, low, high)
    mapped = normal.unwrapped.physical_action(a)
    physical.reset(seed=0)
    normal.reset(seed=0)
    assert physical.step(mapped)[1] == normal.step(a)[1]
    np.testing.assert_allclose(mapped, Y_SET, rtol=1e-6)
    for bad, match in ((np.full(8, 1.5), r"normalised action h_amp = 1.5 is outside its valid range \[-1, 1\]"),
                       (np.array([0, 0, np.nan, 0, 0, 0, 0, 0]), "normalised action f = nan")):
        with pytest.raises(ValueError, match=match):
            normal.unwrapped.step(bad)


def test_gymnasium_and_sb3_check_env_pass_without_warnings_with_normalized_actions():
    from gymnasium.utils.env_checker import check_env
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    env = gym.make("OriPixel-v0", task="y-", normalize_actions=True, **SMALL).unwrapped
    assert no_warnings(lambda: check_env(env, skip_render_check=True)) == []
    assert no_warnings(lambda: sb3_check_env(env, warn=True)) == []
    physical = gym.make("OriPixel-v0", task="y-", **SMALL).unwrapped  # what the issue saw: warnings
    assert any("normalized" in w for w in no_warnings(lambda: sb3_check_env(physical, warn=True)))


def test_whole_env_pickles_and_deepcopies_and_the_copy_continues_identically():
    env = gym.make("OriPixel-v0", task="y-", start_noise=0.005, **SMALL)
    env.reset(seed=3)
    env.step(Y_SET)
    env.reset(seed=4)
    for clone in (pickle.loads(pickle.dumps(env)), copy.deepcopy(env)):
        assert isinstance(clone.unwrapped.model, mujoco.MjModel) and isinstance(clone.unwrapped.data, mujoco.MjData)
        assert clone.unwrapped.data.time == env.unwrapped.data.time
        assert len(clone.unwrapped.simulator.settle_cache) == len(env.unwrapped.simulator.settle_cache)
        r_clone, r_env = clone.step(Y_SET)[1], copy.deepcopy(env).step(Y_SET)[1]
        assert r_clone == r_env
        obs_clone, _ = clone.reset(seed=9)
        obs_env, _ = copy.deepcopy(env).reset(seed=9)
        np.testing.assert_array_equal(obs_clone, obs_env)


def test_model_and_data_are_attributes_of_the_unwrapped_env():
    env = gym.make("OriPixel-v0", task="y-", **SMALL)
    base = env.unwrapped
    assert base.model is base.simulator.model and base.data is base.simulator.data
    env.reset(seed=0)
    assert base.data.time > 0.0  # the settled state is in this MjData


def test_human_render_mode_is_mujocos_viewer_and_fails_clearly_without_a_display(monkeypatch):
    env = gym.make("OriPixel-v0", task="y-", render_mode="human", **SMALL)
    assert "human" in env.metadata["render_modes"]
    assert not isinstance(env.env, gym.wrappers.HumanRendering) and "HumanRendering" not in str(env)
    # no display here: a clear warning, nothing shown, nothing hangs and GLFW is never called
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    launched = []
    monkeypatch.setattr(mujoco.viewer, "launch_passive", lambda *a, **k: launched.append(a), raising=False)
    env.reset(seed=0)
    with pytest.warns(RuntimeWarning, match="needs a display for MuJoCo's viewer"):
        env.step(Y_SET)
    assert env.render() is None and launched == []

    class FakeViewer:
        def __init__(self):
            self.syncs, self.closed = 0, False

        def is_running(self):
            return not self.closed

        def sync(self):
            self.syncs += 1

        def close(self):
            self.closed = True

    fake = FakeViewer()
    monkeypatch.setattr(rendering, "display_available", lambda: True)
    monkeypatch.setattr(mujoco.viewer, "launch_passive", lambda model, data, **kw: fake)
    env = gym.make("OriPixel-v0", task="y-", render_mode="human", **SMALL)
    env.reset(seed=0)
    env.step(Y_SET)  # 0.2 s at 30 fps: about 6 frames, paced in real time
    assert fake.syncs >= 5
    env.close()
    assert fake.closed


@pytest.mark.parametrize("obj", [BoxObject((0.15, 0.12, 0.01), 0.1, "box 150x120"),
                                 CylinderObject(0.02, 0.15, 0.01, upright=False)])
def test_spec_json_round_trip_with_a_custom_object(obj):
    env = gym.make("OriPixel-v0", task="y-", friction_range=(0.4, 0.6), **{**SMALL, "obj": obj})
    spec = gym.envs.registration.EnvSpec.from_json(env.spec.to_json())
    again = gym.make(spec)
    assert again.unwrapped.obj == obj and again.unwrapped.env_config == env.unwrapped.env_config


def test_settle_cache_stays_bounded_with_start_noise():
    env = gym.make("OriPixel-v0", task="y-", start_noise=0.02, **{**SMALL, "settle": 0.01}).unwrapped
    cache = env.simulator.settle_cache
    for seed in range(cache.capacity + 6):
        env.reset(seed=seed)
    assert len(cache) == cache.capacity == 64


def test_make_vec_runs_a_trial_in_every_call():
    env = gym.make_vec("OriPixel-v0", num_envs=2, task="y-", **SMALL)
    assert env.metadata["autoreset_mode"] == gym.vector.AutoresetMode.SAME_STEP
    env.reset(seed=0)
    actions = np.tile(Y_SET, (2, 1))
    for _ in range(3):
        obs, reward, terminated, truncated, info = env.step(actions)
        assert terminated.all() and (reward > 0.005).all()  # every call is a trial, none a bare reset
        assert "final_info" in info and info["final_info"]["feasible"].all()
    env.close()
    explicit = gym.make_vec("OriPixel-v0", num_envs=2, vectorization_mode="sync", task="y-", **SMALL,
                            vector_kwargs={"autoreset_mode": gym.vector.AutoresetMode.SAME_STEP})
    explicit.reset(seed=0)
    assert (explicit.step(actions)[1] > 0.005).all() and (explicit.step(actions)[1] > 0.005).all()
    explicit.close()


def test_make_vec_asynchronous_runs_subprocesses():
    env = gym.make_vec("OriPixel-v0", num_envs=2, asynchronous=True, task="y-", normalize_actions=True, **SMALL)
    assert isinstance(env, gym.vector.AsyncVectorEnv)
    env.reset(seed=0)
    low, high = parameter_bounds(+1)
    _, reward, terminated, _, _ = env.step(np.tile(to_normalized(Y_SET, low, high), (2, 1)))
    assert terminated.all() and (reward > 0.005).all()
    env.close()


def test_reset_options_task_start_and_unknown():
    env = gym.make("OriPixel-v0", task="y-", normalize_actions=True, **SMALL)
    obs, info = env.reset(seed=0, options={"task": "x+"})
    assert info["task"] == "x+" and obs[8:].tolist() == [1.0, 0.0, 0.0]
    obs, info = env.reset(seed=0, options={"start_xy": (0.1, 0.12), "start_yaw": 0.1})
    assert info["start_xy"] == (0.1, 0.12) and obs[6] == 0.1 and info["task"] == "x+"
    json.dumps(info)
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"goal": 1})
    with pytest.raises(ValueError, match="needs normalize_actions=True"):
        gym.make("OriPixel-v0", task="y-", **SMALL).reset(options={"task": "x+"})


def test_info_is_made_json_friendly_by_the_helper():
    env = gym.make("OriPixel-v0", task="y-", record_trajectory=True, **SMALL)
    env.reset(seed=0)
    info = env.step(Y_SET)[4]
    text = json.dumps(oripixel_gym.jsonable(info))
    back = json.loads(text)
    assert back["params"] == pytest.approx(Y_SET.tolist()) and len(back["trajectory"]["pos"]) == 40
    assert oripixel_gym.jsonable({"x": np.float32(np.nan), "b": np.bool_(True), "t": (1, 2)}) == {
        "x": None, "b": True, "t": [1, 2]}
