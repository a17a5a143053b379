"""What every object the surface carries is: :class:`SurfaceObject`, and :class:`RigidObject` for one rigid body.

An object is a frozen dataclass of its dimensions [m] and ``mass`` [kg]. It answers what the
controller asks (its footprint and the area of it over each top plate), what context randomisation
asks (a copy with a scaled footprint), how it is written to and read from JSON, how it is built
into the MuJoCo model and which simulator runs it. MuJoCo and the simulators are imported inside
the methods that need them, so the hardware path, which imports the objects, never loads them.
"""

from __future__ import annotations

import dataclasses
from abc import ABC, abstractmethod
from typing import TYPE_CHECKING, Any, ClassVar, Protocol

import numpy as np

from .. import constants as C
from ..checks import checked_array
from ..geometry import top_plate_rest_z

if TYPE_CHECKING:
    import mujoco


class SurfaceContact(Protocol):
    """What building an object into the model reads of the surface's settings (a
    :class:`~oripixel_gym.core.config.SurfaceConfig` is one)."""

    friction: float  # sliding friction plate/object
    physics: str  # the physics preset's name


MAX_LENGTH = 5.0  # m, any object dimension
MAX_MASS = 100.0  # kg

# Contact bits of the MuJoCo model: the top plates touch the object and the floor, not each other; the
# object touches the plates and the floor; links, bases and decorations touch nothing.
PLATE_BITS = dict(contype=1, conaffinity=2)
OBJECT_BITS = dict(contype=2, conaffinity=1)
NO_COLLISION = dict(contype=0, conaffinity=0)


def check_lengths(name: str, values: Any, n: int, high: float = MAX_LENGTH, unit: str = "m") -> None:
    """``values``: ``n`` finite numbers in (0, high]; ``ValueError`` naming the field ``name`` otherwise."""
    what = f"{n} lengths" if n > 1 else "a number"
    checked_array(values, (n,), f"object {name} must be {what} in (0, {high:g}] {unit}, got {values!r}",
                  flatten=True, valid=lambda a: bool(np.all(a > 0.0) and np.all(a <= high)))


def object_contact(config: SurfaceContact) -> dict[str, Any]:
    """``add_geom`` arguments of a geom of the object that touches the plates (the plates' friction)."""
    return dict(condim=3, friction=[config.friction, C.TORSIONAL_FRICTION, C.ROLLING_FRICTION], **OBJECT_BITS)


class SurfaceObject(ABC):
    """An object on the surface. Subclasses are frozen dataclasses with at least ``mass`` and ``name``.

    Class attributes: ``type_name``, the ``"type"`` of its dict (:meth:`to_dict`); ``key_field``, the
    field that tells this type in a dict without ``"type"`` (what ``dataclasses.asdict`` writes, e.g.
    ``EnvSpec.to_json``); ``is_deformable``, True for an object that needs ``physics="fast"`` (a cloth).
    """

    type_name: ClassVar[str]
    key_field: ClassVar[str]
    is_deformable: ClassVar[bool] = False
    mass: float  # kg
    name: str

    @property
    @abstractmethod
    def footprint_xy(self) -> tuple[float, float]:
        """Extent (x, y) [m] of what rests on the plates, in the object's frame."""

    @property
    @abstractmethod
    def height(self) -> float:
        """Extent along z [m] as it lies on the plates."""

    @property
    @abstractmethod
    def spawn_z(self) -> float:
        """Height [m] of the object's origin when it is released above the rest-pose plates."""

    @abstractmethod
    def covered_area(self, centre_xy: np.ndarray, yaw: float, box_min: np.ndarray, box_max: np.ndarray) -> np.ndarray:
        """Area [m^2] of the footprint at ``centre_xy`` [m] turned by ``yaw`` [rad] inside each box (..., 2).

        The footprint is convex and lies within the ``footprint_xy`` rectangle about ``centre_xy``, and it
        turns rigidly about the centre with ``yaw`` (the activation relies on it:
        :class:`~oripixel_gym.core.controller.ContactActivation`)."""

    @abstractmethod
    def scaled(self, scale_x: float, scale_y: float) -> SurfaceObject:
        """The same object with its footprint scaled by these factors along x and y."""

    @abstractmethod
    def build(self, spec: mujoco.MjSpec, config: SurfaceContact) -> None:
        """Add the object to the surface's ``spec``, at the origin of x and y, ``spawn_z`` high."""

    # The simulator that runs this object, as "module:Class" (a SurfaceSimulator or a subclass); the
    # simulation layer resolves it, as Gymnasium resolves an env's entry point, so the core names the
    # simulator without importing it.
    simulator: ClassVar[str]

    def principal_inertia(self) -> np.ndarray:
        """Principal moments (3,) [kg m^2] about the centre, in the object geom's frame (boxes and cylinders)."""
        raise TypeError(f"{type(self).__name__} has no principal inertia of one solid geom")

    def write_geom_size(self, model: mujoco.MjModel, geom: int) -> None:
        """Write the size into geom ``geom`` of a model compiled with an object of this type (``geom_size``
        and its bounding box and sphere), as compiling would: context randomisation resizes in place."""
        raise TypeError(f"unsupported object type {type(self).__name__}")

    def to_dict(self) -> dict[str, Any]:
        """A JSON-friendly description: ``{"type": type_name, **fields}``."""
        return {"type": self.type_name, **dataclasses.asdict(self)}

    @classmethod
    def from_dict(cls, description: dict[str, Any]) -> SurfaceObject:
        """The object of :meth:`to_dict`'s dict, or of its fields alone (JSON lists for tuples are fine)."""
        fields = {k: v for k, v in description.items() if k != "type"}
        try:
            return cls(**fields)
        except TypeError as e:
            names = ", ".join(f.name for f in dataclasses.fields(cls))
            raise ValueError(f"obj {description!r} is not a {cls.type_name} ({names}): {e}") from None


class RigidObject(SurfaceObject):
    """An object that is one rigid body: a free joint, the geoms of :meth:`add_geoms` and the pose site
    and sensors the simulator reads (the body's origin is the object's centre)."""

    @property
    def spawn_z(self) -> float:
        """Height [m] of the centre when released ``DROP_HEIGHT`` above the rest-pose plates."""
        return top_plate_rest_z() + C.DROP_HEIGHT + self.height / 2.0

    @abstractmethod
    def add_geoms(self, body: mujoco.MjsBody, config: SurfaceContact) -> None:
        """Add the geoms to the object's ``body``; the one that touches the plates is named ``"object"``."""

    def build(self, spec: mujoco.MjSpec, config: SurfaceContact) -> None:
        import mujoco

        body = spec.worldbody.add_body(name="object", pos=[0.0, 0.0, self.spawn_z])
        body.add_freejoint(name="object_free")
        self.add_geoms(body, config)
        body.add_site(name="object_centre")
        for sensor_type in (mujoco.mjtSensor.mjSENS_FRAMEPOS, mujoco.mjtSensor.mjSENS_FRAMEQUAT):
            spec.add_sensor(type=sensor_type, objtype=mujoco.mjtObj.mjOBJ_SITE, objname="object_centre")

    simulator: ClassVar[str] = "oripixel_gym.sim.simulation:SurfaceSimulator"
