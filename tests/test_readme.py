"""The README is the front door; the docs' reference is generated from the code, so it cannot drift."""

import re
from dataclasses import fields
from pathlib import Path

import gymnasium as gym
import tomllib

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.benchmark import RUNGS
from oripixel_gym.core.config import GoalConfig, iter_settings
from oripixel_gym.experiments import docs_reference

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
DOCS = ROOT / "docs"
REGENERATE = f"run `{docs_reference.COMMAND}` and commit docs/"
THE_TWO_COMMANDS = (
    "python3 -m venv .venv && .venv/bin/pip install -e '.[all]' -c constraints.txt && .venv/bin/oripixel-optimize "
    "--task y+ --mode fast --budget 48 --batch 8 --out runs/y-fast",
    ".venv/bin/python -m pytest -q",
)


def generated(page: str) -> str:
    part = docs_reference.generated_part((DOCS / page).read_text())
    assert part is not None, f"docs/{page} has no generated part; {REGENERATE}"
    return part


def env_ids() -> list[str]:
    return [env_id for env_id in gym.registry if env_id.startswith("OriPixel")]


def console_scripts() -> list[str]:
    return list(tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"])


def test_the_readme_holds_the_two_commands_verbatim():
    text = README.read_text()
    missing = [command for command in THE_TWO_COMMANDS if f"```bash\n{command}\n```" not in text]
    assert not missing, f"README.md lacks the command block(s) {missing}"


def test_the_generated_pages_match_the_code():
    stale = docs_reference.stale_pages(DOCS)
    assert not stale, f"docs/{', docs/'.join(stale)} differ from what the code generates now; {REGENERATE}"


def test_every_setting_is_documented():
    page = generated("settings.md")
    names = [name for name, _, _ in iter_settings()] + [f.name for f in fields(GoalConfig)]
    missing = [name for name in names if f"| `{name}` |" not in page]
    assert not missing, f"settings not in docs/settings.md: {missing}; {REGENERATE}"


def test_every_env_and_command_is_documented():
    envs, scripts = env_ids(), console_scripts()
    missing = [env_id for env_id in envs if f"### `{env_id}`" not in generated("envs.md")]
    missing += [name for name in scripts if f"| `{name}` |" not in generated("commands.md")]
    assert envs and scripts and not missing, f"not in docs/envs.md or docs/commands.md: {missing}; {REGENERATE}"


def test_the_readme_maps_every_env_and_command():
    """The benchmark's rungs are mapped in docs/benchmark.md instead (tests/test_benchmark.py), which the README links."""
    script_modules = {value.split(":")[0] for value in docs_reference.console_scripts().values()}
    tools = [module for module in docs_reference.tool_modules() if module not in script_modules]
    rungs = {env_id for r in RUNGS for env_id in r.env_ids + r.real_env_ids}
    text = README.read_text()
    envs = [env_id for env_id in env_ids() if env_id not in rungs]
    missing = [name for name in [*envs, *console_scripts(), *tools] if f"| `{name}` |" not in text]
    missing += [] if "(docs/benchmark.md)" in text else ["a link to docs/benchmark.md"]
    assert not missing, f"README.md's map of envs and commands lacks {missing}"


def headings(text: str) -> set[str]:
    return {docs_reference.anchor(h) for h in re.findall(r"^#{1,6} +(.+?) *$", text, flags=re.M)}


def without_code(text: str) -> str:
    return re.sub(r"^```.*?^```", "", text, flags=re.M | re.S)


def test_every_relative_link_resolves():
    broken = []
    for page in [README, *sorted(DOCS.glob("*.md"))]:
        text = without_code(page.read_text())
        for target in re.findall(r"\]\(([^)\s]+)\)", text) + re.findall(r'<img src="([^"]+)"', text):
            if re.match(r"[a-z]+:", target):
                continue
            path, _, fragment = target.partition("#")
            linked = (page.parent / path) if path else page
            if not linked.exists() or (fragment and linked.suffix == ".md"
                                       and fragment not in headings(without_code(linked.read_text()))):
                broken.append(f"{page.relative_to(ROOT)}: {target}")
    assert not broken, f"broken links: {broken}"
