"""OriPixel-v0: API, inputs, determinism and the published parameter sets."""

import math
import os
import subprocess
import sys
import textwrap
from concurrent.futures import ThreadPoolExecutor

import gymnasium as gym
import numpy as np
import pytest
from scipy.spatial.transform import Rotation
from small_envs import SMALL_SURFACE

import oripixel_gym
from oripixel_gym import PUBLISHED_PARAMS, PUBLISHED_TASK
from oripixel_gym.core.metrics import METRIC_NAMES

SMALL = dict(**SMALL_SURFACE, duration=0.3, settle=0.2)  # a 200 mm plate on 3 x 3 modules
Y_SET = PUBLISHED_PARAMS["fast", "Y+"]  # drives world -Y in our model


def run_with_egl(code: str, timeout: float = 300) -> str:
    """Run ``code`` in a fresh interpreter with MuJoCo's headless EGL backend."""
    env = {**os.environ, "MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl"}
    out = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=env, capture_output=True, text=True,
                         timeout=timeout)
    assert out.returncode == 0, out.stderr[-3000:]
    return out.stdout


def test_check_env_and_headless_rendering(tmp_path):
    out = run_with_egl(f"""
        import gymnasium as gym, numpy as np, oripixel_gym
        from gymnasium.utils.env_checker import check_env
        from oripixel_gym.sim.render import record_episode_video
        env = gym.make("OriPixel-v0", task="y-", **{SMALL_SURFACE!r}, duration=0.05, settle=0.05, render_mode="rgb_array",
                       width=160, height=120)
        check_env(env.unwrapped, skip_render_check=False)
        env.reset(seed=0)
        frame = env.render()
        assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8 and frame.std() > 5
        path = record_episode_video(env, oripixel_gym.PUBLISHED_PARAMS["fast", "Y+"], r"{tmp_path / 'ep.mp4'}", fps=20)
        print("ok", path.stat().st_size)
    """)
    assert out.startswith("ok") and int(out.split()[1]) > 1000


def test_step_is_one_terminated_trial_with_every_info_term():
    env = gym.make("OriPixel-v0", task="y-", **SMALL)
    obs, info = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    obs, reward, terminated, truncated, info = env.step(Y_SET)
    assert terminated and not truncated
    for key in (*METRIC_NAMES, "J", "weights", "feasible", "reward_terms", "object_left_surface"):
        assert key in info
    assert info["feasible"] and reward == -info["J"]
    assert info["weights"] == (-1.0, 0.0, 0.0, 0.0)
    assert info["J"] == -info["v"]  # fast mode: J = -v


def test_reward_is_eq_4_recomputed_from_the_trajectory():
    """Every metric from the recorded poses (scipy's Euler angles, own unwrapping), then J with all
    four weights non-zero: an independent recomputation, not a sum of the env's own terms. The start
    is turned 0.1 rad so that the object turns and tilts both ways."""
    weights = (-0.7, 0.4, 0.3, 2.0)
    env = gym.make("OriPixel-v0", task="y-", weights=weights, start_yaw=0.1, record_trajectory=True, **SMALL)
    env.reset(seed=0)
    _, reward, *_, info = env.step(Y_SET)
    traj = info["trajectory"]
    quat = np.vstack([traj["start_quat"], traj["quat"]])  # (w, x, y, z), the start pose first
    yaw, pitch, roll = Rotation.from_quat(quat[:, [1, 2, 3, 0]]).as_euler("ZYX").T
    moved = traj["pos"][-1] - traj["start_pos"]
    v = -moved[1] / SMALL["duration"]  # task y-: along world -Y
    omega = abs(np.unwrap(yaw)[-1] - yaw[0]) / SMALL["duration"]
    max_roll, max_pitch = np.abs(roll).max(), np.abs(pitch).max()
    max_z = np.abs(traj["pos"][:, 2] - traj["start_pos"][2]).max()
    for name, value in (("v", v), ("omega", omega), ("max_roll", max_roll), ("max_pitch", max_pitch),
                        ("max_z", max_z)):
        assert info[name] == pytest.approx(value, rel=1e-9, abs=1e-15), name
        assert abs(value) > 1e-6, f"{name} is too small to test its weight"
    terms = {"alpha_v": -0.7 * v, "beta_omega": 0.4 * omega, "gamma_tilt": 0.3 * (max_roll + max_pitch),
             "varsigma_z": 2.0 * max_z}
    assert info["J"] == pytest.approx(sum(terms.values()), rel=1e-9)
    assert reward == pytest.approx(-sum(terms.values()), rel=1e-9)
    assert info["reward_terms"] == pytest.approx({k: -t for k, t in terms.items()}, rel=1e-9)


def test_spaces_follow_table_1_and_the_task_direction():
    for task, sigma in (("x+", (0, math.pi)), ("y+", (math.pi, 2 * math.pi)), ("cw", (0, math.pi))):
        space = gym.make("OriPixel-v0", task=task, **SMALL).action_space
        assert space.shape == (8,)
        assert (space.low[5], space.high[5]) == pytest.approx(sigma)
        assert (space.low[0], space.high[0]) == (0.005, 0.04) and (space.low[7], space.high[7]) == (0.1, 0.5)


def test_bad_inputs_raise_clear_errors():
    env = gym.make("OriPixel-v0", task="y-", **SMALL)
    env.reset(seed=0)
    bad = Y_SET.copy()
    bad[2] = np.nan
    with pytest.raises(ValueError, match=r"parameter f = nan Hz is outside its valid range \[0.1, 0.8\]"):
        env.step(bad)
    with pytest.raises(ValueError, match="sigma"):
        gym.make("OriPixel-v0", task="y+", **SMALL).unwrapped.step(Y_SET)  # sigma in [0, pi] is not y+
    for kwargs, match in ((dict(task="z+"), "task must be one of"), (dict(mode="slow"), "mode must be one of"),
                          (dict(friction=-0.1), "friction"), (dict(duration=0.0), "duration"),
                          (dict(start_xy=(2.0, 0.1)), "start_xy"), (dict(weights=(1, 2)), "weights"),
                          (dict(obj="vii"), "obj must be one of")):
        with pytest.raises(ValueError, match=match):
            gym.make("OriPixel-v0", **{**SMALL, **kwargs})
    with pytest.raises(TypeError, match="unknown argument"):
        gym.make("OriPixel-v0", **SMALL, gravity=1.0)


def test_infeasible_action_is_answered_without_simulating():
    env = gym.make("OriPixel-v0", task="x+", **SMALL)
    env.reset(seed=0)
    time_before = env.unwrapped.simulator.data.time
    action = np.array([0.04, 0.79, 0.5, 0.04, 0.26, 1.0, math.pi, 0.2])
    _, reward, terminated, _, info = env.step(action)
    assert reward == -1.0 and terminated and info["feasible"] is False
    assert env.unwrapped.simulator.data.time == time_before


def test_same_seed_and_action_give_identical_results():
    results = []
    for _ in range(2):
        env = gym.make("OriPixel-v0", task="y-", start_noise=0.01, record_trajectory=True, **SMALL)
        env.reset(seed=123)
        results.append(env.step(Y_SET))
    (_, r1, *_, i1), (_, r2, *_, i2) = results
    assert r1 == r2
    np.testing.assert_array_equal(i1["trajectory"]["pos"], i2["trajectory"]["pos"])


def test_start_noise_draws_the_start_from_the_reset_seed():
    """start_noise = 5 mm: each seed its own start near the nominal (0.12, 0.12) m, the object
    settled there; the same seed, the same start."""
    env = gym.make("OriPixel-v0", task="y-", start_noise=0.005, **SMALL).unwrapped
    starts = {}
    for seed in (1, 2, 3, 1):
        obs, info = env.reset(seed=seed)
        start = np.array(info["start_xy"])
        np.testing.assert_array_equal(obs[4:6], start)
        np.testing.assert_allclose(env.simulator.object_pose()[0][:2], start, atol=1e-3)  # settled there
        if seed in starts:
            np.testing.assert_array_equal(start, starts[seed])
        starts[seed] = start
    offsets = np.array([starts[seed] - (0.12, 0.12) for seed in (1, 2, 3)])
    assert (np.abs(offsets) < 0.025).all()  # within 5 standard deviations
    assert (np.linalg.norm(offsets, axis=1) > 1e-4).all()  # not the nominal
    for a, b in ((0, 1), (0, 2), (1, 2)):
        assert np.linalg.norm(offsets[a] - offsets[b]) > 1e-4, "two seeds drew the same start"
    quiet = gym.make("OriPixel-v0", task="y-", **SMALL).unwrapped  # start_noise 0: the nominal start
    assert quiet.reset(seed=1)[1]["start_xy"] == (0.12, 0.12)


def test_settled_state_is_reused_by_later_episodes():
    env = gym.make("OriPixel-v0", task="y-", **SMALL).unwrapped
    env.reset(seed=0)
    cache = env.simulator.settle_cache
    assert len(cache) == 1
    _, r1, *_ = env.step(Y_SET)
    env.reset(seed=1)
    _, r2, *_ = env.step(Y_SET)
    assert len(cache) == 1 and r1 == r2


# docs/reproduction.md#the-published-sets: mm/s, object i, 5 x 5, defaults, 5 s trials
PUBLISHED_SPEEDS = {0.5: {"X+": 24.35, "X-": 17.07, "Y+": 20.85, "Y-": 17.20},
                    0.4: {"X+": 24.3, "X-": 17.1, "Y+": 20.8, "Y-": 17.2}}


@pytest.mark.parametrize("friction", [0.5, 0.4])
def test_published_fast_sets_move_object_i_at_the_documented_speeds(friction):
    """Full 5 x 5 surface, object i, 5 s trials: the documented speed within 2 % along the set's world
    axis, little across it, progress in both halves of the trial. The four sets (four tasks, one
    evaluator each) run on two threads."""
    labels = tuple(PUBLISHED_SPEEDS[friction])
    batches = {label: oripixel_gym.BatchEvaluator(workers=1, task=PUBLISHED_TASK[label], mode="fast",
                                                  friction=friction, record_trajectory=True) for label in labels}
    try:
        with ThreadPoolExecutor(max_workers=2) as pool:
            infos = dict(zip(labels, pool.map(
                lambda label: batches[label].evaluate([PUBLISHED_PARAMS["fast", label]])[0].info, labels)))
    finally:
        for batch in batches.values():
            batch.close()
    speeds = {label: info["v"] * 1e3 for label, info in infos.items()}
    assert speeds == pytest.approx(PUBLISHED_SPEEDS[friction], rel=0.02), speeds
    for label, info in infos.items():
        task = PUBLISHED_TASK[label]
        axis, sign = "xy".index(task[0]), (1 if task[1] == "+" else -1)
        along = info[f"displacement_{'xy'[axis]}"] * sign
        across = info[f"displacement_{'xy'[1 - axis]}"]
        assert along == pytest.approx(info["v"] * 5.0, rel=1e-9)
        assert abs(across) < 0.1 * along, label
        pos = info["trajectory"]["pos"]
        half = len(pos) // 2  # steady: both halves of the trial make progress
        assert (pos[half, axis] - pos[0, axis]) * sign > 0.2 * along, label
        assert (pos[-1, axis] - pos[half, axis]) * sign > 0.2 * along, label
        assert not info["object_left_surface"], label


def test_smooth_y_set_shakes_less_than_fast_y_set():
    with oripixel_gym.BatchEvaluator(task="y-", mode="smooth") as batch:
        fast, smooth = batch.evaluate([PUBLISHED_PARAMS["fast", "Y+"], PUBLISHED_PARAMS["smooth", "Y+"]])
    assert smooth.info["z_std"] < fast.info["z_std"]
    assert smooth.info["v"] > 0.0


@pytest.mark.parametrize("task, sense", [("cw", -1), ("ccw", +1)])
def test_rotation_turns_object_i_in_the_commanded_sense(task, sense):
    env = gym.make("OriPixel-v0", task=task, duration=3.0)
    env.reset(seed=0)
    _, reward, *_, info = env.step(PUBLISHED_PARAMS["fast", "Y+"])  # a hand-picked set: sigma in [0, pi]
    assert sense * info["yaw_change"] > 0.15  # rad in 3 s
    displacement = math.hypot(info["displacement_x"], info["displacement_y"])
    assert displacement < 0.01
    assert reward == pytest.approx(info["omega"] - info["v"])
