"""CPG formulas (Eqs. 2-3), motion plans and parameter validation."""

import math

import numpy as np
import pytest

from oripixel_gym import PUBLISHED_PARAMS
from oripixel_gym.core.config import SurfaceConfig
from oripixel_gym.core.constants import RETRACTED_LEG_ANGLE
from oripixel_gym.core.controller import REST, CPGController, SurfaceLayout, module_targets
from oripixel_gym.core.cpg import (
    PARAM_NAMES,
    CPGParams,
    cpg_feasible,
    cpg_height_inclination,
    parameter_bounds,
    validate_params,
)
from oripixel_gym.core.kinematics import canfield_ik
from oripixel_gym.core.objects import OBJECTS
from oripixel_gym.core.tasks import AXIS_AZIMUTH, default_start_xy, make_task

PARAMS = np.array([0.01, 0.5, 0.7, 0.03, 0.05, 1.2, 2.0, 0.2])


# f = 0.5 Hz puts t = 0, 0.5, 1, 1.5 s at phases 0, pi/2, pi, 3 pi/2; sigma = pi/2, phi = pi.
EQ_PARAMS = np.array([0.01, 0.5, 0.5, 0.03, 0.05, math.pi / 2, math.pi, 0.2])
EQ_T = np.array([0.0, 0.5, 1.0, 1.5, 1.0 / 3.0])


def test_height_and_inclination_follow_eqs_2_and_3():
    """H = h_0 + h_amp sin(2 pi f t + g), psi = psi_0 + psi_amp sin(2 pi f t + g + sigma), by hand."""
    h, psi = cpg_height_inclination(EQ_PARAMS, EQ_T, np.array([0.0, math.pi, math.pi / 2]))
    assert h.shape == psi.shape == (5, 3)
    # group 0 (g = 0): H = 30 + 10 sin(pi t) mm, psi = 0.05 + 0.5 cos(pi t) rad; at t = 1/3: sin = sqrt(3) / 2
    np.testing.assert_allclose(h[:, 0], [0.03, 0.04, 0.03, 0.02, 0.0386602540378444], atol=1e-15)
    np.testing.assert_allclose(psi[:, 0], [0.55, 0.05, -0.45, 0.05, 0.30], atol=1e-15)
    # group 1 (g = phi = pi): both sines change sign
    np.testing.assert_allclose(h[:, 1], [0.03, 0.02, 0.03, 0.04, 0.0213397459621556], atol=1e-15)
    np.testing.assert_allclose(psi[:, 1], [-0.45, 0.05, 0.55, 0.05, -0.20], atol=1e-15)
    # g = pi/2 (a quarter cycle ahead): H = 30 + 10 cos(pi t) mm, psi = 0.05 - 0.5 sin(pi t) rad
    np.testing.assert_allclose(h[:, 2], [0.04, 0.03, 0.02, 0.03, 0.035], atol=1e-15)
    np.testing.assert_allclose(psi[:, 2], [0.05, -0.45, 0.05, 0.55, -0.3830127018922193], atol=1e-15)


def test_cpg_params_name_the_action_entries():
    p = CPGParams.from_vector(EQ_PARAMS.reshape(1, 8))
    assert (p.h_amp, p.psi_amp, p.f, p.h_0, p.psi_0, p.sigma, p.phi, p.epsilon) == tuple(EQ_PARAMS)
    assert PARAM_NAMES == ("h_amp", "psi_amp", "f", "h_0", "psi_0", "sigma", "phi", "epsilon")
    back = p.as_array()
    assert back.dtype == np.float64 and back.shape == (8,)
    np.testing.assert_array_equal(back, EQ_PARAMS)
    with pytest.raises(ValueError):
        CPGParams.from_vector(EQ_PARAMS[:7])


def test_translation_plan_is_a_checkerboard_with_phase_phi():
    task = make_task("x+")
    layout = SurfaceLayout.from_config(SurfaceConfig(rows=2, cols=3))  # module k = 2 ix + iy
    roles = task.plan.assign_roles(layout.grid_index, layout.module_xy, np.zeros(2))
    np.testing.assert_array_equal(roles, [0, 1, 1, 0, 0, 1])  # (ix, iy) = (0,0) (0,1) (1,0) (1,1) (2,0) (2,1)
    full = SurfaceLayout.from_config(SurfaceConfig())
    np.testing.assert_array_equal(task.plan.assign_roles(full.grid_index, full.module_xy, np.zeros(2)).reshape(5, 5),
                                  [[0, 1, 0, 1, 0], [1, 0, 1, 0, 1], [0, 1, 0, 1, 0], [1, 0, 1, 0, 1], [0, 1, 0, 1, 0]])
    assert [r.group for r in task.plan.roles] == [0, 1]
    assert all(r.azimuth == AXIS_AZIMUTH["x"] for r in task.plan.roles)
    # psi_0 = 0: at t = 0.5 s both groups are level, group 0 at H = 40 mm, group 1 (phase pi) at 20 mm,
    # so every leg is at asin(H / 2 l): asin(2/3) and asin(1/3)
    level = EQ_PARAMS.copy()
    level[4] = 0.0
    targets = CPGController(level, task, layout, OBJECTS["ii"]).role_targets(np.array([0.0, 0.5]))
    assert targets.shape == (2, 2, 3)
    np.testing.assert_allclose(targets[1, 0], [0.7297276562269663] * 3, rtol=1e-12)
    np.testing.assert_allclose(targets[1, 1], [0.3398369094541219] * 3, rtol=1e-12)
    # at t = 0 both are at H = 30 mm tilted 0.5 rad, group 1 the other way (psi = -0.5) along the X azimuth
    np.testing.assert_allclose(targets[0, 0], canfield_ik(0.03, 0.5, AXIS_AZIMUTH["x"])[0], rtol=1e-12)
    np.testing.assert_allclose(targets[0, 1], canfield_ik(0.03, 0.5, AXIS_AZIMUTH["x"] + math.pi)[0], rtol=1e-12)
    assert not np.allclose(targets[0, 0], targets[0, 1])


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


def _dense_cycle_feasible(params, roles, fraction=1.0, n=512):
    """Independent check of many sets (N, 8) at once: Eqs. 2-3 at n instants of ``fraction`` of a
    cycle, every role (group phase 0 or phi), then the IK. Returns (N,) bool."""
    h_amp, psi_amp, _, h_0, psi_0, sigma, phi, _ = (params[:, i, None] for i in range(8))
    w = 2.0 * math.pi * fraction * np.arange(n) / n  # phase, whatever f is
    ok = np.ones(len(params), bool)
    for role in roles:
        g = phi if role.group else 0.0
        _, inside = canfield_ik(h_amp * np.sin(w + g) + h_0, psi_amp * np.sin(w + g + sigma) + psi_0, role.azimuth)
        ok &= inside.all(axis=1)
    return ok


@pytest.mark.parametrize("task, seed", [("x+", 0), ("y+", 1), ("cw", 2)])
def test_feasibility_holds_over_the_whole_cycle_of_every_group(task, seed):
    """Random sets of Table I's box with phi free: cpg_feasible agrees with a dense full-cycle IK
    of every role. The sample holds sets that look feasible over half a cycle only."""
    plan = make_task(task).plan
    lo, hi = parameter_bounds(plan.sigma_sign)
    params = np.random.default_rng(seed).uniform(lo, hi, (800, len(lo)))
    checked = np.array([cpg_feasible(p, plan.roles) for p in params])
    full = _dense_cycle_feasible(params, plan.roles)
    half = _dense_cycle_feasible(params, plan.roles, fraction=0.5, n=256)
    assert 20 < full.sum() < 200  # about 5-12 % of the box is feasible
    assert (half & ~full).sum() >= 20  # the sample can tell half a cycle from a full one
    np.testing.assert_array_equal(checked, full)


@pytest.mark.parametrize("index, value", [(0, float("nan")), (2, float("inf")), (3, 0.1), (5, 4.0), (7, 0.05)])
def test_validation_names_the_parameter_and_its_range(index, value):
    lo, hi = parameter_bounds(+1)
    params = PARAMS.copy()
    params[index] = value
    with pytest.raises(ValueError, match=rf"{PARAM_NAMES[index]} = .* outside its valid range \["):
        validate_params(params, lo, hi)
    with pytest.raises(ValueError, match="8 parameters"):
        validate_params(PARAMS[:5], lo, hi)


def test_validation_accepts_the_bounds_themselves():
    lo, hi = parameter_bounds(+1)
    np.testing.assert_array_equal(validate_params(lo, lo, hi), lo)
    np.testing.assert_array_equal(validate_params(hi, lo, hi), hi)
    noisy = hi + 1e-12  # rounding noise above every bound is put back on the bound
    np.testing.assert_array_equal(validate_params(noisy, lo, hi), hi)
    with pytest.raises(ValueError, match="h_amp"):
        validate_params(np.where(np.arange(8) == 0, hi + 1e-4, hi), lo, hi)


def test_only_a_sigma_error_points_to_the_published_tasks():
    lo, hi = parameter_bounds(+1)
    bad_sigma, bad_f = PARAMS.copy(), PARAMS.copy()
    bad_sigma[5], bad_f[2] = 4.0, 0.9
    with pytest.raises(ValueError, match=r"sigma = 4\.0 rad .*\[0, 3\.14159\].*PUBLISHED_TASK"):
        validate_params(bad_sigma, lo, hi)
    with pytest.raises(ValueError) as error:
        validate_params(bad_f, lo, hi)
    assert "f = 0.9 Hz" in str(error.value) and "PUBLISHED_TASK" not in str(error.value)
    with pytest.raises(ValueError, match=r"got shape \(5,\)"):
        validate_params(PARAMS[:5], lo, hi)
