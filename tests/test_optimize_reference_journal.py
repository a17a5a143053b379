"""A seeded run gives the journal stored in tests/data/: the same seed reproduces on any install that
has the locked versions.

The reference is a 16-evaluation HEBO run (seed 0, batches of 8: HEBO's Sobol design, then one
batch of GP suggestions) on the small surface, fast physics, 1.5 s trials. Its parameters and
rewards are compared to 1e-9 relative (rounding of another CPU's vector units, not another
library's results); the file names the versions that made it. To write it again after a change
that is meant to change results::

    .venv/bin/python tests/test_optimize_reference_journal.py
"""

from __future__ import annotations

import json
import sys
from importlib.metadata import version
from pathlib import Path

import numpy as np

from baselines import optimize
from oripixel_gym.core.cpg import PARAM_NAMES

REFERENCE = Path(__file__).parent / "data" / "hebo_reference_journal.json"
RUN = dict(task="x+", mode="fast", optimizer="hebo", budget=16, batch=8, seed=0, rows=3, cols=3, obj="ii",
           duration=1.5, settle=0.2, physics="fast")
PACKAGES = ("mujoco", "HEBO", "torch", "numpy", "scipy", "pandas", "pymoo", "scikit-learn")


def journal_lines(out: Path) -> list[dict]:
    """The run's journal as (i, params, reward) lines in index order."""
    result = optimize(out=out, workers=2, progress=False, **RUN)
    return [{"i": r["i"], "params": [r["params"][n] for n in PARAM_NAMES], "reward": r["reward"]}
            for r in result.records]


def test_a_seeded_run_gives_the_stored_journal(tmp_path):
    stored = json.loads(REFERENCE.read_text())
    assert stored["run"] == RUN
    lines = journal_lines(tmp_path / "run")
    here = {name: version(name) for name in PACKAGES}
    versions = f"reference made with {stored['versions']}, this install has {here}"
    assert [line["i"] for line in lines] == [line["i"] for line in stored["lines"]]
    np.testing.assert_allclose([line["params"] for line in lines], [line["params"] for line in stored["lines"]],
                               rtol=1e-9, atol=1e-12, err_msg=versions)
    np.testing.assert_allclose([line["reward"] for line in lines], [line["reward"] for line in stored["lines"]],
                               rtol=1e-9, atol=1e-12, err_msg=versions)


if __name__ == "__main__":
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        lines = journal_lines(Path(tmp) / "run")
    REFERENCE.parent.mkdir(exist_ok=True)
    REFERENCE.write_text(json.dumps({"run": RUN, "versions": {name: version(name) for name in PACKAGES},
                                     "lines": lines}, indent=1) + "\n")
    print(f"wrote {REFERENCE} ({len(lines)} lines)", file=sys.stderr)
