"""The CPG parameter sets the authors published, converted to our units (psi in rad).

Keys are ``(mode, label)`` with the authors' labels. A label names the parameter set (its sigma
interval and axis), not a verified direction. Measured in our model (object i, friction 0.5,
defaults otherwise; ``oripixel-evaluate``):

========  ==============  ==========================
label     sigma interval  world direction it drives
========  ==============  ==========================
``X+``    [0, pi]         +X  (task ``x+``)
``X-``    [pi, 2 pi]      -X  (task ``x-``)
``Y+``    [0, pi]         -Y  (task ``y-``)
``Y-``    [pi, 2 pi]      +Y  (task ``y+``)
========  ==============  ==========================

The Y labels come out reversed: with the leg seats of the reference model, the Y azimuth
(delta = 60 deg in the kinematic frame) tilts towards world +Y, and sigma in [0, pi] pushes the
object against the tilt. Use :data:`PUBLISHED_TASK` to pick the task a set belongs to.
"""

from __future__ import annotations

import math

import numpy as np

_DEG = math.pi / 180.0


def _params(h_amp, psi_amp_deg, f, h_0, psi_0_deg, sigma, phi, epsilon) -> np.ndarray:
    return np.array([h_amp, psi_amp_deg * _DEG, f, h_0, psi_0_deg * _DEG, sigma, phi, epsilon])


PUBLISHED_PARAMS: dict[tuple[str, str], np.ndarray] = {
    ("fast", "Y+"): _params(0.0091, 39.800, 0.7008, 0.0356, -0.4031, 1.6525, math.pi, 0.2170),
    ("fast", "Y-"): _params(0.0140, 33.532, 0.7459, 0.0358, -1.0269, 4.7527, math.pi, 0.1563),
    ("fast", "X+"): _params(0.0091, 42.120, 0.7312, 0.0382, -0.3702, 1.5470, math.pi, 0.2434),
    ("fast", "X-"): _params(0.0157, 34.802, 0.7911, 0.0326, -1.8514, 4.6462, math.pi, 0.2280),
    ("smooth", "Y+"): _params(0.0124, 22.807, 0.6576, 0.0323, -1.4558, 1.8311, 2.7647, 0.1827),
}

# The task (world direction in our model) each published set drives.
PUBLISHED_TASK: dict[str, str] = {"X+": "x+", "X-": "x-", "Y+": "y-", "Y-": "y+"}
