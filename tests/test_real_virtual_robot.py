"""The virtual robot's command line: options derived from oripixel_gym.core.config, refused values.

Every refusal here comes before the MuJoCo model is built, so these tests run in-process and fast.
"""

from __future__ import annotations

import math
import re

import pytest
from small_envs import SMALL_SURFACE

from oripixel_gym.core.config import check_setting, default_config
from oripixel_gym.virtual.robot import ENV_OPTIONS, VirtualOriPixel, build_parser, main
from oripixel_gym.virtual.servos import Faults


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
    assert "argument --obj: invalid choice: 'vii'" in refusal(capsys, "--obj", "vii")  # v and vi are Table II objects now
    assert "argument --rows: invalid int value: '2.5'" in refusal(capsys, "--rows", "2.5")
    assert "start_xy must be a point over the surface" in refusal(capsys, "--rows", "3", "--cols", "3",
                                                                   "--start-xy", "0.5", "0.1")


@pytest.mark.parametrize("argv, message", [
    (["--pose-rate", "0"], r"argument --pose-rate: pose_rate = 0.0 Hz is outside its valid range \(0, 200\] Hz"),
    (["--pose-rate", "-5"], r"argument --pose-rate: pose_rate = -5.0 Hz is outside its valid range \(0, 200\] Hz"),
    (["--pose-rate", "nan"], r"argument --pose-rate: pose_rate = nan Hz"),
    (["--pose-rate", "1000"], r"argument --pose-rate: pose_rate = 1000.0 Hz is outside"),
    (["--report-every", "0"], r"argument --report-every: report_every = 0.0 s is outside its valid range \(0, inf\) s"),
    (["--duration", "-1"], r"argument --duration: duration = -1.0 s is outside"),
    (["--silent", "999"], r"--silent 999: servo id 999 is not on the bus \(its ids: 1\.\.75\)"),
    (["--rows", "3", "--cols", "3", "--hw-error", "30:1@1"], r"--hw-error 30: servo id 30 is not on the bus \(its ids: 1\.\.27\)"),
    (["--corrupt", "x@1"], r"--corrupt: fault spec must be ID, ID@SECONDS or ID:BITS@SECONDS, got 'x@1'"),
    (["--corrupt", "3", "--corrupt-probability", "2"], r"corrupt_probability must be in \[0, 1\], got 2.0"),
    (["--pose-to", "localhost:99999"], r"argument --pose-to: expected HOST:PORT with PORT in \[1, 65535\]"),
    (["--calibration", "/does/not/exist.json"], r"cannot read calibration file /does/not/exist.json"),
])
def test_bad_robot_options_are_refused_before_it_starts(capsys, argv, message):
    assert re.search(message, refusal(capsys, *argv))


def test_the_robot_api_checks_pose_rate_and_fault_ids_before_building_the_model():
    with pytest.raises(ValueError, match=r"pose_rate = 0 Hz is outside its valid range \(0, 200\] Hz"):
        VirtualOriPixel(pose_rate=0, **SMALL_SURFACE)
    with pytest.raises(ValueError, match=r"--silent 99: servo id 99 is not on the bus \(its ids: 1\.\.27\)"):
        VirtualOriPixel(faults=Faults(silent={99: None}), pose_to=None, **SMALL_SURFACE)
    with pytest.raises(ValueError, match=r"physics='reduced' has no servo joints to read back"):
        VirtualOriPixel(pose_to=None, **{**SMALL_SURFACE, "physics": "reduced"})
