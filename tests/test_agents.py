"""Trained agents shipped with the package, loaded by name: every agent of baselines/agents/index.json runs an
episode of its rung; the loader resolves names and refuses bad entries by name; oripixel-evaluate-goal takes a name."""

import json
import shutil

import gymnasium as gym
import pytest
from tiny_agents import make_agents

import baselines.agents
from baselines.agents import INDEX, resolve_model, shipped_agents
from oripixel_gym.benchmark import rung

SHIPPED = shipped_agents()


@pytest.mark.skipif(not SHIPPED, reason=f"no agent shipped yet ({INDEX} is empty)")
@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_every_shipped_agent_loads_and_runs_an_episode_of_its_rung(name):
    pytest.importorskip("stable_baselines3")
    from baselines.learning.benchmark import rung_env
    from baselines.learning.rollouts import evaluate_object

    entry = SHIPPED[name]
    r = rung(entry["rung"])
    obj = r.held_out.objects[0]
    [record] = evaluate_object("hybrid", obj, [0], rung_env(r), resolve_model(name), None)
    assert record["decisions"] >= 1 and record["seed"] == r.held_out.episode_seed(obj, 0)


@pytest.fixture(scope="module")
def agents(tmp_path_factory):
    pytest.importorskip("stable_baselines3")
    folder = tmp_path_factory.mktemp("agents")
    make_agents(folder)
    return folder


def test_a_name_resolves_to_its_model_and_a_file_to_itself(agents):
    index = agents / "index.json"
    assert resolve_model("tiny", index) == str(agents / "tiny" / "model.zip")
    assert resolve_model(str(agents / "tiny" / "model.zip"), index) == str(agents / "tiny" / "model.zip")
    assert shipped_agents(index)["tiny"]["decisions"] == 100
    with pytest.raises(ValueError, match=r"no file nobody and no shipped agent of that name .*: tiny\)"):
        resolve_model("nobody", index)


@pytest.mark.parametrize("change, named", [({"rung": "flying"}, "names rung 'flying'"),
                                           ({"decisions": "many"}, "has no valid 'decisions'"),
                                           ({"model": "gone/model.zip"}, "no file")])
def test_a_bad_index_entry_is_refused_by_name(agents, tmp_path, change, named):
    shutil.copytree(agents, tmp_path / "agents")
    index = tmp_path / "agents" / "index.json"
    data = json.loads(index.read_text())
    data["agents"]["tiny"].update(change)
    index.write_text(json.dumps(data))
    with pytest.raises(ValueError, match=f"agent 'tiny'.*{named}"):
        shipped_agents(index)


def test_oripixel_evaluate_goal_takes_an_agent_by_name(agents, tmp_path, monkeypatch):
    from baselines.learning import evaluate_goal

    monkeypatch.setattr(baselines.agents, "INDEX", agents / "index.json")
    out = tmp_path / "eval"
    assert evaluate_goal.main(["--out", str(out), "--controllers", "hybrid", "--model", "tiny", "--objects", "ii",
                               "--episodes", "1", "--workers", "1", "--env", "max_time=0.5"]) == 0
    [record] = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert record["controller"] == "hybrid" and record["decisions"] == 2
    assert gym.spec("OriPixelReach-v0")  # the rung the index names exists
