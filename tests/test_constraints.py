"""constraints.txt fixes one tested version of every package `pip install -e '.[all]'` brings, and this
install has those versions.

A seed gives the same journal only with the same simulator, optimiser and numerical libraries; an upgrade
of one of them without a new constraints.txt (and, if results changed, a new reference journal) fails here,
naming the package, before it shows up as a changed seeded run.
"""

from __future__ import annotations

import re
import sys
from importlib.metadata import PackageNotFoundError, distribution, version
from pathlib import Path

import pytest
import tomllib
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).resolve().parents[1]
CONSTRAINTS = ROOT / "constraints.txt"
PIN = re.compile(r"([A-Za-z0-9][A-Za-z0-9._-]*)==([0-9][A-Za-z0-9.]*)")
# The simulator, the optimisers and the numerical libraries under them: what decides a seeded run's journal.
DECIDE_A_SEEDED_RUN = ("mujoco", "mujoco-core", "numpy", "scipy", "gymnasium", "HEBO", "pymoo", "torch",
                       "gpytorch", "linear_operator", "pandas", "scikit-learn", "catboost", "GPy", "paramz", "cma",
                       "autograd", "sympy")
REGENERATE = "the header of constraints.txt says how to write it again"


def pins() -> dict[str, str]:
    """Canonical package name -> pinned version, from every line of constraints.txt that is not a comment."""
    found = {}
    for number, line in enumerate(CONSTRAINTS.read_text().splitlines(), start=1):
        if not line.strip() or line.startswith("#"):
            continue
        match = PIN.fullmatch(line)
        assert match, f"constraints.txt line {number} is {line!r}, not name==version"
        name = canonicalize_name(match[1])
        assert name not in found, f"constraints.txt pins {match[1]} twice (line {number})"
        found[name] = match[2]
    return found


def release(installed: str) -> str:
    """The installed version without its local label: 2.13.0+cpu -> 2.13.0."""
    return Version(installed).public


def test_every_line_is_a_comment_or_one_exact_pin():
    found = pins()
    assert len(found) > 100
    assert "oripixel-gym" not in found, "constraints.txt must not pin the project itself"


@pytest.mark.parametrize("name", DECIDE_A_SEEDED_RUN)
def test_the_packages_that_decide_a_seeded_run_have_the_pinned_version(name):
    pinned = pins().get(canonicalize_name(name))
    assert pinned is not None, f"constraints.txt does not pin {name}; {REGENERATE}"
    try:
        installed = version(name)
    except PackageNotFoundError:
        pytest.fail(f"{name} is not installed; install with pip install -e '.[all]' -c constraints.txt")
    assert release(installed) == pinned, (
        f"{name} {installed} is installed, constraints.txt pins {pinned}: install with "
        f"pip install -e '.[all]' -c constraints.txt, or if the upgrade is meant, {REGENERATE}")


def requirements_of_all() -> list[Requirement]:
    """pyproject.toml's requirements with every extra of `all`, the project's own extras expanded."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = project["optional-dependencies"]
    own = [Requirement(r) for r in extras["all"]]
    return [Requirement(r) for r in project["dependencies"]] + [
        Requirement(r) for own_req in own for extra in sorted(own_req.extras) for r in extras[extra]]


def installed_closure() -> dict[str, str]:
    """Canonical name -> installed version of every package the requirements of `.[all]` bring, following the
    installed packages' own requirements (with their markers, for this interpreter)."""
    found, todo = {}, [(req, frozenset(req.extras)) for req in requirements_of_all()]
    seen = set()
    while todo:
        req, extras = todo.pop()
        key = (canonicalize_name(req.name), extras)
        if key in seen:
            continue
        seen.add(key)
        dist = distribution(req.name)
        found[key[0]] = dist.version
        for line in dist.requires or []:
            sub = Requirement(line)
            if sub.marker is None or any(sub.marker.evaluate({"extra": e}) for e in extras or {""}):
                todo.append((sub, frozenset(sub.extras)))
    return found


@pytest.mark.skipif(sys.version_info[:2] != (3, 11), reason="constraints.txt is the set for CPython 3.11")
def test_the_file_pins_exactly_what_the_install_brings():
    pinned, brought = pins(), installed_closure()
    assert sorted(set(brought) - set(pinned)) == [], f"installed for '.[all]' but not pinned; {REGENERATE}"
    assert sorted(set(pinned) - set(brought)) == [], f"pinned but not needed by '.[all]'; {REGENERATE}"
    differ = {name: (brought[name], pinned[name]) for name in pinned if release(brought[name]) != pinned[name]}
    assert differ == {}, f"(installed, pinned) versions differ; {REGENERATE}"
