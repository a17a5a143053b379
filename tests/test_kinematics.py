"""Canfield IK (Eq. 1), its workspace and the servo calibration map."""

import math

import mujoco
import numpy as np
import pytest

from oripixel_gym.core import constants as C
from oripixel_gym.core.config import SurfaceConfig
from oripixel_gym.core.geometry import B_JOINT_HEIGHT
from oripixel_gym.core.kinematics import (
    canfield_fk_top_pose,
    canfield_ik,
    knee_positions,
    servo_calibration_deg,
    servo_calibration_inverse,
    workspace_map,
)
from oripixel_gym.sim.model import build_model


def test_level_pose_has_closed_form_angles():
    heights = np.array([0.02, 0.0356, 0.05])
    theta, ok = canfield_ik(heights, 0.0, 0.3)
    assert ok.all()
    expected = np.arcsin(heights / (2 * C.LINK_LENGTH))
    np.testing.assert_allclose(theta, np.repeat(expected[:, None], 3, axis=1), atol=1e-12)


def test_ik_closes_the_linkage():
    """Knees from the IK angles lie on the mid-plane at link length from the mirrored top joints."""
    rng = np.random.default_rng(0)
    h = rng.uniform(0.02, 0.05, 200)
    psi = rng.uniform(-0.5, 0.5, 200)
    delta = rng.uniform(0, 2 * np.pi, 200)
    theta, ok = canfield_ik(h, psi, delta)
    assert ok.mean() > 0.5
    knees = knee_positions(theta[ok])
    centre, normal = canfield_fk_top_pose(h[ok], psi[ok], delta[ok])
    # top joints: the base joints mirrored through the mid-plane (normal n, offset r0 / 2)
    az = np.asarray(C.IK_LEG_AZIMUTHS)
    base = np.stack([C.JOINT_RADIUS * np.cos(az), C.JOINT_RADIUS * np.sin(az), np.zeros(3)], axis=-1)
    n = centre / np.linalg.norm(centre, axis=-1, keepdims=True)
    half = np.linalg.norm(centre, axis=-1)[:, None] / 2
    dist = base[None] @ n[..., None]
    top = base[None] - 2 * (dist - half[..., None]) * n[:, None, :]
    np.testing.assert_allclose(np.linalg.norm(knees - top, axis=-1), C.LINK_LENGTH, atol=1e-9)
    np.testing.assert_allclose(np.degrees(np.arccos(normal[:, 2])), np.degrees(np.abs(psi[ok])), atol=1e-9)


def test_fk_normal_and_centre_tilt_towards_the_azimuth():
    """psi = 0.5 rad: the normal is (sin psi cos delta, sin psi sin delta, cos psi) and O_R lies at
    height H, offset H tan(psi / 2) towards delta."""
    centre, normal = canfield_fk_top_pose(np.full((2, 3), 0.03), 0.5, np.array([0.0, math.pi / 2, math.pi]))
    assert centre.shape == normal.shape == (2, 3, 3)
    s, c, off = 0.479425538604203, 0.8775825618903728, 0.007660257636631088
    np.testing.assert_allclose(normal[1], [[s, 0, c], [0, s, c], [-s, 0, c]], atol=1e-15)
    np.testing.assert_allclose(centre[0], [[off, 0, 0.03], [0, off, 0.03], [-off, 0, 0.03]], atol=1e-15)


def test_workspace_limits_reject_unreachable_poses():
    _, ok = canfield_ik([0.07, 0.001, 0.035], [0.0, 0.0, 1.4], 0.0)
    assert not ok.any()  # too high, too low, too tilted
    theta, ok = canfield_ik(0.035, 0.2, 1.0)
    assert ok and np.all((theta > C.LEG_ANGLE_MIN) & (theta < C.LEG_ANGLE_MAX))


def test_servo_calibration_maps_ik_range_onto_servo_range():
    np.testing.assert_allclose(servo_calibration_deg(np.radians([0.0, 45.0, 90.0])), [6.0, 33.0, 60.0])
    theta = np.radians([3.0, 47.0, 88.0])
    np.testing.assert_allclose(servo_calibration_inverse(servo_calibration_deg(theta)), theta)


def test_workspace_expands_then_contracts(tmp_path):
    ws = workspace_map(n_inclination=46, n_azimuth=60, n_heights=8)
    assert ws.reachable.shape == (3, 46, 60)
    np.testing.assert_allclose(ws.azimuth[[0, 1, -1]], [0.0, math.pi / 30, 59 * math.pi / 30], rtol=1e-14)
    np.testing.assert_allclose(ws.inclination[[0, 1, -1]], [0.0, math.pi / 90, math.pi / 2], rtol=1e-14)
    assert ws.reachable[1, 0].all() and not ws.reachable[:, -1].any()  # level everywhere, 90 deg nowhere
    # three legs 120 deg apart: the region repeats every third of a turn
    np.testing.assert_array_equal(ws.max_inclination(), np.roll(ws.max_inclination(), 20, axis=1))
    area = ws.reachable.sum(axis=(1, 2))
    assert area[1] > area[0] and area[1] > area[2]  # Fig. 2(b)
    assert ws.max_inclination().shape == (3, 60)
    path = ws.save_plot(tmp_path / "ws.png")
    assert path.stat().st_size > 10_000


@pytest.mark.parametrize("height, psi, delta", [(0.030, 0.0, 0.0), (0.040, 0.25, math.radians(60)),
                                                (0.035, 0.30, math.radians(150)), (0.025, 0.20, math.radians(250))])
def test_simulated_plate_reaches_the_ik_pose(height, psi, delta):
    """Independent check: servo targets from the IK, then the simulated linkage's plate pose."""
    config = SurfaceConfig(rows=1, cols=1, servo_kp=50.0, joint_stiffness=0.0)
    model = build_model(config, None)
    data = mujoco.MjData(model)
    theta, ok = canfield_ik(height, psi, delta)
    assert ok
    data.ctrl[:] = theta
    mujoco.mj_step(model, data, nstep=int(1.5 / model.opt.timestep))
    plate = data.body("m0_0_plate")
    z_axis = plate.xmat.reshape(3, 3)[:, 2]
    assert plate.xpos[2] - B_JOINT_HEIGHT == pytest.approx(height, abs=0.5e-3)
    assert math.degrees(math.acos(z_axis[2])) == pytest.approx(math.degrees(psi), abs=1.0)
    if psi > 0:
        world_azimuth = math.atan2(z_axis[1], z_axis[0])
        expected = delta + C.IK_FRAME_YAW
        assert math.degrees(math.remainder(world_azimuth - expected, 2 * math.pi)) == pytest.approx(0.0, abs=3.0)
