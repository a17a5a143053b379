"""End to end: the virtual Ori-Pixel in a subprocess (pty + MuJoCo + UDP poses) and OriPixelReal-v0.

The small surface of small_envs.py (3 x 3 grid, the 200 mm plate, object ii) keeps up with real
time on this machine's shared cores (the full 5 x 5 model runs at about real time on one core: see docs/hardware.md).
"""

from __future__ import annotations

import socket
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE, cli_arguments
from test_real_bus_env import assert_tick_schedule

import oripixel_gym  # noqa: F401 (the import registers OriPixelReal-v0)
from oripixel_gym.core.metrics import Trajectory, cost_terms, trajectory_metrics
from oripixel_gym.core.published import PUBLISHED_PARAMS
from oripixel_gym.real import xl320
from oripixel_gym.real.bus import ServoBus
from oripixel_gym.real.calibration import Calibration
from oripixel_gym.real.env import HARDWARE_INFO_KEY
from oripixel_gym.real.errors import ServoHardwareError

ENV_ID = "OriPixelReal-v0"
GRID = cli_arguments({**SMALL_SURFACE, "settle": 0.5})
ENV_KW = dict(task="y+", mode="fast", **SMALL_SURFACE, duration=2.0, settle=0.5, record_trajectory=True)
POSE_RATE = 100.0  # Hz of simulated time, the virtual robot's default --pose-rate


def test_importing_the_package_registers_the_real_env():
    assert gym.spec(ENV_ID).entry_point == "oripixel_gym.real.env:OriPixelRealEnv"


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class VirtualRobot:
    """``python -m oripixel_gym.virtual.robot`` in a subprocess; killed on exit."""

    def __init__(self, *args: str):
        self.pose_port = free_udp_port()
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "oripixel_gym.virtual.robot", *GRID, "--pose-to", f"127.0.0.1:{self.pose_port}",
             "--report-every", "1", *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.lines: list[str] = []
        while True:
            line = self.proc.stdout.readline()
            assert line, f"virtual robot exited early: {self.lines}"
            self.lines.append(line.strip())
            if line.startswith("PTY "):
                self.path = line.split()[1]
            if line.startswith("READY"):
                break

    @property
    def pose_url(self) -> str:
        return f"udp://127.0.0.1:{self.pose_port}"

    def stop(self) -> list[str]:
        """Terminate (SIGTERM), wait, and return everything it printed."""
        if self.proc.poll() is None:
            self.proc.terminate()
        try:
            out, _ = self.proc.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            out, _ = self.proc.communicate()
        self.lines += out.splitlines()
        return self.lines

    def __enter__(self) -> "VirtualRobot":
        return self

    def __exit__(self, *exc) -> None:
        self.stop()


def test_episode_on_the_virtual_robot_moves_the_object_at_20_hz():
    with VirtualRobot() as robot:
        env = gym.make(ENV_ID, port=robot.path, pose_source=robot.pose_url, **ENV_KW)
        try:
            obs, _ = env.reset(seed=0)
            np.testing.assert_allclose(obs[4:6], (0.12, 0.12), atol=0.005)  # the settled start, measured
            obs, reward, terminated, truncated, info = env.step(PUBLISHED_PARAMS[("fast", "Y-")])
        finally:
            env.close()
        lines = robot.stop()
    assert robot.proc.returncode == 0 and lines[-1].startswith("STOPPED")
    rtf = [float(line.split()[1]) for line in lines if line.startswith("RTF")]
    # The light model keeps up with the wall clock (RTF 1.65-1.9 unthrottled here, so ~1 while
    # serving). Half of that, the bound, still leaves the checks below meaningful (half the poses,
    # half the displacement) on a machine that other test suites load.
    assert rtf and np.mean(rtf) > 0.5, lines

    # the object moved along +y (task y+), as the parameter set drives it in simulation
    assert terminated and not truncated and info["feasible"]
    assert info["displacement_y"] > 0.005 and abs(info["displacement_x"]) < 0.005
    assert not info["object_left_surface"]
    # the reward is computed from the streamed poses
    traj = info["trajectory"]
    duration, period = ENV_KW["duration"], env.unwrapped.loop.log.period
    # 100 poses per simulated second: at least half of them at RTF > 0.5; poses from the first
    # control period to the last
    assert len(traj["t"]) > 0.5 * POSE_RATE * duration
    assert 0.0 < traj["t"][0] < period and duration - period < traj["t"][-1] <= duration
    metrics = trajectory_metrics(env.unwrapped.task, Trajectory(traj["t"], traj["pos"], traj["quat"]),
                                 traj["start_pos"], traj["start_quat"], 2.0)
    assert reward == pytest.approx(-sum(cost_terms(metrics, info["weights"]).values()))
    assert reward == pytest.approx(info["v"]) and info["v"] == pytest.approx(info["displacement_y"] / 2.0)
    # the tick log: the 20 Hz deadline schedule, commanded and read-back positions
    hw = info[HARDWARE_INFO_KEY]
    timing, log = hw["timing"], hw["log"]
    n_ticks = round(duration / period)
    assert_tick_schedule(timing, log, period, n_ticks)
    n_servos = 3 * SMALL_SURFACE["rows"] * SMALL_SURFACE["cols"]
    assert log["commanded_raw"].shape == log["present_raw"].shape == (timing["n_ticks"], n_servos)
    moving = log["active"][-1].repeat(3)
    assert np.ptp(log["present_raw"][:, moving], axis=0).min() > 5  # the active legs followed the CPG
    # No packet is ever corrupt on the pseudo-terminal; a late answer from a loaded machine may be
    # retried now and then (at most every tenth tick).
    assert not [cause for cause in hw["bus_retry_causes"] if "Incorrect status packet" in cause], hw["bus_retry_causes"]
    assert hw["bus_retries"] <= n_ticks // 10, hw["bus_retry_causes"]


def test_injected_hardware_error_ends_in_a_named_error_with_torque_off():
    with VirtualRobot("--hw-error", "14:1@1.0") as robot:  # overload 1 s after torque-on: mid-episode
        env = gym.make(ENV_ID, port=robot.path, pose_source=robot.pose_url, **ENV_KW)
        try:
            env.reset()
            with pytest.raises(ServoHardwareError, match=r"servo id 14 \(module \(1, 1\), leg 1\) .*overload"):
                env.step(PUBLISHED_PARAMS[("fast", "Y-")])
            log = env.unwrapped.loop.log  # the fault stopped the episode before its end
            assert len(log.ticks) + log.skipped < round(ENV_KW["duration"] / log.period)
        finally:
            env.close()
        # read the servos' torque flags back over the same pseudo-terminal
        bus = ServoBus(robot.path, Calibration.default(SMALL_SURFACE["rows"], SMALL_SURFACE["cols"]))
        try:
            torque = [bus.ph.read1ByteTxRx(bus.port, int(sid), xl320.TORQUE_ENABLE[0]) for sid in bus.ids]
        finally:
            bus.close()
        assert all(result == 0 and value == 0 for value, result, _ in torque), torque
        lines = robot.stop()
    assert robot.proc.returncode == 0 and lines[-1].startswith("STOPPED")
