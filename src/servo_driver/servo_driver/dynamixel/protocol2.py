"""Dynamixel Protocol 2.0 framing, written from the protocol's description (for the emulator;
the driver uses the official dynamixel-sdk): header FF FF FD 00, ID, length, instruction,
parameters, CRC-16 (polynomial 0x8005), and byte stuffing (FF FF FD -> FF FF FD FD)."""

from __future__ import annotations

HEADER = bytes([0xFF, 0xFF, 0xFD, 0x00])
PING, READ, WRITE, REBOOT, STATUS = 0x01, 0x02, 0x03, 0x08, 0x55
SYNC_READ, SYNC_WRITE, BULK_READ, BULK_WRITE = 0x82, 0x83, 0x92, 0x93
BROADCAST = 0xFE
ERR_CRC, ERR_INSTRUCTION, ERR_ACCESS = 0x03, 0x02, 0x07
ALERT = 0x80


def _crc_table() -> tuple[int, ...]:
    table = []
    for byte in range(256):
        crc = byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x8005) if crc & 0x8000 else crc << 1
        table.append(crc & 0xFFFF)
    return tuple(table)


_CRC_TABLE = _crc_table()  # a byte at a time: the emulator must answer as fast as a servo


def crc16(data: bytes) -> int:
    crc = 0
    for byte in data:
        crc = ((crc << 8) & 0xFFFF) ^ _CRC_TABLE[(crc >> 8) ^ byte]
    return crc


def stuff(payload: bytes) -> bytes:
    return payload.replace(b"\xff\xff\xfd", b"\xff\xff\xfd\xfd")


def unstuff(payload: bytes) -> bytes:
    return payload.replace(b"\xff\xff\xfd\xfd", b"\xff\xff\xfd")


def packet(servo_id: int, instruction: int, parameters: bytes = b"") -> bytes:
    body = stuff(bytes([instruction]) + parameters)
    length = len(body) + 2
    head = HEADER + bytes([servo_id, length & 0xFF, length >> 8])
    crc = crc16(head + body)
    return head + body + bytes([crc & 0xFF, crc >> 8])


def status(servo_id: int, error: int, parameters: bytes = b"") -> bytes:
    return packet(servo_id, STATUS, bytes([error]) + parameters)


class FrameParser:
    """Feeds bytes, yields (id, instruction, parameters) or ("crc", id) for a corrupt packet.

    The scan both protocols share: find the header, wait for the length field and the whole
    frame, check it; a protocol gives its header, where its length field ends, the frame length
    that field gives, and how to check and decode a frame."""

    header: bytes = b""
    length_end = 0  # bytes up to and including the length field

    def __init__(self) -> None:
        self.buffer = bytearray()

    def frame_length(self, head: bytearray) -> int:
        raise NotImplementedError

    def decode(self, frame: bytes) -> tuple:
        raise NotImplementedError

    def feed(self, data: bytes) -> list[tuple]:
        self.buffer += data
        out: list[tuple] = []
        while True:
            start = self.buffer.find(self.header)
            if start < 0:
                del self.buffer[: max(0, len(self.buffer) - len(self.header) + 1)]
                return out
            del self.buffer[:start]
            if len(self.buffer) < self.length_end:
                return out
            size = self.frame_length(self.buffer)
            if len(self.buffer) < size:
                return out
            frame = bytes(self.buffer[:size])
            del self.buffer[:size]
            out.append(self.decode(frame))


class Parser(FrameParser):
    header, length_end = HEADER, 7

    def frame_length(self, head: bytearray) -> int:
        return 7 + (head[5] | head[6] << 8)

    def decode(self, frame: bytes) -> tuple:
        if crc16(frame[:-2]) != (frame[-2] | frame[-1] << 8):
            return ("crc", frame[4])
        body = unstuff(frame[7:-2])
        return (frame[4], body[0], body[1:])
