"""The servo bus of the prototype over ``dynamixel-sdk``: 75 XL-320s, protocol 2.0, one port.

:class:`ServoBus` verifies the servos of a :class:`~.calibration.Calibration`, switches torque,
sends one sync write of every goal position per control tick and reads the present positions
back with one sync read. Every exchange goes through one retry loop (:meth:`ServoBus._exchange`)
and is bounded: the SDK's packet timeouts (about 35 ms for a single servo, 45 ms for a 75-servo
sync read at 1 Mbps), a fixed number of retries, then a :class:`~.errors.BusError` that names
the port and the servo.
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np
from dynamixel_sdk import (
    BROADCAST_ID,
    COMM_SUCCESS,
    GroupSyncRead,
    GroupSyncWrite,
    PortHandler,
    Protocol2PacketHandler,
)

from . import xl320
from .calibration import Calibration
from .errors import BusError, MissingServoError, ServoHardwareError
from .protocol import ERR_ALERT

READ_WAIT = 0.002  # s: a serial read waits this long for the requested bytes instead of spinning
RETRY_PAUSE = 0.003  # s after a failed try, before the input is flushed of that exchange's late bytes
TORQUE_OFF_SENDS = 2  # broadcast torque-off writes: nothing acknowledges them, so each goes out twice


class BlockingPortHandler(PortHandler):
    """``PortHandler`` whose reads wait up to :data:`READ_WAIT` for data.

    The SDK polls the port in a loop until its packet timeout; with the stock non-blocking read
    that loop occupies a whole core. Waiting in the read gives the same timeouts without it.
    """

    def setupPort(self, cflag_baud):  # noqa: N802 (SDK naming)
        ok = super().setupPort(cflag_baud)
        self.ser.timeout = READ_WAIT
        return ok


class StatusSyncRead(GroupSyncRead):
    """``GroupSyncRead`` that keeps each servo's status error byte and the first failing ID."""

    def __init__(self, port, ph, start_address: int, data_length: int):
        super().__init__(port, ph, start_address, data_length)
        self.errors: dict[int, int] = {}
        self.failed_id: int | None = None

    def rxPacket(self):  # noqa: N802 (SDK naming)
        self.last_result, self.failed_id, self.errors = False, None, {}
        for dxl_id in self.data_dict:
            data, result, error = self.ph.readRx(self.port, dxl_id, self.data_length)
            if result != COMM_SUCCESS:
                self.failed_id = dxl_id
                return result
            self.data_dict[dxl_id], self.errors[dxl_id] = data, error
        self.last_result = True
        return COMM_SUCCESS


@dataclass(frozen=True)
class Reply:
    """What one try of a bus exchange returned.

    ``result``: the SDK's COMM_* code; ``error``: the servo's status error byte; ``value``: the
    data read (a register value, a model number, the broadcast-ping answers); ``servo_id``: the
    servo a failed multi-servo exchange (a sync read) failed at.
    """

    result: int
    error: int = 0
    value: Any = None
    servo_id: int | None = None

    @property
    def ok(self) -> bool:
        return self.result == COMM_SUCCESS


def exception_name(exc: BaseException) -> str:
    """``OSError``, ``termios.error``, ``serial.serialutil.SerialException``: where it comes from."""
    cls = type(exc)
    return cls.__qualname__ if cls.__module__ == "builtins" else f"{cls.__module__}.{cls.__qualname__}"


def value_reply(answer: tuple[Any, int, int]) -> Reply:
    """The :class:`Reply` of an SDK read or ping, which return ``(value, result, error)``."""
    value, result, error = answer
    return Reply(result, error, value)


def ack_reply(answer: tuple[int, int]) -> Reply:
    """The :class:`Reply` of an SDK acknowledged write, which returns ``(result, error)``."""
    result, error = answer
    return Reply(result, error)


@dataclass
class BusStats:
    """Counters of one bus session (since the port was opened)."""

    retries: int = 0  # tries repeated after a failed one
    # cause -> count, e.g. "servo id 12 (module (1, 0), leg 2): sync read of present positions:
    # Incorrect status packet!": which servo is flaky, in a table that does not grow with time
    retry_causes: Counter[str] = field(default_factory=Counter)


class ServoBus:
    """The servos of ``calibration`` on serial ``port``; positions are raw XL-320 units."""

    def __init__(self, port: str, calibration: Calibration, retries: int = 2):
        if retries < 0:
            raise ValueError(f"retries must be >= 0, got {retries}")
        self.calibration, self.retries = calibration, int(retries)
        self.port_name = port
        self.port = BlockingPortHandler(port)
        self.ph = Protocol2PacketHandler()
        self.stats = BusStats()
        self._interrupted = False  # an exception cut an exchange short: flush before the next one
        self.port.baudrate = calibration.baudrate
        try:
            opened = self.port.openPort()
        except Exception as exc:  # pyserial raises SerialException / OSError subclasses
            raise BusError(f"cannot open servo port {port!r}: {exc}") from exc
        if not opened:
            raise BusError(f"cannot open servo port {port!r} at {calibration.baudrate} baud")
        self.ids = [int(i) for i in calibration.ids]
        self._writer = GroupSyncWrite(self.port, self.ph, xl320.GOAL_POSITION[0], xl320.GOAL_POSITION[1])
        self._reader = StatusSyncRead(self.port, self.ph, xl320.PRESENT_POSITION[0], xl320.PRESENT_POSITION[1])
        for sid in self.ids:
            self._writer.addParam(sid, [0, 0])
            self._reader.addParam(sid)

    # --- the retry loop of every exchange ---------------------------------------------------------
    def _describe(self, servo_id: int) -> str:
        return self.calibration.describe_id(servo_id)

    def _result_text(self, result: int) -> str:
        return self.ph.getTxRxResult(result).replace("[TxRxResult] ", "")

    def _exchange(self, what: str, attempt: Callable[[], Reply], servo_id: int | None = None,
                  tries: int | None = None, required: bool = True) -> Reply:
        """Run ``attempt`` (one SDK exchange) until its reply is a success, at most ``tries`` times.

        ``what`` names the exchange and ``servo_id`` its servo (None: several or all) in errors
        and in :attr:`BusStats.retry_causes`; ``tries`` defaults to ``retries + 1``. A failed
        try is followed by a pause of :data:`RETRY_PAUSE` s and a flush of the input, so that
        late bytes of the failed exchange are not read as the next one's answer. After the last
        failed try: :class:`~.errors.BusError` naming the port, the servo and the SDK's result
        if ``required``, else that failed reply is returned.

        Whatever the serial layer raises (pyserial's ``SerialException``, ``OSError``,
        ``termios.error`` when the adapter or the virtual robot is gone) becomes a
        :class:`~.errors.BusError` naming the port and the servo, at once. On any exception
        (``KeyboardInterrupt`` included) the SDK's in-use mark of the port is cleared first: left
        set, it would refuse the rest pose and torque-off writes that follow ("Port is in use!");
        and the next exchange first lets the interrupted one's answer arrive and flushes it, so
        that it is not read as its own.
        """
        tries = self.retries + 1 if tries is None else tries
        for n_try in range(1, tries + 1):
            try:
                if self._interrupted:
                    self._flush_interrupted()
                reply = attempt()
                if reply.ok:
                    return reply
                time.sleep(RETRY_PAUSE)
                self.port.clearPort()
            except Exception as exc:
                self.port.is_using, self._interrupted = False, True
                subject = "" if servo_id is None else f"{self._describe(servo_id)}: "
                raise BusError(f"{what} on {self.port_name!r} failed: {subject}the serial port raised "
                               f"{exception_name(exc)}: {exc}") from exc
            except BaseException:
                self.port.is_using, self._interrupted = False, True
                raise
            failed_id = reply.servo_id if reply.servo_id is not None else servo_id
            subject = "" if failed_id is None else f"{self._describe(failed_id)}: "
            if n_try < tries:
                self.stats.retries += 1
                self.stats.retry_causes[f"{subject}{what}: {self._result_text(reply.result)}"] += 1
        if required:
            raise BusError(f"{what} on {self.port_name!r} failed after {tries} tr{'y' if tries == 1 else 'ies'}: "
                           f"{subject}{self._result_text(reply.result)}")
        return reply

    def _flush_interrupted(self) -> None:
        """Wait until the interrupted exchange's answer would have timed out, then flush it."""
        remaining_ms = self.port.packet_timeout - self.port.getTimeSinceStart()
        time.sleep(max(0.0, remaining_ms / 1000.0) + RETRY_PAUSE)
        self.port.clearPort()
        self._interrupted = False

    def _check_status_error(self, servo_id: int, error: int, what: str) -> None:
        """Raise for a status error byte: hardware alert, or a rejected instruction."""
        if error & ERR_ALERT:
            self.raise_hardware_error(servo_id)
        if error:
            raise BusError(f"{self._describe(servo_id)} rejected {what}: {self.ph.getRxPacketError(error)}")

    def raise_hardware_error(self, servo_id: int) -> None:
        """Read the Hardware Error Status of ``servo_id`` and raise :class:`ServoHardwareError`."""
        addr = xl320.HARDWARE_ERROR_STATUS[0]
        reply = self._exchange("read of the hardware error status",
                               lambda: value_reply(self.ph.read1ByteTxRx(self.port, servo_id, addr)),
                               servo_id, required=False)
        status = int(reply.value) if reply.ok else 0
        detail = xl320.describe_hardware_error(status) if reply.ok else \
            f"status unreadable ({self._result_text(reply.result)})"
        index = int(np.flatnonzero(self.calibration.ids == servo_id)[0])
        module, leg = self.calibration.module_leg(index)
        raise ServoHardwareError(f"{self._describe(servo_id)} reports a hardware error: {detail} "
                                 f"(Hardware Error Status 0x{status:02x})", servo_id, module, leg, status)

    # --- setup ------------------------------------------------------------------------------------
    def _broadcast_ping(self) -> Reply:
        answers, result = self.ph.broadcastPing(self.port)  # a success as soon as one servo answered
        return Reply(COMM_SUCCESS if answers else result, value={int(i): int(v[0]) for i, v in answers.items()})

    def verify(self) -> dict[int, int]:
        """Ping every servo of the calibration; raise :class:`MissingServoError` listing the missing.

        A broadcast ping finds the servos that answer; the ones not found are pinged one by one
        (with retries). Servos answering with a model number other than 350 (XL-320) or not in
        joint mode are reported too. Returns ``{id: model number}`` of the servos found.
        """
        reply = self._exchange("broadcast ping", self._broadcast_ping, required=False)
        if not reply.ok:
            raise MissingServoError(
                f"no servo answered a ping on {self.port_name!r} at {self.calibration.baudrate} baud "
                f"({self._result_text(reply.result)}): check the power supply, the wiring, the port and the baud rate")
        found: dict[int, int] = dict(reply.value)
        unanswered: dict[int, str] = {}  # id -> why its last ping failed
        for sid in self.ids:
            if sid not in found:
                ping = self._exchange("ping", lambda: value_reply(self.ph.ping(self.port, sid)), sid, required=False)
                if ping.ok:
                    found[sid] = int(ping.value)
                else:
                    unanswered[sid] = self._result_text(ping.result)
        problems = [f"{self._describe(s)} did not answer ({unanswered[s]})" for s in self.ids if s not in found]
        problems += [f"{self._describe(s)} has model number {found[s]}, expected {xl320.MODEL_NUMBER} (XL-320)"
                     for s in self.ids if s in found and found[s] != xl320.MODEL_NUMBER]
        if problems:
            missing = sum(s not in found for s in self.ids)
            raise MissingServoError(f"{missing} of {len(self.ids)} servos missing on {self.port_name!r}, "
                                    f"{len(problems) - missing} wrong: " + "; ".join(problems))
        for sid in self.ids:
            mode = self._read_byte(sid, xl320.CONTROL_MODE[0], "control mode")
            if mode != xl320.JOINT_MODE:
                raise BusError(f"{self._describe(sid)} is in control mode {mode}, expected {xl320.JOINT_MODE} "
                               "(joint / position mode)")
        return {s: found[s] for s in self.ids}

    def _read_byte(self, servo_id: int, address: int, what: str) -> int:
        reply = self._exchange(f"read of the {what}",
                               lambda: value_reply(self.ph.read1ByteTxRx(self.port, servo_id, address)), servo_id)
        self._check_status_error(servo_id, reply.error, f"a read of the {what}")
        return int(reply.value)

    def torque_on(self) -> None:
        """Enable torque on every servo, each write acknowledged (retries, then :class:`BusError`)."""
        addr = xl320.TORQUE_ENABLE[0]
        for sid in self.ids:
            reply = self._exchange("torque enable", lambda: ack_reply(self.ph.write1ByteTxRx(self.port, sid, addr, 1)),
                                   sid)
            self._check_status_error(sid, reply.error, "torque enable")

    def torque_off(self) -> None:
        """Disable torque on every servo with broadcast writes (no status packet: never waits)."""
        for _ in range(TORQUE_OFF_SENDS):
            self._exchange("broadcast torque off", lambda: Reply(
                self.ph.write1ByteTxOnly(self.port, BROADCAST_ID, xl320.TORQUE_ENABLE[0], 0)), tries=1)

    # --- per tick ---------------------------------------------------------------------------------
    def write_goals(self, raw: np.ndarray) -> None:
        """One sync write of the goal positions ``raw`` (n,) in controller order (not retried:
        nothing acknowledges it, and the next tick sends new goals anyway)."""
        for sid, value in zip(self.ids, np.asarray(raw, np.int64)):
            self._writer.changeParam(sid, [int(value) & 0xFF, int(value) >> 8])
        self._exchange("sync write of goal positions", lambda: Reply(self._writer.txPacket()), tries=1)

    def read_positions(self) -> np.ndarray:
        """Present positions (n,) [raw] of every servo by one sync read (retried on failure).

        Raises:
            BusError: a servo stayed silent or its status packets stayed corrupt over every try.
            ServoHardwareError: a servo's status carries the hardware-alert bit.
        """
        self._exchange("sync read of present positions",
                       lambda: Reply(self._reader.txRxPacket(), servo_id=self._reader.failed_id))
        addr, size = xl320.PRESENT_POSITION
        raw = np.array([self._reader.getData(sid, addr, size) for sid in self.ids], np.int64)
        for sid, error in self._reader.errors.items():
            if error:
                self._check_status_error(sid, error, "the sync read")
        return raw

    def close(self) -> None:
        """Close the port (idempotent); :class:`~.errors.BusError` if the serial layer fails to."""
        if self.port.is_open:
            try:
                self.port.closePort()
            except Exception as exc:
                raise BusError(f"closing servo port {self.port_name!r} failed: {exception_name(exc)}: {exc}") from exc
