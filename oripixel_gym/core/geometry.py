"""Geometry shared by the simulator and the hardware: orientations, the module grid, heights.

Quaternions are (w, x, y, z) unit quaternions; angles in rad; lengths in m. Module ``k`` of a
``rows x cols`` grid sits at grid position (ix, iy) with ``k = rows * ix + iy`` (ix: column along
x, iy: row along y) and centre ``(ix, iy) * pitch``; its servos are ``3 k + leg``.
"""

from __future__ import annotations

import math

import numpy as np

from . import constants as C

LEGS_PER_MODULE = 3
B_JOINT_HEIGHT = C.SEAT_SIZE[2]  # m: B joints sit on top of the 40 mm seats
REST_HEIGHT = 2.0 * C.LINK_LENGTH * math.sin(C.SETTLE_LEG_ANGLE)  # m: H at the assembled rest pose


def top_plate_rest_z() -> float:
    """Height [m] of the top-plate's upper face above the floor at the rest pose."""
    return B_JOINT_HEIGHT + REST_HEIGHT + C.TOP_PLATE_SIZE[2]


# --- orientation ------------------------------------------------------------------------------
def quat_to_rpy(quat: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw [rad] (z-y-x convention) of (..., 4) unit quaternions (w, x, y, z)."""
    w, x, y, z = np.moveaxis(np.asarray(quat, float), -1, 0)
    roll = np.arctan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2.0 * (w * y - z * x), -1.0, 1.0))
    yaw = np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return np.stack([roll, pitch, yaw], axis=-1)


def yaw_of(quat: np.ndarray) -> float:
    """Yaw [rad] of one unit quaternion (w, x, y, z): :func:`quat_to_rpy`'s, in scalar arithmetic."""
    w, x, y, z = (float(v) for v in quat)
    return float(np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)))


def yaw_quat(yaw: float) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a rotation by ``yaw`` [rad] about z."""
    return np.array([math.cos(yaw / 2.0), 0.0, 0.0, math.sin(yaw / 2.0)])


def quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product ``a * b`` of two quaternions (w, x, y, z): rotation ``b`` then ``a``."""
    aw, ax, ay, az = np.asarray(a, float)
    bw, bx, by, bz = np.asarray(b, float)
    return np.array([aw * bw - ax * bx - ay * by - az * bz,
                     aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw])


def rotate_z(vec: np.ndarray, yaw: float) -> np.ndarray:
    """``vec`` (3,) rotated by ``yaw`` [rad] about z."""
    c, s = math.cos(yaw), math.sin(yaw)
    x, y, z = np.asarray(vec, float)
    return np.array([c * x - s * y, s * x + c * y, z])


# --- the module grid --------------------------------------------------------------------------
def module_index(ix: int, iy: int, rows: int) -> int:
    """Index k of the module at grid position (ix, iy)."""
    return rows * int(ix) + int(iy)


def module_position(k: int, rows: int) -> tuple[int, int]:
    """Grid position (ix, iy) of module ``k``."""
    ix, iy = divmod(int(k), rows)
    return ix, iy


def module_grid(rows: int, cols: int, pitch: float) -> tuple[np.ndarray, np.ndarray]:
    """Grid position (M, 2) as (ix, iy) and centre (M, 2) [m] of every module, in index order."""
    ix, iy = np.meshgrid(np.arange(cols), np.arange(rows), indexing="ij")
    index = np.stack([ix.ravel(), iy.ravel()], axis=1)
    return index, index * pitch


def surface_extent(rows: int, cols: int, pitch: float) -> np.ndarray:
    """Span (2,) [m] of the module centres along x and y (module 0 at the origin)."""
    return np.array([cols - 1, rows - 1], float) * pitch
