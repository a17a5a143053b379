"""Object pose sources behind one small interface, with stale-stream detection.

A source runs a receiver thread and keeps a time-stamped history of poses in the surface frame
(position [m], quaternion (w, x, y, z)). :meth:`PoseSource.latest` raises
:class:`~.errors.PoseStreamError` when no pose arrived for ``stale_after`` seconds. Poses that
cannot be the object's (outside the surface's workspace, or farther from the last one than the
object can move) are rejected by a :class:`PoseGate`, like malformed messages; nothing the
network sends stops the receiver.

* ``udp://HOST:PORT``: JSON datagrams ``{"pos": [x, y, z], "quat": [w, x, y, z], "t": stamp}``
  (metres; what the virtual robot publishes; an easy bridge for any motion-capture system).
* ``vicon://HOST[:PORT]/SUBJECT``: Vicon DataStream through the optional ``pyvicon-datastream``
  package (``pip install oripixel-gym[vicon]``); segment name = subject name.
"""

from __future__ import annotations

import json
import math
import socket
import threading
import time
from abc import ABC, abstractmethod
from collections import deque
from dataclasses import dataclass
from typing import Any
from urllib.parse import urlparse

import numpy as np

from ..core import constants as C
from ..core.geometry import B_JOINT_HEIGHT, surface_extent
from .calibration import PoseTransform
from .errors import PoseStreamError

DEFAULT_STALE_AFTER = 0.25  # s without a pose before the stream counts as stale (5 ticks at 20 Hz)
HISTORY = 60_000  # poses kept (10 min at 100 Hz)
VICON_PORT = 801
MM = 1e-3
MAX_OBJECT_SPEED = 1.0  # m/s: no object on the surface moves faster (they move at a few cm/s)
JUMP_TOLERANCE = 0.01  # m: motion-capture noise allowed on top of the distance the object can move
WORKSPACE_MARGIN = 0.1  # m: how far beyond the surface's footprint and band of heights a pose may lie
RECEIVE_ERROR_PAUSE = 0.01  # s the receiver waits after its link failed, so a broken link does not spin
REJECTION_TEXT = 300  # characters of the last rejection's reason that are kept


@dataclass(frozen=True)
class PoseSample:
    """One pose: receive time on the monotonic clock [s], position [m], quaternion (w, x, y, z)."""

    t: float
    pos: np.ndarray
    quat: np.ndarray


@dataclass(frozen=True)
class PoseGate:
    """Plausibility gate of object poses in the surface frame: where the object can be, how fast it moves.

    A position passes when it lies in the box ``low`` .. ``high`` [m] (x, y, z) and no farther from
    the last accepted pose than ``max_speed`` [m/s] times the time since it [s] plus
    ``jump_tolerance`` [m]. The allowance grows while poses are rejected, so a stream whose first
    accepted pose was wrong recovers (after at most the surface's size / ``max_speed``).
    """

    low: tuple[float, float, float]
    high: tuple[float, float, float]
    max_speed: float = MAX_OBJECT_SPEED
    jump_tolerance: float = JUMP_TOLERANCE

    def __post_init__(self):
        low, high = np.asarray(self.low, float), np.asarray(self.high, float)
        if low.shape != (3,) or high.shape != (3,) or not (np.isfinite(low).all() and np.isfinite(high).all()
                                                           and (low < high).all()):
            raise ValueError(f"pose gate bounds must be finite x, y, z [m] with low < high, got {self.low} .. {self.high}")
        if not (math.isfinite(self.max_speed) and self.max_speed > 0.0):
            raise ValueError(f"max_speed must be a positive speed [m/s], got {self.max_speed!r}")
        if not (math.isfinite(self.jump_tolerance) and self.jump_tolerance >= 0.0):
            raise ValueError(f"jump_tolerance must be a length >= 0 [m], got {self.jump_tolerance!r}")

    @classmethod
    def for_surface(cls, rows: int, cols: int, pitch: float, object_height: float,
                    margin: float = WORKSPACE_MARGIN) -> "PoseGate":
        """The workspace of an object ``object_height`` [m] high on a ``rows x cols`` surface.

        x, y: the top plates' footprint (module centres spaced ``pitch`` [m], each plate 100 mm
        wide); z: from the floor to the plates at full extension plus the object; each widened
        by ``margin`` [m] (so an object sliding off the edge is still measured).
        """
        half_plate = C.TOP_PLATE_SIZE[0] / 2.0
        extent = surface_extent(rows, cols, pitch)
        top = B_JOINT_HEIGHT + 2.0 * C.LINK_LENGTH + C.TOP_PLATE_SIZE[2] + object_height
        return cls((-half_plate - margin, -half_plate - margin, -margin),
                   (extent[0] + half_plate + margin, extent[1] + half_plate + margin, top + margin))

    def problem(self, pos: np.ndarray, t: float, last: PoseSample | None) -> str | None:
        """Why position ``pos`` [m] received at ``t`` [s] cannot follow ``last``; None if it can."""
        outside = [f"{axis} = {v:.3f} m not in [{lo:.3f}, {hi:.3f}]"
                   for axis, v, lo, hi in zip("xyz", pos, self.low, self.high) if not lo <= v <= hi]
        if outside:
            return "pose outside the surface's workspace: " + ", ".join(outside)
        if last is not None:
            dt = t - last.t
            jump = float(np.linalg.norm(pos - last.pos))
            allowed = self.max_speed * dt + self.jump_tolerance
            if jump > allowed:
                return (f"pose jumped {jump:.3f} m in {dt:.3f} s since the last accepted one (at most {allowed:.3f} m: "
                        f"{self.max_speed:g} m/s + {self.jump_tolerance:g} m)")
        return None


class PoseSource(ABC):
    """A stream of object poses; subclasses receive messages, the base class checks and keeps them.

    A message that fails in any way (undecodable, wrong shape, not finite, rejected by the
    :class:`PoseGate` ``gate``) is counted in :attr:`rejected`, with its reason in
    :attr:`last_rejection`; the receiver thread goes on whatever the network sends.
    """

    def __init__(self, name: str, stale_after: float = DEFAULT_STALE_AFTER,
                 transform: PoseTransform | None = None, gate: PoseGate | None = None):
        if not (math.isfinite(stale_after) and stale_after > 0.0):
            raise ValueError(f"stale_after must be a positive number of seconds, got {stale_after!r}")
        self.name, self.stale_after = name, float(stale_after)
        self.transform = transform or PoseTransform()
        self.gate = gate  # None: any finite pose passes
        self._history: deque[PoseSample] = deque(maxlen=HISTORY)
        self._lock = threading.Lock()
        self._new_pose = threading.Condition(self._lock)
        self._stop = threading.Event()
        self.rejected = 0  # messages that gave no pose
        self.last_rejection = ""
        self._thread: threading.Thread | None = None

    def _start(self) -> None:
        self._thread = threading.Thread(target=self._run, name=f"pose-{self.name}", daemon=True)
        self._thread.start()

    @abstractmethod
    def _next_message(self) -> Any:
        """The next message, waiting at most about 0.1 s (None: none arrived)."""

    @abstractmethod
    def _decode(self, message: Any) -> tuple[Any, Any]:
        """Position [m] and quaternion (w, x, y, z) in the motion-capture frame of a message."""

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                message = self._next_message()
            except Exception as exc:  # the link failed (a socket error, the SDK): count it, wait, go on
                if self._stop.is_set():
                    return
                self._reject(f"receiving failed: {type(exc).__name__}: {exc}")
                self._stop.wait(RECEIVE_ERROR_PAUSE)
                continue
            if message is None:
                continue
            try:
                self._push(*self._decode(message))
            except Exception as exc:  # whatever a message holds (RecursionError of nested JSON included)
                self._reject(f"{type(exc).__name__}: {exc}")

    def _push(self, pos, quat) -> None:
        pos, quat = np.asarray(pos, float).reshape(-1), np.asarray(quat, float).reshape(-1)
        norm = float(np.linalg.norm(quat)) if quat.shape == (4,) else 0.0
        if pos.shape != (3,) or not np.isfinite(pos).all() or not (np.isfinite(norm) and norm > 0.5):
            self._reject(f"pose needs pos (3 finite numbers) and quat (4, unit), got pos={pos}, quat={quat}")
            return
        pos, quat = self.transform.apply(pos, quat / norm)
        now = time.monotonic()
        with self._lock:
            last = self._history[-1] if self._history else None
            problem = self.gate.problem(pos, now, last) if self.gate is not None else None
            if problem is None:
                self._history.append(PoseSample(now, pos, quat))
                self._new_pose.notify_all()
        if problem is not None:
            self._reject(problem)

    def _reject(self, why: str) -> None:
        with self._lock:
            self.rejected += 1
            self.last_rejection = why[:REJECTION_TEXT]

    def _problem(self, age: float | None, context: str = "") -> str:
        what = f"no pose received from {self.name}" if age is None else \
            f"pose stream {self.name} is stale: last pose {age:.3f} s ago (limit {self.stale_after:.3f} s)"
        what += context
        if self.rejected:
            what += f"; {self.rejected} rejected message(s), last: {self.last_rejection}"
        return what

    def latest(self) -> PoseSample:
        """The newest pose; :class:`PoseStreamError` if there is none or it is older than ``stale_after``."""
        with self._lock:
            sample = self._history[-1] if self._history else None
        if sample is None:
            raise PoseStreamError(self._problem(None))
        age = time.monotonic() - sample.t
        if age > self.stale_after:
            raise PoseStreamError(self._problem(age))
        return sample

    def wait_fresh(self, timeout: float, since: float | None = None) -> PoseSample:
        """Block until a pose received after ``since`` (monotonic clock; default: now) is there.

        Waits at most ``timeout`` s, then raises :class:`PoseStreamError`.
        """
        start = time.monotonic()
        since = start if since is None else since
        deadline = start + timeout
        with self._lock:
            while not (self._history and self._history[-1].t >= since):
                remaining = deadline - time.monotonic()
                if remaining <= 0.0:
                    last = self._history[-1].t if self._history else None
                    raise PoseStreamError(self._problem(None if last is None else time.monotonic() - last,
                                                        f" (waited {timeout:.1f} s for the object to be seen)"))
                self._new_pose.wait(remaining)
            return self._history[-1]

    def between(self, t0: float, t1: float) -> list[PoseSample]:
        """Poses received in ``(t0, t1]`` on the monotonic clock."""
        with self._lock:
            return [s for s in self._history if t0 < s.t <= t1]

    def close(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=2.0)


class UdpPoseSource(PoseSource):
    """JSON poses over UDP on ``host:port`` (``port`` 0: any free port, see :attr:`address`)."""

    def __init__(self, host: str, port: int, stale_after: float = DEFAULT_STALE_AFTER,
                 transform: PoseTransform | None = None, gate: PoseGate | None = None):
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self._sock.bind((host, port))
        except OSError as exc:
            self._sock.close()
            raise PoseStreamError(f"cannot listen for poses on udp://{host}:{port}: {exc}") from exc
        self._sock.settimeout(0.1)
        self.address = self._sock.getsockname()
        super().__init__(f"udp://{self.address[0]}:{self.address[1]}", stale_after, transform, gate)
        self._start()

    def _next_message(self) -> bytes | None:
        try:
            data, _ = self._sock.recvfrom(65536)
        except socket.timeout:
            return None
        return data

    def _decode(self, message: bytes) -> tuple[Any, Any]:
        decoded = json.loads(message)
        return decoded["pos"], decoded["quat"]

    def close(self) -> None:
        super().close()
        self._sock.close()


class ViconPoseSource(PoseSource):
    """Vicon DataStream: the global pose of segment ``subject`` of subject ``subject``.

    Positions arrive in millimetres, the quaternion as (w, x, y, z); a frame in which the subject
    is occluded adds no pose, so a lasting occlusion shows as a stale stream.
    """

    def __init__(self, host: str, subject: str, port: int = VICON_PORT, stale_after: float = DEFAULT_STALE_AFTER,
                 transform: PoseTransform | None = None, gate: PoseGate | None = None):
        try:
            import pyvicon_datastream as pv
        except ImportError as exc:
            raise PoseStreamError("the Vicon pose source needs the optional package pyvicon-datastream: "
                                  "pip install 'oripixel-gym[vicon]'") from exc
        try:  # the SDK's connect has no timeout: check the port first
            socket.create_connection((host, port), timeout=1.0).close()
        except OSError as exc:
            raise PoseStreamError(f"Vicon DataStream {host}:{port} unreachable: {exc}") from exc
        self._pv = pv
        self._client = pv.PyViconDatastream()
        if self._client.connect(f"{host}:{port}") != pv.Result.Success:
            raise PoseStreamError(f"Vicon DataStream connect to {host}:{port} failed")
        self._client.enable_segment_data()
        self._client.set_stream_mode(pv.StreamMode.ServerPush)
        self.subject = subject
        super().__init__(f"vicon://{host}:{port}/{subject}", stale_after, transform, gate)
        self._start()

    def _next_message(self) -> tuple[Any, Any] | None:
        client, name = self._client, self.subject
        if client.get_frame() != self._pv.Result.Success:
            time.sleep(0.005)
            return None
        pos = client.get_segment_global_translation(name, name)
        quat = client.get_segment_global_quaternion(name, name)
        return None if pos is None or quat is None else (pos, quat)  # None: occluded in this frame

    def _decode(self, message: tuple[Any, Any]) -> tuple[Any, Any]:
        pos, quat = message
        return np.asarray(pos, float) * MM, quat

    def close(self) -> None:
        super().close()
        self._client.disconnect()


def make_pose_source(url: str, stale_after: float = DEFAULT_STALE_AFTER, transform: PoseTransform | None = None,
                     gate: PoseGate | None = None) -> PoseSource:
    """A pose source from ``udp://HOST:PORT`` or ``vicon://HOST[:PORT]/SUBJECT``."""
    parsed = urlparse(str(url))
    if parsed.scheme == "udp" and parsed.hostname and parsed.port is not None:
        return UdpPoseSource(parsed.hostname, parsed.port, stale_after, transform, gate)
    if parsed.scheme == "vicon" and parsed.hostname and parsed.path.strip("/"):
        return ViconPoseSource(parsed.hostname, parsed.path.strip("/"), parsed.port or VICON_PORT,
                               stale_after, transform, gate)
    raise ValueError(f"pose_source must be 'udp://HOST:PORT' or 'vicon://HOST[:PORT]/SUBJECT', got {url!r}")
