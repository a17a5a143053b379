"""The trained agents shipped with the package, loadable by name with no training: ``index.json`` names each
agent and its model folder here (``<name>/model.zip``, SB3's file, and the ``train.json`` of the run that
trained it).

``oripixel-evaluate-goal --model NAME`` and ``oripixel-benchmark --baseline NAME`` take an agent's name
where they take a model file. An entry of ``index.json`` (``{"agents": {NAME: ENTRY}}``) gives the
agent's ``rung`` (a name of :data:`oripixel_gym.benchmark.RUNGS`), ``algo`` (sac or ppo), ``decisions``
(training decisions over all envs), ``wall_s`` (training wall time [s]), ``machine`` (where it was
trained) and ``model`` (the model file, relative to this folder); :func:`shipped_agents` checks each
entry and that its files are here.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

AGENTS_DIR = Path(__file__).resolve().parent
INDEX = AGENTS_DIR / "index.json"
ENTRY_FIELDS = {"rung": str, "algo": str, "decisions": int, "wall_s": (int, float), "machine": str, "model": str}


def shipped_agents(index: Path | None = None) -> dict[str, dict[str, Any]]:
    """Agent name -> its entry of ``index`` (default :data:`INDEX`) with ``model`` as an absolute path;
    ``ValueError`` naming the index, the agent and the field of a bad entry (or a model file or
    ``train.json`` missing)."""
    from oripixel_gym.benchmark import RUNGS

    index = INDEX if index is None else index
    data = json.loads(Path(index).read_text())
    agents = data.get("agents") if isinstance(data, dict) else None
    if not isinstance(agents, dict):
        raise ValueError(f"{index}: not an index of shipped agents (no 'agents' object)")
    found = {}
    for name, entry in agents.items():
        for field, types in ENTRY_FIELDS.items():
            value = entry.get(field) if isinstance(entry, dict) else None
            if not isinstance(value, types) or isinstance(value, bool):
                raise ValueError(f"{index}: agent {name!r} has no valid {field!r} (got {value!r})")
        if entry["rung"] not in {r.name for r in RUNGS}:
            raise ValueError(f"{index}: agent {name!r} names rung {entry['rung']!r}, not one of "
                             f"{', '.join(r.name for r in RUNGS)}")
        if entry["algo"] not in ("sac", "ppo") or entry["decisions"] < 1 or not math.isfinite(entry["wall_s"]):
            raise ValueError(f"{index}: agent {name!r} needs algo sac or ppo, decisions >= 1 and a finite wall_s")
        model = Path(index).parent / entry["model"]
        for needed in (model, model.parent / "train.json"):
            if not needed.is_file():
                raise ValueError(f"{index}: agent {name!r}: no file {needed}")
        found[name] = {**entry, "model": str(model)}
    return found


def resolve_model(value: str, index: Path | None = None) -> str:
    """The model file ``value`` names: ``value`` itself if it is a file, else the model of the shipped agent of
    that name (in ``index``, default :data:`INDEX`); ``ValueError`` naming both otherwise (and the agents)."""
    if Path(value).is_file():
        return value
    index = INDEX if index is None else index
    agents = shipped_agents(index)
    if value in agents:
        return agents[value]["model"]
    names = ", ".join(sorted(agents)) or "none yet"
    raise ValueError(f"no file {value} and no shipped agent of that name (the shipped agents, {index}: {names})")
