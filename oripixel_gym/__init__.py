"""oripixel-gym: the Ori-Pixel origami robot surface as Gymnasium environments.

``import oripixel_gym`` registers ``OriPixel-v0`` (simulation, one CPG trial per episode),
``OriPixelGoal-v0`` (simulation, closed loop: a decision every CPG period towards a goal pose),
``OriPixelReal-v0`` and ``OriPixelRealGoal-v0`` (the prototype over dynamixel-sdk, or the virtual
Ori-Pixel; need the ``real`` extra), and the benchmark's rungs (:mod:`.benchmark`: ``OriPixelReach-v0``,
...). ``gym.make_vec`` of the simulated envs autoresets in the same step.
Importing the package loads no simulator: the envs are registered by their entry points, and
:class:`BatchEvaluator` and :func:`evaluate_trial` import MuJoCo on first use.
"""

import importlib

from gymnasium.envs.registration import register, registry

from .benchmark import register_rungs
from .core.config import EnvConfig, SurfaceConfig, TrialConfig, default_config
from .core.cpg import PARAM_BOUNDS, PARAM_NAMES, PARAM_UNITS, CPGParams
from .core.jsonable import jsonable
from .core.objects import OBJECTS, BoxObject, ClothObject, CylinderObject, HatObject
from .core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from .core.tasks import TASK_NAMES

__version__ = "0.1.0"

if "OriPixel-v0" not in registry:
    register(id="OriPixel-v0", entry_point="oripixel_gym.envs.oripixel_v0:OriPixelEnv",
             vector_entry_point="oripixel_gym.envs.vector:make_oripixel_vector")
if "OriPixelGoal-v0" not in registry:
    register(id="OriPixelGoal-v0", entry_point="oripixel_gym.envs.oripixel_goal_v0:OriPixelGoalEnv",
             vector_entry_point="oripixel_gym.envs.vector:make_goal_vector")
if "OriPixelReal-v0" not in registry:
    register(id="OriPixelReal-v0", entry_point="oripixel_gym.real.env:OriPixelRealEnv")
if "OriPixelRealGoal-v0" not in registry:
    register(id="OriPixelRealGoal-v0", entry_point="oripixel_gym.real.goal_env:OriPixelRealGoalEnv")
register_rungs()

# Names of the simulation layer, imported when first used (oripixel_gym.real must run without MuJoCo).
_LAZY = {"BatchEvaluator": ".sim.evaluation", "evaluate_trial": ".sim.evaluation"}

__all__ = [
    "BatchEvaluator", "BoxObject", "CPGParams", "ClothObject", "CylinderObject", "HatObject", "EnvConfig", "OBJECTS",
    "PARAM_BOUNDS", "PARAM_NAMES", "PARAM_UNITS", "PUBLISHED_PARAMS", "PUBLISHED_TASK", "SurfaceConfig", "TASK_NAMES",
    "TrialConfig", "default_config", "evaluate_trial", "jsonable",
]


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
