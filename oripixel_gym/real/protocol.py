"""Dynamixel protocol 2.0 packets: CRC-16, byte stuffing, encoding and stream decoding.

This is the device side of the protocol, used by the virtual Ori-Pixel to answer the host (the
host side is ``dynamixel-sdk``). A packet on the wire is::

    FF FF FD 00 | ID | LEN_L LEN_H | INST | PARAMS ... | CRC_L CRC_H

``LEN`` counts INST, the (stuffed) parameters and the CRC. A status packet has INST = 0x55 and
its first parameter is the error byte. Wherever ``FF FF FD`` occurs in INST + PARAMS, an extra
``FD`` is inserted (byte stuffing) so that the header cannot appear inside a packet; the CRC is
computed over the stuffed packet from the first header byte to the last parameter.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

HEADER = b"\xff\xff\xfd\x00"
STUFF_PATTERN = b"\xff\xff\xfd"
BROADCAST_ID = 0xFE
MAX_ID = 0xFC
MAX_PACKET_LENGTH = 1024  # bytes on the wire, as dynamixel-sdk's TX/RX buffers

# Instructions
PING = 0x01
READ = 0x02
WRITE = 0x03
REG_WRITE = 0x04
ACTION = 0x05
FACTORY_RESET = 0x06
REBOOT = 0x08
STATUS = 0x55
SYNC_READ = 0x82
SYNC_WRITE = 0x83
BULK_READ = 0x92
BULK_WRITE = 0x93

# Status packet error byte: bit 7 is the hardware alert, the low bits a result code.
ERR_ALERT = 0x80
ERR_RESULT_FAIL = 0x01
ERR_INSTRUCTION = 0x02
ERR_CRC = 0x03
ERR_DATA_RANGE = 0x04
ERR_DATA_LENGTH = 0x05
ERR_DATA_LIMIT = 0x06
ERR_ACCESS = 0x07


def _crc_table() -> tuple[int, ...]:
    table = []
    for byte in range(256):
        crc = byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x8005) if crc & 0x8000 else (crc << 1)
        table.append(crc & 0xFFFF)
    return tuple(table)


_CRC_TABLE = _crc_table()


def crc16(data: bytes | bytearray) -> int:
    """CRC-16 of protocol 2.0 (polynomial 0x8005, initial value 0, not reflected)."""
    crc = 0
    for byte in data:
        crc = ((crc << 8) ^ _CRC_TABLE[((crc >> 8) ^ byte) & 0xFF]) & 0xFFFF
    return crc


def stuff(body: bytes | bytearray) -> bytes:
    """Insert ``FD`` after every ``FF FF FD`` of ``body`` (instruction and parameters)."""
    out = bytearray()
    for byte in body:
        out.append(byte)
        if out[-3:] == STUFF_PATTERN:
            out.append(0xFD)
    return bytes(out)


def unstuff(body: bytes | bytearray) -> bytes:
    """Remove the ``FD`` that follows every ``FF FF FD`` of a stuffed ``body``."""
    out = bytearray()
    i = 0
    while i < len(body):
        out.append(body[i])
        if out[-3:] == STUFF_PATTERN and i + 1 < len(body) and body[i + 1] == 0xFD:
            i += 1  # the stuffing byte
        i += 1
    return bytes(out)


def encode(device_id: int, instruction: int, params: bytes | bytearray = b"") -> bytes:
    """A complete packet: header, ID, length, stuffed instruction + parameters, CRC."""
    if not 0 <= device_id <= BROADCAST_ID:
        raise ValueError(f"device id must be in [0, {BROADCAST_ID}], got {device_id}")
    body = stuff(bytes([instruction]) + bytes(params))
    length = len(body) + 2
    packet = HEADER + bytes([device_id, length & 0xFF, length >> 8]) + body
    if len(packet) + 2 > MAX_PACKET_LENGTH:
        raise ValueError(f"packet of {len(packet) + 2} bytes exceeds {MAX_PACKET_LENGTH} bytes")
    crc = crc16(packet)
    return packet + bytes([crc & 0xFF, crc >> 8])


def encode_status(device_id: int, error: int, data: bytes | bytearray = b"") -> bytes:
    """A status packet of ``device_id`` with ``error`` byte and ``data`` parameters."""
    return encode(device_id, STATUS, bytes([error]) + bytes(data))


@dataclass(frozen=True)
class Packet:
    """A decoded packet; ``params`` are unstuffed (for a status packet: error byte, then data)."""

    device_id: int
    instruction: int
    params: bytes

    @property
    def error(self) -> int:
        """Error byte of a status packet."""
        return self.params[0]

    @property
    def data(self) -> bytes:
        """Data of a status packet (parameters after the error byte)."""
        return self.params[1:]


@dataclass(frozen=True)
class CorruptPacket:
    """A packet whose CRC did not match; ``device_id`` as read from its (unverified) header."""

    device_id: int
    instruction: int


class PacketDecoder:
    """Incremental decoder: :meth:`feed` bytes as they arrive, get packets as they complete.

    Bytes before a header are discarded; a packet with a wrong CRC yields a :class:`CorruptPacket`
    and decoding resumes after its first header byte.
    """

    def __init__(self) -> None:
        self._buf = bytearray()

    def feed(self, data: bytes) -> Iterator[Packet | CorruptPacket]:
        self._buf += data
        while True:
            start = self._buf.find(HEADER)
            if start < 0:
                # keep a possible partial header at the end
                del self._buf[: max(0, len(self._buf) - (len(HEADER) - 1))]
                return
            del self._buf[:start]
            if len(self._buf) < 8:
                return
            length = self._buf[5] | (self._buf[6] << 8)
            total = 7 + length
            if length < 3 or total > MAX_PACKET_LENGTH:
                del self._buf[0]
                continue
            if len(self._buf) < total:
                return
            raw = bytes(self._buf[:total])
            crc = raw[-2] | (raw[-1] << 8)
            if crc16(raw[:-2]) != crc:
                del self._buf[0]
                yield CorruptPacket(raw[4], raw[7])
                continue
            del self._buf[:total]
            body = unstuff(raw[7:-2])
            yield Packet(raw[4], body[0], body[1:])
