"""Protocol 2.0 codec of the virtual robot against dynamixel-sdk's own packet construction."""

from __future__ import annotations

import random

import pytest
from dynamixel_sdk import COMM_RX_CORRUPT, COMM_SUCCESS, Protocol2PacketHandler

from oripixel_gym.real import protocol as P


class CapturePort:
    """The part of PortHandler that the SDK's packet handler touches: records what it writes."""

    def __init__(self, incoming: bytes = b""):
        self.is_using = False
        self.written: list[bytes] = []
        self.incoming = bytearray(incoming)
        self.baudrate = 1_000_000

    def clearPort(self):  # noqa: N802
        pass

    def writePort(self, packet):  # noqa: N802
        self.written.append(bytes(packet))
        return len(packet)

    def readPort(self, length):  # noqa: N802
        out = bytes(self.incoming[:length])
        del self.incoming[:length]
        return out

    def setPacketTimeout(self, length):  # noqa: N802
        pass

    def setPacketTimeoutMillis(self, ms):  # noqa: N802
        pass

    def isPacketTimeout(self):  # noqa: N802
        return not self.incoming

    def getBaudRate(self):  # noqa: N802
        return self.baudrate


def sdk_tx(build) -> bytes:
    """The bytes the SDK sends for ``build(ph, port)``."""
    port, ph = CapturePort(), Protocol2PacketHandler()
    build(ph, port)
    assert port.written, "the SDK sent nothing"
    return port.written[0]


def decode_one(data: bytes) -> P.Packet:
    packets = list(P.PacketDecoder().feed(data))
    assert len(packets) == 1 and isinstance(packets[0], P.Packet), packets
    return packets[0]


def test_crc_matches_sdk():
    ph = Protocol2PacketHandler()
    rng = random.Random(1)
    for _ in range(200):
        data = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 40)))
        assert P.crc16(data) == ph.updateCRC(0, list(data), len(data))
    # the worked example of the maker's manual: PING to ID 1
    assert P.encode(1, P.PING) == bytes.fromhex("FFFFFD0001030001 19 4E".replace(" ", ""))


@pytest.mark.parametrize("body", [b"\x01\x02", b"\xff\xff\xfd", b"\xff\xff\xfd\xfd", b"\x00\xff\xff\xfd\xff\xff\xfd\x01",
                                  b"\xff\xff\xff\xfd"])
def test_stuffing_round_trip_and_matches_sdk(body):
    stuffed = P.stuff(body)
    assert P.unstuff(stuffed) == body
    assert P.STUFF_PATTERN not in stuffed.replace(b"\xff\xff\xfd\xfd", b"")
    # the SDK's addStuffing on an instruction packet with these parameters
    ph = Protocol2PacketHandler()
    packet = [0xFF, 0xFF, 0xFD, 0x00, 1, 0, 0, P.WRITE] + list(body) + [0, 0]
    length = len(body) + 3
    packet[5], packet[6] = length & 0xFF, length >> 8
    sdk = ph.addStuffing(packet)
    assert bytes(sdk[7:-2]) == P.stuff(bytes([P.WRITE]) + body)


def test_instruction_packets_equal_sdk():
    cases = [
        (lambda ph, port: ph.ping(port, 7), P.encode(7, P.PING)),
        (lambda ph, port: ph.readTxRx(port, 3, 37, 2), P.encode(3, P.READ, bytes([37, 0, 2, 0]))),
        (lambda ph, port: ph.write1ByteTxRx(port, 12, 24, 1), P.encode(12, P.WRITE, bytes([24, 0, 1]))),
        (lambda ph, port: ph.write2ByteTxOnly(port, 5, 30, 0x03FF), P.encode(5, P.WRITE, bytes([30, 0, 0xFF, 0x03]))),
        (lambda ph, port: ph.syncWriteTxOnly(port, 30, 2, [1, 0xFF, 0x03, 2, 0x10, 0x02], 6),
         P.encode(P.BROADCAST_ID, P.SYNC_WRITE, bytes([30, 0, 2, 0, 1, 0xFF, 0x03, 2, 0x10, 0x02]))),
        (lambda ph, port: ph.syncReadTx(port, 37, 2, [1, 2, 3], 3, False),
         P.encode(P.BROADCAST_ID, P.SYNC_READ, bytes([37, 0, 2, 0, 1, 2, 3]))),
    ]
    for build, ours in cases:
        assert sdk_tx(build) == ours
        decoded = decode_one(ours)
        assert P.encode(decoded.device_id, decoded.instruction, decoded.params) == ours


def test_params_with_header_pattern_decode_stuffed_or_as_the_sdk_sends_them():
    """dynamixel-sdk 4.1.0 drops the result of ``addStuffing`` when stuffing lengthens a packet, so it
    sends FF FF FD inside parameters unstuffed (CRC over what it sends). The decoder reads both."""
    params = [7, 0xFF, 0xFF, 0xFD, 8, 0x10, 0x02]
    sdk_wire = sdk_tx(lambda ph, port: ph.syncWriteTxOnly(port, 30, 2, params[:6], 6))
    ours = P.encode(P.BROADCAST_ID, P.SYNC_WRITE, bytes([30, 0, 2, 0] + params[:6]))
    assert len(ours) == len(sdk_wire) + 1 and sdk_wire != ours  # one stuffing byte
    for wire in (sdk_wire, ours):
        packet = decode_one(wire)
        assert packet.instruction == P.SYNC_WRITE and packet.params == bytes([30, 0, 2, 0] + params[:6])


def test_goal_positions_never_need_stuffing():
    """Goal positions are <= 1023 (high byte <= 3), so a sync write of them never holds FF FF FD."""
    ids_and_goals = [b for sid in range(1, 76) for b in (sid, 0xFF, 0x03)]
    wire = sdk_tx(lambda ph, port: ph.syncWriteTxOnly(port, 30, 2, ids_and_goals, len(ids_and_goals)))
    assert P.STUFF_PATTERN not in wire[4:]


@pytest.mark.parametrize("data", [b"\x5e\x01\x1e", b"\xff\xff\xfd", b"\xff\xff\xfd\xfd\x00", b""])
def test_sdk_reads_our_status_packets(data):
    ph = Protocol2PacketHandler()
    port = CapturePort(b"\x00\x13garbage" + P.encode_status(9, 0, data))
    port.is_using = True
    rx, result = ph.rxPacket(port, False)
    assert result == COMM_SUCCESS
    assert rx[4] == 9 and rx[7] == P.STATUS and rx[8] == 0
    assert bytes(rx[9:9 + len(data)]) == data


def test_sdk_rejects_corrupted_status():
    ph = Protocol2PacketHandler()
    packet = bytearray(P.encode_status(9, 0, b"\x01\x02"))
    packet[-1] ^= 0xFF
    port = CapturePort(bytes(packet))
    port.is_using = True
    _, result = ph.rxPacket(port, False)
    assert result == COMM_RX_CORRUPT


def test_sdk_ping_reads_model_number_and_error_byte():
    ph = Protocol2PacketHandler()

    class Answering(CapturePort):
        def writePort(self, packet):  # noqa: N802
            self.incoming += P.encode_status(4, P.ERR_ALERT, bytes([350 & 0xFF, 350 >> 8, 30]))
            return super().writePort(packet)

    model, result, error = ph.ping(Answering(), 4)
    assert (model, result, error) == (350, COMM_SUCCESS, P.ERR_ALERT)


def test_decoder_streams_split_garbage_and_corrupt():
    good = [P.encode_status(i, 0, bytes([i, 0xFF, 0xFF, 0xFD])) for i in (1, 2, 3)]
    bad = bytearray(P.encode(5, P.READ, bytes([37, 0, 2, 0])))
    bad[-2] ^= 0x01
    stream = b"\xff\xff" + good[0] + b"\x00\xfd" + bytes(bad) + good[1] + good[2]
    decoder = P.PacketDecoder()
    out = []
    for i in range(0, len(stream), 3):  # bytes arrive in small pieces
        out += list(decoder.feed(stream[i:i + 3]))
    kinds = [type(p).__name__ for p in out]
    assert kinds == ["Packet", "CorruptPacket", "Packet", "Packet"]
    assert out[1].device_id == 5 and out[1].instruction == P.READ
    assert [p.device_id for p in out if isinstance(p, P.Packet)] == [1, 2, 3]
    assert out[0].error == 0 and out[0].data == bytes([1, 0xFF, 0xFF, 0xFD])


def test_encode_rejects_bad_ids_and_oversize():
    with pytest.raises(ValueError, match="device id"):
        P.encode(300, P.PING)
    with pytest.raises(ValueError, match="exceeds"):
        P.encode(1, P.WRITE, bytes(1100))
