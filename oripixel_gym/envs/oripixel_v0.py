"""``OriPixel-v0``: one episode is one CPG trial on the simulated Ori-Pixel surface."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np

from ..config import EnvConfig, check_setting, validate_start_xy
from ..evaluation import evaluate_trial
from ..simulation import SurfaceSimulator
from ..trial import TrialSettings, context_observation, trial_spaces

def randomize_start(rng: np.random.Generator, nominal_xy: tuple[float, float], noise: float,
                    extent: np.ndarray) -> tuple[float, float]:
    """Domain randomisation of the start pose: Gaussian offset of std ``noise`` [m] per axis,
    clipped onto the span of the module centres (``extent`` (2,) [m]) so a start is always valid."""
    if noise <= 0.0:
        return nominal_xy
    start = np.clip(np.asarray(nominal_xy) + rng.normal(0.0, noise, size=2), 0.0, extent)
    return float(start[0]), float(start[1])


class OriPixelEnv(gym.Env):
    """The Ori-Pixel surface carrying an object, driven by the paper's 8-parameter CPG.

    One episode is one trial: ``reset`` places the object (the settled state of a start pose is
    simulated once and cached), ``step(action)`` runs ``duration`` seconds of the CPG given by
    ``action`` and returns ``terminated=True``.

    ## Action space
    ``Box(8,)`` float64, Table I of the paper:

    | index | name      | unit | range                                        |
    |-------|-----------|------|----------------------------------------------|
    | 0     | h_amp     | m    | [0.005, 0.04]                                |
    | 1     | psi_amp   | rad  | [0.35, 0.79]                                 |
    | 2     | f         | Hz   | [0.1, 0.8]                                   |
    | 3     | h_0       | m    | [0.02, 0.04]                                 |
    | 4     | psi_0     | rad  | [-0.26, 0.26]                                |
    | 5     | sigma     | rad  | [0, pi] or [pi, 2 pi], set by the task       |
    | 6     | phi       | rad  | [0, 2 pi]                                    |
    | 7     | epsilon   | -    | [0.1, 0.5] (contact ratio that activates)   |

    A NaN, infinite or out-of-range action raises ``ValueError`` naming the parameter and range.
    An action whose CPG leaves the IK workspace is not simulated: ``J = 1.0`` (reward -1) and
    ``info["feasible"] = False``, metrics 0 (nothing moved).

    ## Observation space
    ``Box(11,)`` float64, the context of the trial (constant within an episode):
    object size x, y, z [m], mass [kg], start x, y [m], start yaw [rad], friction [-],
    task direction x, y (unit vector, 0 for rotation) and rotation sense (+1 ccw, -1 cw, 0).

    ## Reward
    ``reward = -J``, Eq. 4: ``J = alpha v + beta omega + gamma (max|roll| + max|pitch|) + varsigma max|dz|``
    with v [m/s] the net displacement along the task direction per second (net planar distance per
    second for rotation tasks), omega [rad/s] the yaw change in the commanded sense per second
    (its magnitude for translation tasks), roll / pitch [rad] and dz [m] relative to the start.
    Weights: ``fast`` (-1, 0, 0, 0), ``smooth`` (-0.2, 0.3, 0.3, 0.3), ``rotation`` (1, -1, 0, 0), or
    ``weights=(alpha, beta, gamma, varsigma)``. ``info["reward_terms"]`` holds each term of -J.

    ## Info
    ``v, speed, omega, max_roll, max_pitch, max_z, z_std, displacement_x, displacement_y, yaw_change,
    J, reward_terms, weights, feasible, object_left_surface, params, task``; ``healthy``,
    ``unhealthy_reason`` and ``health`` (the simulation-health figures: peak object speed [m/s],
    rise [m], penetration [m], weld error): a trial whose physics went non-physical is scored like an
    infeasible one (J = 1) with ``healthy=False`` and the reason; with ``record_trajectory=True``,
    ``trajectory`` (object pose every physics step, activation log).

    ## Arguments
    Every argument and its default is defined once in :mod:`oripixel_gym.config`
    (``oripixel_gym.config.default_config()`` lists them):
    ``task`` ({x+, x-, y+, y-, cw, ccw}, world directions), ``mode``, ``weights``, ``duration`` [s],
    ``settle`` [s], ``obj`` (Table II index "i".."iv" or a BoxObject / CylinderObject),
    ``start_xy`` [m] (default: the middle of the side opposite the travel direction; between the
    centre modules for rotation), ``start_yaw`` [rad], ``start_noise`` [m] (std of a random start
    offset drawn from the reset seed), ``control_rate`` [Hz] (activation updates), ``record_trajectory``,
    physics: ``rows``, ``cols``, ``pitch`` [m], ``servo_kp`` [N m/rad] (default 1, the paper states 5),
    ``joint_stiffness`` [N m/rad], ``joint_damping`` [N m s/rad], ``friction``, ``physics`` ("paper":
    Euler at 0.5 ms, the reference; "fast": MuJoCo's discrete integrator at 5 ms), ``timestep`` [s],
    ``plate_on_leg`` (reduced linkage, about 1.4x faster, object trajectory within 6 mm of the full model);
    rendering: ``render_mode`` ("rgb_array"), ``width``, ``height`` [px].
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, **kwargs):
        self.env_config = EnvConfig.from_kwargs(**kwargs)
        self.config, self.obj = self.env_config.surface, self.env_config.trial.obj
        self.settings = TrialSettings.from_config(self.env_config)
        self.mode = self.env_config.trial.resolved_weights()[1]
        options = self.env_config.options
        self.render_mode, self.width, self.height = options.render_mode, options.width, options.height
        self.start_noise = options.start_noise
        self.simulator = SurfaceSimulator(self.config, self.obj)
        self._nominal_start = self.settings.start_xy
        self._renderer = None
        self.action_space, self.observation_space = trial_spaces(self.config, self.settings.action_bounds)

    @property
    def task(self):
        return self.settings.task

    def _observation(self) -> np.ndarray:
        return context_observation(self.obj, self.settings, self.config)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        options = options or {}
        nominal = validate_start_xy(options.get("start_xy", self._nominal_start), self.config)
        start_xy = randomize_start(self.np_random, nominal, self.start_noise, self.config.extent)
        start_yaw = check_setting("start_yaw", options.get("start_yaw", self.settings.start_yaw))
        self.settings = replace(self.settings, start_xy=start_xy, start_yaw=start_yaw)
        self.simulator.reset_to_settled(self.settings.start_xy, self.settings.start_yaw, self.settings.settle)
        return self._observation(), {"start_xy": self.settings.start_xy, "start_yaw": self.settings.start_yaw}

    def step(self, action):
        result = evaluate_trial(self.simulator, self.settings, action)
        return self._observation(), result.reward, True, False, result.info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            self._renderer = mujoco.Renderer(self.simulator.model, height=self.height, width=self.width)
        self._renderer.update_scene(self.simulator.data, camera="overview")
        return self._renderer.render()

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
