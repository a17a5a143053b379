"""The goal env setting the hybrid agent is trained and evaluated on (the benchmark's first rung,
``OriPixelReach-v0``), and ``NAME=VALUE`` parsing (``--env``, ``--set``)."""

from __future__ import annotations

import argparse
import json
from typing import Any

from oripixel_gym.benchmark import reach

# The training distribution: the benchmark's first rung, OriPixelReach-v0 (oripixel_gym.benchmark.reach): a
# 250 x 250 mm, 200 g box (not a Table II object), its footprint scaled by 0.6-1.4 per axis and its mass drawn in
# 0.1-0.4 kg; friction, start and goal as the rung draws them.
TRAINING_BOX = reach.TRAINING_BOX
TRAINING_ENV: dict[str, Any] = reach.default_config()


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
