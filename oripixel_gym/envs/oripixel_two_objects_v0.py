"""``OriPixelTwoObjects-v0``: two objects on one surface, each to its own goal pose."""

from __future__ import annotations

from dataclasses import fields
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from ..core.config import PARTS, EnvConfig, GoalConfig, iter_settings, validate_start_xy
from ..core.env_api import checked_reset_options
from ..core.goal.pair import PREFIXES, PairEpisode
from ..core.goal.step import GoalEpisode
from ..core.goal.task import GoalTask, goal_arguments
from ..core.objects import resolve_object
from ..core.objects.base import RigidObject
from ..core.trial import Context
from ..sim.pair import PairClosedLoop, PairSimulator
from .common import SimulatedEnv
from .oripixel_goal_v0 import NOT_GOAL_ARGUMENTS, goal_default_config

# Settings of OriPixelGoal-v0 that name one object (objects and starts name both), or that one draw per episode
# cannot give two objects: refused by name unless left at their defaults.
ONE_OBJECT_ARGUMENTS = ("obj", "start_xy")
NOT_PAIR_ARGUMENTS = ("fixed_task", "fault_count_range", "fault_kind", "faults_observed", "object_scale_range",
                      "object_mass_range", "servo_kp_scale_range", "servo_force_limit_range", "servo_delay_range",
                      "servo_delay_spread_range", "servo_kp_spread_range")
PAIR_ARGUMENTS = {"objects": ("ii", "ii"), "starts": None}
RESET_OPTIONS = ("starts", "start_yaw", "goal_xy", "goal_yaw")


def two_objects_default_config() -> dict[str, Any]:
    """Keyword arguments of ``OriPixelTwoObjects-v0`` and their defaults."""
    shared = {name: default for name, default, _ in iter_settings()
              if name not in NOT_GOAL_ARGUMENTS + ONE_OBJECT_ARGUMENTS + NOT_PAIR_ARGUMENTS}
    goal = {f.name: f.default for f in fields(GoalConfig) if f.name not in NOT_PAIR_ARGUMENTS}
    return {**PAIR_ARGUMENTS, **goal, "decision_period": 0.25, **shared}


def default_starts(extent: np.ndarray) -> tuple[tuple[float, float], tuple[float, float]]:
    """The objects' nominal starts [m]: the centres of the surface's left and right quarters along x, at
    half its depth."""
    return (float(extent[0] / 4.0), float(extent[1] / 2.0)), (float(3.0 * extent[0] / 4.0), float(extent[1] / 2.0))


class OriPixelTwoObjectsEnv(SimulatedEnv):
    """Move two objects, side by side on the Ori-Pixel surface, each to its own goal pose at once.

    ## Description
    The paper's CPG drives every module with one command, so it moves one object, or several the
    same way. Here every module follows the command of the object lying on it: each object has its own
    command schedule (residual on the base set, direction, rotation, with ``amplitude_action`` its
    amplitude; :class:`oripixel_gym.core.goal.commands.CommandSchedule`, as in ``OriPixelGoal-v0``) and
    its own activation (the modules its footprint covers by the command's contact ratio); a module under
    both takes the command of the object whose centre is nearer, a module under neither rests retracted.
    The objects touch each other as they touch the plates. The step is two ``OriPixelGoal-v0`` steps on
    one period (:class:`oripixel_gym.core.goal.pair.PairEpisode`); the simulation is
    :mod:`oripixel_gym.sim.pair`.

    ## Action space
    ``Box(-1, 1, (20,))``: the first object's ten ``OriPixelGoal-v0`` entries (``first_residual_h_amp`` ..
    ``first_rotation``), then the second's (``second_...``); with ``amplitude_action`` eleven each (22).

    ## Observation space
    ``Box(32,)``: the first object's 16 ``OriPixelGoal-v0`` entries (its goal error, velocity, position,
    its command's CPG phase, its size, mass and the friction), then the second's. With
    ``goal_conditioned=True``: ``Dict(observation=Box(24,), achieved_goal=Box(8,), desired_goal=Box(8,))``,
    each the two objects' entries of ``OriPixelGoal-v0``'s Dict, first object first.

    ## Rewards
    The sum of both objects' ``OriPixelGoal-v0`` terms (progress towards its goal, smoothness, the failure
    penalty if it left the surface or the physics is unhealthy), plus ``success_reward`` once when the pair
    succeeds. With ``goal_conditioned``: ``compute_reward(achieved_goal, desired_goal, info)``, 0 where both
    objects are within the tolerances of their goals, else -1 (vectorised over leading axes).

    ## Starting state
    Each object settled at its start (``starts``: two (x, y) [m]; default the centres of the surface's left
    and right quarters at half its depth) with yaw ``start_yaw``; per object and episode
    ``start_noise`` and ``start_offset_range`` / ``start_yaw_range`` draw its own offset and yaw, after one
    ``friction_range`` draw for both (every contact's sliding friction). Each
    goal is drawn around its object's start as ``OriPixelGoal-v0`` draws one (the first object's first).
    Reset options: ``starts``, ``start_yaw``, ``goal_xy`` and ``goal_yaw`` (pairs, first object first).

    ## Episode end
    Terminated: both objects within their tolerances over the same whole decision period
    (``info["is_success"]``; with ``success_hold`` both held), either object leaving the surface, or
    unhealthy physics; truncated at ``max_time``. In the goal-conditioned form success does not end it.

    ## Arguments
    ``objects`` [("ii", "ii"); two rigid Table II objects, names or objects], ``starts`` [None],
    ``decision_period`` [0.25 s; a number: both objects decide together], every other argument of
    ``OriPixelGoal-v0`` but ``obj`` and ``start_xy`` (``objects`` and ``starts`` name both objects);
    ``fixed_task``, the faults and the object and servo ranges are refused by name unless left at their
    defaults. ``rows`` / ``cols``
    must leave room for both footprints side by side.

    ## Info
    ``is_success``, ``object_left_surface`` (either), ``healthy``, ``unhealthy_reason`` (naming the object),
    ``time`` [s], ``period`` [s], ``distance`` [m] (the larger of the two), ``yaw_error`` [rad] (the larger in
    size), ``object_xy``, ``object_yaw``, ``goal_xy``, ``goal_yaw`` (pairs), ``context`` (both starts, both
    objects, the friction), and ``objects``: each object's ``OriPixelGoal-v0`` info of the step. With
    ``record_trajectory``, ``trajectory``: ``pos`` (n, 2, 3), ``quat`` (n, 2, 4), ``active`` (2, ticks, M),
    ``t`` and ``controls`` (one for both) of the period's physics steps.

    ## Version History
    * v0: initial version.
    """

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 30}

    def __init__(self, **kwargs):
        defaults = {**goal_default_config(), **{f.name: f.default for f in fields(GoalConfig)}}
        refused = sorted(name for name in kwargs if name in ONE_OBJECT_ARGUMENTS
                         or (name in NOT_PAIR_ARGUMENTS and kwargs[name] != defaults[name]))
        if refused:
            raise TypeError(f"OriPixelTwoObjects-v0 does not take {refused}: objects and starts name both objects, "
                            f"and one draw per episode cannot give two objects the others (leave them at their "
                            f"defaults)")
        pair = {name: kwargs.pop(name, default) for name, default in PAIR_ARGUMENTS.items()}
        kwargs.setdefault("decision_period", 0.25)
        self.goal_config, kwargs = goal_arguments(kwargs, "OriPixelTwoObjects-v0", tuple(PARTS), NOT_GOAL_ARGUMENTS)
        if self.goal_config.decision_period is None:
            raise ValueError("decision_period must be a number of seconds here (both objects decide together), "
                             "not None")
        self.objects = self._objects(pair["objects"])
        self.env_config = EnvConfig.from_kwargs(**kwargs, obj=self.objects[0])
        self._start_rendering()
        extent = self.config.extent
        starts = default_starts(extent) if pair["starts"] is None else pair["starts"]
        self.nominal_starts = self._starts(starts, "starts")
        self.simulator = PairSimulator(self.config, self.objects)
        trial = self.env_config.trial
        self.loop = PairClosedLoop(self.simulator, trial.control_rate, self.goal_config.transition,
                                   trial.record_trajectory)
        tasks = [GoalTask(self.goal_config, self.config) for _ in PREFIXES]
        self.episode = PairEpisode(tuple(GoalEpisode(task, self.loop.view(i)) for i, task in enumerate(tasks)),
                                   self.loop.run_period)
        self.action_space = spaces.Box(-1.0, 1.0, (len(self.episode.action_names),), np.float32)
        self.observation_space = self._pair_space(tasks[0].observation_space)

    @staticmethod
    def _objects(objects: Any) -> tuple[RigidObject, RigidObject]:
        try:
            pair = tuple(resolve_object(o) for o in objects)
        except TypeError:
            pair = ()
        if len(pair) != 2 or not all(isinstance(o, RigidObject) for o in pair):
            raise ValueError(f"objects must be two rigid objects (Table II i, ii, iii, iv, vi, or such objects), got "
                             f"{objects!r}")
        return pair

    def _starts(self, starts: Any, name: str) -> tuple[tuple[float, float], tuple[float, float]]:
        if not isinstance(starts, (tuple, list)) or len(starts) != 2:
            raise ValueError(f"{name} must be two (x, y) starts [m], the first object's and the second's, got "
                             f"{starts!r}")
        return tuple(validate_start_xy(s, self.config, name) for s in starts)

    @staticmethod
    def _pair_space(space: spaces.Space) -> spaces.Space:
        def twice(box: spaces.Box) -> spaces.Box:
            return spaces.Box(np.concatenate([box.low, box.low]), np.concatenate([box.high, box.high]),
                              dtype=np.float32)

        if isinstance(space, spaces.Dict):
            return spaces.Dict({key: twice(box) for key, box in space.spaces.items()})
        return twice(space)

    @property
    def compute_reward(self):
        """The goal-conditioned form's sparse reward (:meth:`~oripixel_gym.core.goal.pair.PairEpisode.compute_reward`)."""
        return self.episode.compute_reward

    def _draw_friction(self) -> float:
        """This episode's sliding friction (``friction_range``, drawn first; else the surface's)."""
        low_high = self.env_config.context.friction_range
        return self.config.friction if low_high is None else float(self.np_random.uniform(*low_high))

    def _draw_starts(self, options: dict[str, Any]) -> tuple[tuple[float, float, float], ...]:
        """Each object's start x, y [m] and yaw [rad] this episode: its nominal start (or the ``starts``
        option), the start noise and offset range, then its yaw (drawn, or ``start_yaw``)."""
        nominal = self._starts(options["starts"], "starts") if "starts" in options else self.nominal_starts
        ranges, trial, extent = self.env_config.context, self.env_config.trial, self.config.extent
        noise = self.env_config.options.start_noise
        starts = []
        for xy in nominal:
            xy = np.asarray(xy, float)
            if noise > 0.0:
                xy = np.clip(xy + self.np_random.normal(0.0, noise, 2), 0.0, extent)
            if ranges.start_offset_range is not None:
                xy = np.clip(xy + self.np_random.uniform(*ranges.start_offset_range, 2), 0.0, extent)
            yaw = trial.start_yaw
            if ranges.start_yaw_range is not None:
                yaw = float(self.np_random.uniform(*ranges.start_yaw_range))
            if "start_yaw" in options:
                yaw = float(options["start_yaw"])
            starts.append((float(xy[0]), float(xy[1]), float(yaw)))
        return tuple(starts)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        gym.Env.reset(self, seed=seed)
        options = checked_reset_options(options, RESET_OPTIONS)
        friction = self._draw_friction()
        starts = self._draw_starts(options)
        self.loop.begin(self.simulator.reset_pair_to_settled(starts, self.env_config.trial.settle, friction))
        contexts = tuple(Context(obj, friction, s[:2], s[2]) for obj, s in zip(self.objects, starts))
        return self.episode.begin(contexts, self.np_random, options)

    def step(self, action):
        return self.episode.step(action)
