"""A resumable command's options: parsed exactly, and checked against the stored run as parsed values.

A run folder stores the settings that define its run (``run.json``, ``train.json``, ...); ``--resume``
may repeat an option but not change it. Comparing command-line tokens misses an abbreviation
(``--timestep`` for ``--timesteps``), ``--opt=value`` and the spellings of one value; so:

- :func:`argument_parser`: an ``argparse.ArgumentParser`` that accepts no abbreviation (an unknown
  or shortened option is an error naming it, exit status 2);
- :func:`given_options`: the options a command line gives, by destination, as parsed values
  (converted and checked by the parser), whatever their defaults;
- :func:`option_conflicts`: each given option whose parsed value differs from the stored setting,
  as ``--name VALUE (the run has STORED)``; :func:`conflicts_message` the error that refuses them.

A command without ``--resume`` that continues the run in its folder when run again (``oripixel-sweep``,
the fidelity gate, the validation curve) treats every run on an existing folder as a resume:
:func:`run_settings` stores a new run's settings and checks a continued run's options against them.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from ..core.config import option_name
from .files import RunFolderError, read_json, write_json_atomic


def argument_parser(**kwargs: Any) -> argparse.ArgumentParser:
    """``argparse.ArgumentParser(**kwargs)`` that refuses abbreviated options."""
    return argparse.ArgumentParser(allow_abbrev=False, **kwargs)


def given_options(parser: argparse.ArgumentParser, argv: Sequence[str]) -> dict[str, Any]:
    """The options (and positional arguments) ``argv`` gives, by destination, as ``parser`` parses
    them; one left at its default is absent. Exits as ``parser.parse_args`` does on a bad argument."""
    defaults = {action: action.default for action in parser._actions}  # argparse has no public API for this
    set_defaults = parser._defaults
    try:
        for action in defaults:
            action.default = argparse.SUPPRESS
        parser._defaults = {}
        return vars(parser.parse_args(argv))
    finally:
        for action, default in defaults.items():
            action.default = default
        parser._defaults = set_defaults


def shown_value(value: Any) -> str:
    """A setting's value as written on the command line (a sequence: its items separated by spaces)."""
    return " ".join(str(v) for v in value) if isinstance(value, (list, tuple)) else str(value)


def option_conflicts(given: Mapping[str, Any], stored: Mapping[str, Any],
                     same: Callable[[str, Any], bool] | None = None) -> list[str]:
    """The options in ``given`` (destination -> parsed value, in order) that differ from the run's:
    ``stored[name]`` is the run's setting (as shown in the message), ``same(name, value)`` says whether
    ``value`` gives the run's setting (default: ``value == stored[name]``). Each as
    ``--name VALUE (the run has STORED)``."""
    conflicts = []
    for name, value in given.items():
        if not (same(name, value) if same is not None else value == stored[name]):
            conflicts.append(f"{option_name(name)} {shown_value(value)} (the run has {shown_value(stored[name])})")
    return conflicts


def conflicts_message(run_dir: str | os.PathLike, conflicts: Sequence[str], resume_option: str | None = "--resume") -> str:
    """The error refusing a ``--resume`` whose options change the run in ``run_dir`` (``resume_option``
    None: a command that continues the run in its folder when run again)."""
    return ((f"{resume_option}: " if resume_option else "") + f"options conflict with the run in {run_dir}: "
            + "; ".join(conflicts) + ". Drop them, or start a new run in another folder.")


def run_settings(run_file: str | os.PathLike, new: Mapping[str, Any], given: Mapping[str, Any],
                 same: Callable[[str, Any], bool] | None = None) -> dict[str, Any]:
    """The settings of the run whose settings file is ``run_file`` (JSON) for a command that continues
    its run when run again: ``new`` (this command line's settings) for a new run, written to ``run_file``
    atomically; else the stored settings, which the options ``given`` (:func:`given_options`; those that
    are not settings are left out) may repeat but not change: ``ValueError`` (:func:`conflicts_message`)
    naming each that would (``same`` as for :func:`option_conflicts`). :class:`RunFolderError` naming the
    file and the setting if the stored file lacks one of ``new``'s settings."""
    path = Path(run_file)
    if not path.exists():
        write_json_atomic(path, dict(new))
        return dict(new)
    stored = read_json(path)
    missing = [name for name in new if not isinstance(stored, dict) or name not in stored]
    if missing:
        raise RunFolderError(f"{path}: not the settings file of this command (no {', '.join(missing)})")
    conflicts = option_conflicts({name: value for name, value in given.items() if name in new}, stored, same)
    if conflicts:
        raise ValueError(conflicts_message(path.parent, conflicts, resume_option=None))
    return stored
