"""Videos of a trial, rendered offscreen (set ``MUJOCO_GL=egl`` on a headless machine)."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import imageio.v2 as imageio
import mujoco
import numpy as np

from .cpg import cpg_feasible, validate_params


def record_episode_video(env: gym.Env, action: np.ndarray, path: str | Path, fps: int = 30,
                         camera: str = "overview") -> Path:
    """Run one trial of ``action`` on ``env`` (an ``OriPixel-v0``) and write it as a video.

    The format follows the suffix: ``.mp4`` (ffmpeg) or ``.gif``. Frames are streamed to the file.
    Returns the path written.
    """
    base = env.unwrapped
    settings = base.settings
    params = validate_params(action, *settings.action_bounds)
    if not cpg_feasible(params, settings.task.plan.roles):
        raise ValueError("this parameter set leaves the IK workspace; there is no motion to record")
    path = Path(path)
    renderer = mujoco.Renderer(base.simulator.model, height=base.height, width=base.width)
    options = {"fps": fps, "macro_block_size": 8} if path.suffix == ".mp4" else {"duration": 1.0 / fps}
    try:
        with imageio.get_writer(path, **options) as writer:
            def grab(data: mujoco.MjData) -> None:
                renderer.update_scene(data, camera=camera)
                writer.append_data(renderer.render())

            base.simulator.run_trial(params, settings, frame_callback=grab, frame_rate=fps)
    finally:
        renderer.close()
    return path
