"""The reduced model (``physics="reduced"``, oripixel_gym.sim.reduced) and the decisions of its gate."""

import gymnasium as gym
import mujoco
import mujoco.rollout
import numpy as np
import pytest

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym import PUBLISHED_PARAMS
from oripixel_gym.core import constants as C
from oripixel_gym.core.config import TRIAL_PARTS, EnvConfig, SurfaceConfig
from oripixel_gym.core.controller import CPGController
from oripixel_gym.core.kinematics import canfield_fk_top_pose, canfield_ik
from oripixel_gym.core.trial import TrialSettings
from oripixel_gym.experiments import reduced_gate as gate
from oripixel_gym.sim.evaluation import evaluate_trial
from oripixel_gym.sim.model import build_model
from oripixel_gym.sim.reduced import FITTED_RESPONSE, ReducedSimulator, ResponseSteps, leg_fk, plate_poses
from oripixel_gym.sim.simulation import SurfaceSimulator

from small_envs import SMALL_SURFACE


def small_trial(duration=1.0, **kwargs):
    config = EnvConfig.from_kwargs(TRIAL_PARTS, task="x+", mode="fast", physics="reduced", duration=duration,
                                   **{**SMALL_SURFACE, **kwargs})
    return SurfaceSimulator(config.surface, config.trial.obj), TrialSettings.from_config(config)


def test_the_preset_builds_plates_welded_to_mocap_targets_and_no_linkage():
    m = build_model(SurfaceConfig(rows=3, cols=3, physics="reduced"), None)
    assert (m.nmocap, m.neq, m.nv, m.nu, m.nuserdata) == (9, 9, 9 * 6, 0, 27)
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_DISCRETE and m.opt.timestep == 5e-3
    sim, _ = small_trial()
    assert type(sim) is ReducedSimulator and type(sim.clone()) is ReducedSimulator


@pytest.mark.parametrize("settings, name", [(dict(actuation="xl320"), "actuation"), (dict(servo_kp=2.0), "servo_kp"),
                                            (dict(joint_stiffness=0.3), "joint_stiffness"),
                                            (dict(plate_on_leg=True), "plate_on_leg")])
def test_the_preset_refuses_what_its_response_was_not_fitted_at(settings, name):
    with pytest.raises(ValueError, match=f"physics='reduced' models only {name} = "):
        SurfaceConfig(physics="reduced", **settings)
    SurfaceConfig(physics="reduced", servo_kp=C.SERVO_KP)  # the fitted value, given


def test_the_preset_refuses_servo_context_ranges():
    with pytest.raises(ValueError, match="servo_kp_scale_range: physics='reduced' has no servos"):
        EnvConfig.from_kwargs(physics="reduced", servo_kp_scale_range=(0.8, 1.2))


def test_plate_poses_are_the_symmetric_canfield_pose():
    height, inclination, azimuth = np.meshgrid([0.03, 0.04], [0.0, 0.3, 0.6], [0.0, 1.0, 2.5, -2.0])
    theta, feasible = canfield_ik(height, inclination, azimuth)
    assert feasible.all()
    centre, normal = leg_fk(theta)
    expected_centre, expected_normal = canfield_fk_top_pose(height, inclination, azimuth)
    np.testing.assert_allclose(centre, expected_centre, atol=1e-12)
    np.testing.assert_allclose(normal, expected_normal, atol=1e-12)
    pose = plate_poses(theta.reshape(1, -1, 3), np.zeros((theta[..., 0].size, 2)))[0]
    n = theta[..., 0].size
    pos, quat = pose[:3 * n].reshape(n, 3), pose[3 * n:].reshape(n, 4)
    rot = np.empty((n, 9))
    for k in range(n):
        mujoco.mju_quat2Mat(rot[k], quat[k])
    yaw = C.IK_FRAME_YAW
    world = np.array([[np.cos(yaw), -np.sin(yaw), 0.0], [np.sin(yaw), np.cos(yaw), 0.0], [0.0, 0.0, 1.0]])
    np.testing.assert_allclose(rot.reshape(n, 3, 3)[:, :, 2], expected_normal.reshape(n, 3) @ world.T, atol=1e-12)
    np.testing.assert_allclose(pos - [0.0, 0.0, C.SEAT_SIZE[2]], expected_centre.reshape(n, 3) @ world.T, atol=1e-12)


def test_the_response_steps_the_recurrence_whatever_the_chunks_and_holds_its_steady_state():
    rng = np.random.default_rng(0)
    start, targets = rng.uniform(0.3, 1.2, (4, 3)), rng.uniform(0.0, 1.7, (5, 4, 3))  # some beyond the servo range
    a, b, c = FITTED_RESPONSE.step_maps(5e-3)
    ry, ru, r = FITTED_RESPONSE.rate_maps()
    steps = ResponseSteps(FITTED_RESPONSE, 5e-3, 0.03)
    heave, tilt = np.full((3, 3), 1 / 3), np.eye(3) - np.full((3, 3), 1 / 3)
    decay_h, decay_t = np.exp(-5e-3 / FITTED_RESPONSE.heave_time_constant), np.exp(-5e-3 / FITTED_RESPONSE.tilt_time_constant)
    y, leads = start, []
    for u in np.clip(targets, *C.SERVO_CTRL_RANGE):  # per mode: y -> goal + decay (y - goal)
        goal = FITTED_RESPONSE.steady(u)
        y = goal + (y - goal) @ (decay_h * heave + decay_t * tilt)
        rate = (goal - y) @ heave / FITTED_RESPONSE.heave_time_constant + (goal - y) @ tilt / FITTED_RESPONSE.tilt_time_constant
        leads.append(y + 0.03 * rate)
    after, lead = steps.run(start, targets)
    np.testing.assert_allclose(after, y, atol=1e-12)
    np.testing.assert_allclose(lead, leads, atol=1e-12)
    middle, first = steps.run(start, targets[:2])
    end, rest = steps.run(middle, targets[2:])
    np.testing.assert_array_equal(end, after)
    np.testing.assert_array_equal(np.concatenate([first, rest]), lead)
    held = FITTED_RESPONSE.steady(targets[0])
    np.testing.assert_allclose(steps.run(held, np.repeat(targets[:1], 3, axis=0))[0], held, atol=1e-12)


def test_a_short_trial_moves_the_object_along_the_task_and_is_deterministic():
    sim, settings = small_trial()
    first = evaluate_trial(sim, settings, PUBLISHED_PARAMS["fast", "X+"]).info
    again = evaluate_trial(sim.clone(), settings, PUBLISHED_PARAMS["fast", "X+"]).info
    assert first["healthy"] and first["displacement_x"] > 0.005 and abs(first["displacement_y"]) < 0.2 * first[
        "displacement_x"]
    assert (first["v"], first["displacement_y"], first["max_z"]) == (again["v"], again["displacement_y"], again["max_z"])
    frames = sim.run_trial(PUBLISHED_PARAMS["fast", "X+"], settings, frame_callback=lambda d: None, frame_rate=70.0)
    assert frames.trajectory.pos[-1, 0] - frames.start_pos[0] == first["displacement_x"]  # chunks split by frames
    sim.reset_to_settled(settings.start_xy, settings.start_yaw, settings.settle)  # the response's state is settled too
    np.testing.assert_allclose(sim.data.userdata.reshape(-1, 3), FITTED_RESPONSE.steady(np.full((9, 3), 0.785398)),
                               atol=1e-5)


def test_the_goal_env_runs_on_the_preset():
    env = gym.make("OriPixelGoal-v0", physics="reduced", decision_period=0.25, record_trajectory=True, **SMALL_SURFACE)
    env.reset(seed=0)
    *_, info = env.step(env.action_space.sample() * 0)
    assert info["healthy"] and info["trajectory"]["controls"].shape == (50, 27)
    env.close()


def row(kind="published", v=0.02, x=0.1, y=0.2, healthy=True, yaw=0.0):
    return {"case": "c", "kind": kind, "v": v, "x": x, "y": y, "healthy": healthy, "feasible": True, "yaw_change": yaw}


@pytest.mark.parametrize("v_full, v_reduced, dx, passed", [
    (0.020, 0.0181, 0.0, True),  # 1.9 mm/s off, within 10 % of 20 mm/s
    (0.020, 0.0179, 0.0, False),  # 2.1 mm/s off
    (0.005, 0.0059, 0.0, True),  # slow set: 0.9 mm/s off, within 1 mm/s (10 % would be 0.5)
    (0.005, 0.0061, 0.0, False),
    (-0.004, -0.0045, 0.0, True),  # a set that goes the wrong way: the tolerance is on |v|
    (0.020, 0.020, 0.0099, True), (0.020, 0.020, 0.0101, False),  # final position within 10 mm
])
def test_a_case_passes_on_speed_and_final_position(v_full, v_reduced, dx, passed):
    verdict = gate.case_verdict(row(v=v_full), row(v=v_reduced, x=0.1 + dx))
    assert verdict["passed"] is passed


def test_an_unhealthy_trial_fails_its_case():
    assert not gate.case_verdict(row(), row(healthy=False))["passed"]
    assert not gate.case_verdict(row(healthy=False), row())["passed"]


def episodes(full, reduced):
    return ([{"variant": "fast", "success": s} for s in full] + [{"variant": "reduced", "success": s} for s in reduced])


def test_the_closed_loop_passes_within_five_points():
    assert gate.closed_loop_verdict(episodes([True] * 19 + [False], [True] * 18 + [False] * 2))["passed"]
    assert not gate.closed_loop_verdict(episodes([True] * 19 + [False], [True] * 17 + [False] * 3))["passed"]
    assert not gate.closed_loop_verdict(episodes([], []))["passed"]


def test_the_gate_needs_every_published_case_nine_tenths_of_the_random_ones_and_the_closed_loop():
    ok, bad = {"kind": "published", "passed": True}, {"kind": "published", "passed": False}
    random = [{"kind": "random", "passed": k >= 3} for k in range(30)]  # 27 of 30 pass
    closed = {"passed": True}
    assert gate.gate_verdict([ok] * 15 + random, closed)["passed"]
    assert not gate.gate_verdict([ok] * 14 + [bad] + random, closed)["passed"]
    assert not gate.gate_verdict([ok] * 15 + [{"kind": "random", "passed": k >= 4} for k in range(30)], closed)["passed"]
    assert not gate.gate_verdict([ok] * 15 + random, {"passed": False})["passed"]


def test_rollout_controls_replay_a_trial_in_bare_mujoco():
    sim, settings = small_trial(duration=0.5)
    sim.reset_to_settled(settings.start_xy, settings.start_yaw, settings.settle)
    start = np.empty(mujoco.mj_stateSize(sim.model, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_getState(sim.model, sim.data, start, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    warmstart = sim.data.qacc_warmstart.copy()
    params = PUBLISHED_PARAMS["fast", "X+"]
    record = sim.run_trial(params, settings)
    sim.reset_to_settled(settings.start_xy, settings.start_yaw, settings.settle)
    controls = sim.rollout_controls(record.controls(CPGController(params, settings.task, sim.layout, sim.obj), 5e-3))
    _, sensordata = mujoco.rollout.rollout(sim.model, sim.data, start[None], controls[None],
                                           control_spec=sim.control_spec, initial_warmstart=warmstart[None])
    np.testing.assert_array_equal(sensordata[0, :, :3], record.trajectory.pos)
