"""A rigid hat shell (Table II vi, a trilby): a flat brim and a crown as one body."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from ..coverage import polygon_box_area, rectangle_corners
from .base import MAX_MASS, NO_COLLISION, RigidObject, SurfaceContact, check_lengths, object_contact

if TYPE_CHECKING:
    import mujoco



@dataclass(frozen=True)
class HatObject(RigidObject):
    """A rigid hat lying crown up: a flat brim (``brim_size`` (x, y) [m], ``brim_thickness``) and a
    crown cylinder (``crown_radius``, ``crown_height``) as one body of ``mass`` [kg], split by
    ``brim_mass_fraction``. The brim collides as a box (box-box contacts: a thin disc, a cylinder,
    tunnels through the 4 mm plates and throws a 55 g hat); its footprint is that rectangle."""

    brim_size: tuple[float, float]
    crown_radius: float
    crown_height: float
    mass: float
    brim_thickness: float = 0.010
    brim_mass_fraction: float = 0.5
    name: str = "hat"
    type_name = "hat"
    key_field = "brim_size"

    def __post_init__(self):
        check_lengths("brim_size", self.brim_size, 2)
        object.__setattr__(self, "brim_size", tuple(float(v) for v in self.brim_size))
        for n in ("crown_radius", "crown_height", "brim_thickness"):
            check_lengths(n, getattr(self, n), 1)
        check_lengths("mass", self.mass, 1, MAX_MASS, "kg")
        if 2.0 * self.crown_radius > min(self.brim_size):
            raise ValueError(f"hat crown_radius {self.crown_radius} does not fit on the brim {self.brim_size}")
        if not 0.0 < self.brim_mass_fraction < 1.0:
            raise ValueError(f"hat brim_mass_fraction must be in (0, 1), got {self.brim_mass_fraction!r}")

    @property
    def footprint_xy(self) -> tuple[float, float]:
        return self.brim_size

    @property
    def height(self) -> float:
        return self.brim_thickness + self.crown_height

    def covered_area(self, centre_xy: np.ndarray, yaw: float, box_min: np.ndarray, box_max: np.ndarray) -> np.ndarray:
        """Area [m^2] of the brim's rectangle inside each box (..., 2)."""
        return polygon_box_area(rectangle_corners(centre_xy, self.brim_size, yaw), box_min, box_max)

    def scaled(self, scale_x: float, scale_y: float) -> HatObject:
        """The brim scaled along x and y, the crown's radius by the smaller factor (so it stays on the brim)."""
        s = min(scale_x, scale_y)
        return replace(self, brim_size=(self.brim_size[0] * scale_x, self.brim_size[1] * scale_y),
                       crown_radius=self.crown_radius * s)

    def add_geoms(self, body: mujoco.MjsBody, config: SurfaceContact) -> None:
        """The brim (the geom that touches the plates) at the bottom, the crown on it; the body's origin
        (and pose site) is the hat's centre, ``height / 2`` above its bottom."""
        import mujoco

        common = dict(rgba=[0.85, 0.75, 0.45, 1.0], **object_contact(config))
        bottom = -self.height / 2.0
        body.add_geom(name="object", type=mujoco.mjtGeom.mjGEOM_BOX,
                      size=[self.brim_size[0] / 2, self.brim_size[1] / 2, self.brim_thickness / 2],
                      pos=[0, 0, bottom + self.brim_thickness / 2], mass=self.mass * self.brim_mass_fraction, **common)
        # the crown never touches the plates (it sits on the brim): mass and looks only
        body.add_geom(name="object_crown", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                      size=[self.crown_radius, self.crown_height / 2, 0],
                      pos=[0, 0, bottom + self.brim_thickness + self.crown_height / 2],
                      mass=self.mass * (1.0 - self.brim_mass_fraction), **{**common, **NO_COLLISION})
