"""The SB3 hyperparameters of the hybrid agent's learners, as data (rl-zoo style).

One YAML file per algorithm ships in this folder (``sac.yaml``, ``ppo.yaml``, a comment per key).
``oripixel-train --hyperparams FILE`` replaces the file of its ``--algo`` (a key the file leaves out
takes SB3's own default), ``--set NAME=VALUE`` (a JSON value) is laid over either, and the values
the learner is built with go into ``train.json`` under ``"hyperparams"``.

A key is an argument of SB3's ``SAC`` / ``PPO`` that plain data can give: not one that
``oripixel-train`` sets itself (:data:`SET_BY_TRAIN`), nor one that takes a Python object
(:data:`OBJECT_ARGUMENTS`). The common keys are checked against their ranges (:data:`RANGES`,
``policy_kwargs``' ``net_arch`` and ``log_std_init``); SB3 checks the rest when the learner is
built. Every error is a ``ValueError`` naming the file (or ``--set``) and the key. The files are
read as YAML 1.1 with two mends: ``3e-4`` is a number (YAML 1.1 wants ``3.0e-4``), and a key
given twice is an error (PyYAML would keep the last one silently).
"""

from __future__ import annotations

import inspect
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

import yaml

from ..hybrid import ALGORITHMS, learner_class

HYPERPARAMS_FOLDER = Path(__file__).parent
SET_BY_TRAIN = ("policy", "env", "seed", "device", "verbose", "tensorboard_log", "_init_setup_model")
OBJECT_ARGUMENTS = ("action_noise", "replay_buffer_class", "rollout_buffer_class")


@dataclass(frozen=True)
class Range:
    """The valid values of a numeric hyperparameter: ``low`` (excluded if ``open_low``) to ``high``."""

    low: float
    high: float = math.inf
    integer: bool = False
    open_low: bool = False

    def __contains__(self, value: Any) -> bool:
        if isinstance(value, bool) or not isinstance(value, int if self.integer else (int, float)):
            return False
        return (self.low < value if self.open_low else self.low <= value) and value <= self.high

    def __str__(self) -> str:
        kind = "an integer" if self.integer else "a number"
        if self.high == math.inf:
            return f"{kind} {'>' if self.open_low else '>='} {self.low:g}"
        return f"{kind} in {'(' if self.open_low else '['}{self.low:g}, {self.high:g}]"


RANGES = {
    "learning_rate": Range(0.0, 1.0, open_low=True), "gamma": Range(0.0, 1.0, open_low=True),
    "gae_lambda": Range(0.0, 1.0), "tau": Range(0.0, 1.0, open_low=True), "clip_range": Range(0.0, open_low=True),
    "vf_coef": Range(0.0), "max_grad_norm": Range(0.0, open_low=True),
    "buffer_size": Range(1, integer=True), "learning_starts": Range(0, integer=True),
    "batch_size": Range(1, integer=True), "n_steps": Range(1, integer=True), "n_epochs": Range(1, integer=True),
    "train_freq": Range(1, integer=True), "gradient_steps": Range(-1, integer=True),
    "target_update_interval": Range(1, integer=True),
}


class _Loader(yaml.SafeLoader):
    """YAML 1.1 with ``1e-4`` read as a number and a repeated key refused."""


def _mapping_without_repeats(loader: _Loader, node: yaml.MappingNode) -> dict:
    seen = []
    for key_node, _ in node.value:
        key = loader.construct_object(key_node)
        if key in seen:
            raise yaml.constructor.ConstructorError(None, None, f"key {key!r} is given twice", key_node.start_mark)
        seen.append(key)
    return loader.construct_mapping(node, deep=True)


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping_without_repeats)
_Loader.add_implicit_resolver("tag:yaml.org,2002:float", re.compile(r"^[-+]?[0-9]+[eE][-+]?[0-9]+$"),
                              list("-+0123456789"))


def default_path(algo: str) -> Path:
    """The shipped hyperparameter file of ``algo``."""
    if algo not in ALGORITHMS:
        raise ValueError(f"algo must be one of {ALGORITHMS}, got {algo!r}")
    return HYPERPARAMS_FOLDER / f"{algo}.yaml"


def known_keys(algo: str) -> tuple[str, ...]:
    """The hyperparameters a file may give for ``algo``: SB3's arguments less the ones set otherwise."""
    parameters = inspect.signature(learner_class(algo).__init__).parameters
    return tuple(name for name in parameters if name not in ("self", *SET_BY_TRAIN, *OBJECT_ARGUMENTS))


def _is_plain(value: Any) -> bool:
    """Whether ``value`` is data JSON can hold: null, true/false, finite numbers, strings, lists, mappings."""
    if value is None or isinstance(value, (bool, int, str)):
        return True
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, list):
        return all(_is_plain(v) for v in value)
    return isinstance(value, dict) and all(isinstance(k, str) and _is_plain(v) for k, v in value.items())


def _is_width(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 1


def check_hyperparameter(algo: str, name: Any, value: Any, where: str) -> None:
    """``ValueError`` naming ``where`` (the file or ``--set``) and ``name`` if ``value`` is not valid."""
    keys = known_keys(algo)
    if name not in keys:
        why = ("oripixel-train sets it itself" if name in SET_BY_TRAIN else
               "it takes a Python object, not data" if name in OBJECT_ARGUMENTS else f"not an argument of SB3's "
               f"{learner_class(algo).__name__}")
        raise ValueError(f"{where}: unknown hyperparameter {name!r} for {algo} ({why}); known: {', '.join(keys)}")
    if not _is_plain(value):
        raise ValueError(f"{where}: {name} = {value!r} is not plain data (null, true/false, finite numbers, strings, "
                         f"lists, mappings)")
    if name in RANGES and value not in RANGES[name]:
        raise ValueError(f"{where}: {name} = {value!r} must be {RANGES[name]}")
    if name == "policy_kwargs":
        if not isinstance(value, dict):
            raise ValueError(f"{where}: policy_kwargs = {value!r} must be a mapping of SB3 policy arguments")
        arch = value.get("net_arch", [])
        layers = list(arch.values()) if isinstance(arch, dict) else [arch]
        if not all(isinstance(layer, list) and all(_is_width(n) for n in layer) for layer in layers):
            raise ValueError(f"{where}: policy_kwargs.net_arch = {arch!r} must be a list of layer widths (integers "
                             f">= 1), or a mapping of such lists (pi, vf, qf)")
        if "log_std_init" in value and value["log_std_init"] not in Range(-math.inf):
            raise ValueError(f"{where}: policy_kwargs.log_std_init = {value['log_std_init']!r} must be a number")


def read_hyperparams(path: str | Path, algo: str, where: str | None = None) -> dict[str, Any]:
    """The hyperparameters of ``algo`` in the YAML file ``path``, checked; errors name ``where``
    (default: the path)."""
    where = str(path) if where is None else where
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"{where}: cannot be read ({exc})") from None
    try:
        params = yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        at = f"{exc.problem} at line {mark.line + 1}, column {mark.column + 1}" if mark else exc
        raise ValueError(f"{where}: not valid YAML ({at})") from None
    if params is None:
        raise ValueError(f"{where}: is empty (write {{}} for SB3's own defaults)")
    if not isinstance(params, dict):
        raise ValueError(f"{where}: must be a mapping of {learner_class(algo).__name__} arguments to values, "
                         f"got {params!r}")
    for name, value in params.items():
        check_hyperparameter(algo, name, value, where)
    return params


def default_hyperparams(algo: str) -> dict[str, Any]:
    """The hyperparameters ``algo`` is trained with by default (its shipped file)."""
    return read_hyperparams(default_path(algo), algo)


def effective_hyperparams(algo: str, path: str | Path | None = None, sets: Iterable[tuple[str, Any]] = (),
                          base: dict[str, Any] | None = None) -> dict[str, Any]:
    """The hyperparameters of the file ``path`` (``--hyperparams``; default: ``base``, else the shipped
    file of ``algo``) with the ``--set`` pairs ``sets`` laid over them, checked."""
    if path is not None:
        params = read_hyperparams(path, algo, f"--hyperparams {path}")
    else:
        params = dict(default_hyperparams(algo) if base is None else base)
    for name, value in sets:
        check_hyperparameter(algo, name, value, f"--set {name}")
        params[name] = value
    return params
