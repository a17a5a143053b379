"""The budget counts simulated trials (``infeasible="free"`` / ``"project"``): exact budgets, the
cap on suggestions, resume, and the projection into the IK workspace."""

from __future__ import annotations

import json

import numpy as np
import pytest
from small_envs import SMALL_SURFACE
from test_optimize_journal import InterruptAfter

import baselines.optimization.runner as runner
from baselines import optimize, resume
from baselines.optimization.cli import summary
from baselines.optimization.feasibility import anchor, feasibility_check, project
from baselines.optimization.journal import JOURNAL_FILE, PENDING_FILE, JournalError, PendingBatch
from baselines.optimization.runner import RunConfig, load_run, resume_plan
from baselines.optimization.space import SearchSpace
from oripixel_gym.core.metrics import METRIC_NAMES
from oripixel_gym.core.trial import TrialResult

TINY = dict(**SMALL_SURFACE, duration=0.3, settle=0.1)
OUTCOME = ("i", "batch", "params", "x", "reward", "J", "feasible", "object_left_surface", *METRIC_NAMES, "seed")


def outcome(records):
    return [{k: r[k] for k in OUTCOME} for r in records]


def test_partly_infeasible_run_ends_with_exactly_budget_simulated_trials(tmp_path):
    """Random search, about 1 suggestion in 10 feasible: 5 simulated trials in batches of 4, the
    batches cut to what is left of the budget."""
    result = optimize(task="y+", mode="fast", out=tmp_path / "r", budget=5, batch=4, optimizer="random", seed=7,
                      infeasible="free", workers=2, progress=False, **TINY)
    records = result.records
    assert result.complete and not result.capped
    assert result.n_simulated == 5 and len(records) > 5 and records[-1]["feasible"]
    assert [r["i"] for r in records] == list(range(len(records)))
    sizes = np.bincount([r["batch"] for r in records])
    assert sizes.max() == 4 and all(s >= 1 for s in sizes)
    best = json.loads((tmp_path / "r" / "best.json").read_text())
    assert best["simulated"] == 5 and best["infeasible"] == "free" and not best["capped"]
    assert "5 of 5 simulated trials" in summary(result)
    assert load_run(tmp_path / "r").infeasible == "free"


def test_the_cap_stops_a_spinning_run_with_a_clear_message(tmp_path, monkeypatch):
    class Infeasible:
        def evaluate(self, params):
            for j in range(len(params)):
                yield j, TrialResult(-1.0, {"J": 1.0, "feasible": False}), 0.0

        def close(self):
            pass

    monkeypatch.setattr(runner, "make_backend", lambda *a, **k: Infeasible())
    with pytest.warns(RuntimeWarning, match="cap of 10 suggestions with only 0 of the budget of 3"):
        result = optimize(task="y+", mode="fast", out=tmp_path / "r", budget=3, batch=4, optimizer="random",
                          seed=0, infeasible="free", max_suggestions=10, progress=False, **TINY)
    assert result.complete and result.capped and len(result.records) == 10 and result.n_simulated == 0
    assert np.bincount([r["batch"] for r in result.records]).tolist() == [3, 3, 3, 1]
    assert "--max-suggestions" in summary(result) and "--infeasible project" in summary(result)
    assert json.loads((tmp_path / "r" / "best.json").read_text())["capped"]
    with pytest.raises(ValueError, match="max_suggestions must be >= budget"):
        optimize(task="y+", out=tmp_path / "bad", budget=8, max_suggestions=4, infeasible="free", **TINY)
    with pytest.raises(ValueError, match="infeasible must be one of"):
        optimize(task="y+", out=tmp_path / "bad", budget=8, infeasible="skip", **TINY)


@pytest.mark.parametrize("name,seed,infeasible,after", [("random", 7, "free", 11), ("cmaes", 4, "free", 5),
                                                        ("random", 3, "project", 3)])
def test_interrupted_run_resumes_to_the_uninterrupted_journal(tmp_path, monkeypatch, name, seed, infeasible, after):
    kwargs = dict(task="y+", mode="fast", budget=4, batch=4, optimizer=name, seed=seed, workers=2, progress=False,
                  infeasible=infeasible, **TINY)
    reference = optimize(out=tmp_path / "ref", **kwargs)
    assert reference.complete and reference.n_simulated == 4
    assert len(reference.records) > after

    make_backend = runner.make_backend
    monkeypatch.setattr(runner, "make_backend", lambda *a, **k: InterruptAfter(make_backend(*a, **k), after))
    with pytest.raises(KeyboardInterrupt):
        optimize(out=tmp_path / "run", **kwargs)
    monkeypatch.undo()
    assert len((tmp_path / "run" / JOURNAL_FILE).read_text().splitlines()) == after
    resumed = resume(tmp_path / "run", workers=1, progress=False)
    assert resumed.complete and resumed.n_simulated == 4
    assert outcome(resumed.records) == outcome(reference.records)
    assert not (tmp_path / "run" / PENDING_FILE).exists()


def test_projection_keeps_the_shape_parameters_inside_the_workspace():
    for task, mode in (("x+", "fast"), ("cw", "rotation")):
        space = SearchSpace.for_env(task=task, mode=mode)
        check = feasibility_check(task=task, mode=mode)
        rng = np.random.default_rng(0)
        moved = 0
        for free in space.low + rng.random((30, space.dim)) * (space.high - space.low):
            inside, was_moved = project(space, free, check)
            assert check(space.to_params(inside))
            assert check(space.to_params(anchor(space, free)))
            kept = [n for n in space.names if n not in ("h_amp", "psi_amp", "h_0", "psi_0")]
            for n in kept:  # frequency, phases, threshold as suggested
                assert inside[space.names.index(n)] == pytest.approx(free[space.names.index(n)])
            if was_moved:
                moved += 1
            else:
                np.testing.assert_array_equal(inside, free)
        assert moved > 20


def test_projected_run_simulates_every_suggestion_and_journals_the_projection(tmp_path):
    result = optimize(task="y+", mode="fast", out=tmp_path / "r", budget=4, batch=4, optimizer="random", seed=3,
                      infeasible="project", workers=2, progress=False, **TINY)
    assert len(result.records) == 4 and all(r["feasible"] for r in result.records)
    assert result.n_projected >= 1 and all(isinstance(r["projected"], bool) for r in result.records)
    assert "projected into the IK workspace" in summary(result)


def test_resume_plan_lays_out_batches_by_the_simulated_trials():
    config = RunConfig(env={"task": "x+"}, optimizer="random", budget=3, batch=2, infeasible="free")

    def rec(i, batch, feasible):
        return {"i": i, "batch": batch, "x": [float(i)], "J": 0.0, "seed": 0, "feasible": feasible}

    # batch 0: 2 infeasible; batch 1: 1 feasible + 1 infeasible; batch 2: 2 left -> size 2; then 1.
    records = [rec(0, 0, False), rec(1, 0, False), rec(2, 1, True), rec(3, 1, False), rec(4, 2, True)]
    told, current = resume_plan(config, records, PendingBatch(2, 4, np.array([[4.0], [5.0]]), {}))
    assert [len(c) for c, _ in told] == [2, 2] and current.batch == 2
    with pytest.raises(JournalError, match="does not fit"):
        resume_plan(config, records, PendingBatch(2, 4, np.array([[4.0]]), {}))
    with pytest.raises(JournalError, match="does not fit"):
        resume_plan(config, [rec(0, 0, False), rec(1, 0, False), rec(2, 2, True)], None)
    with pytest.raises(JournalError, match="incomplete although"):
        resume_plan(config, [rec(0, 0, False), rec(2, 1, True)], None)
    old = {"env": {"task": "x+"}, "optimizer": "random", "budget": 3, "batch": 2, "seed": 0, "early_stop": None}
    assert RunConfig.from_json(old).infeasible == "count"  # a run.json from before the option
