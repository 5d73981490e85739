"""The Protocol 1.0 servos of the bus emulator: an AX/MX control table (its model file) moving
toward its goal, and the instructions the driver uses (PING, READ, WRITE, SYNC WRITE)."""

from __future__ import annotations

import struct
from collections.abc import Callable
from dataclasses import dataclass

from servo_driver.dynamixel import protocol1 as p1
from servo_driver.dynamixel.models import Entry, Model

FIRMWARE = 38


@dataclass
class EmulatedServo1:
    """A Protocol 1.0 servo: its model's control table, moving toward its goal at ``speed``."""

    id: int
    model: Model
    speed: float = 5.5  # rad/s no-load (AX-12A: 59 rpm at 12 V)
    silent: bool = False
    hardware_error: int = 0  # the error byte of every status packet

    def __post_init__(self) -> None:
        m = self.model
        self.table = bytearray(m.table_size)
        self.position = float(m.center_tick)
        self.model_number = m.number
        self.GOAL = m.entry("goal_position")
        for name, value in (("model_number", m.number), ("firmware_version", FIRMWARE), ("id", self.id),
                            ("baud_rate", m.baud_rates[1_000_000]), ("return_delay_time", 250), ("ccw_angle_limit", m.max_tick),
                            ("temperature_limit", 70), ("status_return_level", 2), ("shutdown", m.error_bits("overheating", "overload")),
                            ("present_voltage", 120), ("present_temperature", 36),
                            ("goal_position", m.center_tick), ("present_position", m.center_tick)):
            self.set(m.entry(name), value)

    @property
    def return_delay(self) -> float:
        return self.get(self.model.entry("return_delay_time")) * 2e-6

    @property
    def error_byte(self) -> int:
        return self.hardware_error

    def get(self, entry: Entry) -> int:
        return int.from_bytes(self.table[entry.address: entry.address + entry.size], "little")

    def set(self, entry: Entry, value: int) -> None:
        self.table[entry.address: entry.address + entry.size] = (value & ((1 << (8 * entry.size)) - 1)).to_bytes(entry.size, "little")

    def inject_error(self, names: tuple[str, ...]) -> None:
        m = self.model
        self.hardware_error = m.error_bits(*names)
        if self.hardware_error & self.get(m.entry("shutdown")):
            self.set(m.entry("torque_enable"), 0)
        if "overheating" in names:
            self.set(m.entry("present_temperature"), 75)
        if "input_voltage" in names:
            self.set(m.entry("present_voltage"), 80)

    def write(self, address: int, data: bytes) -> int:
        m = self.model
        if address + len(data) > m.table_size:
            return p1.RANGE_ERROR
        self.table[address: address + len(data)] = data
        if self.hardware_error & self.get(m.entry("shutdown")):
            self.set(m.entry("torque_enable"), 0)  # shutdown keeps torque off until power is cycled
        return 0

    def step(self, dt: float) -> None:
        m = self.model
        goal = float(self.get(self.GOAL))
        move = 0.0
        if self.get(m.entry("torque_enable")):
            reach = self.speed / m.rad_per_tick * dt
            move = max(-reach, min(reach, goal - self.position))
            self.position += move
        self.set(m.entry("present_position"), int(round(self.position)))
        speed = abs(move) * m.rad_per_tick / dt / m.rad_s_per_velocity_unit if dt > 0 else 0.0
        self.set(m.entry("present_speed"), min(1023, int(round(speed))) | (0x400 if move < 0 else 0))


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
