"""Servo bus, control loop, safety and faults of OriPixelReal-v0 against in-process virtual XL-320s.

The servos here track their goals ideally (no physics) and a thread publishes a fixed object
pose, so these tests are fast; the end-to-end test with the MuJoCo model is test_real_e2e.py.
"""

from __future__ import annotations

import _thread
import json
import math
import re
import signal
import socket
import termios
import threading
import time

import numpy as np
import pytest
import serial
from dynamixel_sdk.port_handler import LATENCY_TIMER
from dynamixel_sdk.robotis_def import MAX_ID
from small_envs import SMALL_SURFACE

from oripixel_gym.core import constants as C
from oripixel_gym.core.published import PUBLISHED_PARAMS
from oripixel_gym.envs.oripixel_v0 import OriPixelEnv
from oripixel_gym.real import xl320
from oripixel_gym.real.bus import READ_WAIT, RETRY_PAUSE, ServoBus
from oripixel_gym.real.calibration import Calibration
from oripixel_gym.real.env import HARDWARE_INFO_KEY, OriPixelRealEnv
from oripixel_gym.real.errors import BusError, MissingServoError, PoseStreamError, ServoHardwareError
from oripixel_gym.real.pose import DEFAULT_STALE_AFTER, PoseGate, UdpPoseSource
from oripixel_gym.virtual.servos import Faults, PtyServer, ServoArray

ROWS, COLS = SMALL_SURFACE["rows"], SMALL_SURFACE["cols"]  # 3 x 3: the servo names below assume it
CALIB = Calibration.default(ROWS, COLS)
PARAMS = PUBLISHED_PARAMS[("fast", "Y-")]  # drives task y+ in our model
ENV_KW = dict(task="y+", **SMALL_SURFACE, duration=1.0, settle=0.1)
INFEASIBLE = np.array([0.04, 0.5, 0.5, 0.04, 0.0, 4.0, math.pi, 0.2])  # H up to 80 mm > 2 l
REST_RAW = CALIB.command(np.full(CALIB.n_servos, C.SETTLE_LEG_ANGLE))[0]
PERIOD = 1.0 / C.HARDWARE_CONTROL_RATE  # s, the env's tick
PUBLISH_PERIOD = 0.01  # s between the test publisher's poses (100 Hz)


START_POSE = {"pos": [0.12, 0.12, 0.09], "quat": [1.0, 0.0, 0.0, 0.0]}  # over the centre module


class PosePublisher:
    """Publishes object poses as JSON over UDP at 100 Hz until stopped: ``messages`` in turn
    (dicts, or bytes sent as they are), by default the fixed :data:`START_POSE`."""

    def __init__(self, messages=(START_POSE,)):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        probe.bind(("127.0.0.1", 0))
        self.address = probe.getsockname()
        probe.close()
        self.messages = [m if isinstance(m, bytes) else json.dumps(m).encode() for m in messages]
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    @property
    def url(self) -> str:
        return f"udp://{self.address[0]}:{self.address[1]}"

    def _run(self):
        sent = 0
        while not self._stop.wait(PUBLISH_PERIOD):
            self.sock.sendto(self.messages[sent % len(self.messages)], self.address)
            sent += 1

    def stop(self):
        self._stop.set()
        self._thread.join(timeout=2)
        self.sock.close()


@pytest.fixture
def rig():
    """Factory of (servo array, pty server); everything is closed afterwards."""
    made = []

    def make(faults: Faults | None = None, ids=CALIB.ids) -> tuple[ServoArray, PtyServer]:
        servos = ServoArray(ids, faults, ideal_tracking=True)
        server = PtyServer(servos)
        made.append(server)
        return servos, server

    yield make
    for server in made:
        server.close()


@pytest.fixture
def real_env(rig):
    """Factory of (env, servos, publisher) on a fresh virtual bus; closed afterwards."""
    made = []

    def make(faults: Faults | None = None, messages=(START_POSE,), **kwargs):
        servos, server = rig(faults)
        publisher = PosePublisher(messages)
        env = OriPixelRealEnv(port=server.path, pose_source=publisher.url, **{**ENV_KW, **kwargs})
        made.append((env, publisher))
        return env, servos, publisher

    yield make
    for env, publisher in made:
        env.close()
        publisher.stop()


# Time bounds come from dynamixel-sdk's packet timeouts (PortHandler.setPacketTimeout: the answer's
# bytes at 10 bits each, plus 2 x LATENCY_TIMER + 2 ms), so that they follow the configuration,
# plus LOAD_SLACK for a thread that wakes late on a loaded machine.
LOAD_SLACK = 0.5  # s: order-of-magnitude generous (a late wakeup on the shared 2-core machine is ~10-100 ms)
TRY_OVERHEAD = READ_WAIT + RETRY_PAUSE  # s per try beyond its timeout: the last serial read, the flush pause


def packet_timeout(n_bytes: int) -> float:
    """dynamixel-sdk's wait [s] for an answer of ``n_bytes`` at the calibration's baud rate."""
    return (n_bytes * 10_000.0 / CALIB.baudrate + 2.0 * LATENCY_TIMER + 2.0) / 1000.0


SINGLE_TIMEOUT = packet_timeout(11)  # one servo: a ping, a 1-byte read, a torque write (~34 ms)
SYNC_READ_TIMEOUT = packet_timeout(13 * CALIB.n_servos)  # the 27-servo sync read (~38 ms)
BROADCAST_PING_TIMEOUT = (14 * MAX_ID * 10_000.0 / CALIB.baudrate + 3.0 * MAX_ID + 16.0) / 1000.0  # ~0.81 s


def assert_bounded(elapsed: float, allowed: float) -> None:
    """``elapsed`` [s] within what the timeouts allow (``allowed`` [s]) plus :data:`LOAD_SLACK`."""
    assert elapsed < allowed + LOAD_SLACK, f"took {elapsed:.3f} s, the timeouts allow {allowed:.3f} s"


def wait_for(condition, timeout: float = 2.0) -> bool:
    """Poll ``condition()`` until true or ``timeout`` [s] passed (the servos answer from their
    own thread); returns its last value. Generous: it returns as soon as the condition holds."""
    deadline = time.monotonic() + timeout
    while not condition() and time.monotonic() < deadline:
        time.sleep(0.01)
    return condition()


def assert_tick_schedule(timing: dict, log: dict, period: float, n_ticks: int) -> None:
    """A run's deadline schedule from its tick log: exact relations, which hold whatever the load,
    then timing bounds a loaded machine keeps (each with its reason)."""
    ticks, scheduled, start, end = log["tick"], log["scheduled"], log["start"], log["end"]
    # every tick ran or was counted as skipped; deadlines are index x period; a tick starts within
    # its own period (later than that it is skipped)
    assert timing["n_ticks"] == len(ticks) and len(ticks) + timing["skipped"] == n_ticks, timing
    np.testing.assert_allclose(scheduled, ticks * period, atol=1e-9)
    late = start - scheduled
    assert (late >= -1e-9).all() and (late < period).all(), late
    # no drift: the mean period is the deadlines' spacing, up to the first and last tick's lateness
    span = timing["mean_period"] * (len(ticks) - 1)
    assert abs(span - (ticks[-1] - ticks[0]) * period) <= timing["max_jitter"] + 1e-9, timing
    # overruns are the skipped ticks plus the ticks that ended after the next deadline
    assert timing["overruns"] == timing["skipped"] + int((end > scheduled + period).sum()), timing
    # A tick typically starts < 1 ms late and its bus exchange takes a few ms; a loaded machine
    # delays some wakeups, rarely by a whole period. The medians and the 10 % share of skips
    # tolerate that; a loop that sleeps past its deadlines, or waits on a bus timeout (>= 34 ms)
    # every tick, fails them.
    assert np.median(late) < period / 10, late
    assert np.median(end - start) < period / 2, end - start
    assert timing["skipped"] <= n_ticks // 10, timing


def assert_safe(servos: ServoArray, skip=()) -> None:
    """Torque off everywhere, and every answering servo was last sent the rest pose.

    The servos run on their own thread: the broadcast torque-off the env has sent may still be on
    its way through the pseudo-terminal, so wait for it.
    """
    assert wait_for(lambda: not any(servos.torque_flags().values()))
    for i, sid in enumerate(CALIB.ids):
        if sid not in skip:
            assert servos.servos[sid].get(xl320.GOAL_POSITION) == REST_RAW[i], CALIB.describe_index(i)


# --- bus -----------------------------------------------------------------------------------------
def test_bus_verify_torque_sync_write_and_read(rig):
    servos, server = rig()
    bus = ServoBus(server.path, CALIB)
    try:
        assert bus.verify() == {int(i): 350 for i in CALIB.ids}
        bus.torque_on()
        assert all(servos.torque_flags().values())
        goals = np.arange(CALIB.n_servos) * 30 + 100
        bus.write_goals(goals)
        np.testing.assert_array_equal(bus.read_positions(), goals)
        bus.torque_off()
        assert wait_for(lambda: not any(servos.torque_flags().values()))
        assert bus.stats.retries == 0
    finally:
        bus.close()


def test_missing_servo_is_named(rig):
    _, server = rig(Faults(silent={5: None}))
    bus = ServoBus(server.path, CALIB)
    t = time.monotonic()
    try:
        with pytest.raises(MissingServoError, match=r"1 of 27 servos missing .*servo id 5 \(module \(0, 1\), leg 1\) did not answer"):
            bus.verify()
    finally:
        bus.close()
    # a broadcast ping, 3 pings of servo 5, then a quick read of every servo's control mode
    assert_bounded(time.monotonic() - t, BROADCAST_PING_TIMEOUT + 3 * (SINGLE_TIMEOUT + TRY_OVERHEAD))


def test_wrong_model_is_reported(rig):
    servos, server = rig()
    servos.servos[8].set(xl320.MODEL_NUMBER_ADDR, 1060)
    bus = ServoBus(server.path, CALIB)
    try:
        with pytest.raises(MissingServoError, match=r"servo id 8 \(module \(0, 2\), leg 1\) has model number 1060, expected 350"):
            bus.verify()
    finally:
        bus.close()


def test_silent_bus_fails_in_bounded_time(rig):
    _, server = rig(Faults(silent={int(i): None for i in CALIB.ids}))
    bus = ServoBus(server.path, CALIB, retries=1)
    t = time.monotonic()
    try:
        with pytest.raises(MissingServoError, match="no servo answered a ping .* check the power supply"):
            bus.verify()
    finally:
        bus.close()
    assert_bounded(time.monotonic() - t, 2 * (BROADCAST_PING_TIMEOUT + TRY_OVERHEAD))  # retries=1: two pings


def test_unopenable_port_is_named():
    with pytest.raises(BusError, match="cannot open servo port '/dev/does-not-exist'"):
        ServoBus("/dev/does-not-exist", CALIB)


@pytest.mark.parametrize("faults, error, message", [
    (Faults(silent={7: 0.0}), BusError, r"servo id 7 \(module \(0, 2\), leg 0\): There is no status packet"),
    (Faults(corrupt={4: 0.05}), BusError, r"servo id 4 \(module \(0, 1\), leg 0\): Incorrect status packet"),
    (Faults(hardware_error={10: (0x01, 0.0)}), ServoHardwareError,
     r"servo id 10 \(module \(1, 0\), leg 0\) reports a hardware error: overload \(Hardware Error Status 0x01\)"),
    (Faults(hardware_error={27: (0x06, 0.0)}), ServoHardwareError,
     r"servo id 27 \(module \(2, 2\), leg 2\) reports a hardware error: overheating, input voltage"),
])
def test_read_faults_end_in_named_errors_in_bounded_time(rig, faults, error, message):
    _, server = rig(faults)
    bus = ServoBus(server.path, CALIB)
    try:
        bus.torque_on()
        bus.write_goals(REST_RAW)
        time.sleep(0.1)
        t = time.monotonic()
        with pytest.raises(error, match=message) as caught:
            bus.read_positions()
        # at most 3 tries of the sync read, then (hardware error) a read of that servo's status
        assert_bounded(time.monotonic() - t, 3 * (SYNC_READ_TIMEOUT + TRY_OVERHEAD) + SINGLE_TIMEOUT)
    finally:
        bus.close()
    if error is ServoHardwareError:
        assert caught.value.servo_id in (10, 27) and caught.value.leg == (caught.value.servo_id - 1) % 3


SERVO_12 = "servo id 12 (module (1, 0), leg 2)"


def test_occasional_corruption_is_retried(rig):
    servos, server = rig(Faults(corrupt={12: 0.05}, corrupt_probability=0.3))
    bus = ServoBus(server.path, CALIB, retries=5)  # 0.3 ** 6: a read that fails every try is very unlikely
    try:
        bus.torque_on()
        time.sleep(0.1)
        for k in range(20):
            goals = REST_RAW + k
            bus.write_goals(goals)
            np.testing.assert_array_equal(bus.read_positions(), goals)
        # each corrupted status packet costs one retry, named after its servo; a timeout on a loaded
        # machine may add retries of its own, under its own cause
        causes = bus.stats.retry_causes
        assert causes[f"{SERVO_12}: sync read of present positions: Incorrect status packet!"] == servos.corrupted_out > 0
        assert sum(causes.values()) == bus.stats.retries
    finally:
        bus.close()


def test_every_exchange_retries_then_names_the_port_and_the_servo(rig):
    """Torque enable goes through the same retry loop as the sync read: its retries are counted
    with their cause and the last failure names the exchange, the port and the servo."""
    servos, server = rig(Faults(corrupt={12: 0.0}))  # corrupt from its torque-on
    bus = ServoBus(server.path, CALIB, retries=2)
    try:
        with pytest.raises(BusError, match=rf"torque enable on '{server.path}' failed after 3 tries: "
                                           rf"{re.escape(SERVO_12)}: Incorrect status packet"):
            bus.torque_on()
        assert bus.stats.retries == 2
        assert bus.stats.retry_causes == {f"{SERVO_12}: torque enable: Incorrect status packet!": 2}
    finally:
        bus.close()


class SerialFailure:
    """Replaces one method of the bus's serial port (a ``serial.Serial``) by one that raises ``error``."""

    def __init__(self, bus: ServoBus, method: str, error: BaseException, times: int = 1_000_000):
        self.original, self.error, self.times = getattr(bus.port.ser, method), error, times
        setattr(bus.port.ser, method, self)

    def __call__(self, *args, **kwargs):
        if self.times > 0:
            self.times -= 1
            raise self.error
        return self.original(*args, **kwargs)


@pytest.mark.parametrize("error", [serial.SerialException("device reports readiness to read but returned no data"),
                                   OSError(5, "Input/output error"), termios.error(5, "Input/output error")])
def test_every_bus_primitive_raises_bus_error_whatever_the_serial_port_raises(rig, error):
    _, server = rig()
    bus = ServoBus(server.path, CALIB)
    port = re.escape(repr(server.path))
    text = re.escape(str(error))
    try:
        SerialFailure(bus, "read", error)
        with pytest.raises(BusError, match=rf"sync read of present positions on {port} failed: .*{text}"):
            bus.read_positions()
        with pytest.raises(BusError, match=rf"torque enable on {port} failed: servo id 1 \(module \(0, 0\), leg 0\): "
                                           rf"the serial port raised .*{text}"):
            bus.torque_on()
        SerialFailure(bus, "write", error)
        with pytest.raises(BusError, match=rf"sync write of goal positions on {port} failed: .*{text}"):
            bus.write_goals(REST_RAW)
        with pytest.raises(BusError, match=rf"broadcast torque off on {port} failed: .*{text}"):
            bus.torque_off()
    finally:
        bus.close()


def test_a_failed_exchange_leaves_the_port_usable(rig):
    """The SDK marks the port in use for the length of an exchange; an exception inside one
    (a serial error, Ctrl-C) must not leave that mark, or the rest pose and the torque-off that
    follow would be refused ("Port is in use!") and the servos stay powered. Nor may the cut
    exchange's late answer be read as the next one's."""
    servos, server = rig()
    bus = ServoBus(server.path, CALIB)
    try:
        bus.torque_on()
        SerialFailure(bus, "read", KeyboardInterrupt(), times=1)
        servos.lock.acquire()  # the servos answer late: 5 ms on, well within the SDK's ~38 ms timeout
        threading.Timer(0.005, servos.lock.release).start()
        with pytest.raises(KeyboardInterrupt):
            bus.read_positions()  # cut short at its first read; its answer (positions 0) is on its way
        bus.write_goals(REST_RAW)
        np.testing.assert_array_equal(bus.read_positions(), REST_RAW)
        bus.torque_off()
        assert_safe(servos)
    finally:
        bus.close()


# --- env: interface equal to OriPixel-v0 ---------------------------------------------------------
def test_spaces_and_info_keys_equal_oripixel_v0(real_env):
    env, _, _ = real_env(record_trajectory=True, duration=0.5)
    sim = OriPixelEnv(**{**ENV_KW, "duration": 0.5, "record_trajectory": True})
    try:
        assert env.action_space == sim.action_space
        assert env.observation_space == sim.observation_space
        obs, info = env.reset(seed=0)
        sim_obs, sim_info = sim.reset(seed=0)
        assert set(info) == set(sim_info)
        assert obs.shape == sim_obs.shape and obs.dtype == sim_obs.dtype and env.observation_space.contains(obs)
        np.testing.assert_allclose(obs[:4], sim_obs[:4])  # object size and mass
        np.testing.assert_allclose(obs[4:6], (0.12, 0.12))  # measured start
        assert info["start_xy"] == pytest.approx((0.12, 0.12)) and info["object"] == sim_info["object"]
        with pytest.raises(ValueError, match=r"takes no reset options .*got \['start_xy'\]"):
            env.reset(options={"start_xy": (0.1, 0.1)})  # the hardware cannot place the object
        for action in (PARAMS, INFEASIBLE):
            if action is INFEASIBLE:
                env.reset()
            obs, reward, terminated, truncated, info = env.step(action)
            _, sim_reward, _, _, sim_info = sim.step(action)
            assert (terminated, truncated) == (True, False)
            assert set(info) - {HARDWARE_INFO_KEY} == set(sim_info), action
            assert list(info)[:-1] == list(sim_info) and list(info)[-1] == HARDWARE_INFO_KEY
            assert info["feasible"] == sim_info["feasible"]
            assert info["context"]["start_xy"] == pytest.approx((0.12, 0.12))  # measured, not nominal
            assert set(info["reward_terms"]) == set(sim_info["reward_terms"])
            assert reward == pytest.approx(-info["J"])
            if info["feasible"]:
                assert set(info["trajectory"]) == set(sim_info["trajectory"])
                timing = info[HARDWARE_INFO_KEY]["timing"]  # 10 ticks in 0.5 s, less any skipped
                assert info["trajectory"]["active"].shape == (timing["n_ticks"], ROWS * COLS)
                assert timing["n_ticks"] + timing["skipped"] == 10
            else:
                assert reward == -1.0 and info[HARDWARE_INFO_KEY]["timing"] == {}
    finally:
        sim.close()


def test_episode_tick_log_and_log_file(real_env, tmp_path):
    env, servos, _ = real_env(log_dir=tmp_path)
    env.reset()
    _, reward, _, _, info = env.step(PARAMS)
    hw = info[HARDWARE_INFO_KEY]
    timing, log = hw["timing"], hw["log"]
    assert_tick_schedule(timing, log, PERIOD, n_ticks=20)
    np.testing.assert_array_equal(log["present_raw"], log["commanded_raw"])  # ideal servos
    np.testing.assert_allclose(log["present_theta"], np.clip(log["commanded_theta"], *C.SERVO_CTRL_RANGE), atol=0.01)
    assert log["commanded_raw"].shape == (timing["n_ticks"], CALIB.n_servos)
    # each tick used the latest pose: never older than the stale limit (else it would have
    # raised), and at 100 Hz typically < 10 ms old (the median tolerates a late publisher)
    assert (log["pose_age"] <= DEFAULT_STALE_AFTER).all() and np.median(log["pose_age"]) < 2 * PUBLISH_PERIOD
    # the object (static here) over the centre module: it and its neighbours are active
    assert info["mean_active_modules"] == log["active"].sum(axis=1).mean() > 0
    assert info["v"] == pytest.approx(0.0, abs=1e-9) and reward == pytest.approx(0.0, abs=1e-9)
    saved = np.load(hw["log_file"])
    np.testing.assert_array_equal(saved["commanded_raw"], log["commanded_raw"])
    assert saved["timing_n_ticks"] == timing["n_ticks"] and saved["stream_pos"].shape[1] == 3


def test_bus_retry_causes_reach_info(real_env):
    env, servos, _ = real_env(Faults(corrupt={12: 0.0}, corrupt_probability=0.3), bus_retries=5, duration=0.5)
    env.reset()
    hw = env.step(PARAMS)[-1][HARDWARE_INFO_KEY]
    causes = hw["bus_retry_causes"]
    assert causes[f"{SERVO_12}: sync read of present positions: Incorrect status packet!"] > 0
    assert sum(causes.values()) == hw["bus_retries"]


def test_impossible_poses_and_garbage_never_reach_the_reward(real_env):
    """Poses 5 m off the surface interleaved at 100 Hz, and a datagram that makes json.loads raise
    RecursionError: the episode scores the real (static) pose, and the stream keeps working."""
    impossible = {"pos": [0.12, 5.0, 0.1], "quat": [1.0, 0.0, 0.0, 0.0]}
    env, _, _ = real_env(messages=[START_POSE, impossible, START_POSE, b"[" * 60_000], record_trajectory=True)
    env.reset()
    _, reward, _, _, info = env.step(PARAMS)
    traj, hw = info["trajectory"], info[HARDWARE_INFO_KEY]
    np.testing.assert_allclose(traj["pos"], np.tile(START_POSE["pos"], (len(traj["pos"]), 1)))
    assert reward == pytest.approx(0.0, abs=1e-9) and info["v"] == pytest.approx(0.0, abs=1e-9)
    assert hw["pose_rejected"] > len(traj["t"]) / 2  # half the messages, during the reset too
    env.reset()  # the receiver is alive: the next episode starts


def test_a_pose_source_given_to_the_env_gets_its_gate_unless_it_has_one(rig):
    _, server = rig()
    own = PoseGate((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
    for gate, expected in ((None, PoseGate.for_surface(ROWS, COLS, C.GRID_PITCH, 0.01)), (own, own)):
        source = UdpPoseSource("127.0.0.1", 0, gate=gate)
        env = OriPixelRealEnv(port=server.path, pose_source=source, **{**ENV_KW, "rest_time": 0.0})
        try:
            assert env.poses is source and source.gate == expected  # object ii is 10 mm thick
        finally:
            env.close()


def test_invalid_action_and_step_without_reset(real_env):
    env, servos, _ = real_env()
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(PARAMS)
    env.reset()
    packets = servos.packets_in
    bad = PARAMS.copy()
    bad[2] = 5.0
    with pytest.raises(ValueError, match=r"parameter f = 5.0 Hz is outside its valid range"):
        env.step(bad)
    assert servos.packets_in == packets  # nothing was sent


# --- env: safety -----------------------------------------------------------------------------------
@pytest.mark.parametrize("faults, error, message", [
    (Faults(hardware_error={14: (0x01, 0.5)}), ServoHardwareError, r"servo id 14 \(module \(1, 1\), leg 1\) .*overload"),
    (Faults(silent={20: 0.5}), BusError, r"servo id 20 \(module \(2, 0\), leg 1\): There is no status packet"),
    (Faults(corrupt={3: 0.5}), BusError, r"servo id 3 \(module \(0, 0\), leg 2\): Incorrect status packet"),
])
def test_fault_mid_episode_stops_with_torque_off(real_env, faults, error, message):
    rest_time = 0.2
    env, servos, _ = real_env(faults, rest_time=rest_time)
    env.reset()
    with pytest.raises(error, match=message):
        env.step(PARAMS)
    log = env.loop.log
    assert len(log.ticks) < 20  # the fault (0.5 s after torque-on, during the episode) stopped it
    # from the last good tick: the failing tick's deadline, its sync-read tries (and the faulty
    # servo's status read), then the rest pose, held for the whole rest_time
    after_last_tick = time.monotonic() - (log.t0 + log.ticks[-1].end)
    assert after_last_tick >= rest_time
    assert_bounded(after_last_tick, PERIOD + 3 * (SYNC_READ_TIMEOUT + TRY_OVERHEAD) + SINGLE_TIMEOUT + rest_time)
    assert_safe(servos, skip=set(faults.hardware_error))  # the faulty servo shut down at its last goal


def test_robot_gone_mid_episode_ends_in_a_bus_error_with_the_port(rig):
    """The virtual robot's pseudo-terminal closes mid-episode, as when its process is killed:
    pyserial raises SerialException / termios.error, the env a BusError naming the port."""
    _, server = rig()
    publisher = PosePublisher()
    env = OriPixelRealEnv(port=server.path, pose_source=publisher.url, **{**ENV_KW, "rest_time": 0.1})
    try:
        env.reset()
        threading.Timer(0.3, server.close).start()
        with pytest.raises(BusError, match=rf"on {re.escape(repr(server.path))} failed: the serial port raised "
                                               r"(serial\.serialutil\.SerialException|OSError|termios\.error)"):
            env.step(PARAMS)
    finally:
        env.close()
        publisher.stop()


def test_stale_pose_stream_stops_the_episode(real_env):
    stale_after = 0.15
    env, servos, publisher = real_env(stale_after=stale_after, rest_time=0.1, duration=2.0)
    env.reset()
    threading.Timer(0.2, publisher.stop).start()
    with pytest.raises(PoseStreamError, match=r"is stale: last pose (\d+\.\d+) s ago \(limit 0\.150 s\)") as caught:
        env.step(PARAMS)
    age = float(re.search(r"last pose (\d+\.\d+) s ago", str(caught.value)).group(1))
    # Caught at the first tick after the limit: ticks start within a period of their deadlines, so
    # within 2 periods (more if ticks were skipped); LOAD_SLACK for a late thread. Caught only at
    # the episode's end, the age would be ~1.8 s.
    assert stale_after < age < stale_after + (2 + env.loop.log.skipped) * PERIOD + LOAD_SLACK
    assert len(env.loop.log.ticks) < 40
    assert_safe(servos)


def test_reset_waits_for_the_object_then_fails_safe(real_env):
    env, servos, publisher = real_env(pose_timeout=0.3, rest_time=0.1)
    publisher.stop()
    time.sleep(0.3)
    with pytest.raises(PoseStreamError, match=r"waited 0\.3 s for the object to be seen"):
        env.reset()
    assert_safe(servos)


def test_keyboard_interrupt_goes_to_rest_and_torque_off(real_env):
    env, servos, _ = real_env(rest_time=0.2)
    env.reset()
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)  # a background job starts with it ignored
    try:
        timer = threading.Timer(0.3, _thread.interrupt_main)
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            env.step(PARAMS)
        timer.join()
    finally:
        signal.signal(signal.SIGINT, previous)
    assert_safe(servos)


def test_close_rest_pose_torque_off_port_closed(real_env):
    env, servos, _ = real_env(rest_time=0.1)
    env.reset()
    env.step(PARAMS)
    assert all(servos.torque_flags().values())
    env.close()
    assert_safe(servos)
    assert not env.bus.port.is_open
    env.close()  # idempotent
    with pytest.raises(RuntimeError, match="closed"):
        env.reset()
