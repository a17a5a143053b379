"""Objects the surface carries: the rigid objects of the paper's Table II and user boxes."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace
from typing import Any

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

    def scaled(self, scale_x: float, scale_y: float) -> "BoxObject":
        """The same box with its footprint scaled along x and y (height unchanged)."""
        return replace(self, size=(self.size[0] * scale_x, self.size[1] * scale_y, self.size[2]))

    def principal_inertia(self) -> np.ndarray:
        """Principal moments (3,) [kg m^2] about the centre, in the geom frame (solid box)."""
        x, y, z = self.size
        return self.mass / 12.0 * np.array([y * y + z * z, x * x + z * z, x * x + y * y])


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

    def scaled(self, scale_x: float, scale_y: float) -> "CylinderObject":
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


# --- deformable and irregular objects (Table II v and vi) ------------------------------------------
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


SurfaceObject = BoxObject | CylinderObject

# Table II's rigid objects. Thickness is not given for the plates; 10 mm as in the authors' model.
OBJECTS: dict[str, SurfaceObject] = {
    "i": BoxObject((0.300, 0.300, 0.010), 0.254, "acrylic plate 300x300"),
    "ii": BoxObject((0.200, 0.200, 0.010), 0.172, "wood plate 200x200"),
    "iii": CylinderObject(0.018, 0.140, 0.009, upright=False, name="foam cylinder 36x140"),
    "iv": BoxObject((1.000, 0.300, 0.010), 1.000, "acrylic plate 1000x300"),
}
# Table II's deformable and irregular objects: v, a polo shirt laid flat as a cloth (needs
# physics="fast"; model, pose and simulator in oripixel_gym.sim.deformables), vi, a trilby hat as a rigid shell.
OBJECTS["v"] = POLO_SHIRT
OBJECTS["vi"] = TRILBY_HAT


def object_to_dict(obj: SurfaceObject) -> dict[str, Any]:
    """A JSON-friendly description of ``obj`` that :func:`resolve_object` turns back into it."""
    if isinstance(obj, (ClothObject, HatObject)):
        return {"type": "cloth" if isinstance(obj, ClothObject) else "hat", **asdict(obj)}
    return {"type": "box" if isinstance(obj, BoxObject) else "cylinder", **asdict(obj)}


def object_from_dict(description: dict[str, Any]) -> SurfaceObject:
    """The object of a dict: :func:`object_to_dict`'s, or a dataclass's fields as ``dataclasses.asdict``
    writes them (what ``EnvSpec.to_json`` stores): ``size`` means a box, ``radius`` a cylinder."""
    fields_ = {k: v for k, v in description.items() if k != "type"}
    kind = description.get("type", "cloth" if "resolution" in fields_ else "hat" if "brim_size" in fields_
                           else "box" if "size" in fields_ else "cylinder" if "radius" in fields_ else None)
    if kind in ("cloth", "hat"):
        cls = ClothObject if kind == "cloth" else HatObject
        for name in ("resolution", "brim_size", "size"):  # JSON gives lists
            if name in fields_:
                fields_[name] = tuple(fields_[name])
        try:
            return cls(**fields_)
        except TypeError as e:
            raise ValueError(f"obj {description!r} is not a {kind}: {e}") from None
    try:
        if kind == "box":
            return BoxObject(**fields_)
        if kind == "cylinder":
            return CylinderObject(**fields_)
    except TypeError as e:
        raise ValueError(f"obj {description!r} is not a box (size, mass, name) or cylinder "
                         f"(radius, length, mass, upright, name): {e}") from None
    raise ValueError(f"obj {description!r} is neither a box (with 'size') nor a cylinder (with 'radius')")


def resolve_object(obj: str | SurfaceObject | dict) -> SurfaceObject:
    """An object from its Table II index (``"i"`` .. ``"iv"``), the object itself, or its dict
    (:func:`object_to_dict`; what an env spec's JSON round trip gives for a custom object)."""
    if isinstance(obj, (BoxObject, CylinderObject, ClothObject, HatObject)):
        return obj
    if isinstance(obj, str) and obj in OBJECTS:
        return OBJECTS[obj]
    if isinstance(obj, dict):
        return object_from_dict(obj)
    raise ValueError(f"obj must be one of {sorted(OBJECTS)} or a BoxObject/CylinderObject, got {obj!r}")
