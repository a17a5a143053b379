"""CPG formulas (Eqs. 2-3), motion plans and parameter validation."""

import math

import numpy as np
import pytest

from oripixel_gym import PUBLISHED_PARAMS
from oripixel_gym.controller import REST, CPGController, SurfaceLayout, module_targets
from oripixel_gym.config import SurfaceConfig
from oripixel_gym.constants import RETRACTED_LEG_ANGLE
from oripixel_gym.cpg import PARAM_NAMES, cpg_feasible, cpg_height_inclination, parameter_bounds, validate_params
from oripixel_gym.kinematics import canfield_ik
from oripixel_gym.objects import OBJECTS
from oripixel_gym.tasks import AXIS_AZIMUTH, default_start_xy, make_task

PARAMS = np.array([0.01, 0.5, 0.7, 0.03, 0.05, 1.2, 2.0, 0.2])


def test_height_and_inclination_follow_eqs_2_and_3():
    t = np.array([0.0, 0.1, 0.37])
    for group_phase in (0.0, PARAMS[6]):
        h, psi = cpg_height_inclination(PARAMS, t, np.array([group_phase]))
        w = 2 * math.pi * PARAMS[2] * t + group_phase
        np.testing.assert_allclose(h[:, 0], PARAMS[0] * np.sin(w) + PARAMS[3])
        np.testing.assert_allclose(psi[:, 0], PARAMS[1] * np.sin(w + PARAMS[5]) + PARAMS[4])


def test_translation_plan_is_a_checkerboard_with_phase_phi():
    task = make_task("x+")
    layout = SurfaceLayout.from_config(SurfaceConfig())
    roles = task.plan.assign_roles(layout.grid_index, layout.module_xy, np.zeros(2))
    np.testing.assert_array_equal(roles, layout.grid_index.sum(axis=1) % 2)
    assert [r.group for r in task.plan.roles] == [0, 1]
    assert all(r.azimuth == AXIS_AZIMUTH["x"] for r in task.plan.roles)
    ctrl = CPGController(PARAMS, task, layout, OBJECTS["i"])
    targets = ctrl.role_targets(np.array([0.3]))
    h, psi = cpg_height_inclination(PARAMS, np.array([0.3]), np.array([0.0, PARAMS[6]]))
    np.testing.assert_allclose(targets[0], canfield_ik(h[0], psi[0], AXIS_AZIMUTH["x"])[0])


def test_sigma_interval_follows_the_direction():
    assert make_task("x+").sigma_sign == +1 and make_task("x-").sigma_sign == -1
    assert make_task("y+").sigma_sign == -1 and make_task("y-").sigma_sign == +1
    lo, hi = parameter_bounds(-1)
    assert (lo[5], hi[5]) == (math.pi, 2 * math.pi)


def test_rotation_plan_drives_quadrants_tangentially():
    layout = SurfaceLayout.from_config(SurfaceConfig())
    centre = np.array([0.18, 0.18])
    cw, ccw = make_task("cw").plan, make_task("ccw").plan
    roles = cw.assign_roles(layout.grid_index, layout.module_xy, centre).reshape(5, 5)
    assert roles[1, 2] == 0 and roles[2, 1] == 1 and roles[2, 2] == 2 and roles[1, 1] == 3
    # X pairs against Y pairs with phase phi, opposite quadrants opposite azimuths, ccw reversed
    assert [r.group for r in cw.roles] == [0, 0, 1, 1]
    for a, b in ((0, 1), (2, 3)):
        assert abs(math.remainder(cw.roles[a].azimuth - cw.roles[b].azimuth, 2 * math.pi)) == pytest.approx(math.pi)
    for a, b in zip(cw.roles, ccw.roles):
        assert abs(math.remainder(a.azimuth - b.azimuth, 2 * math.pi)) == pytest.approx(math.pi)
    on_line = cw.assign_roles(layout.grid_index, layout.module_xy, np.array([0.24, 0.24])).reshape(5, 5)
    assert (on_line[2, :] == REST).all() and (on_line[:, 2] == REST).all() and on_line[1, 3] == 0


def test_inactive_modules_retract_and_activation_uses_epsilon():
    task = make_task("y+")
    layout = SurfaceLayout.from_config(SurfaceConfig())
    ctrl = CPGController(PUBLISHED_PARAMS["fast", "Y-"], task, layout, OBJECTS["i"])
    sources = ctrl.module_roles(default_start_xy(task, 5, 5, 0.12), 0.0)
    assert np.count_nonzero(sources != REST) == 9
    targets = module_targets(ctrl.role_targets(np.linspace(0, 1, 5)), sources)
    assert targets.shape == (5, 25, 3)
    np.testing.assert_array_equal(targets[:, sources == REST], RETRACTED_LEG_ANGLE)
    high_eps = PUBLISHED_PARAMS["fast", "Y-"].copy()
    high_eps[7] = 0.9
    assert np.count_nonzero(CPGController(high_eps, task, layout, OBJECTS["i"]).module_roles(
        default_start_xy(task, 5, 5, 0.12), 0.0) != REST) == 1


def test_published_sets_are_feasible_and_extremes_are_not():
    for (mode, label), params in PUBLISHED_PARAMS.items():
        task = make_task({"X+": "x+", "X-": "x-", "Y+": "y-", "Y-": "y+"}[label])
        assert cpg_feasible(params, task.plan.roles), (mode, label)
    too_high = np.array([0.04, 0.79, 0.5, 0.04, 0.26, 1.0, math.pi, 0.2])
    assert not cpg_feasible(too_high, make_task("x+").plan.roles)


@pytest.mark.parametrize("index, value", [(0, float("nan")), (2, float("inf")), (3, 0.1), (5, 4.0), (7, 0.05)])
def test_validation_names_the_parameter_and_its_range(index, value):
    lo, hi = parameter_bounds(+1)
    params = PARAMS.copy()
    params[index] = value
    with pytest.raises(ValueError, match=rf"{PARAM_NAMES[index]} = .* outside its valid range \["):
        validate_params(params, lo, hi)
    with pytest.raises(ValueError, match="8 parameters"):
        validate_params(PARAMS[:5], lo, hi)
