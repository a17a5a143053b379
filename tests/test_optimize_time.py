"""The wall-time limit (``--time``): parsing, a run that stops by time, and a resume that continues the
time left without losing or repeating an evaluation. The clock is faked where the test needs a
stopping point that does not depend on the machine's speed."""

from __future__ import annotations

import itertools
import json

import pytest
from small_envs import SMALL_SURFACE, cli_arguments
from test_optimize_journal import InterruptAfter, outcome

import baselines.optimization.runner as runner
from baselines import optimize, resume
from baselines.optimization.cli import main, summary
from baselines.optimization.journal import JOURNAL_FILE, PENDING_FILE, RUN_FILE
from baselines.optimization.run_config import BATCH_PER_WORKER, DEFAULT_BUDGET, RunConfig, parse_duration
from baselines.optimization.runner import RunLoop, create_run, load_run
from oripixel_gym.sim.simulation import SurfaceSimulator

TINY = dict(**SMALL_SURFACE, duration=0.3, settle=0.1)


@pytest.mark.parametrize("text,seconds", [("90", 90.0), ("90s", 90.0), ("2.5m", 150.0), ("30m", 1800.0),
                                          ("1h", 3600.0), ("1h30m", 5400.0), (45, 45.0)])
def test_durations(text, seconds):
    assert parse_duration(text) == seconds


@pytest.mark.parametrize("text", ["abc", "", "0", "-3", "1x", "m"])
def test_bad_durations_are_named(text):
    with pytest.raises(ValueError, match="time must be a"):
        parse_duration(text)


def test_time_and_budget_defaults_in_run_json(tmp_path, capsys):
    assert RunConfig(env={"task": "y+"}).validated().budget == DEFAULT_BUDGET
    timed = RunConfig(env={"task": "y+"}, time="30m").validated()
    assert timed.time == 1800.0 and timed.budget is None and timed.cap is None and timed.fixed_layout
    out = create_run(tmp_path / "r", RunConfig(env={"task": "y+", **TINY}, optimizer="random", time="90s"),
                     workers=3)
    stored = json.loads((out / RUN_FILE).read_text())["config"]
    assert (stored["time"], stored["budget"], stored["batch"]) == (90.0, None, BATCH_PER_WORKER * 3)
    assert load_run(out).time == 90.0
    with pytest.raises(SystemExit) as info:
        main(["--out", str(tmp_path / "bad"), "--time", "soon"])
    assert info.value.code == 2 and "argument --time: time must be a duration such as 90" in capsys.readouterr().err
    assert not (tmp_path / "bad").exists()


def fake_clock(monkeypatch, step: float = 1.0) -> None:
    """Each journaled evaluation advances the run's clock by ``step`` s (a new count each session)."""
    ticks = itertools.count(1)
    monkeypatch.setattr(RunLoop, "clock", lambda self: self._clock_start + step * next(ticks))


def test_a_run_stops_at_its_time_and_a_complete_run_stays_complete(tmp_path, monkeypatch):
    """Budget 100, time 8 "s" of one tick per evaluation: the 8th evaluation, the end of batch 1, is the
    last (a limit inside a batch would leave it to the race of the running evaluations); resuming
    evaluates nothing."""
    fake_clock(monkeypatch)
    result = optimize(task="y+", mode="fast", out=tmp_path / "r", budget=100, time=8, batch=4, optimizer="random",
                      seed=7, workers=1, progress=False, **TINY)
    assert result.complete and result.timed_out and not result.stopped_early
    assert [r["elapsed"] for r in result.records] == [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]
    assert sorted(p.name for p in (tmp_path / "r").iterdir()) == sorted(
        [RUN_FILE, JOURNAL_FILE, "best.json", "evaluations.csv", "convergence.png"])
    best = json.loads((tmp_path / "r" / "best.json").read_text())
    assert best["complete"] and best["timed_out"] and best["elapsed"] == 8.0 and best["time"] == 8.0
    assert "8 of 100 evaluations in 8 s of 8 s (stopped at the time limit)" in summary(result)

    def refuse(*args, **kwargs):
        raise AssertionError("a complete run evaluated again")

    monkeypatch.setattr(runner, "make_backend", refuse)
    again = resume(tmp_path / "r", progress=False)
    assert again.complete and outcome(again.records) == outcome(result.records)


def test_the_budget_stops_a_run_before_its_time(tmp_path, monkeypatch):
    fake_clock(monkeypatch)
    result = optimize(task="y+", mode="fast", out=tmp_path / "r", budget=5, time=100, batch=4, optimizer="random",
                      seed=7, workers=1, progress=False, **TINY)
    assert result.complete and not result.timed_out and len(result.records) == 5


@pytest.mark.parametrize("name,seed", [("random", 7), ("cmaes", 4)])
def test_a_resume_continues_the_time_left_without_repeating(tmp_path, monkeypatch, name, seed):
    """Interrupted after 6 of the 12 evaluations its time allows: the resumed session's clock starts
    at the last journaled evaluation's, and the journal ends as the uninterrupted run's."""
    kwargs = dict(task="y+", mode="fast", time=12, batch=4, optimizer=name, seed=seed, workers=1, progress=False,
                  **TINY)
    fake_clock(monkeypatch)
    reference = optimize(out=tmp_path / "ref", **kwargs)
    assert reference.timed_out and len(reference.records) == 12

    make_backend = runner.make_backend
    fake_clock(monkeypatch)
    monkeypatch.setattr(runner, "make_backend", lambda *a, **k: InterruptAfter(make_backend(*a, **k), 6))
    with pytest.raises(KeyboardInterrupt):
        optimize(out=tmp_path / "run", **kwargs)
    monkeypatch.setattr(runner, "make_backend", make_backend)
    assert len((tmp_path / "run" / JOURNAL_FILE).read_text().splitlines()) == 6
    fake_clock(monkeypatch)
    resumed = resume(tmp_path / "run", workers=1, progress=False)
    assert resumed.complete and resumed.timed_out
    assert outcome(resumed.records) == outcome(reference.records)
    assert [r["elapsed"] for r in resumed.records] == [float(k) for k in range(1, 13)]
    lines = [json.loads(line) for line in (tmp_path / "run" / JOURNAL_FILE).read_text().splitlines()]
    assert sorted(r["i"] for r in lines) == list(range(12))
    assert not (tmp_path / "run" / PENDING_FILE).exists()


def test_a_real_clock_stops_a_tiny_run(tmp_path):
    """No fake: a 2 s limit ends a run that has no budget; the evaluations running at the limit are
    journaled, those not started dropped, so the journal is a run of indices from 0."""
    result = optimize(task="y+", mode="fast", out=tmp_path / "r", time="2s", batch=4, optimizer="random", seed=7,
                      workers=2, progress=False, **TINY)
    assert result.complete and result.timed_out and result.config.budget is None
    assert any(r["elapsed"] >= 2.0 for r in result.records)
    assert sorted(r["i"] for r in result.records) == list(range(len(result.records)))


def test_cli_time_run_and_resume_conflict(tmp_path, capsys, monkeypatch):
    fake_clock(monkeypatch)
    out = tmp_path / "run"
    args = ["--out", str(out), "--task", "y+", *cli_arguments(SMALL_SURFACE), "--duration", "0.3", "--settle", "0.1",
            "--time", "4s", "--batch", "2", "--optimizer", "random", "--workers", "1", "--no-progress"]
    assert main(args) == 0
    assert "4 evaluations in 4 s of 4 s (stopped at the time limit)" in capsys.readouterr().out
    monkeypatch.setattr(SurfaceSimulator, "run_trial", lambda *a, **k: pytest.fail("simulated again"))
    assert main(["--out", str(out), "--resume", "--time", "4", "--no-progress"]) == 0  # the same time, spelt otherwise
    with pytest.raises(SystemExit) as info:
        main(["--out", str(out), "--resume", "--time", "1m"])
    assert info.value.code == 2 and "--time 60.0 (the run has 4.0)" in capsys.readouterr().err
