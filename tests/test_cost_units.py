"""Units of Eq. 4's J (``cost_units``): applied in one place, the mode's default, and why each mode has it.

The ranking tests run 5 s trials of object i on the fast physics preset (about 0.6 s each).
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from baselines.optimization import compare, paper_cases
from baselines.optimization.compare import curve
from baselines.optimization.run_config import RunConfig
from baselines.optimization.runner import OptimizationResult, create_run
from oripixel_gym import PUBLISHED_PARAMS, PUBLISHED_TASK, BatchEvaluator
from oripixel_gym.core.config import TrialConfig
from oripixel_gym.core.constants import COST_UNITS, MODE_WEIGHTS
from oripixel_gym.core.metrics import cost_terms, infeasible_cost

METRICS = {"v": 0.02, "omega": 0.1, "max_roll": 0.08, "max_pitch": 0.06, "max_z": 0.003}
# HEBO's best smooth-y- set when J was in si (runs/paper-cases, seed 0): the object moves 0.37 mm/s.
STILL_SMOOTH_SET = [0.011510621040343744, 0.37574517639367067, 0.4594305727936411, 0.03074078144170062,
                    0.1752816137084256, 3.031595501736736, 6.2804620986400455, 0.4973162779020742]
# Two random feasible rotation sets: one turns cw at 0.029 rad/s, one barely moves (0.0002 rad/s).
TURNING_CW_SET = [0.014739205492848625, 0.4195414483865828, 0.5799551026913589, 0.02759920505816555,
                  -0.05685711505064875, 1.815346512322236, 4.090736369148695, 0.4113505524957576]
STILL_CW_SET = [0.006834681153975384, 0.39787419247751443, 0.1433645657992681, 0.03404729434515453,
                0.09789654020777677, 0.4785626152953264, 1.7061505345804253, 0.1563805054470307]


def test_mm_scales_v_and_max_z_by_1000_and_mm_deg_the_angles_too():
    weights = (-2.0, 0.5, 3.0, 10.0)
    si, mm, mm_deg = (cost_terms(METRICS, weights, units) for units in ("si", "mm", "mm-deg"))
    assert mm["alpha_v"] == pytest.approx(1000 * si["alpha_v"], rel=1e-12) == -40.0  # -2 * 20 mm/s
    assert mm["varsigma_z"] == pytest.approx(1000 * si["varsigma_z"], rel=1e-12) == 30.0  # 10 * 3 mm
    assert mm["beta_omega"] == si["beta_omega"] and mm["gamma_tilt"] == si["gamma_tilt"]  # rad/s and rad
    assert mm_deg["alpha_v"] == mm["alpha_v"] and mm_deg["varsigma_z"] == mm["varsigma_z"]
    assert mm_deg["beta_omega"] == pytest.approx(0.5 * math.degrees(0.1), rel=1e-12)  # deg/s
    assert mm_deg["gamma_tilt"] == pytest.approx(3.0 * math.degrees(0.14), rel=1e-12)  # deg
    assert infeasible_cost("si") == 1.0 and infeasible_cost("mm") == infeasible_cost("mm-deg") == 1000.0
    with pytest.raises(ValueError, match=r"cost_units must be one of \('si', 'mm', 'mm-deg'\), got 'cm'"):
        cost_terms(METRICS, (-1.0, 0.0, 0.0, 0.0), "cm")


def test_each_mode_has_its_default_units_and_an_explicit_choice_wins():
    assert TrialConfig(task="y-", mode="smooth").resolved_cost_units() == "mm-deg"
    assert TrialConfig(task="y-", mode="fast").resolved_cost_units() == "si"
    assert TrialConfig(task="cw").resolved_cost_units() == "si"  # rotation mode
    assert TrialConfig(weights=(-1.0, 0.0, 0.0, 0.3)).resolved_cost_units() == "si"
    assert TrialConfig(mode="smooth", cost_units="mm").resolved_cost_units() == "mm"
    with pytest.raises(ValueError, match=r"cost_units must be one of \('si', 'mm', 'mm-deg'\) or None"):
        TrialConfig(cost_units="mm/s")


SMOOTH_SETS = ("published smooth", "published fast", "still")


def _smooth_scores(units: str):
    """The published smooth and fast sets of task y-, the still set and an infeasible one, in ``units``."""
    sets = [PUBLISHED_PARAMS["smooth", "Y+"], PUBLISHED_PARAMS["fast", "Y+"], np.array(STILL_SMOOTH_SET),
            np.array([0.04, 0.5, 0.5, 0.04, 0.0, 2.0, 3.0, 0.2])]
    with BatchEvaluator(task=PUBLISHED_TASK["Y+"], mode="smooth", physics="fast", cost_units=units, workers=1) as batch:
        return batch.evaluate(sets)


@pytest.fixture(scope="module")
def smooth_scores():
    return {units: _smooth_scores(units) for units in ("si", "mm-deg")}


def _smooth_costs(results, units: str) -> dict[str, float]:
    return {name: sum(cost_terms(r.info, MODE_WEIGHTS["smooth"], units).values())
            for name, r in zip(SMOOTH_SETS, results)}


def test_smooth_reward_in_mm_deg_is_the_si_terms_rescaled(smooth_scores):
    for si, mm_deg in zip(smooth_scores["si"][:3], smooth_scores["mm-deg"][:3]):
        assert mm_deg.info["v"] == si.info["v"] and mm_deg.info["max_z"] == si.info["max_z"]  # same trial
        assert mm_deg.info["cost_units"] == "mm-deg" and si.info["cost_units"] == "si"
        t_si, t_mm = si.info["reward_terms"], mm_deg.info["reward_terms"]
        assert t_mm["alpha_v"] == pytest.approx(1000 * t_si["alpha_v"], rel=1e-12)
        assert t_mm["varsigma_z"] == pytest.approx(1000 * t_si["varsigma_z"], rel=1e-12)
        assert t_mm["gamma_tilt"] == pytest.approx(math.degrees(t_si["gamma_tilt"]), rel=1e-12)
        assert t_mm["beta_omega"] == pytest.approx(math.degrees(t_si["beta_omega"]), rel=1e-12, abs=1e-12)
        assert mm_deg.reward == pytest.approx(sum(t_mm.values()), rel=1e-12)
    infeasible_si, infeasible_mm = smooth_scores["si"][3], smooth_scores["mm-deg"][3]
    assert not infeasible_mm.info["feasible"] and infeasible_mm.reward == -1000.0 and infeasible_si.reward == -1.0


def test_smooth_mode_prefers_the_moving_published_set_to_standing_still_in_mm_not_in_si(smooth_scores):
    """In si the still set wins (tilt in rad outweighs speed in m/s); in mm and mm-deg the
    published smooth set does. None ranks it above the published fast set in this model."""
    results = smooth_scores["si"][:3]
    assert results[0].info["v"] > 0.008 and abs(results[2].info["v"]) < 0.001  # m/s: moving, still
    si = _smooth_costs(results, "si")
    assert si["still"] < si["published smooth"] and si["still"] < si["published fast"]
    for units in ("mm", "mm-deg"):
        cost = _smooth_costs(results, units)
        assert cost["published fast"] < cost["published smooth"] < cost["still"], units
    assert [r.reward for r in smooth_scores["mm-deg"][:3]] == pytest.approx(
        [-c for c in _smooth_costs(results, "mm-deg").values()], rel=1e-12)


def test_tilt_counts_in_mm_deg_but_hardly_in_mm(smooth_scores):
    """Why smooth mode defaults to mm-deg: in mm the tilt term of the published smooth set is
    0.2 % of its speed term, in mm-deg 10 %."""
    info = smooth_scores["si"][0].info
    mm, mm_deg = (cost_terms(info, MODE_WEIGHTS["smooth"], units) for units in ("mm", "mm-deg"))
    assert abs(mm["gamma_tilt"]) < 0.01 * abs(mm["alpha_v"])
    assert abs(mm_deg["gamma_tilt"]) > 0.05 * abs(mm_deg["alpha_v"])


def test_fast_mode_ranks_sets_the_same_in_any_units(smooth_scores):
    """Fast mode's J is -v: mm multiplies every J by 1000, so the optimum is the same; its default stays si."""
    metrics = [r.info for r in smooth_scores["si"][:3]]
    costs = {u: [sum(cost_terms(m, MODE_WEIGHTS["fast"], u).values()) for m in metrics] for u in COST_UNITS}
    for units in ("mm", "mm-deg"):
        assert list(np.argsort(costs["si"])) == list(np.argsort(costs[units]))
        np.testing.assert_allclose(costs[units], 1000 * np.array(costs["si"]), rtol=1e-12)
    assert costs["si"] == [-m["v"] for m in metrics]


def test_rotation_mode_in_mm_would_prefer_a_set_that_does_not_turn():
    """Rotation's J = v - omega: in mm a drift of 0.1 mm/s outweighs 0.03 rad/s of turning. In si
    (the default, the optimum as before) and in mm-deg the turning set wins."""
    with BatchEvaluator(task="cw", physics="fast", workers=1) as batch:
        turning, still = batch.evaluate([np.array(TURNING_CW_SET), np.array(STILL_CW_SET)])
    assert turning.info["cost_units"] == "si" and turning.info["omega"] > 0.02 > 0.001 > still.info["omega"]
    assert turning.reward > still.reward
    cost = {u: [sum(cost_terms(r.info, MODE_WEIGHTS["rotation"], u).values()) for r in (turning, still)]
            for u in ("mm", "mm-deg")}
    assert cost["mm"][1] < cost["mm"][0] and cost["mm-deg"][0] < cost["mm-deg"][1]


def test_a_run_records_its_cost_units_and_an_older_run_file_reads_si():
    env = RunConfig(env={"task": "y-", "mode": "smooth"}).validated().env
    assert env == {"task": "y-", "mode": "smooth", "cost_units": "mm-deg"}
    old = RunConfig(env={"task": "y-", "mode": "smooth"}).to_json()  # a run.json written before the setting
    assert RunConfig.from_json(json.loads(json.dumps(old))).validated().env["cost_units"] == "si"
    assert RunConfig(env={"task": "y-", "mode": "smooth", "cost_units": "si"}).validated().env["cost_units"] == "si"


def test_compare_passes_infeasible_and_max_suggestions_to_every_run(tmp_path, monkeypatch):
    folders = []

    def stop(folder, **kwargs):
        folders.append(folder)
        raise KeyboardInterrupt

    monkeypatch.setattr(compare, "resume", stop)
    out = tmp_path / "cmp"
    args = ["--out", str(out), "--task", "x+", "--optimizers", "random", "hebo", "--seeds", "0", "--budget", "5",
            "--infeasible", "free", "--max-suggestions", "50", "--no-progress"]
    assert compare.main(args) == 130
    assert folders == [out / "random-seed0"]
    for name in ("random", "hebo"):
        config = json.loads((out / f"{name}-seed0" / "run.json").read_text())["config"]
        assert config["infeasible"] == "free" and config["max_suggestions"] == 50 and config["budget"] == 5


def test_compare_curve_counts_what_the_budget_counts():
    records = [{"reward": r, "feasible": f} for r, f in ((-1.0, False), (-0.5, True), (-1.0, False), (-0.2, True))]
    free = OptimizationResult(None, RunConfig(env={"task": "x+"}, budget=3, infeasible="free"), records, True, False,
                              False)
    count = OptimizationResult(None, RunConfig(env={"task": "x+"}, budget=4), records, True, False, False)
    np.testing.assert_array_equal(curve(free, 3), [-0.5, -0.2, -0.2])  # simulated trials
    np.testing.assert_array_equal(curve(count, 4), [-1.0, -0.5, -0.5, -0.2])  # evaluations


def test_paper_cases_give_rotation_a_larger_suggestion_cap_and_smooth_its_units():
    args = paper_cases.build_parser().parse_args(["--out", "x", "--budget", "200"])
    cap = {name: paper_cases.run_config(case, "hebo", 0, args, workers=1).max_suggestions
           for name, case in paper_cases.CASES.items()}
    assert cap["rotation-cw"] == cap["rotation-ccw"] == 12000 and cap["fast-x+"] == cap["smooth-y-"] == 8000
    given = paper_cases.build_parser().parse_args(["--out", "x", "--budget", "200", "--max-suggestions", "9000"])
    assert paper_cases.run_config(paper_cases.CASES["rotation-cw"], "hebo", 0, given, workers=1).max_suggestions == 9000
    counted = paper_cases.build_parser().parse_args(["--out", "x", "--infeasible", "count"])
    assert paper_cases.run_config(paper_cases.CASES["rotation-cw"], "hebo", 0, counted, workers=1).max_suggestions is None
    assert paper_cases.case_env(paper_cases.CASES["smooth-y-"], "fast")["cost_units"] == "mm-deg"


def test_paper_cases_leave_a_run_scored_in_older_units_out_of_the_table(tmp_path, capsys):
    case = paper_cases.CASES["smooth-y-"]
    args = paper_cases.build_parser().parse_args(["--out", str(tmp_path), "--cases", case.name, "--seeds", "0",
                                                  "--optimizers", "random", "--budget", "2"])
    current = paper_cases.run_config(case, "random", 0, args, workers=1)
    create_run(paper_cases.run_folder(tmp_path, case, "random", 0),
               replace(current, env={**current.env, "cost_units": "si"}))
    assert paper_cases.write_table(args, workers=1)["cases"] == []
    assert "holds a run with other settings (e.g. an older cost_units); left out" in capsys.readouterr().err
