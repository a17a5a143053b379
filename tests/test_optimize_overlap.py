"""Runs of the optimisers that ask ahead (the next batch computed on a thread while the last one is
simulated) and warm-started runs, on tiny simulations: the same journal as in turn, after an
interruption, and the warm-start sets evaluated first."""

from __future__ import annotations

import json

import numpy as np
import pytest
from small_envs import SMALL_SURFACE, cli_arguments
from test_optimize_journal import InterruptAfter, outcome

import baselines.optimization.runner as runner
from baselines import optimize, resume
from baselines.optimization.cli import main
from baselines.optimization.journal import JOURNAL_FILE, NEXT_FILE, PENDING_FILE, RUN_FILE, JournalError, PendingBatch
from baselines.optimization.run_config import RunConfig
from baselines.optimization.runner import RunLoop, ahead_plan
from oripixel_gym.core.cpg import PARAM_NAMES
from oripixel_gym.core.published import PUBLISHED_PARAMS
from oripixel_gym.core.symmetry import mirror_params

TINY = dict(**SMALL_SURFACE, duration=0.3, settle=0.1)
FEASIBLE = dict(task="y+", mode="fast", optimizer="hebo-feasible", budget=12, batch=4, initial=4, seed=1,
                workers=2, progress=False, **TINY)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """hebo-feasible, 12 evaluations in batches of 4, its suggestion steps beside the simulations."""
    return optimize(out=tmp_path_factory.mktemp("overlap") / "ref", **FEASIBLE)


def test_asking_ahead_gives_the_journal_of_steps_in_turn(reference, tmp_path):
    assert reference.complete and len(reference.records) == 12
    assert all(r["feasible"] for r in reference.records)  # every suggestion inside the IK workspace
    assert not (reference.out / NEXT_FILE).exists() and not (reference.out / PENDING_FILE).exists()
    in_turn = optimize(out=tmp_path / "in-turn", overlap=False, **FEASIBLE)
    assert outcome(in_turn.records) == outcome(reference.records)


def test_an_interrupted_run_that_asked_ahead_resumes_to_the_same_journal(reference, tmp_path, monkeypatch):
    """Interrupted at the 6th result: batch 1 is half journaled and batch 2 was asked ahead
    (next_batch.json); the resumed run takes both up and ends as the uninterrupted one."""
    make_backend = runner.make_backend
    monkeypatch.setattr(runner, "make_backend", lambda *a, **k: InterruptAfter(make_backend(*a, **k), 6))
    with pytest.raises(KeyboardInterrupt):
        optimize(out=tmp_path / "run", **FEASIBLE)
    monkeypatch.undo()
    run = tmp_path / "run"
    assert len((run / JOURNAL_FILE).read_text().splitlines()) == 6
    assert PendingBatch.read(run / PENDING_FILE).batch == 1 and PendingBatch.read(run / NEXT_FILE).batch == 2
    resumed = resume(run, workers=1, progress=False)
    assert resumed.complete and outcome(resumed.records) == outcome(reference.records)
    assert not (run / NEXT_FILE).exists()


def test_a_budget_of_simulated_trials_never_asks_ahead(tmp_path, monkeypatch):
    """With --infeasible free and a budget the next batch's size depends on the last one's results."""
    calls = []
    ask_ahead = RunLoop.ask_ahead
    monkeypatch.setattr(RunLoop, "ask_ahead", lambda self: calls.append(1) or ask_ahead(self))
    result = optimize(out=tmp_path / "r", **{**FEASIBLE, "infeasible": "free", "budget": 8})
    assert result.complete and result.n_simulated == 8 and calls == []


def batch(k, start, n):
    return PendingBatch(k, start, np.zeros((n, 7)), {})


def test_ahead_plan_follows_takes_over_or_drops_the_batch_asked_ahead():
    config = RunConfig(env={"task": "y+"}, optimizer="hebo-feasible", budget=12, batch=4)
    told = [(np.zeros((4, 7)), np.zeros(4))]
    assert ahead_plan(config, told, batch(1, 4, 4), None)[1] is None
    current, ahead = ahead_plan(config, told, batch(1, 4, 4), batch(2, 8, 4))
    assert (current.batch, ahead.batch) == (1, 2)
    current, ahead = ahead_plan(config, told, None, batch(1, 4, 4))  # the pending batch was told: promoted
    assert current.batch == 1 and ahead is None
    assert ahead_plan(config, told, batch(1, 4, 4), batch(1, 4, 4))[1] is None  # a copy left by a kill
    with pytest.raises(JournalError, match="next_batch.json holds batch 3 .* does not follow batch 1"):
        ahead_plan(config, told, batch(1, 4, 4), batch(3, 12, 4))
    with pytest.raises(JournalError, match="does not follow"):
        ahead_plan(config, told, batch(1, 4, 4), batch(2, 8, 3))


def test_warm_start_sets_are_evaluated_first_and_kept_in_run_json(tmp_path):
    """The published X+ set mirrored onto x- is batch 0 of a random search on the small surface; its
    journal line has exactly its parameters; run.json keeps it."""
    mirrored = mirror_params(PUBLISHED_PARAMS[("fast", "X+")], "x+", "x-")
    result = optimize(task="x-", mode="fast", out=tmp_path / "r", optimizer="random", budget=5, batch=4, seed=0,
                      warm_start=[{"params": dict(zip(PARAM_NAMES, mirrored)), "source": "published X+ mirrored"}],
                      workers=2, progress=False, **TINY)
    assert [r["batch"] for r in result.records] == [0, 1, 1, 1, 1]
    np.testing.assert_array_equal([result.records[0]["params"][n] for n in PARAM_NAMES], mirrored)
    stored = json.loads((tmp_path / "r" / RUN_FILE).read_text())["config"]["warm_start"]
    assert stored == [{"params": dict(zip(PARAM_NAMES, mirrored.tolist())), "source": "published X+ mirrored"}]
    with pytest.raises(ValueError, match="warm_start set 0 has phi = 1, the search space has it fixed at 3.14159"):
        optimize(task="x-", mode="fast", out=tmp_path / "bad", warm_start=[[*mirrored[:6], 1.0, mirrored[7]]],
                 **TINY)


def test_cli_warm_start_maps_another_runs_best_sets(tmp_path, capsys):
    """An x+ run's best sets, mirrored onto x-, open an x- run of the paper's HEBO."""
    common = [*cli_arguments(SMALL_SURFACE), "--duration", "0.3", "--settle", "0.1", "--workers", "2",
              "--no-progress"]
    source = tmp_path / "x-plus"
    assert main(["--out", str(source), "--task", "x+", "--optimizer", "random", "--budget", "2", "--infeasible",
                 "free", "--batch", "4", "--seed", "3", *common]) == 0
    best = sorted((json.loads(line) for line in (source / JOURNAL_FILE).read_text().splitlines()
                   if json.loads(line)["feasible"]), key=lambda r: -r["reward"])
    out = tmp_path / "x-minus"
    assert main(["--out", str(out), "--task", "x-", "--optimizer", "hebo", "--budget", "6", "--batch", "4",
                 "--warm-start", str(source), *common]) == 0
    capsys.readouterr()
    warm = json.loads((out / RUN_FILE).read_text())["config"]["warm_start"]
    assert len(warm) == len(best) and all("(x+, mirror x -> -x)" in w["source"] for w in warm)
    first = [json.loads(line) for line in (out / JOURNAL_FILE).read_text().splitlines()][:len(best)]
    expected = mirror_params(np.array([best[0]["params"][n] for n in PARAM_NAMES]), "x+", "x-")
    np.testing.assert_allclose([w["params"][n] for n in PARAM_NAMES for w in warm[:1]], expected)
    assert {r["batch"] for r in first} == {0}
    assert main(["--out", str(out), "--resume", "--warm-start", str(source), "--no-progress"]) == 0  # the same sets
