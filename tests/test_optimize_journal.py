"""The run journal, resume planning, early stopping and the Python API on tiny simulations."""

from __future__ import annotations

import csv
import json
import shutil

import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import baselines.optimization.runner as runner
from baselines import optimize, resume
from baselines.optimization.cli import summary
from baselines.optimization.journal import (
    CSV_FILE,
    JOURNAL_FILE,
    PENDING_FILE,
    PLOT_FILE,
    RUN_FILE,
    Journal,
    JournalError,
    PendingBatch,
    params_vector,
    read_json,
    write_json_atomic,
)
from baselines.optimization.runner import RunConfig, RunLoop, create_run, early_stopped, load_run, resume_plan
from baselines.optimization.space import SearchSpace
from oripixel_gym.core.cpg import PARAM_NAMES
from oripixel_gym.core.metrics import METRIC_NAMES
from oripixel_gym.core.trial import TrialResult
from oripixel_gym.sim.simulation import SurfaceSimulator

TINY = dict(**SMALL_SURFACE, duration=0.3, settle=0.1)
OUTCOME = ("i", "batch", "params", "x", "reward", "J", "feasible", "object_left_surface", *METRIC_NAMES, "seed")


def outcome(records):
    """What must not depend on interruptions: everything but timings."""
    return [{k: r[k] for k in OUTCOME} for r in records]


def test_journal_drops_a_torn_last_line_and_rejects_corruption(tmp_path):
    path = tmp_path / JOURNAL_FILE
    journal = Journal(path)
    journal.append({"i": 0, "reward": 1.0})
    journal.append({"i": 1, "reward": 2.0})
    with pytest.raises(JournalError, match="already"):
        journal.append({"i": 1, "reward": 3.0})
    journal.close()
    with open(path, "a") as fh:
        fh.write('{"i": 2, "rew')  # killed while writing
    journal = Journal(path)
    assert [r["i"] for r in journal.records] == [0, 1]
    journal.append({"i": 2, "reward": 0.5})
    journal.close()
    assert [json.loads(line)["i"] for line in path.read_text().splitlines()] == [0, 1, 2]
    path.write_text('{"i": 0}\nnot json\n{"i": 1}\n')
    with pytest.raises(JournalError, match="line 2"):
        Journal(path)
    path.write_text('{"i": 0}\n{"i": 0}\n')
    with pytest.raises(JournalError, match="twice"):
        Journal(path)


def test_early_stopped_window():
    assert not early_stopped(np.array([-1.0, 0.1, 0.2]), None)
    assert not early_stopped(np.array([0.1, 0.2, 0.3]), 3)  # not more than a window yet
    assert early_stopped(np.array([0.3, 0.1, 0.2, 0.3]), 3)  # tie: no improvement
    assert not early_stopped(np.array([0.3, 0.1, 0.2, 0.31]), 3)
    assert early_stopped(np.array([0.0, 0.5, 0.1, 0.2, 0.4]), 3)


def _record(i, batch_size=4):
    return {"i": i, "batch": i // batch_size, "x": [float(i)], "J": -float(i), "seed": 0}


def test_resume_plan_splits_told_and_pending():
    config = RunConfig(env={"task": "x+"}, optimizer="random", budget=10, batch=4)
    records = [_record(i) for i in (0, 1, 2, 3, 4, 6)]
    pending = PendingBatch(1, 4, np.array([[4.0], [5.0], [6.0], [7.0]]), {})
    told, current = resume_plan(config, records, pending)
    assert len(told) == 1 and told[0][0].tolist() == [[0.0], [1.0], [2.0], [3.0]]
    assert current is pending
    with pytest.raises(JournalError, match="incomplete"):
        resume_plan(config, records, None)
    with pytest.raises(JournalError, match="does not match"):
        resume_plan(config, records, PendingBatch(1, 4, np.array([[4.0], [5.0], [9.0], [7.0]]), {}))
    with pytest.raises(JournalError, match="incomplete although"):
        resume_plan(config, [_record(i) for i in (0, 1, 4)], pending)
    with pytest.raises(JournalError, match="does not fit"):
        resume_plan(config, [_record(12)], None)
    told, current = resume_plan(config, [_record(i) for i in range(8)], PendingBatch(2, 8, np.array([[8.0], [9.0]]), {}))
    assert len(told) == 2 and current.batch == 2  # asked, nothing evaluated yet
    told, current = resume_plan(config, [_record(i) for i in range(8)], pending)
    assert len(told) == 2 and current is None  # the pending batch is fully journaled


def test_resume_plan_with_a_final_batch_cut_by_the_budget():
    """Budget 10 in batches of 4: batch 2 holds evaluations 8 and 9 only."""
    config = RunConfig(env={"task": "x+"}, optimizer="random", budget=10, batch=4)
    cut = PendingBatch(2, 8, np.array([[8.0], [9.0]]), {})
    told, current = resume_plan(config, [_record(i) for i in range(10)], cut)
    assert [len(c) for c, _ in told] == [4, 4, 2] and current is None  # complete, pending file left over
    told, current = resume_plan(config, [_record(i) for i in range(10)], None)
    assert [len(c) for c, _ in told] == [4, 4, 2] and current is None
    told, current = resume_plan(config, [_record(i) for i in range(9)], cut)
    assert [len(c) for c, _ in told] == [4, 4] and current is cut  # evaluation 9 still to do
    with pytest.raises(JournalError, match="incomplete and pending_batch.json does not hold it"):
        resume_plan(config, [_record(i) for i in range(9)], None)
    with pytest.raises(JournalError, match="holds batch 2 with 4 suggestions from evaluation 8, which does not fit"):
        resume_plan(config, [_record(i) for i in range(8)], PendingBatch(2, 8, np.zeros((4, 1)), {}))
    with pytest.raises(JournalError, match="does not fit"):
        resume_plan(config, [_record(i) for i in range(8)], PendingBatch(2, 6, np.array([[8.0], [9.0]]), {}))


def test_resuming_a_complete_run_whose_budget_is_not_a_multiple_of_the_batch(tmp_path, monkeypatch):
    """Budget 6 in batches of 4 (the last batch cut to 2): resuming evaluates nothing and raises
    nothing, also when a kill left pending_batch.json behind after the last journal line."""
    out = tmp_path / "run"
    done = optimize(task="y+", out=out, budget=6, batch=4, optimizer="random", seed=7, workers=2, progress=False,
                    **TINY)
    assert done.complete and len(done.records) == 6
    journal = (out / JOURNAL_FILE).read_text()

    def refuse(*args, **kwargs):
        raise AssertionError("a complete run evaluated again")

    monkeypatch.setattr(runner, "make_backend", refuse)
    monkeypatch.setattr(SurfaceSimulator, "run_trial", refuse)
    again = resume(out, progress=False)
    assert again.complete and outcome(again.records) == outcome(done.records)
    cut = PendingBatch(1, 4, np.array([r["x"] for r in done.records[4:]]), {})
    write_json_atomic(out / PENDING_FILE, cut.to_json())
    again = resume(out, progress=False)
    assert again.complete and outcome(again.records) == outcome(done.records)
    assert (out / JOURNAL_FILE).read_text() == journal and not (out / PENDING_FILE).exists()


class ReversedBackend:
    """Answers each parameter set without simulating (reward -(0.1 + position)), last one first."""

    def evaluate(self, params):
        for j in reversed(range(len(params))):
            yield j, TrialResult(-0.1 - j, {"J": 0.1 + j, "feasible": True}), 0.0


def test_run_loop_steps_ask_evaluate_record_tell(tmp_path):
    """A batch is saved when asked (before any evaluation), journaled in completion order, told
    when complete; the budget cuts the last batch."""
    out = create_run(tmp_path / "r", RunConfig(env={"task": "y+", **TINY}, optimizer="random", budget=3, batch=2,
                                               seed=7))
    config = load_run(out)
    journal = Journal(out / JOURNAL_FILE)
    loop = RunLoop(out, config, SearchSpace.for_env(**config.env), journal)
    assert not loop.complete and loop.current is None
    for k, size in enumerate((2, 1)):
        batch = loop.ask()
        assert (batch.batch, batch.start, len(batch.coords)) == (k, 2 * k, size) and loop.ask() is batch
        np.testing.assert_array_equal(PendingBatch.from_json(read_json(out / PENDING_FILE)).coords, batch.coords)
        assert len(journal) == 2 * k
        order = [loop.record(batch, j, result, wall)["i"] for j, result, wall in loop.evaluate(batch, ReversedBackend())]
        assert order == list(reversed(range(2 * k, 2 * k + size)))
        loop.tell(batch)
        assert loop.current is None and loop.complete == (k == 1)
    journal.close()
    lines = [json.loads(line) for line in (out / JOURNAL_FILE).read_text().splitlines()]
    assert [(r["i"], r["reward"]) for r in lines] == [(1, -1.1), (0, -0.1), (2, -0.1)]


class InterruptAfter:
    """Wraps a backend and raises KeyboardInterrupt (as Ctrl-C would) after ``n`` results."""

    def __init__(self, inner, n):
        self.inner, self.left = inner, n

    def evaluate(self, params):
        for item in self.inner.evaluate(params):
            if self.left == 0:
                raise KeyboardInterrupt
            self.left -= 1
            yield item

    def close(self):
        self.inner.close()


@pytest.mark.parametrize("name,seed", [("random", 7), ("cmaes", 4)])  # seeds with simulated (feasible) points
def test_interrupt_and_resume_equals_an_uninterrupted_run(tmp_path, monkeypatch, name, seed):
    kwargs = dict(task="y+", mode="fast", budget=10, batch=4, optimizer=name, seed=seed, workers=2, progress=False,
                  **TINY)
    reference = optimize(out=tmp_path / "ref", **kwargs)
    assert reference.complete and len(reference.records) == 10
    assert sum(r["feasible"] for r in reference.records) >= 3

    make_backend = runner.make_backend
    monkeypatch.setattr(runner, "make_backend", lambda *a, **k: InterruptAfter(make_backend(*a, **k), 6))
    with pytest.raises(KeyboardInterrupt):
        optimize(out=tmp_path / "run", **kwargs)
    monkeypatch.undo()
    assert len((tmp_path / "run" / JOURNAL_FILE).read_text().splitlines()) == 6
    assert (tmp_path / "run" / PENDING_FILE).exists()

    resumed = resume(tmp_path / "run", workers=1, progress=False)
    assert resumed.complete
    assert outcome(resumed.records) == outcome(reference.records)
    lines = [json.loads(line) for line in (tmp_path / "run" / JOURNAL_FILE).read_text().splitlines()]
    assert sorted(r["i"] for r in lines) == list(range(10))
    assert not (tmp_path / "run" / PENDING_FILE).exists()
    np.testing.assert_array_equal(resumed.best_params, reference.best_params)


def test_run_outputs_and_infeasible_points_are_not_simulated(tmp_path, monkeypatch):
    calls = []
    run_trial = SurfaceSimulator.run_trial
    monkeypatch.setattr(SurfaceSimulator, "run_trial", lambda self, *a, **k: calls.append(1) or run_trial(self, *a, **k))
    result = optimize(task="y+", out=tmp_path / "r", budget=8, batch=4, optimizer="random", seed=7, workers=2,
                      progress=False, **TINY)
    records = result.records
    assert 0 < sum(r["feasible"] for r in records) < len(records)
    assert len(calls) == sum(r["feasible"] for r in records)
    for r in records:
        if not r["feasible"]:
            assert r["reward"] == -1.0 and r["J"] == 1.0 and r["v"] == 0.0
        assert set(r["params"]) == set(PARAM_NAMES) and r["params"]["phi"] == np.pi
        assert r["seed"] == 7 and r["wall_time"] >= 0.0
        assert all(name in r for name in METRIC_NAMES)
    out = tmp_path / "r"
    assert {p.name for p in out.iterdir()} == {RUN_FILE, JOURNAL_FILE, "best.json", CSV_FILE, PLOT_FILE}
    best = json.loads((out / "best.json").read_text())
    assert best["complete"] and best["evaluations"] == 8 and best["best"]["reward"] == result.best_reward
    assert best["best_params"] == dict(zip(PARAM_NAMES, params_vector(result.best).tolist()))
    rows = list(csv.DictReader(open(out / CSV_FILE)))
    assert [int(r["i"]) for r in rows] == list(range(8))
    assert float(rows[3]["reward"]) == records[3]["reward"]
    assert (out / PLOT_FILE).read_bytes()[:4] == b"\x89PNG"
    run = json.loads((out / RUN_FILE).read_text())
    assert run["config"]["env"]["mode"] == "fast"
    assert [row["name"] for row in run["search_space"] if "fixed" in row] == ["phi"]
    np.testing.assert_array_equal(result.history, np.maximum.accumulate([r["reward"] for r in records]))
    again = resume(out, progress=False)  # a complete run evaluates nothing more
    assert outcome(again.records) == outcome(records)


def test_early_stop_ends_the_run_at_a_batch_end(tmp_path):
    result = optimize(task="y+", out=tmp_path / "r", budget=40, batch=4, optimizer="random", seed=7, early_stop=8,
                      workers=2, progress=False, **TINY)
    n = len(result.records)
    assert result.stopped_early and result.complete and 8 < n < 40 and n % 4 == 0
    rewards = np.array([r["reward"] for r in result.records])
    assert early_stopped(rewards, 8)
    assert not any(early_stopped(rewards[:k], 8) for k in range(4, n, 4))
    assert json.loads((tmp_path / "r" / "best.json").read_text())["stopped_early"]
    assert len(resume(tmp_path / "r", progress=False).records) == n


def test_api_rejects_bad_arguments_before_writing(tmp_path):
    for kwargs, match in ((dict(task="z+"), "task must be one of"), (dict(budget=0), "budget must be"),
                          (dict(duration=-1.0), "duration"), (dict(record_trajectory=True), "unknown env argument"),
                          (dict(optimizer="cmaes", batch=1), "batch must be an integer >= 2"),
                          (dict(workers=0), "workers must be"), (dict(address="auto"), "address is only used")):
        with pytest.raises(ValueError, match=match):
            optimize(out=tmp_path / "never", **{"budget": 4, **TINY, **kwargs})
        assert not (tmp_path / "never").exists()


@pytest.fixture(scope="module")
def complete_run(tmp_path_factory):
    """A complete run folder (random search, 4 evaluations in batches of 2, some of them simulated)."""
    out = tmp_path_factory.mktemp("complete") / "run"
    result = optimize(task="y+", out=out, budget=4, batch=2, optimizer="random", seed=7, workers=2, progress=False,
                      **TINY)
    assert result.complete and 0 < sum(r["feasible"] for r in result.records) < 4
    return out


def copy_of(run, tmp_path):
    return shutil.copytree(run, tmp_path / "run")


def journal_lines(out):
    return (out / JOURNAL_FILE).read_text().splitlines()


@pytest.mark.parametrize("line,reason", [
    ("42", "line 2: not a JSON object"), ("{}", "line 2: no evaluation index"), ('{"i": -1}', "line 2: no evaluation"),
    ("[]", "line 2: not a JSON object"), ('{"i": 1, "batch": 0}', "line 2 (evaluation 1): seed must be an integer"),
])
def test_a_journal_line_that_is_not_an_evaluation_is_named(complete_run, tmp_path, line, reason):
    out = copy_of(complete_run, tmp_path)
    lines = journal_lines(out)
    (out / JOURNAL_FILE).write_text("\n".join([lines[0], line, *lines[1:]]) + "\n")
    with pytest.raises(JournalError, match=f"{out / JOURNAL_FILE}: {reason}".replace("(", r"\(").replace(")", r"\)")):
        resume(out, progress=False)


@pytest.mark.parametrize("field,value", [("reward", "NaN"), ("J", "Infinity"), ("reward", '"high"'), ("x", "[]"),
                                         ("feasible", "1")])
def test_a_non_finite_or_malformed_result_never_reaches_the_optimiser(complete_run, tmp_path, field, value):
    """A NaN reward edited into the journal is refused, naming the file and the line (not "best reward nan")."""
    out = copy_of(complete_run, tmp_path)
    lines = journal_lines(out)
    record = json.loads(lines[1])
    lines[1] = json.dumps(record).replace(f'"{field}": {json.dumps(record[field])}', f'"{field}": {value}')
    assert lines[1] != json.dumps(record)
    (out / JOURNAL_FILE).write_text("\n".join(lines) + "\n")
    with pytest.raises(JournalError, match=rf"journal.jsonl: line 2 \(evaluation {record['i']}\): {field} must be"):
        resume(out, progress=False)


@pytest.mark.parametrize("content,reason", [
    ("garbage", "not valid JSON"), ("[]", "not a JSON object"), ('{"batch": 1}', "start must be an integer"),
    ('{"batch": 1, "start": 2, "x": [[1, "a"]], "state": {}}', "x must be a non-empty table"),
    ('{"batch": 1, "start": 2, "x": [[1, 2]], "state": 3}', "state must be a JSON object"),
])
def test_a_garbage_pending_batch_is_named(complete_run, tmp_path, content, reason):
    out = copy_of(complete_run, tmp_path)
    lines = journal_lines(out)
    (out / JOURNAL_FILE).write_text("\n".join(lines[:3]) + "\n")  # batch 1 half done
    (out / PENDING_FILE).write_text(content)
    with pytest.raises(JournalError, match=f"{out / PENDING_FILE}: .*{reason}".replace("[", r"\[")):
        resume(out, progress=False)


class MarkSimulatedUnhealthy:
    """Wraps a backend: every simulated trial comes back unhealthy, as the health check reports one."""

    def __init__(self, inner):
        self.inner = inner

    def evaluate(self, params):
        for pos, result, wall in self.inner.evaluate(params):
            if result.info["feasible"]:
                result.info.update(healthy=False, unhealthy_reason="object below the plates", J=1.0)
                result.reward = -1.0
            yield pos, result, wall

    def close(self):
        self.inner.close()


def test_health_is_journaled_shown_in_the_csv_and_counted(tmp_path, monkeypatch):
    make_backend = runner.make_backend
    monkeypatch.setattr(runner, "make_backend", lambda *a, **k: MarkSimulatedUnhealthy(make_backend(*a, **k)))
    result = optimize(task="y+", out=tmp_path / "r", budget=4, batch=2, optimizer="random", seed=7, workers=2,
                      progress=False, **TINY)
    feasible = [r["feasible"] for r in result.records]
    assert 0 < sum(feasible) < 4
    assert [r["healthy"] for r in result.records] == [not f for f in feasible]
    assert [r["unhealthy_reason"] for r in result.records] == [
        "object below the plates" if f else None for f in feasible]
    lines = [json.loads(line) for line in journal_lines(tmp_path / "r")]
    assert [r["healthy"] for r in sorted(lines, key=lambda r: r["i"])] == [not f for f in feasible]
    rows = list(csv.DictReader(open(tmp_path / "r" / CSV_FILE)))
    assert [r["healthy"] for r in rows] == [str(not f) for f in feasible]
    assert [r["unhealthy_reason"] for r in rows] == ["object below the plates" if f else "" for f in feasible]
    assert result.n_infeasible == 4 - sum(feasible) and result.n_unhealthy == sum(feasible)
    assert (f"{4 - sum(feasible)} infeasible (CPG outside the IK workspace, not simulated), "
            f"{sum(feasible)} unhealthy (simulation failed its health check" in summary(result))


def test_a_journal_from_before_the_health_check_reads_as_healthy(complete_run, tmp_path):
    out = copy_of(complete_run, tmp_path)
    old = []
    for line in journal_lines(out):
        record = json.loads(line)
        del record["healthy"], record["unhealthy_reason"]
        old.append(json.dumps(record))
    (out / JOURNAL_FILE).write_text("\n".join(old) + "\n")
    result = resume(out, progress=False)
    assert [(r["healthy"], r["unhealthy_reason"]) for r in result.records] == [(True, None)] * 4
    assert result.n_unhealthy == 0
    assert [r["healthy"] for r in csv.DictReader(open(out / CSV_FILE))] == ["True"] * 4
