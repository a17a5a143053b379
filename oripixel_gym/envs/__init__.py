"""The simulated Gymnasium environments of Ori-Pixel: ``OriPixel-v0`` (one CPG trial per episode) and
``OriPixelGoal-v0`` (closed loop, one decision per CPG period), what both share (:mod:`.common`) and
their vector entry points (:mod:`.vector`)."""

from ..core.config import default_config
from ..core.jsonable import jsonable
from .oripixel_goal_v0 import OriPixelGoalEnv, goal_default_config
from .oripixel_v0 import OriPixelEnv

__all__ = ["OriPixelEnv", "OriPixelGoalEnv", "default_config", "goal_default_config", "jsonable"]
