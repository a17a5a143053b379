"""Plain JSON types of anything an env's ``info`` holds."""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from .objects import SurfaceObject


# --- JSON --------------------------------------------------------------------------------------------
def jsonable(value: Any) -> Any:
    """``value`` (an ``info`` dict, say) with numpy arrays and scalars, tuples and objects turned into
    plain JSON types (lists, floats, ints, bools, None, dicts with string keys); NaN and infinities
    become None. ``json.dumps(jsonable(info))`` always works."""
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        v = float(value)
        return v if math.isfinite(v) else None
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, SurfaceObject):
        return jsonable(value.to_dict())
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return jsonable(dataclasses.asdict(value))
    return str(value)
