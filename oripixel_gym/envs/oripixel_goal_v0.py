"""``OriPixelGoal-v0``: closed-loop object manipulation, one decision per CPG period."""

from __future__ import annotations

from dataclasses import fields
from typing import Any

import numpy as np

from ..core.config import PARTS, EnvConfig, GoalConfig, iter_settings
from ..core.env_api import checked_reset_options
from ..core.goal.step import GoalEpisode
from ..core.goal.task import ACTION_NAMES, GOAL_OPTIONS, OBSERVATION_NAMES, GoalOfTask, GoalTask, goal_arguments
from ..core.tasks import default_start_xy
from ..sim.closed_loop import ClosedLoopSurface
from ..sim.simulation import SurfaceSimulator
from .common import EpisodeContext, SimulatedEnv

__all__ = ["ACTION_NAMES", "OBSERVATION_NAMES", "OriPixelGoalEnv", "goal_default_config"]

RESET_OPTIONS = ("start_xy", "start_yaw", *GOAL_OPTIONS)
# Trial settings of OriPixel-v0 that have no meaning here (the CPG runs until the goal or the time limit).
NOT_GOAL_ARGUMENTS = ("task", "mode", "weights", "duration", "normalize_actions")


def goal_default_config() -> dict[str, Any]:
    """Keyword arguments of ``OriPixelGoal-v0`` and their defaults."""
    shared = {name: default for name, default, _ in iter_settings() if name not in NOT_GOAL_ARGUMENTS}
    return {**{f.name: f.default for f in fields(GoalConfig)}, **shared}


class OriPixelGoalEnv(GoalOfTask, SimulatedEnv):
    """Move the object to a goal pose on the Ori-Pixel surface by modulating the CPG, one period at a time.

    ## Description
    Closed-loop control in the style of Policies Modulating Trajectory Generators (PMTG): the
    paper's CPG keeps running (its phase is integrated, so no change ever jumps the servos), and
    every decision period the policy sets a residual on a base parameter set, the world direction
    of travel and a rotation command. Every module's tilt azimuth follows its push direction by
    the four-axis rule of ``OriPixel-v0`` turned to any angle
    (:func:`oripixel_gym.core.tasks.world_direction_azimuth`; a sweep in 30 deg steps moves object i
    within 0.2 deg of the command, ``python -m oripixel_gym.experiments.direction_sweep``). Module activation is the paper's contact-ratio rule at
    ``control_rate``. The simulation is ``OriPixel-v0``'s model; the step is
    :class:`oripixel_gym.core.goal.step.GoalEpisode`'s (the hardware twin's too), and
    :mod:`oripixel_gym.sim.closed_loop` runs its periods in MuJoCo.

    ## Action space
    ``Box(-1, 1, (10,), float32)``:

    | index | name | meaning |
    |-------|------|---------|
    | 0-7 | residual_h_amp .. residual_epsilon | ``params = base + a * residual_scale * width`` (Table I widths; sigma's is pi), clipped onto Table I with sigma in the base set's interval |
    | 8 | direction | world direction of travel, ``pi * a`` [rad] (0: +X, 0.5: +Y, +-1: -X, -0.5: -Y) |
    | 9 | rotation | rotation command: each module pushes along ``(1 - abs(a)) u(direction) + a t``, ``t`` the counter-clockwise tangent about the object's centre (+1: turn counter-clockwise on the spot) |

    With ``amplitude_action=True`` the action is ``Box(-1, 1, (11,))``; entry 10, amplitude, moves every
    active module's leg angles towards the rest pose (45 deg) to ``(a + 1) / 2`` of the CPG's swing
    (-1: stand still, +1: as without it), a command blended in over ``transition`` like the others
    (``info["amplitude"]``). With ``fixed_task`` set, entries 8 and 9 are ignored and the task's plan of
    ``OriPixel-v0`` is driven. A residual whose CPG leaves the IK workspace at any physics step of the period is
    pulled back towards the base set (then the base set's inclination is scaled down; last
    resort: the rest pose); ``info`` says what was done, nothing raises. A NaN or a value outside
    [-1, 1] (beyond rounding) raises ``ValueError`` naming the entry.

    ## Observation space
    ``Box(16,)`` float32: goal minus object centre x, y [m] (world frame); sin, cos of the yaw
    error (goal yaw - object yaw); object velocity x, y [m/s] and yaw rate [rad/s] over the last
    period; object centre relative to the surface centre x, y [m]; sin, cos of the CPG phase;
    the context: object size x, y, z [m], mass [kg], friction. With ``faults_observed=True``,
    ``Box(16 + rows * cols,)``: then one entry per module (the modules' index order), 1 where it is
    dead this episode. Values are clipped into the bounds.
    With ``goal_conditioned=True``, Gymnasium-Robotics' form: ``Dict(observation=Box(12,),
    achieved_goal=Box(4,), desired_goal=Box(4,))``, ``observation`` the entries above that do not
    depend on the goal (velocity to friction), the two goals the object's and the goal's pose as
    x, y [m] (world frame), cos and sin of the yaw.

    ## Rewards
    Per step: ``position_weight * (d_before - d_after) + yaw_weight * (|e_before| - |e_after|)``
    (d: distance to the goal [m], e: yaw error [rad]) ``- tilt_weight * (max|roll| + max|pitch|)
    - z_weight * max|z - z0|`` over the period (the smoothness terms of Eq. 4, 0 by default),
    ``+ success_reward`` on success, ``- failure_penalty`` when the object leaves the surface or
    the physics is unhealthy (then the progress terms are 0). ``info["reward_terms"]`` has each term.
    With ``goal_conditioned``: the sparse ``compute_reward(achieved_goal, desired_goal, info)`` of
    the step's observation, 0 within ``success_distance`` and ``success_yaw``, else -1 (vectorised
    over leading axes, as HER relabels with it); ``info["reward_terms"]`` still has the dense terms.

    ## Starting state
    As ``OriPixel-v0``: the object settled at ``start_xy`` (default: the surface centre, or
    ``fixed_task``'s default start) with yaw ``start_yaw``, every servo at 45 deg; randomised per
    episode with ``start_noise`` and the ``*_range`` arguments. The goal is drawn from the reset
    seed: at a distance in ``goal_distance_range`` in a uniformly drawn direction (along the
    task's direction with a translation ``fixed_task``; at the start, turned in the task's sense,
    for ``cw`` / ``ccw``), clipped onto the surface, with yaw ``start_yaw`` plus a draw from
    ``goal_yaw_range``. Reset options ``goal_xy`` / ``goal_yaw`` set it. With ``waypoints`` the goal
    is a path: that goal is its first waypoint, and each next one is drawn (three more draws) around
    the one before as the first is around the start, its yaw around the start's; the observation's
    goal is the waypoint to reach now. With ``fault_count_range``,
    after the context (before the settle and the goal) a number of dead modules in that range is
    drawn, then which ones and, with ``fault_kind="both"``, each one's kind: a ``rest`` module's
    servos hold the rest pose all episode, a ``limp`` one's exert no torque (gain 0, put back at the
    next reset: only the linkage's hinge springs and dampers hold it, compliant, near the rest pose).
    The reset's ``info["faults"]`` names them (``rest``, ``limp``: module indices).

    ## Episode end
    Terminated: success (the object within ``success_distance`` of the goal and ``success_yaw``
    of its yaw at every control tick of a whole period, ``info["is_success"]``; with ``success_hold``
    at every tick of the last ``success_hold`` seconds, across periods, ``info["held"]`` the time
    held so far; on a path of ``waypoints``, at the last one: the object's centre passing within
    ``success_distance`` of a waypoint at a tick makes the next one the goal), the object
    leaving the surface, or unhealthy physics (``info["healthy"] = False`` and
    ``info["unhealthy_reason"]``); with ``goal_conditioned`` success does not end the episode (as
    Gymnasium-Robotics' envs). Truncated: ``max_time`` seconds of CPG. A step after the end
    (or before the first ``reset``) raises ``RuntimeError``: every episode starts from a reset.

    ## Arguments
    Defaults in brackets. The goal env's own (:class:`oripixel_gym.core.config.GoalConfig`):
    ``decision_period`` [s; None = one CPG cycle at the commanded frequency, 1.43 s for the
    default base set], ``max_time`` [30 s], ``base_params`` ["fast/Y+"; a published "mode/label",
    a ``best.json`` of ``oripixel-optimize`` or 8 numbers], ``residual_scale`` [0.1],
    ``fixed_task`` [None; x+ .. ccw], ``transition`` [0.1 s], ``goal_distance_range``
    [(0.03, 0.10) m; its upper end at most the surface's diagonal, else ``ValueError``],
    ``goal_yaw_range`` [(-0.2, 0.2) rad], ``success_distance`` [0.01 m], ``success_yaw`` [3 deg],
    ``position_weight`` [100 /m], ``yaw_weight`` [10 /rad], ``tilt_weight`` [0 /rad],
    ``z_weight`` [0 /m], ``success_reward`` [10], ``failure_penalty`` [10], ``goal_conditioned``
    [False], ``amplitude_action`` [False], ``success_hold`` [None s], ``fault_count_range`` [None],
    ``fault_kind`` ["both"; rest, limp], ``faults_observed`` [False], ``waypoints`` [None].
    From ``OriPixel-v0`` (same meaning and defaults): ``settle``, ``obj``, ``start_xy``,
    ``start_yaw``, ``start_noise``, ``control_rate``, ``record_trajectory`` (``info["trajectory"]``:
    object pose and servo targets every physics step of the period, numpy arrays), the context
    ranges, every physics argument (``physics="fast"`` is about 4-6x cheaper), ``render_mode``
    ("rgb_array", "human" or "rgb_array_list": :meth:`render` returns the frames of the last period,
    one every ``1 / metadata["render_fps"]`` s of the episode, ``render_fps`` the 30 Hz rounded to
    whole physics steps; after a reset, the frame of the settled state), ``width``, ``height``.
    ``task``, ``mode``, ``weights``, ``duration`` and ``normalize_actions`` are not arguments here
    (the action is always normalised).

    ## Info
    JSON-friendly (but ``trajectory``): ``distance`` [m], ``yaw_error`` [rad], ``is_success``,
    ``object_left_surface``, ``healthy``, ``unhealthy_reason``, ``health``, ``time`` [s],
    ``period`` [s], ``params`` (the CPG parameters run), ``residual_fraction``,
    ``inclination_scale``, ``clipped``, ``fallback``, ``direction`` [rad], ``rotation``,
    ``reward_terms``, ``object_xy``, ``object_yaw``, ``goal_xy``, ``goal_yaw``,
    ``mean_active_modules``, ``context``; with ``amplitude_action`` also ``amplitude`` (the command's, in
    [0, 1]), with ``success_hold`` ``held`` [s]; on a path of ``waypoints`` also ``waypoint`` (the goal's
    index), ``final_waypoint``, ``waypoints_reached``, ``completion`` (their fraction) and
    ``tracking_error`` [m] (the mean distance of the object's centre at the control ticks from the
    path's segment to the goal, over the episode so far).

    ## Version History
    * v0: initial version.
    """

    metadata = {"render_modes": ["rgb_array", "rgb_array_list", "human"], "render_fps": 30}

    def __init__(self, **kwargs):
        self.goal_config, kwargs = goal_arguments(kwargs, "OriPixelGoal-v0", tuple(PARTS), NOT_GOAL_ARGUMENTS)
        frame_list = kwargs.get("render_mode") == "rgb_array_list"  # the frames of rgb_array, a period's at a time
        self.env_config = EnvConfig.from_kwargs(**{**kwargs, **({"render_mode": "rgb_array"} if frame_list else {})})
        self._start_rendering()
        trial = self.env_config.trial
        self.task = GoalTask(self.goal_config, self.config)
        if trial.start_xy is not None:
            self._nominal_start = trial.start_xy
        elif self.task.fixed_task is not None:
            start = default_start_xy(self.task.fixed_task, self.config.rows, self.config.cols, self.config.pitch)
            self._nominal_start = (float(start[0]), float(start[1]))
        else:
            self._nominal_start = tuple(float(v) for v in self.config.extent / 2.0)
        self.simulator = SurfaceSimulator(self.config, self.obj)
        self.context = EpisodeContext(self.simulator, self.obj, self.config, trial.start_yaw, self.env_config.context,
                                      self.env_config.options.start_noise)
        self.loop = ClosedLoopSurface(self.simulator, trial.control_rate, self.goal_config.transition, self._rendering,
                                      self.metadata["render_fps"], trial.record_trajectory, record_frames=frame_list)
        if frame_list:
            self.render_mode = "rgb_array_list"
            self.metadata = {**self.metadata, "render_fps": 1.0 / self.loop.frame_interval}
        self.episode = GoalEpisode(self.task, self.loop)
        self.action_space, self.observation_space = self.task.action_space, self.task.observation_space
        self.task.goal_xy = np.array(self._nominal_start)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        options = checked_reset_options(options, RESET_OPTIONS)
        context = self.context.draw(self.np_random, self._nominal_start, options)
        faults = self.task.draw_faults(self.np_random)
        if faults.limp:
            self.context.switch.apply(context, faults.limp)
        self.loop.begin(self.simulator.reset_to_settled(context.start_xy, context.start_yaw,
                                                        self.env_config.trial.settle), faults)
        obs, info = self.episode.begin(context, self.np_random, options)
        if self.goal_config.fault_count_range is not None:
            info["faults"] = {"rest": list(faults.rest), "limp": list(faults.limp)}
        return obs, info

    def step(self, action):
        return self.episode.step(action)

    def render(self):
        if self.render_mode == "rgb_array_list":
            if self.loop.frames is None:  # no period run yet: the state now
                return [self._rendering.rgb(self.simulator.model, self.simulator.data)]
            return list(self.loop.frames)
        return super().render()
