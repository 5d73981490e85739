"""The real dynamixel-sdk, through pyserial, against the bus emulator on a pseudo-terminal."""

from __future__ import annotations

import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from dance_description import load_robot
from servo_driver.controller import execute
from servo_driver.dynamixel import protocol1 as p1
from servo_driver.dynamixel import protocol2 as p2
from servo_driver.dynamixel.backend import DynamixelBackend
from servo_driver.dynamixel.config import load_bus_config
from servo_driver.dynamixel.emulator import BusEmulator
from servo_driver.dynamixel.models import model
from servo_driver.dynamixel.units import rad_to_ticks, ticks_to_rad
from servo_driver.errors import BackendError
from servo_driver.executor import TrajectoryExecutor
from servo_driver.trajectory import Trajectory

ROBOT = load_robot()
JOINTS = ROBOT.joints
CONFIG = load_bus_config("humanoid20_dynamixel")
X = model("XM430-W350")
X_TICK = (X.rad_per_tick, X.center_tick)


@pytest.fixture
def bus() -> Iterator[BusEmulator]:
    with BusEmulator({s.id: s.model for s in CONFIG.servos}, baudrate=CONFIG.baudrate) as emulator:
        yield emulator


def backend_on(bus: BusEmulator, config_name: str = "humanoid20_dynamixel", **kwargs: object) -> DynamixelBackend:
    backend = DynamixelBackend(ROBOT, load_bus_config(config_name, port=bus.device), **kwargs)  # type: ignore[arg-type]
    backend.connect()
    backend.configure()
    return backend


def test_units_round_trip_and_direction() -> None:
    rad = np.array([0.0, 0.5, -1.2])
    for direction in (1.0, -1.0):
        ticks = rad_to_ticks(rad, np.full(3, direction), np.full(3, 0.1), *X_TICK, X.max_tick)
        assert np.allclose(ticks_to_rad(ticks, np.full(3, direction), np.full(3, 0.1), *X_TICK), rad, atol=X.rad_per_tick)
    assert rad_to_ticks(np.array([0.0]), np.ones(1), np.zeros(1), *X_TICK, X.max_tick)[0] == 2048
    assert rad_to_ticks(np.array([np.pi / 2]), np.ones(1), np.zeros(1), *X_TICK, X.max_tick)[0] == 3072


def test_protocol_codec_matches_the_sdk() -> None:
    import dynamixel_sdk as sdk

    handler = sdk.Protocol2PacketHandler()
    data = bytes([0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x02, 0x84, 0x00, 0x04, 0x00])
    assert p2.crc16(data) == handler.updateCRC(0, list(data), len(data))
    assert p2.unstuff(p2.stuff(b"\x01\xff\xff\xfd\x02")) == b"\x01\xff\xff\xfd\x02"
    frame = p2.packet(3, p2.WRITE, b"\x74\x00\xff\xff\xfd\x00")
    assert p2.Parser().feed(frame) == [(3, p2.WRITE, b"\x74\x00\xff\xff\xfd\x00")]


def test_start_up_pings_checks_models_and_sets_up(bus: BusEmulator) -> None:
    backend = backend_on(bus)
    assert bus.register(1, "return_delay_time") == 0 and bus.register(1, "operating_mode") == 3
    instructions = bus.stats()["instructions"]
    assert instructions[p2.PING] >= 20 and instructions[p2.SYNC_READ] >= 1  # type: ignore[index]
    status = {s.joint: s for s in backend.health()}
    assert status["head_pan"].voltage == pytest.approx(12.0) and status["head_pan"].temperature == 38
    backend.close()


def test_the_emulator_removes_its_device_folder_when_it_stops() -> None:
    with BusEmulator({1: "XM430-W350"}) as emulator:
        device = Path(emulator.device)
        assert device.exists()
    assert not device.parent.exists()


def test_a_missing_or_wrong_servo_is_named(bus: BusEmulator) -> None:
    bus.remove(13)
    bus.set_model(5, 1200)
    with pytest.raises(BackendError) as error:
        backend_on(bus)
    assert "r_knee (ID 13)" in str(error.value) and "r_elbow (ID 5) is model 1200" in str(error.value)


def test_a_port_that_does_not_exist() -> None:
    config = load_bus_config("humanoid20_dynamixel", port="/dev/ttyNOPE9")
    with pytest.raises(BackendError, match="serial port /dev/ttyNOPE9 does not exist"):
        DynamixelBackend(ROBOT, config).connect()


def dance_on_the_bus(bus: BusEmulator, config_name: str, rate: float) -> None:
    config = load_bus_config(config_name)
    backend = backend_on(bus, config_name)
    backend.set_torque(True)
    t = np.arange(0.0, 2.0, 0.02)
    q = np.tile(JOINTS.rest, (t.size, 1))
    q += 0.25 * np.sin(2 * np.pi * t)[:, None] * (JOINTS.upper - JOINTS.lower) / 4
    q = np.clip(q, JOINTS.lower, JOINTS.upper)
    trajectory = Trajectory(JOINTS.names, t, q)
    executor = TrajectoryExecutor(JOINTS, rate, initial=backend.read_states().position)
    start = backend.now()
    log = execute(backend, executor, trajectory, settle=0.3)
    times, commanded, measured = log.arrays()
    assert not log.faults
    for servo in config.servos:
        j = JOINTS.index(servo.joint)
        servo_model = model(servo.model)
        goals = bus.goals(servo.id)[-len(times):]
        assert len(goals) >= 1.5 * rate, "one goal a control period"
        goal_rad = ticks_to_rad(np.array([g for _, g in goals]), 1.0, 0.0, servo_model.rad_per_tick, servo_model.center_tick)
        # each goal on the bus is one of the commands sent around its place in the sequence (a
        # packet dropped under load shifts the rest by one)
        place = np.arange(len(goal_rad)) + len(commanded) - len(goal_rad)
        nearest = np.min([np.abs(goal_rad - commanded[np.clip(place + d, 0, len(commanded) - 1), j]) for d in range(-3, 4)], axis=0)
        assert np.max(nearest) < 2 * servo_model.rad_per_tick
    settled = int(0.5 * rate)
    assert np.sqrt(np.mean((measured[settled:] - commanded[settled:]) ** 2)) < 0.08, "the emulated servos follow"
    assert times[-1] - start > 2.0
    backend.close()


def test_twenty_servo_dance_reaches_the_bus(bus: BusEmulator) -> None:
    dance_on_the_bus(bus, "humanoid20_dynamixel", 100.0)


P1_CONFIG = load_bus_config("humanoid20_mx28_protocol1")


@pytest.fixture
def bus_p1() -> Iterator[BusEmulator]:
    with BusEmulator({s.id: s.model for s in P1_CONFIG.servos}, baudrate=P1_CONFIG.baudrate) as emulator:
        assert emulator.protocol == 1.0
        yield emulator


def test_protocol1_dance_reaches_mx28_servos(bus_p1: BusEmulator) -> None:
    """The second profile: Protocol 1.0 framing (checksum, no sync read) through the real SDK."""
    dance_on_the_bus(bus_p1, "humanoid20_mx28_protocol1", 50.0)
    instructions = bus_p1.stats()["instructions"]
    assert instructions[p1.SYNC_WRITE] >= 75 and instructions[p1.READ] >= 20 * 75  # type: ignore[index]


def test_protocol1_hardware_error_comes_with_the_status_packets(bus_p1: BusEmulator) -> None:
    backend = backend_on(bus_p1, "humanoid20_mx28_protocol1")
    assert backend.protocol.__class__.__name__ == "PerServoRead", "no sync read on Protocol 1.0"
    assert bus_p1.register(13, "return_delay_time") == 0 and bus_p1.register(13, "moving_speed") == 0
    bus_p1.set_hardware_error(13, "overload")
    backend.read_states()
    assert not backend.faults(), "two readings must agree"
    backend.read_states()
    faults = backend.faults()
    assert faults and faults[0].kind == "overload" and "r_knee (ID 13)" in faults[0].message and faults[0].fatal
    assert {s.joint: s for s in backend.health()}["r_knee"].voltage == pytest.approx(12.0)
    backend.close()


def test_a_servo_whose_range_cannot_hold_the_joint_limits_is_refused(tmp_path: object) -> None:
    from pathlib import Path

    text = Path(P1_CONFIG.source).read_text().replace("MX-28", "AX-12A")
    path = Path(str(tmp_path)) / "ax12.yaml"
    path.write_text(text)
    with pytest.raises(BackendError, match=r"joints.l_shoulder_pitch: its limits \[-166, 166\] deg do not fit the AX-12A's 300 deg range at offset 0.00 rad; choose a servo with a wider range"):
        DynamixelBackend(ROBOT, load_bus_config(path))
    path.write_text(text.replace("protocol: 1.0", "protocol: 2.0"))
    with pytest.raises(BackendError, match="AX-12A speaks Protocol 1.0, the bus is configured for 2.0"):
        load_bus_config(path)


def test_cable_pulled_is_detected_stops_commanding_and_recovers(bus: BusEmulator) -> None:
    backend = backend_on(bus)
    backend.set_torque(True)
    executor = TrajectoryExecutor(JOINTS, 100.0, initial=backend.read_states().position)
    for _ in range(20):
        backend.write_goals(executor.step(backend.now(), backend.read_states().position))
        backend.wait_until(backend.now() + 0.01)
    pulled = time.monotonic()
    bus.unplug()
    detected = None
    while time.monotonic() - pulled < 1.0:
        try:
            backend.write_goals(executor.command)
        except BackendError:
            pass
        backend.read_states()
        faults = backend.faults()
        if any(f.kind == "communication" and f.fatal for f in faults):
            detected = time.monotonic() - pulled
            break
        time.sleep(0.005)
    assert detected is not None and detected < 0.1
    with pytest.raises(BackendError, match="not commanding"):
        backend.write_goals(executor.command)
    assert not backend.recover(), "no device, no recovery"
    bus.replug()
    assert backend.recover()
    held = backend.read_states().position
    executor.safety.reset(held)
    executor.stop()
    goals_before = len(bus.goals(1))
    backend.write_goals(executor.step(backend.now()))
    deadline = time.monotonic() + 1.0  # a sync write has no reply: wait until the bus has taken it
    while len(bus.goals(1)) == goals_before and time.monotonic() < deadline:
        time.sleep(0.005)
    assert len(bus.goals(1)) == goals_before + 1, "commanding resumes after the reconnection"
    for servo in CONFIG.servos:
        last = bus.goals(servo.id)[-1][1]
        assert abs(ticks_to_rad(np.array([last]), 1.0, 0.0, *X_TICK)[0] - held[JOINTS.index(servo.joint)]) < 2 * X.rad_per_tick, "the pose is held"
    backend.close()


@pytest.mark.parametrize("policy", ["stop_all", "continue_without"])
def test_servo_hardware_error_is_reported_with_the_policy(bus: BusEmulator, policy: str) -> None:
    backend = backend_on(bus, poll_group=20)  # one error read and one health read, alternating
    backend.bus = load_bus_config("humanoid20_dynamixel", port=bus.device).__class__(**{**backend.bus.__dict__, "on_servo_error": policy})
    bus.set_hardware_error(13, "overheating")

    def cycle() -> None:  # the housekeeping reads follow the goal write
        backend.write_goals(backend.read_states().position)

    cycle()
    assert not backend.faults(), "one poll is not enough: two must agree"
    cycle()
    cycle()
    faults = backend.faults()
    assert faults and faults[0].kind == "overheating" and "r_knee (ID 13)" in faults[0].message
    assert faults[0].fatal == (policy == "stop_all")
    assert (13 in backend.disabled) == (policy == "continue_without")
    status = {s.joint: s for s in backend.health()}
    assert status["r_knee"].error_bits == X.error_bits("overheating") and status["r_knee"].temperature == 81
    backend.close()


def test_corrupted_replies_and_a_silent_servo_count_as_communication_errors(bus: BusEmulator) -> None:
    backend = backend_on(bus)
    bus.corrupt(3)
    bus.silence(7)
    for _ in range(3):
        backend.read_states()
    status = {s.joint: s for s in backend.health()}
    assert status["r_hip_yaw"].communication_errors == 3
    assert sum(s.communication_errors for s in status.values()) <= 3 + 3, "each corrupt reply costs one servo one reading"
    assert not backend.lost, "the rest of the bus still answers"
    backend.close()


@pytest.mark.parametrize("policy", ["stop_all", "continue_without"])
def test_a_servo_that_stops_answering_is_a_servo_fault_not_a_lost_bus(bus: BusEmulator, policy: str) -> None:
    backend = backend_on(bus)
    backend.bus = load_bus_config("humanoid20_dynamixel", port=bus.device).__class__(**{**backend.bus.__dict__, "on_servo_error": policy})
    backend.set_torque(True)
    before = backend.read_states().position
    bus.silence(7)
    faults = []
    for _ in range(backend.missing_after + 2):
        backend.write_goals(backend.read_states().position)
        faults += backend.faults()
    assert [f.source for f in faults] == ["r_hip_yaw"] and "r_hip_yaw (ID 7): no answer" in faults[0].message
    assert faults[0].fatal == (policy == "stop_all")
    assert not backend.lost, "the other nineteen still answer"
    assert (7 in backend.disabled) == (policy == "continue_without")
    status = {s.joint: s for s in backend.health()}
    assert all(s.communication_errors == 0 for j, s in status.items() if j != "r_hip_yaw")
    assert np.allclose(backend.read_states().position, before, atol=0.01)
    backend.close()
