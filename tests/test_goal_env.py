"""OriPixelGoal-v0: the closed-loop env (one decision per CPG period towards a goal pose)."""

import copy
import json
import math
import os
import pickle
import subprocess
import sys
import textwrap
import warnings

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym import PUBLISHED_PARAMS
from oripixel_gym.core.constants import RETRACTED_LEG_ANGLE
from oripixel_gym.envs.oripixel_goal_v0 import ACTION_NAMES
from oripixel_gym.sim.health import TrialHealth

SMALL = dict(**SMALL_SURFACE, settle=0.3, physics="fast")
FAST = dict(SMALL, decision_period=0.25)
ZERO = np.zeros(len(ACTION_NAMES), np.float32)


def along(direction_deg: float) -> np.ndarray:
    action = ZERO.copy()
    action[8] = math.remainder(math.radians(direction_deg), 2 * math.pi) / math.pi
    return action


@pytest.mark.parametrize("mode", [dict(fixed_task="y-"), dict(direction=-90.0)])
def test_zero_residual_reproduces_oripixel_v0_step_for_step(mode):
    """Base set fast Y+ (drives -Y), 1 s: the closed loop (4 periods of 0.25 s) gives OriPixel-v0's
    trajectory bit for bit, with the task's plan or the any-direction plan at -90 deg."""
    v0 = gym.make("OriPixel-v0", task="y-", duration=1.0, record_trajectory=True, **SMALL)
    v0.reset(seed=0)
    reference = v0.step(PUBLISHED_PARAMS["fast", "Y+"])[4]["trajectory"]["pos"]
    kwargs = dict(fixed_task="y-") if "fixed_task" in mode else dict(start_xy=v0.unwrapped.settings.start_xy)
    env = gym.make("OriPixelGoal-v0", base_params="fast/Y+", record_trajectory=True, **FAST, **kwargs)
    env.reset(seed=0)
    action = ZERO if "fixed_task" in mode else along(mode["direction"])
    pos = np.concatenate([env.step(action)[4]["trajectory"]["pos"] for _ in range(4)])
    np.testing.assert_array_equal(pos, reference)


def test_gymnasium_and_sb3_check_env_pass_without_warnings():
    from gymnasium.utils.env_checker import check_env
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    env = gym.make("OriPixelGoal-v0", **FAST).unwrapped
    for check in (lambda: check_env(env, skip_render_check=True), lambda: sb3_check_env(env, warn=True)):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            check()
        assert [str(w.message) for w in caught] == []


def boundary_jumps(transition: float) -> tuple[np.ndarray, float]:
    """Largest servo-target change [rad] across each period boundary and within periods, per physics
    step, over servos driven by the CPG on both sides (activation switches jump by design)."""
    env = gym.make("OriPixelGoal-v0", record_trajectory=True, transition=transition, **FAST)
    env.reset(seed=0)
    rng = np.random.default_rng(1)
    controls, boundaries = [], []
    for k in range(6):  # a new residual every period (frequency, amplitudes, phase lag) and a new direction
        action = np.concatenate([rng.uniform(-1, 1, 8), [k / 6.0, 0.0]]).astype(np.float32)
        info = env.step(action)[4]
        boundaries.append(sum(len(c) for c in controls))
        controls.append(info["trajectory"]["controls"])
    ctrl = np.concatenate(controls)
    assert np.isfinite(ctrl).all()
    driven = (ctrl[1:] != RETRACTED_LEG_ANGLE) & (ctrl[:-1] != RETRACTED_LEG_ANGLE)
    jumps = np.where(driven, np.abs(np.diff(ctrl, axis=0)), 0.0).max(axis=1)
    at = np.array(boundaries[1:]) - 1
    return jumps[at], float(np.delete(jumps, at).max())


def test_parameter_changes_never_jump_the_servos():
    unblended, cpg_rate = boundary_jumps(transition=0.0)  # what the blend prevents (measured: 0.41 vs 0.019 rad)
    assert unblended.max() > 10 * cpg_rate
    at_boundaries, within = boundary_jumps(transition=0.1)  # measured: 0.018 rad; the blend itself 0.087 rad
    assert at_boundaries.max() <= 1.5 * cpg_rate and within < 0.1, (at_boundaries, within, cpg_rate)


def test_phase_is_integrated_across_a_frequency_change():
    env = gym.make("OriPixelGoal-v0", fixed_task="y-", transition=0.0, **FAST).unwrapped
    env.reset(seed=0)
    env.step(ZERO)
    schedule = env.loop.schedule
    old = schedule.segment
    faster = ZERO.copy()
    faster[2] = 0.5  # f + 0.5 * 0.1 * 0.7 Hz
    env.step(faster)
    new = schedule.segment
    assert new is not old and new.f > old.f
    assert new.anchor_step == old.anchor_step + 50 and math.isclose(new.anchor_phase, old.phase(50) % (2 * math.pi))


def test_residual_outside_the_workspace_is_fitted_and_reported():
    env = gym.make("OriPixelGoal-v0", record_trajectory=True, residual_scale=1.0, **FAST)
    env.reset(seed=0)
    _, reward, terminated, _, info = env.step(np.ones(len(ACTION_NAMES), np.float32))  # Table I's upper corner
    assert info["clipped"] and 0.0 <= info["residual_fraction"] < 1.0 and info["healthy"]
    assert np.isfinite(info["trajectory"]["controls"]).all() and np.isfinite(reward)
    # a base set that leaves the workspace under this plan: its inclination is scaled down
    env = gym.make("OriPixelGoal-v0", base_params="fast/X+", **FAST)
    env.reset(seed=0)
    info = env.step(along(45.0))[4]  # fast X+ is feasible at 6 of 72 tilt azimuths only
    assert info["fallback"] == "inclination" and 0.0 < info["inclination_scale"] < 1.0 and info["healthy"]


def test_success_is_held_for_a_period():
    env = gym.make("OriPixelGoal-v0", decision_period=0.05, **SMALL)
    obs, info = env.reset(seed=0, options={"goal_xy": (0.12, 0.12), "goal_yaw": 0.0})
    assert info["distance"] < 1e-3
    _, reward, terminated, truncated, info = env.step(ZERO)
    assert terminated and not truncated and info["is_success"]
    assert info["reward_terms"]["success"] == 10.0 and reward == pytest.approx(sum(info["reward_terms"].values()))


def test_object_leaving_the_surface_ends_the_episode_with_the_penalty():
    env = gym.make("OriPixelGoal-v0", start_xy=(0.0, 0.12), decision_period=1.0, **SMALL)
    env.reset(seed=0)
    for _ in range(15):  # at the edge, driving -X: it drops off after about 10 s
        _, reward, terminated, truncated, info = env.step(along(180.0))
        if terminated:
            break
    assert terminated and info["object_left_surface"] and not info["is_success"]
    assert info["reward_terms"]["failure"] == -10.0


def test_unhealthy_physics_ends_the_episode_with_the_penalty_and_the_reason(monkeypatch):
    env = gym.make("OriPixelGoal-v0", **{**FAST, "settle": 0.0})  # no settle: the object is still in the air
    env.reset(seed=0)
    _, reward, terminated, _, info = env.step(ZERO)
    assert terminated and not info["healthy"] and reward == -10.0
    assert info["unhealthy_reason"].startswith("settle: the settled object is +") and "mm from resting" in info["unhealthy_reason"]
    monkeypatch.setattr(TrialHealth, "problem", lambda self, limits=None: "object moved at 3 m/s (limit 1 m/s)")
    env = gym.make("OriPixelGoal-v0", **FAST)
    env.reset(seed=0)
    _, reward, terminated, _, info = env.step(ZERO)
    assert terminated and info["unhealthy_reason"] == "object moved at 3 m/s (limit 1 m/s)" and reward == -10.0
    assert info["reward_terms"]["position_progress"] == 0.0


def test_time_limit_truncates():
    env = gym.make("OriPixelGoal-v0", max_time=0.5, **FAST)
    env.reset(seed=0, options={"goal_xy": (0.2, 0.2)})
    flags = [env.step(ZERO)[2:4] for _ in range(2)]
    assert flags == [(False, False), (False, True)]


def test_goal_draws_observation_and_info():
    env = gym.make("OriPixelGoal-v0", **FAST, friction_range=(0.3, 0.7))
    obs, info = env.reset(seed=4)
    again, info_again = env.reset(seed=4)
    np.testing.assert_array_equal(obs, again)
    assert env.observation_space.contains(obs) and obs.dtype == np.float32
    assert 0.03 - 1e-9 <= info["distance"] <= 0.10 + 1e-9 and abs(info["yaw_error"]) <= 0.2 + 1e-9
    np.testing.assert_allclose(obs[:2], np.subtract(info["goal_xy"], info["object_xy"]), rtol=1e-6)
    assert obs[15] == np.float32(info["context"]["friction"]) and obs[14] == np.float32(0.172)
    obs, reward, _, _, info = env.step(along(45.0))
    json.dumps(info)  # JSON as it is
    assert info["direction"] == pytest.approx(math.pi / 4) and np.isfinite(reward)
    assert np.hypot(*obs[4:6]) > 0.0 and info["period"] == 0.25
    fixed = gym.make("OriPixelGoal-v0", fixed_task="x+", base_params="fast/X+", **FAST)
    _, info = fixed.reset(seed=0)
    goal = np.subtract(info["goal_xy"], info["context"]["start_xy"])
    assert goal[0] > 0.02 and abs(goal[1]) < 1e-12  # along the task's direction


def test_default_period_is_one_cpg_cycle_and_best_json_base(tmp_path):
    params = PUBLISHED_PARAMS["fast", "Y+"]
    path = tmp_path / "best.json"
    path.write_text(json.dumps({"params": dict(zip(oripixel_gym.PARAM_NAMES, params.tolist())), "reward": 0.02}))
    env = gym.make("OriPixelGoal-v0", base_params=str(path), **SMALL)
    env.reset(seed=0)
    info = env.step(ZERO)[4]
    assert info["period"] == pytest.approx(round(100 / params[2]) / 100)  # 1 / 0.7008 Hz in 10 ms ticks
    assert info["params"] == pytest.approx(params.tolist())


def test_pickle_mid_episode_continues_identically():
    env = gym.make("OriPixelGoal-v0", **FAST)
    env.reset(seed=0)
    env.step(along(30.0))
    for clone in (pickle.loads(pickle.dumps(env)), copy.deepcopy(env)):
        a = np.concatenate([np.full(8, 0.3), [0.1, 0.2]]).astype(np.float32)
        obs, *rest = clone.step(a)
        obs_ref, *rest_ref = copy.deepcopy(env).step(a)
        np.testing.assert_array_equal(obs, obs_ref)
        assert rest[:3] == rest_ref[:3] and rest[3]["object_xy"] == rest_ref[3]["object_xy"]


def test_bad_arguments_and_actions():
    with pytest.raises(TypeError, match=r"unknown argument\(s\) \['duration', 'task'\] for OriPixelGoal-v0"):
        gym.make("OriPixelGoal-v0", task="y+", duration=5.0)
    with pytest.raises(ValueError, match="sigma = 1.65.* rad, outside the interval task y\\+"):
        gym.make("OriPixelGoal-v0", fixed_task="y+", **SMALL)
    with pytest.raises(ValueError, match="base_params must be one of"):
        gym.make("OriPixelGoal-v0", base_params="nowhere.json", **SMALL)
    env = gym.make("OriPixelGoal-v0", **FAST)
    env.reset(seed=0)
    bad = ZERO.copy()
    bad[8] = 1.5
    with pytest.raises(ValueError, match=r"normalised action direction = 1.5 is outside its valid range \[-1, 1\]"):
        env.step(bad)
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"task": "x+"})


def test_rgb_rendering_headless_and_pickling_after_a_frame():
    code = textwrap.dedent("""
        import pickle, gymnasium as gym, numpy as np, oripixel_gym
        from gymnasium.utils.env_checker import check_env
        env = gym.make("OriPixelGoal-v0", rows=3, cols=3, obj="ii", settle=0.3, physics="fast", decision_period=0.1,
                       render_mode="rgb_array", width=96, height=64)
        check_env(env.unwrapped, skip_render_check=False)
        env.reset(seed=0)
        env.step(np.zeros(10, np.float32))
        frame = env.render()
        assert frame.shape == (64, 96, 3) and frame.std() > 5
        clone = pickle.loads(pickle.dumps(env))
        assert clone.render().shape == (64, 96, 3)
        print("ok")
    """)
    out = subprocess.run([sys.executable, "-c", code], env={**os.environ, "MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl"},
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0 and out.stdout.strip().endswith("ok"), out.stderr[-3000:]


def test_sb3_ppo_and_sac_run_through_subproc_vec_env():
    """A few dozen closed-loop steps each (``python -m oripixel_gym.experiments.sb3_smoke`` runs hundreds on 5 x 5)."""
    from oripixel_gym.experiments.sb3_smoke import run

    for algo in ("ppo", "sac"):
        result = run(algo, 32, 2, dict(FAST, max_time=1.0))
        assert result["timesteps"] >= 32 and result["eval_steps"] >= 1 and np.isfinite(result["eval_return"])


def test_spec_json_round_trip():
    from oripixel_gym import BoxObject

    env = gym.make("OriPixelGoal-v0", **{**FAST, "obj": BoxObject((0.18, 0.15, 0.01), 0.2)}, goal_yaw_range=(-0.1, 0.1),
                   object_mass_range=(0.1, 0.3))
    again = gym.make(gym.envs.registration.EnvSpec.from_json(env.spec.to_json()))
    assert again.unwrapped.goal_config == env.unwrapped.goal_config
    assert again.unwrapped.env_config == env.unwrapped.env_config
