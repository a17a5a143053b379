"""Objects the surface carries: the paper's Table II (:data:`OBJECTS`) and user boxes and cylinders.

Every object implements :class:`~.base.SurfaceObject` (one rigid body: :class:`~.base.RigidObject`)
in a file of its own: :class:`BoxObject`, :class:`CylinderObject`, :class:`ClothObject`,
:class:`HatObject`. To add one, write its class in a new file of this package (its dimensions,
footprint, MuJoCo geoms or :meth:`~.base.SurfaceObject.build`, and its simulator if it needs
another than the rigid one) and name it in :data:`OBJECT_TYPES`, so its dict reads back.
"""

from __future__ import annotations

from typing import Any

from .base import SurfaceObject
from .box import BoxObject
from .cloth import ClothObject
from .cylinder import CylinderObject
from .hat import HatObject
from .table2 import OBJECTS, POLO_SHIRT, TRILBY_HAT

# In the order a dict without "type" is recognised by its key field: a cloth also has a box's
# "size" and a cylinder's "radius".
OBJECT_TYPES: tuple[type[SurfaceObject], ...] = (ClothObject, HatObject, BoxObject, CylinderObject)
_BY_TYPE_NAME = {cls.type_name: cls for cls in OBJECT_TYPES}


def object_from_dict(description: dict[str, Any]) -> SurfaceObject:
    """The object of a dict: its :meth:`~.base.SurfaceObject.to_dict`, or its fields alone as
    ``dataclasses.asdict`` writes them (what ``EnvSpec.to_json`` stores), whose type is the first of
    :data:`OBJECT_TYPES` whose ``key_field`` they hold (``size`` a box, ``radius`` a cylinder, ...)."""
    kind = description.get("type", next((cls.type_name for cls in OBJECT_TYPES if cls.key_field in description), None))
    if kind not in _BY_TYPE_NAME:
        known = ", ".join(f"a {cls.type_name} (with {cls.key_field!r})" for cls in OBJECT_TYPES)
        raise ValueError(f"obj {description!r} is none of the object types: {known}")
    return _BY_TYPE_NAME[kind].from_dict(description)


def resolve_object(obj: str | SurfaceObject | dict) -> SurfaceObject:
    """An object from its Table II index (``"i"`` .. ``"vi"``), the object itself, or its dict
    (:func:`object_from_dict`; what an env spec's JSON round trip gives for a custom object)."""
    if isinstance(obj, SurfaceObject):
        return obj
    if isinstance(obj, str) and obj in OBJECTS:
        return OBJECTS[obj]
    if isinstance(obj, dict):
        return object_from_dict(obj)
    types = ", ".join(cls.__name__ for cls in OBJECT_TYPES)
    raise ValueError(f"obj must be one of {sorted(OBJECTS)}, a SurfaceObject ({types}) or its dict, got {obj!r}")


__all__ = ["OBJECTS", "OBJECT_TYPES", "POLO_SHIRT", "TRILBY_HAT", "BoxObject", "ClothObject", "CylinderObject",
           "HatObject", "SurfaceObject", "object_from_dict", "resolve_object"]
