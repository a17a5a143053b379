"""A small subset of the fidelity gate (python -m oripixel_gym.experiments.fidelity runs the whole one:
15 published cases and 30 random sets, 5 s trials, docs/reproduction.md#fidelity-gate-the-physics-presets)."""

import numpy as np

from oripixel_gym.core.cpg import cpg_feasible
from oripixel_gym.core.tasks import TASK_NAMES, make_task
from oripixel_gym.experiments.fidelity import REFERENCE, cases, compare, random_feasible_sets, run_case


def test_random_sets_are_feasible_and_cover_every_task():
    sets = random_feasible_sets(12, seed=3)
    assert [task for task, _ in sets] == list(TASK_NAMES) * 2
    assert all(cpg_feasible(p, make_task(t).plan.roles) for t, p in sets)
    assert len(cases(6, ["i", "ii", "iv"], 0)) == 3 * 5 + 6


def test_fast_preset_lands_as_near_the_converged_reference_as_the_paper_preset():
    """Published fast X+ on object i, 1 s: measured 2.2 mm (paper) and 0.5 mm (fast) from Euler at 0.1 ms."""
    case = next(c for c in cases(0, ["i"], 0) if c["case"] == "published fast X+ obj i")
    rows = [run_case(case, variant, 1.0) for variant in (REFERENCE, "paper", "fast")]
    assert all(r["healthy"] and r["feasible"] for r in rows)
    ref, paper, fast = rows
    assert ref["v"] > 5e-3  # the object moves, so the comparison means something
    err = {r["variant"]: np.hypot(r["x"] - ref["x"], r["y"] - ref["y"]) for r in (paper, fast)}
    assert err["fast"] <= err["paper"] + 0.5e-3 and max(err.values()) < 3e-3, err
    table = compare(rows)
    assert table["fast"]["published"]["cases"] == 1
    assert table["fast"]["wall_s_median"] < table["paper"]["wall_s_median"] < table[REFERENCE]["wall_s_median"]
