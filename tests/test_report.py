"""oripixel-report: a row per claim, "not available" rows naming the command for missing inputs, the
agreement arithmetic, the trial cache, and the emulated authors' leg order. Trials come from a fake
runner (no 5 s trials); one real trial of 0.3 s checks the runner's figures."""

import json
import logging
import math
import os
import re

import numpy as np
import pytest

from oripixel_gym.core import kinematics
from oripixel_gym.core.geometry import yaw_quat
from oripixel_gym.core.kinematics import canfield_ik
from oripixel_gym.core.tasks import AXIS_AZIMUTH
from oripixel_gym.experiments import report, sweeps
from oripixel_gym.run_folder.lock import RunLock, RunLockedError

CLAIMS = (
    "fast mode speed along Y", "fast mode speed along X", "smooth mode speed along Y", "smooth mode speed along X",
    "fast mode z std", "smooth mode z std", "fast mode rotation (yaw) std", "smooth mode rotation (yaw) std",
    "smooth / fast speed ratio", "pure rotation cw", "pure rotation ccw", "Fig. 6(a)", "Fig. 6(b)",
    "Table II: objects i-vi", "Fig. 2(b): the workspace first expands", "the X+ set drives -x",
)


class FakeRunner:
    """Trial figures made from the spec, with the paper's prototype figures unless planted; counts calls.

    ``speed_mm_s``: planted speed per (mode, axis); ``mirror``: whether the authors' leg order mirrors x.
    """

    def __init__(self, speed_mm_s=None, mirror=True):
        self.speed = {**report.PROTOTYPE_SPEED_MM_S, **(speed_mm_s or {})}
        self.mirror = mirror
        self.calls = []

    def __call__(self, spec):
        self.calls.append(spec)
        mode, axis, sign = spec["mode"], spec["task"][0], 1.0 if spec["task"][1] == "+" else -1.0
        v = self.speed[mode, axis] * 1e-3 * spec.get("settings", {}).get("servo_kp", 1.0)  # a stiffer servo: faster
        d = np.zeros(2)
        d["xy".index(axis)] = sign * v * report.TRIAL_DURATION
        if spec["leg_order"] == "authors" and axis == "x" and self.mirror:
            d[0] = -d[0]
        return {"v": v, "speed": v, "displacement_x": d[0], "displacement_y": d[1],
                "z_std": report.PROTOTYPE_Z_STD_MM[mode] * 1e-3, "max_z": 0.01, "yaw_change": 0.0,
                "feasible": True, "healthy": True, "unhealthy_reason": None,
                "yaw_std": report.PROTOTYPE_ROTATION_STD_RAD[mode], "tilt_std": 0.001, "wall_s": 0.0}


def sweep_rows(cases, speed_of):
    return [dict(c, v=speed_of(c), healthy=True, feasible=True, case_keys=sorted(c)) for c in cases]


def write_inputs(runs, friction_threshold=0.3):
    """A tiny results folder: both sweeps, the paper-cases table (a rotation case cw only), objects v and vi."""
    mw = sweep_rows(sweeps.mass_width_cases(quick=True), lambda c: 0.002 if c["width_spans"] < 2 else 0.02)
    fr = sweep_rows(sweeps.friction_cases(quick=True), lambda c: 0.005 if c["friction"] < friction_threshold else 0.02)
    for name, rows, summarise in (("mass-width", mw, sweeps.mass_width_summary), ("friction", fr,
                                                                                   sweeps.friction_summary)):
        folder = runs / f"sweep-{name}"
        folder.mkdir(parents=True)
        (folder / "summary.json").write_text(json.dumps(summarise(rows)))
        (folder / "results.jsonl").write_text("\n".join(json.dumps(r) for r in rows[:1]))
        (folder / f"{name}.png").write_bytes(b"a figure")
    seed = {"seed": 0, "reward": 0.07, "v": 0.0, "omega": 0.07, "rescore": {"reward": 0.06, "v": 0.0, "omega": 0.06}}
    published = {"paper": {"reward": 0.024, "v": 0.024, "omega": 0.0}}
    table = {"budget": 8, "physics": "fast", "rescore_physics": "paper", "cases": [
        {"case": "fast-x+", "task": "x+", "mode": "fast", "metric": "v", "reference": {"published": published},
         "optimizers": {"hebo": {"seeds": [dict(seed, reward=0.03, v=0.03, rescore={"reward": 0.025, "v": 0.025})]}}},
        {"case": "rotation-cw", "task": "cw", "mode": "rotation", "metric": "omega", "reference": {"published": {}},
         "optimizers": {"hebo": {"seeds": [seed]}, "random": {"seeds": [dict(seed, reward=0.01)]}}},
    ]}
    (runs / "paper-cases").mkdir(parents=True)
    (runs / "paper-cases" / "table.json").write_text(json.dumps(table))
    (runs / "deformables").mkdir()
    (runs / "deformables" / "results_test.json").write_text(json.dumps(
        [{"obj": o, "label": "X+", "task": "x+", "v_mm_s": 20.0, "dx_mm": 100.0, "dy_mm": 1.0, "healthy": True}
         for o in ("v", "vi")]))


def table_row(page, claim):
    """The cells of the claims-table row that starts with ``claim``."""
    line = next(line for line in page.splitlines() if line.startswith(f"| {claim}"))
    return [cell.strip() for cell in line.strip("|").split("|")]


def build(tmp_path, runner, **kwargs):
    page = report.build_report(tmp_path / "out", tmp_path / "runs", runner=runner, progress=False, **kwargs)
    return page.read_text()


def test_the_page_has_a_row_per_claim_and_its_figures(tmp_path):
    write_inputs(tmp_path / "runs")
    page = build(tmp_path, FakeRunner())
    for claim in CLAIMS:
        assert re.search(rf"^\| [^|]*{re.escape(claim)}", page, re.M), claim
    unavailable = [line for line in page.split("## ")[0].splitlines() if "not available" in line]
    assert len(unavailable) == 1 and unavailable[0].startswith("| pure rotation ccw")  # the table has no ccw case
    for name in ("sweep-mass-width.png", "sweep-friction.png", "workspace_height_inclination.png", "workspace_polar.png"):
        assert (tmp_path / "out" / name).exists() and f"]({name})" in page
    assert "| fast-x+ | 24.00 mm/s | hebo seed 0 | 30.00 mm/s | 25.00 mm/s | yes |" in page
    assert table_row(page, "pure rotation cw")[2] == "0.06 rad/s"  # the best run (hebo), paper re-score


def test_the_fitted_simulation_is_shown_beside_the_default_one(tmp_path):
    write_inputs(tmp_path / "runs")
    fitted = tmp_path / "fit.json"
    fitted.write_text(json.dumps({"settings": {"servo_kp": 2.0}}))
    runner = FakeRunner()
    page = build(tmp_path, runner, fitted=fitted)
    assert "## The fitted simulation" in page and "`servo_kp=2.0`" in page
    assert table_row(page, "fast mode speed along Y (mean of y+ and y-) (fitted simulation)")[2:5] == [
        "60 mm/s", "+30 mm/s (+100%)", "**no**"]
    assert table_row(page, "fast mode speed along Y (mean of y+ and y-)")[2] == "30 mm/s"  # the default's row kept
    assert "| fast mode speed along Y (mean of y+ and y-) | 30 mm/s | 30 mm/s (+0%) | 60 mm/s (+100%) |" in page
    assert sum(c.get("settings") == {"servo_kp": 2.0} for c in runner.calls) == 8 + 7  # published sets, objects
    assert "run `oripixel-sweep friction --settings" in page
    fr = sweep_rows(sweeps.friction_cases(quick=True), lambda c: 0.005 if c["friction"] < 0.2 else 0.02)
    (tmp_path / "runs" / "sweep-friction-fitted").mkdir()
    (tmp_path / "runs" / "sweep-friction-fitted" / "summary.json").write_text(json.dumps(sweeps.friction_summary(fr)))
    page = build(tmp_path, runner, fitted=fitted)
    assert "the speed is stable from friction 0.20 (median over the cases); paper 0.3" in page
    assert "## The fitted simulation" not in build(tmp_path, runner)  # without a fitted file: no section


def test_missing_inputs_give_not_available_rows_naming_the_command(tmp_path):
    (tmp_path / "runs").mkdir()
    page = build(tmp_path, FakeRunner())
    for claim, command in (("Fig. 6(a)", "mass-width"), ("Fig. 6(b)", "friction"), ("pure rotation cw", "rotation"),
                           ("pure rotation ccw", "rotation"), ("Table II", "deformables")):
        row = table_row(page, claim)
        assert f"not available: run `{report.COMMANDS[command]}`" in row[2] and row[4] == "n/a", claim
    assert f"Not available: run `{report.COMMANDS['paper-cases']}`" in page


def test_a_ccw_case_missing_from_the_table_is_not_run(tmp_path):
    write_inputs(tmp_path / "runs")
    page = build(tmp_path, FakeRunner())
    assert table_row(page, "pure rotation ccw")[2] == f"not available: run `{report.COMMANDS['rotation']}`"


def test_a_planted_figure_far_from_the_papers_disagrees_by_its_difference(tmp_path):
    write_inputs(tmp_path / "runs", friction_threshold=0.1)
    page = build(tmp_path, FakeRunner(speed_mm_s={("fast", "y"): 10.0}, mirror=False))
    assert table_row(page, "fast mode speed along Y")[1:5] == ["30 mm/s", "10 mm/s", "-20 mm/s (-67%)", "**no**"]
    assert table_row(page, "fast mode speed along X")[1:5] == ["25 mm/s", "25 mm/s", "+0 mm/s (+0%)", "yes"]
    assert table_row(page, "fast mode z std")[4] == "yes"
    assert table_row(page, "Fig. 6(b)")[1:5] == ["0.3", "0.1", "-0.2 (grid points either side: 0.02, 0.2)", "**no**"]
    assert table_row(page, "Fig. 6(a)")[3:5] == ["-0.5 spans (grid points either side: 1.25, 3.75)", "yes"]
    assert table_row(page, "Reference simulation")[4] == "**no**"  # the authors' X+ run did not go -x
    assert "Where the simulation disagrees with the paper: fast mode speed along Y" in page


@pytest.mark.parametrize("factor, agrees", [(1.24, True), (1.26, False), (0.76, True), (0.74, False)])
def test_relative_agreement_is_within_the_tolerance(factor, agrees):
    row = report.relative_row("c", 20.0, 20.0 * factor, "mm/s", "s")
    assert row.agrees is agrees and row.difference.startswith(f"{20.0 * (factor - 1):+.3g} mm/s")


def test_a_second_run_reuses_every_cached_trial(tmp_path):
    write_inputs(tmp_path / "runs")
    first = FakeRunner()
    build(tmp_path, first)
    assert len(first.calls) == 8 + len(report.OBJECT_TRIALS) - 2 + 4  # published, objects i-iv, authors' order
    second = FakeRunner()
    page = build(tmp_path, second)
    assert second.calls == [] and "6 of 6 moved" in page


def test_run_missing_runs_objects_v_vi_and_the_quick_sweeps(tmp_path, monkeypatch):
    (tmp_path / "runs").mkdir()
    sweeps_run = []
    monkeypatch.setattr(report, "run_quick_sweep", lambda out, name, progress: sweeps_run.append(name))
    runner = FakeRunner()
    page = build(tmp_path, runner, run_missing=True)
    assert sorted(s["obj"] for s in runner.calls if s["obj"] in report.DEFORMABLES) == ["v", "vi"]
    assert sweeps_run == ["mass-width", "friction"]
    assert table_row(page, "Table II")[2] == "6 of 6 moved"


def test_the_authors_leg_order_is_this_packages_at_the_azimuth_mirrored_about_60_deg():
    h, psi, delta = 0.035, np.radians(20.0), np.linspace(0.0, 2.0 * np.pi, 36, endpoint=False)
    ours = canfield_ik(h, psi, delta)[0]
    with report.ik_leg_order("authors"):
        theirs = canfield_ik(h, psi, delta)[0]
    np.testing.assert_allclose(theirs, canfield_ik(h, psi, 2.0 * np.pi / 3.0 - delta)[0], atol=1e-12)
    np.testing.assert_allclose(theirs[:, [1, 0, 2]], ours, atol=1e-12)  # legs 0 and 1 swap seats
    y, x = [np.searchsorted(delta, AXIS_AZIMUTH[a]) for a in "yx"]
    np.testing.assert_allclose(theirs[y], ours[y], atol=1e-12)  # the Y azimuth commands the same angles
    assert not np.allclose(theirs[x], ours[x])  # the X azimuth does not
    assert kinematics.IK_LEG_AZIMUTHS == report.LEG_ORDERS["package"]
    assert report.authors_order_azimuth_error() < 1e-12


def test_the_leg_order_is_restored_after_an_error():
    with pytest.raises(RuntimeError), report.ik_leg_order("authors"):
        raise RuntimeError
    assert kinematics.IK_LEG_AZIMUTHS == report.LEG_ORDERS["package"]


def test_rotation_std_of_a_known_yaw_oscillation():
    yaw = 0.01 * np.sin(np.linspace(0.0, 4.0 * np.pi, 400, endpoint=False))
    std = report.rotation_std(np.array([yaw_quat(a) for a in yaw]))
    assert math.isclose(std["yaw_std"], 0.01 / math.sqrt(2.0), rel_tol=1e-6) and std["tilt_std"] < 1e-12


def test_the_real_runner_returns_the_figures_the_page_uses():
    spec = dict(report.trial_spec("x+", "fast", sweeps.sweep_params("x+", "fast"), obj="ii", physics="fast"),
                duration=0.3)
    figures = report.run_trial(spec)
    assert figures["healthy"] and figures["feasible"]
    for key in ("v", "displacement_x", "displacement_y", "z_std", "yaw_std", "tilt_std"):
        assert math.isfinite(figures[key]), key


@pytest.mark.parametrize("content,reason", [
    ('{"budget": 8, "cases": [', "not valid JSON"),
    ('{"budget": 8, "physics": "fast", "rescore_physics": "paper", "cases": [{"case": "c", "task": "cw"}]}',
     r"cases\[0\].metric must be 'v' or 'omega', got None"),
])
def test_a_garbage_paper_cases_table_is_not_available_naming_the_file(tmp_path, content, reason):
    write_inputs(tmp_path / "runs")
    path = tmp_path / "runs" / "paper-cases" / "table.json"
    path.write_text(content)
    page = build(tmp_path, FakeRunner())
    for claim in ("pure rotation cw", "pure rotation ccw"):
        row = table_row(page, claim)
        assert re.fullmatch(rf"not available: {re.escape(str(path))}: .*{reason}.*", row[2]) and row[4] == "n/a"
    assert re.search(rf"## Optimiser table\n\nNot available: {re.escape(str(path))}: .*{reason}", page)
    assert table_row(page, "Fig. 6(a)")[4] == "yes"  # the other inputs are read as before


@pytest.mark.parametrize("content,reason", [
    ("garbage", "not valid JSON"),
    ('{"widths_spans": [1, 2], "cases": {"fast y+": {"reference_mm_s": 20.0}}}',
     "cases.fast y+.robust_from_width_spans must be a finite number or null, got None"),
])
def test_a_garbage_sweep_summary_is_not_available_naming_the_file(tmp_path, content, reason):
    write_inputs(tmp_path / "runs")
    path = tmp_path / "runs" / "sweep-mass-width" / "summary.json"
    path.write_text(content)
    page = build(tmp_path, FakeRunner())
    row = table_row(page, "Fig. 6(a)")
    assert row[2].startswith(f"not available: {path}: ") and reason in row[2] and row[4] == "n/a"
    assert table_row(page, "Fig. 6(b)")[4] == "yes"


def test_a_garbage_deformables_result_is_not_available_naming_the_file(tmp_path):
    write_inputs(tmp_path / "runs")
    path = tmp_path / "runs" / "deformables" / "results_test.json"
    path.write_text(json.dumps([{"obj": "v", "label": "X+", "v_mm_s": "fast", "dx_mm": 1.0}]))
    page = build(tmp_path, FakeRunner())
    problem = f"{path}: row 0.v_mm_s must be a finite number, got 'fast'"
    assert table_row(page, "Table II")[2] == f"4 of 4 run moved; v, vi not available: {problem}"
    assert f"| v | fast | not available: {problem} |" in page and f"Not read: {problem}." in page


@pytest.mark.parametrize("damage", ["cut", "garbage"])
def test_a_damaged_trial_cache_is_said_moved_aside_and_rebuilt(tmp_path, caplog, damage):
    write_inputs(tmp_path / "runs")
    build(tmp_path, FakeRunner())
    cache = tmp_path / "out" / report.CACHE_FILE
    text = cache.read_text()
    cache.write_text(text[: len(text) // 2] if damage == "cut" else '["not", "a", "cache"]')
    damaged = cache.read_text()
    again = FakeRunner()
    with caplog.at_level(logging.WARNING):
        page = build(tmp_path, again)
    assert f"{cache}: " in caplog.text and "every trial runs again" in caplog.text
    assert (tmp_path / "out" / "trials.json.damaged").read_text() == damaged
    assert len(again.calls) == 8 + len(report.OBJECT_TRIALS) - 2 + 4 and "6 of 6 moved" in page
    assert json.loads(cache.read_text()).keys() == json.loads(text).keys()  # rebuilt whole
    assert not [p.name for p in cache.parent.iterdir() if p.name.endswith(".tmp")]
    third = FakeRunner()
    build(tmp_path, third)
    assert third.calls == []


def test_a_second_report_on_one_out_folder_is_refused(tmp_path, capsys):
    write_inputs(tmp_path / "runs")
    out = tmp_path / "out"
    out.mkdir()
    runner = FakeRunner()
    with RunLock(out):  # the first report, still writing
        with pytest.raises(RunLockedError, match=f"run folder '{out}' is in use: process {os.getpid()}"):
            report.build_report(out, tmp_path / "runs", runner=runner, progress=False)
        assert report.main(["--out", str(out), "--runs", str(tmp_path / "runs"), "--no-progress"]) == 2
    assert runner.calls == [] and not (out / report.REPORT_FILE).exists()
    err = capsys.readouterr().err
    assert err.startswith(f"oripixel-report: error: run folder '{out}' is in use") and "Wait for it to finish" in err
