"""The one check of array-valued settings: coerce to floats, check the shape, raise the caller's message."""

from __future__ import annotations

from typing import Any, Callable

import numpy as np


def checked_array(value: Any, shape: tuple[int, ...], error: str, *, flatten: bool = False, finite: bool = True,
                  valid: Callable[[np.ndarray], bool] | None = None) -> np.ndarray:
    """``value`` as a float array of ``shape``; ``ValueError(error)`` if it is not one.

    ``flatten``: any shape holding that many numbers will do (a scalar for ``(1,)``); ``finite``: every
    number must be finite; ``valid``: a further condition on the (finite) array.
    """
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        arr = None
    if arr is not None and flatten:
        arr = arr.reshape(-1)
    if (arr is None or arr.shape != shape or (finite and not np.all(np.isfinite(arr)))
            or (valid is not None and not valid(arr))):
        raise ValueError(error)
    return arr
