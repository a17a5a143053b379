"""A recorded episode replayed in simulation, and how far the simulation is from the recording.

:func:`replay_episode` settles the object at the episode's first streamed pose (the rest pose, as
the hardware env's reset holds it), then runs the recorded commands open loop: each tick's leg
angles from the instant the tick sent them until the next tick's, the servos' own model (gain,
torque limit, latency, ...) being the simulation's. It returns the simulated object pose at the
recorded pose times and the simulated B-joint angles at the read-back times.

:class:`EpisodeErrors` compares the two: the object's path (rms and final distance), its yaw (rms and
final) and the servos' read-back angles (rms over ticks and servos); its :meth:`~EpisodeErrors.residuals`
are what the calibration fits.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import mujoco
import numpy as np

from ..core import constants as C
from ..core.geometry import yaw_of
from ..sim.health import warning_counts, warning_problem
from ..sim.simulation import SurfaceSimulator
from .episodes import RecordedEpisode

# Residual scales: an error of one scale costs 1 in the loss. 5 mm and 1.1 deg (0.02 rad) of the object's
# path are about what a motion-capture pose and a 20 Hz tick blur; 0.02 rad of a leg angle is about two
# steps of the XL-320's read-back (0.29 deg a step, 0.48 deg of leg angle through the servo map).
POSITION_SCALE = 0.005  # m
YAW_SCALE = 0.02  # rad
ANGLE_SCALE = 0.02  # rad


@dataclass(frozen=True)
class Replay:
    """The simulation of one recorded episode, at the recording's instants."""

    pose_pos: np.ndarray  # (n_poses, 3) object centre [m] at the recorded pose times
    pose_yaw: np.ndarray  # (n_poses,) object yaw [rad], unwrapped
    readback: np.ndarray  # (n_ticks, n_servos) B-joint angles [rad] at the read-back times
    problem: str | None  # why the simulation is not healthy, or None


def replay_episode(sim: SurfaceSimulator, episode: RecordedEpisode, settle: float) -> Replay:
    """``episode``'s commands on ``sim`` after a ``settle`` [s] at its first pose (see the module)."""
    m, d = sim.model, sim.data
    if m.nu != episode.n_servos:
        raise ValueError(f"{episode.name} drives {episode.n_servos} servos, the simulated surface has {m.nu}: "
                         f"give the recorded surface's rows and cols")
    problem = sim.reset_to_settled(episode.start_xy, episode.start_yaw, settle)
    warnings_before = warning_counts(d)
    dt = m.opt.timestep
    n_steps = int(math.ceil(episode.duration / dt)) + 1
    tick = np.searchsorted(episode.command_t, np.arange(n_steps) * dt, side="right") - 1
    joints = m.jnt_qposadr[m.actuator_trnid[:, 0]]
    pos, yaw, angles = np.empty((n_steps + 1, 3)), np.empty(n_steps + 1), np.empty((n_steps + 1, m.nu))
    pos[0], quat = sim.object_pose()
    yaw[0], angles[0] = yaw_of(quat), d.qpos[joints]
    for k in range(n_steps):
        d.ctrl[:] = episode.command[tick[k]] if tick[k] >= 0 else C.SETTLE_LEG_ANGLE
        mujoco.mj_step(m, d)
        pos[k + 1], quat = sim.object_pose()
        yaw[k + 1], angles[k + 1] = yaw_of(quat), d.qpos[joints]
    if not (np.isfinite(pos).all() and np.isfinite(angles).all()):
        problem = problem or "the simulation diverged (non-finite state)"
    problem = problem or warning_problem(warnings_before, warning_counts(d))
    t = np.arange(n_steps + 1) * dt
    yaw = np.unwrap(yaw) + 2 * math.pi * round((episode.pose_yaw[0] - yaw[0]) / (2 * math.pi))  # same turn
    at_poses = np.column_stack([np.interp(episode.pose_t, t, pos[:, i]) for i in range(3)])
    readback = np.column_stack([np.interp(episode.readback_t, t, angles[:, i]) for i in range(m.nu)])
    return Replay(at_poses, np.interp(episode.pose_t, t, yaw), readback, problem)


@dataclass(frozen=True)
class EpisodeErrors:
    """How far a replay is from its recording."""

    path_rms: float  # m, rms over the recorded poses of the object centre's distance in x, y
    final: float  # m, that distance at the last recorded pose
    yaw_rms: float  # rad
    final_yaw: float  # rad, |yaw difference| at the last recorded pose
    readback_rms: float  # rad, rms over ticks and servos of the B-joint angle difference
    problem: str | None = None

    @classmethod
    def of(cls, episode: RecordedEpisode, replay: Replay) -> "EpisodeErrors":
        dxy = np.linalg.norm(replay.pose_pos[:, :2] - episode.pose_pos[:, :2], axis=1)
        dyaw = replay.pose_yaw - episode.pose_yaw
        dtheta = replay.readback - episode.readback
        return cls(_rms(dxy), float(dxy[-1]), _rms(dyaw), float(abs(dyaw[-1])), _rms(dtheta), replay.problem)

    def loss(self) -> float:
        """The squared errors in units of their scales: (path / 5 mm)^2 + (yaw / 0.02 rad)^2 + (angles / 0.02 rad)^2."""
        return ((self.path_rms / POSITION_SCALE) ** 2 + (self.yaw_rms / YAW_SCALE) ** 2
                + (self.readback_rms / ANGLE_SCALE) ** 2)

    def as_dict(self) -> dict:
        return asdict(self)


def residuals(episode: RecordedEpisode, replay: Replay) -> np.ndarray:
    """The errors of a replay as one vector whose squared norm is :meth:`EpisodeErrors.loss`: the x, y, yaw
    and angle differences, each divided by its scale and the root of its count."""
    n_poses = len(episode.pose_t)
    blocks = [(replay.pose_pos[:, :2] - episode.pose_pos[:, :2]).ravel() / (POSITION_SCALE * math.sqrt(n_poses)),
              (replay.pose_yaw - episode.pose_yaw) / (YAW_SCALE * math.sqrt(n_poses)),
              (replay.readback - episode.readback).ravel() / (ANGLE_SCALE * math.sqrt(episode.readback.size))]
    return np.concatenate(blocks)


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x))))
