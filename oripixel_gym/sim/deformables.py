"""The simulator of a cloth (Table II v, :class:`~oripixel_gym.core.objects.cloth.ClothObject`).

What "the object's pose" means for a cloth (:func:`cloth_pose`): its position is the centroid of
its vertices, its orientation the rotation of the best-fit (Kabsch, least-squares) frame that maps
the flat rest grid onto the current vertices. Every metric of :mod:`oripixel_gym.core.metrics`
(displacement, yaw change, roll / pitch, z) is computed from that pose. Module activation uses
the cloth's actual footprint (:func:`cloth_contact_ratio`): every vertex carries its share of the
cloth's area (lumped: a quarter cell at a corner, half at an edge, one cell inside) and a plate's
contact ratio is the area of the vertices above its top-plate square, over the square's area
(clipped to 1). Health: the bounds of :mod:`oripixel_gym.sim.health`, with the settle bounds adapted
(:data:`CLOTH_LIMITS`): a cloth dropped on the plates sags into the 20 mm gaps and over the edges,
so its centroid settles lower than a rigid plate's and may drift a little.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from ..core.controller import REST
from ..core.geometry import B_JOINT_HEIGHT
from ..core.objects.cloth import CLOTH_FLEX
from .health import HealthLimits
from .simulation import SurfaceSimulator

# Settle bounds for a cloth (HealthLimits' others unchanged): the centroid of a draped cloth sits up
# to a few mm below the plate tops and the drop may spread it a little.
CLOTH_LIMITS = HealthLimits(settle_xy_tolerance=0.02, settle_z_tolerance=0.02, settle_yaw_tolerance=0.1,
                            max_penetration=0.01)


# --- pose and footprint ----------------------------------------------------------------------------
def kabsch_quat(rest: np.ndarray, current: np.ndarray) -> np.ndarray:
    """Quaternion (w, x, y, z) of the rotation that best maps centred ``rest`` (N, 3) onto centred ``current``."""
    h = rest.T @ current
    u, _, vt = np.linalg.svd(h)
    dsign = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    rot = vt.T @ np.diag([1.0, 1.0, dsign]) @ u.T
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, rot.reshape(-1))
    return quat


def cloth_pose(rest_centred: np.ndarray, vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Centroid (3,) [m] of the vertices and the quaternion of their best-fit frame (Kabsch)."""
    centre = vertices.mean(axis=0)
    return centre, kabsch_quat(rest_centred, vertices - centre)


def cloth_contact_ratio(vertices: np.ndarray, areas: np.ndarray, plate_min: np.ndarray, plate_max: np.ndarray,
                        plate_area: float) -> np.ndarray:
    """Contact ratio (M,) of every plate: the lumped area of the vertices above its square (vertices
    that fell below the B joints count nowhere), over the square's area, at most 1."""
    xy = vertices[:, :2]
    up = vertices[:, 2] > B_JOINT_HEIGHT
    inside = ((xy[None] >= plate_min[:, None]) & (xy[None] <= plate_max[:, None])).all(axis=2) & up[None]
    return np.minimum(inside @ areas / plate_area, 1.0)


# --- simulator --------------------------------------------------------------------------------------

class ClothSimulator(SurfaceSimulator):
    """:class:`~oripixel_gym.sim.simulation.SurfaceSimulator` for a cloth: pose from the vertices
    (:func:`cloth_pose`), activation from their footprint (:func:`cloth_contact_ratio`), the
    cloth's settle bounds (:data:`CLOTH_LIMITS`)."""

    health_limits = CLOTH_LIMITS

    def __init__(self, config, obj, *, _model=None, _settle_cache=None):
        super().__init__(config, obj, _model=_model, _settle_cache=_settle_cache)
        m = self.model
        flex = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_FLEX, CLOTH_FLEX)
        bodies = m.flex_vertbodyid[m.flex_vertadr[flex]:m.flex_vertadr[flex] + m.flex_vertnum[flex]]
        self._rest = m.body_pos[bodies].copy()  # vertex body positions = rest vertices (qpos 0)
        self._rest_centred = self._rest - self._rest.mean(axis=0)
        self._vq = np.concatenate([m.jnt_qposadr[m.body_jntadr[b]] + np.arange(3) for b in bodies])
        self._areas = obj.vertex_areas()

    def vertices(self) -> np.ndarray:
        return self._rest + self.data.qpos[self._vq].reshape(-1, 3)

    def object_pose(self):
        return cloth_pose(self._rest_centred, self.vertices())

    records_qpos = True

    def _stepped_poses(self, sensordata, qpos):
        poses = [cloth_pose(self._rest_centred, self._rest + q[self._vq].reshape(-1, 3)) for q in qpos]
        return np.array([p for p, _ in poses]).reshape(-1, 3), np.array([r for _, r in poses]).reshape(-1, 4)

    def contact_ratio(self) -> np.ndarray:
        lay = self.layout
        return cloth_contact_ratio(self.vertices(), self._areas, lay.plate_min, lay.plate_max, lay.plate_area)

    def _place_object(self, start_xy, start_yaw) -> None:
        c, s = math.cos(start_yaw), math.sin(start_yaw)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        target = self._rest_centred @ rot.T + [start_xy[0], start_xy[1], self._rest[:, 2].mean()]
        self.data.qpos[self._vq] = (target - self._rest).reshape(-1)

    def module_roles(self, controller, settings, centre, quat) -> np.ndarray:
        lay = self.layout
        active = self.contact_ratio() >= controller.epsilon
        role = settings.task.plan.assign_roles(lay.grid_index, lay.module_xy, centre[:2])
        return np.where(active, role, REST)

