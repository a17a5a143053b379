"""Object pose sources behind one small interface, with stale-stream detection.

A source runs a receiver thread and keeps a time-stamped history of poses in the surface frame
(position [m], quaternion (w, x, y, z)). :meth:`PoseSource.latest` raises
:class:`~.errors.PoseStreamError` when no pose arrived for ``stale_after`` seconds.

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
from urllib.parse import urlparse

import numpy as np

from .calibration import PoseTransform
from .errors import PoseStreamError

DEFAULT_STALE_AFTER = 0.25  # s without a pose before the stream counts as stale (5 ticks at 20 Hz)
HISTORY = 60_000  # poses kept (10 min at 100 Hz)
VICON_PORT = 801
MM = 1e-3


@dataclass(frozen=True)
class PoseSample:
    """One pose: receive time on the monotonic clock [s], position [m], quaternion (w, x, y, z)."""

    t: float
    pos: np.ndarray
    quat: np.ndarray


class PoseSource(ABC):
    """A stream of object poses; subclasses feed :meth:`_push` from their receiver thread."""

    def __init__(self, name: str, stale_after: float = DEFAULT_STALE_AFTER,
                 transform: PoseTransform | None = None):
        if not (math.isfinite(stale_after) and stale_after > 0.0):
            raise ValueError(f"stale_after must be a positive number of seconds, got {stale_after!r}")
        self.name, self.stale_after = name, float(stale_after)
        self.transform = transform or PoseTransform()
        self._history: deque[PoseSample] = deque(maxlen=HISTORY)
        self._lock = threading.Lock()
        self._new_pose = threading.Condition(self._lock)
        self._stop = threading.Event()
        self.rejected = 0  # malformed messages
        self.last_rejection = ""
        self._thread: threading.Thread | None = None

    def _start(self) -> None:
        self._thread = threading.Thread(target=self._run, name=f"pose-{self.name}", daemon=True)
        self._thread.start()

    @abstractmethod
    def _run(self) -> None:
        """Receive poses until ``self._stop`` is set."""

    def _push(self, pos, quat) -> None:
        pos, quat = np.asarray(pos, float).reshape(-1), np.asarray(quat, float).reshape(-1)
        norm = float(np.linalg.norm(quat)) if quat.shape == (4,) else 0.0
        if pos.shape != (3,) or not np.isfinite(pos).all() or not (np.isfinite(norm) and norm > 0.5):
            self._reject(f"pose needs pos (3 finite numbers) and quat (4, unit), got pos={pos}, quat={quat}")
            return
        pos, quat = self.transform.apply(pos, quat / norm)
        with self._lock:
            self._history.append(PoseSample(time.monotonic(), pos, quat))
            self._new_pose.notify_all()

    def _reject(self, why: str) -> None:
        with self._lock:
            self.rejected += 1
            self.last_rejection = why

    def _problem(self, age: float | None, context: str = "") -> str:
        what = f"no pose received from {self.name}" if age is None else \
            f"pose stream {self.name} is stale: last pose {age:.3f} s ago (limit {self.stale_after:.3f} s)"
        what += context
        if self.rejected:
            what += f"; {self.rejected} malformed message(s), last: {self.last_rejection}"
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
                 transform: PoseTransform | None = None):
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self._sock.bind((host, port))
        except OSError as exc:
            self._sock.close()
            raise PoseStreamError(f"cannot listen for poses on udp://{host}:{port}: {exc}") from exc
        self._sock.settimeout(0.1)
        self.address = self._sock.getsockname()
        super().__init__(f"udp://{self.address[0]}:{self.address[1]}", stale_after, transform)
        self._start()

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                data, _ = self._sock.recvfrom(65536)
            except socket.timeout:
                continue
            except OSError:
                return
            try:
                message = json.loads(data)
                self._push(message["pos"], message["quat"])
            except (ValueError, KeyError, TypeError) as exc:
                self._reject(f"{exc.__class__.__name__}: {exc}")

    def close(self) -> None:
        super().close()
        self._sock.close()


class ViconPoseSource(PoseSource):
    """Vicon DataStream: the global pose of segment ``subject`` of subject ``subject``.

    Positions arrive in millimetres, the quaternion as (w, x, y, z); a frame in which the subject
    is occluded adds no pose, so a lasting occlusion shows as a stale stream.
    """

    def __init__(self, host: str, subject: str, port: int = VICON_PORT, stale_after: float = DEFAULT_STALE_AFTER,
                 transform: PoseTransform | None = None):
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
        super().__init__(f"vicon://{host}:{port}/{subject}", stale_after, transform)
        self._start()

    def _run(self) -> None:
        pv, client, name = self._pv, self._client, self.subject
        while not self._stop.is_set():
            if client.get_frame() != pv.Result.Success:
                time.sleep(0.005)
                continue
            pos = client.get_segment_global_translation(name, name)
            quat = client.get_segment_global_quaternion(name, name)
            if pos is not None and quat is not None:
                self._push(np.asarray(pos, float) * MM, quat)

    def close(self) -> None:
        super().close()
        self._client.disconnect()


def make_pose_source(url: str, stale_after: float = DEFAULT_STALE_AFTER,
                     transform: PoseTransform | None = None) -> PoseSource:
    """A pose source from ``udp://HOST:PORT`` or ``vicon://HOST[:PORT]/SUBJECT``."""
    parsed = urlparse(str(url))
    if parsed.scheme == "udp" and parsed.hostname and parsed.port is not None:
        return UdpPoseSource(parsed.hostname, parsed.port, stale_after, transform)
    if parsed.scheme == "vicon" and parsed.hostname and parsed.path.strip("/"):
        return ViconPoseSource(parsed.hostname, parsed.path.strip("/"), parsed.port or VICON_PORT,
                               stale_after, transform)
    raise ValueError(f"pose_source must be 'udp://HOST:PORT' or 'vicon://HOST[:PORT]/SUBJECT', got {url!r}")
