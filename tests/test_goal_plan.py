"""The any-direction plan of OriPixelGoal-v0: the four-axis tilt rule turned to any angle, and the
sweep that shows it (every 30 deg moves the object within 10 deg of the command)."""

import math

import numpy as np
import pytest

from oripixel_gym.core.config import SurfaceConfig
from oripixel_gym.core.constants import IK_FRAME_YAW
from oripixel_gym.core.controller import SurfaceLayout
from oripixel_gym.core.goal.commands import CPGCommand
from oripixel_gym.core.objects import OBJECTS
from oripixel_gym.core.published import PUBLISHED_PARAMS
from oripixel_gym.core.tasks import (
    AXIS_AZIMUTH,
    NO_ROLE,
    POSITIVE_SIGMA_DRIVES,
    TwistPlan,
    axis_drive_angle,
    direction_azimuth,
    make_task,
    world_direction_azimuth,
)
from oripixel_gym.sim.closed_loop import ClosedLoopSurface
from oripixel_gym.sim.simulation import SurfaceSimulator

AXES = [(axis, sign) for axis in "xy" for sign in (+1, -1)]


def axis_angle(axis: str, sign: int) -> float:
    return (0.0 if axis == "x" else math.pi / 2) + (0.0 if sign > 0 else math.pi)


def same_angle(a: float, b: float, tol: float = 1e-9) -> bool:
    return abs(math.remainder(a - b, 2 * math.pi)) < tol


@pytest.mark.parametrize("axis, sign", AXES)
@pytest.mark.parametrize("sigma_sign", [+1, -1])
def test_world_direction_rule_is_the_four_axis_rule_turned(axis, sign, sigma_sign):
    exact = direction_azimuth(axis, sign, sigma_sign)
    assert world_direction_azimuth(axis_angle(axis, sign), sigma_sign) == exact  # bit for bit on the axes
    # off the snapping tolerance the general formula (derived from the X entry alone) agrees, so the
    # Y entry of AXIS_AZIMUTH / POSITIVE_SIGMA_DRIVES follows from the same rule
    assert same_angle(world_direction_azimuth(axis_angle(axis, sign) + 1e-6, sigma_sign), exact + 1e-6, 1e-12)


def test_the_rule_is_against_the_world_tilt_for_sigma_in_0_pi():
    for axis in "xy":
        tilt_world = AXIS_AZIMUTH[axis] + IK_FRAME_YAW
        assert same_angle(tilt_world, axis_drive_angle(axis) + math.pi)
        assert POSITIVE_SIGMA_DRIVES[axis] in (+1, -1)
    for deg in range(0, 360, 15):
        a = math.radians(deg)
        assert same_angle(world_direction_azimuth(a + 1e-3, +1) + IK_FRAME_YAW, a + 1e-3 + math.pi)
        assert same_angle(world_direction_azimuth(a + 1e-3, -1) + IK_FRAME_YAW, a + 1e-3)


def test_twist_plan_without_rotation_is_the_translation_plan():
    layout = SurfaceLayout.from_config(SurfaceConfig())
    for name in ("x+", "x-", "y+", "y-"):
        task = make_task(name)
        plan = TwistPlan(math.atan2(task.direction[1], task.direction[0]), 0.0, task.sigma_sign, layout.grid_index,
                         layout.module_xy, np.array([0.24, 0.24]))
        assert plan.roles == task.plan.roles
        np.testing.assert_array_equal(plan.assign_roles(layout.grid_index, layout.module_xy, np.zeros(2)),
                                      task.plan.assign_roles(layout.grid_index, layout.module_xy, np.zeros(2)))


def test_twist_plan_rotation_pushes_tangentially_in_diagonal_pairs():
    layout = SurfaceLayout.from_config(SurfaceConfig())
    centre = np.array([0.18, 0.18])  # between modules (1, 1), (2, 1), (1, 2), (2, 2)
    plan = TwistPlan(0.0, 1.0, +1, layout.grid_index, layout.module_xy, centre)
    roles = plan.assign_roles(layout.grid_index, layout.module_xy, centre)
    angles, _ = plan.module_directions(layout.module_xy, centre)
    index = {tuple(ix): k for k, ix in enumerate(layout.grid_index)}
    bl, br, tl, tr = index[1, 1], index[2, 1], index[1, 2], index[2, 2]
    assert roles[bl] != NO_ROLE and plan.roles[roles[bl]].group == plan.roles[roles[tr]].group  # diagonal pairs
    assert plan.roles[roles[tl]].group == plan.roles[roles[br]].group != plan.roles[roles[bl]].group
    for k in (bl, br, tl, tr):  # counter-clockwise tangent: perpendicular to the radius, turning left
        r = layout.module_xy[k] - centre
        assert same_angle(angles[k], math.atan2(r[1], r[0]) + math.pi / 2, 1e-12)
        assert same_angle(plan.roles[roles[k]].azimuth, world_direction_azimuth(angles[k], +1), 1e-9)
    on_centre = TwistPlan(0.0, 1.0, +1, layout.grid_index, layout.module_xy, layout.module_xy[index[2, 2]])
    assert on_centre.assign_roles(layout.grid_index, layout.module_xy, layout.module_xy[index[2, 2]])[tr] == NO_ROLE


def test_direction_sweep_moves_the_object_within_10_deg_of_the_command():
    """3 x 3 surface, object ii, fast physics, 2 s per direction from the centre (the table in
    docs/reproduction.md#the-closed-loop is the full 5 x 5 surface with object i:
    python -m oripixel_gym.experiments.direction_sweep)."""
    surface = SurfaceConfig(rows=3, cols=3, physics="fast")
    sim = SurfaceSimulator(surface, OBJECTS["ii"])
    loop = ClosedLoopSurface(sim, 100.0)
    base = PUBLISHED_PARAMS["fast", "Y+"]
    centre = tuple(surface.extent / 2)
    for deg in range(0, 360, 30):
        loop.begin(sim.reset_to_settled(centre, 0.0, 0.5))
        plan = TwistPlan(math.radians(deg), 0.0, +1, sim.layout.grid_index, sim.layout.module_xy, np.array(centre))
        loop.schedule.set_command(CPGCommand(base, plan))
        record = loop.run_period(loop.ticks_for(2.0))
        assert record.problem is None
        moved = record.pos[-1, :2] - np.array(centre)
        error = math.degrees(math.remainder(math.atan2(moved[1], moved[0]) - math.radians(deg), 2 * math.pi))
        assert np.hypot(*moved) > 0.01 and abs(error) < 10.0, (deg, error)
