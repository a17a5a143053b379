"""A rigid cylinder, upright or lying (Table II iii)."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from ..coverage import disc_box_area, polygon_box_area, rectangle_corners
from .base import MAX_MASS, RigidObject, SurfaceContact, check_lengths, object_contact

if TYPE_CHECKING:
    import mujoco



@dataclass(frozen=True)
class CylinderObject(RigidObject):
    """A rigid cylinder of ``radius`` and ``length`` [m], ``mass`` [kg], standing ``upright`` (disc
    footprint) or lying with its axis along body x."""

    radius: float
    length: float
    mass: float
    upright: bool = False
    name: str = "cylinder"
    type_name = "cylinder"
    key_field = "radius"

    def __post_init__(self):
        check_lengths("radius", self.radius, 1)
        check_lengths("length", self.length, 1)
        check_lengths("mass", self.mass, 1, MAX_MASS, "kg")

    @property
    def footprint_xy(self) -> tuple[float, float]:
        d = 2.0 * self.radius
        return (d, d) if self.upright else (self.length, d)

    @property
    def height(self) -> float:
        return self.length if self.upright else 2.0 * self.radius

    def covered_area(self, centre_xy: np.ndarray, yaw: float, box_min: np.ndarray, box_max: np.ndarray) -> np.ndarray:
        """Exact footprint area [m^2] inside each box (..., 2): a disc upright, a rectangle lying."""
        if self.upright:
            return disc_box_area(centre_xy, self.radius, box_min, box_max)
        return polygon_box_area(rectangle_corners(centre_xy, self.footprint_xy, yaw), box_min, box_max)

    def scaled(self, scale_x: float, scale_y: float) -> CylinderObject:
        """The footprint scaled: lying, the length by ``scale_x`` (the diameter, which is also the height,
        stays); upright, the radius by the mean of both factors (a disc stays a disc)."""
        if self.upright:
            return replace(self, radius=self.radius * (scale_x + scale_y) / 2.0)
        return replace(self, length=self.length * scale_x)

    def principal_inertia(self) -> np.ndarray:
        """Principal moments (3,) [kg m^2] about the centre, in the geom frame (axis along geom z)."""
        r, h = self.radius, self.length
        side = self.mass * (3.0 * r * r + h * h) / 12.0
        return np.array([side, side, self.mass * r * r / 2.0])

    def add_geoms(self, body: mujoco.MjsBody, config: SurfaceContact) -> None:
        """One cylinder geom, its axis (geom z) turned onto body x unless upright."""
        import mujoco

        quat = [1.0, 0.0, 0.0, 0.0] if self.upright else [math.cos(math.pi / 4), 0.0, math.sin(math.pi / 4), 0.0]
        body.add_geom(name="object", type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[self.radius, self.length / 2, 0],
                      quat=quat, mass=self.mass, rgba=[0.3, 0.6, 0.9, 0.9], **object_contact(config))

    def write_geom_size(self, model: mujoco.MjModel, geom: int) -> None:
        import mujoco

        if model.geom_type[geom] != mujoco.mjtGeom.mjGEOM_CYLINDER:
            raise ValueError("the model's object is not a cylinder")
        r, half_length = self.radius, self.length / 2.0
        model.geom_size[geom, :2] = [r, half_length]
        model.geom_aabb[geom, 3:] = [r, r, half_length]
        model.geom_rbound[geom] = math.hypot(r, half_length)
