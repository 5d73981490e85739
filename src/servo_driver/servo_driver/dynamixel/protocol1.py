"""Dynamixel Protocol 1.0 (AX and MX servos), written from the protocol's description: the
instructions, the status error bits, and the framing the emulator needs (the driver uses the
official dynamixel-sdk): header FF FF, ID, length, instruction or error, parameters, checksum
= ~(ID + length + ... ) & 0xFF. No byte stuffing, no sync read: the driver reads each servo in
turn and writes all goals in one SYNC WRITE. The control tables are the model files'.
"""

from __future__ import annotations

from servo_driver.dynamixel.protocol2 import FrameParser

HEADER = bytes([0xFF, 0xFF])
PING, READ, WRITE, SYNC_WRITE = 0x01, 0x02, 0x03, 0x83
BROADCAST = 0xFE

# the error byte of every status packet
INPUT_VOLTAGE_ERROR = 1 << 0
ANGLE_LIMIT_ERROR = 1 << 1
OVERHEATING_ERROR = 1 << 2
RANGE_ERROR = 1 << 3
CHECKSUM_ERROR = 1 << 4
OVERLOAD_ERROR = 1 << 5
INSTRUCTION_ERROR = 1 << 6

def checksum(body: bytes) -> int:
    return ~sum(body) & 0xFF


def packet(servo_id: int, instruction: int, parameters: bytes = b"") -> bytes:
    body = bytes([servo_id, len(parameters) + 2, instruction]) + parameters
    return HEADER + body + bytes([checksum(body)])


def status(servo_id: int, error: int, parameters: bytes = b"") -> bytes:
    return packet(servo_id, error, parameters)  # the error byte sits where the instruction was


class Parser(FrameParser):
    header, length_end = HEADER, 4

    def frame_length(self, head: bytearray) -> int:
        return 4 + head[3]

    def decode(self, frame: bytes) -> tuple:
        if checksum(frame[2:-1]) != frame[-1]:
            return ("crc", frame[2])
        return (frame[2], frame[4], frame[5:-1])
