"""Dynamixel Protocol 1.0 (AX and MX servos), written from the protocol's description: the
control table entries the driver and the emulator use, the status error bits, and the framing
the emulator needs (the driver uses the official dynamixel-sdk): header FF FF, ID, length,
instruction or error, parameters, checksum = ~(ID + length + ... ) & 0xFF. No byte stuffing,
no sync read: the driver reads each servo in turn and writes all goals in one SYNC WRITE.
"""

from __future__ import annotations

from servo_driver.dynamixel.control_table import Entry
from servo_driver.dynamixel.protocol2 import FrameParser

HEADER = bytes([0xFF, 0xFF])
PING, READ, WRITE, SYNC_WRITE = 0x01, 0x02, 0x03, 0x83
BROADCAST = 0xFE

MODEL_NUMBER = Entry(0, 2)
FIRMWARE_VERSION = Entry(2, 1)
ID = Entry(3, 1)
BAUD_RATE = Entry(4, 1)
RETURN_DELAY_TIME = Entry(5, 1)  # x 2 us
CW_ANGLE_LIMIT = Entry(6, 2)
CCW_ANGLE_LIMIT = Entry(8, 2)
TEMPERATURE_LIMIT = Entry(11, 1)
STATUS_RETURN_LEVEL = Entry(16, 1)
SHUTDOWN = Entry(18, 1)
TORQUE_ENABLE = Entry(24, 1)
GOAL_POSITION = Entry(30, 2)
MOVING_SPEED = Entry(32, 2)  # 0: as fast as the servo can (the executor shapes the motion)
PRESENT_POSITION = Entry(36, 2)
PRESENT_SPEED = Entry(38, 2)  # bits 0-9 magnitude, bit 10 set: clockwise
PRESENT_LOAD = Entry(40, 2)  # bits 0-9 in 0.1 % of the maximum torque, bit 10 set: clockwise
PRESENT_VOLTAGE = Entry(42, 1)  # 0.1 V
PRESENT_TEMPERATURE = Entry(43, 1)  # deg C
TABLE_SIZE = 50

BAUD_RATES = {9600: 207, 57600: 34, 115200: 16, 500000: 3, 1000000: 1, 2250000: 250, 2500000: 251, 3000000: 252}

# one read a cycle per servo: position, speed, load, voltage and temperature (8 bytes)
STATE_BLOCK = Entry(PRESENT_POSITION.address, PRESENT_TEMPERATURE.address + 1 - PRESENT_POSITION.address)

# the error byte of every status packet
INPUT_VOLTAGE_ERROR = 1 << 0
ANGLE_LIMIT_ERROR = 1 << 1
OVERHEATING_ERROR = 1 << 2
RANGE_ERROR = 1 << 3
CHECKSUM_ERROR = 1 << 4
OVERLOAD_ERROR = 1 << 5
INSTRUCTION_ERROR = 1 << 6
HARDWARE_ERRORS = {INPUT_VOLTAGE_ERROR: "input_voltage", OVERHEATING_ERROR: "overheating", OVERLOAD_ERROR: "overload"}


def hardware_error_names(error: int) -> list[str]:
    """The servo's own faults in a status error byte (not the errors of the instruction)."""
    return [name for bit, name in HARDWARE_ERRORS.items() if error & bit]


def sign_magnitude(value: int) -> int:
    """Present speed and load: bit 10 is the direction (set: clockwise, negative here)."""
    return -(value & 0x3FF) if value & 0x400 else value & 0x3FF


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
