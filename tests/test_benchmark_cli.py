"""oripixel-benchmark: a baseline's row on a rung over its held-out set, resumable, one rung and baseline per
folder, a learned baseline by model file or agent name with its training budget, and the table written into a page."""

import json

import pytest
from tiny_agents import make_agents

import baselines.agents
from baselines.learning import benchmark


def run(*argv):
    return benchmark.main(list(argv))


def test_a_row_is_the_rungs_held_out_episodes_and_a_rerun_runs_none(tmp_path, capsys):
    out = tmp_path / "reach-scripted"
    assert run("--rung", "reach", "--baseline", "scripted", "--episodes", "1", "--workers", "1", "--out", str(out)) == 0
    row = json.loads((out / "row.json").read_text())
    records = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert [(r["object"], r["seed"]) for r in records] == [("i", 10000), ("ii", 11000), ("iv", 13000)]
    assert row["rung"] == "reach" and row["env_id"] == "OriPixelReach-v0" and row["episodes"] == 3
    assert row["successes"] == sum(r["success"] for r in records) and row["training"] is None
    assert row["evaluation"]["episodes_run"] == 3 and "mean_z_std_mm" in row and "left_surface" in row
    assert run("--rung", "reach", "--baseline", "scripted", "--episodes", "1", "--workers", "1", "--out", str(out)) == 0
    assert json.loads((out / "row.json").read_text())["evaluation"]["episodes_run"] == 0
    capsys.readouterr()
    assert run("--rung", "precision", "--baseline", "scripted", "--episodes", "1", "--out", str(out)) == 2
    assert "--rung precision (the run has reach)" in capsys.readouterr().err


@pytest.mark.parametrize("argv, named", [(["--rung", "flying", "--baseline", "scripted"], "no rung 'flying'"),
                                         (["--rung", "reach", "--baseline", "nobody"], "no shipped agent of that name"),
                                         (["--rung", "reach"], "a run needs --rung, --baseline and --out"),
                                         (["--rung", "reach", "--baseline", "scripted", "--backend", "local",
                                           "--address", "auto"], "--address is only used by the ray backend"),
                                         (["--rung", "reach", "--baseline", "scripted", "--backend", "dask"],
                                          "invalid choice: 'dask'"),
                                         (["--rung", "two-objects", "--baseline", "reach-ppo"],
                                          "no learned agent acts on two objects")])
def test_bad_inputs_are_refused_by_name(tmp_path, capsys, argv, named):
    with pytest.raises(SystemExit) as exit_:
        run(*argv, *(["--out", str(tmp_path / "x")] if "--baseline" in argv else []))
    assert exit_.value.code == 2 and named in capsys.readouterr().err


def test_a_shipped_agent_by_name_gets_its_training_budget_and_the_table_goes_into_the_page(tmp_path, monkeypatch,
                                                                                          capsys):
    pytest.importorskip("stable_baselines3")
    monkeypatch.setattr(baselines.agents, "INDEX", make_agents(tmp_path / "agents"))
    out = tmp_path / "reach-tiny"
    assert run("--rung", "reach", "--baseline", "tiny", "--episodes", "1", "--workers", "1", "--out", str(out)) == 0
    row = json.loads((out / "row.json").read_text())
    assert row["baseline"] == "tiny" and row["training"]["decisions"] == 100 and row["training"]["wall_s"] == 1.5
    page = tmp_path / "benchmark.md"
    page.write_text(f"# The benchmark\n\nprose\n\n{benchmark.MARKER}\n\nold table\n")
    scripted = dict(row, baseline="scripted", training=None, successes=0)
    (tmp_path / "scripted.json").write_text(json.dumps(scripted))
    assert run("--table", str(out), str(tmp_path / "scripted.json"), "--write", str(page)) == 0
    text = page.read_text()
    assert text.startswith("# The benchmark\n\nprose\n\n") and "old table" not in text
    lines = [line for line in text.splitlines() if line.startswith("| reach |")]
    assert [line.split(" | ")[1] for line in lines] == ["scripted", "tiny"]  # controllers first
    assert "| 100 |" in lines[1]
    stored = json.loads((tmp_path / benchmark.ROWS_FILE).read_text())
    assert [r["baseline"] for r in stored] == ["scripted", "tiny"]
    # A row of the same rung and baseline replaces the stored one.
    (tmp_path / "scripted.json").write_text(json.dumps(dict(scripted, successes=1)))
    assert run("--table", str(tmp_path / "scripted.json"), "--write", str(page)) == 0
    assert [r["successes"] for r in json.loads((tmp_path / benchmark.ROWS_FILE).read_text())] == [1, row["successes"]]



def test_a_table_of_a_folder_without_its_row_is_refused_by_name(tmp_path, capsys):
    (tmp_path / "unfinished").mkdir()
    assert run("--table", str(tmp_path / "unfinished")) == 2
    assert f"no file {tmp_path / 'unfinished' / 'row.json'}" in capsys.readouterr().err
