"""oripixel-sweep (Fig. 6): the case grids, the parameter sets per direction and mode, and a tiny
resumable run through the process pool with its CSV, summary and figure."""

import json
import math

import numpy as np
import pytest

from oripixel_gym.core.cpg import validate_params
from oripixel_gym.core.published import PUBLISHED_PARAMS
from oripixel_gym.core.tasks import make_task
from oripixel_gym.core.trial import TrialSettings
from oripixel_gym.experiments import sweeps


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
