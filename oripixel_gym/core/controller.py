"""The control framework of the paper (Fig. 4a), shared by the simulator and the real robot.

For one CPG parameter set and task, :class:`CPGController` answers two questions:

* which modules are active and in which role, given the object's pose
  (:meth:`CPGController.module_roles`: contact ratio >= epsilon, :class:`ContactActivation`; role
  from the motion plan);
* what every servo should be at, given instants and those sources
  (:meth:`CPGController.role_targets` then :func:`module_targets`), by IK of the CPG.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import constants as C
from .config import SurfaceConfig
from .coverage import module_plate_boxes
from .cpg import CPGParams, role_leg_angles
from .geometry import module_grid
from .objects import SurfaceObject
from .tasks import NO_ROLE, Task

REST = NO_ROLE  # role index of a module that is not driven by the CPG


@dataclass(frozen=True)
class SurfaceLayout:
    """Where the modules are: grid index (M, 2) as (ix, iy), centres (M, 2) [m], top-plate squares."""

    grid_index: np.ndarray
    module_xy: np.ndarray
    plate_min: np.ndarray
    plate_max: np.ndarray

    @classmethod
    def from_config(cls, config: SurfaceConfig) -> "SurfaceLayout":
        index, xy = module_grid(config.rows, config.cols, config.pitch)
        lo, hi = module_plate_boxes(xy)
        return cls(index, xy, lo, hi)

    @property
    def n_modules(self) -> int:
        return len(self.module_xy)

    @property
    def plate_area(self) -> float:
        return float(np.prod(self.plate_max[0] - self.plate_min[0]))

    def contact_ratio(self, obj: SurfaceObject, centre_xy: np.ndarray, yaw: float) -> np.ndarray:
        """Fraction (M,) of every top-plate square covered by the object's footprint."""
        return obj.covered_area(centre_xy, yaw, self.plate_min, self.plate_max) / self.plate_area

    def ratio_free_move(self, margin: float) -> float:
        """How far [m] every point of a convex footprint may move while no plate's contact ratio
        changes by ``margin`` or more.

        A footprint P moved to P' with no point moving more than m lies within m of P, so the area
        it gains in a plate (a x b) lies within m outside Q = P cut by the plate grown by m; by
        Steiner's formula and perimeter(Q) <= 2 (a + b) + 2 pi m that is at most
        2 (a + b) m + 3 pi m^2 (and as much for the area lost). Returns the m where that is ``margin`` a b.
        """
        a, b = self.plate_max[0] - self.plate_min[0]
        half_perimeter, area = float(a + b), float(a * b)
        return (math.sqrt(4.0 * half_perimeter ** 2 + 12.0 * math.pi * area * max(margin, 0.0))
                - 2.0 * half_perimeter) / (6.0 * math.pi)


class ContactActivation:
    """Which modules the object's footprint covers by at least ``epsilon`` (the contact-ratio rule),
    exactly, with the ratios computed only where the answer can have changed.

    After each computation at a pose it keeps how far the footprint may move from there before any
    plate's ratio can reach ``epsilon`` (:meth:`SurfaceLayout.ratio_free_move` of the closest ratio);
    a pose whose footprint moved less (centre shift plus ``reach`` times the turn) has the same
    activation. It relies on the footprint being convex, rigid and within ``footprint_xy`` about the
    centre (:meth:`~oripixel_gym.core.objects.base.SurfaceObject.covered_area`).
    """

    ROUNDING = 1e-9  # ratio, more than the ratios' rounding errors: a ratio this close to epsilon is recomputed

    def __init__(self, layout: SurfaceLayout, obj: SurfaceObject, epsilon: float):
        self.layout, self.obj, self.epsilon = layout, obj, float(epsilon)
        self.reach = math.hypot(*obj.footprint_xy) / 2.0  # m, the farthest a footprint point is from the centre
        self._pose: tuple[float, float, float] | None = None  # x, y [m], yaw [rad] of the last computation
        self._active = np.zeros(layout.n_modules, bool)
        self._free_move = 0.0  # m

    def __call__(self, centre_xy: np.ndarray, yaw: float) -> np.ndarray:
        """Active (M,) bool for the object at ``centre_xy`` [m] turned by ``yaw`` [rad] (do not modify)."""
        if self._pose is not None:
            x, y, turned = self._pose
            move = (math.hypot(centre_xy[0] - x, centre_xy[1] - y)
                    + self.reach * abs(math.remainder(yaw - turned, 2.0 * math.pi)))
            if move < self._free_move:
                return self._active
        ratio = self.layout.contact_ratio(self.obj, centre_xy, yaw)
        self._active = ratio >= self.epsilon
        self._pose = (float(centre_xy[0]), float(centre_xy[1]), float(yaw))
        self._free_move = self.layout.ratio_free_move(float(np.abs(ratio - self.epsilon).min()) - self.ROUNDING)
        return self._active


class CPGController:
    """Activation, roles and servo targets of one CPG parameter set on one surface."""

    def __init__(self, params: np.ndarray, task: Task, layout: SurfaceLayout, obj: SurfaceObject):
        self.params, self.task, self.layout, self.obj = np.asarray(params, float), task, layout, obj
        self.epsilon = CPGParams.from_vector(params).epsilon
        self.activation = ContactActivation(layout, obj, self.epsilon)

    def module_roles(self, centre_xy: np.ndarray, yaw: float) -> np.ndarray:
        """Role index (M,) of every module, :data:`REST` where the module is inactive."""
        active = self.activation(centre_xy, yaw)
        role = self.task.plan.assign_roles(self.layout.grid_index, self.layout.module_xy, centre_xy)
        return np.where(active, role, REST)

    def role_targets(self, t: np.ndarray) -> np.ndarray:
        """Leg angles [rad] of every role at instants ``t`` [s]: (len(t), n_roles, 3)."""
        targets, _ = role_leg_angles(self.params, self.task.plan.roles, np.asarray(t, float))
        return targets


def module_targets(role_targets: np.ndarray, roles: np.ndarray) -> np.ndarray:
    """Leg angles (T, M, 3) [rad] of every module: its role's targets, or retracted at rest."""
    out = role_targets[:, np.maximum(roles, 0), :]
    out[:, roles == REST, :] = C.RETRACTED_LEG_ANGLE
    return out
