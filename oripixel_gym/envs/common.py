"""What both simulated envs share: the per-episode context, the MuJoCo handles, rendering and closing."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np

from ..core.config import ContextRanges, SurfaceConfig, check_setting, validate_start_xy
from ..core.env_api import Configured
from ..core.objects import SurfaceObject
from ..core.trial import Context
from ..sim.randomization import ContextSimulator, sample_context
from ..sim.render import Rendering
from ..sim.simulation import SurfaceSimulator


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
            context = replace(context, start_yaw=check_setting("start_yaw", options["start_yaw"]))
        self.switch.apply(context)
        self.current = context
        return context


class SimulatedEnv(Configured, gym.Env):
    """What both simulated envs share around their ``env_config``, ``simulator`` and ``_rendering``: the
    MuJoCo handles, rendering and closing."""

    simulator: SurfaceSimulator
    _rendering: Rendering

    def _start_rendering(self) -> None:
        """``render_mode``, ``width`` and ``height`` of ``env_config``'s options, and their ``_rendering``."""
        options = self.env_config.options
        self.render_mode, self.width, self.height = options.render_mode, options.width, options.height
        self._rendering = Rendering(self.render_mode, self.width, self.height)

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
