"""The Dynamixel backend on the official dynamixel-sdk, for either protocol.

connect: open the port at the configured baud rate (and warn, with the fix, when the USB
latency timer is above 1 ms); configure: ping every servo and check its model number, then
write, with torque off, what its model file's ``set_up`` says (position control, no return
delay, no profile: the executor shapes the motion). Each cycle: the protocol's reads
(protocols.py: a sync read on 2.0, one read a servo on 1.0), one SYNC WRITE of the goals, then the
protocol's housekeeping. Registers are decoded from the model files (models.py) by their unit.
A bus that stops answering for ``lost_after`` seconds (a streak of failed reads that long), or a
port that errors with the device gone (cable pulled), is a fatal fault; ``recover()`` reopens
the port.
"""

from __future__ import annotations

import os
import termios
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

import dynamixel_sdk as sdk
import numpy as np
import serial

from dance_description import RobotDescription
from servo_driver.backend import Backend, Fault, JointStates, ServoStatus
from servo_driver.dynamixel.config import BusConfig
from servo_driver.dynamixel.models import Entry, Field, Model
from servo_driver.dynamixel.protocols import for_protocol
from servo_driver.dynamixel.units import rad_to_ticks, ticks_to_rad
from servo_driver.errors import BackendError

PORT_ERRORS = (serial.SerialException, OSError, termios.error)  # what a vanished device raises
WAKE_EARLY = 0.001  # s before a control tick that the loop stops sleeping and spins
SETUP_TRIES = 3  # a dropped packet at start-up is retried before a servo counts as missing
MISSING_SHARE = 0.25  # of the servos missing in one cycle beyond which it is the bus, not the servos


def latency_timer_ms(port: str) -> int | None:
    """The FTDI USB latency timer of ``port`` (Linux sysfs), or None where there is none."""
    name = Path(os.path.realpath(port)).name
    path = Path(f"/sys/bus/usb-serial/devices/{name}/latency_timer")
    try:
        return int(path.read_text().strip())
    except (OSError, ValueError):
        return None


@dataclass
class DynamixelBackend(Backend):
    robot: RobotDescription
    bus: BusConfig
    lost_after: float = 0.1  # s without an answer before the bus counts as lost
    poll_group: int = 5  # servos per housekeeping read (one read per cycle, Protocol 2.0)
    missing_after: int = 5  # cycles a servo may miss while the others answer before it is a fault
    warnings: list[str] = field(default_factory=list)
    name: ClassVar[str] = "dynamixel"

    def __post_init__(self) -> None:
        Backend.__init__(self, self.robot.joints.names)
        self.ids, self.direction, self.offset = self.bus.arrays(self.joint_names)
        self.servo_ids = [int(servo_id) for servo_id in self.ids]
        self.index = {servo_id: k for k, servo_id in enumerate(self.servo_ids)}
        self.models: list[Model] = self.bus.models(self.joint_names)
        self._rad_per_tick = np.array([m.rad_per_tick for m in self.models])
        self._center = np.array([m.center_tick for m in self.models])
        self._max_tick = np.array([m.max_tick for m in self.models])
        self._check_ranges(self.models)
        self.port: sdk.PortHandler | None = None
        self.packet = sdk.PacketHandler(self.bus.protocol)
        self.protocol = for_protocol(self.bus.protocol, self)
        n = len(self.joint_names)
        self._position = np.zeros(n)
        self._velocity = np.zeros(n)
        self._effort = np.zeros(n)
        self._voltage = np.full(n, np.nan)
        self._temperature = np.full(n, np.nan)
        self._errors = np.zeros(n, dtype=int)
        self._error_seen = np.zeros(n, dtype=int)  # bits of the last poll, not yet confirmed
        self._comm_errors = np.zeros(n, dtype=int)
        self._port_errors = 0
        self._missed = np.zeros(n, dtype=int)  # consecutive cycles without a reply
        self.latency = 0.016  # s, the USB latency timer (set at connect)
        self._silent_since: float | None = None  # first failed read of the current streak
        self._lost = False
        self.disabled: set[int] = set()  # servo IDs left out after a hardware error (continue_without)

    @property
    def lost(self) -> bool:
        return self._lost

    def _check_ranges(self, models: list) -> None:
        """Every joint's limits must map inside its servo's ticks: else goals would be clipped silently."""
        joints = self.robot.joints
        for bound in (joints.lower, joints.upper):
            ticks = self.direction * (bound - self.offset) / self._rad_per_tick + self._center
            for k in np.flatnonzero((ticks < 0) | (ticks > self._max_tick)):
                span = np.degrees((self._max_tick[k] + 1) * self._rad_per_tick[k])
                width = np.degrees(joints.upper[k] - joints.lower[k])
                fix = ("choose a servo with a wider range" if width > span else
                       f"set offset to {(joints.lower[k] + joints.upper[k]) / 2:.2f} rad to centre it")
                raise BackendError(
                    f"{self.bus.source}: joints.{self.joint_names[k]}: its limits [{np.degrees(joints.lower[k]):.0f}, "
                    f"{np.degrees(joints.upper[k]):.0f}] deg do not fit the {models[k].name}'s {span:.0f} deg range "
                    f"at offset {self.offset[k]:.2f} rad; {fix}")

    # -- set-up --
    def connect(self) -> None:
        port = self.bus.port
        if not os.path.exists(port):
            raise BackendError(f"serial port {port} does not exist: is the USB adapter plugged in? (config {self.bus.source})")
        self.port = sdk.PortHandler(port)
        try:
            opened = self.port.openPort() and self.port.setBaudRate(self.bus.baudrate)
        except PORT_ERRORS as error:
            raise BackendError(f"cannot open serial port {port}: {error}") from None
        if not opened:
            raise BackendError(f"cannot open serial port {port} at {self.bus.baudrate} baud")
        latency = latency_timer_ms(port)
        # where there is no latency timer to read (a pty, a non-FTDI adapter) assume the SDK's 16 ms
        self.latency = (latency if latency is not None else sdk.port_handler.LATENCY_TIMER) / 1000.0
        if latency is not None and latency > 1:
            name = Path(os.path.realpath(port)).name
            self.warnings.append(f"USB latency timer of {port} is {latency} ms (1 ms wanted for 100 Hz control); fix: "
                                 f"echo 1 | sudo tee /sys/bus/usb-serial/devices/{name}/latency_timer")
        self._lost = False
        self._silent_since = None

    def port_handler(self) -> sdk.PortHandler:
        if self.port is None:
            raise BackendError("Dynamixel backend used before connect()")
        return self.port

    def _write(self, servo_id: int, entry: Entry, value: int) -> None:
        write = {1: self.packet.write1ByteTxRx, 2: self.packet.write2ByteTxRx, 4: self.packet.write4ByteTxRx}[entry.size]
        for _ in range(SETUP_TRIES):
            result, error = write(self.port_handler(), servo_id, entry.address, value)
            if result == sdk.COMM_SUCCESS:
                return
        raise BackendError(f"servo {servo_id}: writing address {entry.address} failed: {self.packet.getTxRxResult(result)}")

    def configure(self) -> None:
        port = self.port_handler()
        missing, wrong = [], []
        for servo, model in zip(self.bus.servos_in(self.joint_names), self.models):
            for _ in range(SETUP_TRIES):
                try:
                    number, result, _ = self.packet.ping(port, servo.id)
                except IndexError:  # the SDK's Protocol 1.0 ping took a late, shorter reply for its model read
                    number, result = 0, sdk.COMM_RX_CORRUPT
                if result == sdk.COMM_SUCCESS:
                    break
            if result != sdk.COMM_SUCCESS:
                missing.append(f"{servo.joint} (ID {servo.id})")
            elif number != model.number:
                wrong.append(f"{servo.joint} (ID {servo.id}) is model {number}, config says {servo.model} ({model.number})")
        if missing or wrong:
            parts = ([f"no answer from {', '.join(missing)}"] if missing else []) + wrong
            raise BackendError(f"{self.bus.port}: {'; '.join(parts)}")
        self._set_up_servos()
        self.protocol.make_groups(port)
        self.read_states()
        self.protocol.poll_all()

    def _set_up_servos(self) -> None:
        """With torque off, what each model file's set_up says (None: the bus config's return delay)."""
        for servo_id, model in zip(self.servo_ids, self.models):
            for name, value in model.set_up:
                self._write(servo_id, model.entry(name), self.bus.return_delay_time if value is None else value)

    # -- the cycle --
    def _lose(self, why: str) -> None:
        if not self._lost:
            self._lost = True
            self.report_fault(Fault("bus", "communication", f"{self.bus.port}: {why}; commanding stopped", fatal=True))

    def _port_error(self, error: Exception, what: str) -> None:
        """A vanished device loses the bus at once. A port error while the device is still there
        (pyserial's "readiness to read but no data" under load) is one failed exchange: the bus
        is lost only if they go on for ``lost_after`` (the streak of failed reads)."""
        self._port_errors += 1
        if not os.path.exists(self.bus.port):
            self._lose(f"port error during {what} ({error}); the device is gone")

    def _sync_write(self, writer: sdk.GroupSyncWrite, values: dict[int, list[int]], what: str) -> int:
        """One GroupSyncWrite to every servo still in use."""
        writer.clearParam()
        for servo_id, data in values.items():
            if servo_id not in self.disabled:
                writer.addParam(servo_id, data)
        try:
            return int(writer.txPacket())
        except PORT_ERRORS as error:
            self._port_error(error, what)
            if self._lost:
                raise BackendError(f"{self.bus.port}: {what} failed: {error}") from None
            return int(sdk.COMM_TX_FAIL)

    def set_torque(self, enabled: bool) -> None:
        what = f"torque {'on' if enabled else 'off'}"
        size = self.protocol.torque.size
        values = {servo_id: list(int(enabled).to_bytes(size, "little")) for servo_id in self.servo_ids}
        result = self._sync_write(self.protocol.torque_writer, values, what)
        if result != sdk.COMM_SUCCESS:
            raise BackendError(f"{self.bus.port}: {what} failed: {self.packet.getTxRxResult(result)}")

    def write_goals(self, positions: np.ndarray) -> None:
        if self._lost:
            raise BackendError(f"{self.bus.port}: the bus is lost; not commanding")
        positions = self.check_goals(positions)
        ticks = rad_to_ticks(positions, self.direction, self.offset, self._rad_per_tick, self._center, self._max_tick)
        size = self.protocol.goal.size
        goals = {servo_id: list(int(t).to_bytes(size, "little")) for servo_id, t in zip(self.servo_ids, ticks)}
        result = self._sync_write(self.protocol.goal_writer, goals, "goal write")
        if result != sdk.COMM_SUCCESS:
            return  # the next reads tell a dead bus from a dropped packet
        try:
            self.protocol.housekeeping()
        except PORT_ERRORS as error:
            self._port_error(error, "housekeeping read")

    def _decode(self, k: int, fields: tuple[Field, ...], data: bytes, address: int) -> None:
        """The registers of one reply, each by its unit (models.py)."""
        model, direction = self.models[k], self.direction[k]
        for f in fields:
            value = f.raw(data, address)
            if f.unit == "position":
                self._position[k] = ticks_to_rad(value, direction, self.offset[k], self._rad_per_tick[k], self._center[k])
            elif f.unit == "velocity":
                self._velocity[k] = value * model.rad_s_per_velocity_unit / direction
            elif f.unit == "current":
                self._effort[k] = value * model.newton_metre_per_current_unit / direction
            elif f.unit == "load":
                self._effort[k] = value * model.load_unit * model.stall_torque / direction
            elif f.unit == "decivolt":
                self._voltage[k] = value * 0.1
            elif f.unit == "celsius":
                self._temperature[k] = value

    def decode_health(self, k: int, data: bytes, address: int) -> None:
        self._decode(k, self.models[k].health, data, address)

    def read_states(self) -> JointStates:
        now = time.monotonic()
        try:
            got = self.protocol.read_states()
        except PORT_ERRORS as error:
            self._port_error(error, "state read")
            got = {}
        for k, servo_id in enumerate(self.servo_ids):
            if servo_id in self.disabled:
                continue
            if servo_id not in got:
                self._comm_errors[k] += 1
                self._missed[k] += 1
                continue
            self._missed[k] = 0
            status_error, data = got[servo_id]
            model = self.models[k]
            self._decode(k, model.state, data, model.state_block.address)
            if model.errors == "status_byte":  # every status packet carries the servo's own faults
                self.check_error_bits(k, status_error & model.error_mask)
        if got:
            self._silent_since = None
            self._check_missing(len(got))
        elif self._silent_since is None:
            self._silent_since = now
        elif now - self._silent_since > self.lost_after:
            self._lose(f"no servo answered for {1000 * (now - self._silent_since):.0f} ms")
        return JointStates(self._position.copy(), self._velocity.copy(), self._effort.copy(), now)

    def _check_missing(self, answered: int) -> None:
        """A servo silent for ``missing_after`` cycles while the others answer is a servo fault.
        A cycle where more than a quarter of the servos miss is the bus's (late replies on a
        loaded machine, noise), not theirs: it does not count against any of them."""
        active = len(self.servo_ids) - len(self.disabled)
        if active - answered > MISSING_SHARE * active:
            self._missed[self._missed > 0] -= 1
            return
        for k in np.flatnonzero(self._missed == self.missing_after):
            self._servo_fault(int(k), "communication", f"no answer for {self.missing_after} cycles")

    def _servo_fault(self, k: int, kind: str, what: str) -> None:
        servo_id = self.servo_ids[k]
        self._missed[k] = 0  # reported once
        stop = self.bus.on_servo_error == "stop_all"
        self.report_fault(Fault(self.joint_names[k], kind, f"{self.joint_names[k]} (ID {servo_id}): {what}; "
                                + ("stopping all servos" if stop else "continuing without it"), fatal=stop))
        if not stop:
            self.disabled.add(servo_id)

    def check_error_bits(self, k: int, bits: int) -> None:
        """A servo's hardware error bits: a fault once two consecutive readings agree (a late
        reply to an earlier read can be taken for this one after a timeout: the SDK checks the
        ID, not the length)."""
        confirmed, self._error_seen[k] = bits if bits == self._error_seen[k] else 0, bits
        if confirmed and not self._errors[k]:
            names = self.models[k].error_names(confirmed)
            self._servo_fault(k, names[0] if names else "hardware_error", f"hardware error {', '.join(names) or confirmed}")
        self._errors[k] = confirmed

    def now(self) -> float:
        return time.monotonic()

    def wait_until(self, t: float) -> None:
        """Sleep to within WAKE_EARLY of ``t``, then spin: the OS wakes a sleeper up to a
        millisecond late, which would be a millisecond of period error on the bus."""
        delay = t - time.monotonic() - WAKE_EARLY
        if delay > 0:
            time.sleep(delay)
        while time.monotonic() < t:
            pass

    def health(self) -> list[ServoStatus]:
        return [ServoStatus(joint=j, temperature=float(self._temperature[k]), voltage=float(self._voltage[k]),
                            error_bits=int(self._errors[k]), communication_errors=int(self._comm_errors[k]))
                for k, j in enumerate(self.joint_names)]

    def recover(self) -> bool:
        """Reopen the port after the bus was lost; True when every servo answers again."""
        try:
            if self.port is not None and self.port.is_open:
                self.port.closePort()
        except PORT_ERRORS:
            pass
        try:
            self.connect()
            for servo_id in self.ids:
                if int(servo_id) in self.disabled:
                    continue
                _, result, _ = self.packet.ping(self.port_handler(), int(servo_id))
                if result != sdk.COMM_SUCCESS:
                    self._lost = True
                    return False
        except BackendError:
            self._lost = True
            return False
        self.protocol.make_groups(self.port_handler())
        self.read_states()
        return not self._lost

    def close(self) -> None:
        if self.port is not None and self.port.is_open:
            try:
                self.port.closePort()
            except PORT_ERRORS:
                pass
