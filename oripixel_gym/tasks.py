"""The six manipulation tasks: translation along +-X / +-Y and rotation clockwise / counter-clockwise."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .cpg import RotationPlan, TranslationPlan

TASK_NAMES = ("x+", "x-", "y+", "y-", "cw", "ccw")


@dataclass(frozen=True)
class Task:
    """A task: its motion plan, sigma's interval and how its speed terms are measured.

    ``direction`` is the world unit vector of a translation task (None for rotation);
    ``rotation_sense`` is +1 counter-clockwise, -1 clockwise (seen from above), 0 for translation.
    """

    name: str
    plan: TranslationPlan | RotationPlan
    direction: np.ndarray | None
    rotation_sense: int

    @property
    def sigma_sign(self) -> int:
        return self.plan.sigma_sign

    @property
    def is_rotation(self) -> bool:
        return self.rotation_sense != 0


def make_task(name: str) -> Task:
    """The task called ``name`` (one of :data:`TASK_NAMES`)."""
    key = str(name).lower()
    if key not in TASK_NAMES:
        raise ValueError(f"task must be one of {TASK_NAMES}, got {name!r}")
    if key in ("cw", "ccw"):
        sense = -1 if key == "cw" else +1
        return Task(key, RotationPlan(sense), None, sense)
    axis, sign = key[0], (+1 if key[1] == "+" else -1)
    direction = np.zeros(2)
    direction["xy".index(axis)] = sign
    return Task(key, TranslationPlan(axis, sign), direction, 0)


def default_start_xy(task: Task, rows: int, cols: int, pitch: float) -> np.ndarray:
    """Start [m] at the centre of the side opposite the travel direction (one module in), or,
    for rotation, between the four modules nearest the surface centre."""
    centre = np.array([(cols - 1) * pitch / 2.0, (rows - 1) * pitch / 2.0])
    if task.is_rotation:
        return centre - pitch / 2.0 * (np.array([cols, rows]) % 2 == 1)
    margin = np.maximum(np.array([cols - 1, rows - 1]) / 2.0 - 1.0, 0.0) * pitch
    return centre - task.direction * margin
