"""The optimiser's search space: the env's action space, narrowed per mode as the paper does.

``OriPixel-v0``'s action space already restricts sigma to the task's interval ([0, pi] or
[pi, 2 pi], Table I). On top of that, fast mode fixes the inter-group phase phi at pi (paper,
Sec. III-C: "For fast modes, we fixed phi = pi to maximize contact time"), so the optimiser
searches 7 parameters and the env still receives all 8.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from gymnasium import spaces

from oripixel_gym.core.config import TRIAL_PARTS, EnvConfig
from oripixel_gym.core.cpg import PARAM_NAMES, PARAM_UNITS
from oripixel_gym.core.trial import TrialSettings

# Parameters each mode fixes (name -> value in the parameter's unit).
MODE_FIXED: dict[str, dict[str, float]] = {"fast": {"phi": math.pi}}


def action_space(**env_kwargs: Any) -> tuple[spaces.Box, str]:
    """``OriPixel-v0``'s action space for these env arguments and the resolved mode name.

    Built from the same trial setup as the env (no simulator is created), so it equals
    ``gymnasium.make("OriPixel-v0", **env_kwargs).action_space``.
    """
    config = EnvConfig.from_kwargs(TRIAL_PARTS, **env_kwargs)
    low, high = TrialSettings.from_config(config).action_bounds
    mode = config.trial.resolved_weights()[1]
    return spaces.Box(low=low, high=high, dtype=np.float64), mode


@dataclass(frozen=True)
class SearchSpace:
    """Free parameters (searched) and fixed parameters of the 8-parameter CPG.

    ``names``, ``low`` and ``high`` describe the free parameters in the env's units
    (m, rad, Hz, -); ``fixed`` maps the other parameter names to their value.
    """

    names: tuple[str, ...]
    low: np.ndarray
    high: np.ndarray
    fixed: dict[str, float] = field(default_factory=dict)

    @classmethod
    def from_action_space(cls, box: spaces.Box, mode: str) -> "SearchSpace":
        """The env's ``Box(8,)`` with the parameters ``mode`` fixes taken out."""
        fixed = dict(MODE_FIXED.get(mode, {}))
        for name, value in fixed.items():
            i = PARAM_NAMES.index(name)
            if not box.low[i] <= value <= box.high[i]:
                raise ValueError(f"fixed {name} = {value} is outside the action space [{box.low[i]}, {box.high[i]}]")
        free = [i for i, name in enumerate(PARAM_NAMES) if name not in fixed]
        return cls(tuple(PARAM_NAMES[i] for i in free), np.asarray(box.low, float)[free].copy(),
                   np.asarray(box.high, float)[free].copy(), fixed)

    @classmethod
    def for_env(cls, **env_kwargs: Any) -> "SearchSpace":
        """The search space of the env built with ``env_kwargs`` (task, mode, ...)."""
        box, mode = action_space(**env_kwargs)
        return cls.from_action_space(box, mode)

    @property
    def dim(self) -> int:
        """Number of free parameters."""
        return len(self.names)

    def to_params(self, free: np.ndarray) -> np.ndarray:
        """The env's 8-parameter action from free-parameter values (clipped onto their bounds)."""
        values = np.clip(np.asarray(free, float).reshape(self.dim), self.low, self.high)
        by_name = dict(zip(self.names, values))
        by_name.update(self.fixed)
        return np.array([by_name[name] for name in PARAM_NAMES], dtype=float)

    def from_params(self, params: np.ndarray) -> np.ndarray:
        """The free-parameter values of an 8-parameter action."""
        arr = np.asarray(params, float).reshape(len(PARAM_NAMES))
        return np.array([arr[PARAM_NAMES.index(name)] for name in self.names])

    def describe(self) -> list[dict[str, Any]]:
        """One row per CPG parameter: name, unit, and either its bounds or its fixed value."""
        rows = []
        for name, unit in zip(PARAM_NAMES, PARAM_UNITS):
            if name in self.fixed:
                rows.append({"name": name, "unit": unit, "fixed": self.fixed[name]})
            else:
                i = self.names.index(name)
                rows.append({"name": name, "unit": unit, "low": float(self.low[i]), "high": float(self.high[i])})
        return rows
