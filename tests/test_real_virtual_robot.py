"""The virtual robot's command line: options derived from oripixel_gym.config, refused values.

Every refusal here comes before the MuJoCo model is built, so these tests run in-process and fast.
"""

from __future__ import annotations

import math

import pytest

from oripixel_gym.config import check_setting, default_config
from oripixel_gym.real.virtual_robot import ENV_OPTIONS, build_parser, main


def refusal(capsys, *argv: str) -> str:
    """The error message of ``oripixel-virtual-robot argv``, which must exit with status 2."""
    with pytest.raises(SystemExit) as caught:
        main(list(argv))
    assert caught.value.code == 2
    return capsys.readouterr().err


def test_env_options_come_from_the_config():
    """Nothing given, nothing set: the defaults are the config's (shown in --help), not copies."""
    parser = build_parser()
    args = parser.parse_args([])
    assert {name: getattr(args, name) for name in ENV_OPTIONS} == dict.fromkeys(ENV_OPTIONS)
    help_text = " ".join(parser.format_help().split())
    defaults = default_config()
    for name in ("rows", "cols", "settle", "friction"):
        assert f"(default: {defaults[name]}" in help_text, name
    assert set(ENV_OPTIONS) <= set(defaults)


def test_env_options_are_checked_as_the_config_checks_them(capsys):
    with pytest.raises(ValueError) as expected:
        check_setting("start_yaw", 4.0)
    assert str(expected.value) in refusal(capsys, "--start-yaw", "4")
    assert "start_yaw = 4.0 is outside its valid range" in str(expected.value) and f"{math.pi!r}" in str(expected.value)
    assert "argument --obj: invalid choice: 'v'" in refusal(capsys, "--obj", "v")
    assert "argument --rows: invalid int value: '2.5'" in refusal(capsys, "--rows", "2.5")
    assert "start_xy must be a point over the surface" in refusal(capsys, "--rows", "3", "--cols", "3",
                                                                   "--start-xy", "0.5", "0.1")
