"""The six manipulation tasks and their collective motion plans.

A task is translation along +-X / +-Y or rotation clockwise / counter-clockwise. Its motion plan
(:class:`MotionPlan`) turns the CPG into a few *roles* (a group phase and a tilt azimuth each),
says which interval sigma takes, and assigns every module a role from the object's pose. A new
plan is one class here that follows the protocol.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from .constants import GRID_PITCH

TASK_NAMES = ("x+", "x-", "y+", "y-", "cw", "ccw")
NO_ROLE = -1  # role of a module a plan leaves at rest

# Tilt azimuth in the kinematic frame that drives along each world axis (authors' convention).
AXIS_AZIMUTH = {"x": math.radians(150.0), "y": math.radians(60.0)}
# World direction (+1 / -1 along the axis) that sigma in [0, pi] drives in our model, measured with
# the published fast sets (see oripixel_gym.core.published): near the top of the height cycle the tilt
# swings back, and the plate centre, which leans with the tilt, carries the object against the
# tilt azimuth (world +Y for the Y azimuth, world -X for the X azimuth).
POSITIVE_SIGMA_DRIVES = {"x": +1, "y": -1}


@dataclass(frozen=True)
class Role:
    """One CPG stream: modules in a role share group phase and tilt azimuth."""

    group: int  # 0: phase 0, 1: phase phi
    azimuth: float  # rad, kinematic frame


def direction_azimuth(axis: str, world_sign: int, sigma_sign: int) -> float:
    """Tilt azimuth that makes a CPG with sigma of ``sigma_sign`` drive ``world_sign`` along ``axis``."""
    base = AXIS_AZIMUTH[axis]
    flips = POSITIVE_SIGMA_DRIVES[axis] * sigma_sign != world_sign
    return base + math.pi if flips else base


class TranslationPlan:
    """Fig. 3(c): two checkerboard groups (phase 0 and phi) driving along one world axis."""

    def __init__(self, axis: str, world_sign: int):
        self.axis, self.world_sign = axis, world_sign
        self.sigma_sign = world_sign * POSITIVE_SIGMA_DRIVES[axis]
        azimuth = AXIS_AZIMUTH[axis]
        self.roles = (Role(0, azimuth), Role(1, azimuth))

    def assign_roles(self, grid_index: np.ndarray, module_xy: np.ndarray, object_xy: np.ndarray) -> np.ndarray:
        """Role of every module: 0 where ix + iy is even, 1 otherwise."""
        return grid_index.sum(axis=1) % 2


class RotationPlan:
    """Fig. 3(d): quadrants around the object drive tangentially, X pairs against Y pairs (phi = pi).

    Clockwise (seen from above): top-left +X, bottom-right -X (group 0), top-right -Y,
    bottom-left +Y (group 1). Counter-clockwise reverses every direction. Modules within a
    quarter pitch of the object's centre lines sit between quadrants and stay at rest.
    """

    sigma_sign = +1

    def __init__(self, sense: int, dead_band: float = GRID_PITCH / 4.0):
        self.sense, self.dead_band = sense, dead_band  # sense: -1 clockwise, +1 counter-clockwise
        cw = sense < 0
        s = 1 if cw else -1
        self.roles = (
            Role(0, direction_azimuth("x", +s, +1)),  # top-left
            Role(0, direction_azimuth("x", -s, +1)),  # bottom-right
            Role(1, direction_azimuth("y", -s, +1)),  # top-right
            Role(1, direction_azimuth("y", +s, +1)),  # bottom-left
        )

    def assign_roles(self, grid_index: np.ndarray, module_xy: np.ndarray, object_xy: np.ndarray) -> np.ndarray:
        """Role of every module by its quadrant around the object's centre; NO_ROLE on a centre line."""
        d = module_xy - object_xy
        right, up = d[:, 0] > 0.0, d[:, 1] > 0.0
        role = np.where(up, np.where(right, 2, 0), np.where(right, 1, 3))
        on_line = (np.abs(d[:, 0]) < self.dead_band) | (np.abs(d[:, 1]) < self.dead_band)
        return np.where(on_line, NO_ROLE, role)


class MotionPlan(Protocol):
    """How the modules share the CPG for one task."""

    roles: tuple[Role, ...]  # the CPG streams
    sigma_sign: int  # +1: sigma in [0, pi], -1: sigma in [pi, 2 pi]

    def assign_roles(self, grid_index: np.ndarray, module_xy: np.ndarray, object_xy: np.ndarray) -> np.ndarray:
        """Role index (M,) of every module (``NO_ROLE``: at rest) for an object centred at ``object_xy`` [m]."""


@dataclass(frozen=True)
class Task:
    """A task: its motion plan, sigma's interval and how its speed terms are measured.

    ``direction`` is the world unit vector of a translation task (None for rotation);
    ``rotation_sense`` is +1 counter-clockwise, -1 clockwise (seen from above), 0 for translation.
    """

    name: str
    plan: MotionPlan
    direction: np.ndarray | None
    rotation_sense: int

    @property
    def sigma_sign(self) -> int:
        return self.plan.sigma_sign

    @property
    def is_rotation(self) -> bool:
        return self.rotation_sense != 0


def make_task(name: str) -> Task:
    """The task called ``name`` (one of :data:`TASK_NAMES`)."""
    key = str(name).lower()
    if key not in TASK_NAMES:
        raise ValueError(f"task must be one of {TASK_NAMES}, got {name!r}")
    if key in ("cw", "ccw"):
        sense = -1 if key == "cw" else +1
        return Task(key, RotationPlan(sense), None, sense)
    axis, sign = key[0], (+1 if key[1] == "+" else -1)
    direction = np.zeros(2)
    direction["xy".index(axis)] = sign
    return Task(key, TranslationPlan(axis, sign), direction, 0)


def default_start_xy(task: Task, rows: int, cols: int, pitch: float) -> np.ndarray:
    """Start [m] at the centre of the side opposite the travel direction (one module in), or,
    for rotation, between the four modules nearest the surface centre."""
    centre = np.array([(cols - 1) * pitch / 2.0, (rows - 1) * pitch / 2.0])
    if task.is_rotation:
        return centre - pitch / 2.0 * (np.array([cols, rows]) % 2 == 1)
    margin = np.maximum(np.array([cols - 1, rows - 1]) / 2.0 - 1.0, 0.0) * pitch
    return centre - task.direction * margin


# --- any world direction (the closed-loop env, OriPixelGoal-v0) ---------------------------------
def _wrap(angle: float) -> float:
    """``angle`` [rad] wrapped into [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def axis_drive_angle(axis: str) -> float:
    """World angle [rad] of the direction a CPG with sigma in [0, pi] drives at ``AXIS_AZIMUTH[axis]``."""
    unit = 0.0 if axis == "x" else math.pi / 2.0
    return unit if POSITIVE_SIGMA_DRIVES[axis] > 0 else _wrap(unit + math.pi)


def world_direction_azimuth(angle: float, sigma_sign: int) -> float:
    """Tilt azimuth (kinematic frame) that drives the object towards the world angle ``angle`` [rad]
    with sigma of ``sigma_sign``: the four-axis rule of :func:`direction_azimuth`, turned.

    The kinematic frame is a fixed rotation of the world frame, so turning the commanded direction
    turns the tilt azimuth by the same angle. From the X entry of the rule: sigma in [0, pi] at
    ``AXIS_AZIMUTH["x"]`` drives :func:`axis_drive_angle` ``("x")``, hence
    ``azimuth = AXIS_AZIMUTH["x"] + (angle - axis_drive_angle("x"))``, plus pi for sigma in [pi, 2 pi].
    The Y entry follows from the same formula (``tests/test_goal_plan.py``). On the four axis
    directions (within 1e-9 rad) the value is exactly :func:`direction_azimuth`'s, so the plan
    reproduces :class:`TranslationPlan` bit for bit.
    """
    for axis in ("x", "y"):
        for world_sign in (+1, -1):
            axis_angle = (0.0 if axis == "x" else math.pi / 2.0) + (0.0 if world_sign > 0 else math.pi)
            if abs(_wrap(angle - axis_angle)) < 1e-9:
                return direction_azimuth(axis, world_sign, sigma_sign)
    flip = 0.0 if sigma_sign > 0 else math.pi
    return AXIS_AZIMUTH["x"] + _wrap(angle - axis_drive_angle("x") + flip)


class TwistPlan:
    """Translation towards any world direction blended with rotation about the object's centre.

    Every module pushes along its own world direction
    ``d_k = (1 - |rotation|) u(direction) + rotation t_k``, with ``u`` the commanded unit vector
    and ``t_k`` the counter-clockwise unit tangent at the module around the object's centre
    (``rotation`` in [-1, 1], +1 counter-clockwise); its tilt azimuth follows ``d_k`` by
    :func:`world_direction_azimuth`. Modules within ``dead_band`` of the centre get no tangent; a
    module whose ``|d_k|`` is below ``min_drive`` rests. Groups are the checkerboard of Fig. 3(c)
    (for rotation, the diagonal pairs of Fig. 3(d)). With ``rotation = 0`` the plan is
    :class:`TranslationPlan`'s (two roles, one azimuth) for any direction.

    The roles are fixed when the plan is made (``object_xy``: the object's centre then; the
    closed-loop env makes one plan per decision period); :meth:`assign_roles` gives every module
    the role of its group whose direction is nearest the module's direction for the object's
    centre at that instant.
    """

    def __init__(self, direction: float, rotation: float, sigma_sign: int, grid_index: np.ndarray,
                 module_xy: np.ndarray, object_xy: np.ndarray, dead_band: float = GRID_PITCH / 4.0,
                 min_drive: float = 0.2):
        self.direction, self.rotation = float(direction), float(np.clip(rotation, -1.0, 1.0))
        self.sigma_sign, self.dead_band, self.min_drive = int(sigma_sign), float(dead_band), float(min_drive)
        if self.rotation == 0.0:
            azimuth = world_direction_azimuth(self.direction, self.sigma_sign)
            self.roles = (Role(0, azimuth), Role(1, azimuth))
            self.role_angles = np.array([self.direction, self.direction])
            return
        groups = grid_index.sum(axis=1) % 2
        angles, drive = self.module_directions(module_xy, object_xy)
        keys = sorted({(int(g), round(float(a), 9)) for g, a, ok in zip(groups, angles, drive) if ok})
        self.roles = tuple(Role(g, world_direction_azimuth(a, self.sigma_sign)) for g, a in keys) or (
            Role(0, world_direction_azimuth(self.direction, self.sigma_sign)),)
        self.role_angles = np.array([a for _, a in keys] or [self.direction])

    def module_directions(self, module_xy: np.ndarray, object_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World angle (M,) [rad] of every module's push and whether it drives (``|d_k| >= min_drive``)."""
        r = np.asarray(module_xy, float) - np.asarray(object_xy, float)
        dist = np.hypot(r[:, 0], r[:, 1])
        tangent = np.stack([-r[:, 1], r[:, 0]], axis=1) / np.maximum(dist, 1e-12)[:, None]
        tangent[dist < self.dead_band] = 0.0
        u = np.array([math.cos(self.direction), math.sin(self.direction)])
        d = (1.0 - abs(self.rotation)) * u + self.rotation * tangent
        return np.arctan2(d[:, 1], d[:, 0]), np.hypot(d[:, 0], d[:, 1]) >= self.min_drive

    def assign_roles(self, grid_index: np.ndarray, module_xy: np.ndarray, object_xy: np.ndarray) -> np.ndarray:
        """Role of every module: its checkerboard group's role nearest its direction; NO_ROLE if it rests."""
        groups = grid_index.sum(axis=1) % 2
        if self.rotation == 0.0:
            return groups
        angles, drive = self.module_directions(module_xy, object_xy)
        role_group = np.array([r.group for r in self.roles])
        gap = np.abs(np.angle(np.exp(1j * (angles[:, None] - self.role_angles[None, :]))))
        gap = np.where(role_group[None, :] == groups[:, None], gap, np.inf)
        best = gap.argmin(axis=1)
        ok = drive & np.isfinite(gap[np.arange(len(best)), best])
        return np.where(ok, best, NO_ROLE)
