"""Virtual XL-320s: control tables answering protocol-2.0 packets on a pseudo-terminal, with faults.

:class:`ServoArray` holds one control table per servo and answers PING, READ, WRITE, SYNC WRITE
and SYNC READ (and broadcast PING) as XL-320s do: status packets in ID order, the error byte's
alert bit while a hardware error is set, access / range / instruction / CRC errors for packets it
cannot honour. :class:`PtyServer` serves the array on a pseudo-terminal whose path a host opens as
its serial port. :class:`Faults` injects a silent servo, corrupted status packets or a hardware
error, each from the start or a given time after that servo's torque was first enabled. A silent
servo still hears (and obeys writes, broadcast torque-off included) but never answers, like a
servo with a broken transmit line; one that neither hears nor answers is unpowered, torque off.
"""

from __future__ import annotations

import os
import random
import select
import threading
import time
import tty
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..real import protocol as P
from ..real import xl320

WRITABLE = frozenset({11, 24, 25, 27, 28, 29, 30, 31, 32, 33, 35, 36, 51, 52})
EEPROM_END = 24  # addresses below are EEPROM, locked while torque is on
FIRMWARE = 30
VOLTAGE = 74  # 0.1 V
TEMPERATURE = 35  # deg C


def parse_fault(spec: str) -> tuple[int, float | None, int | None]:
    """``"ID"``, ``"ID@T"`` or (hardware errors) ``"ID:BITS"`` / ``"ID:BITS@T"`` -> (id, T, bits).

    ``T`` [s] counts from the moment that servo's torque is first enabled; without it the fault
    is there from the start.
    """
    head, _, after = spec.partition("@")
    sid, _, bits = head.partition(":")
    try:
        return int(sid), (float(after) if after else None), (int(bits, 0) if bits else None)
    except ValueError as exc:
        raise ValueError(f"fault spec must be ID, ID@SECONDS or ID:BITS@SECONDS, got {spec!r}") from exc


# The command-line option of each kind of fault (oripixel-virtual-robot), named in errors.
FAULT_OPTIONS = {"silent": "--silent", "corrupt": "--corrupt", "hardware_error": "--hw-error"}


def describe_ids(ids) -> str:
    """``"1..27"`` for consecutive ids, else the sorted list."""
    ids = sorted(int(i) for i in ids)
    consecutive = bool(ids) and ids == list(range(ids[0], ids[-1] + 1))
    return f"{ids[0]}..{ids[-1]}" if consecutive else ", ".join(map(str, ids))


@dataclass
class Faults:
    """Injected faults: servo id -> seconds after its first torque-on (None: from the start)."""

    silent: dict[int, float | None] = field(default_factory=dict)
    corrupt: dict[int, float | None] = field(default_factory=dict)
    corrupt_probability: float = 1.0  # of each status packet of a corrupting servo
    hardware_error: dict[int, tuple[int, float | None]] = field(default_factory=dict)  # id -> (bits, T)

    def __post_init__(self):
        if not 0.0 <= self.corrupt_probability <= 1.0:
            raise ValueError(f"corrupt_probability must be in [0, 1], got {self.corrupt_probability}")
        for sid, (bits, _) in self.hardware_error.items():
            if not 0 < bits <= 0xFF:
                raise ValueError(f"hardware error bits of servo {sid} must be in [1, 255], got {bits}")

    @classmethod
    def from_specs(cls, silent=(), corrupt=(), hardware_error=(), corrupt_probability: float = 1.0) -> "Faults":
        """Faults from CLI-style specs (see :func:`parse_fault`); errors name the option."""
        parsed = {}
        for kind, specs in (("silent", silent), ("corrupt", corrupt), ("hardware_error", hardware_error)):
            try:
                parsed[kind] = [parse_fault(spec) for spec in specs]
            except ValueError as exc:
                raise ValueError(f"{FAULT_OPTIONS[kind]}: {exc}") from None
        return cls({sid: after for sid, after, _ in parsed["silent"]},
                   {sid: after for sid, after, _ in parsed["corrupt"]}, corrupt_probability,
                   {sid: (bits if bits is not None else 0x01, after) for sid, after, bits in parsed["hardware_error"]})

    def check_ids(self, ids) -> None:
        """``ValueError`` naming the option and the bus's ids for a fault on a servo not in ``ids``."""
        on_bus = {int(i) for i in ids}
        for kind in FAULT_OPTIONS:
            for sid in getattr(self, kind):
                if sid not in on_bus:
                    raise ValueError(f"{FAULT_OPTIONS[kind]} {sid}: servo id {sid} is not on the bus "
                                     f"(its ids: {describe_ids(on_bus)})")


class VirtualServo:
    """One XL-320 control table."""

    def __init__(self, servo_id: int):
        self.id = servo_id
        self.table = bytearray(xl320.CONTROL_TABLE_SIZE)
        self._put(xl320.MODEL_NUMBER_ADDR, xl320.MODEL_NUMBER)
        self._put(xl320.FIRMWARE_VERSION, FIRMWARE)
        self._put(xl320.ID, servo_id)
        self._put(xl320.BAUD_RATE, 3)
        self._put(xl320.CONTROL_MODE, xl320.JOINT_MODE)
        self._put(xl320.PRESENT_VOLTAGE, VOLTAGE)
        self._put(xl320.PRESENT_TEMPERATURE, TEMPERATURE)
        self.first_torque_on: float | None = None

    def _put(self, field_: tuple[int, int], value: int) -> None:
        addr, size = field_
        self.table[addr:addr + size] = int(value).to_bytes(size, "little")

    def get(self, field_: tuple[int, int]) -> int:
        addr, size = field_
        return int.from_bytes(self.table[addr:addr + size], "little")

    def set(self, field_: tuple[int, int], value: int) -> None:
        self._put(field_, value)

    @property
    def torque(self) -> bool:
        return bool(self.table[xl320.TORQUE_ENABLE[0]])

    def write(self, addr: int, data: bytes, now: float) -> int:
        """Apply a write; returns the status error code (0 when applied)."""
        span = range(addr, addr + len(data))
        if not data or span.stop > xl320.CONTROL_TABLE_SIZE or any(a not in WRITABLE for a in span):
            return P.ERR_ACCESS
        if self.torque and addr < EEPROM_END:
            return P.ERR_ACCESS
        after = bytearray(self.table)
        after[addr:addr + len(data)] = data
        goal_addr, goal_size = xl320.GOAL_POSITION
        if addr < goal_addr + goal_size and span.stop > goal_addr \
                and int.from_bytes(after[goal_addr:goal_addr + goal_size], "little") > xl320.POSITION_MAX:
            return P.ERR_DATA_RANGE
        torque_addr = xl320.TORQUE_ENABLE[0]
        if torque_addr in span:
            if after[torque_addr] > 1:
                return P.ERR_DATA_RANGE
            if after[torque_addr] and self.get(xl320.HARDWARE_ERROR_STATUS):
                return P.ERR_RESULT_FAIL  # shut down: torque stays off until reboot
            if after[torque_addr] and self.first_torque_on is None:
                self.first_torque_on = now
        self.table[addr:addr + len(data)] = data
        return 0


class ServoArray:
    """Virtual XL-320s with ``ids`` answering instruction packets (thread-safe).

    ``ideal_tracking`` makes a servo's present position follow its goal instantly (protocol tests
    without physics); otherwise the simulation sets present positions.
    """

    def __init__(self, ids, faults: Faults | None = None, ideal_tracking: bool = False, seed: int = 0,
                 clock: Callable[[], float] = time.monotonic):
        self.servos = {int(i): VirtualServo(int(i)) for i in ids}
        self.order = sorted(self.servos)
        self.faults = faults or Faults()
        self.faults.check_ids(self.order)
        self.ideal_tracking = ideal_tracking
        self.clock = clock
        self.lock = threading.Lock()
        self._rng = random.Random(seed)
        self.packets_in = 0
        self.corrupted_out = 0

    # --- faults -----------------------------------------------------------------------------------
    def _active(self, servo: VirtualServo, after: float | None, now: float) -> bool:
        if after is None:
            return True
        return servo.first_torque_on is not None and now - servo.first_torque_on >= after

    def _silent(self, servo: VirtualServo, now: float) -> bool:
        return servo.id in self.faults.silent and self._active(servo, self.faults.silent[servo.id], now)

    def _update_hardware_errors(self, now: float) -> None:
        for sid, (bits, after) in self.faults.hardware_error.items():
            servo = self.servos.get(sid)
            if servo is not None and not servo.get(xl320.HARDWARE_ERROR_STATUS) and self._active(servo, after, now):
                servo.set(xl320.HARDWARE_ERROR_STATUS, bits)
                servo.set(xl320.TORQUE_ENABLE, 0)  # the XL-320 shuts down on its error conditions

    def _status(self, servo: VirtualServo, error: int, data: bytes, now: float) -> bytes:
        if servo.get(xl320.HARDWARE_ERROR_STATUS):
            error |= P.ERR_ALERT
        packet = P.encode_status(servo.id, error, data)
        after = self.faults.corrupt.get(servo.id, False)
        if after is not False and self._active(servo, after, now) \
                and self._rng.random() < self.faults.corrupt_probability:
            packet = packet[:-1] + bytes([packet[-1] ^ 0xFF])  # CRC no longer matches
            self.corrupted_out += 1
        return packet

    # --- instruction handling ---------------------------------------------------------------------
    def handle(self, packet: P.Packet | P.CorruptPacket) -> bytes:
        """The bytes the servos send in answer to ``packet`` (possibly none)."""
        now = self.clock()
        with self.lock:
            self.packets_in += 1
            self._update_hardware_errors(now)
            if isinstance(packet, P.CorruptPacket):
                servo = self.servos.get(packet.device_id)
                if servo is None or self._silent(servo, now):
                    return b""
                return self._status(servo, P.ERR_CRC, b"", now)
            return self._dispatch(packet, now)

    def _dispatch(self, packet: P.Packet, now: float) -> bytes:
        inst, params = packet.instruction, packet.params
        if packet.device_id == P.BROADCAST_ID:
            if inst == P.PING:
                return b"".join(self._ping(s, now) for s in self._answering(self.order, now))
            if inst == P.WRITE and len(params) > 2:
                for servo in self.servos.values():
                    self._write(servo, params, now)
            elif inst == P.SYNC_WRITE:
                self._sync_write(params, now)
            elif inst == P.SYNC_READ:
                return self._sync_read(params, now)
            return b""
        servo = self.servos.get(packet.device_id)
        if servo is None:
            return b""
        if self._silent(servo, now):  # hears and obeys writes, never answers
            if inst == P.WRITE and len(params) > 2:
                self._write(servo, params, now)
            return b""
        if inst == P.PING:
            return self._ping(servo, now)
        if inst == P.READ and len(params) == 4:
            return self._read(servo, params[0] | params[1] << 8, params[2] | params[3] << 8, now)
        if inst == P.WRITE and len(params) > 2:
            return self._status(servo, self._write(servo, params, now), b"", now)
        return self._status(servo, P.ERR_INSTRUCTION, b"", now)

    def _answering(self, ids, now: float) -> list[VirtualServo]:
        return [self.servos[i] for i in ids if i in self.servos and not self._silent(self.servos[i], now)]

    def _ping(self, servo: VirtualServo, now: float) -> bytes:
        model = servo.get(xl320.MODEL_NUMBER_ADDR)
        return self._status(servo, 0, bytes([model & 0xFF, model >> 8, FIRMWARE]), now)

    def _read(self, servo: VirtualServo, addr: int, length: int, now: float) -> bytes:
        if length == 0 or addr + length > xl320.CONTROL_TABLE_SIZE:
            return self._status(servo, P.ERR_ACCESS, b"", now)
        return self._status(servo, 0, bytes(servo.table[addr:addr + length]), now)

    def _write(self, servo: VirtualServo, params: bytes, now: float) -> int:
        error = servo.write(params[0] | params[1] << 8, bytes(params[2:]), now)
        if not error and self.ideal_tracking and servo.torque:
            servo.set(xl320.PRESENT_POSITION, servo.get(xl320.GOAL_POSITION))
        return error

    def _sync_write(self, params: bytes, now: float) -> None:
        if len(params) < 4:
            return
        addr, length = params[0] | params[1] << 8, params[2] | params[3] << 8
        body = params[4:]
        for i in range(0, len(body) - length, length + 1):
            servo = self.servos.get(body[i])
            if servo is not None:
                self._write(servo, bytes([addr & 0xFF, addr >> 8]) + body[i + 1:i + 1 + length], now)

    def _sync_read(self, params: bytes, now: float) -> bytes:
        if len(params) < 5:
            return b""
        addr, length = params[0] | params[1] << 8, params[2] | params[3] << 8
        return b"".join(self._read(s, addr, length, now) for s in self._answering(params[4:], now))

    # --- physics side -----------------------------------------------------------------------------
    def goals(self, ids) -> tuple[np.ndarray, np.ndarray]:
        """Goal positions [raw] and torque flags of ``ids``, in that order."""
        with self.lock:
            self._update_hardware_errors(self.clock())
            goal = np.array([self.servos[i].get(xl320.GOAL_POSITION) for i in ids], np.int64)
            torque = np.array([self.servos[i].torque for i in ids], bool)
        return goal, torque

    def set_present(self, ids, raw: np.ndarray) -> None:
        """Present positions [raw] of ``ids`` (from the simulation)."""
        with self.lock:
            for sid, value in zip(ids, np.clip(np.rint(raw), 0, xl320.POSITION_MAX).astype(int)):
                self.servos[sid].set(xl320.PRESENT_POSITION, int(value))

    def torque_flags(self) -> dict[int, bool]:
        with self.lock:
            return {i: self.servos[i].torque for i in self.order}


class PtyServer:
    """Serves a :class:`ServoArray` on a new pseudo-terminal (``path``) from a background thread."""

    def __init__(self, servos: ServoArray):
        self.servos = servos
        self._master, self._slave = os.openpty()
        tty.setraw(self._slave)  # the host's serial port sees raw bytes, no echo
        self.path = os.ttyname(self._slave)
        self._wake_r, self._wake_w = os.pipe()
        self._decoder = P.PacketDecoder()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._serve, name="virtual-xl320-bus", daemon=True)
        self._thread.start()

    def _serve(self) -> None:
        while not self._stop.is_set():
            ready, _, _ = select.select([self._master, self._wake_r], [], [], 0.5)
            if self._master not in ready:
                continue
            try:
                data = os.read(self._master, 4096)
            except OSError:  # host side closed and reopened: keep serving
                time.sleep(0.01)
                continue
            for packet in self._decoder.feed(data):
                reply = self.servos.handle(packet)
                view = memoryview(reply)
                while view:
                    view = view[os.write(self._master, view):]

    def close(self) -> None:
        """Stop the thread and close the pseudo-terminal."""
        if self._stop.is_set():
            return
        self._stop.set()
        os.write(self._wake_w, b"x")
        self._thread.join(timeout=2.0)
        for fd in (self._master, self._slave, self._wake_r, self._wake_w):
            os.close(fd)

    def __enter__(self) -> "PtyServer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
