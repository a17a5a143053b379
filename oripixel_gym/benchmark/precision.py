"""Rung 2, precision (``OriPixelPrecision-v0``): reach's task with a 2 mm / 1 deg tolerance that must be held
for 1 s, with an action entry that can stop the surface.

The setting is reach's (``OriPixelReach-v0``: fast physics, 0.25 s decisions, 20 s, the same box,
friction, start and goal draws and the same held-out objects, here 10 episodes each) with
``success_distance`` 2 mm, ``success_yaw`` 1 deg and ``success_hold`` 1 s: success is the pose inside both
tolerances at every control tick (100 Hz) for a whole second, four decisions. The paper's CPG never
stops: at full amplitude it carries the object 24 mm/s and turns it 8 deg/s, 6 mm and 2 deg a decision,
so a controller that can only steer crosses the goal rather than stops on it. ``amplitude_action`` gives
the action an 11th entry that scales every active module's swing towards the rest pose (-1: stand
still, +1: the CPG as asked; the object's speed falls about linearly with it), blended in over the
transition like every other command.

Why it is hard: the tolerance is a third of what one decision at full amplitude moves the object, and
stopping is not instant (from full amplitude the object coasts a few millimetres while the modules blend
back to the rest pose), so a controller has to slow down in time and stop on the goal, with yaw and
position coupled in every push. The scripted controller (``ScriptedController.for_goal``) slows down in
proportion to the error and stands still once within half the tolerances.

On the prototype: ``OriPixelRealPrecision-v0`` (and ``...Dict-v0``), the goal settings above on the
hardware path; the hold is measured at the 20 Hz control ticks there.
"""

from __future__ import annotations

import math
from typing import Any

from . import reach
from .rung import HeldOutSet, Rung, summary_of

ENV_ID = "OriPixelPrecision-v0"
MAX_EPISODE_STEPS = reach.MAX_EPISODE_STEPS
REWARD_THRESHOLD = None  # as reach's: the dense return scales with the drawn goal distance
HELD_OUT = HeldOutSet(objects=reach.HELD_OUT.objects, episodes=10, env=reach.HELD_OUT.env)


def default_config() -> dict[str, Any]:
    """The ``OriPixelGoal-v0`` keyword arguments of the rung (a fresh dict)."""
    return {**reach.default_config(), "success_distance": 0.002, "success_yaw": math.radians(1.0),
            "success_hold": 1.0, "amplitude_action": True}


RUNG = Rung("precision", ENV_ID, summary_of(__doc__), default_config, MAX_EPISODE_STEPS, REWARD_THRESHOLD, HELD_OUT,
            on_hardware=True)
