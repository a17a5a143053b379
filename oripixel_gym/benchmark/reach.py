"""Rung 1, reach (``OriPixelReach-v0``): carry a box of unknown size, mass and friction to a goal pose
30-100 mm away, within 10 mm and 3 deg over one 0.25 s decision period, in 20 s.

The setting every learned result of this package was trained and scored on (``oripixel-train``'s
default, ``baselines.learning.env_settings.TRAINING_ENV``): ``OriPixelGoal-v0`` with fast physics,
a decision every 0.25 s and 20 s episodes (80 decisions). Each episode draws a 250 x 250 x 10 mm,
200 g box's footprint scaled by 0.6-1.4 per axis and its mass in 0.1-0.4 kg, friction 0.3-0.7, a
start offset of +-30 mm and start and goal yaws of +-0.5 rad. The held-out set is Table II's plate i
(300 x 300 mm, 254 g), plate ii (200 x 200 mm, 172 g) and plank iv (1000 x 300 mm, 1 kg, far outside
the training sizes and masses), 20 episodes each.

Why it is hard, and how much: it is the ladder's first rung, nearly solved without learning (the
scripted controller, which heads for the goal and turns in proportion to the yaw error, succeeds on
57 of the 60 held-out episodes). What it still measures is how fast and how smoothly a controller
gets there, and whether it generalises to objects it never saw (iv). ``reward_threshold`` is not
set: the dense return scales with the drawn goal distance, so no return says "solved"; the success
rate on the held-out set does.

On the prototype: ``OriPixelRealReach-v0`` (and ``OriPixelRealReachDict-v0``), the goal settings above
on the hardware path; the object's size, mass and friction are then the real ones (``obj``, ``friction``).
"""

from __future__ import annotations

from typing import Any

from .rung import HeldOutSet, Rung, summary_of

ENV_ID = "OriPixelReach-v0"
DECISION_PERIOD = 0.25  # s
MAX_TIME = 20.0  # s
MAX_EPISODE_STEPS = round(MAX_TIME / DECISION_PERIOD)  # 80
REWARD_THRESHOLD = None
# The training distribution's object: a 250 x 250 mm, 200 g box (not a Table II object).
TRAINING_BOX = {"type": "box", "size": [0.25, 0.25, 0.01], "mass": 0.2, "name": "training box 250x250"}
# Table II objects as they are (no footprint scale or mass draw), with the rung's friction, start and goal draws.
HELD_OUT = HeldOutSet(objects=("i", "ii", "iv"), episodes=20,
                      env={"object_scale_range": None, "object_mass_range": None})


def default_config() -> dict[str, Any]:
    """The ``OriPixelGoal-v0`` keyword arguments of the rung (a fresh dict)."""
    return {
        "physics": "fast", "obj": {**TRAINING_BOX, "size": list(TRAINING_BOX["size"])},
        "decision_period": DECISION_PERIOD, "max_time": MAX_TIME,
        "object_scale_range": (0.6, 1.4), "object_mass_range": (0.1, 0.4), "friction_range": (0.3, 0.7),
        "start_offset_range": (-0.03, 0.03), "start_yaw_range": (-0.5, 0.5), "goal_yaw_range": (-0.5, 0.5),
    }


RUNG = Rung("reach", ENV_ID, summary_of(__doc__), default_config, MAX_EPISODE_STEPS, REWARD_THRESHOLD, HELD_OUT,
            on_hardware=True)
