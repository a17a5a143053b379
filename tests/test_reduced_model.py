"""The reduced linkage (plate part of leg 0, ``plate_on_leg=True``) against the full model.

Stated tolerance, object i, 5 s trials of every published fast set: the object's position stays
within 6 mm of the full model's at every physics step, and the mean speed within 5 %.
"""

import numpy as np
import pytest

from oripixel_gym import PUBLISHED_PARAMS, PUBLISHED_TASK, BatchEvaluator
from oripixel_gym.core.config import SurfaceConfig
from oripixel_gym.core.objects import OBJECTS
from oripixel_gym.sim.model import build_model


def test_reduced_model_has_fewer_dofs_and_welds():
    full = build_model(SurfaceConfig(), OBJECTS["i"])
    reduced = build_model(SurfaceConfig(plate_on_leg=True), OBJECTS["i"])
    assert (full.nv, full.neq) == (531, 75)
    assert (reduced.nv, reduced.neq) == (531 - 25 * 6, 50)


@pytest.mark.parametrize("label", ["X+", "X-", "Y+", "Y-"])
def test_reduced_model_matches_the_full_trajectory(label):
    info = {}
    for reduced in (False, True):
        with BatchEvaluator(workers=1, task=PUBLISHED_TASK[label], plate_on_leg=reduced, record_trajectory=True) as b:
            info[reduced] = b.evaluate([PUBLISHED_PARAMS["fast", label]])[0].info
    gap = np.linalg.norm(info[True]["trajectory"]["pos"] - info[False]["trajectory"]["pos"], axis=1)
    assert gap.max() < 0.006
    assert info[True]["v"] == pytest.approx(info[False]["v"], rel=0.05)
