"""The surface's symmetries as parameter maps (oripixel_gym.core.symmetry): the algebra, and the exact
map checked against a short simulation on a small surface."""

from __future__ import annotations

import math

import numpy as np
import pytest
from small_envs import SMALL_SURFACE

from oripixel_gym.core.constants import IK_FRAME_YAW
from oripixel_gym.core.cpg import PARAM_NAMES, cpg_feasible, cpg_height_inclination, parameter_bounds
from oripixel_gym.core.kinematics import canfield_ik
from oripixel_gym.core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from oripixel_gym.core.symmetry import TRANSLATION_TASKS, mirror_params, task_map
from oripixel_gym.core.tasks import make_task
from oripixel_gym.sim.evaluation import BatchEvaluator

ISOMETRIES = {"mirror x -> -x": np.diag([-1.0, 1.0]), "mirror y -> -y": np.diag([1.0, -1.0]),
              "quarter turn (+90 deg)": np.array([[0.0, -1.0], [1.0, 0.0]]),
              "quarter turn (-90 deg)": np.array([[0.0, 1.0], [-1.0, 0.0]])}
PAIRS = [(a, b) for a in TRANSLATION_TASKS for b in TRANSLATION_TASKS if a != b]


def random_sets(task: str, n: int, seed: int = 0) -> np.ndarray:
    low, high = parameter_bounds(make_task(task).sigma_sign)
    return low + np.random.default_rng(seed).random((n, len(PARAM_NAMES))) * (high - low)


def tilt_vectors(params: np.ndarray, task: str, t: np.ndarray) -> np.ndarray:
    """World tilt vector psi(t) u(a) (T, 2) of a translation task's group-0 plates, and their height."""
    azimuth = make_task(task).plan.roles[0].azimuth + IK_FRAME_YAW
    height, psi = cpg_height_inclination(params, t, np.array([0.0]))
    return np.stack([psi[:, 0] * math.cos(azimuth), psi[:, 0] * math.sin(azimuth), height[:, 0]], axis=1)


@pytest.mark.parametrize("a,b", PAIRS)
def test_the_map_carries_the_plates_motion_by_its_isometry(a, b):
    """The mapped set's plate motion (height, world tilt vector) is the original's under the isometry,
    which takes task a's direction onto task b's; the mapped set lies in b's box."""
    found = task_map(a, b)
    g = ISOMETRIES[found.isometry]
    np.testing.assert_allclose(g @ make_task(a).direction, make_task(b).direction, atol=1e-12)
    t = np.linspace(0.0, 3.0, 97)
    low, high = parameter_bounds(make_task(b).sigma_sign)
    for params in random_sets(a, 5):
        mapped = found.apply(params)
        assert np.all(mapped >= low - 1e-12) and np.all(mapped <= high + 1e-12)
        before, after = tilt_vectors(params, a, t), tilt_vectors(mapped, b, t)
        np.testing.assert_allclose(before[:, :2] @ g.T, after[:, :2], atol=1e-12)
        np.testing.assert_allclose(before[:, 2], after[:, 2], atol=1e-15)
        np.testing.assert_array_equal(np.delete(mapped, [PARAM_NAMES.index("sigma"), PARAM_NAMES.index("psi_0")]),
                                      np.delete(params, [PARAM_NAMES.index("sigma"), PARAM_NAMES.index("psi_0")]))


def test_which_maps_turn_the_tilt_and_which_are_exact():
    turned = {(a, b) for a, b in PAIRS if task_map(a, b).sigma_shift}
    assert turned == {("x+", "x-"), ("x-", "x+"), ("y+", "y-"), ("y-", "y+"), ("x+", "y+"), ("y+", "x+"),
                      ("x-", "y-"), ("y-", "x-")}
    assert {(a, b) for a, b in PAIRS if task_map(a, b).exact} == {("x+", "x-"), ("x-", "x+")}
    assert not task_map("x+", "x-", cols=4).exact and task_map("x+", "x-", cols=4).swap_groups
    assert task_map("x+", "x-", rows=4).exact  # the x mirror leaves the rows alone
    even = mirror_params(PUBLISHED_PARAMS[("smooth", "Y+")], "y-", "y+", rows=4)
    assert even[PARAM_NAMES.index("phi")] == pytest.approx(2 * math.pi - PUBLISHED_PARAMS[("smooth", "Y+")][6])
    edge = random_sets("x+", 1)[0]
    edge[PARAM_NAMES.index("sigma")] = math.pi  # the shared end of the two intervals
    assert mirror_params(edge, "x+", "x-")[PARAM_NAMES.index("sigma")] == pytest.approx(2 * math.pi)
    assert mirror_params(mirror_params(edge, "x+", "x-"), "x-", "x+")[PARAM_NAMES.index("sigma")] == math.pi


def test_no_map_for_rotation_or_a_task_onto_itself_and_bad_names():
    params = PUBLISHED_PARAMS[("fast", "X+")]
    for a, b in (("cw", "ccw"), ("ccw", "cw"), ("x+", "cw"), ("cw", "y+"), ("x+", "x+")):
        assert mirror_params(params, a, b) is None
    with pytest.raises(ValueError, match="to_task must be one of"):
        mirror_params(params, "x+", "z-")


def test_the_ik_turns_a_tilt_round_and_mirrors_the_x_legs():
    """A tilt -psi towards delta is the tilt psi towards delta + pi; tilting towards the X azimuth and
    its opposite swaps the two legs the x mirror swaps (so the x map keeps feasibility exactly)."""
    rng = np.random.default_rng(1)
    h, psi = rng.uniform(0.02, 0.06, 200), rng.uniform(-0.9, 0.9, 200)
    delta = make_task("x+").plan.roles[0].azimuth
    a, fa = canfield_ik(h, -psi, delta)
    b, fb = canfield_ik(h, psi, delta + math.pi)
    np.testing.assert_array_equal(fa, fb)
    np.testing.assert_allclose(a[fa], b[fb], atol=1e-12)
    c, fc = canfield_ik(h, psi, delta)
    np.testing.assert_array_equal(fb, fc)
    np.testing.assert_allclose(b[fb][:, [1, 0, 2]], c[fc], atol=1e-12)
    roles = {task: make_task(task).plan.roles for task in ("x+", "x-")}
    for params in random_sets("x+", 300, seed=2):
        assert cpg_feasible(mirror_params(params, "x+", "x-"), roles["x-"]) == cpg_feasible(params, roles["x+"])


def test_the_x_mirror_runs_the_mirrored_trial():
    """The published X+ set on x+ and its mirror image on x- (small surface, 1 s): the same speed, the
    displacement along x and the yaw reversed, the rest equal (up to the solver's rounding)."""
    params = PUBLISHED_PARAMS[("fast", "X+")]
    assert PUBLISHED_TASK["X+"] == "x+"
    kwargs = dict(**SMALL_SURFACE, mode="fast", physics="fast", duration=1.0, settle=0.2)
    results = []
    for task, p in (("x+", params), ("x-", mirror_params(params, "x+", "x-"))):
        with BatchEvaluator(workers=1, task=task, **kwargs) as evaluator:
            results.append(evaluator.evaluate([p])[0].info)
    ref, mirrored = results
    assert ref["v"] > 0.001 and mirrored["feasible"]
    assert mirrored["v"] == pytest.approx(ref["v"], rel=1e-6)
    assert mirrored["displacement_x"] == pytest.approx(-ref["displacement_x"], rel=1e-6)
    assert mirrored["displacement_y"] == pytest.approx(ref["displacement_y"], rel=1e-6, abs=1e-9)
    assert mirrored["yaw_change"] == pytest.approx(-ref["yaw_change"], rel=1e-6, abs=1e-9)
    for name in ("max_roll", "max_pitch", "max_z"):
        assert mirrored[name] == pytest.approx(ref[name], rel=1e-6)
