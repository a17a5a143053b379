"""Context randomisation: per-episode object size and mass, friction and start pose, written into the
MuJoCo model in place (as if recompiled), reproducible from the reset seed, seen in the observation."""

import math
from dataclasses import replace

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym import PUBLISHED_PARAMS, BoxObject, CylinderObject
from oripixel_gym.core.config import ContextRanges, SurfaceConfig
from oripixel_gym.core.objects import OBJECTS
from oripixel_gym.core.trial import Context
from oripixel_gym.sim.model import build_model
from oripixel_gym.sim.randomization import apply_context, sample_context
from oripixel_gym.sim.simulation import SurfaceSimulator

SMALL = dict(**SMALL_SURFACE, duration=0.2, settle=0.3, physics="fast")
RANGES = dict(object_scale_range=(0.8, 1.2), object_mass_range=(0.1, 0.4), friction_range=(0.3, 0.8),
              start_offset_range=(-0.02, 0.02), start_yaw_range=(-0.3, 0.3))
Y_SET = PUBLISHED_PARAMS["fast", "Y+"]
VISUAL_ONLY = {"stat_meansize", "stat_extent"}  # compiler statistics for visualisation scales


def model_fields(m: mujoco.MjModel) -> dict:
    out = {}
    for name in dir(m):
        value = getattr(m, name, None) if not name.startswith("_") else None
        if isinstance(value, np.ndarray) and value.dtype.kind in "fi":
            out[name] = value.copy()
    for name in ("meaninertia", "meanmass", "meansize", "extent"):
        out[f"stat_{name}"] = np.array(getattr(m.stat, name))
    return out


@pytest.mark.parametrize("nominal, target, friction", [
    (OBJECTS["ii"], BoxObject((0.15, 0.25, 0.01), 0.3, "wood plate 200x200"), 0.7),
    (OBJECTS["iii"], CylinderObject(0.018, 0.18, 0.02, name=OBJECTS["iii"].name), 0.3),
])
def test_in_place_context_is_the_recompiled_model(nominal, target, friction):
    surface = SurfaceConfig(rows=3, cols=3, physics="fast")
    model = build_model(surface, nominal)
    apply_context(model, mujoco.MjData(model), target, friction)
    compiled = model_fields(build_model(replace(surface, friction=friction), target))
    in_place = model_fields(model)
    for name, value in compiled.items():
        if name not in VISUAL_ONLY:
            np.testing.assert_allclose(in_place[name], value, rtol=1e-12, atol=1e-15, err_msg=name)


def test_in_place_context_gives_the_recompiled_trajectory():
    target, friction = BoxObject((0.22, 0.18, 0.01), 0.3, OBJECTS["ii"].name), 0.6
    surface = SurfaceConfig(rows=3, cols=3, physics="fast")
    env = gym.make("OriPixel-v0", task="y-", record_trajectory=True, **SMALL).unwrapped
    env.context.switch.apply(Context(target, friction, env.settings.start_xy, 0.0))
    reference = SurfaceSimulator(replace(surface, friction=friction), target)
    runs = []
    for sim in (env.simulator, reference):
        record = sim.run_trial(Y_SET, env.settings)
        runs.append(record.trajectory.pos)
    np.testing.assert_allclose(runs[0], runs[1], atol=1e-9)
    assert np.abs(runs[0][-1] - runs[0][0]).max() > 1e-3  # it moved


def test_draws_are_reproducible_from_the_seed_inside_their_ranges_and_observed():
    env = gym.make("OriPixel-v0", task="y-", **SMALL, **RANGES)
    base = env.unwrapped
    seen = []
    for seed in (0, 1, 2, 0):
        obs, info = env.reset(seed=seed)
        seen.append(obs)
        size_x, size_y, size_z, mass, x, y, yaw, friction = obs[:8]
        assert 0.8 * 0.2 <= size_x <= 1.2 * 0.2 and 0.8 * 0.2 <= size_y <= 1.2 * 0.2 and size_z == 0.01
        assert 0.1 <= mass <= 0.4 and 0.3 <= friction <= 0.8 and -0.3 <= yaw <= 0.3
        assert abs(x - 0.12) <= 0.02 + 1e-12 and abs(y - 0.12) <= 0.02 + 1e-12  # y-'s default start on 3 x 3
        # the model holds what the observation says
        m = base.model
        np.testing.assert_allclose(m.geom_size[m.geom("object").id], [size_x / 2, size_y / 2, size_z / 2])
        assert m.body_mass[m.body("object").id] == pytest.approx(mass)
        assert m.geom_friction[m.geom("object").id, 0] == friction == m.geom_friction[m.geom("floor").id, 0]
        assert info["friction"] == friction and info["object"]["size"][0] == size_x
        pos, quat = base.simulator.object_pose()  # settled where it was put, turned as drawn
        assert np.hypot(pos[0] - x, pos[1] - y) < 0.01
    np.testing.assert_array_equal(seen[0], seen[3])
    assert len({tuple(o) for o in seen}) == 3
    info = env.step(Y_SET)[4]
    assert info["healthy"] and info["context"]["friction"] == seen[3][7]


def test_settle_cache_key_holds_the_context():
    env = gym.make("OriPixel-v0", task="y-", **SMALL, friction_range=(0.3, 0.8)).unwrapped
    cache = env.simulator.settle_cache
    rewards = {}
    for seed in (0, 1, 0):
        env.reset(seed=seed)
        rewards.setdefault(seed, []).append(env.step(Y_SET)[1])
    assert len(cache) == 2  # same start pose, two frictions: two settled states; seed 0 again hits its entry
    assert rewards[0][0] == rewards[0][1] != rewards[1][0]


def test_unrandomised_env_keeps_its_model_and_draws_nothing():
    env = gym.make("OriPixel-v0", task="y-", **SMALL).unwrapped
    before = model_fields(env.model)
    state = env.np_random_seed
    obs, _ = env.reset(seed=5)
    assert env.np_random.random() == np.random.Generator(np.random.PCG64(5)).random()  # no draw consumed
    after = model_fields(env.model)
    assert all(np.array_equal(before[k], after[k]) for k in before) and state is not None
    assert obs[3] == OBJECTS["ii"].mass


def test_sample_context_draws_independently_of_the_other_ranges():
    nominal = Context(OBJECTS["ii"], 0.5, (0.12, 0.12), 0.0)
    extent = np.array([0.24, 0.24])
    only_friction = sample_context(np.random.default_rng(7), ContextRanges(friction_range=RANGES["friction_range"]),
                                   nominal, extent)
    everything = sample_context(np.random.default_rng(7), ContextRanges(**RANGES), nominal, extent)
    assert only_friction.friction == everything.friction and only_friction.obj == nominal.obj
    assert everything.obj.mass != nominal.obj.mass and everything.start_xy != nominal.start_xy


@pytest.mark.parametrize("kwargs, match", [
    (dict(friction_range=(0.8, 0.3)), "friction_range must be None or \\(low, high\\) with low <= high"),
    (dict(object_mass_range=(0.1, 1000.0)), "object_mass_range"),
    (dict(start_yaw_range=(-4.0, 0.0)), "start_yaw_range"),
    (dict(object_scale_range=(0.5,)), "object_scale_range"),
])
def test_bad_ranges_are_refused(kwargs, match):
    with pytest.raises(ValueError, match=match):
        gym.make("OriPixel-v0", **SMALL, **kwargs)


def test_cylinder_context_keeps_its_height():
    env = gym.make("OriPixel-v0", task="y-", **{**SMALL, "obj": "iii"}, object_scale_range=(1.1, 1.3)).unwrapped
    obs, _ = env.reset(seed=0)
    assert obs[2] == pytest.approx(0.036) and 1.1 * 0.14 <= obs[0] <= 1.3 * 0.14
    assert math.isclose(env.model.geom_size[env.model.geom("object").id, 1], obs[0] / 2)
