"""A ControlServer in a process of its own, and the node's handle on it (ROS-free).

``ControlProcess.start(make_backend, robot, rate)`` spawns a fresh Python (no DDS, no rclpy in
it) that calls ``make_backend()`` (a picklable callable: ``mujoco_backend`` or
``dynamixel_backend`` here, bound with functools.partial), serves the handle's requests over a
pipe and puts every TickReport and Event on ``reports``, a queue whose writes never wait for the
reader, so a node that stalls cannot stall the loop: its reports wait in the queue. The handle
has ControlServer's requests; each raises what the server raised (BackendError,
TrajectoryRejected), and BackendError once the process is gone or when it does not answer in
time (then it is ended: a hung loop must not hang the node).

When the node's process dies, its end of the pipe closes (or a reply finds no reader, if it died
waiting for one): the server brakes, holds the pose a second and lets go of the backend (the
servos keep their torque and the pose), saying so on stderr, the node's log. Ctrl-C reaches
the whole process group; the server ignores it, so that the node's shutdown can still move the
robot to rest through it.
"""

from __future__ import annotations

import multiprocessing
import multiprocessing.queues
import signal
import sys
import threading
from collections.abc import Callable
from multiprocessing.connection import Connection
from typing import Any

from servo_driver.backend import Backend
from servo_driver.control_server import ORPHANED_HOLD, ControlServer, DiagnosticsSnapshot
from servo_driver.controller import LoopStatus
from servo_driver.errors import BackendError, TrajectoryRejected
from servo_driver.goals import Goal
from servo_driver.trajectory import Trajectory

START_TIMEOUT = 60.0  # s for the process to import, connect and configure its backend
REPLY_TIMEOUT = 5.0  # s for a reply: the process answers in milliseconds unless it hangs (on a bus write, say)
SLOW_REPLY_TIMEOUTS = {"deactivate": 60.0, "close": 15.0}  # a slow move to rest, a loop thread to join first
REQUESTS = ("activate", "deactivate", "submit", "stop", "set_torque", "try_recover", "status", "diagnostics")


def mujoco_backend(robot: str, viewer: bool = False) -> Backend:
    """The MuJoCo twin of ``robot``, loaded, torque on; physics runs as fast as it can inside each
    tick (the control loop paces itself)."""
    from dance_description import load_robot
    from servo_driver.mujoco_backend import MujocoBackend

    backend = MujocoBackend(robot=load_robot(robot), realtime=False, viewer=viewer)
    backend.connect()
    backend.set_torque(True)
    return backend


def dynamixel_backend(robot: str, bus: Any) -> Backend:
    """The servos of ``bus`` (a BusConfig) for ``robot``'s joints, connected and configured."""
    from dance_description import load_robot
    from servo_driver.dynamixel.backend import DynamixelBackend

    backend = DynamixelBackend(load_robot(robot), bus)
    backend.connect()
    backend.configure()
    return backend


def _serve(make_backend: Callable[[], Backend], robot: str, rate: float, commands: Connection,
           reports: multiprocessing.queues.Queue) -> None:
    import gc

    from dance_description import load_robot

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    reports.cancel_join_thread()  # ending must not wait for a reader that has gone
    try:
        backend = make_backend()
        server = ControlServer(backend, load_robot(robot), rate, reports.put)
    except (BackendError, ValueError) as error:
        _reply(commands, "failed", str(error))
        return
    if not _reply(commands, "ready", list(getattr(backend, "warnings", []))):
        server.close()  # the node died while this process started: the loop never ran
        return
    gc.collect()
    gc.freeze()  # what start-up made stays out of the collections the loop waits out
    while True:
        try:
            name, args = commands.recv()
        except (EOFError, OSError):
            _orphaned(server, "its end of the pipe closed")
            return
        if name == "close":
            server.close()
            _reply(commands, "ok", None)
            return
        try:
            if name not in REQUESTS:
                raise BackendError(f"control process: no request {name!r} (expected one of {', '.join(REQUESTS)})")
            kind, payload = "ok", getattr(server, name)(*args)
        except (BackendError, TrajectoryRejected) as error:
            kind, payload = "raised", error
        except Exception as error:  # noqa: BLE001 - the node hears of it; the loop goes on
            kind, payload = "raised", BackendError(f"control process: {name} failed: {type(error).__name__}: {error}")
        if not _reply(commands, kind, payload):
            _orphaned(server, f"it went while waiting for the reply to {name}")
            return


def _reply(commands: Connection, kind: str, payload: object) -> bool:
    """Send a reply; False when no one is there to read it (the node died waiting for it)."""
    try:
        commands.send((kind, payload))
    except OSError:  # BrokenPipeError, ConnectionResetError
        return False
    return True


def _orphaned(server: ControlServer, why: str) -> None:
    print(f"control process: the node that commands the servos is gone ({why}): braking, holding the pose "
          f"{ORPHANED_HOLD:g} s, then letting go", file=sys.stderr, flush=True)
    server.orphaned()


class ControlProcess:
    """The node's handle on a ControlServer in its own process."""

    def __init__(self, process: multiprocessing.process.BaseProcess, commands: Connection,
                 reports: multiprocessing.queues.Queue, warnings: list[str]) -> None:
        self.process, self.commands, self.reports, self.warnings = process, commands, reports, warnings
        self.lock = threading.Lock()  # one request at a time: replies come in order

    @classmethod
    def start(cls, make_backend: Callable[[], Backend], robot: str, rate: float) -> ControlProcess:
        """Spawn the process and wait for its backend. Raises BackendError with the backend's reason."""
        context = multiprocessing.get_context("spawn")  # a fork would copy the DDS threads' locks
        ours, theirs = context.Pipe()
        reports = context.Queue()
        process = context.Process(target=_serve, args=(make_backend, robot, rate, theirs, reports),
                                  name="control", daemon=True)
        process.start()
        theirs.close()
        if not ours.poll(START_TIMEOUT):
            process.kill()
            raise BackendError(f"the control process did not start in {START_TIMEOUT:.0f} s")
        try:
            kind, payload = ours.recv()
        except EOFError:
            process.join(5.0)
            raise BackendError(f"the control process ended on start (exit code {process.exitcode})") from None
        if kind == "failed":
            process.join(5.0)
            raise BackendError(payload)
        return cls(process, ours, reports, payload)

    @property
    def alive(self) -> bool:
        return self.process.is_alive()

    def _request(self, name: str, *args: object) -> Any:
        """The reply to ``name``. A process that does not answer in time is hung: it is ended
        (the servos keep their torque and their last goal) rather than left to hang the node."""
        timeout = SLOW_REPLY_TIMEOUTS.get(name, REPLY_TIMEOUT)
        with self.lock:
            try:
                self.commands.send((name, args))
                if not self.commands.poll(timeout):
                    self.process.kill()
                    self.process.join(5.0)
                    raise BackendError(f"the control process did not answer {name} in {timeout:g} s: it was ended "
                                       "(the servos hold their last goal)")
                kind, payload = self.commands.recv()
            except (EOFError, OSError):
                raise BackendError(f"the control process has ended (exit code {self.process.exitcode})") from None
        if kind == "raised":
            raise payload
        return payload

    def activate(self, rest: bool = False) -> None:
        self._request("activate", rest)

    def deactivate(self, rest: bool = True) -> list[str]:
        return list(self._request("deactivate", rest))

    def submit(self, trajectory: Trajectory) -> Goal:
        goal: Goal = self._request("submit", trajectory)
        return goal

    def stop(self) -> None:
        self._request("stop")

    def set_torque(self, enabled: bool) -> str:
        return str(self._request("set_torque", enabled))

    def try_recover(self) -> bool:
        return bool(self._request("try_recover"))

    def status(self) -> LoopStatus:
        status: LoopStatus = self._request("status")
        return status

    def diagnostics(self) -> DiagnosticsSnapshot:
        snapshot: DiagnosticsSnapshot = self._request("diagnostics")
        return snapshot

    def close(self) -> None:
        """Stop the loop where it is, let go of the backend, end the process."""
        if self.alive:
            try:
                self._request("close")
            except BackendError:
                pass
        self.process.join(5.0)
        if self.process.is_alive():
            self.process.kill()
            self.process.join(5.0)
        self.commands.close()
        self.reports.close()
        self.reports.join_thread()
