"""Videos of the goal env as users record them: RecordVideo writes an mp4 (moviepy, the video extra), and with
render_mode="rgb_array_list" the period's frames show the motion between decisions without changing it."""

import json
import os
import subprocess
import sys
import textwrap

import pytest
from small_envs import SMALL_SURFACE

pytest.importorskip("moviepy")

# 3 x 3 modules, object ii, fast physics, 0.25 s decisions: four decisions are 1 s of episode.
TINY = dict(**SMALL_SURFACE, physics="fast", decision_period=0.25, max_time=1.0, settle=0.2, width=64, height=48)


def test_record_video_writes_the_motion_between_decisions(tmp_path):
    """In a fresh interpreter with MuJoCo's headless EGL backend (chosen when MuJoCo is imported)."""
    code = f"""
        import json, numpy as np, gymnasium as gym, oripixel_gym
        from gymnasium.wrappers import RecordVideo
        from imageio_ffmpeg import count_frames_and_secs
        from oripixel_gym.sim.video import RecordPeriodVideo
        actions = np.random.default_rng(0).uniform(-1, 1, (4, 10)).astype(np.float32)
        out = {{}}
        for name, wrapper in (("plain", RecordVideo), ("period", RecordPeriodVideo), ("none", None)):
            env = gym.make("OriPixelGoal-v0", **{TINY!r}, render_mode=None if wrapper is None else "rgb_array_list")
            if wrapper is not None:
                env = wrapper(env, r"{tmp_path}/" + name, disable_logger=True)
            obs, _ = env.reset(seed=3)
            trace = [obs.tolist()]
            for action in actions:
                obs, reward, terminated, truncated, info = env.step(action)
                trace.append(obs.tolist())
            out[name] = {{"trace": trace, "truncated": truncated, "fps": env.metadata["render_fps"]}}
            if wrapper is not None:
                frames = env.unwrapped.render()
                out[name]["period_frames"] = len(frames)
                out[name]["frame_shape"] = list(frames[0].shape)
                out[name]["recorded"] = len(env.recorded_frames)
            env.close()
            if wrapper is not None:
                out[name]["mp4_frames"] = count_frames_and_secs(r"{tmp_path}/" + name + "/rl-video-episode-0.mp4")[0]
        print(json.dumps(out))
    """
    env = {**os.environ, "MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl"}
    run = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=env, capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    out = json.loads(run.stdout.strip().splitlines()[-1])
    decisions = 4
    assert out["none"]["truncated"]
    # Rendering the frames changes nothing of the episode.
    assert out["plain"]["trace"] == out["none"]["trace"] == out["period"]["trace"]
    # 0.25 s at 5 ms steps: a frame every 7 steps (35 ms, 28.6 fps), 7 or 8 per period.
    assert out["period"]["fps"] == pytest.approx(1 / 0.035)
    assert out["period"]["period_frames"] in (7, 8) and out["period"]["frame_shape"] == [48, 64, 3]
    # Gymnasium's RecordVideo keeps the last frame of each render() list: the reset's and one per decision.
    assert out["plain"]["mp4_frames"] == decisions + 1
    # RecordPeriodVideo keeps them all: the reset's frame and one every 7 of the episode's 200 physics steps.
    assert out["period"]["recorded"] == 1 + 29
    assert out["period"]["mp4_frames"] in (30, 31)  # moviepy may repeat the last frame of a non-integer fps
