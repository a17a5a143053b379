"""Actuation as a setting: the ideal servo is today's plain position actuator, the xl320 preset limits
its torque, a latency delays, explicit settings override the preset, and the servos are drawn per episode."""

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym import PUBLISHED_PARAMS
from oripixel_gym.core import constants as C
from oripixel_gym.core.config import ACTUATION_PRESETS, XL320_STALL_TORQUE, ContextRanges, EnvConfig, SurfaceConfig
from oripixel_gym.core.trial import TrialSettings
from oripixel_gym.sim.model import build_model, hold_command_history
from oripixel_gym.sim.simulation import SurfaceSimulator
from oripixel_gym.virtual.robot import build_parser

SMALL = dict(**SMALL_SURFACE, duration=0.5, settle=0.3, physics="fast")
Y_SET = np.array(PUBLISHED_PARAMS["fast", "Y+"])


@pytest.mark.parametrize("kwargs, message", [
    (dict(servo_kp=-1.0), r"servo_kp = -1.0 is outside its valid range \[0.01, 50.0\] N m/rad"),
    (dict(servo_force_limit=11.0), r"servo_force_limit = 11.0 is outside its valid range \[0.0, 10.0\] N m"),
    (dict(servo_damping="a"), r"servo_damping must be a number in \[0.0, 10.0\] N m s/rad, got 'a'"),
    (dict(servo_armature=1.0), r"servo_armature = 1.0 is outside its valid range \[0.0, 0.1\] kg m\^2"),
    (dict(servo_delay=0.2), r"servo_delay = 0.2 is outside its valid range \[0.0, 0.1\] s"),
    (dict(servo_delay_spread=0.06), r"servo_delay_spread = 0.06 is outside its valid range \[0.0, 0.05\] s"),
    (dict(servo_kp_spread=1.0), r"servo_kp_spread = 1.0 is outside its valid range \[0.0, 0.9\]"),
    (dict(servo_spread_seed=-1), r"servo_spread_seed = -1 is outside its valid range"),
    (dict(actuation="mx64"), r"actuation must be one of \('ideal', 'xl320'\), got 'mx64'"),
])
def test_bad_servo_settings_are_named(kwargs, message):
    with pytest.raises(ValueError, match=message):
        SurfaceConfig(**kwargs)


def test_bad_servo_ranges_are_named():
    with pytest.raises(ValueError, match=r"servo_kp_scale_range must be None or \(low, high\)"):
        ContextRanges(servo_kp_scale_range=(2.0, 1.0))
    with pytest.raises(ValueError, match=r"servo_delay_range needs servos with a command latency"):
        EnvConfig.from_kwargs(servo_delay_range=(0.0, 0.05))
    with pytest.raises(ValueError, match=r"servo_delay_range needs servos"):
        gym.make("OriPixel-v0", servo_delay_range=(0.0, 0.05), **SMALL)


def test_the_presets_and_explicit_settings():
    assert SurfaceConfig().servo_kp == C.SERVO_KP == 1.0  # today's default
    xl = SurfaceConfig(actuation="xl320")
    assert (xl.servo_kp, xl.servo_force_limit, xl.servo_damping) == (1.97, 0.39, 0.0327)
    assert xl.servo_armature == pytest.approx(1e-8 * 238**2, rel=1e-3)
    assert xl.servo_force_limit / xl.servo_damping == pytest.approx(114 * 2 * np.pi / 60, rel=1e-3)  # no-load speed
    explicit = SurfaceConfig(actuation="xl320", servo_kp=20.0, servo_delay=0.03)
    assert (explicit.servo_kp, explicit.servo_delay, explicit.servo_force_limit) == (20.0, 0.03, 0.39)
    assert SurfaceConfig(servo_force_limit=0.3).servo_kp == 1.0  # the ideal preset for what is not given
    assert set(ACTUATION_PRESETS) == {"ideal", "xl320"}


def test_the_ideal_servo_adds_no_limit_damping_inertia_or_delay():
    m = build_model(SurfaceConfig(rows=2, cols=2), None)
    assert not m.actuator_forcelimited.any() and not m.actuator_forcerange.any()
    assert not m.actuator_damping.any() and not m.actuator_armature.any()
    assert not m.actuator_delay.any() and m.nhistory == 0 and not m.actuator_history.any()
    np.testing.assert_array_equal(m.actuator_gainprm[:, 0], C.SERVO_KP)
    np.testing.assert_array_equal(m.actuator_biasprm[:, :3], [[0.0, -C.SERVO_KP, 0.0]] * m.nu)


def trial_forces(**kwargs) -> np.ndarray:
    config = EnvConfig.from_kwargs(task="y-", mode="fast", **SMALL, **kwargs)
    sim = SurfaceSimulator(config.surface, config.trial.obj)
    forces = []
    record = sim.run_trial(Y_SET, TrialSettings.from_config(config), frame_callback=lambda d: forces.append(
        d.actuator_force.copy()), frame_rate=1.0 / sim.model.opt.timestep)
    assert record.problem is None
    return np.array(forces)


def test_the_xl320_preset_limits_the_actuator_torque():
    limited = trial_forces(actuation="xl320")
    assert np.abs(limited).max() <= XL320_STALL_TORQUE + 1e-12
    assert np.isclose(np.abs(limited).max(), XL320_STALL_TORQUE)  # and the limit is reached
    assert np.abs(trial_forces(servo_kp=5.0)).max() > XL320_STALL_TORQUE  # a stiff ideal servo exceeds it


def step_response(delay: float, steps: int = 40) -> np.ndarray:
    """B joint angles [rad] of a bare module after its three targets step from 45 to 60 deg."""
    m = build_model(SurfaceConfig(rows=1, cols=1, physics="fast", servo_delay=delay), None)
    d = mujoco.MjData(m)
    d.ctrl[:] = C.SETTLE_LEG_ANGLE
    hold_command_history(m, d, C.SETTLE_LEG_ANGLE)
    mujoco.mj_step(m, d, nstep=400)  # at rest
    joints = m.jnt_qposadr[m.actuator_trnid[:, 0]]
    angles = []
    for _ in range(steps):
        d.ctrl[:] = np.radians(60.0)
        mujoco.mj_step(m, d)
        angles.append(d.qpos[joints].copy())
    return np.array(angles)


def test_a_latency_delays_the_step_response():
    dt, delay = 5e-3, 0.03
    prompt, delayed = step_response(0.0), step_response(delay)
    lag = int(round(delay / dt))
    rest = delayed[0]
    assert np.abs(delayed[:lag] - rest).max() < 1e-4 * np.abs(prompt[lag] - rest).max()  # nothing happens for 30 ms
    np.testing.assert_allclose(delayed[lag:], prompt[:-lag], atol=1e-4 * np.abs(prompt - rest).max())  # then the same


def test_the_settle_holds_the_command_history():
    """After the settle (which starts from a reset history) a latency changes nothing at rest."""
    states = []
    for delay in (0.0, 0.1):
        config = EnvConfig.from_kwargs(task="y-", **SMALL, actuation="xl320", servo_delay=delay)
        sim = SurfaceSimulator(config.surface, config.trial.obj)
        assert sim.reset_to_settled(config.start_xy(), 0.0, 0.3) is None
        states.append(sim.data.qpos.copy())
    np.testing.assert_allclose(states[1], states[0], atol=2e-4)


SERVO_RANGES = dict(servo_kp_scale_range=(0.5, 2.0), servo_force_limit_range=(0.2, 0.39), servo_delay_range=(0.0, 0.05),
                    servo_kp_spread_range=(0.0, 0.3))


def test_the_servos_are_drawn_per_episode_and_written_in_place():
    env = gym.make("OriPixel-v0", task="y-", actuation="xl320", **SERVO_RANGES, **SMALL).unwrapped
    draws = []
    for seed in (0, 1, 0):
        _, info = env.reset(seed=seed)
        servos = info["servos"]
        m = env.model
        gains = m.actuator_gainprm[:, 0]
        assert gains.mean() == pytest.approx(1.97 * servos["kp_scale"], rel=0.2) and gains.std() > 0  # spread
        np.testing.assert_array_equal(m.actuator_biasprm[:, 1], -gains)
        np.testing.assert_array_equal(m.actuator_forcerange, [[-servos["force_limit"], servos["force_limit"]]] * m.nu)
        np.testing.assert_array_equal(m.actuator_delay, servos["delay"])
        draws.append((servos, gains.copy()))
        _, _, _, _, step_info = env.step(Y_SET)
        assert step_info["healthy"]
    assert draws[0][0] != draws[1][0] and draws[0][0] == draws[2][0]
    np.testing.assert_array_equal(draws[0][1], draws[2][1])
    assert not np.array_equal(draws[0][1], draws[1][1])


def test_an_in_place_draw_is_the_model_built_with_those_settings():
    env = gym.make("OriPixel-v0", task="y-", actuation="xl320", servo_kp_scale_range=(0.5, 2.0),
                   servo_force_limit_range=(0.2, 0.39), servo_delay_range=(0.0, 0.05), **SMALL).unwrapped
    _, info = env.reset(seed=3)
    servos = info["servos"]
    built = build_model(SurfaceConfig(rows=3, cols=3, physics="fast", actuation="xl320",
                                      servo_kp=1.97 * servos["kp_scale"], servo_force_limit=servos["force_limit"],
                                      servo_delay=servos["delay"]), env.obj)
    for name in ("actuator_gainprm", "actuator_biasprm", "actuator_forcerange", "actuator_forcelimited",
                 "actuator_delay", "actuator_damping", "actuator_armature", "actuator_history"):
        np.testing.assert_allclose(getattr(env.model, name), getattr(built, name), rtol=1e-12, err_msg=name)


def test_no_servo_range_no_servo_draw():
    env = gym.make("OriPixel-v0", task="y-", friction_range=(0.3, 0.6), **SMALL)
    _, info = env.reset(seed=0)
    assert "servos" not in info


def test_the_virtual_robot_takes_the_servo_settings_as_options():
    args = build_parser().parse_args(["--actuation", "xl320", "--servo-delay", "0.03", "--servo-force-limit", "0.3"])
    assert (args.actuation, args.servo_delay, args.servo_force_limit) == ("xl320", 0.03, 0.3)
