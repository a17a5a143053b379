"""One simulated trial from the inside: activation at every control tick, the servo targets
actually applied, and the settle cache.

The applied targets are read back from ``MjData.ctrl`` after every physics step (the
simulator's frame callback at the physics rate), not recomputed from the simulator's own log.
"""

import math

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym import PUBLISHED_PARAMS
from oripixel_gym.core.constants import LEG_ANGLE_MAX, LEG_ANGLE_MIN, RETRACTED_LEG_ANGLE
from oripixel_gym.core.controller import REST, CPGController
from oripixel_gym.core.geometry import top_plate_rest_z, yaw_of
from oripixel_gym.core.kinematics import canfield_ik

Y_SET = PUBLISHED_PARAMS["fast", "Y+"]  # drives world -Y (task y-); epsilon 0.217
STEPS_PER_TICK = 20  # 100 Hz activation on 0.5 ms physics steps
CHECKERBOARD_3X3 = np.array([0, 1, 0, 1, 0, 1, 0, 1, 0])  # role of module k = 3 ix + iy: (ix + iy) % 2


def _record_every_step(sim):
    """Wrap ``sim.run_trial``: keep the record and ``ctrl`` after every physics step."""
    applied, records = [], []
    original = sim.run_trial

    def run_trial(params, settings, frame_callback=None, frame_rate=30.0):
        record = original(params, settings, frame_callback=lambda d: applied.append(d.ctrl.copy()),
                          frame_rate=1.0 / sim.model.opt.timestep)
        records.append(record)
        return record

    sim.run_trial = run_trial
    return applied, records


def test_activation_is_the_contact_ratio_rule_at_every_tick():
    """Start 9.5 mm off centre: module (1, 0) is covered 20.5 % (< epsilon) at the start and
    crosses epsilon as the plate rocks, so activation must change during the trial."""
    env = gym.make("OriPixel-v0", task="y-", **SMALL_SURFACE, duration=0.5, settle=0.2, start_xy=(0.12, 0.1295),
                   record_trajectory=True).unwrapped
    env.reset(seed=0)
    applied, _ = _record_every_step(env.simulator)
    *_, info = env.step(Y_SET)
    traj, layout = info["trajectory"], env.simulator.layout
    active = traj["active"]
    assert active.shape == (50, 9)  # 0.5 s at 100 Hz, 3 x 3 modules
    # the pose each tick saw: the start, then the pose after the last physics step of the tick before
    pos = np.vstack([traj["start_pos"], traj["pos"][STEPS_PER_TICK - 1::STEPS_PER_TICK][:-1]])
    quat = np.vstack([traj["start_quat"], traj["quat"][STEPS_PER_TICK - 1::STEPS_PER_TICK][:-1]])
    rule = np.array([layout.contact_ratio(env.obj, p[:2], yaw_of(q)) >= Y_SET[7] for p, q in zip(pos, quat)])
    np.testing.assert_array_equal(active, rule)
    # by hand at the start: the centre (k = 4) and its neighbours (0, 1), (2, 1), (1, 2) are covered
    # 100 % / 30 % / 30 % / 39.5 %; (1, 0) 20.5 % and the corners 6-12 % stay below epsilon
    np.testing.assert_array_equal(np.flatnonzero(active[0]), [1, 4, 5, 7])
    assert (active != active[0]).any(axis=1).sum() >= 3, "activation never changed during the trial"
    # what the servos got: an active module its checkerboard group's CPG target, the others retracted
    ctrl = np.array(applied).reshape(len(traj["t"]), 9, 3)
    roles = np.where(np.repeat(rule, STEPS_PER_TICK, axis=0), CHECKERBOARD_3X3, REST)
    dt = env.simulator.model.opt.timestep
    targets = CPGController(Y_SET, env.task, layout, env.obj).role_targets(np.arange(len(ctrl)) * dt)
    expected = targets[np.arange(len(ctrl))[:, None], np.maximum(roles, 0)]
    expected[roles == REST] = RETRACTED_LEG_ANGLE
    np.testing.assert_array_equal(ctrl, expected)
    assert (ctrl[:, ~active.any(axis=0)] == RETRACTED_LEG_ANGLE).all()  # the corners never move


def _cycle_feasible(params, roles, fraction, n=512):
    """Independent check: every role inside the IK workspace over ``fraction`` of a cycle (Eqs. 2-3)."""
    h_amp, psi_amp, _, h_0, psi_0, sigma, phi, _ = params
    w = 2.0 * math.pi * fraction * np.arange(n) / n
    for role in roles:
        group_phase = phi if role.group else 0.0
        _, ok = canfield_ik(h_amp * np.sin(w + group_phase) + h_0, psi_amp * np.sin(w + group_phase + sigma) + psi_0,
                            role.azimuth)
        if not ok.all():
            return False
    return True


def test_a_set_that_leaves_the_workspace_late_in_the_cycle_is_not_simulated():
    """H = h_0 + h_amp sin(2 pi f t) = 20 mm + 20 mm sin(...) stays >= 20 mm over the first half
    cycle and reaches 0 at three quarters: infeasible, though half a cycle looks fine."""
    env = gym.make("OriPixel-v0", task="x+", **SMALL_SURFACE, duration=1.3, settle=0.1).unwrapped
    late_exit = np.array([0.02, 0.4, 0.8, 0.02, 0.0, 1.3, 0.0, 0.2])
    roles = env.task.plan.roles
    assert _cycle_feasible(late_exit, roles, 0.5) and not _cycle_feasible(late_exit, roles, 1.0)
    env.reset(seed=0)
    applied, records = _record_every_step(env.simulator)
    *_, info = env.step(late_exit)
    # if a trial ran anyway, its servo targets must hold no NaN (MuJoCo zeroes every ctrl on a NaN one)
    if records:
        dt = env.simulator.model.opt.timestep
        controls = records[0].controls(CPGController(late_exit, env.task, env.simulator.layout, env.obj), dt)
        assert np.isfinite(controls).all(), "a trial ran with NaN servo targets"
        assert env.simulator.data.warning[mujoco.mjtWarning.mjWARN_BADCTRL].number == 0
    assert info["feasible"] is False and info["J"] == 1.0 and not records


def test_a_feasible_trial_applies_finite_targets_inside_the_workspace():
    env = gym.make("OriPixel-v0", task="y-", **SMALL_SURFACE, duration=0.3, settle=0.2).unwrapped
    env.reset(seed=0)
    applied, records = _record_every_step(env.simulator)
    *_, info = env.step(Y_SET)
    ctrl = np.array(applied)
    assert info["feasible"] and len(records) == 1 and ctrl.shape == (600, 27)
    assert np.isfinite(ctrl).all()
    driven = ctrl[ctrl != RETRACTED_LEG_ANGLE]
    assert driven.size and driven.min() > LEG_ANGLE_MIN and driven.max() < LEG_ANGLE_MAX
    assert env.simulator.data.warning[mujoco.mjtWarning.mjWARN_BADCTRL].number == 0


def test_each_start_pose_is_settled_once_and_reused():
    env = gym.make("OriPixel-v0", task="y-", **SMALL_SURFACE, duration=0.1, settle=0.2).unwrapped
    sim = env.simulator
    settled = []
    original = sim._settle

    def counting_settle(start_xy, start_yaw, settle_duration):
        settled.append((float(start_xy[0]), float(start_xy[1])))
        return original(start_xy, start_yaw, settle_duration)

    sim._settle = counting_settle
    starts = [(0.12, 0.12), (0.09, 0.15)]
    rewards = {xy: [] for xy in starts}
    rest_z = top_plate_rest_z() + 0.005  # object ii (10 mm thick) lying on the plates at rest
    for _ in range(2):
        for xy in starts:
            obs, _ = env.reset(seed=0, options={"start_xy": xy})
            centre, _ = sim.object_pose()
            assert centre[:2] == pytest.approx(xy, abs=1e-3), "not settled at its own start"
            assert centre[2] == pytest.approx(rest_z, abs=1e-3)
            assert tuple(obs[4:6]) == xy
            rewards[xy].append(env.step(Y_SET)[1])
    assert len(sim.settle_cache) == 2
    assert sorted(settled) == sorted(starts), f"settle computed {len(settled)} times for 2 poses"
    for xy in starts:  # a reused settled state gives the same trial bit for bit
        assert rewards[xy][0] == rewards[xy][1]
    assert rewards[starts[0]][0] != rewards[starts[1]][0]
