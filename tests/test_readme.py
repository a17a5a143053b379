"""The README documents every setting, env and command the package offers."""

import re
from pathlib import Path

import gymnasium as gym
import tomllib

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.core.config import iter_settings

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def test_every_setting_is_documented():
    missing = [name for name, _, _ in iter_settings() if f"`{name}`" not in README]
    assert not missing, f"settings not in README.md: {missing}"


def test_every_env_and_command_is_documented():
    envs = [env_id for env_id in gym.registry if env_id.startswith("OriPixel")]
    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    missing = [name for name in [*envs, *scripts] if not re.search(rf"\b{re.escape(name)}\b", README)]
    assert envs and not missing, f"not in README.md: {missing}"
