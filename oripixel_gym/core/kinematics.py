"""Inverse kinematics of the 3-DoF Canfield module (paper Eq. 1), vectorised over any batch shape.

Conventions
-----------
* ``height`` H [m]: height of the top-plate joint centre O_R above the base joint centre O_B.
* ``inclination`` psi [rad]: tilt of the top plate's normal from the vertical.
* ``azimuth`` delta [rad]: direction the normal tilts towards, in the module's kinematic frame
  (the world frame turned by :data:`~oripixel_gym.core.constants.IK_FRAME_YAW` about z).
* Leg angle theta [rad]: elevation of the lower link above the horizontal, pointing away from the
  module centre; this is the angle of the B joint and of its servo in the simulation.

Of the two roots of Eq. 1 the first one whose angle lies inside the workspace limits
(1 deg, 89 deg) is taken; a pose where no root does is outside the workspace.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .constants import (
    IK_LEG_AZIMUTHS,
    JOINT_RADIUS,
    LEG_ANGLE_MAX,
    LEG_ANGLE_MIN,
    LINK_LENGTH,
    SERVO_CALIBRATION_IK_DEG,
    SERVO_CALIBRATION_SERVO_DEG,
)


def canfield_ik(
    height: np.ndarray | float,
    inclination: np.ndarray | float,
    azimuth: np.ndarray | float,
    r: float = JOINT_RADIUS,
    l: float = LINK_LENGTH,
) -> tuple[np.ndarray, np.ndarray]:
    """Leg angles for top-plate poses.

    Args:
        height: H [m], any shape broadcastable with the others.
        inclination: psi [rad].
        azimuth: delta [rad] in the kinematic frame.
        r: joint circle radius [m].
        l: link length [m].

    Returns:
        ``(theta, feasible)``: ``theta`` of shape ``broadcast_shape + (3,)`` in rad (NaN where no
        root lies inside the workspace) and the boolean ``feasible`` of shape ``broadcast_shape``,
        true where all three legs have a root inside the workspace.
    """
    h, psi, delta = np.broadcast_arrays(
        np.asarray(height, float), np.asarray(inclination, float), np.asarray(azimuth, float)
    )
    h, psi, delta = h[..., None], psi[..., None], delta[..., None]
    leg_azimuth = np.asarray(IK_LEG_AZIMUTHS)
    half_psi = psi / 2.0
    r0 = h / np.sin(np.pi / 2.0 - half_psi)
    k = np.sin(half_psi) * np.cos(delta - leg_azimuth)
    a = (r - l) * k - r0 / 2.0
    b = np.broadcast_to(2.0 * l * np.cos(half_psi), a.shape)
    c = (r + l) * k - r0 / 2.0
    disc = b * b - 4.0 * a * c
    with np.errstate(invalid="ignore", divide="ignore"):
        sqrt_disc = np.sqrt(disc)
        roots = np.stack([(-b + sqrt_disc) / (2.0 * a), (-b - sqrt_disc) / (2.0 * a)])
        angles = 2.0 * np.arctan(roots)
    inside = (angles > LEG_ANGLE_MIN) & (angles < LEG_ANGLE_MAX) & (h > 0.0)
    theta = np.where(inside[0], angles[0], np.where(inside[1], angles[1], np.nan))
    return theta, ~np.isnan(theta).any(axis=-1)


def canfield_fk_top_pose(
    height: np.ndarray | float, inclination: np.ndarray | float, azimuth: np.ndarray | float
) -> tuple[np.ndarray, np.ndarray]:
    """Top-plate centre O_R and unit normal of the symmetric Canfield pose, in the kinematic frame.

    The top plate of a Canfield joint is the mirror image of the base through the mid-plane,
    whose normal is tilted by psi / 2 towards delta; O_R lies at distance r0 = H / cos(psi / 2)
    from O_B along that normal.
    """
    h, psi, delta = np.broadcast_arrays(
        np.asarray(height, float), np.asarray(inclination, float), np.asarray(azimuth, float)
    )
    half = psi / 2.0
    mid_normal = np.stack(
        [np.sin(half) * np.cos(delta), np.sin(half) * np.sin(delta), np.cos(half)], axis=-1
    )
    centre = (h / np.cos(half))[..., None] * mid_normal
    up = np.array([0.0, 0.0, 1.0])
    normal = 2.0 * np.cos(half)[..., None] * mid_normal - up
    return centre, normal


def knee_positions(theta: np.ndarray, r: float = JOINT_RADIUS, l: float = LINK_LENGTH) -> np.ndarray:
    """Ball-joint (M) positions [m] relative to O_B for leg angles ``theta`` of shape (..., 3)."""
    azimuth = np.asarray(IK_LEG_AZIMUTHS)
    radial = r + l * np.cos(theta)
    return np.stack(
        [radial * np.cos(azimuth), radial * np.sin(azimuth), l * np.sin(theta)], axis=-1
    )


def servo_calibration_deg(theta: np.ndarray | float) -> np.ndarray:
    """Prototype servo angle [deg] for an IK leg angle ``theta`` [rad]: [0, 90] deg -> [6, 60] deg."""
    ik_lo, ik_hi = SERVO_CALIBRATION_IK_DEG
    sv_lo, sv_hi = SERVO_CALIBRATION_SERVO_DEG
    return sv_lo + (np.degrees(theta) - ik_lo) * (sv_hi - sv_lo) / (ik_hi - ik_lo)


def servo_calibration_inverse(servo_deg: np.ndarray | float) -> np.ndarray:
    """IK leg angle [rad] for a prototype servo angle [deg]; inverse of :func:`servo_calibration_deg`."""
    ik_lo, ik_hi = SERVO_CALIBRATION_IK_DEG
    sv_lo, sv_hi = SERVO_CALIBRATION_SERVO_DEG
    return np.radians(ik_lo + (np.asarray(servo_deg, float) - sv_lo) * (ik_hi - ik_lo) / (sv_hi - sv_lo))


@dataclass(frozen=True)
class WorkspaceMap:
    """Reachable (psi, delta) region of one module per height band (paper Fig. 2b)."""

    height_bands: tuple[tuple[float, float], ...]  # m
    inclination: np.ndarray  # (n_psi,) rad
    azimuth: np.ndarray  # (n_delta,) rad, kinematic frame
    reachable: np.ndarray  # (n_bands, n_psi, n_delta) bool: feasible at every height of the band

    def max_inclination(self) -> np.ndarray:
        """Largest reachable psi [rad] per band and azimuth, shape (n_bands, n_delta)."""
        psi = np.where(self.reachable, self.inclination[None, :, None], 0.0)
        return psi.max(axis=1)

    def save_plot(self, path: str | Path) -> Path:
        """Polar plot of the reachable region of every band, written to ``path`` (PNG)."""
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(subplot_kw={"projection": "polar"}, figsize=(5, 5))
        max_psi = np.degrees(self.max_inclination())
        for (lo, hi), row in zip(self.height_bands, max_psi):
            theta = np.append(self.azimuth, self.azimuth[0] + 2 * np.pi)
            ax.fill(theta, np.append(row, row[0]), alpha=0.3, label=f"H in [{lo*1e3:.0f}, {hi*1e3:.0f}] mm")
        ax.set_title("Canfield workspace: max inclination psi [deg] per azimuth")
        ax.legend(loc="lower left", fontsize=8)
        path = Path(path)
        fig.savefig(path, dpi=120, bbox_inches="tight")
        plt.close(fig)
        return path


def workspace_map(
    height_bands: tuple[tuple[float, float], ...] = ((0.010, 0.025), (0.025, 0.040), (0.040, 0.055)),
    n_inclination: int = 91,
    n_azimuth: int = 120,
    n_heights: int = 16,
    max_inclination: float = np.radians(90.0),
) -> WorkspaceMap:
    """Workspace of one module: for each height band, the (psi, delta) reachable at every height."""
    psi = np.linspace(0.0, max_inclination, n_inclination)
    delta = np.linspace(0.0, 2.0 * np.pi, n_azimuth, endpoint=False)
    reachable = []
    for lo, hi in height_bands:
        heights = np.linspace(lo, hi, n_heights)
        _, ok = canfield_ik(heights[:, None, None], psi[None, :, None], delta[None, None, :])
        reachable.append(ok.all(axis=0))
    return WorkspaceMap(tuple(height_bands), psi, delta, np.stack(reachable))
