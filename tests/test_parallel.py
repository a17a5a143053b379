"""BatchEvaluator's process workers give the results of its threads (and of sequential env.step) bit for bit."""

import numpy as np
import pytest
from small_envs import SMALL_SURFACE

from oripixel_gym import PUBLISHED_PARAMS, BatchEvaluator

SETS = [PUBLISHED_PARAMS["fast", "Y+"], PUBLISHED_PARAMS["smooth", "Y+"], np.array([0.04, 0.5, 0.5, 0.04, 0.0, 2.0, 3.0, 0.2])]


@pytest.mark.parametrize("physics", ["paper", "fast"])
def test_processes_equal_threads_bit_for_bit(physics):
    kwargs = dict(task="y-", duration=0.3, settle=0.2, physics=physics, **SMALL_SURFACE)
    with BatchEvaluator(workers=2, **kwargs) as threads, BatchEvaluator(workers=2, parallel="processes", **kwargs) as procs:
        a, b = threads.evaluate(SETS), procs.evaluate(SETS)
    assert [r.info["feasible"] for r in a] == [True, True, False]
    for x, y in zip(a, b):
        assert x.reward == y.reward
        assert {k: x.info[k] for k in ("v", "max_z", "yaw_change", "healthy")} == \
               {k: y.info[k] for k in ("v", "max_z", "yaw_change", "healthy")}


def test_bad_parallel_mode_and_workers_are_named():
    with pytest.raises(ValueError, match="parallel must be one of"):
        BatchEvaluator(parallel="gpu", **SMALL_SURFACE)
    with pytest.raises(ValueError, match="workers must be an integer >= 1"):
        BatchEvaluator(workers=0, **SMALL_SURFACE)
