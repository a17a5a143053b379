"""``python -m baselines.optimization.paper_cases``: every case of the paper as named, resumable runs and the table."""

from __future__ import annotations

import json

import pytest

import baselines.optimization.runner as runner
from baselines.optimization import paper_cases
from baselines.optimization.paper_cases import CASES, PUBLISHED_CASES, main


def test_the_ten_cases_and_those_with_a_published_set():
    assert list(CASES) == ["fast-x+", "fast-x-", "fast-y+", "fast-y-", "smooth-x+", "smooth-x-", "smooth-y+",
                           "smooth-y-", "rotation-cw", "rotation-ccw"]
    assert PUBLISHED_CASES == ("fast-x+", "fast-x-", "fast-y+", "fast-y-", "smooth-y-")  # smooth Y+ drives -Y
    assert CASES["rotation-ccw"].prototype == ("omega", 0.063) and CASES["smooth-x-"].prototype == ("v", 0.017)


def test_a_small_table_runs_resumes_and_is_written(tmp_path, monkeypatch, capsys):
    out = tmp_path / "cases"
    args = ["--out", str(out), "--cases", "fast-x+", "--seeds", "0", "--optimizers", "random", "--budget", "2",
            "--batch", "2", "--rescore-physics", "none", "--workers", "2", "--no-progress"]
    assert main(args) == 0
    table = json.loads((out / "table.json").read_text())
    row = table["cases"][0]
    assert row["case"] == "fast-x+" and row["reference"]["label"] == "X+"
    seed = row["optimizers"]["random"]["seeds"][0]
    assert seed["simulated"] == 2 and seed["wall_s"] > 0 and row["optimizers"]["random"]["beats_published"] == [False]
    text = (out / "table.md").read_text()
    assert "| fast-x+ | published X+ |" in text and "psi_amp [rad] (deg)" in text
    assert (out / "fast-x+" / "convergence.png").read_bytes()[:4] == b"\x89PNG"

    def refuse(*a, **k):
        raise AssertionError("a complete run evaluated again")

    monkeypatch.setattr(runner, "make_backend", refuse)
    assert main(args) == 0  # complete: nothing runs again, the table is rewritten
    assert json.loads((out / "table.json").read_text())["cases"][0]["optimizers"] == row["optimizers"]
    changed = [*args]
    changed[changed.index("--budget") + 1] = "3"
    try:
        main(changed)
    except SystemExit as exc:
        assert exc.code == 2
    assert "holds a run with other settings" in capsys.readouterr().err


def test_bad_arguments_exit_2_before_anything(tmp_path, capsys):
    out = tmp_path / "cases"
    code = None
    try:
        main(["--out", str(out), "--cases", "fast-x+", "--seeds", "0", "--optimizers", "random", "--budget", "0"])
    except SystemExit as exc:
        code = exc.code
    assert code == 2 and "--budget must be an integer >= 1" in capsys.readouterr().err
    assert not paper_cases.run_folder(out, CASES["fast-x+"], "random", 0).exists()


def test_equal_time_runs_warm_started_from_the_mirrored_published_sets(tmp_path):
    """fast-x-, 1 s of random search per seed: the run first evaluates the published X+ set mirrored onto
    x- (the exact symmetry), which runs as fast as X+ on x+; the table shows it as the mirrored reference."""
    out = tmp_path / "cases"
    args = ["--out", str(out), "--cases", "fast-x-", "--seeds", "0", "--optimizers", "random", "--time", "1s",
            "--warm-start", "published", "--rescore-physics", "none", "--workers", "2", "--no-progress"]
    assert main(args) == 0
    row = json.loads((out / "table.json").read_text())["cases"][0]
    mirrored = row["reference"]["mirrored"]
    assert mirrored["label"] == "X+ mirrored" and mirrored["exact"] and mirrored["isometry"] == "mirror x -> -x"
    run = paper_cases.run_folder(out, CASES["fast-x-"], "random", 0)
    warm = json.loads((run / "run.json").read_text())["config"]["warm_start"]
    assert warm[0]["source"] == "published fast X+ (x+, mirror x -> -x)"
    lines = [json.loads(line) for line in (run / "journal.jsonl").read_text().splitlines()]
    first = next(line for line in lines if line["i"] == 0)
    assert first["batch"] == 0
    assert mirrored["figures"]["fast"]["v"] == first["v"] > 0.02  # the mirrored set, scored twice the same
    assert "mirrored published (fast)" in (out / "table.md").read_text()


def test_a_second_stage_starts_from_the_first_stages_other_directions(tmp_path):
    first = tmp_path / "first"
    common = ["--seeds", "0", "--optimizers", "random", "--rescore-physics", "none", "--workers", "2", "--no-progress",
              "--budget", "2", "--batch", "2"]
    assert main(["--out", str(first), "--cases", "fast-x+", *common]) == 0
    second = tmp_path / "second"
    assert main(["--out", str(second), "--cases", "fast-x-", "--warm-start", str(first), *common]) == 0
    run = paper_cases.run_folder(second, CASES["fast-x-"], "random", 0)
    warm = json.loads((run / "run.json").read_text())["config"]["warm_start"]
    assert warm and all(w["source"].startswith(str(first / "fast-x+" / "random-seed0")) for w in warm)
    with pytest.raises(SystemExit):
        main(["--out", str(tmp_path / "third"), "--cases", "fast-x-", "--warm-start", str(tmp_path / "none"), *common])
