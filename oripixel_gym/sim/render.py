"""Rendering of the simulated surface: the envs' ``rgb_array`` frames and ``human`` viewer, and videos of a
trial (offscreen: set ``MUJOCO_GL=egl`` on a headless machine)."""

from __future__ import annotations

import functools
import os
import sys
import time
import warnings
from pathlib import Path

import gymnasium as gym
import imageio.v2 as imageio
import imageio.v3 as iio
import mujoco
import numpy as np

from ..core.cpg import cpg_feasible, validate_params


def record_episode_video(env: gym.Env, action: np.ndarray, path: str | Path, fps: int = 30,
                         camera: str = "overview") -> Path:
    """Run one trial of ``action`` on ``env`` (an ``OriPixel-v0``) and write it as a video of ``fps``
    frames per second of trial time, played back in real time.

    The format follows the suffix: ``.mp4`` (ffmpeg; frames are streamed to the file) or ``.gif``
    (Pillow; written when the trial ends, looping forever, each frame shown 1 / ``fps`` s rounded down
    to GIF's 10 ms steps). Returns the path written.
    """
    base = env.unwrapped
    settings = base.settings
    params = validate_params(action, *settings.action_bounds)
    if not cpg_feasible(params, settings.task.plan.roles):
        raise ValueError("this parameter set leaves the IK workspace; there is no motion to record")
    path = Path(path)
    if path.suffix not in (".mp4", ".gif"):
        raise ValueError(f"path {str(path)!r} must end in .mp4 or .gif")
    if not fps > 0:
        raise ValueError(f"fps must be > 0 frames per second, got {fps!r}")
    renderer = mujoco.Renderer(base.simulator.model, height=base.height, width=base.width)
    try:
        if path.suffix == ".mp4":
            writer = imageio.get_writer(path, fps=fps, macro_block_size=8)
            write = writer.append_data
        else:  # Pillow's frame time is in ms (imageio's own GIF writers took seconds or ms, by version)
            writer = iio.imopen(path, "w", plugin="pillow")
            write = functools.partial(writer.write, is_batch=False, duration=1000 / fps, loop=0)
        with writer:
            def grab(data: mujoco.MjData) -> None:
                renderer.update_scene(data, camera=camera)
                write(renderer.render())

            base.simulator.run_trial(params, settings, frame_callback=grab, frame_rate=fps)
    finally:
        renderer.close()
    return path


def display_available() -> bool:
    """True where MuJoCo's GLFW viewer can open a window (an X11 or Wayland display, or macOS / Windows)."""
    if os.environ.get("MUJOCO_GL", "glfw").lower() not in ("glfw", ""):
        return False  # egl / osmesa: offscreen only
    if sys.platform.startswith("linux"):
        return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
    return True


NO_DISPLAY = ("render_mode='human' needs a display for MuJoCo's viewer (DISPLAY / WAYLAND_DISPLAY unset, or "
              "MUJOCO_GL is offscreen); nothing is shown. Headless, use render_mode='rgb_array' with MUJOCO_GL=egl.")


class HumanViewer:
    """MuJoCo's passive viewer (``mujoco.viewer.launch_passive``), synced in real time.

    Opened on the first frame. Without a display it never calls GLFW (which would end the
    process): it warns once with :data:`NO_DISPLAY` and shows nothing.
    """

    def __init__(self):
        self.viewer = None
        self.warned = False
        self._wall0 = self._sim0 = None

    def frame(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        if self.viewer is None:
            if not display_available():
                if not self.warned:
                    warnings.warn(NO_DISPLAY, RuntimeWarning, stacklevel=3)
                    self.warned = True
                return
            import mujoco.viewer

            self.viewer = mujoco.viewer.launch_passive(model, data, show_left_ui=False, show_right_ui=False)
        if not self.viewer.is_running():
            return
        now = time.perf_counter()
        if self._wall0 is None or data.time < self._sim0:
            self._wall0, self._sim0 = now, data.time
        lag = (data.time - self._sim0) - (now - self._wall0)
        if lag > 0:
            time.sleep(min(lag, 0.1))
        self.viewer.sync()

    def close(self) -> None:
        if self.viewer is not None:
            self.viewer.close()
            self.viewer = None


class Rendering:
    """``rgb_array`` frames (``mujoco.Renderer``, overview camera) and the ``human`` viewer of one env."""

    def __init__(self, render_mode: str | None, width: int, height: int):
        self.render_mode, self.width, self.height = render_mode, width, height
        self.renderer = None
        self.human = HumanViewer() if render_mode == "human" else None

    def rgb(self, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
        if self.renderer is None:
            try:
                self.renderer = mujoco.Renderer(model, height=self.height, width=self.width)
            except Exception as e:  # no OpenGL context
                raise RuntimeError(f"render_mode='rgb_array' could not create an OpenGL context ({e}); on a "
                                   f"headless machine set MUJOCO_GL=egl before importing mujoco") from e
        self.renderer.update_scene(data, camera="overview")
        return self.renderer.render()

    def frame_callback(self, model: mujoco.MjModel):
        """A per-frame callback for the human viewer during a step, or None."""
        if self.human is None:
            return None
        return lambda data: self.human.frame(model, data)

    def close(self) -> None:
        if self.renderer is not None:
            self.renderer.close()
            self.renderer = None
        if self.human is not None:
            self.human.close()

    def __getstate__(self) -> dict:
        """Pickles without the OpenGL renderer and the viewer window (reopened on use)."""
        return {"render_mode": self.render_mode, "width": self.width, "height": self.height}

    def __setstate__(self, state: dict) -> None:
        self.__init__(state["render_mode"], state["width"], state["height"])
