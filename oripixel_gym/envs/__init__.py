"""The simulated Gymnasium environments of Ori-Pixel: ``OriPixel-v0`` (one CPG trial per episode),
``OriPixelGoal-v0`` (closed loop, one decision per CPG period) and ``OriPixelTwoObjects-v0`` (two objects, each
to its own goal), what they share (:mod:`.common`) and the vector entry points (:mod:`.vector`)."""

from ..core.config import default_config
from ..core.jsonable import jsonable
from .oripixel_goal_v0 import OriPixelGoalEnv, goal_default_config
from .oripixel_two_objects_v0 import OriPixelTwoObjectsEnv, two_objects_default_config
from .oripixel_v0 import OriPixelEnv

__all__ = ["OriPixelEnv", "OriPixelGoalEnv", "OriPixelTwoObjectsEnv", "default_config", "goal_default_config",
           "jsonable", "two_objects_default_config"]
