"""Calibration file and angle conversions; pose sources and stale-stream detection."""

from __future__ import annotations

import json
import math
import socket
import sys
import time

import numpy as np
import pytest

from oripixel_gym.core import constants as C
from oripixel_gym.core.geometry import module_index
from oripixel_gym.core.kinematics import servo_calibration_deg
from oripixel_gym.real.calibration import (
    DEFAULT_CALIBRATION_PATH,
    Calibration,
    PoseTransform,
    resolve_calibration,
    servo_index,
    servo_place,
)
from oripixel_gym.real.errors import PoseStreamError
from oripixel_gym.real.pose import PoseGate, PoseSample, UdpPoseSource, make_pose_source
from oripixel_gym.real.xl320 import DEG_PER_UNIT, describe_hardware_error


# --- calibration ---------------------------------------------------------------------------------
def test_default_file_is_the_documented_default():
    calib = Calibration.load(DEFAULT_CALIBRATION_PATH)
    default = Calibration.default()
    assert (calib.rows, calib.cols, calib.n_servos) == (5, 5, 75)
    np.testing.assert_array_equal(calib.ids, np.arange(1, 76))
    np.testing.assert_array_equal(calib.ids, default.ids)
    np.testing.assert_array_equal(calib.zero, default.zero)
    np.testing.assert_array_equal(calib.direction, default.direction)
    # controller index 3 k + leg, k = rows * ix + iy
    assert calib.describe_index(3 * (5 * 1 + 3) + 2) == "servo id 27 (module (1, 3), leg 2)"
    assert calib.describe_id(99) == "servo id 99 (not in the calibration)"


def test_angle_conversions():
    calib = Calibration.default(2, 2)
    theta = np.linspace(*C.SERVO_CTRL_RANGE, 12)
    raw = calib.theta_to_raw(theta)
    np.testing.assert_allclose(raw, 512.0 + servo_calibration_deg(theta) / DEG_PER_UNIT)
    np.testing.assert_allclose(calib.raw_to_theta(raw), theta, atol=1e-12)
    # 45 deg IK -> 33 deg servo map angle -> 512 + 33 / (300/1023)
    assert calib.command(np.full(12, math.radians(45)))[0][0] == round(512 + 33 / DEG_PER_UNIT)


def test_command_clamps_to_the_servo_range_and_reports_it():
    calib = Calibration.default(1, 1)
    raw, clamped = calib.command(np.array([-1.0, 0.8, np.nan]))
    lo_raw, hi_raw = np.rint(calib.theta_to_raw(np.array(C.SERVO_CTRL_RANGE)[:, None]))[:, 0]
    assert raw[0] == lo_raw and clamped.tolist() == [True, False, True]
    assert raw[2] == round(float(calib.theta_to_raw(np.array([C.RETRACTED_LEG_ANGLE]))[0]))
    raw, clamped = calib.command(np.array([5.0, 5.0, 5.0]))
    assert (raw == hi_raw).all() and clamped.all() and raw.dtype == np.int64


def test_reversed_direction_and_offsets_round_trip(tmp_path):
    spec = Calibration.default(1, 2).to_dict()
    spec["servos"][4].update(id=40, zero=900.0, direction=-1)
    path = tmp_path / "calib.json"
    path.write_text(json.dumps(spec))
    calib = Calibration.load(path)
    assert calib.ids[4] == 40 and calib.direction[4] == -1
    theta = np.full(6, 0.9)
    raw, _ = calib.command(theta)
    assert raw[4] < 900 < 1023 and raw[0] > 512
    np.testing.assert_allclose(calib.raw_to_theta(raw), theta, atol=0.01)
    calib.save(tmp_path / "again.json")
    assert Calibration.load(tmp_path / "again.json").to_dict() == calib.to_dict()


@pytest.mark.parametrize("edit, message", [
    (lambda s: s["servos"][3].update(id=1), r"servo id 1 is assigned twice: module \(0, 0\), leg 0, module \(0, 1\), leg 0"),
    (lambda s: s["servos"].pop(5), r"no servo for module \(0, 1\), leg 2"),
    (lambda s: s["servos"][2].update(zero=900.0), r"servo id 3 \(module \(0, 0\), leg 2\): the leg range .* check its zero"),
    (lambda s: s["servos"][1].update(direction=0), r"servo id 2 \(module \(0, 0\), leg 1\): direction must be"),
    (lambda s: s.update(format="v0"), r"format must be"),
    (lambda s: s.update(baudrate=12345), r"baudrate must be one of"),
    # non-finite values, non-integers and wrong types: refused, naming the field (never truncated)
    (lambda s: s["pose_transform"].update(yaw=float("nan")), r"pose_transform yaw must be a finite angle \[rad\], got nan"),
    (lambda s: s["pose_transform"].update(translation=[0.0, float("inf"), 0.0]),
     r"pose_transform translation must be three finite lengths \(x, y, z\) \[m\], got \(0.0, inf, 0.0\)"),
    (lambda s: s["pose_transform"].update(translation=[0.0, 0.0]), r"pose_transform translation must be three"),
    (lambda s: s["servos"][1].update(direction=1.5), r"servo id 2 \(module \(0, 0\), leg 1\): direction must be \+1 or -1, got 1.5"),
    (lambda s: s["servos"][0].update(id=1.7), r"module \(0, 0\), leg 0: id must be an integer in \[0, 252\], got 1.7"),
    (lambda s: s["servos"][0].update(id=300), r"module \(0, 0\), leg 0: id must be an integer in \[0, 252\], got 300"),
    (lambda s: s["servos"][0].update(id=True), r"module \(0, 0\), leg 0: id must be a number, got True"),
    (lambda s: s["servos"][4].update(zero=float("nan")), r"servo id 5 \(module \(0, 1\), leg 1\): zero must be a finite raw"),
    (lambda s: s["servos"][4].update(module=[0.5, 0]), r"servos\[4\]: module must be an integer, got 0.5"),
    (lambda s: s["servos"][4].pop("zero"), r"servos\[4\]: 'zero' is missing"),
    (lambda s: s["servos"].append([0, 0]), r"servos\[6\] must be an object"),
    (lambda s: s.update(rows="2"), r"rows must be an integer in \[1, 50\], got '2'"),
    (lambda s: s.update(servos={}), r"servos must be a list"),
    (lambda s: [s], r"bad.json: a calibration file holds one JSON object .* got a list"),
])
def test_invalid_calibration_names_the_servo(tmp_path, edit, message):
    spec = Calibration.default(2, 1).to_dict()
    edited = edit(spec)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(spec if not isinstance(edited, list) else edited))
    with pytest.raises(ValueError, match=message):
        Calibration.load(path)


def test_calibration_arrays_are_checked_as_files_are():
    calib = Calibration.default(1, 1)
    with pytest.raises(ValueError, match=r"module \(0, 0\), leg 2: id must be an integer in \[0, 252\], got 3.5"):
        Calibration(1, 1, np.array([1.0, 2.0, 3.5]), calib.zero, calib.direction)
    with pytest.raises(ValueError, match="pose_transform yaw must be a finite angle"):
        PoseTransform((0.0, 0.0, 0.0), float("inf"))
    again = Calibration(1, 1, np.array([1.0, 2.0, 3.0]), calib.zero, np.array([1.0, -1.0, 1.0]))
    assert again.ids.dtype == again.direction.dtype == np.int64


def test_resolve_calibration_checks_the_grid(tmp_path):
    assert resolve_calibration(None, 3, 3).n_servos == 27
    assert resolve_calibration(None, 5, 5).n_servos == 75
    with pytest.raises(ValueError, match="calibration is for a 5 x 5 surface, the env has 3 x 3"):
        resolve_calibration(DEFAULT_CALIBRATION_PATH, 3, 3)
    with pytest.raises(ValueError, match="cannot read calibration file"):
        resolve_calibration(tmp_path / "missing.json", 5, 5)


def test_pose_transform():
    transform = PoseTransform((0.1, -0.2, 0.0), math.pi / 2)
    pos, quat = transform.apply(np.array([1.0, 0.0, 0.5]), np.array([1.0, 0.0, 0.0, 0.0]))
    np.testing.assert_allclose(pos, [0.1, 0.8, 0.5], atol=1e-12)
    np.testing.assert_allclose(quat, [math.cos(math.pi / 4), 0, 0, math.sin(math.pi / 4)], atol=1e-12)


def rotation_matrix(quat) -> np.ndarray:
    """Rotation matrix of a unit quaternion (w, x, y, z), written out independently of geometry.py."""
    w, x, y, z = quat
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def test_pose_transform_turns_a_tilted_pose_about_the_surface_z():
    """The mocap orientation is turned by the yaw *after* it (R = Rz(yaw) R(q)): with a tilted
    object, the other order of the product gives a different orientation."""
    yaw, tilt = 0.7, 0.3
    transform = PoseTransform((0.05, 0.02, -0.01), yaw)
    quat = np.array([math.cos(tilt / 2), math.sin(tilt / 2), 0.0, 0.0])  # rolled about x
    pos, out = transform.apply(np.array([0.2, 0.1, 0.3]), quat)
    rz = rotation_matrix([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
    np.testing.assert_allclose(rotation_matrix(out), rz @ rotation_matrix(quat), atol=1e-12)
    np.testing.assert_allclose(pos, rz @ [0.2, 0.1, 0.3] + [0.05, 0.02, -0.01], atol=1e-12)


def test_servo_index_rule_on_a_non_square_grid(tmp_path):
    """Controller index 3 k + leg with geometry's module index k = rows * ix + iy; a 2 x 3 grid
    (rows != cols) tells rows from cols apart."""
    rows, cols = 2, 3
    places = [((ix, iy), leg) for ix in range(cols) for iy in range(rows) for leg in range(3)]
    assert [servo_index(ix, iy, leg, rows) for (ix, iy), leg in places] == list(range(3 * rows * cols))
    assert all(servo_place(servo_index(ix, iy, leg, rows), rows) == ((ix, iy), leg) for (ix, iy), leg in places)
    assert servo_index(2, 1, 2, rows) == 3 * module_index(2, 1, rows) + 2 == 17
    spec = Calibration.default(rows, cols).to_dict()
    assert spec["servos"][17] == {"module": [2, 1], "leg": 2, "id": 18, "zero": 512.0, "direction": 1}
    spec["servos"][17]["id"] = 99
    spec["servos"].reverse()  # the file's order does not matter, the module and leg do
    path = tmp_path / "calib.json"
    path.write_text(json.dumps(spec))
    calib = Calibration.load(path)
    assert calib.describe_index(17) == "servo id 99 (module (2, 1), leg 2)" and calib.describe_id(99) == calib.describe_index(17)
    spec["servos"] = [s for s in spec["servos"] if s["module"] != [2, 0]]
    path.write_text(json.dumps(spec))
    with pytest.raises(ValueError, match=r"no servo for module \(2, 0\), leg 0 \(3 missing\)"):
        Calibration.load(path)


def test_hardware_error_names():
    assert describe_hardware_error(0x01) == "overload"
    assert describe_hardware_error(0x06) == "overheating, input voltage"
    assert describe_hardware_error(0x10) == "unknown bits 0x10"


# --- pose sources --------------------------------------------------------------------------------
def send(address, message) -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.sendto(message if isinstance(message, bytes) else json.dumps(message).encode(), address)


def test_udp_source_receives_transforms_and_detects_stale():
    source = UdpPoseSource("127.0.0.1", 0, stale_after=0.15, transform=PoseTransform((1.0, 0.0, 0.0), 0.0))
    try:
        with pytest.raises(PoseStreamError, match="no pose received from udp://127.0.0.1"):
            source.latest()
        t0 = time.monotonic()
        send(source.address, {"pos": [0.1, 0.2, 0.3], "quat": [2.0, 0.0, 0.0, 0.0], "t": 1.0})
        sample = source.wait_fresh(2.0, since=t0)
        np.testing.assert_allclose(sample.pos, [1.1, 0.2, 0.3])
        np.testing.assert_allclose(sample.quat, [1.0, 0.0, 0.0, 0.0])
        assert source.latest() is sample and source.between(t0, time.monotonic()) == [sample]
        time.sleep(0.25)
        with pytest.raises(PoseStreamError, match=r"is stale: last pose 0\.\d+ s ago \(limit 0\.150 s\)"):
            source.latest()
    finally:
        source.close()


def test_udp_source_counts_malformed_messages_and_reports_them():
    source = UdpPoseSource("127.0.0.1", 0, stale_after=0.1)
    try:
        send(source.address, b"not json")
        send(source.address, {"pos": [0.0, 0.0], "quat": [1, 0, 0, 0]})
        send(source.address, {"pos": [0.0, 0.0, float("nan")], "quat": [1, 0, 0, 0]})
        with pytest.raises(PoseStreamError, match=r"waited 0\.3 s .*3 rejected message\(s\)"):
            source.wait_fresh(0.3)
        assert source.rejected == 3
    finally:
        source.close()


GOOD_POSE = {"pos": [0.12, 0.12, 0.09], "quat": [1.0, 0.0, 0.0, 0.0]}
NETWORK_GARBAGE = [
    b"[" * 60_000,  # json.loads raises RecursionError, not ValueError
    b"{" * 60_000, b"", b"\xff\xfe\x00", b"[]", b"null", b'"pos"', b"a" * 65_000,
    b'{"pos": {"x": 1}, "quat": [1, 0, 0, 0]}', b'{"pos": [1, 2, 3], "quat": "abcd"}',
    b'{"pos": [1e999, 0, 0], "quat": [1, 0, 0, 0]}', b'{"pos": [0, 0, 0], "quat": [0, 0, 0, 0]}',
    b'{"pos": [0, 0, 0, 0], "quat": [1, 0, 0, 0]}', b'{"quat": [1, 0, 0, 0]}',
    b"[" * 60_000,
]


def test_udp_receiver_survives_anything_the_network_sends():
    source = UdpPoseSource("127.0.0.1", 0, stale_after=0.15)
    try:
        for count, message in enumerate(NETWORK_GARBAGE, start=1):
            send(source.address, message)
            deadline = time.monotonic() + 2.0  # one at a time: a burst of 60 kB datagrams overflows the socket buffer
            while source.rejected < count and time.monotonic() < deadline:
                time.sleep(0.002)
            assert source.rejected == count, (message[:20], source.last_rejection)
        t0 = time.monotonic()
        send(source.address, GOOD_POSE)
        np.testing.assert_allclose(source.wait_fresh(2.0, since=t0).pos, GOOD_POSE["pos"])  # still receiving
        assert source.rejected == len(NETWORK_GARBAGE)
        assert source.last_rejection.startswith("RecursionError: maximum recursion depth exceeded")
        time.sleep(0.2)
        with pytest.raises(PoseStreamError, match=rf"is stale: .*; {len(NETWORK_GARBAGE)} rejected message\(s\), "
                                                  r"last: RecursionError"):
            source.latest()  # the cause is in the error
    finally:
        source.close()


def test_pose_gate_bounds_the_workspace_and_the_speed():
    gate = PoseGate.for_surface(3, 3, 0.12, object_height=0.01)
    np.testing.assert_allclose(gate.low, (-0.15, -0.15, -0.1))  # plates 50 mm past the end centres, 0.1 m margin
    np.testing.assert_allclose(gate.high, (0.39, 0.39, 0.04 + 0.06 + 0.004 + 0.01 + 0.1))
    last = PoseSample(10.0, np.array([0.12, 0.12, 0.09]), np.array([1.0, 0.0, 0.0, 0.0]))
    assert gate.problem(np.array([0.12, 5.0, 0.1]), 10.01, last) == \
        "pose outside the surface's workspace: y = 5.000 m not in [-0.150, 0.390]"
    assert "z = -0.500 m not in [-0.100, 0.214]" in gate.problem(np.array([0.1, 0.1, -0.5]), 10.01, None)
    assert gate.problem(np.array([0.30, 0.12, 0.09]), 10.01, last) == \
        "pose jumped 0.180 m in 0.010 s since the last accepted one (at most 0.020 m: 1 m/s + 0.01 m)"
    assert gate.problem(np.array([0.30, 0.12, 0.09]), 10.5, last) is None  # 0.18 m in 0.5 s is possible
    assert gate.problem(np.array([0.125, 0.12, 0.09]), 10.0, last) is None  # mocap noise, same instant
    assert gate.problem(np.array([0.12, 0.12, 0.09]), 10.0, None) is None
    with pytest.raises(ValueError, match="low < high"):
        PoseGate((0.0, 0.0, 0.0), (0.0, 1.0, 1.0))
    with pytest.raises(ValueError, match=r"max_speed must be a positive speed \[m/s\], got 0"):
        PoseGate((0.0, 0.0, 0.0), (1.0, 1.0, 1.0), max_speed=0)


def test_udp_source_rejects_impossible_poses_interleaved_with_real_ones():
    gate = PoseGate.for_surface(3, 3, 0.12, object_height=0.01)
    source = UdpPoseSource("127.0.0.1", 0, stale_after=0.5, gate=gate)
    outside = {"pos": [0.12, 5.0, 0.1], "quat": [1, 0, 0, 0]}
    ghost = {"pos": [0.30, 0.12, 0.09], "quat": [1, 0, 0, 0]}  # over the surface, but 0.18 m away
    try:
        t0 = time.monotonic()
        send(source.address, GOOD_POSE)
        source.wait_fresh(2.0, since=t0)
        for _ in range(20):
            for message in (outside, GOOD_POSE, ghost):
                send(source.address, message)
        last = {"pos": [0.125, 0.12, 0.09], "quat": [1, 0, 0, 0]}  # 5 mm on: within the noise allowance
        send(source.address, last)
        deadline = time.monotonic() + 2.0  # until the receiver is through the burst
        while source.latest().pos[0] != 0.125 and time.monotonic() < deadline:
            time.sleep(0.002)
        accepted = source.between(t0, time.monotonic())
        assert len(accepted) == 22 and all(np.allclose(s.pos, GOOD_POSE["pos"]) for s in accepted[:-1])
        assert source.rejected == 40 and source.last_rejection.startswith("pose jumped 0.180 m")
    finally:
        source.close()


def test_make_pose_source_urls():
    with pytest.raises(ValueError, match="pose_source must be"):
        make_pose_source("tcp://localhost:1")
    with pytest.raises(ValueError, match="pose_source must be"):
        make_pose_source("vicon://host")
    source = make_pose_source("udp://127.0.0.1:0")
    try:
        assert source.name.startswith("udp://127.0.0.1:")
    finally:
        source.close()
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as busy:
        busy.bind(("127.0.0.1", 0))
        with pytest.raises(PoseStreamError, match="cannot listen for poses"):
            make_pose_source(f"udp://127.0.0.1:{busy.getsockname()[1]}")


# --- Vicon: the same whether pyvicon-datastream is installed or not ----------------------------------
def test_vicon_source_without_the_package_names_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "pyvicon_datastream", None)  # as if absent: its import fails
    with pytest.raises(PoseStreamError, match=r"needs the optional package pyvicon-datastream: "
                                              r"pip install 'oripixel-gym\[vicon\]'"):
        make_pose_source("vicon://127.0.0.1/plate")


class FakeVicon:
    """What ViconPoseSource uses of pyvicon_datastream: frames of one subject, scripted."""

    class Result:
        Success, Failure = "success", "failure"

    class StreamMode:
        ServerPush = "push"

    frames: list = []  # per get_frame: (pos [mm], quat), None (occluded) or an exception to raise

    class PyViconDatastream:
        def connect(self, address):
            return FakeVicon.Result.Success

        def enable_segment_data(self):
            pass

        def set_stream_mode(self, mode):
            pass

        def get_frame(self):
            if not FakeVicon.frames:
                time.sleep(0.005)
                return FakeVicon.Result.Failure
            self.frame = FakeVicon.frames.pop(0)
            if isinstance(self.frame, Exception):
                raise self.frame
            return FakeVicon.Result.Success

        def get_segment_global_translation(self, subject, segment):
            return None if self.frame is None else self.frame[0]

        def get_segment_global_quaternion(self, subject, segment):
            return None if self.frame is None else self.frame[1]

        def disconnect(self):
            pass


def test_vicon_source_converts_millimetres_and_survives_sdk_errors(monkeypatch):
    monkeypatch.setitem(sys.modules, "pyvicon_datastream", FakeVicon)
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as server:  # the reachability check connects here
        server.bind(("127.0.0.1", 0))
        server.listen()
        FakeVicon.frames = [RuntimeError("SDK hiccup"), None, ([120.0, 240.0, 90.0], [1.0, 0.0, 0.0, 0.0])]
        t0 = time.monotonic()
        source = make_pose_source(f"vicon://127.0.0.1:{server.getsockname()[1]}/plate")
        try:
            sample = source.wait_fresh(2.0, since=t0)
            np.testing.assert_allclose(sample.pos, [0.12, 0.24, 0.09])
            assert source.rejected == 1 and source.last_rejection == "receiving failed: RuntimeError: SDK hiccup"
            assert source.name == f"vicon://127.0.0.1:{server.getsockname()[1]}/plate"
        finally:
            source.close()


def test_vicon_source_checks_the_server_first(monkeypatch):
    monkeypatch.setitem(sys.modules, "pyvicon_datastream", FakeVicon)  # installed or not
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]  # nothing listens there once closed
    with pytest.raises(PoseStreamError, match=rf"Vicon DataStream 127.0.0.1:{port} unreachable"):
        make_pose_source(f"vicon://127.0.0.1:{port}/plate")
