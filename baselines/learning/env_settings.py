"""The goal env settings the hybrid agent is trained on: by default the benchmark's first rung
(``OriPixelReach-v0``, :data:`TRAINING_ENV`), or any rung's benchmark setting (:func:`training_env`,
``oripixel-train --rung``); and ``NAME=VALUE`` parsing (``--env``, ``--set``)."""

from __future__ import annotations

import argparse
import json
from typing import Any

from oripixel_gym.benchmark import RUNGS, reach

# The training distribution: the benchmark's first rung, OriPixelReach-v0 (oripixel_gym.benchmark.reach): a
# 250 x 250 mm, 200 g box (not a Table II object), its footprint scaled by 0.6-1.4 per axis and its mass drawn in
# 0.1-0.4 kg; friction, start and goal as the rung draws them.
TRAINING_BOX = reach.TRAINING_BOX
TRAINING_ENV: dict[str, Any] = reach.default_config()
DEFAULT_RUNG = reach.RUNG.name
RUNG_NAMES = tuple(r.name for r in RUNGS if not r.two_objects)  # the rungs the hybrid agent trains on (one object)


def training_env(rung_name: str = DEFAULT_RUNG) -> dict[str, Any]:
    """The ``OriPixelGoal-v0`` arguments of the rung named ``rung_name`` (one of :data:`RUNG_NAMES`): its
    benchmark setting, ``default_config()`` (a fresh dict; ``reach``'s is :data:`TRAINING_ENV`);
    ``ValueError`` naming the rungs otherwise."""
    for r in RUNGS:
        if r.name == rung_name and r.name in RUNG_NAMES:
            return r.default_config()
    raise ValueError(f"--rung {rung_name!r} is not a rung of one object; the rungs are {', '.join(RUNG_NAMES)}")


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
