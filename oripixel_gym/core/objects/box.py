"""A rigid box lying flat (Table II i, ii, iv and user boxes)."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from ..coverage import polygon_box_area, rectangle_corners
from .base import MAX_MASS, RigidObject, SurfaceContact, check_lengths, object_contact

if TYPE_CHECKING:
    import mujoco



@dataclass(frozen=True)
class BoxObject(RigidObject):
    """A rigid box lying flat. ``size`` is the full (x, y, z) extent [m], ``mass`` in kg."""

    size: tuple[float, float, float]
    mass: float
    name: str = "box"
    type_name = "box"
    key_field = "size"

    def __post_init__(self):
        check_lengths("size", self.size, 3)
        object.__setattr__(self, "size", tuple(float(v) for v in self.size))
        check_lengths("mass", self.mass, 1, MAX_MASS, "kg")

    @property
    def footprint_xy(self) -> tuple[float, float]:
        return self.size[0], self.size[1]

    @property
    def height(self) -> float:
        return self.size[2]

    def covered_area(self, centre_xy: np.ndarray, yaw: float, box_min: np.ndarray, box_max: np.ndarray) -> np.ndarray:
        """Exact footprint area [m^2] inside each box (..., 2)."""
        return polygon_box_area(rectangle_corners(centre_xy, self.footprint_xy, yaw), box_min, box_max)

    def scaled(self, scale_x: float, scale_y: float) -> BoxObject:
        """The same box with its footprint scaled along x and y (height unchanged)."""
        return replace(self, size=(self.size[0] * scale_x, self.size[1] * scale_y, self.size[2]))

    def principal_inertia(self) -> np.ndarray:
        """Principal moments (3,) [kg m^2] about the centre, in the geom frame (solid box)."""
        x, y, z = self.size
        return self.mass / 12.0 * np.array([y * y + z * z, x * x + z * z, x * x + y * y])

    def add_geoms(self, body: mujoco.MjsBody, config: SurfaceContact) -> None:
        import mujoco

        body.add_geom(name="object", type=mujoco.mjtGeom.mjGEOM_BOX, size=np.array(self.size) / 2, mass=self.mass,
                      rgba=[0.3, 0.6, 0.9, 0.9], **object_contact(config))

    def write_geom_size(self, model: mujoco.MjModel, geom: int) -> None:
        import mujoco

        if model.geom_type[geom] != mujoco.mjtGeom.mjGEOM_BOX:
            raise ValueError("the model's object is not a box")
        half = np.asarray(self.size, float) / 2.0
        model.geom_size[geom] = half
        model.geom_aabb[geom, 3:] = half
        model.geom_rbound[geom] = float(np.linalg.norm(half))
