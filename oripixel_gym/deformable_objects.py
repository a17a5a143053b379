"""The object types of Table II's deformable and irregular objects (v: cloth, vi: hat) and their
instances; the model, pose and simulator of a cloth are in :mod:`oripixel_gym.deformables`."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .objects import MAX_MASS, _check_lengths


@dataclass(frozen=True)
class ClothObject:
    """A rectangular cloth: ``size`` (x, y) [m], ``mass`` [kg], ``resolution`` vertices along x and y,
    Young's modulus ``young`` [Pa], ``thickness`` [m] of the shell, ``radius`` [m] of its collision
    skin, ``damping`` of the elasticity [s]."""

    size: tuple[float, float]
    mass: float
    resolution: tuple[int, int] = (9, 9)
    young: float = 5e5
    thickness: float = 1e-3
    radius: float = 0.003
    damping: float = 0.002
    name: str = "cloth"
    deformable = True  # class attribute, not a field

    def __post_init__(self):
        _check_lengths("size", self.size, 2)
        object.__setattr__(self, "size", tuple(float(v) for v in self.size))
        _check_lengths("mass", self.mass, 1, MAX_MASS, "kg")
        res = tuple(self.resolution) if np.ndim(self.resolution) else (self.resolution, self.resolution)
        if len(res) != 2 or not all(isinstance(n, (int, np.integer)) and 2 <= n <= 40 for n in res):
            raise ValueError(f"cloth resolution must be two integers in [2, 40], got {self.resolution!r}")
        object.__setattr__(self, "resolution", tuple(int(n) for n in res))
        _check_lengths("young", self.young, 1, 1e9, "Pa")
        _check_lengths("thickness", self.thickness, 1, 0.05)
        _check_lengths("radius", self.radius, 1, 0.05)
        if not (math.isfinite(self.damping) and 0.0 <= self.damping <= 1.0):
            raise ValueError(f"cloth damping must be in [0, 1] s, got {self.damping!r}")

    @property
    def footprint_xy(self) -> tuple[float, float]:
        return self.size

    @property
    def height(self) -> float:
        return 2.0 * self.radius

    @property
    def spacing(self) -> tuple[float, float]:
        return tuple(s / (n - 1) for s, n in zip(self.size, self.resolution))

    def scaled(self, scale_x: float, scale_y: float) -> "ClothObject":
        return replace(self, size=(self.size[0] * scale_x, self.size[1] * scale_y))

    def vertex_areas(self) -> np.ndarray:
        """Lumped area [m^2] of every vertex in flexcomp's order (x slowest), summing to the cloth's area."""
        wx = np.ones(self.resolution[0]); wx[[0, -1]] = 0.5
        wy = np.ones(self.resolution[1]); wy[[0, -1]] = 0.5
        sx, sy = self.spacing
        return (np.outer(wx, wy) * sx * sy).reshape(-1)


@dataclass(frozen=True)
class HatObject:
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

    def __post_init__(self):
        _check_lengths("brim_size", self.brim_size, 2)
        object.__setattr__(self, "brim_size", tuple(float(v) for v in self.brim_size))
        for n in ("crown_radius", "crown_height", "brim_thickness"):
            _check_lengths(n, getattr(self, n), 1)
        _check_lengths("mass", self.mass, 1, MAX_MASS, "kg")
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

    def covered_area(self, centre_xy, yaw, box_min, box_max):
        from .coverage import polygon_box_area, rectangle_corners
        return polygon_box_area(rectangle_corners(centre_xy, self.brim_size, yaw), box_min, box_max)

    def scaled(self, scale_x: float, scale_y: float) -> "HatObject":
        s = min(scale_x, scale_y)
        return replace(self, brim_size=(self.brim_size[0] * scale_x, self.brim_size[1] * scale_y),
                       crown_radius=self.crown_radius * s)


def is_deformable(obj) -> bool:
    return bool(getattr(obj, "deformable", False))


# Table II v and vi. The shirt is laid flat as a 400 x 400 mm cloth (9 x 9 vertices, 50 mm spacing;
# 11 x 11 costs about 1.7x as much per step). The trilby: its 270 x 250 mm oval brim as a rectangle
# of the same area and aspect (239 x 222 mm), 10 mm thick (thinner tunnels through the 4 mm plates in
# the 20 mm drop at 5 ms steps); crown 150 mm across and 100 mm high (straw: thin, so the mass is
# split evenly between brim and crown).
_BRIM_SCALE = math.sqrt(math.pi / 4.0)  # a rectangle of an ellipse's area, same aspect
POLO_SHIRT = ClothObject((0.400, 0.400), 0.280, name="polo shirt 400x400 (fabric)")
TRILBY_HAT = HatObject((0.270 * _BRIM_SCALE, 0.250 * _BRIM_SCALE), 0.075, 0.100, 0.055,
                       name="trilby hat 270x250 (straw)")
