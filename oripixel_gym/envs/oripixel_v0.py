"""``OriPixel-v0``: one episode is one CPG trial on the simulated Ori-Pixel surface."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
from gymnasium import spaces

from ..core.config import EnvConfig
from ..core.cpg import PARAM_NAMES, validate_params
from ..core.env_api import check_normalized, checked_reset_options, to_physical
from ..core.trial import (
    TrialSettings,
    context_info,
    context_observation,
    trial_spaces,
)
from ..sim.evaluation import evaluate_checked
from ..sim.simulation import SurfaceSimulator
from .common import EpisodeContext, SimulatedEnv

RESET_OPTIONS = ("start_xy", "start_yaw", "task")


class OriPixelEnv(SimulatedEnv):
    """The Ori-Pixel surface carrying an object, driven by the paper's 8-parameter CPG.

    ## Description
    A 5 x 5 array of Canfield origami modules (full closed-chain linkages in MuJoCo) walks an
    object lying on it with the CPG of Jiang et al. (Eqs. 2-3). One episode is one trial:
    ``reset`` places the object (the settled state of a start pose and context is simulated once
    and cached, 64 entries), ``step(action)`` runs ``duration`` seconds of the CPG given by
    ``action`` and returns ``terminated=True``. For a closed-loop task (a decision every CPG cycle)
    see ``OriPixelGoal-v0``.

    ## Action space
    ``Box(8,)`` float64, Table I of the paper (physical units):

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

    With ``normalize_actions=True``: ``Box(-1, 1, (8,), float32)``, mapped affinely onto the same
    ranges (-1 -> low, +1 -> high; sigma onto the task's interval, so every task has the same
    action space and one policy can serve several). A NaN, infinite or out-of-range action raises
    ``ValueError`` naming the parameter and range; a value outside by rounding only (1e-6 of the
    bound, as ``RescaleAction`` or a float32 cast produce) is clipped onto it. An action whose CPG
    leaves the IK workspace is not simulated: ``J = 1.0`` (reward -1; 1000 in mm units),
    ``info["feasible"] = False``.

    ## Observation space
    ``Box(11,)`` float64, the context of the trial (constant within an episode, drawn per episode
    with the ``*_range`` arguments): object size x, y, z [m], mass [kg], start x, y [m], start yaw
    [rad], friction [-], task direction x, y (unit vector, 0 for rotation), rotation sense
    (+1 ccw, -1 cw, 0).

    ## Rewards
    ``reward = -J``, Eq. 4: ``J = alpha v + beta omega + gamma (max|roll| + max|pitch|) + varsigma max|dz|``
    with v [m/s] the net displacement along the task direction per second (net planar distance per
    second for rotation tasks), omega [rad/s] the yaw change in the commanded sense per second
    (its magnitude for translation tasks), roll / pitch [rad] and dz [m] relative to the start,
    in these units with ``cost_units="si"``; ``"mm"`` takes v in mm/s and dz in mm, ``"mm-deg"`` also
    omega in deg/s and the angles in deg (smooth mode's default; see docs/optimization.md, "Cost units").
    Weights: ``fast`` (-1, 0, 0, 0), ``smooth`` (-0.2, 0.3, 0.3, 0.3), ``rotation`` (1, -1, 0, 0), or
    ``weights=(alpha, beta, gamma, varsigma)``. ``info["reward_terms"]`` holds each term of -J.

    ## Starting state
    The object rests where it settled after a 20 mm drop onto the plates at ``start_xy`` (default:
    the middle of the side opposite the travel direction, one module in; between the centre
    modules for rotation) with yaw ``start_yaw``, every servo at 45 deg; ``start_noise`` and the
    ``*_range`` arguments randomise it per episode from the reset seed.

    ## Episode end
    Every step terminates the episode (one trial); ``truncated`` is always False.

    ## Info
    ``v, speed, omega, max_roll, max_pitch, max_z, z_std, displacement_x, displacement_y, yaw_change,
    J, reward_terms, weights, feasible, object_left_surface, params, task``; ``healthy``,
    ``unhealthy_reason`` and ``health`` (the simulation-health figures: peak object speed [m/s],
    rise [m], penetration [m], weld error): a trial whose physics went non-physical is scored like an
    infeasible one (J = 1, or 1000 in mm units) with ``healthy=False`` and the reason; ``context`` (object, friction,
    start pose of the episode); with ``record_trajectory=True``, ``trajectory`` (object pose every
    physics step, activation log). ``params`` is a numpy array: ``oripixel_gym.jsonable(info)``
    makes any info JSON-friendly. ``reset`` returns ``start_xy``, ``start_yaw``, ``object``,
    ``friction``, ``task`` (plain JSON types).

    ## Arguments
    Every argument and its default is defined once in :mod:`oripixel_gym.core.config`
    (``oripixel_gym.core.config.default_config()`` lists them):
    ``task`` ({x+, x-, y+, y-, cw, ccw}, world directions; default y+), ``mode``, ``weights``,
    ``duration`` [s, 5], ``settle`` [s, 1], ``obj`` (Table II index "i".."iv", a BoxObject /
    CylinderObject or its dict; default "i"), ``start_xy`` [m], ``start_yaw`` [rad, 0],
    ``start_noise`` [m, 0] (std of a random start offset drawn from the reset seed),
    ``control_rate`` [Hz, 100] (activation updates), ``record_trajectory`` [False];
    context randomisation (each None or ``(low, high)``, uniform per episode from the reset seed):
    ``object_scale_range`` (footprint factor, x and y drawn independently), ``object_mass_range``
    [kg], ``friction_range``, ``start_offset_range`` [m, per axis], ``start_yaw_range`` [rad];
    physics: ``rows`` [5], ``cols`` [5], ``pitch`` [m, 0.12], ``servo_kp`` [N m/rad, 1; the paper
    states 5], ``joint_stiffness`` [N m/rad, 0.2], ``joint_damping`` [N m s/rad, 0.1], ``friction``
    [0.5], ``physics`` ("paper": Euler at 0.5 ms, the reference; "fast": MuJoCo's discrete
    integrator at 5 ms), ``timestep`` [s], ``plate_on_leg`` [False] (reduced linkage, about 1.4x
    faster); ``normalize_actions`` [False]; rendering: ``render_mode`` ("rgb_array" or "human",
    MuJoCo's passive viewer), ``width`` [640], ``height`` [480] px.

    ## Reset options
    ``env.reset(seed=..., options={...})``: ``start_xy`` (x, y) [m], the nominal start of this
    episode (``start_noise`` and ``start_offset_range`` still apply); ``start_yaw`` [rad] (wins over
    ``start_yaw_range``); ``task`` (with ``normalize_actions=True`` only: the task of this and later
    episodes, e.g. to train one policy on several directions).

    ## Vectorising
    ``gym.make_vec("OriPixel-v0", num_envs=N)`` builds a ``NativeVectorEnv``
    (:mod:`oripixel_gym.envs.vector`: the N envs in this process, stepped on ``threads`` threads,
    bit-identical to N single envs) with ``autoreset_mode=SAME_STEP`` (``asynchronous=True``:
    ``AsyncVectorEnv``), so every call runs N trials; with ``vectorization_mode="sync"`` pass
    ``vector_kwargs={"autoreset_mode": gym.vector.AutoresetMode.SAME_STEP}`` (Gymnasium's default
    NEXT_STEP spends every other call on resets of this one-step env).

    ## Version History
    * v0: the Eq. 4 trial env; normalised actions, context randomisation, ``human`` rendering,
      pickling, ``model`` / ``data`` attributes, JSON spec round trip for custom objects.
    """

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 30}

    def __init__(self, **kwargs):
        self.env_config = EnvConfig.from_kwargs(**kwargs)
        self._start_rendering()
        self.start_noise = self.env_config.options.start_noise
        self.normalize_actions = self.env_config.options.normalize_actions
        self.simulator = SurfaceSimulator(self.config, self.obj)
        self._set_task(self.env_config.trial.task)
        self.context = EpisodeContext(self.simulator, self.obj, self.config, self.env_config.trial.start_yaw,
                                      self.env_config.context, self.start_noise)
        physical, self.observation_space = trial_spaces(self.config, self.settings.action_bounds)
        self.action_space = (spaces.Box(-1.0, 1.0, (len(PARAM_NAMES),), np.float32) if self.normalize_actions
                             else physical)

    def _set_task(self, task: str) -> None:
        self.env_config = self.env_config.replace(task=task)
        self.settings = TrialSettings.from_config(self.env_config)
        self._nominal_start = self.settings.start_xy

    @property
    def task(self):
        return self.settings.task

    def physical_action(self, action) -> np.ndarray:
        """The 8 CPG parameters (Table I units) an action stands for (checked; see the docstring)."""
        low, high = self.settings.action_bounds
        if self.normalize_actions:
            return to_physical(check_normalized(action, PARAM_NAMES), low, high)
        return validate_params(action, low, high)

    def _observation(self) -> np.ndarray:
        return context_observation(self.context.current.obj, self.settings, self.simulator.config)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        options = checked_reset_options(options, RESET_OPTIONS)
        if "task" in options and options["task"] != self.settings.task.name:
            if not self.normalize_actions:
                raise ValueError("reset option 'task' needs normalize_actions=True (each task has its own "
                                 "physical action space: sigma's interval)")
            self._set_task(options["task"])
        context = self.context.draw(self.np_random, self._nominal_start, options)
        self.settings = replace(self.settings, start_xy=context.start_xy, start_yaw=context.start_yaw)
        self.simulator.reset_to_settled(self.settings.start_xy, self.settings.start_yaw, self.settings.settle)
        return self._observation(), {**context_info(context), "task": self.settings.task.name}

    def step(self, action):
        result = evaluate_checked(self.simulator, self.settings, self.physical_action(action),
                                  self._rendering.frame_callback(self.simulator.model), self.metadata["render_fps"])
        info = {**result.info, "context": context_info(self.context.current)}
        return self._observation(), result.reward, True, False, info
