"""Rung 3, waypoints (``OriPixelWaypoints-v0``): carry the object along a path of five waypoints, 60-120 mm apart,
drawn across the surface up to its edges, in 60 s; scored by the waypoints reached and the tracking error.

The setting is reach's (``OriPixelReach-v0``: fast physics, 0.25 s decisions, the same box, friction,
start and yaw draws and held-out objects, here 10 episodes each) with ``waypoints`` 5 and
``goal_distance_range`` (0.06, 0.12) m: the first waypoint is drawn around the start, each next one
around the one before in a uniform direction, clipped onto the span of the module centres, so the
path wanders over the whole surface and reaches its edges, where an object centred over an edge
module hangs over it. The observation's goal is the waypoint to reach now; the object's centre
passing within 10 mm of it makes the next one the goal, and success is reach's at the last one
(10 mm and 3 deg over a decision). ``info`` holds the waypoint, the fraction reached
(``completion``) and the mean distance of the object's centre from the path's segments at the
control ticks (``tracking_error``).

Why it is hard: over a long path the failures of a single reach add up (five goals to reach where
reach has one), near the edges the footprint covers fewer modules and the object must not leave the
surface, and a controller that sees only the next waypoint cannot plan the turn towards the one
after it.

On the prototype: ``OriPixelRealWaypoints-v0`` (and ``...Dict-v0``), the goal settings above on the
hardware path.
"""

from __future__ import annotations

from typing import Any

from . import reach
from .rung import HeldOutSet, Rung, summary_of

ENV_ID = "OriPixelWaypoints-v0"
WAYPOINTS = 5
MAX_TIME = 60.0  # s
MAX_EPISODE_STEPS = round(MAX_TIME / reach.DECISION_PERIOD)  # 240
REWARD_THRESHOLD = None  # as reach's: the dense return scales with the drawn distances
HELD_OUT = HeldOutSet(objects=reach.HELD_OUT.objects, episodes=10, env=reach.HELD_OUT.env)


def default_config() -> dict[str, Any]:
    """The ``OriPixelGoal-v0`` keyword arguments of the rung (a fresh dict)."""
    return {**reach.default_config(), "waypoints": WAYPOINTS, "goal_distance_range": (0.06, 0.12),
            "max_time": MAX_TIME}


RUNG = Rung("waypoints", ENV_ID, summary_of(__doc__), default_config, MAX_EPISODE_STEPS, REWARD_THRESHOLD, HELD_OUT,
            on_hardware=True)
