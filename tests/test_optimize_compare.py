"""``python -m baselines.optimization.compare`` on a tiny configuration: table, files, resumption."""

from __future__ import annotations

import json

import numpy as np
import pytest
from small_envs import SMALL_SURFACE, cli_arguments

from baselines.optimization.compare import checkpoints, main, published_label
from baselines.optimization.journal import JOURNAL_FILE

ARGS = ["--task", "x+", "--mode", "fast", *cli_arguments(SMALL_SURFACE), "--duration", "0.3", "--settle", "0.1",
        "--budget", "4", "--batch", "2", "--seeds", "0", "1", "--workers", "2", "--no-progress"]


def test_published_label_follows_published_task():
    assert published_label("x+", "fast") == "X+"
    assert published_label("y+", "fast") == "Y-"  # the authors' Y labels drive the other way in our model
    assert published_label("y-", "smooth") == "Y+"
    assert published_label("cw", "rotation") is None


def test_checkpoints():
    assert checkpoints(200) == [50, 100, 200]
    assert checkpoints(4) == [1, 2, 4]


def test_compare_runs_every_optimizer_and_seed_and_resumes(tmp_path, capsys):
    out = tmp_path / "cmp"
    assert main([*ARGS, "--out", str(out)]) == 0
    table = capsys.readouterr().out
    assert "published set X+" in table and "median best: hebo" in table
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary["optimizers"]) == {"hebo", "random", "cmaes"}
    for name, row in summary["optimizers"].items():
        assert row["seeds"] == [0, 1] and row["evaluations"] == [4, 4]
        runs = [[json.loads(l)["reward"] for l in (out / f"{name}-seed{s}" / JOURNAL_FILE).read_text().splitlines()]
                for s in (0, 1)]
        assert row["best"] == [max(r) for r in runs]
        assert row["median_best"] == pytest.approx(float(np.median([max(r) for r in runs])))
    published = json.loads((out / "published.json").read_text())
    assert published["label"] == "X+" and published["feasible"] and summary["published"]["reward"] == published["reward"]
    assert (out / "comparison.png").exists()

    journals = {p: p.read_text() for p in out.glob(f"*/{JOURNAL_FILE}")}
    assert main([*ARGS, "--out", str(out)]) == 0  # everything done: nothing is evaluated again
    assert {p: p.read_text() for p in out.glob(f"*/{JOURNAL_FILE}")} == journals
    assert json.loads((out / "summary.json").read_text())["optimizers"] == summary["optimizers"]

    with pytest.raises(SystemExit) as info:
        main([*ARGS[:-6], "--budget", "6", "--seeds", "0", "--no-progress", "--out", str(out)])
    assert info.value.code == 2 and "holds a run with other settings" in capsys.readouterr().err
