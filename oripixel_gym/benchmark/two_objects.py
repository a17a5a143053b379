"""Rung 4, two objects at once (``OriPixelTwoObjects-v0``): an acrylic plate i and a wood plate ii side by side on a 5 x 9
surface, each to its own goal pose (drawn as reach draws one, around each object's start), in 20 s.

The setting is reach's where one object has it (fast physics, 0.25 s decisions, 10 mm / 3 deg over a whole
decision, the friction draw, the start offset and yaw draws, the goal yaw draw) for each object, on a surface
of 5 rows and 9 columns (960 x 480 mm of module centres) whose left and right quarters hold the objects'
starts (room for a plate i turned by up to 0.5 rad and offset by 30 mm towards the edge). The action is two
commands, one per object, each with precision's amplitude entry (so an object that
is there can stand still while the other one moves;
:class:`~oripixel_gym.envs.oripixel_two_objects_v0.OriPixelTwoObjectsEnv`): every module follows the command
of the object lying on it. The held-out set puts two plates i, or two plates ii, on the surface (15 episodes
each).

Why it is hard: the paper's global CPG cannot do it at all (one command moves both objects the same way),
the modules between the objects switch from one command to the other as the footprints move, an object
pushed towards the other one can shove it off its path, and success needs both objects within their
tolerances in the same decision period, so one object has to wait for the other without drifting off.

Not on the hardware path: the prototype is 5 x 5 with one object's pose stream.
"""

from __future__ import annotations

from typing import Any

from . import reach
from .rung import HeldOutSet, Rung, summary_of

ENV_ID = "OriPixelTwoObjects-v0"
MAX_TIME = reach.MAX_TIME  # s
MAX_EPISODE_STEPS = round(MAX_TIME / reach.DECISION_PERIOD)  # 80
REWARD_THRESHOLD = None  # as reach's
# Two plates i or two plates ii (the held-out object in both places), reach's friction, start and goal draws.
HELD_OUT = HeldOutSet(objects=("i", "ii"), episodes=15)


def default_config() -> dict[str, Any]:
    """The ``OriPixelTwoObjects-v0`` keyword arguments of the rung (a fresh dict)."""
    return {"physics": "fast", "objects": ("i", "ii"), "rows": 5, "cols": 9, "decision_period": reach.DECISION_PERIOD,
            "max_time": MAX_TIME, "amplitude_action": True, "friction_range": (0.3, 0.7),
            "start_offset_range": (-0.03, 0.03), "start_yaw_range": (-0.5, 0.5), "goal_yaw_range": (-0.5, 0.5)}


RUNG = Rung("two-objects", ENV_ID, summary_of(__doc__), default_config, MAX_EPISODE_STEPS, REWARD_THRESHOLD, HELD_OUT,
            two_objects=True)
