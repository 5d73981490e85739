"""The real dynamixel-sdk, through pyserial, against the bus emulator on a pseudo-terminal."""

from __future__ import annotations

import time
from collections.abc import Iterator

import numpy as np
import pytest

from dance_description import load_robot
from servo_driver.backend import BackendError
from servo_driver.controller import execute
from servo_driver.dynamixel import control_table as ct
from servo_driver.dynamixel import protocol2 as p2
from servo_driver.dynamixel.backend import DynamixelBackend
from servo_driver.dynamixel.config import load_bus_config
from servo_driver.dynamixel.emulator import BusEmulator
from servo_driver.dynamixel.units import RAD_PER_TICK, rad_to_ticks, ticks_to_rad
from servo_driver.executor import TrajectoryExecutor
from servo_driver.trajectory import Trajectory

ROBOT = load_robot()
JOINTS = ROBOT.joints
CONFIG = load_bus_config("humanoid20_dynamixel")


@pytest.fixture
def bus() -> Iterator[BusEmulator]:
    with BusEmulator({s.id: s.model for s in CONFIG.servos}, baudrate=CONFIG.baudrate) as emulator:
        yield emulator


def backend_on(bus: BusEmulator, **kwargs: object) -> DynamixelBackend:
    config = load_bus_config("humanoid20_dynamixel", port=bus.device)
    backend = DynamixelBackend(ROBOT, config, **kwargs)  # type: ignore[arg-type]
    backend.connect()
    backend.configure()
    return backend


def test_units_round_trip_and_direction() -> None:
    rad = np.array([0.0, 0.5, -1.2])
    for direction in (1.0, -1.0):
        ticks = rad_to_ticks(rad, np.full(3, direction), np.full(3, 0.1))
        assert np.allclose(ticks_to_rad(ticks, np.full(3, direction), np.full(3, 0.1)), rad, atol=RAD_PER_TICK)
    assert rad_to_ticks(np.array([0.0]), np.ones(1), np.zeros(1))[0] == 2048
    assert rad_to_ticks(np.array([np.pi / 2]), np.ones(1), np.zeros(1))[0] == 3072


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
    assert bus.register(1, ct.RETURN_DELAY_TIME) == 0 and bus.register(1, ct.OPERATING_MODE) == ct.POSITION_CONTROL_MODE
    instructions = bus.stats()["instructions"]
    assert instructions[p2.PING] >= 20 and instructions[p2.SYNC_READ] >= 1  # type: ignore[index]
    status = {s.joint: s for s in backend.status()}
    assert status["head_pan"].voltage == pytest.approx(12.0) and status["head_pan"].temperature == 38
    backend.close()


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


def test_twenty_servo_dance_reaches_the_bus(bus: BusEmulator) -> None:
    backend = backend_on(bus)
    backend.set_torque(True)
    t = np.arange(0.0, 2.0, 0.02)
    q = np.tile(JOINTS.rest, (t.size, 1))
    q += 0.25 * np.sin(2 * np.pi * t)[:, None] * (JOINTS.upper - JOINTS.lower) / 4
    q = np.clip(q, JOINTS.lower, JOINTS.upper)
    trajectory = Trajectory(JOINTS.names, t, q)
    executor = TrajectoryExecutor(JOINTS, 100.0, initial=backend.read_states().position)
    start = backend.now()
    log = execute(backend, executor, trajectory, settle=0.3)
    times, commanded, measured = log.arrays()
    assert not log.faults
    for servo in CONFIG.servos:
        j = JOINTS.index(servo.joint)
        goals = bus.goals(servo.id)
        assert len(goals) >= 150, "one goal a control period"
        goal_rad = ticks_to_rad(np.array([g for _, g in goals[-len(times):]]), 1.0, 0.0)
        assert np.max(np.abs(goal_rad - commanded[-len(goal_rad):, j])) < 2 * RAD_PER_TICK
    assert np.sqrt(np.mean((measured[50:] - commanded[50:]) ** 2)) < 0.08, "the emulated servos follow"
    assert times[-1] - start > 2.0
    backend.close()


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
        assert abs(ticks_to_rad(np.array([last]), 1.0, 0.0)[0] - held[JOINTS.index(servo.joint)]) < 2 * RAD_PER_TICK, "the pose is held"
    backend.close()


@pytest.mark.parametrize("policy", ["stop_all", "continue_without"])
def test_servo_hardware_error_is_reported_with_the_policy(bus: BusEmulator, policy: str) -> None:
    backend = backend_on(bus, poll_group=20)  # one error read and one health read, alternating
    backend.bus = load_bus_config("humanoid20_dynamixel", port=bus.device).__class__(**{**backend.bus.__dict__, "on_servo_error": policy})
    bus.set_hardware_error(13, ct.OVERHEATING_ERROR)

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
    status = {s.joint: s for s in backend.status()}
    assert status["r_knee"].error_bits == ct.OVERHEATING_ERROR and status["r_knee"].temperature == 81
    backend.close()


def test_corrupted_replies_and_a_silent_servo_count_as_communication_errors(bus: BusEmulator) -> None:
    backend = backend_on(bus)
    bus.corrupt(3)
    bus.silence(7)
    for _ in range(3):
        backend.read_states()
    status = {s.joint: s for s in backend.status()}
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
    status = {s.joint: s for s in backend.status()}
    assert all(s.communication_errors == 0 for j, s in status.items() if j != "r_hip_yaw")
    assert np.allclose(backend.read_states().position, before, atol=0.01)
    backend.close()
