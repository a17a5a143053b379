"""Trajectory metrics of a trial and the paper's cost J (Eq. 4), one small function per term.

Metrics in SI: v [m/s], omega [rad/s], roll / pitch [rad], z [m]. J takes them in the trial's
``cost_units`` (:data:`~oripixel_gym.core.constants.COST_UNIT_SCALES`), converted here only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import constants as C
from .geometry import quat_to_rpy
from .tasks import Task

METRIC_NAMES = (
    "v", "speed", "omega", "max_roll", "max_pitch", "max_z", "z_std",
    "displacement_x", "displacement_y", "yaw_change",
)


def translation_speed(task: Task, displacement_xy: np.ndarray, duration: float) -> float:
    """v: net displacement along the task direction per second (translation tasks; signed, so a
    trial that goes the wrong way scores negative), or net planar distance per second (rotation
    tasks, where translation is penalised)."""
    if task.is_rotation:
        return float(np.linalg.norm(displacement_xy) / duration)
    return float(displacement_xy @ task.direction / duration)


def yaw_speed(task: Task, yaw_change: float, duration: float) -> float:
    """omega: yaw change in the commanded sense per second (rotation tasks), or its magnitude
    per second (translation tasks, where any turning is unwanted)."""
    if task.is_rotation:
        return float(task.rotation_sense * yaw_change / duration)
    return float(abs(yaw_change) / duration)


def tilt_term(max_roll: float, max_pitch: float) -> float:
    return max_roll + max_pitch


def cost_unit_scales(units: str) -> tuple[float, float]:
    """Factors from metres and from radians to J's length and angle units in ``units``."""
    if units not in C.COST_UNIT_SCALES:
        raise ValueError(f"cost_units must be one of {C.COST_UNITS}, got {units!r}")
    return C.COST_UNIT_SCALES[units]


def infeasible_cost(units: str) -> float:
    """J of a set that is not scored (CPG outside the IK workspace, or an unhealthy simulation), in
    ``units``: ``INFEASIBLE_COST`` scaled as v and max z are."""
    return C.INFEASIBLE_COST * cost_unit_scales(units)[0]


def cost_terms(metrics: dict, weights: tuple[float, float, float, float], units: str = "si") -> dict[str, float]:
    """The four weighted terms of Eq. 4, named after their weights, in ``units`` (si: v [m/s],
    omega [rad/s], tilt [rad], max z [m]; mm: mm/s and mm; mm-deg: mm/s, deg/s, deg, mm)."""
    alpha, beta, gamma, varsigma = weights
    length, angle = cost_unit_scales(units)
    return {
        "alpha_v": alpha * length * metrics["v"],
        "beta_omega": beta * angle * metrics["omega"],
        "gamma_tilt": gamma * angle * tilt_term(metrics["max_roll"], metrics["max_pitch"]),
        "varsigma_z": varsigma * length * metrics["max_z"],
    }


@dataclass(frozen=True)
class Trajectory:
    """Object pose sampled every physics step of a trial."""

    t: np.ndarray  # (T,) s since the trial started
    pos: np.ndarray  # (T, 3) m
    quat: np.ndarray  # (T, 4) (w, x, y, z)

    def as_dict(self) -> dict[str, np.ndarray]:
        return {"t": self.t, "pos": self.pos, "quat": self.quat}


def trajectory_metrics(
    task: Task, traj: Trajectory, start_pos: np.ndarray, start_quat: np.ndarray, duration: float
) -> dict[str, float]:
    """Every metric of :data:`METRIC_NAMES` for a ``duration`` [s] trial from ``start_pos``/``start_quat``."""
    rpy = quat_to_rpy(np.vstack([start_quat, traj.quat]))
    yaw = np.unwrap(rpy[:, 2])
    displacement = traj.pos[-1] - start_pos
    z_offset = traj.pos[:, 2] - start_pos[2]
    return {
        "v": translation_speed(task, displacement[:2], duration),
        "speed": float(np.linalg.norm(displacement[:2]) / duration),
        "omega": yaw_speed(task, yaw[-1] - yaw[0], duration),
        "max_roll": float(np.abs(rpy[:, 0]).max()),
        "max_pitch": float(np.abs(rpy[:, 1]).max()),
        "max_z": float(np.abs(z_offset).max()),
        "z_std": float(traj.pos[:, 2].std()),
        "displacement_x": float(displacement[0]),
        "displacement_y": float(displacement[1]),
        "yaw_change": float(yaw[-1] - yaw[0]),
    }
