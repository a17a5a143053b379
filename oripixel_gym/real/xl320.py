"""The Dynamixel XL-320 as the bus sees it: control table, units and hardware-error bits.

Addresses and sizes are the maker's control table (protocol 2.0); positions are in raw units of
300 / 1023 deg over 0 .. 1023 (0 .. 300 deg, centre 512 = 150 deg).
"""

from __future__ import annotations

MODEL_NUMBER = 350
DEFAULT_BAUDRATE = 1_000_000
BAUD_CODES = {0: 9600, 1: 57600, 2: 115200, 3: 1_000_000}

# (address, size in bytes)
MODEL_NUMBER_ADDR = (0, 2)
FIRMWARE_VERSION = (2, 1)
ID = (3, 1)
BAUD_RATE = (4, 1)
CONTROL_MODE = (11, 1)
TORQUE_ENABLE = (24, 1)
LED = (25, 1)
GOAL_POSITION = (30, 2)
MOVING_SPEED = (32, 2)
PRESENT_POSITION = (37, 2)
PRESENT_SPEED = (39, 2)
PRESENT_LOAD = (41, 2)
PRESENT_VOLTAGE = (45, 1)  # 0.1 V
PRESENT_TEMPERATURE = (46, 1)  # deg C
HARDWARE_ERROR_STATUS = (50, 1)
CONTROL_TABLE_SIZE = 53  # addresses 0 .. 52

JOINT_MODE = 2  # control mode value of position (joint) mode
POSITION_MAX = 1023  # raw
DEG_PER_UNIT = 300.0 / 1023.0  # deg per raw position unit

# Hardware Error Status bits (also the XL-320's shutdown conditions).
HARDWARE_ERROR_BITS = {0x01: "overload", 0x02: "overheating", 0x04: "input voltage"}


def describe_hardware_error(status: int) -> str:
    """Names of the set bits of a Hardware Error Status byte, e.g. ``"overload, overheating"``."""
    names = [name for bit, name in HARDWARE_ERROR_BITS.items() if status & bit]
    unknown = status & ~sum(HARDWARE_ERROR_BITS)
    if unknown:
        names.append(f"unknown bits 0x{unknown:02x}")
    return ", ".join(names) if names else "none"
