"""Rung 6, actuation as on the prototype (``OriPixelReachPrototype-v0``, ``OriPixelPrecisionPrototype-v0``): a
preset of any rung, its servos the prototype's Dynamixel XL-320s with gains, torque limits and latencies
that differ per episode and per servo.

:func:`prototype` lays :data:`PROTOTYPE_ACTUATION` over a rung's arguments: ``actuation="xl320"`` (the
servo model from the maker's sheet: a torque limit, the motor's back-EMF damping, the rotor's
inertia and the 2.4 ms of one sync write, docs/model.md) and, drawn per episode from the reset seed,
a factor on every servo's gain, the torque limit, the common command latency and the per-servo gain
and latency spreads (each servo's own value drawn afresh each episode). The ranges span the
datasheet model and the fit of the servo model to the paper's prototype figures that the package
ships (``envs_assets/prototype_fit.json``: gain 2.61 N m/rad, torque limit 0.65 N m, a per-servo gain
spread of 0.42 and latency spread of 26 ms). The paper names the actuation delays between servos as the
main gap between its simulation and the prototype.

Why it is hard: the CPG's phase relations between the modules' legs are what walks the object, and
per-servo latencies of tens of milliseconds and gains that differ by tens of percent distort them
differently every episode, while the policy sees only the object's motion; the torque limit saturates
the servos under load.

On the prototype itself the actuation is the real one: ``OriPixelRealReach-v0`` and
``OriPixelRealPrecision-v0`` are these tasks there.
"""

from __future__ import annotations

from typing import Any

from . import precision, reach
from .rung import Rung, summary_of

PROTOTYPE_ACTUATION: dict[str, Any] = {
    "actuation": "xl320",
    "servo_kp_scale_range": (1.0, 1.6),  # x the datasheet's 1.97 N m/rad: up to beyond the fit's 2.61
    "servo_force_limit_range": (0.39, 0.65),  # N m: the sheet's stall torque to the fit's limit
    "servo_delay_range": (0.0024, 0.02),  # s: one sync write to a fifth of a 20 Hz control tick
    "servo_delay_spread_range": (0.0, 0.04),  # s, per servo: around the fit's 26 ms
    "servo_kp_spread_range": (0.2, 0.6),  # fraction of the gain, per servo: around the fit's 0.42
}


def prototype(config: dict[str, Any]) -> dict[str, Any]:
    """A rung's keyword arguments ``config`` with the prototype's actuation (a fresh dict)."""
    return {**config, **PROTOTYPE_ACTUATION}


def reach_config() -> dict[str, Any]:
    """``OriPixelReachPrototype-v0``'s keyword arguments."""
    return prototype(reach.default_config())


def precision_config() -> dict[str, Any]:
    """``OriPixelPrecisionPrototype-v0``'s keyword arguments."""
    return prototype(precision.default_config())


REACH_RUNG = Rung("reach-prototype", "OriPixelReachPrototype-v0", summary_of(__doc__), reach_config,
                  reach.MAX_EPISODE_STEPS, reach.REWARD_THRESHOLD, precision.HELD_OUT)
PRECISION_RUNG = Rung("precision-prototype", "OriPixelPrecisionPrototype-v0", summary_of(__doc__), precision_config,
                      precision.MAX_EPISODE_STEPS, precision.REWARD_THRESHOLD, precision.HELD_OUT)
