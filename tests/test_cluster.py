"""The ray backend on a two-node Ray cluster (a head and one more node on this machine, 1 CPU each) gives
what the local backend gives: a sweep's rows, the fidelity gates' trials, the held-out episodes (the
hybrid model sent to the nodes) and a PPO run's training (--vec ray against --vec subproc); the job pool
runs a job on each node at once and cancels one not finished; a Ctrl-C of a sweep on the cluster exits
130 with its finished trials kept; the cluster the commands connect to is left running."""

import json
import shutil
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from small_envs import SMALL_SURFACE

from oripixel_gym.experiments import fidelity, sweeps
from oripixel_gym.run_folder.cluster import RayPool, check_backend, job_pool
from oripixel_gym.run_folder.journal import read_journal
from oripixel_gym.run_folder.workers import results_of

ray = pytest.importorskip("ray", reason="Ray is not installed (pip install 'oripixel-gym[ray]')")
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def cluster():
    """The address of a Ray cluster of two nodes on this machine, 1 CPU each, for the whole module."""
    from ray.cluster_utils import Cluster

    two_nodes = Cluster(initialize_head=True, head_node_args={"num_cpus": 1, "include_dashboard": False})
    try:
        two_nodes.add_node(num_cpus=1)
        two_nodes.wait_for_nodes()
        yield two_nodes.address
    finally:
        two_nodes.shutdown()


def without_wall_times(rows):
    return [{k: v for k, v in row.items() if k != "wall_s"} for row in rows]


def test_the_backend_options_are_checked_by_name():
    with pytest.raises(ValueError, match=r"--address is only used by the ray backend \(--backend ray\)"):
        check_backend("local", "auto", options=True)
    with pytest.raises(ValueError, match=r"backend must be one of \('local', 'ray'\), got 'dask'"):
        check_backend("dask", None)


# A job on the cluster: wait 2 s (so that a second job finds this node's only CPU taken), then name the node.
NODE_AFTER_2_S = "__import__('time').sleep(2.0) or __import__('ray').get_runtime_context().get_node_id()"


def test_the_pool_runs_a_job_on_each_node_at_once_and_cancels_one_not_finished(cluster):
    with job_pool("ray", 1, cluster) as pool:
        assert isinstance(pool, RayPool) and pool._connection.cpus() == 2
        futures = [pool.submit(eval, NODE_AFTER_2_S) for _ in range(3)]
        pool.cancel(futures[2:])
        nodes = list(results_of(futures[:2]))
        assert futures[2].cancelled()
        assert len(set(nodes)) == 2, "the two jobs ran on one node"
        assert pool.submit(sum, pool.share([1, 2, 3])).result() == 6  # a shared value arrives as the value
    assert not ray.is_initialized()  # disconnected; the cluster runs on (the next tests use it)


def test_a_sweep_on_the_cluster_gives_the_local_rows(cluster, tmp_path, monkeypatch):
    cases = [dict(c, duration=0.3) for c in sweeps.friction_cases() if c["friction"] in (0.3, 0.6, 1.0)
             and c["direction"] == "x+"]
    monkeypatch.setattr(sweeps, "SWEEPS", {**sweeps.SWEEPS, "friction": (lambda *a: cases, sweeps.friction_summary,
                                                                           sweeps.plot_friction)})
    rows = {}
    for backend, options in (("local", ["--workers", "2"]), ("ray", ["--backend", "ray", "--address", cluster])):
        out = tmp_path / backend
        assert sweeps.main(["friction", "--out", str(out), "--duration", "0.3", "--no-progress", *options]) == 0
        rows[backend] = {key: without_wall_times([row])[0] for key, row in sweeps.read_done(out / sweeps.RESULTS_FILE).items()}
        summary = json.loads((out / "summary.json").read_text())
        rows[backend]["summary"] = {k: v for k, v in summary.items() if k != "wall_s"}
    assert len(rows["local"]) == 6 + 1 and all(r.get("healthy", True) for r in rows["local"].values())
    assert rows["ray"] == rows["local"]


def test_ctrl_c_of_a_sweep_on_the_cluster_keeps_the_finished_trials_and_leaves_the_cluster_running(cluster, tmp_path):
    out = tmp_path / "sweep"
    run = subprocess.Popen([sys.executable, "-m", "oripixel_gym.experiments.sweeps", "friction", "--out", str(out),
                            "--quick", "--no-progress", "--backend", "ray", "--address", cluster], cwd=REPO,
                           start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    journal = out / sweeps.RESULTS_FILE
    try:
        deadline = time.monotonic() + 120
        while run.poll() is None and not (journal.exists() and journal.read_text()) and time.monotonic() < deadline:
            time.sleep(0.05)
        os.killpg(run.pid, signal.SIGINT)  # as a terminal's Ctrl-C
        _, err = run.communicate(timeout=60)
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
    assert run.returncode == 130 and "Traceback" not in err, err
    finished = sweeps.read_done(journal)
    assert 0 < len(finished) < 48 and f"every finished trial is in {journal}" in err
    with job_pool("ray", 1, cluster) as pool:  # the cluster still runs jobs
        assert pool.submit(sum, [1, 2]).result() == 3


def test_the_fidelity_gate_on_the_cluster_gives_the_local_trials(cluster, tmp_path):
    gate = ["--variants", "fast-10ms", "--random", "1", "--objects", "ii", "--duration", "0.3"]
    trials = {}
    for backend, options in (("local", ["--workers", "2"]), ("ray", ["--backend", "ray", "--address", cluster])):
        out = tmp_path / backend
        assert fidelity.main(["--out", str(out), *gate, *options]) == 0
        trials[backend] = sorted(without_wall_times(read_journal(out / fidelity.TRIALS_FILE, fidelity.trial_key)),
                                 key=fidelity.trial_key)
    assert len(trials["local"]) == 6 and all(t["healthy"] for t in trials["local"])
    assert trials["ray"] == trials["local"]


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    """An (untrained) PPO model of the small goal env, saved with its train.json as oripixel-train saves it."""
    pytest.importorskip("stable_baselines3")
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv

    from baselines.learning.hybrid import HybridConfig, make_hybrid_env

    env = {"physics": "fast", "decision_period": 0.25, "max_time": 1.0, "settle": 0.2, **SMALL_SURFACE}
    folder = tmp_path_factory.mktemp("model")
    (folder / "train.json").write_text(json.dumps({"algo": "ppo", "hybrid": HybridConfig().to_dict(), "env": env}))
    venv = DummyVecEnv([lambda: make_hybrid_env(env, HybridConfig())])
    PPO("MlpPolicy", venv, n_steps=8, batch_size=8, seed=3, device="cpu").save(folder / "final.zip")
    return folder / "final.zip"


def test_the_held_out_episodes_on_the_cluster_are_the_local_ones(cluster, model, tmp_path):
    from baselines.learning import evaluate_goal, rollouts

    small = ["--env", "max_time=1.0", "--env", "settle=0.2", "--env", f"rows={SMALL_SURFACE['rows']}",
             "--env", f"cols={SMALL_SURFACE['cols']}"]
    run = ["--controllers", "hybrid", "scripted", "--model", str(model), "--objects", "ii", "--episodes", "2", *small]
    records = {}
    for backend, options in (("local", ["--workers", "2"]), ("ray", ["--backend", "ray", "--address", cluster])):
        out = tmp_path / backend
        assert evaluate_goal.main(["--out", str(out), *run, *options]) == 0
        records[backend] = rollouts.load_records(out / rollouts.EPISODES_FILE)
    assert [(r["controller"], r["episode"]) for r in records["local"]] == [
        ("hybrid", 0), ("hybrid", 1), ("scripted", 0), ("scripted", 1)]
    assert records["ray"] == records["local"]
    assert records["local"][0]["path_xy"] != records["local"][2]["path_xy"]  # the model, not the prior alone, acted


TRAINING = ["--algo", "ppo", "--set", "n_steps=16", "--set", "batch_size=16", "--set", "n_epochs=1", "--n-envs", "2",
            "--timesteps", "192", "--checkpoint-every", "1000", "--seed", "4", "--no-progress",
            *[arg for name, value in {**SMALL_SURFACE, "obj": '"ii"', "max_time": 1.0, "settle": 0.2,
                                      "object_scale_range": "null", "object_mass_range": "null"}.items()
              for arg in ("--env", f"{name}={value}")]]


def test_ppo_on_ray_actors_learns_what_it_learns_on_subprocess_workers(cluster, tmp_path):
    import torch
    from stable_baselines3 import PPO

    from baselines.learning import train

    episodes, weights = {}, {}
    for vec, options in (("subproc", []), ("ray", ["--address", cluster])):
        out = tmp_path / vec
        assert train.main(["--out", str(out), "--vec", vec, *options, *TRAINING]) == 0
        episodes[vec] = [[(e["r"], e["l"], e["is_success"], e["decisions"]) for e in env]
                         for env in train.read_monitor(out / "monitor")]
        weights[vec] = PPO.load(out / "final.zip", device="cpu").policy.state_dict()
    assert [len(env) for env in episodes["subproc"]] == [24, 24]  # 192 decisions, 4 per episode, 2 envs
    assert episodes["ray"] == episodes["subproc"]
    assert weights["ray"].keys() == weights["subproc"].keys()
    assert all(torch.equal(weights["ray"][k], weights["subproc"][k]) for k in weights["subproc"])
    assert not ray.is_initialized()


def test_the_reduced_models_gate_on_the_cluster_gives_the_local_trials_and_episodes(cluster, tmp_path):
    from oripixel_gym.experiments import reduced_gate

    check = ["--random", "1", "--episodes", "1", "--duration", "0.3", "--grid", "3", "--objects", "ii"]
    journals = {}
    for backend, options in (("local", ["--workers", "2"]), ("ray", ["--backend", "ray", "--address", cluster])):
        out = tmp_path / backend
        assert reduced_gate.main(["--out", str(out), *check, *options]) == 0
        journals[backend] = [sorted((json.dumps({k: v for k, v in row.items() if k not in ("cpu_s", "wall_s")}, sort_keys=True)
                                     for row in read_journal(out / name, key)))
                             for name, key in ((reduced_gate.TRIALS_FILE, reduced_gate.trial_key),
                                               (reduced_gate.EPISODES_FILE, reduced_gate.episode_key))]
    assert [len(rows) for rows in journals["local"]] == [12, 2]  # 5 published sets + 1 random, 2 models; 1 episode each
    assert journals["ray"] == journals["local"]


def test_a_validation_curve_on_the_cluster_gives_the_local_episodes(cluster, tmp_path):
    from baselines.learning import train, validation_curve

    run = tmp_path / "run"
    assert train.main(["--out", str(run), *TRAINING, "--timesteps", "64", "--checkpoint-every", "32"]) == 0
    small = ["--checkpoints", "2", "--episodes", "1", "--objects", "ii", "--env", "max_time=1.0", "--env",
             "settle=0.2", "--env", f"rows={SMALL_SURFACE['rows']}", "--env", f"cols={SMALL_SURFACE['cols']}"]
    episodes = {}
    for backend, options in (("local", ["--workers", "2"]), ("ray", ["--backend", "ray", "--address", cluster])):
        shutil.rmtree(run / validation_curve.VALIDATION_FOLDER, ignore_errors=True)
        assert validation_curve.main(["--run", str(run), *small, *options]) == 0
        lines = (run / validation_curve.VALIDATION_FOLDER / "episodes.jsonl").read_text().splitlines()
        episodes[backend] = sorted(lines)
    assert len(episodes["local"]) == 3  # two checkpoints and the scripted controller, one episode each
    assert episodes["ray"] == episodes["local"]


def test_a_prototype_fit_on_the_cluster_finds_the_local_fit(cluster, tmp_path):
    from oripixel_gym.experiments import prototype_fit

    fit = ["--fit", "servo_kp", "servo_force_limit", "--iterations", "1", "--popsize", "2", "--no-progress"]
    found = {}
    for backend, options in (("local", ["--workers", "2"]), ("ray", ["--backend", "ray", "--address", cluster])):
        out = tmp_path / backend
        assert prototype_fit.main(["--out", str(out), *fit, *options]) == 0
        result = json.loads((out / "prototype_fit.json").read_text())
        found[backend] = {k: v for k, v in result.items() if k != "command"}
    assert found["local"]["evaluations"] == 3 and found["local"]["trials"] == 24  # 8 figures' trials per candidate
    assert found["ray"] == found["local"]
