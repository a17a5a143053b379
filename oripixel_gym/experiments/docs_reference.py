"""The generated reference of the docs (settings, envs, commands, layout), written from the code so it cannot drift.

    python -m oripixel_gym.experiments.docs_reference --write docs/     # regenerate the pages
    python -m oripixel_gym.experiments.docs_reference --check docs/     # exit 1 if a page is stale

Each page is hand-written prose above :data:`MARKER` and the generated reference below it:

* ``settings.md``: every setting of :mod:`oripixel_gym.core.config` (name, default, unit, valid values,
  help), one table per part, and the hardware envs' own constructor arguments;
* ``envs.md``: every registered ``OriPixel*`` env, its entry points and its class docstring's ``## ...``
  sections (the docstrings are the envs' specs); a benchmark rung's id, its summary and arguments;
* ``commands.md``: the console scripts of the installed distribution and the ``python -m`` tools of the
  package, each with its module docstring's first paragraph;
* ``development.md``: the layout, every package folder with its docstring's first paragraph and its modules.

The real envs' modules import ``dynamixel-sdk`` (the ``real`` extra).
"""

from __future__ import annotations

import argparse
import ast
import importlib
import importlib.metadata
import importlib.util
import inspect
import math
import re
import sys
from dataclasses import fields
from pathlib import Path
from typing import Any, Callable

import gymnasium as gym

from ..benchmark import RUNGS, Rung
from ..core.config import PARTS, PHYSICS_PRESETS, GoalConfig, iter_settings
from ..core.published import PUBLISHED_PARAMS

COMMAND = "python -m oripixel_gym.experiments.docs_reference --write docs/"
MARKER = f"<!-- Generated below this line by `{COMMAND}`; do not edit by hand. -->"
DISTRIBUTION = "oripixel-gym"
TOOL_PACKAGES = ("oripixel_gym", "baselines")  # where the `python -m` tools are looked for

# Which envs take each part of the settings (the envs' docstrings list the exceptions).
PART_TITLES = {
    "trial": ("Trial", "task, cost weights, timing, object and start pose; every env (the goal envs refuse "
                       "`task`, `mode`, `weights` and `duration`, the hardware goal env also the start)"),
    "surface": ("Surface", "the physical and numerical settings of the simulated surface; every env (the hardware "
                           "envs use `rows`, `cols`, `pitch` and `friction` and accept the physics settings without "
                           "effect)"),
    "options": ("Env options", "start noise, rendering and the action scaling of the simulated envs "
                               "(`OriPixelGoal-v0`'s action is always normalised)"),
    "context": ("Context randomisation", "per-episode draws from the reset seed; the simulated envs"),
    "goal": ("Goal", "decision period, CPG modulation, goal, reward and episode end; `OriPixelGoal-v0` and "
                     "`OriPixelRealGoal-v0`"),
}
HARDWARE_ENVS = ("OriPixelReal-v0", "OriPixelRealGoal-v0")


# --- text helpers ---------------------------------------------------------------------------------
def rst_to_markdown(text: str) -> str:
    """The reStructuredText of a docstring as Markdown: double backticks become single ones, a role
    (``:class:``, ``:func:``, ...) becomes its target in backticks (``~`` keeps the last name), ``::`` ``:``."""

    def role(match: re.Match) -> str:
        target = match.group(1)
        return f"`{target.rsplit('.', 1)[-1]}`" if target.startswith("~") else f"`{target.lstrip('.')}`"

    text = re.sub(r":(?:class|func|mod|meth|data|attr|exc):`([^`]+)`", role, text)
    text = re.sub(r"``([^`]+)``", r"`\1`", text)
    return re.sub(r"::$", ":", text, flags=re.M)


def first_paragraph(docstring: str | None) -> str:
    """The first paragraph of a docstring on one line, as Markdown."""
    if not docstring:
        return ""
    paragraph = inspect.cleandoc(docstring).split("\n\n")[0]
    return rst_to_markdown(" ".join(line.strip() for line in paragraph.splitlines()))


def cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def number(value: float) -> str:
    """A number as its shortest exact text, or with 6 significant digits where that is shorter."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, float) and math.isfinite(value) and len(repr(value)) > 8:
        return format(value, ".6g")
    return repr(value)


def literal(value: Any) -> str:
    """A default as Python would write it (numbers shortened)."""
    if isinstance(value, tuple):
        return "(" + ", ".join(literal(v) for v in value) + ")"
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return number(value)
    if isinstance(value, str):
        return f'"{value}"'
    return repr(value)


# --- settings.md ----------------------------------------------------------------------------------
def valid_values(name: str, default: Any, meta: dict[str, Any]) -> str:
    """What a setting accepts, from its definition (a range with a default is required)."""
    kind, lo, hi, choices = meta["kind"], meta["low"], meta["high"], meta["choices"]
    bounds = f"[{number(lo)}, {number(hi)}]"
    if kind is bool:
        return "True, False"
    if kind in (int, float, "period", "optional_int"):
        return bounds + (" or None" if kind in ("period", "optional_int") else "")
    if kind == "range":
        return ("" if default is not None else "None or ") + f"(low, high), low <= high, within {bounds}"
    if kind == "preset":
        return f"None or {bounds}"
    if kind == "timestep":
        largest = ", ".join(f"{p} {number(preset.max_timestep)}" for p, preset in PHYSICS_PRESETS.items())
        return f"None or [{number(lo)}, the preset's largest faithful step: {largest}]"
    if kind == "weights":
        return "None or 4 finite numbers (alpha, beta, gamma, varsigma)"
    if kind == "start_xy":
        return "None or (x, y) over the module centres"
    if kind == "obj":
        return ", ".join(choices) + "; in Python an object or its dict"
    if kind == "base_params":
        labels = ", ".join(sorted(f"{mode}/{label}" for mode, label in PUBLISHED_PARAMS))
        return f"None, {labels}, a best.json path or 8 numbers"
    if choices is not None:
        optional = kind in ("mode", "cost_units", "optional_str", "optional_task")
        return ", ".join(str(c) for c in choices) + (" or None" if optional else "")
    raise ValueError(f"setting {name!r} has a kind the reference cannot describe: {kind!r}")


def setting_rows() -> dict[str, list[tuple[str, Any, dict[str, Any]]]]:
    """(name, default, metadata) of every setting, by part (the env parts and the goal env's own)."""
    rows = {part: list(iter_settings((part,))) for part in PARTS}
    rows["goal"] = [(f.name, f.default, f.metadata) for f in fields(GoalConfig)]
    return rows


def settings_reference() -> str:
    lines = ["## Reference", "",
             "Every setting as `oripixel_gym.core.config` defines it. A default of None means the help says what "
             "is used. Command line: the settings marked *option* are options of the commands that run trials "
             "(`--name-with-dashes`).", ""]
    for part, rows in setting_rows().items():
        title, scope = PART_TITLES[part]
        lines += [f"### {title}", "", f"{scope[0].upper()}{scope[1:]}.", "",
                  "| setting | default | unit | valid | help | option |", "|---|---|---|---|---|---|"]
        for name, default, meta in rows:
            valid = cell(valid_values(name, default, meta))
            lines.append(f"| `{name}` | `{literal(default)}` | {meta['unit']} | {valid} | {cell(meta['doc'])} | "
                         f"{'yes' if meta['cli'] else ''} |")
        lines.append("")
    lines += ["### Hardware", "",
              "The hardware envs' own constructor arguments (their meaning: the envs' *Arguments* in "
              "[envs.md](envs.md)); `port` is required.", "",
              "| argument | " + " | ".join(f"`{env_id}`" for env_id in HARDWARE_ENVS) + " |",
              "|---|" + "---|" * len(HARDWARE_ENVS)]
    defaults = [hardware_arguments(env_id) for env_id in HARDWARE_ENVS]
    names = list(dict.fromkeys(name for args in defaults for name in args))
    for name in names:
        values = [f"`{literal(args[name])}`" if name in args and args[name] is not inspect.Parameter.empty
                  else ("required" if name in args else "-") for args in defaults]
        lines.append(f"| `{name}` | " + " | ".join(values) + " |")
    return "\n".join(lines) + "\n"


def hardware_arguments(env_id: str) -> dict[str, Any]:
    """Named constructor arguments of a registered env and their defaults (``Parameter.empty``: required)."""
    signature = inspect.signature(env_class(env_id).__init__)
    return {name: p.default for name, p in signature.parameters.items()
            if name != "self" and p.kind not in (p.VAR_KEYWORD, p.VAR_POSITIONAL)}


# --- envs.md --------------------------------------------------------------------------------------
def env_ids() -> list[str]:
    """The registered ``OriPixel*`` envs (``import oripixel_gym`` registered them), in registration order."""
    return [env_id for env_id in gym.registry if env_id.startswith("OriPixel")]


def env_class(env_id: str) -> type:
    module, name = gym.registry[env_id].entry_point.split(":")
    return getattr(importlib.import_module(module), name)


def rung_section(env_id: str, rung: Rung) -> str:
    """A rung's id: its summary, the env it presets with which arguments, its limits and held-out set."""
    spec = gym.registry[env_id]
    held = rung.held_out
    summary = rst_to_markdown(rung.summary)
    if env_id == rung.dict_env_id:
        summary = (f"`{rung.env_id}` in Gymnasium-Robotics' goal-conditioned form (`goal_conditioned=True`): a Dict "
                   f"observation (`observation`, `achieved_goal`, `desired_goal`), the sparse `compute_reward`, and "
                   f"success does not end the episode; for relabelling learners such as HER.")
    lines = [f"### `{env_id}`", "", summary, "",
             f"Entry point: `{spec.entry_point}` with the arguments below; `max_episode_steps` "
             f"{spec.max_episode_steps}, `reward_threshold` {spec.reward_threshold}. Held-out set: objects "
             f"{', '.join(held.objects)}, {held.episodes} episodes each, seeds {held.seed} + 1000 k + e. The rung: "
             f"`{rung.default_config.__module__}`; its baselines: [benchmark.md](benchmark.md).", "",
             "| argument | value |", "|---|---|"]
    lines += [f"| `{name}` | `{cell(literal(value))}` |" for name, value in spec.kwargs.items()]
    if rung.two_objects and env_id == rung.env_id:  # an env of its own, not an OriPixelGoal-v0 preset: its spec
        body = rst_to_markdown(inspect.getdoc(env_class(env_id)) or "").partition("\n")[2]
        lines += ["", re.sub(r"^## ", "#### ", body.strip(), flags=re.M)]
    return "\n".join(lines) + "\n"


def env_section(env_id: str) -> str:
    spec = gym.registry[env_id]
    rungs = {env_id: r for r in RUNGS for env_id in r.env_ids}
    if env_id in rungs:
        return rung_section(env_id, rungs[env_id])
    doc = rst_to_markdown(inspect.getdoc(env_class(env_id)) or "")
    summary, _, body = doc.partition("\n")
    lines = [f"### `{env_id}`", "", summary.strip(), "", f"Entry point: `{spec.entry_point}`."]
    if spec.vector_entry_point is not None:
        lines[-1] += f" `gym.make_vec`: `{spec.vector_entry_point}`."
    body = re.sub(r"^## ", "#### ", body.strip(), flags=re.M)
    return "\n".join([*lines, "", body]).rstrip() + "\n"


def envs_reference() -> str:
    ids = env_ids()
    head = ["## Reference", "", "Each registered env's class docstring, its spec:", ""]
    head += [f"* [`{env_id}`](#{anchor(env_id)})" for env_id in ids]
    return "\n".join(head) + "\n\n" + "\n".join(env_section(env_id) for env_id in ids)


def anchor(heading: str) -> str:
    """GitHub's anchor of a heading."""
    return re.sub(r"[^\w\- ]", "", heading.lower()).replace(" ", "-")


# --- commands.md ----------------------------------------------------------------------------------
def package_root(package: str) -> Path:
    """The folder of a top-level package (found without importing it)."""
    return Path(importlib.util.find_spec(package).origin).parent


def module_source(module: str) -> Path:
    """The source file of a module of :data:`TOOL_PACKAGES` (its packages are not imported)."""
    top, *parts = module.split(".")
    path = package_root(top).joinpath(*parts)
    return path / "__init__.py" if path.is_dir() else path.with_suffix(".py")


def module_docstring(module: str) -> tuple[str | None, bool]:
    """The docstring of ``module`` and whether it runs as ``python -m``, read from its source (not imported)."""
    tree = ast.parse(module_source(module).read_text())
    runs = any(isinstance(node, ast.If) and "__main__" in ast.unparse(node.test) for node in tree.body)
    return ast.get_docstring(tree), runs


def console_scripts() -> dict[str, str]:
    """Console script -> ``module:function`` of the installed distribution."""
    entry_points = importlib.metadata.distribution(DISTRIBUTION).entry_points
    return {ep.name: ep.value for ep in sorted(entry_points, key=lambda ep: ep.name) if ep.group == "console_scripts"}


def tool_modules() -> list[str]:
    """The package modules that run as ``python -m`` (a ``__main__`` block), sorted."""
    tools = []
    for package in TOOL_PACKAGES:
        root = package_root(package)
        for path in sorted(root.rglob("*.py")):
            if path.name == "__init__.py":
                continue
            module = ".".join((package, *path.relative_to(root).with_suffix("").parts))
            if module_docstring(module)[1]:
                tools.append(module)
    return tools


def commands_reference() -> str:
    scripts = console_scripts()
    lines = ["## Reference", "", "### Console scripts", "",
             "Installed with the package; each takes `--help`.", "", "| command | module | what |", "|---|---|---|"]
    for name, value in scripts.items():
        module = value.split(":")[0]
        lines.append(f"| `{name}` | `{value}` | {cell(first_paragraph(module_docstring(module)[0]))} |")
    script_modules = {value.split(":")[0] for value in scripts.values()}
    lines += ["", "### `python -m` tools", "",
              "Every module of the package that runs as `python -m MODULE` (the console scripts' modules too).", "",
              "| module | console script | what |", "|---|---|---|"]
    for module in tool_modules():
        script = ", ".join(f"`{n}`" for n, v in scripts.items() if v.split(":")[0] == module)
        lines.append(f"| `{module}` | {script if module in script_modules else ''} | "
                     f"{cell(first_paragraph(module_docstring(module)[0]))} |")
    return "\n".join(lines) + "\n"


# --- development.md -------------------------------------------------------------------------------
def layout_reference() -> str:
    """Every package folder of :data:`TOOL_PACKAGES`, its docstring's first paragraph and its modules."""
    lines = ["## Layout", "", "Which folder holds what (each package's docstring) and its modules.", "",
             "| folder | what | modules |", "|---|---|---|"]
    for package in TOOL_PACKAGES:
        root = package_root(package)
        for init in sorted(root.rglob("__init__.py")):
            folder = init.parent
            modules = sorted(p.stem for p in folder.glob("*.py") if p.name != "__init__.py")
            modules += sorted(f"{p.name}/" for p in folder.iterdir() if (p / "__init__.py").is_file())
            what = first_paragraph(ast.get_docstring(ast.parse(init.read_text())))
            lines.append(f"| `{folder.relative_to(root.parent)}/` | {cell(what)} | "
                         f"{', '.join(f'`{m}`' for m in modules)} |")
    return "\n".join(lines) + "\n"


# --- pages ----------------------------------------------------------------------------------------
GENERATORS: dict[str, Callable[[], str]] = {
    "settings.md": settings_reference,
    "envs.md": envs_reference,
    "commands.md": commands_reference,
    "development.md": layout_reference,
}


def generated_part(text: str) -> str | None:
    """What follows :data:`MARKER` in a page (None without the marker)."""
    _, found, tail = text.partition(MARKER)
    return tail.lstrip("\n") if found else None


def render_page(existing: str, generated: str) -> str:
    """The page: ``existing``'s prose above the marker (all of it if it has none), the marker, ``generated``."""
    prose = existing.partition(MARKER)[0].rstrip()
    return f"{prose}\n\n{MARKER}\n\n{generated}"


def stale_pages(docs: Path) -> list[str]:
    """The pages under ``docs`` whose generated part differs from what the code generates now."""
    stale = []
    for name, generate in GENERATORS.items():
        path = docs / name
        if not path.is_file() or generated_part(path.read_text()) != generate():
            stale.append(name)
    return stale


def write_pages(docs: Path) -> list[Path]:
    """Regenerate every page's part below the marker, keeping its prose; returns the pages written."""
    generated = {name: generate() for name, generate in GENERATORS.items()}  # all or nothing is written
    docs.mkdir(parents=True, exist_ok=True)
    written = []
    for name, text in generated.items():
        path = docs / name
        existing = path.read_text() if path.is_file() else f"# {name[:-3].capitalize()}\n"
        path.write_text(render_page(existing, text))
        written.append(path)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    action = parser.add_mutually_exclusive_group(required=True)
    action.add_argument("--write", type=Path, metavar="DOCS", help="regenerate the pages in this folder")
    action.add_argument("--check", type=Path, metavar="DOCS", help="exit 1 if a page in this folder is stale")
    args = parser.parse_args(argv)
    if args.write is not None:
        for path in write_pages(args.write):
            print(f"wrote {path}")
        return 0
    stale = stale_pages(args.check)
    if stale:
        print(f"stale: {', '.join(stale)}; run `{COMMAND}`", file=sys.stderr)
        return 1
    print("the generated pages are up to date")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
