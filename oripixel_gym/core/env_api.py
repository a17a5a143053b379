"""What every env shares at its API, simulated or on the hardware: its configuration from keyword
arguments (:class:`Configured`), and the checks of normalised actions and reset options."""

from __future__ import annotations

from typing import Any

import numpy as np

from .config import EnvConfig, SurfaceConfig
from .objects import SurfaceObject


class Configured:
    """Built from the envs' flat keyword arguments (the four envs and
    :class:`~oripixel_gym.sim.evaluation.BatchEvaluator`): ``env_config``, checked by
    :meth:`~oripixel_gym.core.config.EnvConfig.from_kwargs`, and the parts every one of them reads."""

    env_config: EnvConfig

    @property
    def config(self) -> SurfaceConfig:
        """The surface's settings (``env_config.surface``)."""
        return self.env_config.surface

    @property
    def obj(self) -> SurfaceObject:
        """The object (``env_config.trial.obj``; the nominal one where the context is randomised)."""
        return self.env_config.trial.obj


# A normalised action this far outside [-1, 1] (a float32 rounding, an affine rescaling) is clipped;
# further out it raises, as a physical action outside Table I does.
NORMALIZED_TOLERANCE = 1e-6


def check_normalized(action: Any, names: tuple[str, ...]) -> np.ndarray:
    """``action`` as float64 (len(names),) inside [-1, 1]; ``ValueError`` naming the first bad entry."""
    arr = np.asarray(action, dtype=float).reshape(-1)
    if arr.shape != (len(names),):
        raise ValueError(f"action must have {len(names)} entries {names}, got shape {np.shape(action)}")
    for i, name in enumerate(names):
        if not (np.isfinite(arr[i]) and -1.0 - NORMALIZED_TOLERANCE <= arr[i] <= 1.0 + NORMALIZED_TOLERANCE):
            raise ValueError(f"normalised action {name} = {arr[i]!r} is outside its valid range [-1, 1]")
    return np.clip(arr, -1.0, 1.0)


def to_physical(normalized: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """The affine map of [-1, 1] onto [low, high] (-1 -> low, +1 -> high)."""
    return np.clip(low + (np.asarray(normalized, float) + 1.0) * 0.5 * (high - low), low, high)


def to_normalized(physical: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """The inverse of :func:`to_physical` (float32, as the normalised action space holds it)."""
    return (2.0 * (np.asarray(physical, float) - low) / (high - low) - 1.0).astype(np.float32)


def checked_reset_options(options: dict[str, Any] | None, allowed: tuple[str, ...]) -> dict[str, Any]:
    """``options`` as a dict; ``ValueError`` naming any option not in ``allowed``."""
    options = dict(options or {})
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise ValueError(f"unknown reset option(s) {unknown}; the options are {list(allowed)}")
    return options
