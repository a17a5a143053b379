"""The native vector env (N envs in this process, stepped on threads) is N single envs with the same
seeds, bit for bit: observations, rewards, episode ends and infos, through autoresets; it behaves
as Gymnasium's SyncVectorEnv in every autoreset mode; and its SB3 adapter is SB3's DummyVecEnv, on
which PPO trains."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym import PUBLISHED_PARAMS
from oripixel_gym.envs.vector import NativeVectorEnv

GOAL = dict(**SMALL_SURFACE, physics="fast", decision_period=0.1, max_time=0.4, settle=0.2, start_noise=0.005)
TRIAL = dict(**SMALL_SURFACE, physics="fast", duration=0.2, settle=0.2, task="y-", start_noise=0.01,
             normalize_actions=True)


def assert_same(a, b, path="value"):
    """Equal in structure and bit for bit."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and sorted(a) == sorted(b), path
        for key in a:
            assert_same(a[key], b[key], f"{path}[{key!r}]")
    elif isinstance(a, (list, tuple)):
        assert type(a) is type(b) and len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{path}[{i}]")
    elif isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray) and a.dtype == b.dtype, path
        if a.dtype == object:
            assert_same(list(a), list(b), path)
        else:
            np.testing.assert_array_equal(a, b, err_msg=path)
    elif isinstance(a, float) and np.isnan(a):
        assert isinstance(b, float) and np.isnan(b), path
    else:
        assert a == b and type(a) is type(b), path


def actions_for(space, n_calls, num_envs, seed=0):
    rng = np.random.default_rng(seed)
    return [rng.uniform(-1.0, 1.0, (num_envs, *space.shape)).astype(space.dtype) for _ in range(n_calls)]


def run_vector(venv, actions, seed):
    out = [venv.reset(seed=seed)]
    out += [venv.step(a) for a in actions]
    venv.close()
    return out


@pytest.mark.parametrize("env_id, kwargs, n_calls", [("OriPixelGoal-v0", GOAL, 10), ("OriPixel-v0", TRIAL, 3)])
def test_make_vec_is_n_single_envs_with_the_same_seeds(env_id, kwargs, n_calls):
    venv = gym.make_vec(env_id, num_envs=2, vectorization_mode="vector_entry_point", **kwargs)
    assert isinstance(venv, NativeVectorEnv) and venv.env_threads.threads == 2
    assert venv.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP
    actions = actions_for(venv.single_action_space, n_calls, 2)
    vector = run_vector(venv, actions, seed=7)
    ended = 0
    for i in range(2):
        env = gym.make(env_id, **kwargs)
        obs, _ = env.reset(seed=7 + i)
        np.testing.assert_array_equal(vector[0][0][i], obs)
        for call, a in enumerate(actions, start=1):
            obs, reward, terminated, truncated, info = env.step(a[i])
            v_obs, v_reward, v_terminated, v_truncated, v_info = vector[call]
            assert (v_reward[i], v_terminated[i], v_truncated[i]) == (reward, terminated, truncated)
            if terminated or truncated:  # SAME_STEP: the last observation and info, then the reset's
                ended += 1
                assert v_info["_final_obs"][i] and v_info["_final_info"][i]
                np.testing.assert_array_equal(v_info["final_obs"][i], obs)
                assert v_info["final_info"]["_reward_terms"][i]
                for term, value in info["reward_terms"].items():
                    assert v_info["final_info"]["reward_terms"][term][i] == value
                obs, _ = env.reset()
            np.testing.assert_array_equal(v_obs[i], obs)
    assert ended >= 2, "no autoreset was exercised"


@pytest.mark.parametrize("mode", [AutoresetMode.SAME_STEP, AutoresetMode.NEXT_STEP])
def test_every_output_is_sync_vector_envs(mode):
    """Observations, rewards, ends and the whole batched info dict: those of SyncVectorEnv."""
    fns = [lambda: gym.make("OriPixelGoal-v0", **GOAL)] * 3
    actions = actions_for(gym.make("OriPixelGoal-v0", **GOAL).action_space, 9, 3, seed=1)
    native = run_vector(NativeVectorEnv(fns, threads=2, autoreset_mode=mode), actions, seed=3)
    sync = run_vector(SyncVectorEnv(fns, autoreset_mode=mode), actions, seed=3)
    assert_same(native, sync)
    if mode == AutoresetMode.NEXT_STEP:  # a call after an episode ended is its reset: reward 0
        ended = np.flatnonzero(native[4][2] | native[4][3])
        assert ended.size and (native[5][1][ended] == 0.0).all()


def test_disabled_autoreset_and_reset_mask():
    venv = NativeVectorEnv([lambda: gym.make("OriPixel-v0", **TRIAL)] * 2, autoreset_mode="Disabled")
    venv.reset(seed=0)
    actions = actions_for(venv.single_action_space, 2, 2)
    _, _, terminated, _, _ = venv.step(actions[0])
    assert terminated.all()
    with pytest.raises(RuntimeError, match="reset it"):
        venv.step(actions[1])
    _, info = venv.reset(options={"reset_mask": np.array([True, False])})
    assert info["_start_xy"].tolist() == [True, False]
    with pytest.raises(RuntimeError, match="env 1"):
        venv.step(actions[1])
    venv.close()


def test_threads_argument():
    with pytest.raises(ValueError, match="threads must be >= 1"):
        gym.make_vec("OriPixel-v0", num_envs=2, threads=0, **TRIAL)
    venv = gym.make_vec("OriPixel-v0", num_envs=3, threads=1, **TRIAL)
    assert venv.env_threads.threads == 1
    venv.reset(seed=0)
    _, _, terminated, _, info = venv.step(np.zeros((3, 8), np.float32))
    assert terminated.all() and info["_final_info"].all()
    venv.close()


# --- the SB3 adapter (oripixel-train --vec native) -------------------------------------------------------
sb3 = pytest.importorskip("stable_baselines3")


def hybrid_fns(n):
    from baselines.learning.hybrid import make_hybrid_env
    return [lambda: make_hybrid_env(GOAL, {})] * n


def test_sb3_adapter_is_dummy_vec_env():
    from stable_baselines3.common.vec_env import DummyVecEnv

    from baselines.learning.vec_env import NativeVecEnv
    runs = []
    for cls in (NativeVecEnv, DummyVecEnv):
        venv = cls(hybrid_fns(2))
        venv.seed(5)
        out = [venv.reset(), [dict(i) for i in venv.reset_infos]]
        for a in actions_for(venv.action_space, 8, 2, seed=2):
            out.append(venv.step(a))
            out.append([dict(i) for i in venv.reset_infos])
        venv.close()
        runs.append(out)
    assert_same(runs[0], runs[1])
    assert any(step[2].any() for step in runs[0][2::2]), "no episode ended"


def test_ppo_trains_on_the_native_vec_env():
    from stable_baselines3 import PPO

    from baselines.learning.vec_env import NativeVecEnv
    venv = NativeVecEnv(hybrid_fns(2))
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=8, n_epochs=1, seed=0, device="cpu")
    model.learn(total_timesteps=16)
    assert model.num_timesteps == 16
    venv.close()


def test_published_set_through_the_vector_env():
    """OriPixel-v0 in physical units: every call runs N trials of the same set, rewards of single envs."""
    kwargs = {**TRIAL, "normalize_actions": False, "start_noise": 0.0}
    venv = gym.make_vec("OriPixel-v0", num_envs=2, **kwargs)
    venv.reset(seed=0)
    _, reward, *_ = venv.step(np.tile(PUBLISHED_PARAMS["fast", "Y+"], (2, 1)))
    env = gym.make("OriPixel-v0", **kwargs)
    env.reset(seed=0)
    assert reward.tolist() == [env.step(PUBLISHED_PARAMS["fast", "Y+"])[1]] * 2
    venv.close()
