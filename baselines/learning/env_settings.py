"""The goal env setting the hybrid agent is trained and evaluated on, and ``NAME=VALUE`` parsing (``--env``,
``--set``)."""

from __future__ import annotations

import argparse
import json
from typing import Any

# The training distribution: a 250 x 250 mm, 200 g box (not a Table II object), its footprint scaled
# by 0.6-1.4 per axis and its mass drawn in 0.1-0.4 kg; friction, start and goal as below.
TRAINING_BOX = {"type": "box", "size": [0.25, 0.25, 0.01], "mass": 0.2, "name": "training box 250x250"}
TRAINING_ENV: dict[str, Any] = {
    "physics": "fast", "obj": TRAINING_BOX, "decision_period": 0.25, "max_time": 20.0,
    "object_scale_range": (0.6, 1.4), "object_mass_range": (0.1, 0.4), "friction_range": (0.3, 0.7),
    "start_offset_range": (-0.03, 0.03), "start_yaw_range": (-0.5, 0.5), "goal_yaw_range": (-0.5, 0.5),
}


def parse_assignment(text: str, option: str) -> tuple[str, Any]:
    """``NAME=VALUE`` with VALUE as JSON (a bare word is a string); errors name ``option``."""
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"{option} takes NAME=VALUE, got {text!r}")
    try:
        return name, json.loads(value)
    except json.JSONDecodeError:
        return name, value


def parse_env_argument(text: str) -> tuple[str, Any]:
    """``--env NAME=VALUE`` (:func:`parse_assignment`)."""
    return parse_assignment(text, "--env")
