"""The servo bus of the prototype over ``dynamixel-sdk``: 75 XL-320s, protocol 2.0, one port.

:class:`ServoBus` verifies the servos of a :class:`~.calibration.Calibration`, switches torque,
sends one sync write of every goal position per control tick and reads the present positions
back with one sync read. Every exchange is bounded: the SDK's packet timeouts (about 35 ms for a
single servo, 45 ms for a 75-servo sync read at 1 Mbps), a fixed number of retries, then a
:class:`~.errors.BusError` that names the servo.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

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
RETRY_PAUSE = 0.003  # s before a retry, so late bytes of the failed exchange are flushed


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


@dataclass
class BusStats:
    """Counters of one bus session: retried exchanges and their causes."""

    retries: int = 0
    failures: list[str] = field(default_factory=list)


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

    # --- helpers ----------------------------------------------------------------------------------
    def _describe(self, servo_id: int) -> str:
        return self.calibration.describe_id(servo_id)

    def _result_text(self, result: int) -> str:
        return self.ph.getTxRxResult(result).replace("[TxRxResult] ", "")

    def _retry(self, what: str) -> None:
        self.stats.retries += 1
        self.stats.failures.append(what)
        time.sleep(RETRY_PAUSE)
        self.port.clearPort()

    def _check_status_error(self, servo_id: int, error: int, what: str) -> None:
        """Raise for a status error byte: hardware alert, or a rejected instruction."""
        if error & ERR_ALERT:
            self.raise_hardware_error(servo_id)
        if error:
            raise BusError(f"{self._describe(servo_id)} rejected {what}: {self.ph.getRxPacketError(error)}")

    def raise_hardware_error(self, servo_id: int) -> None:
        """Read the Hardware Error Status of ``servo_id`` and raise :class:`ServoHardwareError`."""
        addr = xl320.HARDWARE_ERROR_STATUS[0]
        status, result = 0, COMM_SUCCESS
        for _ in range(self.retries + 1):
            status, result, _ = self.ph.read1ByteTxRx(self.port, servo_id, addr)
            if result == COMM_SUCCESS:
                break
            self._retry(f"read hardware error status of id {servo_id}")
        detail = xl320.describe_hardware_error(status) if result == COMM_SUCCESS else \
            f"status unreadable ({self._result_text(result)})"
        index = int(np.flatnonzero(self.calibration.ids == servo_id)[0])
        module, leg = self.calibration.module_leg(index)
        raise ServoHardwareError(f"{self._describe(servo_id)} reports a hardware error: {detail} "
                                 f"(Hardware Error Status 0x{status:02x})", servo_id, module, leg, status)

    # --- setup ------------------------------------------------------------------------------------
    def verify(self) -> dict[int, int]:
        """Ping every servo of the calibration; raise :class:`MissingServoError` listing the missing.

        A broadcast ping finds the servos that answer; the ones not found are pinged one by one
        (with retries). Servos answering with a model number other than 350 (XL-320) or not in
        joint mode are reported too. Returns ``{id: model number}`` of the servos found.
        """
        found: dict[int, int] = {}
        for attempt in range(self.retries + 1):
            answers, result = self.ph.broadcastPing(self.port)
            found.update({int(i): int(v[0]) for i, v in answers.items()})
            if found:
                break
        if not found:
            raise MissingServoError(
                f"no servo answered a ping on {self.port_name!r} at {self.calibration.baudrate} baud "
                f"({self._result_text(result)}): check the power supply, the wiring, the port and the baud rate")
        for sid in self.ids:
            for attempt in range(self.retries + 1):
                if sid in found:
                    break
                model, result, error = self.ph.ping(self.port, sid)
                if result == COMM_SUCCESS:
                    found[sid] = int(model)
                else:
                    self._retry(f"ping id {sid}")
        problems = [f"{self._describe(s)} did not answer" for s in self.ids if s not in found]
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
        for attempt in range(self.retries + 1):
            value, result, error = self.ph.read1ByteTxRx(self.port, servo_id, address)
            if result == COMM_SUCCESS:
                self._check_status_error(servo_id, error, f"a read of {what}")
                return int(value)
            self._retry(f"read {what} of id {servo_id}")
        raise BusError(f"{self._describe(servo_id)}: reading {what} failed after {self.retries + 1} tries "
                       f"({self._result_text(result)})")

    def torque_on(self) -> None:
        """Enable torque on every servo, each write acknowledged (retries, then :class:`BusError`)."""
        addr = xl320.TORQUE_ENABLE[0]
        for sid in self.ids:
            for attempt in range(self.retries + 1):
                result, error = self.ph.write1ByteTxRx(self.port, sid, addr, 1)
                if result == COMM_SUCCESS:
                    self._check_status_error(sid, error, "torque enable")
                    break
                self._retry(f"torque on id {sid}")
            else:
                raise BusError(f"{self._describe(sid)}: torque enable failed after {self.retries + 1} tries "
                               f"({self._result_text(result)})")

    def torque_off(self) -> None:
        """Disable torque on every servo with broadcast writes (no status packet: never waits)."""
        for _ in range(2):
            self.ph.write1ByteTxOnly(self.port, BROADCAST_ID, xl320.TORQUE_ENABLE[0], 0)

    # --- per tick ---------------------------------------------------------------------------------
    def write_goals(self, raw: np.ndarray) -> None:
        """One sync write of the goal positions ``raw`` (n,) in controller order."""
        for sid, value in zip(self.ids, np.asarray(raw, np.int64)):
            self._writer.changeParam(sid, [int(value) & 0xFF, int(value) >> 8])
        result = self._writer.txPacket()
        if result != COMM_SUCCESS:
            raise BusError(f"sync write of goal positions on {self.port_name!r} failed: {self._result_text(result)}")

    def read_positions(self) -> np.ndarray:
        """Present positions (n,) [raw] of every servo by one sync read (retried on failure).

        Raises:
            BusError: a servo stayed silent or its status packets stayed corrupt over every try.
            ServoHardwareError: a servo's status carries the hardware-alert bit.
        """
        for attempt in range(self.retries + 1):
            result = self._reader.txRxPacket()
            if result == COMM_SUCCESS:
                break
            failed = self._reader.failed_id
            self._retry(f"sync read: id {failed}: {self._result_text(result)}")
        else:
            raise BusError(f"sync read of present positions failed after {self.retries + 1} tries: "
                           f"{self._describe(failed)}: {self._result_text(result)}")
        addr, size = xl320.PRESENT_POSITION
        raw = np.array([self._reader.getData(sid, addr, size) for sid in self.ids], np.int64)
        for sid, error in self._reader.errors.items():
            if error:
                self._check_status_error(sid, error, "the sync read")
        return raw

    def close(self) -> None:
        if self.port.is_open:
            self.port.closePort()
