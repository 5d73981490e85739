"""The Protocol 1.0 servos of the bus emulator: an AX/MX control table moving toward its goal,
and the instructions the driver uses (PING, READ, WRITE, SYNC WRITE)."""

from __future__ import annotations

import struct
from collections.abc import Callable
from dataclasses import dataclass, field

from servo_driver.dynamixel import protocol1 as p1
from servo_driver.dynamixel.control_table import Entry
from servo_driver.dynamixel.models import MODELS, Model

FIRMWARE = 38


@dataclass
class EmulatedServo1:
    id: int
    model: Model = field(default_factory=lambda: MODELS["AX-12A"])
    speed: float = 5.5  # rad/s no-load (AX-12A: 59 rpm at 12 V)
    table: bytearray = field(default_factory=lambda: bytearray(p1.TABLE_SIZE))
    silent: bool = False
    hardware_error: int = 0  # the error byte of every status packet
    GOAL: Entry = p1.GOAL_POSITION

    def __post_init__(self) -> None:
        self.position = float(self.model.center_tick)
        self.model_number = self.model.number
        self.set(p1.MODEL_NUMBER, self.model.number)
        self.set(p1.FIRMWARE_VERSION, FIRMWARE)
        self.set(p1.ID, self.id)
        self.set(p1.BAUD_RATE, 1)
        self.set(p1.RETURN_DELAY_TIME, 250)
        self.set(p1.CCW_ANGLE_LIMIT, self.model.max_tick)
        self.set(p1.TEMPERATURE_LIMIT, 70)
        self.set(p1.STATUS_RETURN_LEVEL, 2)
        self.set(p1.SHUTDOWN, p1.OVERHEATING_ERROR | p1.OVERLOAD_ERROR)
        self.set(p1.PRESENT_VOLTAGE, 120)
        self.set(p1.PRESENT_TEMPERATURE, 36)
        self.set(p1.GOAL_POSITION, self.model.center_tick)
        self.set(p1.PRESENT_POSITION, self.model.center_tick)

    @property
    def return_delay(self) -> float:
        return self.get(p1.RETURN_DELAY_TIME) * 2e-6

    @property
    def error_byte(self) -> int:
        return self.hardware_error

    def get(self, entry: Entry) -> int:
        return int.from_bytes(self.table[entry.address: entry.address + entry.size], "little")

    def set(self, entry: Entry, value: int) -> None:
        self.table[entry.address: entry.address + entry.size] = (value & ((1 << (8 * entry.size)) - 1)).to_bytes(entry.size, "little")

    def inject_error(self, bits: int) -> None:
        self.hardware_error = bits
        if bits & self.get(p1.SHUTDOWN):
            self.set(p1.TORQUE_ENABLE, 0)
        if bits & p1.OVERHEATING_ERROR:
            self.set(p1.PRESENT_TEMPERATURE, 75)
        if bits & p1.INPUT_VOLTAGE_ERROR:
            self.set(p1.PRESENT_VOLTAGE, 80)

    def write(self, address: int, data: bytes) -> int:
        if address + len(data) > p1.TABLE_SIZE:
            return p1.RANGE_ERROR
        self.table[address: address + len(data)] = data
        if self.hardware_error & self.get(p1.SHUTDOWN):
            self.set(p1.TORQUE_ENABLE, 0)  # shutdown keeps torque off until power is cycled
        return 0

    def step(self, dt: float) -> None:
        goal = float(self.get(p1.GOAL_POSITION))
        move = 0.0
        if self.get(p1.TORQUE_ENABLE):
            reach = self.speed / self.model.rad_per_tick * dt
            move = max(-reach, min(reach, goal - self.position))
            self.position += move
        self.set(p1.PRESENT_POSITION, int(round(self.position)))
        speed = abs(move) * self.model.rad_per_tick / dt / self.model.rad_s_per_velocity_unit if dt > 0 else 0.0
        self.set(p1.PRESENT_SPEED, min(1023, int(round(speed))) | (0x400 if move < 0 else 0))


def handle(servos: Callable[[int], list[EmulatedServo1]], send: Callable[[EmulatedServo1, bytes], None],
           log_goal: Callable[[EmulatedServo1, int, bytes], None], servo_id: int, instruction: int, params: bytes) -> None:
    """Answer one Protocol 1.0 instruction packet; ``servos(id)`` gives the answering targets."""
    if instruction == p1.PING:
        for servo in servos(servo_id):
            send(servo, p1.status(servo.id, servo.error_byte))
    elif instruction == p1.READ:
        address, size = params[0], params[1]
        for servo in servos(servo_id):
            send(servo, p1.status(servo.id, servo.error_byte, bytes(servo.table[address: address + size])))
    elif instruction == p1.WRITE:
        for servo in servos(servo_id):
            error = servo.write(params[0], params[1:])
            log_goal(servo, params[0], params[1:])
            if servo_id != p1.BROADCAST:
                send(servo, p1.status(servo.id, error or servo.error_byte))
    elif instruction == p1.SYNC_WRITE:
        address, size = struct.unpack("<BB", params[:2])
        for k in range(2, len(params), size + 1):
            for servo in servos(params[k]):
                data = params[k + 1: k + 1 + size]
                servo.write(address, data)
                log_goal(servo, address, data)
    else:
        for servo in servos(servo_id):
            send(servo, p1.status(servo.id, p1.INSTRUCTION_ERROR))
