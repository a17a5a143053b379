"""The surface's symmetries as maps between the CPG parameter sets of different tasks.

A translation plan (:class:`~oripixel_gym.core.tasks.TranslationPlan`) tilts every top plate
towards one world azimuth ``a`` (the axis azimuth of :data:`~oripixel_gym.core.tasks.AXIS_AZIMUTH`
turned by :data:`~oripixel_gym.core.constants.IK_FRAME_YAW` into the world: 180 deg for X,
90 deg for Y) with the inclination ``psi(t) = psi_amp sin(2 pi f t + g + sigma) + psi_0``.
Sigma's interval decides the push: with sigma in [0, pi] the plate pushes the object against the
tilt (towards ``a + pi``), with sigma in [pi, 2 pi] along it (towards ``a``). In the IK (paper
Eq. 1) a tilt ``-psi`` towards ``a`` is the tilt ``psi`` towards ``a + pi`` (``r0`` and ``b`` are even in
psi, ``cos(delta - theta_i)`` changes sign with ``delta + pi``), so ``sigma -> sigma + pi`` and
``psi_0 -> -psi_0`` turn every plate's tilt round.

An isometry ``g`` of the floor that takes task A's direction onto task B's takes A's plate
motion (height and a tilt ``psi(t)`` towards ``a_A``) onto the motion "height and ``psi(t)`` towards
``g(a_A)``". ``g(a_A)`` is B's tilt azimuth when A and B share sigma's interval, and its opposite when
they do not; so the parameter map is the identity or the tilt turned round, whichever ``g`` is:

========  ========================  =====================================  ======
A -> B    isometry                  parameters                             exact
========  ========================  =====================================  ======
x+ <-> x- mirror x -> -x             sigma -> sigma +- pi, psi_0 -> -psi_0   yes
y+ <-> y- mirror y -> -y             sigma -> sigma +- pi, psi_0 -> -psi_0   plates
x+ -> y-  quarter turn (-90 deg)     unchanged                              plates
x- -> y+  quarter turn (-90 deg)     unchanged                              plates
x+ -> y+  quarter turn (+90 deg)     sigma -> sigma + pi, psi_0 -> -psi_0   plates
x- -> y-  quarter turn (+90 deg)     sigma -> sigma - pi, psi_0 -> -psi_0   plates
========  ========================  =====================================  ======

(and each reversed). Which of them is a symmetry of the model:

* **exact**: the mirror ``x -> -x`` is one of every part. One module's three legs sit 120 deg apart
  at world azimuths 30, 150 and 270 deg; the line through the 270 deg leg is one of its three
  mirror lines (the 30 and 150 deg legs swap). The square grid, the checkerboard groups (on an
  odd number of columns, the paper's 5), the default starts of x+ and x- (mirror images of each
  other), object i, the contacts (only top plates touch the object) and the cost (speed along
  the task, |omega|, roll + pitch, height) are mirror symmetric too. The mapped set runs the
  mirrored trial, up to the rounding that a contact-rich simulation amplifies over 5 s.
* **plates**: the mirror ``y -> -y`` and the quarter turns are symmetries of the grid (quarter
  turns: of a square one), the groups, the starts and the object, but not of one module: its
  mirror lines run at 30, 90 and 150 deg and it has no quarter-turn symmetry (the y-mirror of a
  module is the module turned by 60 deg). The top plates' target poses are mapped exactly, the
  legs are not: the mapped tilt leans towards a leg where the original leaned between two legs
  (or the other way round), so the leg angles, the servos' tracking of them and the IK workspace
  (feasibility) differ. Since only the plates touch the object, the mapped set moves it nearly
  as fast as the original wherever the plates follow their targets closely.
* **none** for rotation: the mirror ``x -> -x`` turns a clockwise motion into a counter-clockwise
  one, but with the quadrants' axes exchanged (top-left and bottom-right push along Y, the
  other two along X), where :class:`~oripixel_gym.core.tasks.RotationPlan` pushes the other way
  round, and it would turn the X roles' tilt round but not the Y roles' with one sigma. So no
  parameter set of ``cw`` maps onto one of ``ccw``, nor a translation onto a rotation.

On an even number of columns (x mirror, quarter turns) or rows (y mirror, quarter turns) the
isometry swaps the checkerboard's groups; the map then also takes ``phi -> 2 pi - phi`` and holds
up to a shift of the CPG's start by ``phi / (2 pi f)`` (never exactly).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .constants import GRID_COLS, GRID_ROWS
from .cpg import PARAM_NAMES
from .tasks import TASK_NAMES, make_task

TRANSLATION_TASKS = ("x+", "x-", "y+", "y-")
TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class TaskMap:
    """How a parameter set for ``from_task`` becomes one for ``to_task``.

    ``isometry``: the map of the floor it follows; ``sigma_shift`` [rad]: 0, or +pi / -pi with
    psi_0 -> -psi_0 (the tilt turned round, sigma moved into ``to_task``'s interval);
    ``swap_groups``: the isometry swaps the checkerboard's groups (phi -> 2 pi - phi);
    ``exact``: a symmetry of the whole model (else of the grid and the top plates' poses only).
    """

    from_task: str
    to_task: str
    isometry: str
    sigma_shift: float
    swap_groups: bool
    exact: bool

    def apply(self, params: np.ndarray) -> np.ndarray:
        """The 8 CPG parameters (``PARAM_NAMES`` order, env units) mapped onto ``to_task``."""
        out = np.array(params, dtype=float).reshape(len(PARAM_NAMES))
        sigma, psi_0, phi = (PARAM_NAMES.index(n) for n in ("sigma", "psi_0", "phi"))
        if self.sigma_shift:
            out[sigma] += self.sigma_shift
            out[psi_0] = -out[psi_0]
        if self.swap_groups:
            out[phi] = TWO_PI - out[phi]
        return out


def _drive_angle(task: str) -> float:
    """World angle [rad] of a translation task's direction."""
    direction = make_task(task).direction
    return math.atan2(direction[1], direction[0])


def _isometry(from_task: str, to_task: str) -> tuple[str, bool]:
    """The isometry of the floor taking ``from_task``'s direction onto ``to_task``'s that is the
    closest to a symmetry of the model, and whether it mirrors X (True) or Y / turns (False)."""
    a, b = from_task[0], to_task[0]
    if a == b:
        return ("mirror x -> -x", True) if a == "x" else ("mirror y -> -y", False)
    turn = round(math.degrees((_drive_angle(to_task) - _drive_angle(from_task)) % TWO_PI))
    return (f"quarter turn ({'+90' if turn == 90 else '-90'} deg)", False)


def task_map(from_task: str, to_task: str, rows: int = GRID_ROWS, cols: int = GRID_COLS) -> TaskMap | None:
    """The map of parameter sets from ``from_task`` onto ``to_task`` on a ``rows`` x ``cols`` grid,
    or None where no symmetry maps one onto the other (rotation, a task onto itself).

    ``ValueError`` for a name that is not a task (:data:`~oripixel_gym.core.tasks.TASK_NAMES`).
    """
    for name, value in (("from_task", from_task), ("to_task", to_task)):
        if value not in TASK_NAMES:
            raise ValueError(f"{name} must be one of {TASK_NAMES}, got {value!r}")
    if from_task == to_task or from_task not in TRANSLATION_TASKS or to_task not in TRANSLATION_TASKS:
        return None
    isometry, mirrors_x = _isometry(from_task, to_task)
    sign = make_task(from_task).sigma_sign
    shift = 0.0 if sign == make_task(to_task).sigma_sign else sign * math.pi
    if mirrors_x:
        swap = cols % 2 == 0
    elif isometry.startswith("mirror"):
        swap = rows % 2 == 0
    else:
        swap = rows % 2 == 0 or cols % 2 == 0
    return TaskMap(from_task, to_task, isometry, shift, swap, exact=mirrors_x and not swap)


def mirror_params(params: np.ndarray, from_task: str, to_task: str, rows: int = GRID_ROWS,
                  cols: int = GRID_COLS) -> np.ndarray | None:
    """``params`` (8 CPG parameters for ``from_task``) mapped onto ``to_task`` by the surface's
    symmetry (:func:`task_map`), or None where no map holds. The mapped set lies in Table I's box
    with sigma in ``to_task``'s interval; whether its CPG stays inside the IK workspace is the
    caller's to check for the maps that are not exact (see the module's docstring)."""
    found = task_map(from_task, to_task, rows, cols)
    return None if found is None else found.apply(params)
