"""record_episode_video: a GIF plays at the recording's frame rate and loops; bad paths and frame rates are refused."""

import os
import subprocess
import sys
import textwrap

import gymnasium as gym
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym
from oripixel_gym.sim.render import record_episode_video

TINY = dict(**SMALL_SURFACE, task="y-", physics="fast", duration=0.2, settle=0.05)  # 3 x 3, a 0.2 s trial


def test_gif_frames_last_one_over_fps_and_the_gif_loops(tmp_path):
    """0.2 s at 20 frames per second: 4 frames of 50 ms each, loop count 0 (forever). Rendered with
    MuJoCo's headless EGL backend in a fresh interpreter (the backend is chosen when MuJoCo is imported)."""
    path = tmp_path / "trial.gif"
    code = f"""
        import gymnasium as gym, oripixel_gym
        from PIL import Image
        from oripixel_gym.sim.render import record_episode_video
        env = gym.make("OriPixel-v0", **{TINY!r}, render_mode="rgb_array", width=32, height=24)
        env.reset(seed=0)
        record_episode_video(env, oripixel_gym.PUBLISHED_PARAMS["fast", "Y+"], r"{path}", fps=20)
        with Image.open(r"{path}") as gif:
            durations = []
            for index in range(gif.n_frames):
                gif.seek(index)
                durations.append(gif.info["duration"])
            print(gif.size, durations, gif.info.get("loop"))
    """
    env = {**os.environ, "MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl"}
    out = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=env, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr[-3000:]
    assert out.stdout.split("\n")[0] == "(32, 24) [50, 50, 50, 50] 0"


@pytest.mark.parametrize("name, fps, message", [("trial.png", 20, "must end in .mp4 or .gif"),
                                                ("trial.gif", 0, "fps must be > 0")])
def test_bad_path_or_fps_is_refused_by_name(tmp_path, name, fps, message):
    env = gym.make("OriPixel-v0", **TINY)
    try:
        env.reset(seed=0)
        with pytest.raises(ValueError, match=message):
            record_episode_video(env, oripixel_gym.PUBLISHED_PARAMS["fast", "Y+"], tmp_path / name, fps=fps)
    finally:
        env.close()
    assert not (tmp_path / name).exists()
