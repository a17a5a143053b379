"""The control framework of the paper (Fig. 4a), shared by the simulator and the real robot.

For one CPG parameter set and task, :class:`CPGController` answers two questions:

* which modules are active and in which role, given the object's pose
  (:meth:`CPGController.module_roles`: contact ratio >= epsilon, role from the motion plan);
* what every servo should be at, given instants and those sources
  (:meth:`CPGController.role_targets` then :func:`module_targets`), by IK of the CPG.
"""

from __future__ import annotations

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


class CPGController:
    """Activation, roles and servo targets of one CPG parameter set on one surface."""

    def __init__(self, params: np.ndarray, task: Task, layout: SurfaceLayout, obj: SurfaceObject):
        self.params, self.task, self.layout, self.obj = np.asarray(params, float), task, layout, obj
        self.epsilon = CPGParams.from_vector(params).epsilon

    def module_roles(self, centre_xy: np.ndarray, yaw: float) -> np.ndarray:
        """Role index (M,) of every module, :data:`REST` where the module is inactive."""
        active = self.layout.contact_ratio(self.obj, centre_xy, yaw) >= self.epsilon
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
