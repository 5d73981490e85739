"""A Dynamixel bus on a pseudo-terminal, for tests and for trying a config without hardware
(``dance emulate-bus --config CONFIG``).

Each servo is its model's control table (the driver's model files, config/models/): Protocol
2.0 servos here, Protocol 1.0 ones in emulator_p1.py; both move toward their goal at a bounded
speed. Each
instruction costs its bytes' time on the bus at the configured baud rate (10 bits a byte), each
reply the servo's return delay plus its bytes' time. Faults can be injected: a servo missing or
silent, corrupted replies, hardware error bits, and the cable pulled (the device disappears) and
plugged back (the same path returns). The real dynamixel-sdk, through pyserial, talks to
``device``.
"""

from __future__ import annotations

import array
import fcntl
import gc
import multiprocessing
import multiprocessing.process
import os
import select
import shutil
import struct
import tempfile
import time
import tty
from dataclasses import dataclass
from multiprocessing.connection import Connection
from pathlib import Path

from servo_driver.dynamixel import emulator_p1
from servo_driver.dynamixel import protocol1 as p1
from servo_driver.dynamixel import protocol2 as p2
from servo_driver.dynamixel.emulator_p1 import EmulatedServo1
from servo_driver.dynamixel.models import Entry, Model, model

FIRMWARE = 48
TCGETS2 = 0x802C542A  # Linux: read a tty's termios2, whose speeds are plain integers


@dataclass
class EmulatedServo:
    """A Protocol 2.0 servo: its model's control table, moving toward its goal at ``speed``."""

    id: int
    model: Model
    speed: float = 4.8  # rad/s no-load
    silent: bool = False

    def __post_init__(self) -> None:
        m = self.model
        self.table = bytearray(m.table_size)
        self.position = float(m.center_tick)
        self.model_number = m.number
        self.GOAL = m.entry("goal_position")
        for name, value in (("model_number", m.number), ("firmware_version", FIRMWARE), ("id", self.id),
                            ("baud_rate", m.baud_rates[1_000_000]), ("return_delay_time", 250), ("operating_mode", 3),
                            ("temperature_limit", 80), ("max_position_limit", m.max_tick), ("status_return_level", 2),
                            ("position_p_gain", 800), ("shutdown", m.error_bits("input_voltage", "overheating", "overload")),
                            ("present_input_voltage", 120), ("present_temperature", 38),
                            ("goal_position", m.center_tick), ("present_position", m.center_tick)):
            self.set(m.entry(name), value)

    def get(self, entry: Entry) -> int:
        return int.from_bytes(self.table[entry.address: entry.address + entry.size], "little")

    def set(self, entry: Entry, value: int) -> None:
        self.table[entry.address: entry.address + entry.size] = (value & ((1 << (8 * entry.size)) - 1)).to_bytes(entry.size, "little")

    def write(self, address: int, data: bytes) -> int:
        """Write as the servo would; returns the status error byte."""
        m = self.model
        if address + len(data) > m.table_size:
            return p2.ERR_ACCESS
        torque = m.entry("torque_enable")
        if self.get(torque) and address < torque.address:
            return p2.ERR_ACCESS  # EEPROM area is locked while torque is on
        self.table[address: address + len(data)] = data
        if self.get(m.entry("hardware_error_status")):
            self.set(torque, 0)  # shutdown keeps torque off until a reboot
        return 0

    def step(self, dt: float) -> None:
        m = self.model
        goal = float(self.get(self.GOAL))
        velocity = 0.0
        if self.get(m.entry("torque_enable")) and not self.get(m.entry("hardware_error_status")):
            reach = self.speed / m.rad_per_tick * dt
            move = max(-reach, min(reach, goal - self.position))
            self.position += move
            velocity = move * m.rad_per_tick / dt / m.rad_s_per_velocity_unit if dt > 0 else 0.0
        self.set(m.entry("present_position"), int(round(self.position)))
        self.set(m.entry("present_velocity"), int(round(velocity)))
        self.set(m.entry("present_current"), int(abs(velocity) * 2))

    @property
    def error_byte(self) -> int:
        return p2.ALERT if self.get(self.model.entry("hardware_error_status")) else 0

    @property
    def return_delay(self) -> float:
        return self.get(self.model.entry("return_delay_time")) * 2e-6

    def inject_error(self, names: tuple[str, ...]) -> None:
        m = self.model
        self.set(m.entry("hardware_error_status"), m.error_bits(*names))
        self.set(m.entry("torque_enable"), 0)
        if "overheating" in names:
            self.set(m.entry("present_temperature"), 81)
        if "input_voltage" in names:
            self.set(m.entry("present_input_voltage"), 90)

    def reboot(self) -> None:
        self.set(self.model.entry("hardware_error_status"), 0)
        self.set(self.model.entry("torque_enable"), 0)


class BusEmulator:
    """``with BusEmulator({1: "XM430-W350", ...}, baudrate=1_000_000) as bus: bus.device``.

    The bus runs in a process of its own, as a real bus is another device: it does not share
    the driver's interpreter (and its GIL). The methods below reach it over a pipe.
    """

    def __init__(self, servos: dict[int, str], baudrate: int = 1_000_000, folder: str | None = None,
                 protocol: float | None = None) -> None:
        # a folder made here is the emulator's own, removed when it stops
        home = Path(folder) if folder else Path(tempfile.mkdtemp(prefix="dxl-bus-"))
        self._own_folder = None if folder else home
        self.device = str(home / "ttyDXL")
        self._servos = dict(servos)
        self.baudrate = baudrate
        # the models' protocol (a bus speaks one)
        protocols = {model(m).protocol for m in servos.values()}
        self.protocol = protocol if protocol is not None else (protocols.pop() if len(protocols) == 1 else 2.0)
        self._process: multiprocessing.process.BaseProcess | None = None
        self._conn: Connection | None = None

    def __enter__(self) -> BusEmulator:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def start(self) -> None:
        context = multiprocessing.get_context("fork")
        parent, child = context.Pipe()
        Path(self.device).parent.mkdir(parents=True, exist_ok=True)
        self._process = context.Process(target=_run_bus, args=(self._servos, self.baudrate, self.device, child, self.protocol), daemon=True)
        # the child must never finalise the parent's objects: a process running rclpy (DDS
        # threads, C handles) forked and garbage-collected in the child can crash there. Frozen
        # before the fork, they stay out of the child's collections (the parent unfreezes).
        gc.freeze()
        try:
            self._process.start()
        finally:
            gc.unfreeze()
        self._conn = parent
        if not self._conn.poll(60.0) or self._conn.recv() != "ready":
            raise RuntimeError("the bus emulator did not start")

    def stop(self) -> None:
        if self._process is not None and self._process.is_alive():
            self._call("stop")
            self._process.join(timeout=2.0)
            if self._process.is_alive():
                self._process.kill()
        self._process = None
        if self._own_folder is not None:
            shutil.rmtree(self._own_folder, ignore_errors=True)

    def _call(self, op: str, *args: object) -> object:
        assert self._conn is not None, "the emulator is not running"
        self._conn.send((op, args))
        return self._conn.recv()

    # -- faults and inspection --
    def unplug(self) -> None:
        """The cable is pulled: the device disappears and the port errors."""
        self._call("unplug")

    def replug(self) -> None:
        self._call("replug")

    def remove(self, servo_id: int) -> None:
        self._call("remove", servo_id)

    def silence(self, servo_id: int, silent: bool = True) -> None:
        self._call("silence", servo_id, silent)

    def set_hardware_error(self, servo_id: int, *errors: str) -> None:
        """Raise the named hardware errors (the model file's names: "overheating", "overload", ...)."""
        self._call("set_hardware_error", servo_id, errors)

    def set_model(self, servo_id: int, model_number: int) -> None:
        self._call("set_model", servo_id, model_number)

    def corrupt(self, replies: int) -> None:
        """Corrupt the next ``replies`` status packets (one flipped byte each)."""
        self._call("corrupt", replies)

    def register(self, servo_id: int, name: str) -> int:
        """The value of control table entry ``name`` of servo ``servo_id``."""
        return int(self._call("register", servo_id, name))  # type: ignore[call-overload]

    def goals(self, servo_id: int) -> list[tuple[float, int]]:
        """(time, goal ticks) of every goal write that reached servo ``servo_id``."""
        return list(self._call("goals", servo_id))  # type: ignore[call-overload]

    def stats(self) -> dict[str, object]:
        """Instruction counts and the seconds the bus spent transmitting."""
        return dict(self._call("stats"))  # type: ignore[call-overload]

    def port_baudrate(self) -> int:
        """The baud rate the driver set the port to (what its serial library asked of the tty)."""
        return int(self._call("port_baudrate"))  # type: ignore[call-overload]


def _run_bus(servos: dict[int, str], baudrate: int, device: str, conn: Connection, protocol: float) -> None:
    bus = _Bus(servos, baudrate, device, protocol)
    bus.serve(conn)


class _Bus:
    def __init__(self, servos: dict[int, str], baudrate: int, device: str, protocol: float = 2.0) -> None:
        self.protocol = protocol
        self.servos: dict[int, EmulatedServo | EmulatedServo1] = {
            i: EmulatedServo(i, model(m)) if protocol == 2.0 else EmulatedServo1(i, model(m)) for i, m in servos.items()}
        self.baudrate = baudrate
        self.device = device
        self.goal_log: list[tuple[float, int, int]] = []
        self.instructions: dict[int, int] = {}
        self.corrupt_replies = 0
        self.bus_seconds = 0.0
        self._bus_clock = 0.0  # perf_counter time at which the bus is next free
        self._master: int | None = None
        self._slave: int | None = None
        self._last_step = time.monotonic()
        self._plug()

    def _plug(self) -> None:
        master, slave = os.openpty()
        tty.setraw(slave)
        tty.setraw(master)
        self._master, self._slave = master, slave
        self.parser: p2.Parser | p1.Parser = p2.Parser() if self.protocol == 2.0 else p1.Parser()  # a new cable: nothing half-received survives
        link = Path(self.device)
        if link.is_symlink() or link.exists():
            link.unlink()
        link.symlink_to(os.ttyname(slave))

    def unplug(self) -> None:
        for fd in (self._master, self._slave):
            if fd is not None:
                os.close(fd)
        self._master = self._slave = None
        if Path(self.device).is_symlink():
            Path(self.device).unlink()

    def replug(self) -> None:
        self._plug()

    def remove(self, servo_id: int) -> None:
        self.servos.pop(servo_id, None)

    def silence(self, servo_id: int, silent: bool) -> None:
        self.servos[servo_id].silent = silent

    def set_model(self, servo_id: int, model_number: int) -> None:
        servo = self.servos[servo_id]
        servo.model_number = model_number
        servo.set(servo.model.entry("model_number"), model_number)

    def register(self, servo_id: int, name: str) -> int:
        servo = self.servos[servo_id]
        return servo.get(servo.model.entry(name))

    def stats(self) -> dict[str, object]:
        return {"instructions": dict(self.instructions), "bus_seconds": self.bus_seconds}

    def port_baudrate(self) -> int:
        if self._slave is None:
            return 0
        settings = array.array("i", [0] * 64)
        fcntl.ioctl(self._slave, TCGETS2, settings)  # struct termios2: c_ispeed is its tenth int
        return int(settings[9])

    def set_hardware_error(self, servo_id: int, errors: tuple[str, ...]) -> None:
        self.servos[servo_id].inject_error(errors)

    def corrupt(self, replies: int) -> None:
        self.corrupt_replies = replies

    def goals(self, servo_id: int) -> list[tuple[float, int]]:
        return [(t, g) for t, i, g in self.goal_log if i == servo_id]

    # -- the bus --
    def _byte_time(self, count: int) -> float:
        return count * 10.0 / self.baudrate

    def _wait(self, seconds: float) -> None:
        """Occupy the bus for ``seconds`` after its previous use (or now, if it was idle).

        The bus keeps its own timeline, so this interpreter's work between two replies overlaps
        the bytes' time, as a servo's processor does, instead of adding to it.
        """
        self.bus_seconds += seconds
        self._bus_clock = max(self._bus_clock, time.perf_counter()) + seconds
        while time.perf_counter() < self._bus_clock:  # sub-millisecond: spin (this process is the bus)
            pass

    def _send(self, servo: EmulatedServo | EmulatedServo1, data: bytes) -> None:
        if self._master is None:
            return
        if self.corrupt_replies > 0:
            self.corrupt_replies -= 1
            data = data[:-3] + bytes([data[-3] ^ 0x5A]) + data[-2:]
        self._wait(servo.return_delay + self._byte_time(len(data)))
        try:
            os.write(self._master, data)
        except OSError:
            pass

    def _step_servos(self) -> None:
        now = time.monotonic()
        dt, self._last_step = now - self._last_step, now
        for servo in self.servos.values():
            servo.step(dt)

    def serve(self, conn: Connection) -> None:
        conn.send("ready")
        while True:
            watched: list = [conn] + ([self._master] if self._master is not None else [])
            ready, _, _ = select.select(watched, [], [], 0.01)
            if conn in ready:
                op, args = conn.recv()
                if op == "stop":
                    self.unplug()
                    conn.send(None)
                    return
                conn.send(getattr(self, op)(*args))
                continue
            data = b""
            if self._master is not None and self._master in ready:
                try:
                    data = os.read(self._master, 4096)
                except OSError:
                    data = b""
            self._step_servos()
            if data:
                for frame in self.parser.feed(data):
                    if frame[0] == "crc":
                        continue  # a servo ignores a packet whose CRC fails
                    servo_id, instruction, params = frame
                    self._wait(self._byte_time(len(params) + (10 if self.protocol == 2.0 else 6)))
                    self.instructions[instruction] = self.instructions.get(instruction, 0) + 1
                    if self.protocol == 2.0:
                        self._handle(servo_id, instruction, params)
                    else:
                        emulator_p1.handle(self._targets, self._send, self._log_goal_now, servo_id, instruction, params)

    def _targets(self, servo_id: int) -> list:
        if servo_id == p2.BROADCAST:
            return [s for s in self.servos.values() if not s.silent]
        servo = self.servos.get(servo_id)
        return [servo] if servo is not None and not servo.silent else []

    def _handle(self, servo_id: int, instruction: int, params: bytes) -> None:
        now = time.monotonic()
        if instruction == p2.PING:
            for servo in self._targets(servo_id):
                self._send(servo, p2.status(servo.id, servo.error_byte, struct.pack("<HB", servo.model_number, FIRMWARE)))
        elif instruction == p2.READ:
            address, size = struct.unpack("<HH", params[:4])
            for servo in self._targets(servo_id):
                self._send(servo, p2.status(servo.id, servo.error_byte, bytes(servo.table[address: address + size])))
        elif instruction == p2.WRITE:
            address = struct.unpack("<H", params[:2])[0]
            for servo in self._targets(servo_id):
                error = servo.write(address, params[2:])
                self._log_goal(now, servo, address, params[2:])
                if servo_id != p2.BROADCAST:
                    self._send(servo, p2.status(servo.id, error or servo.error_byte))
        elif instruction == p2.REBOOT:
            for servo in self._targets(servo_id):
                servo.reboot()
                self._send(servo, p2.status(servo.id, 0))
        elif instruction == p2.SYNC_WRITE:
            address, size = struct.unpack("<HH", params[:4])
            for k in range(4, len(params), size + 1):
                target = self.servos.get(params[k])
                if target is not None and not target.silent:
                    data = params[k + 1: k + 1 + size]
                    target.write(address, data)
                    self._log_goal(now, target, address, data)
        elif instruction == p2.SYNC_READ:
            address, size = struct.unpack("<HH", params[:4])
            for servo_id_ in params[4:]:
                for servo in self._targets(servo_id_):
                    self._send(servo, p2.status(servo.id, servo.error_byte, bytes(servo.table[address: address + size])))
        elif instruction == p2.BULK_READ:
            for k in range(0, len(params), 5):
                sid, address, size = struct.unpack("<BHH", params[k: k + 5])
                for servo in self._targets(sid):
                    self._send(servo, p2.status(servo.id, servo.error_byte, bytes(servo.table[address: address + size])))
        elif instruction == p2.BULK_WRITE:
            k = 0
            while k + 5 <= len(params):
                sid, address, size = struct.unpack("<BHH", params[k: k + 5])
                data = params[k + 5: k + 5 + size]
                target = self.servos.get(sid)
                if target is not None and not target.silent:
                    target.write(address, data)
                    self._log_goal(now, target, address, data)
                k += 5 + size
        else:
            for servo in self._targets(servo_id):
                self._send(servo, p2.status(servo.id, p2.ERR_INSTRUCTION))

    def _log_goal_now(self, servo: EmulatedServo1, address: int, data: bytes) -> None:
        self._log_goal(time.monotonic(), servo, address, data)

    def _log_goal(self, now: float, servo: EmulatedServo | EmulatedServo1, address: int, data: bytes) -> None:
        start, end = servo.GOAL.address, servo.GOAL.address + servo.GOAL.size
        if address <= start and address + len(data) >= end:
            self.goal_log.append((now, servo.id, servo.get(servo.GOAL)))
