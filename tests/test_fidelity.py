"""A small subset of the fidelity gate (python -m oripixel_gym.experiments.fidelity runs the whole one:
15 published cases and 30 random sets, 5 s trials, docs/reproduction.md#fidelity-gate-the-physics-presets),
and its run folder: a kill resumed without a repeat or a loss, a cut last line healed, a damaged line, a
second writer and changed settings refused."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from oripixel_gym.core.cpg import cpg_feasible
from oripixel_gym.core.tasks import TASK_NAMES, make_task
from oripixel_gym.experiments import fidelity
from oripixel_gym.experiments.fidelity import REFERENCE, cases, compare, random_feasible_sets, run_case
from oripixel_gym.run_folder.journal import read_journal
from oripixel_gym.run_folder.lock import RunLock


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


# --- the gate's run folder: kills, damage and a second writer ---------------------------------------------
# 6 cases (the five published sets and one random set on object ii) under two variants, 0.3 s trials.
GATE_ARGS = ["--variants", "fast-10ms", "fast", "--random", "1", "--objects", "ii", "--duration", "0.3",
             "--workers", "1"]
REPO = Path(__file__).resolve().parents[1]


def exit_status(out, *extra):
    try:
        return fidelity.main(["--out", str(out), *GATE_ARGS, *extra])
    except SystemExit as exc:
        return exc.code


def trials(out):
    """The trials of ``out/trials.jsonl`` by (case, variant), their wall times left out."""
    return {fidelity.trial_key(r): {k: v for k, v in r.items() if k != "wall_s"}
            for r in read_journal(out / "trials.jsonl", fidelity.trial_key)}


@pytest.fixture(scope="module")
def clean(tmp_path_factory):
    """A clean run of GATE_ARGS: its folder and trials.jsonl lines."""
    out = tmp_path_factory.mktemp("clean") / "gate"
    assert exit_status(out) == 0
    lines = (out / "trials.jsonl").read_text().splitlines(keepends=True)
    assert len(lines) == 12
    return out, lines


def copy_with(clean, tmp_path, lines):
    out = tmp_path / "gate"
    shutil.copytree(clean[0], out)
    (out / "trials.jsonl").write_text("".join(lines))
    return out


def test_a_killed_gate_resumes_without_repeating_or_losing_a_trial(clean, tmp_path):
    out = tmp_path / "gate"
    run = subprocess.Popen([sys.executable, "-m", "oripixel_gym.experiments.fidelity", "--out", str(out), *GATE_ARGS],
                           cwd=REPO, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           text=True)
    journal = out / "trials.jsonl"
    try:
        deadline = time.monotonic() + 120
        while run.poll() is None and not (journal.exists() and journal.read_text()) and time.monotonic() < deadline:
            time.sleep(0.02)
        os.kill(run.pid, signal.SIGKILL)
        _, err = run.communicate(timeout=60)  # until its worker, left behind, has closed stderr
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
    assert run.returncode == -9 and "Traceback" not in err, err
    assert 0 < len(journal.read_text().splitlines()) < 12
    assert exit_status(out) == 0
    assert len(journal.read_text().splitlines()) == 12 and trials(out) == trials(clean[0])


def test_a_cut_last_line_is_healed_and_its_trial_run_once(clean, tmp_path, caplog):
    _, lines = clean
    out = copy_with(clean, tmp_path, [*lines[:-1], lines[-1][:30]])
    assert exit_status(out) == 0
    assert f"{out / 'trials.jsonl'}: line 12 is cut short" in caplog.text
    healed = (out / "trials.jsonl").read_text().splitlines(keepends=True)
    assert healed[:11] == lines[:11] and len(healed) == 12 and trials(out) == trials(clean[0])


def test_a_garbage_line_in_the_middle_is_refused_naming_the_file_and_line(clean, tmp_path, capsys):
    _, lines = clean
    out = copy_with(clean, tmp_path, [lines[0], "garbage\n", *lines[1:]])
    before = (out / "trials.jsonl").read_bytes()
    assert exit_status(out) == 2
    assert f"{out / 'trials.jsonl'}: line 2 is not valid JSON" in capsys.readouterr().err
    assert (out / "trials.jsonl").read_bytes() == before
    row = json.loads(lines[1])
    row["x"] = "far"
    (out / "trials.jsonl").write_text("".join([lines[0], json.dumps(row) + "\n", *lines[2:]]))
    assert exit_status(out) == 2
    assert f"{out / 'trials.jsonl'}: line 2 (trial ('{row['case']}', '{row['variant']}')): field 'x' is 'far', " \
           "not a number" in capsys.readouterr().err


def test_a_second_writer_of_one_out_is_refused_and_changed_settings_too(clean, tmp_path, capsys):
    out = tmp_path / "gate"
    out.mkdir()
    with RunLock(out):
        assert exit_status(out) == 2
    assert f"run folder {str(out)!r} is in use" in capsys.readouterr().err and not list(out.iterdir())
    assert exit_status(clean[0], "--duration", "1", "--seed=3") == 2
    assert ("--duration 1.0 (the run has 0.3); --seed 3 (the run has 0)" in capsys.readouterr().err)
    summary = json.loads((clean[0] / "summary.json").read_text())
    assert exit_status(clean[0], "--variants", "fast") == 0  # a choice among the run's trials: nothing to run
    assert json.loads((clean[0] / "summary.json").read_text()).keys() == summary.keys()
    assert len((clean[0] / "trials.jsonl").read_text().splitlines()) == 12
