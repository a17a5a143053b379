"""Table II v (polo shirt: a flex cloth) and vi (trilby: a rigid shell): objects, pose, footprint,
and short trials that move them the way the published sets move the rigid plate."""

import math
import pickle

import gymnasium as gym
import numpy as np
import pytest

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym import PUBLISHED_PARAMS
from oripixel_gym.core.config import SurfaceConfig
from oripixel_gym.core.controller import SurfaceLayout
from oripixel_gym.core.geometry import quat_to_rpy
from oripixel_gym.core.objects import (
    POLO_SHIRT,
    TRILBY_HAT,
    ClothObject,
    HatObject,
    object_from_dict,
    resolve_object,
)
from oripixel_gym.sim.deformables import ClothSimulator, cloth_contact_ratio, cloth_pose
from oripixel_gym.sim.evaluation import BatchEvaluator
from oripixel_gym.sim.simulation import SurfaceSimulator

SMALL_CLOTH = ClothObject((0.40, 0.40), 0.28, resolution=(6, 6))  # 80 mm spacing: cheap


def test_table_two_v_and_vi():
    assert resolve_object("v") is POLO_SHIRT and POLO_SHIRT.size == (0.4, 0.4) and POLO_SHIRT.mass == 0.28
    assert resolve_object("vi") is TRILBY_HAT and TRILBY_HAT.mass == 0.055
    assert TRILBY_HAT.footprint_xy == pytest.approx((0.2393, 0.2216), abs=1e-4)
    assert math.isclose(np.prod(TRILBY_HAT.footprint_xy), math.pi * 0.135 * 0.125)  # the oval's area
    for obj in (POLO_SHIRT, TRILBY_HAT, SMALL_CLOTH):
        assert object_from_dict(obj.to_dict()) == obj
        d = obj.to_dict()
        d.pop("type")
        assert object_from_dict(d) == obj  # an EnvSpec JSON round trip stores the fields only


@pytest.mark.parametrize("bad", [dict(resolution=(1, 5)), dict(resolution=(5, 5.5)), dict(young=-1.0),
                                 dict(mass=0.0), dict(size=(0.4,)), dict(damping=2.0)])
def test_cloth_refuses_bad_values(bad):
    kwargs = {"size": (0.4, 0.4), "mass": 0.28, **bad}
    with pytest.raises(ValueError, match="cloth|object"):
        ClothObject(**kwargs)


def test_hat_refuses_a_crown_wider_than_its_brim():
    with pytest.raises(ValueError, match="crown_radius"):
        HatObject((0.1, 0.1), 0.08, 0.1, 0.05)


def test_cloth_needs_fast_physics():
    with pytest.raises(ValueError, match="physics='fast'"):
        gym.make("OriPixel-v0", obj="v")  # physics="paper" by default
    with pytest.raises(ValueError, match="physics='fast'"):
        BatchEvaluator(workers=1, obj=SMALL_CLOTH, physics="paper")


def test_cloth_pose_is_centroid_and_best_fit_frame():
    g = np.stack(np.meshgrid(np.linspace(-0.2, 0.2, 5), np.linspace(-0.2, 0.2, 5), indexing="ij"), -1).reshape(-1, 2)
    rest = np.c_[g, np.zeros(len(g))]
    yaw = 0.3
    rot = np.array([[math.cos(yaw), -math.sin(yaw), 0], [math.sin(yaw), math.cos(yaw), 0], [0, 0, 1]])
    moved = rest @ rot.T + [0.1, 0.2, 0.09]
    moved[0, 2] -= 0.01  # one corner sags: the fit is least squares, the centroid moves a little
    centre, quat = cloth_pose(rest, moved)
    np.testing.assert_allclose(centre, moved.mean(axis=0))
    rpy = quat_to_rpy(quat[None])[0]
    assert abs(rpy[2] - yaw) < 1e-3 and abs(rpy[0]) < 0.05 and abs(rpy[1]) < 0.05


def test_cloth_contact_ratio_from_the_vertices():
    layout = SurfaceLayout.from_config(SurfaceConfig(rows=3, cols=3))
    cloth = ClothObject((0.1, 0.1), 0.1, resolution=(11, 11))  # exactly one plate
    g = np.stack(np.meshgrid(np.linspace(-0.05, 0.05, 11), np.linspace(-0.05, 0.05, 11), indexing="ij"), -1)
    verts = np.c_[g.reshape(-1, 2) + layout.module_xy[4], np.full(121, 0.09)]
    areas = cloth.vertex_areas()
    assert math.isclose(areas.sum(), 0.01)
    ratio = cloth_contact_ratio(verts, areas, layout.plate_min, layout.plate_max, layout.plate_area)
    assert ratio[4] == pytest.approx(1.0) and np.all(ratio[np.arange(9) != 4] == 0.0)
    verts[:, 2] = 0.01  # fallen to the floor: covers nothing
    assert not cloth_contact_ratio(verts, areas, layout.plate_min, layout.plate_max, layout.plate_area).any()


def test_cloth_is_carried_the_way_the_plate_goes():
    """Fast X+ drives the rigid plate towards +x; it carries the cloth that way too (2 s, 6 x 6 cloth)."""
    env = gym.make("OriPixel-v0", obj=SMALL_CLOTH, physics="fast", task="x+", duration=2.0)
    env.reset(seed=0)
    assert isinstance(env.unwrapped.simulator, ClothSimulator)
    _, reward, terminated, _, info = env.step(PUBLISHED_PARAMS["fast", "X+"])
    assert terminated and info["healthy"], info["unhealthy_reason"]
    assert info["displacement_x"] > 0.003 and abs(info["displacement_y"]) < info["displacement_x"]
    assert info["mean_active_modules"] > 8  # the cloth's footprint activates the plates under it
    clone = pickle.loads(pickle.dumps(env.unwrapped.simulator))
    assert isinstance(clone, ClothSimulator) and clone.vertices().shape == (36, 3)


def test_hat_moves_like_the_plate():
    """Fast Y+ drives the rigid plate towards world -Y (task y-); the hat too (2 s)."""
    with BatchEvaluator(workers=1, obj="vi", physics="fast", task="y-", duration=2.0) as batch:
        info = batch.evaluate([PUBLISHED_PARAMS["fast", "Y+"]])[0].info
    assert info["healthy"], info["unhealthy_reason"]
    assert info["displacement_y"] < -0.01 and abs(info["displacement_x"]) < 0.005


def test_rigid_objects_keep_the_rigid_simulator():
    assert type(SurfaceSimulator(SurfaceConfig(rows=1, cols=1), resolve_object("ii"))) is SurfaceSimulator
