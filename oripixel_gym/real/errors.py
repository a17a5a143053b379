"""Errors of the real robot: every one names what failed (servo id, module, leg, port, stream)."""

from __future__ import annotations


class RealRobotError(RuntimeError):
    """Base class: the episode on the hardware cannot go on."""


class BusError(RealRobotError):
    """The servo bus failed: a port that does not open, a servo that stays silent or corrupt."""


class MissingServoError(BusError):
    """Servos of the calibration did not answer a ping, or answered with the wrong model number."""


class ServoHardwareError(RealRobotError):
    """A servo reported a hardware error (overload, overheating, input voltage)."""

    def __init__(self, message: str, servo_id: int, module: tuple[int, int], leg: int, status: int):
        super().__init__(message)
        self.servo_id, self.module, self.leg, self.status = servo_id, module, leg, status


class PoseStreamError(RealRobotError):
    """The object pose stream is silent, stale or malformed."""
