"""The tick loop steps in C (``mujoco.rollout`` per control tick) and gives what one ``mj_step`` at a
time gives, bit for bit: the poses after every step, the final state, the warning counters, the
frames; also when a step raises a MuJoCo warning mid-tick (the rollout stops there and the tick is
stepped again one step at a time) and for a cloth (pose from every step's qpos). The activation it
asks for at every tick is the contact-ratio rule at every pose, though the ratios are computed only
where the rule can have changed."""

import math

import mujoco
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

from oripixel_gym import PUBLISHED_PARAMS
from oripixel_gym.core.config import EnvConfig, SurfaceConfig
from oripixel_gym.core.controller import ContactActivation, CPGController, SurfaceLayout, module_targets
from oripixel_gym.core.objects import BoxObject, ClothObject, CylinderObject
from oripixel_gym.core.trial import TrialSettings, over_surface
from oripixel_gym.sim.health import ConstraintMonitor
from oripixel_gym.sim.simulation import STATE_SPEC, SurfaceSimulator

PARAMS = PUBLISHED_PARAMS["fast", "Y+"]


def one_step_at_a_time(sim, n_steps, per_tick, tick_controls, constraints, frame_callback, steps_per_frame,
                       watch_off_surface):
    """The loop as it reads: per tick the pose, the constraints (while over the surface) and the
    targets, then per physics step ctrl, ``mj_step``, the pose and the frame."""
    d = sim.data
    pos, quat = np.empty((n_steps, 3)), np.empty((n_steps, 4))
    for tick, first in enumerate(range(0, n_steps, per_tick)):
        last = min(first + per_tick, n_steps)
        centre, q = sim.object_pose()
        if watch_off_surface or over_surface(sim.config, centre):
            constraints.observe(d)
        controls = tick_controls(tick, first, last, centre, q)
        for i, k in enumerate(range(first, last)):
            d.ctrl[:] = controls[i]
            mujoco.mj_step(sim.model, d)
            pos[k], quat[k] = sim.object_pose()
            if frame_callback is not None and k % steps_per_frame == 0:
                frame_callback(d)
    return pos, quat


def trial_controls(sim, settings, n_steps, nan_at=None):
    """The tick callback of a trial of ``PARAMS`` (activation from the pose at every tick); a NaN
    target at step ``nan_at`` (MuJoCo warns BADCTRL)."""
    controller = CPGController(PARAMS, settings.task, sim.layout, sim.obj)
    role_targets = controller.role_targets(np.arange(n_steps) * sim.model.opt.timestep)

    def tick_controls(tick, first, last, centre, q):
        roles = sim.module_roles(controller, settings, centre, q)
        controls = module_targets(role_targets[first:last], roles).reshape(last - first, -1)
        if nan_at is not None and first <= nan_at < last:
            controls[nan_at - first, 0] = np.nan
        return controls

    return tick_controls


def both_loops(sim, settings, n_steps, per_tick, frame_rate=None, nan_at=None, watch_off_surface=True):
    """(poses, state, warnings, frames, constraints) of the reference loop and of ``run_ticks`` from
    the same settled state."""
    m, d = sim.model, sim.data
    sim.reset_to_settled(settings.start_xy, settings.start_yaw, settings.settle)
    start = np.empty(mujoco.mj_stateSize(m, STATE_SPEC))
    mujoco.mj_getState(m, d, start, STATE_SPEC)
    steps_per_frame = None if frame_rate is None else max(1, int(round(1.0 / (frame_rate * m.opt.timestep))))
    results = []
    for lean in (False, True):
        mujoco.mj_setState(m, d, start, STATE_SPEC)
        mujoco.mj_forward(m, d)
        d.warning.number[:] = 0
        frames = []

        def callback(data, frames=frames):
            frames.append((data.time, data.qpos.copy()))

        constraints = ConstraintMonitor()
        controls = trial_controls(sim, settings, n_steps, nan_at)
        if lean:
            kwargs = {} if frame_rate is None else {"frame_callback": callback, "frame_rate": frame_rate}
            pos, quat = sim.run_ticks(n_steps, per_tick, controls, constraints, watch_off_surface=watch_off_surface,
                                      **kwargs)
        else:
            pos, quat = one_step_at_a_time(sim, n_steps, per_tick, controls, constraints,
                                           None if frame_rate is None else callback, steps_per_frame, watch_off_surface)
        state = np.empty_like(start)
        mujoco.mj_getState(m, d, state, STATE_SPEC)
        results.append((pos, quat, state, d.warning.number.copy(), frames,
                        (constraints.max_penetration, constraints.max_weld_error)))
    return results


def assert_same(reference, lean):
    for a, b in zip(reference, lean):
        if isinstance(a, list):
            assert len(a) == len(b)
            for (ta, qa), (tb, qb) in zip(a, b):
                assert ta == tb
                np.testing.assert_array_equal(qa, qb)
        else:
            np.testing.assert_array_equal(a, b)


@pytest.fixture(scope="module")
def small():
    config = EnvConfig.from_kwargs(**SMALL_SURFACE, physics="fast", task="y-", duration=0.3, settle=0.2)
    sim = SurfaceSimulator(config.surface, config.trial.obj)
    return sim, TrialSettings.from_config(config)


@pytest.mark.parametrize("per_tick, frame_rate, watch", [(2, None, True), (5, None, False), (3, 30.0, True),
                                                          (2, 1000.0, False)])
def test_run_ticks_is_one_step_at_a_time(small, per_tick, frame_rate, watch):
    sim, settings = small
    reference, lean = both_loops(sim, settings, 37, per_tick, frame_rate, watch_off_surface=watch)  # a short last tick
    assert_same(reference, lean)
    assert (reference[3] == 0).all()
    if frame_rate is not None:
        assert len(lean[4]) > 3


@pytest.mark.parametrize("frame_rate", [None, 1000.0])
def test_a_warning_mid_tick_is_stepped_as_the_physics_did(small, frame_rate):
    sim, settings = small
    reference, lean = both_loops(sim, settings, 30, 5, frame_rate, nan_at=12)  # the tick of steps 10 .. 14
    assert reference[3][mujoco.mjtWarning.mjWARN_BADCTRL] == 1
    assert_same(reference, lean)


def test_servos_with_a_command_latency():
    """The xl320 servos hold a command history (mjSTATE_HISTORY): it goes into every rollout's state."""
    config = EnvConfig.from_kwargs(**SMALL_SURFACE, physics="fast", task="y-", duration=0.3, settle=0.2,
                                   actuation="xl320", servo_delay=0.012)
    sim = SurfaceSimulator(config.surface, config.trial.obj)
    assert sim.model.nhistory > 0
    reference, lean = both_loops(sim, TrialSettings.from_config(config), 40, 2)
    assert_same(reference, lean)


def test_a_cloth_pose_from_every_steps_qpos():
    config = EnvConfig.from_kwargs(**{**SMALL_SURFACE, "obj": ClothObject((0.40, 0.40), 0.28, resolution=(6, 6))},
                                   physics="fast", task="y-", duration=0.1, settle=0.1)
    sim = SurfaceSimulator(config.surface, config.trial.obj)
    assert sim.records_qpos
    reference, lean = both_loops(sim, TrialSettings.from_config(config), 12, 4)
    assert_same(reference, lean)


# --- the activation, computed only where it can have changed ------------------------------------------
FOOTPRINTS = [BoxObject((0.30, 0.30, 0.01), 0.25), BoxObject((0.07, 0.23, 0.01), 0.1),
              CylinderObject(0.06, 0.05, 0.1, upright=True), CylinderObject(0.03, 0.2, 0.1, upright=False)]


@pytest.mark.parametrize("obj", FOOTPRINTS, ids=lambda o: type(o).__name__)
def test_the_contact_ratio_moves_no_more_than_its_bound(obj):
    """A footprint moved rigidly by at most ``m`` at every point changes no plate's ratio by more
    than the margin whose free move is ``m`` (SurfaceLayout.ratio_free_move)."""
    layout = SurfaceLayout.from_config(SurfaceConfig())
    rng = np.random.default_rng(1)
    reach = math.hypot(*obj.footprint_xy) / 2.0
    for _ in range(150):
        centre, yaw = rng.uniform(0.0, 0.48, 2), rng.uniform(-math.pi, math.pi)
        margin = rng.uniform(1e-4, 0.3)
        move = layout.ratio_free_move(margin)
        turn = rng.uniform(-1.0, 1.0) * move / reach
        shift = rng.normal(size=2)
        shift *= (move - reach * abs(turn)) / np.linalg.norm(shift)
        before = layout.contact_ratio(obj, centre, yaw)
        after = layout.contact_ratio(obj, centre + shift, yaw + turn)
        assert np.abs(after - before).max() <= margin


@pytest.mark.parametrize("obj", FOOTPRINTS, ids=lambda o: type(o).__name__)
@pytest.mark.parametrize("epsilon", [0.1, 0.217, 0.5])
def test_the_activation_is_the_contact_ratio_rule_at_every_pose(obj, epsilon):
    """Along random walks of the pose (steps of up to 1 mm and 5 mrad): ContactActivation is the
    rule ``contact_ratio >= epsilon`` at every pose, and most poses did not need the ratios."""
    layout = SurfaceLayout.from_config(SurfaceConfig())
    rng = np.random.default_rng(2)
    activation, reused = ContactActivation(layout, obj, epsilon), 0
    ratio = layout.contact_ratio
    for walk in range(8):
        centre, yaw = rng.uniform(0.05, 0.43, 2), rng.uniform(-math.pi, math.pi)
        for _ in range(60):
            centre = centre + rng.uniform(-1e-3, 1e-3, 2) * rng.choice([0.0, 0.05, 1.0])
            yaw = math.remainder(yaw + rng.uniform(-5e-3, 5e-3), 2.0 * math.pi)
            pose_before = activation._pose
            np.testing.assert_array_equal(activation(centre, yaw), ratio(obj, centre, yaw) >= epsilon)
            reused += activation._pose is pose_before
    assert reused > 100  # of 480 poses
