"""Objects the surface carries: the rigid objects of the paper's Table II and user boxes."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .coverage import disc_box_area, polygon_box_area, rectangle_corners

MAX_LENGTH = 5.0  # m, any object dimension
MAX_MASS = 100.0  # kg


def _check_lengths(name: str, values, n: int, high: float = MAX_LENGTH, unit: str = "m") -> None:
    """``values``: ``n`` finite numbers in (0, high]; ``ValueError`` naming ``name`` otherwise."""
    try:
        arr = np.asarray(values, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        arr = np.array([np.nan])
    if arr.shape != (n,) or not np.all(np.isfinite(arr)) or np.any(arr <= 0.0) or np.any(arr > high):
        what = f"{n} lengths" if n > 1 else "a number"
        raise ValueError(f"object {name} must be {what} in (0, {high:g}] {unit}, got {values!r}")


@dataclass(frozen=True)
class BoxObject:
    """A rigid box lying flat. ``size`` is the full (x, y, z) extent [m], ``mass`` in kg."""

    size: tuple[float, float, float]
    mass: float
    name: str = "box"

    def __post_init__(self):
        _check_lengths("size", self.size, 3)
        object.__setattr__(self, "size", tuple(float(v) for v in self.size))
        _check_lengths("mass", self.mass, 1, MAX_MASS, "kg")

    @property
    def footprint_xy(self) -> tuple[float, float]:
        return self.size[0], self.size[1]

    @property
    def height(self) -> float:
        return self.size[2]

    def covered_area(self, centre_xy: np.ndarray, yaw: float, box_min: np.ndarray, box_max: np.ndarray) -> np.ndarray:
        """Exact footprint area [m^2] inside each box (..., 2)."""
        return polygon_box_area(rectangle_corners(centre_xy, self.footprint_xy, yaw), box_min, box_max)


@dataclass(frozen=True)
class CylinderObject:
    """A rigid cylinder, standing upright (disc footprint) or lying with its axis along body x."""

    radius: float
    length: float
    mass: float
    upright: bool = False
    name: str = "cylinder"

    def __post_init__(self):
        _check_lengths("radius", self.radius, 1)
        _check_lengths("length", self.length, 1)
        _check_lengths("mass", self.mass, 1, MAX_MASS, "kg")

    @property
    def footprint_xy(self) -> tuple[float, float]:
        d = 2.0 * self.radius
        return (d, d) if self.upright else (self.length, d)

    @property
    def height(self) -> float:
        return self.length if self.upright else 2.0 * self.radius

    def covered_area(self, centre_xy: np.ndarray, yaw: float, box_min: np.ndarray, box_max: np.ndarray) -> np.ndarray:
        if self.upright:
            return disc_box_area(centre_xy, self.radius, box_min, box_max)
        return polygon_box_area(rectangle_corners(centre_xy, self.footprint_xy, yaw), box_min, box_max)


SurfaceObject = BoxObject | CylinderObject

# Table II's rigid objects. Thickness is not given for the plates; 10 mm as in the authors' model.
OBJECTS: dict[str, SurfaceObject] = {
    "i": BoxObject((0.300, 0.300, 0.010), 0.254, "acrylic plate 300x300"),
    "ii": BoxObject((0.200, 0.200, 0.010), 0.172, "wood plate 200x200"),
    "iii": CylinderObject(0.018, 0.140, 0.009, upright=False, name="foam cylinder 36x140"),
    "iv": BoxObject((1.000, 0.300, 0.010), 1.000, "acrylic plate 1000x300"),
}


def resolve_object(obj: str | SurfaceObject) -> SurfaceObject:
    """An object from its Table II index (``"i"`` .. ``"iv"``) or the object itself."""
    if isinstance(obj, (BoxObject, CylinderObject)):
        return obj
    if isinstance(obj, str) and obj in OBJECTS:
        return OBJECTS[obj]
    raise ValueError(f"obj must be one of {sorted(OBJECTS)} or a BoxObject/CylinderObject, got {obj!r}")
