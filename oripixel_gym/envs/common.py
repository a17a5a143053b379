"""What both simulated envs share: normalised actions, the per-episode context, rendering, pickling
and JSON-friendly info."""

from __future__ import annotations

import dataclasses
import math
import os
import sys
import time
import warnings
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np

from ..config import ContextRanges, SurfaceConfig, check_setting, validate_start_xy
from ..objects import BoxObject, CylinderObject, SurfaceObject, object_to_dict
from ..randomization import ContextSimulator, sample_context
from ..trial import Context
from ..simulation import SurfaceSimulator

# A normalised action this far outside [-1, 1] (a float32 rounding, an affine rescaling) is clipped;
# further out it raises, as a physical action outside Table I does.
NORMALIZED_TOLERANCE = 1e-6


def check_normalized(action: Any, names: tuple[str, ...]) -> np.ndarray:
    """``action`` as float64 (len(names),) inside [-1, 1]; ``ValueError`` naming the first bad entry."""
    arr = np.asarray(action, dtype=float).reshape(-1)
    if arr.shape != (len(names),):
        raise ValueError(f"action must have {len(names)} entries {names}, got shape {np.shape(action)}")
    for i, name in enumerate(names):
        if not (np.isfinite(arr[i]) and -1.0 - NORMALIZED_TOLERANCE <= arr[i] <= 1.0 + NORMALIZED_TOLERANCE):
            raise ValueError(f"normalised action {name} = {arr[i]!r} is outside its valid range [-1, 1]")
    return np.clip(arr, -1.0, 1.0)


def to_physical(normalized: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """The affine map of [-1, 1] onto [low, high] (-1 -> low, +1 -> high)."""
    return np.clip(low + (np.asarray(normalized, float) + 1.0) * 0.5 * (high - low), low, high)


def to_normalized(physical: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """The inverse of :func:`to_physical` (float32, as the normalised action space holds it)."""
    return (2.0 * (np.asarray(physical, float) - low) / (high - low) - 1.0).astype(np.float32)


# --- the per-episode context -------------------------------------------------------------------------
class EpisodeContext:
    """The context of each episode of one env: nominal values, randomisation ranges, the model in place."""

    def __init__(self, sim: SurfaceSimulator, obj: SurfaceObject, surface: SurfaceConfig, start_yaw: float,
                 ranges: ContextRanges, start_noise: float):
        self.surface, self.ranges, self.start_noise = surface, ranges, start_noise
        self.nominal = Context(obj, surface.friction, (0.0, 0.0), start_yaw)
        self.switch = ContextSimulator(sim, self.nominal)
        self.current = self.nominal

    def draw(self, rng: np.random.Generator, nominal_xy: tuple[float, float], options: dict[str, Any]) -> Context:
        """This episode's context: the start noise (``start_noise``), then the ranges, then the reset
        ``options`` ``start_yaw`` (which wins over a drawn yaw); applied to the simulator."""
        nominal_xy = validate_start_xy(options.get("start_xy", nominal_xy), self.surface)
        start = nominal_xy
        extent = self.surface.extent
        if self.start_noise > 0.0:
            start = tuple(float(v) for v in np.clip(np.asarray(nominal_xy) + rng.normal(0.0, self.start_noise, 2),
                                                     0.0, extent))
        context = Context(self.nominal.obj, self.nominal.friction, start, self.nominal.start_yaw)
        if self.ranges.active:
            context = sample_context(rng, self.ranges, context, extent)
        if "start_yaw" in options:
            context = Context(context.obj, context.friction, context.start_xy,
                              check_setting("start_yaw", options["start_yaw"]))
        self.switch.apply(context)
        self.current = context
        return context


def checked_reset_options(options: dict[str, Any] | None, allowed: tuple[str, ...]) -> dict[str, Any]:
    """``options`` as a dict; ``ValueError`` naming any option not in ``allowed``."""
    options = dict(options or {})
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise ValueError(f"unknown reset option(s) {unknown}; the options are {list(allowed)}")
    return options


# --- rendering ---------------------------------------------------------------------------------------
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


# --- JSON --------------------------------------------------------------------------------------------
def jsonable(value: Any) -> Any:
    """``value`` (an ``info`` dict, say) with numpy arrays and scalars, tuples and objects turned into
    plain JSON types (lists, floats, ints, bools, None, dicts with string keys); NaN and infinities
    become None. ``json.dumps(jsonable(info))`` always works."""
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        v = float(value)
        return v if math.isfinite(v) else None
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, (BoxObject, CylinderObject)):
        return jsonable(object_to_dict(value))
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return jsonable(dataclasses.asdict(value))
    return str(value)


class SimulatedEnv(gym.Env):
    """What both simulated envs share around their ``simulator`` and ``_rendering``: the MuJoCo
    handles, rendering and closing."""

    simulator: SurfaceSimulator
    _rendering: Rendering

    @property
    def model(self) -> mujoco.MjModel:
        """The compiled MuJoCo model (changed in place by context randomisation)."""
        return self.simulator.model

    @property
    def data(self) -> mujoco.MjData:
        """The simulator's ``MjData``."""
        return self.simulator.data

    def render(self):
        if self.render_mode == "rgb_array":
            return self._rendering.rgb(self.simulator.model, self.simulator.data)
        if self.render_mode == "human":
            self._rendering.human.frame(self.simulator.model, self.simulator.data)
        return None

    def close(self):
        self._rendering.close()
