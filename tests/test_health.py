"""Simulation health: non-physical trials are reported and never scored; bad settings are refused."""

import math

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym import PUBLISHED_PARAMS, BatchEvaluator, BoxObject, CylinderObject
from oripixel_gym.core.config import EnvConfig, SurfaceConfig
from oripixel_gym.core.constants import INFEASIBLE_COST
from oripixel_gym.core.geometry import top_plate_rest_z
from oripixel_gym.sim.health import LIMITS, TrialHealth, settle_problem

Y_SET = PUBLISHED_PARAMS["fast", "Y+"]  # drives world -Y in our model


def healthy_figures(**change) -> TrialHealth:
    values = dict(max_object_speed=0.2, max_rise=0.012, max_penetration=0.001, max_weld_error=0.03, finite=True,
                  warnings=None, settle=None)
    values.update(change)
    return TrialHealth(**values)


@pytest.mark.parametrize("change,reason", [
    (dict(max_object_speed=1.5), "object moved at 1.5 m/s"),
    (dict(max_rise=0.07), "object rose 70 mm"),
    (dict(max_penetration=0.008), "penetrates a plate by 8.0 mm"),
    (dict(max_weld_error=0.5), "welds violated by 0.5"),
    (dict(finite=False), "non-finite"),
    (dict(warnings="MuJoCo warning(s) BADQACC (the physics diverged)"), "BADQACC"),
    (dict(settle="the settle moved the object 40.0 mm"), "settle: the settle moved"),
])
def test_each_bound_names_its_reason(change, reason):
    assert healthy_figures().problem() is None
    assert reason in healthy_figures(**change).problem()


def test_settle_problems():
    rest_z = top_plate_rest_z() + 0.005
    assert settle_problem(np.array([0.24, 0.12, rest_z]), 0.01, (0.24, 0.12), 0.0, 0.01) is None
    assert "moved the object 20.0 mm" in settle_problem(np.array([0.26, 0.12, rest_z]), 0.0, (0.24, 0.12), 0.0, 0.01)
    assert "from resting on the plates" in settle_problem(np.array([0.0, 0.0, 0.111]), 0.0, (0.0, 0.0), 0.0, 0.01)
    assert "turned the object" in settle_problem(np.array([0.24, 0.12, rest_z]), 0.3, (0.24, 0.12), 0.0, 0.01)


@pytest.mark.parametrize("physics", ["paper", "fast"])
def test_published_set_is_healthy_with_its_figures(physics):
    env = gym.make("OriPixel-v0", task="y-", duration=0.5, settle=0.2, physics=physics, **SMALL_SURFACE)
    env.reset(seed=0)
    _, reward, _, _, info = env.step(Y_SET)
    assert info["healthy"] and info["unhealthy_reason"] is None and reward > -INFEASIBLE_COST / 10
    h = info["health"]
    assert 0.0 < h["max_object_speed"] < LIMITS.max_object_speed / 2
    assert h["max_rise"] < LIMITS.max_rise / 2 and h["max_penetration"] < LIMITS.max_penetration / 2
    assert 0.0 < h["max_weld_error"] < LIMITS.max_weld_error / 2


def test_exploding_gain_is_reported_and_scored_as_infeasible():
    """Issue finding: servo_kp=100 threw the object metres and scored 3.5x the default (50 is the largest allowed)."""
    env = gym.make("OriPixel-v0", task="y-", duration=0.5, settle=0.2, servo_kp=50.0, **SMALL_SURFACE)
    env.reset(seed=0)
    _, reward, _, _, info = env.step(Y_SET)
    assert not info["healthy"] and info["unhealthy_reason"]
    assert reward == -INFEASIBLE_COST and info["J"] == INFEASIBLE_COST
    assert all(v == 0.0 for v in info["reward_terms"].values())


def test_settle_that_fails_is_reported_for_every_trial_from_it():
    """Issue finding: servo_kp=1e4 auto-reset the settle and the cached state put the object at the
    origin. Such gains are refused now; a settle that does not leave the object where it was put
    (here a 15 mm box released over the 20 mm gap between four plates falls to the floor) is
    reported for every trial from that start, never scored."""
    small_box = BoxObject((0.015, 0.015, 0.01), 0.01)
    with BatchEvaluator(workers=1, task="y-", duration=0.2, settle=0.5, rows=3, cols=3, obj=small_box,
                        start_xy=(0.06, 0.06)) as batch:
        results = batch.evaluate([Y_SET, Y_SET])
    for r in results:
        assert not r.info["healthy"] and r.info["unhealthy_reason"].startswith("settle: the settled object is -")
        assert r.reward == -INFEASIBLE_COST


@pytest.mark.parametrize("kwargs,message", [
    (dict(timestep=1e-3), r"timestep = 0.001 is outside its valid range \[1e-05, 0.0005\] s"),
    (dict(physics="fast", timestep=2e-2), r"timestep = 0.02 is outside its valid range \[1e-05, 0.01\] s"),
    (dict(physics="exact"), "physics must be one of"),
    (dict(rows="5"), r"rows must be an integer in \[1, 50\]"),
    (dict(rows=2.5), r"rows must be an integer"),
    (dict(rows=True), r"rows must be an integer"),
    (dict(pitch=None), r"pitch must be a number"),
    (dict(plate_on_leg="no"), "plate_on_leg must be a boolean"),
    (dict(servo_kp=100.0), r"servo_kp = 100.0 is outside its valid range \[0.01, 50.0\] N m/rad"),
    (dict(joint_stiffness=100.0), r"joint_stiffness = 100.0 is outside its valid range"),
    (dict(joint_damping=0.0), r"joint_damping = 0.0 is outside its valid range \[0.01, 10.0\]"),
])
def test_surface_settings_are_checked_where_they_enter(kwargs, message):
    with pytest.raises(ValueError, match=message):
        SurfaceConfig(**kwargs)


@pytest.mark.parametrize("kwargs,message", [
    (dict(duration="1"), "duration must be a number"),
    (dict(weights=[[1, 0], [0, 0]]), "weights must be four finite numbers"),
    (dict(start_xy=(0.1, math.nan)), "start_xy must be"),
    (dict(width=-5, render_mode="rgb_array"), r"width = -5 is outside its valid range"),
    (dict(obj=BoxObject((0.3, 0.3, 0.01), 0.2), start_noise=0.2), r"start_noise = 0.2 is outside"),
])
def test_env_settings_are_checked_where_they_enter(kwargs, message):
    with pytest.raises(ValueError, match=message):
        EnvConfig.from_kwargs(**kwargs)


def test_non_finite_objects_are_refused():
    for make, name in ((lambda: BoxObject((math.inf, 0.3, 0.01), 0.2), "size"),
                       (lambda: BoxObject((0.3, 0.3, 0.01), math.inf), "mass"),
                       (lambda: CylinderObject(0.02, math.inf, 0.01), "length")):
        with pytest.raises(ValueError, match=f"object {name} must be"):
            make()


def test_start_noise_never_gives_an_invalid_start():
    """Issue finding: start_noise=0.1 (allowed) made 3 of 12 seeded resets raise on start_xy."""
    env = gym.make("OriPixel-v0", task="x+", start_noise=0.1, duration=0.1, settle=0.0, **SMALL_SURFACE)
    extent = env.unwrapped.config.extent
    starts = [env.reset(seed=seed)[1]["start_xy"] for seed in range(12)]
    assert all(0.0 <= x <= extent[0] and 0.0 <= y <= extent[1] for x, y in starts)
    assert len(set(starts)) == 12


def test_rounding_noise_at_a_bound_is_clipped_and_real_excursions_raise():
    env = gym.make("OriPixel-v0", task="y-", duration=0.1, settle=0.0, **SMALL_SURFACE)
    low, high = env.action_space.low, env.action_space.high
    params = Y_SET.copy()
    params[0] = low[0] - 1.7e-18  # an affine rescaling landing just under h_amp's bound
    params[1] = float(np.float32(high[1]))  # psi_amp = 0.79000002 after a float32 cast
    env.reset(seed=0)
    info = env.step(params)[4]
    assert info["params"][0] == low[0] and info["params"][1] == high[1]
    params[1] = high[1] + 1e-3
    with pytest.raises(ValueError, match="parameter psi_amp"):
        env.step(params)
