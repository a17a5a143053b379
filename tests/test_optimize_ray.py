"""``--backend ray`` on a local Ray instance gives the local backend's results bit for bit."""

from __future__ import annotations

import pytest
from small_envs import SMALL_SURFACE, cli_arguments

from baselines import optimize
from baselines.optimization.cli import main

ray = pytest.importorskip("ray", reason="Ray is not installed (pip install 'oripixel-gym[ray]')")

TINY = dict(**SMALL_SURFACE, duration=0.3, settle=0.1)
OUTCOME = ("i", "batch", "params", "x", "reward", "J", "feasible", "v", "max_z")


def test_ray_backend_matches_local(tmp_path):
    kwargs = dict(task="y+", budget=6, batch=3, optimizer="random", seed=7, workers=2, progress=False, **TINY)
    local = optimize(out=tmp_path / "local", **kwargs)
    on_ray = optimize(out=tmp_path / "ray", backend="ray", address="local", **kwargs)
    assert not ray.is_initialized()  # the backend shut down the instance it started
    assert sum(r["feasible"] for r in local.records) >= 2
    assert [{k: r[k] for k in OUTCOME} for r in on_ray.records] == [{k: r[k] for k in OUTCOME} for r in local.records]


def test_cli_ray_backend_on_an_existing_instance(tmp_path, capsys):
    ray.init(num_cpus=1, include_dashboard=False)
    try:
        code = main(["--out", str(tmp_path / "run"), "--backend", "ray", "--optimizer", "random", "--budget", "2",
                     "--batch", "2", "--task", "y+", *cli_arguments(SMALL_SURFACE), "--duration", "0.3",
                     "--settle", "0.1", "--no-progress"])
        assert ray.is_initialized()  # connected to, not owned: left running
    finally:
        ray.shutdown()
    assert code == 0
    assert "2 of 2 evaluations" in capsys.readouterr().out
