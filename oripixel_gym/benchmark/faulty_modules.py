"""Rung 5, faulty modules (``OriPixelFaultyModules-v0``, shown, and ``OriPixelFaultyModulesHidden-v0``): reach's
task with 2-4 of the 25 modules dead each episode, drawn from the reset seed.

The setting is reach's (``OriPixelReach-v0``: fast physics, 0.25 s decisions, 20 s, the same box,
friction, start and goal draws and held-out objects, 10 episodes each) with ``fault_count_range``
(2, 4): each episode that many modules, drawn, are dead, each either holding the rest pose (its servos
stuck at 45 deg: a plate that no longer steps, standing above the retracted inactive ones) or limp (no
servo torque: only the linkage's hinge springs hold it). ``OriPixelFaultyModules-v0`` appends the
25-entry mask of the dead modules to the observation; ``OriPixelFaultyModulesHidden-v0`` does not, so
a policy has to notice from the object's motion that a direction no longer works. With 75 servos a
failed servo is the everyday case on the prototype.

Why it is hard: the paper's CPG drives every module under the object the same way, so a dead module
under its footprint drags (a stuck plate) or drops (a limp one) one corner of the push and the object
turns and drifts off the commanded direction; the scripted controller re-aims every decision but does
not know which modules to avoid.

Not on the hardware path: the dead modules are drawn in simulation; on the prototype a dead module is a
real one, and ``OriPixelRealReach-v0`` runs reach's task over it.
"""

from __future__ import annotations

from typing import Any

from . import reach
from .rung import HeldOutSet, Rung, summary_of

ENV_ID = "OriPixelFaultyModules-v0"
HIDDEN_ENV_ID = "OriPixelFaultyModulesHidden-v0"
FAULT_COUNT_RANGE = (2, 4)
MAX_EPISODE_STEPS = reach.MAX_EPISODE_STEPS
REWARD_THRESHOLD = None  # as reach's: the dense return scales with the drawn goal distance
HELD_OUT = HeldOutSet(objects=reach.HELD_OUT.objects, episodes=10, env=reach.HELD_OUT.env)


def default_config() -> dict[str, Any]:
    """The ``OriPixelGoal-v0`` keyword arguments of the rung, the dead modules shown (a fresh dict)."""
    return {**hidden_config(), "faults_observed": True}


def hidden_config() -> dict[str, Any]:
    """The keyword arguments of the hidden variant (a fresh dict)."""
    return {**reach.default_config(), "fault_count_range": FAULT_COUNT_RANGE, "fault_kind": "both"}


RUNG = Rung("faulty-modules", ENV_ID, summary_of(__doc__), default_config, MAX_EPISODE_STEPS, REWARD_THRESHOLD,
            HELD_OUT)
HIDDEN_RUNG = Rung("faulty-modules-hidden", HIDDEN_ENV_ID, summary_of(__doc__), hidden_config, MAX_EPISODE_STEPS,
                   REWARD_THRESHOLD, HELD_OUT)
