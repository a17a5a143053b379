"""oripixel-sweep (Fig. 6): the case grids, the parameter sets per direction and mode, a tiny
resumable run through the process pool with its CSV, summary and figure, and its run folder: a kill
resumed without a repeat or a loss, a cut last line healed, a damaged line and a second writer refused,
the options of a continued sweep checked as parsed values."""

import inspect
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from oripixel_gym.core.cpg import validate_params
from oripixel_gym.core.published import PUBLISHED_PARAMS
from oripixel_gym.core.tasks import make_task
from oripixel_gym.core.trial import TrialSettings
from oripixel_gym.experiments import sweeps
from oripixel_gym.run_folder.journal import JournalError
from oripixel_gym.run_folder.lock import RunLock


def test_grids_are_the_papers():
    assert sweeps.MASSES == (0.05, 0.2, 0.35, 0.5, 0.65, 0.8, 0.95)
    assert sweeps.WIDTHS == (1.25, 2.5, 3.75, 5.0, 6.25, 7.5, 8.75)
    assert len(sweeps.FRICTIONS) == 50 and sweeps.FRICTIONS[0] == 0.02 and sweeps.FRICTIONS[-1] == 1.0
    assert len(sweeps.mass_width_cases()) == 7 * 7 * 4 * 2
    assert len(sweeps.friction_cases()) == 50 * 4 * 2
    quick = sweeps.mass_width_cases(quick=True)
    assert len(quick) == 3 * 3 * 8 and {c["duration"] for c in quick} == {2.0}
    assert {c["physics"] for c in sweeps.friction_cases()} == {"fast"}


@pytest.mark.parametrize("direction", sweeps.DIRECTIONS)
@pytest.mark.parametrize("mode", sweeps.MODES)
def test_each_direction_gets_a_valid_set(direction, mode):
    params = sweeps.sweep_params(direction, mode)
    low, high = TrialSettings(make_task(direction), (0, 0, 0, 0)).action_bounds
    validate_params(params, low, high)
    if mode == "fast":
        label = sweeps.TASK_OF_LABEL[direction]
        np.testing.assert_array_equal(params, PUBLISHED_PARAMS["fast", label])
    else:
        smooth = PUBLISHED_PARAMS["smooth", "Y+"]
        np.testing.assert_array_equal(params[[0, 1, 2, 3, 4, 6, 7]], smooth[[0, 1, 2, 3, 4, 6, 7]])
        assert math.isclose(params[5], smooth[5] + (math.pi if direction in ("y+", "x-") else 0.0))


def test_the_widest_box_fits_with_room_to_travel():
    grid = sweeps.MASS_WIDTH_GRID
    far_edge = (grid - 1) * sweeps.SPAN + 0.05
    for direction in sweeps.DIRECTIONS:
        w = sweeps.WIDTHS[-1] * sweeps.SPAN
        x, y = sweeps.mass_width_start(direction, w, grid)
        along = x if direction[0] == "x" else y
        trailing = along - w / 2 if direction.endswith("+") else along + w / 2
        lead_room = far_edge - (along + w / 2) if direction.endswith("+") else (along - w / 2) + 0.05
        assert math.isclose(trailing, -0.05) or math.isclose(trailing, far_edge)
        assert lead_room >= 2 * sweeps.SPAN


def test_tiny_sweep_runs_resumes_and_writes_its_outputs(tmp_path, monkeypatch):
    cases = [dict(c, duration=1.0) for c in sweeps.friction_cases() if c["friction"] in (0.3, 0.6)
             and c["direction"] == "x+" and c["mode"] == "fast"]
    rows = sweeps.run_sweep(cases, tmp_path, workers=2, progress=False)
    assert [r["friction"] for r in rows] == [0.3, 0.6] and all(r["healthy"] for r in rows)
    assert all(r["v"] > 0 for r in rows)  # fast X+ drives object i towards +x
    lines = (tmp_path / "results.jsonl").read_text().splitlines()
    assert len(lines) == 2
    monkeypatch.setattr(sweeps, "run_case", lambda case: pytest.fail("a finished case ran again"))
    again = sweeps.run_sweep(cases, tmp_path, workers=1, progress=False)
    assert again == rows and len((tmp_path / "results.jsonl").read_text().splitlines()) == 2
    monkeypatch.setattr(sweeps, "SWEEPS", {**sweeps.SWEEPS, "friction": (lambda *a: cases, sweeps.friction_summary,
                                                                           sweeps.plot_friction)})
    assert sweeps.main(["friction", "--out", str(tmp_path), "--no-progress"]) == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["trials"] == 2 and summary["cases"]["fast x+"]["stable_from_friction"] == 0.3
    assert (tmp_path / "friction.png").stat().st_size > 10_000
    assert (tmp_path / "results.csv").read_text().count("\n") == 3


def test_a_sweep_of_a_fitted_simulation_runs_its_settings_and_keeps_them(tmp_path, monkeypatch, capsys):
    fitted = tmp_path / "fit.json"
    fitted.write_text(json.dumps({"settings": {"servo_kp": 3.0}}))

    def one_case(quick, duration, physics, settings=None):
        return [dict(c, duration=1.0) for c in sweeps.friction_cases(quick, duration, physics, settings)
                if c["friction"] == 0.6 and c["direction"] == "x+" and c["mode"] == "fast"]

    monkeypatch.setattr(sweeps, "SWEEPS", {**sweeps.SWEEPS, "friction": (one_case, *sweeps.SWEEPS["friction"][1:])})
    default, stiff = tmp_path / "default", tmp_path / "stiff"
    assert sweeps.main(["friction", "--out", str(default), "--no-progress"]) == 0
    assert sweeps.main(["friction", "--out", str(stiff), "--settings", str(fitted), "--no-progress"]) == 0
    row = json.loads((stiff / "results.jsonl").read_text())
    assert row["settings"] == {"servo_kp": 3.0} and "settings" not in json.loads((default / "results.jsonl").read_text())
    assert json.loads((stiff / "run.json").read_text())["settings"] == {"servo_kp": 3.0}
    assert row["v"] > 1.5 * json.loads((default / "results.jsonl").read_text())["v"]  # a stiffer servo: faster
    fitted.write_text(json.dumps({"settings": {"servo_kp": 2.0}}))
    with pytest.raises(SystemExit) as exc:
        sweeps.main(["friction", "--out", str(stiff), "--settings", str(fitted)])
    assert exc.value.code == 2 and "--settings" in capsys.readouterr().err
    fitted.write_text(json.dumps({"settings": {"servo_kp": -1}}))
    with pytest.raises(SystemExit) as exc:
        sweeps.main(["friction", "--out", str(tmp_path / "bad"), "--settings", str(fitted)])
    assert exc.value.code == 2 and "servo_kp" in capsys.readouterr().err


def test_mass_width_summary_and_figure(tmp_path):
    rows = []
    for c in sweeps.mass_width_cases(quick=True):
        v = 0.002 if c["width_spans"] < 2 else 0.02  # a small box barely moves
        rows.append(dict(c, v=v, healthy=True, feasible=True))
    summary = sweeps.mass_width_summary(rows)
    assert all(case["robust_from_width_spans"] == 2.5 for case in summary["cases"].values())
    sweeps.plot_mass_width(summary, tmp_path / "mw.png")
    assert (tmp_path / "mw.png").stat().st_size > 10_000


def test_bad_options_exit_with_status_2(capsys):
    for argv in (["mass-width", "--workers", "0"], ["friction", "--duration", "0"], ["nonsense"]):
        with pytest.raises(SystemExit) as e:
            sweeps.main(argv)
        assert e.value.code == 2


# --- the sweep's run folder: kills, damage and a second writer --------------------------------------------
def tiny_cases(quick, duration, physics, settings=None):
    """8 cases of the mass-width sweep (the 50 g box 1.25 spans wide, both modes, four directions) on 3 x 3 modules."""
    return [dict(c, grid=3, start_xy=sweeps.mass_width_start(c["direction"], c["width_spans"] * sweeps.SPAN, 3))
            for c in sweeps.mass_width_cases(True, duration, physics, settings)
            if c["width_spans"] == 1.25 and c["mass"] == 0.05]


# oripixel-sweep mass-width on the tiny cases, as a process of its own.
TINY_SWEEP = f"""
import sys
from oripixel_gym.experiments import sweeps

{inspect.getsource(tiny_cases)}
if __name__ == "__main__":
    sweeps.SWEEPS["mass-width"] = (tiny_cases, *sweeps.SWEEPS["mass-width"][1:])
    sys.exit(sweeps.main(sys.argv[1:]))
"""
TINY_ARGS = ["mass-width", "--duration", "0.3", "--workers", "1", "--no-progress"]
REPO = Path(__file__).resolve().parents[1]


def without_wall(rows):
    return [{k: v for k, v in row.items() if k != "wall_s"} for row in rows]


def rerun(out, *extra):
    """oripixel-sweep's exit status on the tiny cases in ``out``, also when it exits through the parser."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setitem(sweeps.SWEEPS, "mass-width", (tiny_cases, *sweeps.SWEEPS["mass-width"][1:]))
        try:
            return sweeps.main([*TINY_ARGS, "--out", str(out), *extra])
        except SystemExit as exc:
            return exc.code


@pytest.fixture(scope="module")
def clean(tmp_path_factory):
    """A clean tiny sweep: its folder, results.jsonl lines and rows."""
    out = tmp_path_factory.mktemp("clean") / "sweep"
    assert rerun(out) == 0
    lines = (out / "results.jsonl").read_text().splitlines(keepends=True)
    assert len(lines) == 8
    return out, lines, list(sweeps.read_done(out / "results.jsonl").values())


def copy_with(clean, tmp_path, lines):
    """A copy of the clean sweep's folder whose results.jsonl holds ``lines``."""
    out = tmp_path / "sweep"
    shutil.copytree(clean[0], out)
    (out / "results.jsonl").write_text("".join(lines))
    return out


@pytest.mark.parametrize("how", ["SIGKILL", "Ctrl-C"])
def test_a_killed_sweep_resumes_without_repeating_or_losing_a_trial(clean, tmp_path, how):
    script = tmp_path / "tiny_sweep.py"
    script.write_text(TINY_SWEEP)
    out = tmp_path / "sweep"
    run = subprocess.Popen([sys.executable, str(script), *TINY_ARGS, "--out", str(out)], cwd=REPO,
                           start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    journal = out / "results.jsonl"
    try:
        deadline = time.monotonic() + 120
        while run.poll() is None and not (journal.exists() and journal.read_text()) and time.monotonic() < deadline:
            time.sleep(0.02)
        if how == "SIGKILL":
            os.kill(run.pid, signal.SIGKILL)  # the sweep only: its worker is left to end by itself
        else:
            os.killpg(run.pid, signal.SIGINT)  # a terminal's Ctrl-C reaches the worker too
        _, err = run.communicate(timeout=60)  # until the last worker has closed stderr
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
    assert "Traceback" not in err, err
    assert run.returncode == (-9 if how == "SIGKILL" else 130)
    done = len(journal.read_text().splitlines())
    assert 0 < done < 8  # killed mid-way
    assert rerun(out) == 0
    assert len(journal.read_text().splitlines()) == 8  # each case once: the journal refuses a case on two lines
    rows = list(sweeps.read_done(journal).values())
    assert without_wall(rows) == without_wall(clean[2])
    summary, clean_summary = (json.loads((o / "summary.json").read_text()) for o in (out, clean[0]))
    assert {**summary, "wall_s": 0} == {**clean_summary, "wall_s": 0}


def test_a_cut_last_line_is_healed_and_its_trial_run_once(clean, tmp_path, caplog):
    _, lines, rows = clean
    out = copy_with(clean, tmp_path, [*lines[:-1], lines[-1][:40]])  # killed while writing the last trial
    assert rerun(out) == 0
    assert f"{out / 'results.jsonl'}: line 8 is cut short" in caplog.text
    healed = (out / "results.jsonl").read_text().splitlines(keepends=True)
    assert healed[:7] == lines[:7] and len(healed) == 8  # the cut trial run again, once
    assert without_wall(sweeps.read_done(out / "results.jsonl").values()) == without_wall(rows)
    assert rerun(out) == 0 and (out / "results.jsonl").read_text().splitlines(keepends=True) == healed


def test_a_garbage_line_in_the_middle_is_refused_naming_the_file_and_line(clean, tmp_path, capsys):
    _, lines, _ = clean
    out = copy_with(clean, tmp_path, [lines[0], "{garbage\n", *lines[1:]])
    before = (out / "results.jsonl").read_bytes()
    assert rerun(out) == 2
    assert f"oripixel-sweep: error: {out / 'results.jsonl'}: line 2 is not valid JSON" in capsys.readouterr().err
    assert (out / "results.jsonl").read_bytes() == before  # nothing appended, nothing cut
    with pytest.raises(JournalError, match="line 2 is not valid JSON"):
        sweeps.read_done(out / "results.jsonl")  # as oripixel-report reads it
    row = json.loads(lines[2])
    del row["v"]
    (out / "results.jsonl").write_text("".join([lines[0], lines[1], json.dumps(row) + "\n", *lines[3:]]))
    assert rerun(out) == 2
    assert f"{out / 'results.jsonl'}: line 3 (trial " in capsys.readouterr().err


def test_a_second_writer_of_one_out_is_refused(clean, tmp_path, capsys):
    out = tmp_path / "sweep"
    out.mkdir()
    with RunLock(out):  # another sweep writing the folder
        assert rerun(out) == 2
    assert f"run folder {str(out)!r} is in use: process {os.getpid()}" in capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == []


def test_a_continued_sweep_takes_its_settings_and_refuses_changed_options_as_parsed_values(clean, capsys):
    out = clean[0]
    assert json.loads((out / "run.json").read_text()) == {"sweep": "mass-width", "quick": False, "physics": "fast",
                                                         "duration": 0.3}
    for changed, named in ((["--duration=0.5"], "--duration 0.5 (the run has 0.3)"),
                           (["--physics", "paper"], "--physics paper (the run has fast)"),
                           (["--quick"], "--quick True (the run has False)")):
        assert rerun(out, *changed) == 2
        assert named in capsys.readouterr().err
    assert rerun(out, "--dur", "0.5") == 2
    assert "unrecognized arguments: --dur 0.5" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:
        sweeps.main(["friction", "--out", str(out)])
    assert exc.value.code == 2 and "holds the mass-width sweep, not the friction sweep" in capsys.readouterr().err
    assert rerun(out, "--duration", "0.30", "--physics", "fast") == 0  # the run's values, spelled otherwise
    assert len((out / "results.jsonl").read_text().splitlines()) == 8
