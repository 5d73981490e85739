"""One contract, every backend: the dummy, MuJoCo, and the Dynamixel backend on the real
dynamixel-sdk against the bus emulator, on both protocols. Callers rely on nothing else."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest

from dance_description import load_robot
from servo_driver.backend import Backend, BalanceReport, JointStates
from servo_driver.dummy_backend import DummyBackend
from servo_driver.errors import BackendError

ROBOT = load_robot()
JOINTS = ROBOT.joints
KINDS = ["dummy", "mujoco", "dynamixel_protocol2", "dynamixel_protocol1"]
CONFIGS = {"dynamixel_protocol2": "humanoid20_dynamixel", "dynamixel_protocol1": "humanoid20_mx28_protocol1"}
TRACKING = {"dummy": 1e-9, "mujoco": 0.05, "dynamixel_protocol2": 0.01, "dynamixel_protocol1": 0.01}  # rad after 0.5 s


@pytest.fixture(params=KINDS)
def backend(request: pytest.FixtureRequest) -> Iterator[tuple[str, Backend]]:
    kind = request.param
    if kind == "dummy":
        made: Backend = DummyBackend(ROBOT)
        made.connect()
        made.configure()
        yield kind, made
        made.close()
        return
    if kind == "mujoco":
        from servo_driver.mujoco_backend import MujocoBackend

        made = MujocoBackend(robot=ROBOT)
        made.connect()
        made.configure()
        yield kind, made
        made.close()
        return
    from servo_driver.dynamixel.backend import DynamixelBackend
    from servo_driver.dynamixel.config import load_bus_config
    from servo_driver.dynamixel.emulator import BusEmulator

    config = load_bus_config(CONFIGS[kind])
    with BusEmulator({s.id: s.model for s in config.servos}, baudrate=config.baudrate) as bus:
        made = DynamixelBackend(ROBOT, load_bus_config(CONFIGS[kind], port=bus.device))
        made.connect()
        made.configure()
        yield kind, made
        made.close()


def test_states_come_in_joint_order_with_time(backend: tuple[str, Backend]) -> None:
    _, b = backend
    assert b.joint_names == JOINTS.names
    first = b.read_states()
    assert isinstance(first, JointStates)
    for values in (first.position, first.velocity, first.effort):
        assert values.shape == (len(JOINTS.names),) and np.all(np.isfinite(values))
    b.wait_until(b.now() + 0.05)
    assert b.read_states().stamp > first.stamp


def test_goals_are_followed_under_torque(backend: tuple[str, Backend]) -> None:
    kind, b = backend
    goal = JOINTS.rest.copy()
    goal[JOINTS.index("l_elbow")] += 0.2
    goal[JOINTS.index("head_pan")] -= 0.15
    b.set_torque(True)
    end = b.now() + 0.5
    while b.now() < end:
        b.read_states()
        b.write_goals(goal)
        b.wait_until(b.now() + 0.01)
    reached = b.read_states().position
    moved = [JOINTS.index("l_elbow"), JOINTS.index("head_pan")]
    assert np.max(np.abs(reached[moved] - goal[moved])) < TRACKING[kind], reached[moved] - goal[moved]


def test_wrong_goal_vectors_are_refused_with_a_backend_error(backend: tuple[str, Backend]) -> None:
    _, b = backend
    with pytest.raises(BackendError, match="goals for"):
        b.write_goals(np.zeros(3))


def test_time_passes_by_wait_and_by_step(backend: tuple[str, Backend]) -> None:
    _, b = backend
    start = b.now()
    b.step(0.02)  # a simulator advances, hardware's clock runs anyway
    b.wait_until(start + 0.04)
    assert b.now() >= start + 0.04 - 1e-9


def test_faults_health_and_recovery_have_their_defaults(backend: tuple[str, Backend]) -> None:
    _, b = backend
    assert b.faults() == [] and b.faults() == [], "nothing went wrong, and faults are given once"
    assert b.lost is False
    health = b.health()
    assert [h.joint for h in health] == list(JOINTS.names)
    assert all(np.isfinite(h.temperature) or np.isnan(h.temperature) for h in health)
    balance = b.balance()
    assert balance is None or (isinstance(balance, BalanceReport) and not balance.fell)
    assert isinstance(b.recover(), bool)
    b.close()
    b.close()  # idempotent
