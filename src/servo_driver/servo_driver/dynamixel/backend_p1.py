"""The Protocol 1.0 profile (AX and MX servos) of the Dynamixel backend, on the same dynamixel-sdk.

Protocol 1.0 has no sync read: each cycle reads every servo in turn (one READ of position,
speed, load, voltage and temperature, 8 bytes) and writes all goals in one SYNC WRITE. Every
status packet carries the servo's error byte, so hardware errors (input voltage, overheating,
overload) come with the states and need no polling. At 1 Mbps, 20 servos take about 5 ms of
bus time a cycle; on a USB adapter each read also waits for its latency timer (set it to 1 ms).
"""

from __future__ import annotations

from typing import ClassVar

import dynamixel_sdk as sdk

from servo_driver.dynamixel import control_table as ct
from servo_driver.dynamixel import protocol1 as p1
from servo_driver.dynamixel.backend import DynamixelBackend
from servo_driver.dynamixel.config import BusConfig
from servo_driver.dynamixel.units import ticks_to_rad

LOAD_UNIT = 0.001  # of the stall torque


class Protocol1Backend(DynamixelBackend):
    TORQUE_ENABLE: ClassVar[ct.Entry] = p1.TORQUE_ENABLE
    GOAL_POSITION: ClassVar[ct.Entry] = p1.GOAL_POSITION

    def _set_up_servos(self) -> None:
        """With torque off: no return delay, moving speed 0 (the servo's fastest: the executor
        shapes the motion). Joint mode is the servos' default and is left as configured."""
        for servo in self.bus.servos:
            self._write(servo.id, p1.TORQUE_ENABLE, 0)
            self._write(servo.id, p1.RETURN_DELAY_TIME, self.bus.return_delay_time)
            self._write(servo.id, p1.MOVING_SPEED, 0)

    def _make_groups(self) -> None:
        port = self._port()
        self._goal_writer = sdk.GroupSyncWrite(port, self.packet, p1.GOAL_POSITION.address, p1.GOAL_POSITION.size)
        self._torque_writer = sdk.GroupSyncWrite(port, self.packet, p1.TORQUE_ENABLE.address, 1)
        self._housekeeping_reads = []

    def _housekeeping(self) -> None:
        pass  # voltage and temperature come with the states, errors with every status packet

    def _read_replies(self) -> dict[int, tuple[int, bytes]]:
        port, block = self._port(), p1.STATE_BLOCK
        got = {}
        for servo_id in self._ids:
            if servo_id in self.disabled:
                continue
            data, result, error = self.packet.readTxRx(port, servo_id, block.address, block.size)
            if result == sdk.COMM_SUCCESS and len(data) == block.size:
                got[servo_id] = (int(error), bytes(data))
        return got

    def _decode(self, k: int, error: int, data: bytes) -> None:
        def field_(entry: ct.Entry) -> int:
            offset = entry.address - p1.STATE_BLOCK.address
            return int.from_bytes(data[offset: offset + entry.size], "little")

        self._position[k] = ticks_to_rad(field_(p1.PRESENT_POSITION), self.direction[k], self.offset[k], self._rad_per_tick[k], self._center[k])
        # counter-clockwise is positive, as the position ticks grow
        self._velocity[k] = p1.sign_magnitude(field_(p1.PRESENT_SPEED)) * self._velocity_unit[k] / self.direction[k]
        self._effort[k] = p1.sign_magnitude(field_(p1.PRESENT_LOAD)) * LOAD_UNIT * self._stall_torque[k] / self.direction[k]
        self._voltage[k] = field_(p1.PRESENT_VOLTAGE) * 0.1
        self._temperature[k] = field_(p1.PRESENT_TEMPERATURE)
        self._check_error_bits(k, error & sum(p1.HARDWARE_ERRORS))

    @staticmethod
    def _error_names(bits: int) -> list[str]:
        return p1.hardware_error_names(bits)


def make_backend(robot: object, bus: BusConfig, **options: object) -> DynamixelBackend:
    """The backend for the bus's protocol: 2.0 (X series) or 1.0 (AX, MX)."""
    kind = Protocol1Backend if bus.protocol == 1.0 else DynamixelBackend
    return kind(robot, bus, **options)  # type: ignore[arg-type]
