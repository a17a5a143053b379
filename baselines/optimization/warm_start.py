"""Warm-start sets: other runs' best sets (or the published ones) mapped onto a run's task.

The surface's symmetries (:mod:`oripixel_gym.core.symmetry`) carry a set that drives one direction
onto a set for another: exactly between x+ and x- (the mirror x -> -x is a symmetry of the whole
model), through the top plates' poses otherwise. A run started with ``--warm-start RUN_DIR ...``
(``RunConfig.warm_start``) evaluates these sets first, as its batch 0, and shows them to its
optimiser (:meth:`~baselines.optimization.optimizer_base.Optimizer.warm`); ``run.json`` keeps the sets
and where each came from, so a resumed run does not read the other folders again.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from oripixel_gym.core.config import TRIAL_PARTS, EnvConfig
from oripixel_gym.core.cpg import PARAM_NAMES, cpg_feasible
from oripixel_gym.core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from oripixel_gym.core.symmetry import task_map

from .feasibility import task_roles
from .journal import JOURNAL_FILE, RUN_FILE, checked_evaluation, params_vector, read_journal, read_json
from .space import SearchSpace

WARM_TOP = 3  # best distinct sets taken from each warm-start run


def mapped_set(params: np.ndarray, from_task: str, source: str, **env_kwargs: Any) -> dict[str, Any] | None:
    """``params`` for ``from_task`` as a warm-start set of the run ``env_kwargs`` set up: the set itself for
    the same task, else mapped by :func:`~oripixel_gym.core.symmetry.task_map`; None if no map holds, the
    mapped set leaves the search space (another mode's fixed parameters) or its CPG the IK workspace."""
    config = EnvConfig.from_kwargs(TRIAL_PARTS, **env_kwargs)
    to_task = config.trial.task
    if from_task == to_task:
        mapped, how = np.asarray(params, float), "same task"
    else:
        found = task_map(from_task, to_task, config.surface.rows, config.surface.cols)
        if found is None:
            return None
        mapped, how = found.apply(params), f"{found.isometry}{'' if found.exact else ', plates only'}"
    space = SearchSpace.for_env(**env_kwargs)
    if not np.allclose(space.to_params(space.from_params(mapped)), mapped, rtol=1e-9, atol=1e-12):
        return None
    if not cpg_feasible(mapped, task_roles(**env_kwargs)):
        return None
    return {"params": dict(zip(PARAM_NAMES, mapped.tolist())), "source": f"{source} ({from_task}, {how})"}


def warm_start_sets(run_dirs: Sequence[str | os.PathLike], top: int = WARM_TOP, **env_kwargs: Any
                    ) -> list[dict[str, Any]]:
    """The best ``top`` distinct simulated sets of each run in ``run_dirs`` (best first), mapped onto the
    task of ``env_kwargs`` (:func:`mapped_set`); ``ValueError`` naming a folder that holds no run."""
    sets: list[dict[str, Any]] = []
    seen: set[tuple[float, ...]] = set()
    for run_dir in run_dirs:
        path = Path(run_dir)
        if not (path / RUN_FILE).is_file():
            raise ValueError(f"warm_start {str(path)!r} holds no run (no {RUN_FILE})")
        from_task = read_json(path / RUN_FILE)["config"]["env"]["task"]
        records = [r for r in read_journal(path / JOURNAL_FILE, check=checked_evaluation)
                   if r["feasible"] and r["healthy"]]
        taken = 0
        for record in sorted(records, key=lambda r: (-r["reward"], r["i"])):
            if taken == top:
                break
            entry = mapped_set(params_vector(record), from_task,
                               f"{path} evaluation {record['i']}, reward {record['reward']:.6g}", **env_kwargs)
            key = None if entry is None else tuple(entry["params"].values())
            if entry is not None and key not in seen:
                seen.add(key)
                sets.append(entry)
                taken += 1
    return sets


def published_warm_start(**env_kwargs: Any) -> list[dict[str, Any]]:
    """The published sets of the same mode for the other directions, mapped onto the task of
    ``env_kwargs`` (never the task's own published set), those of the task's axis first (mirror
    images: exact for X)."""
    config = EnvConfig.from_kwargs(TRIAL_PARTS, **env_kwargs)
    mode, task = config.trial.resolved_weights()[1], config.trial.task
    sets = []
    published = sorted(PUBLISHED_PARAMS.items(), key=lambda item: PUBLISHED_TASK[item[0][1]][0] != task[0])
    for (set_mode, label), params in published:
        if set_mode == mode and PUBLISHED_TASK[label] != task:
            entry = mapped_set(params, PUBLISHED_TASK[label], f"published {mode} {label}", **env_kwargs)
            if entry is not None:
                sets.append(entry)
    return sets
