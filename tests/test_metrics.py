"""Trajectory metrics and the cost J (Eq. 4) on synthetic trajectories with known poses.

Every expected number below is worked out by hand from the trajectory in ``_trajectory`` (written
out next to each assertion); none is recomputed with the expressions under test.
"""

import math

import numpy as np
import pytest

from oripixel_gym.core.config import SurfaceConfig
from oripixel_gym.core.constants import MODE_WEIGHTS
from oripixel_gym.core.cpg import parameter_bounds
from oripixel_gym.core.metrics import METRIC_NAMES, Trajectory, cost_terms, trajectory_metrics
from oripixel_gym.core.objects import OBJECTS
from oripixel_gym.core.tasks import make_task
from oripixel_gym.core.trial import (
    TrialSettings,
    context_observation,
    infeasible_result,
    object_left_surface,
    score_trial,
    trial_spaces,
)

DURATION = 2.0  # s
START_POS = np.array([0.24, 0.36, 0.05])
START_YAW = 0.1
# Five samples (t = 0.4 ... 2.0 s): offsets from the start, and roll / pitch / yaw.
DX = [0.002, 0.004, 0.006, 0.008, 0.010]
DY = [-0.008, -0.016, -0.024, -0.032, -0.040]
DZ = [0.002, -0.003, 0.001, 0.0, 0.0015]  # largest |dz| is the dip, 3 mm
ROLL = [0.02, -0.08, 0.05, 0.01, 0.0]  # largest |roll| is negative, 0.08 rad
PITCH = [0.03, 0.01, -0.06, 0.02, 0.0]  # 0.06 rad
YAW = [0.10, 0.12, 0.15, 0.20, 0.30]  # yaw change 0.2 rad (counter-clockwise)


def rpy_quat(roll, pitch, yaw):
    """Unit quaternion (w, x, y, z) of yaw about z, then pitch about y, then roll about x (z-y-x)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return np.array([cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                     cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy])


def _trajectory(yaw=YAW):
    pos = START_POS + np.stack([DX, DY, DZ], axis=1)
    quat = np.array([rpy_quat(r, p, y) for r, p, y in zip(ROLL, PITCH, yaw)])
    return Trajectory(np.linspace(0.4, DURATION, 5), pos, quat)


def _metrics(task, traj=None, start_yaw=START_YAW):
    return trajectory_metrics(make_task(task), traj or _trajectory(), START_POS, rpy_quat(0.0, 0.0, start_yaw),
                              DURATION)


def test_translation_metrics_have_their_units():
    m = _metrics("y-")
    assert set(m) == set(METRIC_NAMES)
    assert m["v"] == pytest.approx(0.02, abs=1e-15)  # 40 mm along -Y in 2 s
    assert m["speed"] == pytest.approx(0.0206155281280883, rel=1e-12)  # sqrt(10^2 + 40^2) mm / 2 s
    assert m["omega"] == pytest.approx(0.1, rel=1e-12)  # |0.2 rad| / 2 s
    assert m["max_roll"] == pytest.approx(0.08, rel=1e-12)
    assert m["max_pitch"] == pytest.approx(0.06, rel=1e-12)
    assert m["max_z"] == pytest.approx(0.003, rel=1e-12)
    assert m["z_std"] == pytest.approx(0.00177763888346, rel=1e-9)  # sqrt(3.16e-6) m: differs from max_z
    assert m["displacement_x"] == pytest.approx(0.01, rel=1e-12)
    assert m["displacement_y"] == pytest.approx(-0.04, rel=1e-12)
    assert m["yaw_change"] == pytest.approx(0.2, rel=1e-12)


@pytest.mark.parametrize("task, v", [("y-", 0.02), ("y+", -0.02), ("x+", 0.005), ("x-", -0.005)])
def test_speed_is_signed_along_the_task_direction(task, v):
    """Going the wrong way scores a negative v; turning costs the same either way."""
    m = _metrics(task)
    assert m["v"] == pytest.approx(v, abs=1e-15)
    assert m["omega"] == pytest.approx(0.1, rel=1e-12)


def test_translation_omega_is_the_magnitude_of_the_turn():
    m = _metrics("x+", _trajectory(yaw=[0.1, 0.05, 0.0, -0.05, -0.1]))
    assert m["yaw_change"] == pytest.approx(-0.2, rel=1e-12)
    assert m["omega"] == pytest.approx(0.1, rel=1e-12)


@pytest.mark.parametrize("task, omega", [("ccw", 0.1), ("cw", -0.1)])
def test_rotation_metrics_follow_the_commanded_sense(task, omega):
    """Rotation: v is the planar distance per second, omega the turn in the commanded sense."""
    m = _metrics(task)
    assert m["v"] == pytest.approx(0.0206155281280883, rel=1e-12)
    assert m["omega"] == pytest.approx(omega, rel=1e-12)
    clockwise = _metrics(task, _trajectory(yaw=[0.1, 0.05, 0.0, -0.05, -0.1]))
    assert clockwise["omega"] == pytest.approx(-omega, rel=1e-12)


def test_yaw_change_unwraps_across_pi():
    """A turn from 3.0 to 3.3 rad (wrapped to -2.98) is +0.3 rad, not -5.98."""
    m = _metrics("ccw", _trajectory(yaw=[3.05, 3.1, 3.15, 3.2, 3.3]), start_yaw=3.0)
    assert m["yaw_change"] == pytest.approx(0.3, rel=1e-9)
    assert m["omega"] == pytest.approx(0.15, rel=1e-9)


def test_cost_terms_weigh_every_metric_with_its_own_weight():
    terms = cost_terms(_metrics("y-"), (-2.0, 0.5, 3.0, 10.0))
    assert terms["alpha_v"] == pytest.approx(-0.04, rel=1e-12)  # -2 * 0.02 m/s
    assert terms["beta_omega"] == pytest.approx(0.05, rel=1e-12)  # 0.5 * 0.1 rad/s
    assert terms["gamma_tilt"] == pytest.approx(0.42, rel=1e-12)  # 3 * (0.08 + 0.06) rad
    assert terms["varsigma_z"] == pytest.approx(0.03, rel=1e-12)  # 10 * 0.003 m (max |dz|, not its std)
    assert set(terms) == {"alpha_v", "beta_omega", "gamma_tilt", "varsigma_z"}


def _score(task, mode):
    settings = TrialSettings(make_task(task), MODE_WEIGHTS[mode], duration=DURATION, record_trajectory=True)
    active = np.ones((10, 25), bool)
    return score_trial(settings, SurfaceConfig(), np.zeros(8), _trajectory(), START_POS,
                       rpy_quat(0.0, 0.0, START_YAW), active)


def test_smooth_mode_cost_is_eq_4():
    """J = -0.2 v + 0.3 omega + 0.3 (max|roll| + max|pitch|) + 0.3 max|dz|, worked out by hand."""
    result = _score("y-", "smooth")
    # -0.2 * 0.02 + 0.3 * 0.1 + 0.3 * 0.14 + 0.3 * 0.003 = -0.004 + 0.03 + 0.042 + 0.0009
    assert result.info["J"] == pytest.approx(0.0689, rel=1e-12)
    assert result.reward == pytest.approx(-0.0689, rel=1e-12)
    assert result.info["reward_terms"] == pytest.approx(
        {"alpha_v": 0.004, "beta_omega": -0.03, "gamma_tilt": -0.042, "varsigma_z": -0.0009}, rel=1e-12)
    assert result.info["weights"] == (-0.2, 0.3, 0.3, 0.3)
    assert result.info["mean_active_modules"] == 25.0
    np.testing.assert_array_equal(result.info["trajectory"]["pos"], _trajectory().pos)


@pytest.mark.parametrize("task, cost", [("ccw", 0.0206155281280883 - 0.1), ("cw", 0.0206155281280883 + 0.1)])
def test_rotation_mode_cost_rewards_turning_the_right_way(task, cost):
    """Rotation weights (1, -1, 0, 0): J = planar speed - omega; the trajectory turns ccw."""
    result = _score(task, "rotation")
    assert result.info["J"] == pytest.approx(cost, rel=1e-12)


def test_fast_mode_cost_is_minus_the_speed():
    assert _score("y-", "fast").info["J"] == pytest.approx(-0.02, rel=1e-12)
    assert _score("y+", "fast").info["J"] == pytest.approx(0.02, rel=1e-12)


def test_a_scored_trial_reports_activity_and_keeps_the_trajectory_only_when_asked():
    settings = TrialSettings(make_task("y-"), MODE_WEIGHTS["fast"], duration=DURATION)
    active = np.zeros((4, 25), bool)
    for tick, n in enumerate((1, 2, 3, 4)):
        active[tick, :n] = True
    params = np.linspace(0.1, 0.8, 8)
    result = score_trial(settings, SurfaceConfig(), params, _trajectory(), START_POS, rpy_quat(0, 0, START_YAW), active)
    info = result.info
    assert info["mean_active_modules"] == 2.5 and info["feasible"] is True and info["object_left_surface"] is False
    assert info["task"] == "y-" and "trajectory" not in info and info["v"] == pytest.approx(0.02, abs=1e-15)
    np.testing.assert_array_equal(info["params"], params)
    params[0] = 9.0
    assert info["params"][0] == 0.1  # a copy


def test_an_infeasible_set_is_answered_with_j_1_and_nothing_moved():
    settings = TrialSettings(make_task("cw"), MODE_WEIGHTS["smooth"], duration=DURATION)
    params = np.linspace(0.1, 0.8, 8)
    result = infeasible_result(settings, params)
    info = result.info
    assert result.reward == -1.0 and info["J"] == 1.0
    assert {name: info[name] for name in METRIC_NAMES} == {name: 0.0 for name in METRIC_NAMES}
    assert info["reward_terms"] == {"alpha_v": 0.0, "beta_omega": 0.0, "gamma_tilt": 0.0, "varsigma_z": 0.0}
    assert info["feasible"] is False and info["object_left_surface"] is False
    assert info["mean_active_modules"] == 0.0 and info["task"] == "cw" and info["weights"] == (-0.2, 0.3, 0.3, 0.3)
    np.testing.assert_array_equal(info["params"], params)


def test_object_left_surface_past_the_outer_plate_edges_or_down_to_the_bases():
    """3 rows x 4 columns: centres span x 0..0.36 m, y 0..0.24 m; plates reach 50 mm further;
    B joints (the module bases' tops) at z = 40 mm."""
    surface = SurfaceConfig(rows=3, cols=4)
    cases = {(0.1, 0.1, 0.09): False, (-0.0499, 0.1, 0.09): False, (-0.0501, 0.1, 0.09): True,
             (0.4099, 0.1, 0.09): False, (0.4101, 0.1, 0.09): True, (0.1, -0.0501, 0.09): True,
             (0.3, 0.2899, 0.09): False, (0.3, 0.2901, 0.09): True, (0.1, 0.1, 0.0401): False,
             (0.1, 0.1, 0.0399): True}
    for pos, left in cases.items():
        trajectory = np.array([[0.1, 0.1, 0.09], pos, [0.1, 0.1, 0.09]])
        assert object_left_surface(surface, trajectory) is left, pos


def test_context_observation_is_the_trial_setting():
    surface = SurfaceConfig(rows=3, cols=3, friction=0.4)
    for task, tail in (("y-", [0.0, -1.0, 0.0]), ("x+", [1.0, 0.0, 0.0]), ("cw", [0.0, 0.0, -1.0]),
                       ("ccw", [0.0, 0.0, 1.0])):
        settings = TrialSettings(make_task(task), MODE_WEIGHTS["fast"], start_xy=(0.1, 0.2), start_yaw=0.3)
        obs = context_observation(OBJECTS["ii"], settings, surface)  # 200 x 200 x 10 mm, 172 g
        assert obs.dtype == np.float64
        np.testing.assert_allclose(obs, [0.2, 0.2, 0.01, 0.172, 0.1, 0.2, 0.3, 0.4, *tail], rtol=1e-15)


def test_trial_spaces_bound_the_action_by_table_1_and_the_context_by_the_surface():
    surface = SurfaceConfig(rows=3, cols=4)
    action, observation = trial_spaces(surface, parameter_bounds(-1))
    assert action.dtype == observation.dtype == np.float64 and action.shape == (8,) and observation.shape == (11,)
    np.testing.assert_array_equal(action.low, [0.005, 0.35, 0.1, 0.02, -0.26, math.pi, 0.0, 0.1])
    np.testing.assert_array_equal(action.high, [0.04, 0.79, 0.8, 0.04, 0.26, 2 * math.pi, 2 * math.pi, 0.5])
    extent = 0.48  # the longer side: 4 modules x 120 mm
    np.testing.assert_allclose(observation.low, [0, 0, 0, 0, -extent, -extent, -math.pi, 0, -1, -1, -1], rtol=1e-15)
    np.testing.assert_allclose(observation.high, [5, 5, 5, 100, extent, extent, math.pi, 10, 1, 1, 1], rtol=1e-15)
