"""The fit of the servo model to the prototype's figures: its figures, its loss, its search and its resume."""

import json
import math

import pytest

from oripixel_gym.calibration import fitted_settings
from oripixel_gym.experiments import prototype_fit as pf
from oripixel_gym.experiments import report, sweeps


def trial(v_mm_s: float, z_mm: float = 3.0, yaw: float = 0.001, healthy: bool = True) -> dict:
    return {"v": v_mm_s * 1e-3, "z_std": z_mm * 1e-3, "yaw_std": yaw, "healthy": healthy, "feasible": True}


def prototype_trials() -> dict:
    """Eight trials whose figures are the prototype's exactly."""
    out = {}
    for mode in sweeps.MODES:
        for d in sweeps.DIRECTIONS:
            out[mode, d] = trial(report.PROTOTYPE_SPEED_MM_S[mode, d[0]], report.PROTOTYPE_Z_STD_MM[mode],
                                 report.PROTOTYPE_ROTATION_STD_RAD[mode])
    return out


def test_figures_are_the_reports_and_the_loss_is_zero_only_at_the_prototype():
    trials = prototype_trials()
    figures = pf.figures_of(trials)
    assert figures == pytest.approx({name: ref for name, (_, _, ref) in pf.FIGURES.items()})
    assert pf.figure_loss(figures) == pytest.approx(0.0, abs=1e-12)
    trials["fast", "y+"] = trial(2 * report.PROTOTYPE_SPEED_MM_S["fast", "y"] - 0.0,
                                 report.PROTOTYPE_Z_STD_MM["fast"], report.PROTOTYPE_ROTATION_STD_RAD["fast"])
    # fast Y speed is the mean of y+ and y-: 1.5 x the prototype's; one figure of eight off by log(1.5)
    assert pf.figures_of(trials)["fast speed Y [mm/s]"] == pytest.approx(45.0)
    assert pf.figure_loss(pf.figures_of(trials)) == pytest.approx(math.log(1.5) ** 2 / len(pf.FIGURES))
    trials["smooth", "x-"] = trials["smooth", "x+"] = trial(-5.0)  # backwards: a hundredth of the prototype's speed
    assert pf.figure_loss(pf.figures_of(trials)) > math.log(100) ** 2 / len(pf.FIGURES)
    trials["fast", "x+"] = trial(20.0, healthy=False)
    assert pf.figures_of(trials) is None and pf.figure_loss(None) == pf.PENALTY


def test_the_search_starts_from_the_xl320_preset_and_rounds_its_settings():
    u = pf.start_point(pf.DEFAULT_FIT)
    settings = pf.settings_at(pf.DEFAULT_FIT, u)
    assert settings == {"actuation": "xl320", "servo_kp": 1.97, "servo_force_limit": 0.39, "servo_kp_spread": 0.0,
                        "servo_delay_spread": 0.0}
    specs = pf.candidate_specs(settings)
    assert len(specs) == 8 and all(s["physics"] == "fast" and s["settings"] == settings for s in specs.values())
    assert specs["smooth", "y+"]["params"] == pytest.approx(list(sweeps.sweep_params("y+", "smooth")))


def synthetic_trial(spec: dict) -> dict:
    """A stand-in for the simulation: speed proportional to the servo gain, no simulation."""
    kp = spec["settings"]["servo_kp"]
    mode, axis = spec["mode"], spec["task"][0]
    return {**trial(report.PROTOTYPE_SPEED_MM_S[mode, axis] * kp / 4.0, report.PROTOTYPE_Z_STD_MM[mode],
                    report.PROTOTYPE_ROTATION_STD_RAD[mode]), "wall_s": 0.0}


def test_a_fit_finds_the_gain_that_matches_and_a_rerun_simulates_nothing(tmp_path, monkeypatch):
    monkeypatch.setattr(pf, "run_trial", synthetic_trial)
    result = pf.prototype_fit(tmp_path, fit=("servo_kp", "servo_kp_spread"), iterations=6, popsize=4, workers=1)
    assert result["start"]["settings"]["servo_kp"] == 1.97
    assert result["best"]["loss"] < 0.01 * result["start"]["loss"]
    assert result["settings"]["servo_kp"] == pytest.approx(4.0, rel=0.1)
    assert fitted_settings(tmp_path / "prototype_fit.json") == result["settings"]
    lines = (tmp_path / "trials.jsonl").read_text().splitlines()
    keys = [json.loads(line)["key"] for line in lines]
    assert len(keys) == len(set(keys)) and len(keys) % 8 == 0  # each trial once; eight per candidate
    monkeypatch.setattr(pf, "run_trial", lambda spec: pytest.fail("a journaled trial ran again"))
    again = pf.prototype_fit(tmp_path, fit=("servo_kp", "servo_kp_spread"), iterations=6, popsize=4, workers=1)
    assert again["settings"] == result["settings"] and (tmp_path / "trials.jsonl").read_text().splitlines() == lines
    with pytest.raises(ValueError, match="holds another fit"):
        pf.prototype_fit(tmp_path, fit=("servo_kp", "servo_kp_spread"), iterations=7, popsize=4, workers=1)


def test_one_real_candidate_runs_in_the_simulation(tmp_path):
    settings = pf.settings_at(("servo_kp",), [pf.FIT_PARAMETERS["servo_kp"].coordinate(1.97)])
    spec = dict(pf.candidate_specs(settings)["fast", "y+"], duration=0.5)
    figures = report.run_trial(spec)
    assert figures["healthy"] and figures["feasible"] and figures["v"] > 0  # the Y- set drives +y


@pytest.mark.parametrize("options, named", [
    (["--fit", "servo_kp"], "--fit must name at least 2 different settings"),
    (["--fit", "servo_kp", "servo_kp"], "--fit must name at least 2 different settings"),
    (["--workers", "0"], "--workers must be at least 1, got 0"),
    (["--backend", "local", "--address", "auto"], "--address is only used by the ray backend"),
])
def test_bad_options_are_refused_by_name_before_anything_runs(tmp_path, capsys, options, named):
    with pytest.raises(SystemExit) as exit_info:
        pf.main(["--out", str(tmp_path / "fit"), *options])
    assert exit_info.value.code == 2 and named in capsys.readouterr().err
    assert not (tmp_path / "fit").exists()
