"""The control loop's own process (control_process.py) when the node that commands it goes away:
the process is spawned for real, its backend is the real Dynamixel SDK on the bus emulator, and
"the node dies" is its end of the pipe closing, at the two moments a killed node can leave it;
"the process hangs" is the process stopped (SIGSTOP)."""

from __future__ import annotations

import functools
import os
import signal
import threading
import time
from collections.abc import Iterator

import numpy as np
import pytest

from dance_description import load_robot
from servo_driver import control_process
from servo_driver.control_process import ControlProcess, dynamixel_backend
from servo_driver.dummy_backend import DummyBackend
from servo_driver.dynamixel.config import load_bus_config
from servo_driver.dynamixel.emulator import BusEmulator
from servo_driver.errors import BackendError
from servo_driver.trajectory import Trajectory

ROBOT = "humanoid20"
JOINTS = load_robot(ROBOT).joints
ARM = JOINTS.index("r_shoulder_pitch")
CONFIG = load_bus_config("humanoid20_dynamixel")
ARM_SERVO = next(s.id for s in CONFIG.servos if s.joint == "r_shoulder_pitch")
RATE = 100.0


@pytest.fixture
def moving() -> Iterator[tuple[BusEmulator, ControlProcess]]:
    """The control process on the bus emulator, 1 s into a 3 s raise of the right arm."""
    with BusEmulator({s.id: s.model for s in CONFIG.servos}, baudrate=CONFIG.baudrate) as bus:
        bus_config = load_bus_config("humanoid20_dynamixel", port=bus.device)
        control = ControlProcess.start(functools.partial(dynamixel_backend, ROBOT, bus_config), ROBOT, RATE)
        try:
            control.activate()
            raised = JOINTS.rest.copy()
            raised[ARM] += 0.6
            control.submit(Trajectory(JOINTS.names, np.array([0.0, 3.0]), np.array([JOINTS.rest, raised])))
            time.sleep(1.0)
            yield bus, control
        finally:
            control.process.kill()
            control.process.join(5.0)


def ended_after(control: ControlProcess, gone: float) -> float:
    """Seconds from ``gone`` until the process ends (at most 10)."""
    control.process.join(10.0)
    assert not control.process.is_alive(), "the control process outlived its node by 10 s"
    return time.monotonic() - gone


def assert_braked_and_held(bus: BusEmulator, gone: float) -> None:
    goals = [(t, g) for t, g in bus.goals(ARM_SERVO) if t >= gone]
    assert goals, "no goal written after the node went: the control process did not brake"
    held = [g for t, g in goals if t >= gone + 0.5]
    assert held, f"no goal written from 0.5 s after the node went: the last at {goals[-1][0] - gone:.2f} s"
    assert max(held) - min(held) <= 1, f"the arm's goal moved {max(held) - min(held)} ticks after braking"


def test_a_node_gone_between_requests_leaves_the_arm_braked_and_held(moving: tuple[BusEmulator, ControlProcess]) -> None:
    bus, control = moving
    control.commands.close()
    gone = time.monotonic()
    assert ended_after(control, gone) >= 0.9, "let go of the servos before holding the pose a second"
    assert control.process.exitcode == 0
    assert_braked_and_held(bus, gone)


def test_a_node_gone_while_waiting_for_a_reply_leaves_the_arm_braked_and_held(moving: tuple[BusEmulator, ControlProcess]) -> None:
    """A node killed in the middle of a request: the reply finds no one to read it (a broken
    pipe), which must brake and hold as the closed pipe does, not end the process on the spot
    with the arm stopped mid-move."""
    bus, control = moving
    control.commands.send(("diagnostics", ()))
    control.commands.close()
    gone = time.monotonic()
    assert ended_after(control, gone) >= 0.9, "let go of the servos before holding the pose a second"
    assert control.process.exitcode == 0, "the control process died of its unread reply"
    assert_braked_and_held(bus, gone)


def test_a_hung_control_process_is_ended_and_named_instead_of_hanging_the_node(monkeypatch: pytest.MonkeyPatch) -> None:
    """A control process that stops answering (stuck in a write to a bus that no longer drains,
    say): the request raises, naming itself, in the reply timeout; the process is ended, so the
    node's next request says it has ended at once instead of waiting on it too."""
    monkeypatch.setattr(control_process, "REPLY_TIMEOUT", 0.5)
    control = ControlProcess.start(DummyBackend, ROBOT, RATE)
    try:
        control.activate()
        assert not control.status().stopped
        os.kill(control.process.pid, signal.SIGSTOP)
        raised: list[Exception] = []
        asking = threading.Thread(target=lambda: raised.append(pytest.raises(BackendError, control.status).value), daemon=True)
        asking.start()
        asking.join(4.0)
        assert not asking.is_alive(), "the request waits on the hung process"
        assert raised and "did not answer status in 0.5 s: it was ended" in str(raised[0]), raised
        assert not control.alive
        asked = time.monotonic()
        with pytest.raises(BackendError, match="the control process has ended"):
            control.diagnostics()
        assert time.monotonic() - asked < 0.5
    finally:
        control.process.kill()
        control.process.join(5.0)
