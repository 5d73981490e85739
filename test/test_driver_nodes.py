"""mujoco_sim and dynamixel_driver (on the bus emulator) through their ROS interface, on real rclpy:
the same client code drives either. The ExecuteTrajectory action (feedback, outcomes), the
torque and stop services, and /diagnostics during faults."""

from __future__ import annotations

import contextlib
import os
import queue
import threading
import time
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
from ros_graph import select
from test_graph import wait_for

from dance_description import load_robot

JOINTS = load_robot().joints
ARM = JOINTS.index("r_shoulder_pitch")


@contextlib.contextmanager
def driver(ros_graph: Any, name: str) -> Iterator[Any]:
    """Start one driver node; yields the bus emulator for dynamixel_driver, None for mujoco_sim."""
    if name == "mujoco_sim":
        ros_graph.start(select(["mujoco_sim"]), {})
        yield None
        return
    from servo_driver.dynamixel.config import load_bus_config
    from servo_driver.dynamixel.emulator import BusEmulator

    config = load_bus_config("humanoid20_dynamixel")
    with BusEmulator({s.id: s.model for s in config.servos}, baudrate=config.baudrate) as bus:
        ros_graph.start(select(["dynamixel_driver"], sim=False), {"port": bus.device, "baudrate": str(config.baudrate)})
        yield bus


class Client:
    """What any user of the driver interface writes: the action, the services, the topics."""

    def __init__(self, node: Any) -> None:
        from diagnostic_msgs.msg import DiagnosticArray
        from rclpy.action import ActionClient
        from sensor_msgs.msg import JointState
        from std_srvs.srv import SetBool, Trigger

        from dance_interfaces.action import ExecuteTrajectory

        self.node = node
        self.action = ActionClient(node, ExecuteTrajectory, "/dance_controller/execute_trajectory")
        self.torque = node.create_client(SetBool, "/dance_controller/set_torque")
        self.stop = node.create_client(Trigger, "/dance_controller/stop")
        self.states: list[np.ndarray] = []
        self.diagnostics: list[DiagnosticArray] = []
        self.feedback: list[Any] = []
        node.create_subscription(JointState, "/joint_states", lambda m: self.states.append(np.array(m.position)), 50)
        node.create_subscription(DiagnosticArray, "/diagnostics", self.diagnostics.append, 10)

    def wait(self, future: Any, timeout: float = 30.0) -> Any:
        assert wait_for(self.node, future.done, timeout), "no answer in time"
        return future.result()

    def trajectory(self, offset: float, seconds: float = 1.5, delay: float = 0.3, nan: bool = False,
                   start: np.ndarray | None = None) -> Any:
        """Raise the right arm by ``offset`` rad from the rest pose over ``seconds``, ``delay`` s from now."""
        from builtin_interfaces.msg import Duration
        from rclpy.duration import Duration as RosDuration
        from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

        msg = JointTrajectory(joint_names=list(JOINTS.names))
        msg.header.stamp = (self.node.get_clock().now() + RosDuration(seconds=delay)).to_msg()
        target = JOINTS.rest.copy()
        target[ARM] += offset
        if nan:
            target[ARM] = float("nan")
        for t, q in ((0.0, JOINTS.rest if start is None else start), (seconds, target)):
            msg.points.append(JointTrajectoryPoint(positions=q.tolist(), time_from_start=Duration(sec=int(t), nanosec=int(t % 1 * 1e9))))
        return msg

    def send(self, trajectory: Any) -> Any:
        from dance_interfaces.action import ExecuteTrajectory

        handle = self.wait(self.action.send_goal_async(ExecuteTrajectory.Goal(trajectory=trajectory), feedback_callback=self.feedback.append))
        assert handle.accepted
        return handle

    def result(self, handle: Any, timeout: float = 30.0) -> Any:
        return self.wait(handle.get_result_async(), timeout).result

    def robot_status(self) -> list[Any]:
        return [s for d in self.diagnostics for s in d.status if s.name.endswith(": robot")]


@pytest.mark.parametrize("name", ["mujoco_sim", "dynamixel_driver"])
def test_the_same_client_drives_either_driver(ros_graph: Any, ros_node: Any, name: str) -> None:
    from diagnostic_msgs.msg import DiagnosticStatus
    from std_srvs.srv import SetBool, Trigger

    from dance_interfaces.action import ExecuteTrajectory

    Result = ExecuteTrajectory.Result
    client = Client(ros_node)
    with driver(ros_graph, name):
        assert client.action.wait_for_server(timeout_sec=60.0), ros_graph.log(name)[-2000:]
        assert wait_for(ros_node, lambda: len(client.states) > 20, 30.0)
        assert wait_for(ros_node, lambda: abs(client.states[-1][ARM] - JOINTS.rest[ARM]) < 0.03, 15.0), "at rest first"

        rejected = client.result(client.send(client.trajectory(0.4, nan=True)))
        assert rejected.outcome == Result.REJECTED and "NaN" in rejected.message, rejected.message

        done = client.result(client.send(client.trajectory(0.4)))
        assert done.outcome == Result.SUCCEEDED, done.message
        assert client.feedback and max(f.feedback.progress for f in client.feedback) > 0.5
        assert wait_for(ros_node, lambda: abs(client.states[-1][ARM] - (JOINTS.rest[ARM] + 0.4)) < 0.05, 5.0), "the arm is up"
        assert done.tracking_error_max < 0.3

        # Goals long enough that the next request reaches the driver before one can end, however
        # loaded the machine is.
        first = client.send(client.trajectory(0.0, seconds=20.0))
        second = client.send(client.trajectory(0.2, seconds=20.0))
        assert client.result(first).outcome == Result.PREEMPTED
        assert client.wait(second.cancel_goal_async()) is not None
        canceled = client.result(second)
        assert canceled.outcome == Result.PREEMPTED and "canceled" in canceled.message

        wait_for(ros_node, lambda: False, 0.5)  # the cancel's braking settles
        third = client.send(client.trajectory(0.3, seconds=10.0, delay=0.0, start=client.states[-1]))
        time.sleep(0.5)
        stopped = client.wait(client.stop.call_async(Trigger.Request()))
        assert stopped.success
        aborted = client.result(third)
        assert aborted.outcome == Result.ABORTED and "dance_controller/stop" in aborted.message
        wait_for(ros_node, lambda: False, 0.3)  # braking at the acceleration limit, then holding
        held = client.states[-1][ARM]
        wait_for(ros_node, lambda: False, 1.0)
        assert abs(client.states[-1][ARM] - held) < 0.02, "after stop the pose is held"

        off = client.wait(client.torque.call_async(SetBool.Request(data=False)))
        assert off.success and "rest pose" in off.message
        assert wait_for(ros_node, lambda: abs(client.states[-1][ARM] - JOINTS.rest[ARM]) < 0.03, 15.0), "back at rest"
        assert all(s.level == DiagnosticStatus.OK for s in client.robot_status()[-3:]), [s.message for s in client.robot_status()[-3:]]
        assert all(ros_graph.alive().values())


def test_diagnostics_report_faults_and_recovery_on_the_bus(ros_graph: Any, ros_node: Any) -> None:
    from diagnostic_msgs.msg import DiagnosticStatus

    from dance_interfaces.action import ExecuteTrajectory
    from servo_driver.dynamixel.models import model

    client = Client(ros_node)
    with driver(ros_graph, "dynamixel_driver") as bus:
        assert client.action.wait_for_server(timeout_sec=60.0), ros_graph.log("dynamixel_driver")[-2000:]
        handle = client.send(client.trajectory(0.3, seconds=10.0, delay=0.0))  # still running when the cable is pulled
        time.sleep(0.5)
        bus.unplug()
        aborted = client.result(handle)
        assert aborted.outcome == ExecuteTrajectory.Result.ABORTED and "commanding stopped" in aborted.message, aborted.message
        assert wait_for(ros_node, lambda: any(s.level == DiagnosticStatus.ERROR for s in client.robot_status()), 5.0)
        assert "ttyDXL" in client.robot_status()[-1].message
        bus.replug()
        assert wait_for(ros_node, lambda: client.robot_status()[-1].level == DiagnosticStatus.WARN, 10.0), [(s.level, s.message) for s in client.robot_status()[-4:]]
        assert "the bus is back" in ros_graph.log("dynamixel_driver")

        bus.set_hardware_error(13, "overheating")

        def knee_reported() -> bool:
            return any(s.hardware_id == "r_knee" and s.level == DiagnosticStatus.ERROR
                       and {v.key: v.value for v in s.values}["error_bits"] == str(model("XM430-W350").error_bits("overheating"))
                       for d in client.diagnostics[-2:] for s in d.status)

        assert wait_for(ros_node, knee_reported, 10.0), "the overheating servo is on /diagnostics"
        assert client.robot_status()[-1].level == DiagnosticStatus.ERROR, "stop_all: commanding stops"
        assert all(ros_graph.alive().values())


def test_the_hardware_graph_drives_the_bus_at_the_driver_configs_rate(ros_graph: Any, ros_node: Any) -> None:
    """sim:=false config:=robotis_op3 and no baud rate given: the config's 2 Mbps, not a launch default."""
    from servo_driver.dynamixel.config import load_bus_config
    from servo_driver.dynamixel.emulator import BusEmulator

    config = load_bus_config("robotis_op3")
    assert config.baudrate == 2_000_000
    client = Client(ros_node)
    with BusEmulator({s.id: s.model for s in config.servos}, baudrate=config.baudrate) as bus:
        ros_graph.start(select(["dynamixel_driver"], sim=False), {"config": "robotis_op3", "port": bus.device})
        assert wait_for(ros_node, lambda: len(client.states) > 5, 60.0), ros_graph.log("dynamixel_driver")[-2000:]
        assert bus.port_baudrate() == 2_000_000, "the serial port was opened at the config's rate"


def test_a_newer_goal_replaces_an_older_one_however_their_threads_are_scheduled(ros_node: Any) -> None:
    """Goals replace each other in the order the driver accepted them, even when the older goal's
    execute thread starts last (as happens on a loaded machine)."""
    import rclpy
    from rclpy.executors import MultiThreadedExecutor

    from dance_interfaces.action import ExecuteTrajectory
    from servo_driver.control_server import ControlServer
    from servo_driver.driver_node import THREADS, DriverInterface
    from servo_driver.dummy_backend import DummyBackend

    class FirstGoalStartsLate(DriverInterface):
        started = 0

        def execute_goal(self, handle: Any) -> Any:
            self.started += 1
            if self.started == 1:
                time.sleep(1.5)
            return super().execute_goal(handle)

    backend = DummyBackend()
    backend.connect()
    backend.set_torque(True)
    node = rclpy.create_node(f"goal_order_driver_{id(backend)}", context=ros_node.context)
    reports: queue.SimpleQueue[Any] = queue.SimpleQueue()
    control = ControlServer(backend, load_robot(), 50.0, reports.put)
    control.activate()
    interface = FirstGoalStartsLate(node, control, reports, load_robot())
    executor = MultiThreadedExecutor(num_threads=THREADS, context=ros_node.context)
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        client = Client(ros_node)
        assert client.action.wait_for_server(timeout_sec=30.0)
        first = client.send(client.trajectory(0.1, seconds=2.0))
        second = client.send(client.trajectory(0.2, seconds=2.0))
        Result = ExecuteTrajectory.Result
        assert client.result(first).outcome == Result.PREEMPTED
        done = client.result(second)
        assert done.outcome == Result.SUCCEEDED, done.message
        assert abs(backend.read_states().position[ARM] - (JOINTS.rest[ARM] + 0.2)) < 0.02, "the newer goal's pose"
    finally:
        executor.shutdown()
        interface.destroy()
        control.close()
        node.destroy_node()


BURSTS = """
import sys, time
busy, idle, end = float(sys.argv[1]), float(sys.argv[2]), time.monotonic() + float(sys.argv[3])
while time.monotonic() < end:
    until = time.monotonic() + busy
    while time.monotonic() < until:
        pass
    time.sleep(idle)
"""


@contextlib.contextmanager
def bursts_of_work(seconds: float) -> Iterator[None]:
    """Both cores of a small machine busy in bursts of 20-30 ms out of 50, as the live tracker and
    the choreographer keep them while a song plays."""
    import subprocess
    import sys

    workers = [subprocess.Popen([sys.executable, "-c", BURSTS, busy, idle, str(seconds)]) for busy, idle in (("0.03", "0.02"), ("0.02", "0.03"))]
    try:
        yield
    finally:
        for worker in workers:
            worker.kill()
            worker.wait()


@pytest.mark.parametrize("name", ["mujoco_sim", "dynamixel_driver"])
def test_the_driver_keeps_its_control_rate_while_trajectories_stream_in(ros_graph: Any, ros_node: Any, name: str) -> None:
    """A trajectory replacing the running one seven times a second, as online_planner sends them,
    on a machine busy in bursts: /joint_states keeps coming at the control rate, with no gap of
    more than a few periods (the control loop stalling would stall the robot's motion with it),
    from the simulator and from the hardware driver on the bus emulator."""
    from builtin_interfaces.msg import Duration
    from rclpy.duration import Duration as RosDuration
    from rclpy.time import Time
    from sensor_msgs.msg import JointState
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    from dance_nodes.qos import latched

    stamps: list[float] = []
    ros_node.create_subscription(JointState, "/joint_states", lambda m: stamps.append(Time.from_msg(m.header.stamp).nanoseconds * 1e-9), 200)
    publisher = ros_node.create_publisher(JointTrajectory, "/dance_controller/joint_trajectory", latched())
    offsets = np.linspace(0.0, 2.0, 201)  # 2 s at 100 Hz

    def send() -> None:
        now = ros_node.get_clock().now()
        msg = JointTrajectory(joint_names=list(JOINTS.names))
        msg.header.stamp = (now + RosDuration(seconds=0.06)).to_msg()
        phase = now.nanoseconds * 1e-9
        for t in offsets:
            q = JOINTS.rest.copy()
            q[ARM] += 0.2 * np.sin(2 * np.pi * (phase + t) / 1.1)  # a smooth sway, whatever the start
            msg.points.append(JointTrajectoryPoint(positions=q.tolist(), time_from_start=Duration(sec=int(t), nanosec=int(t % 1 * 1e9))))
        publisher.publish(msg)

    with bursts_of_work(60.0), driver(ros_graph, name):
        assert wait_for(ros_node, lambda: len(stamps) > 50, 60.0), ros_graph.log(name)[-2000:]
        ros_node.create_timer(0.14, send)
        wait_for(ros_node, lambda: False, 1.0)
        streamed_from = len(stamps)
        wait_for(ros_node, lambda: False, 12.0)
        during = np.array(stamps[streamed_from:])
        gaps = np.diff(during)
        rate = (during.size - 1) / (during[-1] - during[0])
        # a loop that keeps its rate: 99-100 Hz here (dynamixel_driver on the emulator: 91-93 Hz, 65 on
        # a machine busy with more than this test), no gap over 50 ms; one that stalls: gaps of 0.3-0.7 s
        print(f"/joint_states at {rate:.1f} Hz, largest gap {1000 * gaps.max():.0f} ms")  # seen with pytest -s
        assert gaps.max() < 0.2 and rate > 50.0, (f"/joint_states at {rate:.0f} Hz, its largest gap {1000 * gaps.max():.0f} ms, "
                                                   f"{int(np.sum(gaps > 0.05))} gaps over 50 ms")
        assert all(ros_graph.alive().values())


def test_a_whole_songs_trajectory_arriving_does_not_stall_the_control_loop(ros_graph: Any, ros_node: Any) -> None:
    """planner_node sends the whole song's dance as one trajectory (here four minutes at 100 Hz,
    24 000 points) just before the music starts: reading it into the executor must not hold up
    the control loop, whose /joint_states keep their rate through its arrival."""
    from builtin_interfaces.msg import Duration
    from rclpy.duration import Duration as RosDuration
    from rclpy.time import Time
    from sensor_msgs.msg import JointState
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    from dance_nodes.qos import latched

    stamps: list[float] = []
    ros_node.create_subscription(JointState, "/joint_states", lambda m: stamps.append(Time.from_msg(m.header.stamp).nanoseconds * 1e-9), 500)
    publisher = ros_node.create_publisher(JointTrajectory, "/dance_controller/joint_trajectory", latched())
    msg = JointTrajectory(joint_names=list(JOINTS.names))
    for t in np.arange(0.0, 240.0, 0.01):
        q = JOINTS.rest.copy()
        q[ARM] += 0.2 * np.sin(2 * np.pi * t / 1.1)
        msg.points.append(JointTrajectoryPoint(positions=q.tolist(), velocities=[0.0] * len(q),
                                               time_from_start=Duration(sec=int(t), nanosec=int(t % 1 * 1e9))))
    with driver(ros_graph, "mujoco_sim"):
        assert wait_for(ros_node, lambda: len(stamps) > 100, 60.0), ros_graph.log("mujoco_sim")[-2000:]
        sent_from = len(stamps)
        msg.header.stamp = (ros_node.get_clock().now() + RosDuration(seconds=3.0)).to_msg()
        publisher.publish(msg)
        assert wait_for(ros_node, lambda: "trajectory of 240.0 s" in ros_graph.log("mujoco_sim"), 30.0), ros_graph.log("mujoco_sim")[-2000:]
        wait_for(ros_node, lambda: False, 1.0)
        gaps = np.diff(np.array(stamps[sent_from:]))
        # read under the control loop's lock with the garbage collector running, its 24 000 points
        # held the loop up 135-426 ms here (idle 2-core machine); read outside it, 32-44 ms
        print(f"largest /joint_states gap while the trajectory arrived: {1000 * gaps.max():.0f} ms")  # seen with pytest -s
        assert gaps.max() < 0.1, f"/joint_states stalled {1000 * gaps.max():.0f} ms while the trajectory arrived"


def test_a_trajectory_whose_points_differ_in_length_is_rejected_and_the_driver_runs_on(ros_graph: Any, ros_node: Any) -> None:
    """A malformed message (a point with fewer positions than the others) is refused with the
    point named, the robot holds its pose, and the driver goes on taking trajectories."""
    from builtin_interfaces.msg import Duration
    from sensor_msgs.msg import JointState
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    from dance_nodes.qos import latched

    states: list[Any] = []
    ros_node.create_subscription(JointState, "/joint_states", states.append, 10)
    publisher = ros_node.create_publisher(JointTrajectory, "/dance_controller/joint_trajectory", latched())
    names = ["r_shoulder_pitch", "l_elbow"]
    rest = [float(JOINTS.rest[JOINTS.index(n)]) for n in names]
    with driver(ros_graph, "mujoco_sim"):
        assert wait_for(ros_node, lambda: len(states) > 10, 60.0), ros_graph.log("mujoco_sim")[-2000:]
        bad = JointTrajectory(joint_names=names, points=[
            JointTrajectoryPoint(positions=rest, time_from_start=Duration(nanosec=100_000_000)),
            JointTrajectoryPoint(positions=rest[:1], time_from_start=Duration(nanosec=200_000_000))])
        publisher.publish(bad)
        assert wait_for(ros_node, lambda: "point 1 has 1 positions" in ros_graph.log("mujoco_sim"), 10.0), ros_graph.log("mujoco_sim")[-2000:]
        good = JointTrajectory(joint_names=names[:1], points=[
            JointTrajectoryPoint(positions=[rest[0] + 0.3], time_from_start=Duration(sec=1))])
        publisher.publish(good)
        arm = list(states[-1].name).index("r_shoulder_pitch")
        assert wait_for(ros_node, lambda: abs(states[-1].position[arm] - (rest[0] + 0.3)) < 0.02, 10.0), ros_graph.log("mujoco_sim")[-2000:]
        assert all(ros_graph.alive().values())



def _servo_of(joint: str) -> int:
    from servo_driver.dynamixel.config import load_bus_config

    return next(s.id for s in load_bus_config("humanoid20_dynamixel").servos if s.joint == joint)


def test_a_held_up_driver_node_does_not_hold_up_the_servos(ros_graph: Any, ros_node: Any) -> None:
    """The dynamixel_driver node's process stopped for half a second (as Fast DDS's publish at
    times holds it, ros2/rmw#209): its control loop, in a process of its own, goes on writing the
    trajectory's goals to the servos on the bus emulator at its rate, and the /joint_states of
    those ticks come afterwards, each with its tick's stamp."""
    import os
    import signal

    from rclpy.time import Time
    from sensor_msgs.msg import JointState
    from trajectory_msgs.msg import JointTrajectory

    from dance_nodes.qos import latched

    states: list[tuple[float, float]] = []
    ros_node.create_subscription(JointState, "/joint_states", lambda m: states.append(
        (Time.from_msg(m.header.stamp).nanoseconds * 1e-9, m.position[ARM])), 500)
    publisher = ros_node.create_publisher(JointTrajectory, "/dance_controller/joint_trajectory", latched())
    client = Client(ros_node)
    with driver(ros_graph, "dynamixel_driver") as bus:
        assert wait_for(ros_node, lambda: len(states) > 50, 60.0), ros_graph.log("dynamixel_driver")[-2000:]
        wait_for(ros_node, lambda: False, 3.0)  # the slow move to rest ends
        publisher.publish(client.trajectory(0.4, seconds=2.0, delay=0.2))
        wait_for(ros_node, lambda: False, 0.8)
        node = ros_graph.processes["dynamixel_driver"].pid
        os.kill(node, signal.SIGSTOP)
        frozen_from = time.time()
        time.sleep(0.5)
        frozen_until = time.time()
        os.kill(node, signal.SIGCONT)
        wait_for(ros_node, lambda: False, 2.0)
        offset = time.time() - time.monotonic()  # the emulator logs monotonic time
        written = [(t + offset, g) for t, g in bus.goals(_servo_of("r_shoulder_pitch"))]
        goals = [(t, g) for t, g in written if frozen_from <= t <= frozen_until]
        before = [t for t, _ in written if frozen_from - (frozen_until - frozen_from) <= t < frozen_from]
        assert all(ros_graph.alive().values()), ros_graph.log("dynamixel_driver")[-2000:]
    # a loop in the node's process: no goal written while it is stopped; here as many as in the
    # half second before (about 45 on an idle machine, fewer on a busy one)
    assert len(goals) >= 0.8 * len(before) > 0, f"{len(goals)} goal writes to the arm's servo in the 0.5 s the node was stopped, {len(before)} before"
    assert abs(goals[-1][1] - goals[0][1]) > 20, "the arm's goal went on moving with the trajectory"
    stamps = np.array([s for s, _ in states if frozen_from - 0.2 <= s <= frozen_until + 0.2])
    assert stamps.size > 50 and np.diff(stamps).max() < 0.1, f"/joint_states' stamps have a gap of {1000 * np.diff(stamps).max():.0f} ms"


def test_when_the_driver_node_dies_its_control_process_brakes_holds_and_ends(ros_graph: Any, ros_node: Any) -> None:
    """The dynamixel_driver node killed while the arm moves: its control process brakes, holds
    the pose (no goal after the braking second moves the arm's servo) and ends, leaving no
    process that still owns the serial port."""
    import os
    import signal

    from sensor_msgs.msg import JointState
    from trajectory_msgs.msg import JointTrajectory

    from dance_nodes.qos import latched

    states: list[Any] = []
    ros_node.create_subscription(JointState, "/joint_states", states.append, 50)
    publisher = ros_node.create_publisher(JointTrajectory, "/dance_controller/joint_trajectory", latched())
    client = Client(ros_node)
    with driver(ros_graph, "dynamixel_driver") as bus:
        assert wait_for(ros_node, lambda: len(states) > 50, 60.0), ros_graph.log("dynamixel_driver")[-2000:]
        wait_for(ros_node, lambda: False, 3.0)
        node = ros_graph.processes["dynamixel_driver"].pid
        children = [int(p) for task in os.listdir(f"/proc/{node}/task") for p in open(f"/proc/{node}/task/{task}/children").read().split()
                    if "spawn_main" in open(f"/proc/{p}/cmdline").read()]
        assert len(children) == 1, f"the node's spawned processes: {children}"
        publisher.publish(client.trajectory(0.6, seconds=3.0, delay=0.0))
        wait_for(ros_node, lambda: False, 1.0)
        os.kill(node, signal.SIGKILL)
        killed = time.monotonic()
        while os.path.exists(f"/proc/{children[0]}") and "zombie" not in open(f"/proc/{children[0]}/status").read():
            assert time.monotonic() - killed < 10.0, "the control process outlived its node by 10 s"
            time.sleep(0.05)
        goals = [(t, g) for t, g in bus.goals(_servo_of("r_shoulder_pitch")) if t >= killed]
    assert goals, "no goal written after the node died: its control process did not brake"
    held = [g for t, g in goals if t >= killed + 0.5]
    assert held, f"no goal written from 0.5 s after the node died: the last at {goals[-1][0] - killed:.2f} s"
    assert max(held) - min(held) <= 1, f"the arm's goal moved {max(held) - min(held)} ticks after braking"
    rest = goals[0][1]
    assert abs(held[-1] - rest) < 200, "braked near where it was, not driven anywhere"
    assert "the node that commands the servos is gone" in ros_graph.log("dynamixel_driver"), "and says so in the node's log"


def test_when_the_control_process_dies_the_node_reports_it_and_stays_up(ros_graph: Any, ros_node: Any) -> None:
    """mujoco_sim's control process killed (a crash in the physics, say): the node logs it once,
    /diagnostics says so at ERROR, a trajectory is refused with the reason and the action's goal
    rejected, and the node process itself stays up for whoever restarts it."""
    import os
    import signal

    from diagnostic_msgs.msg import DiagnosticStatus
    from trajectory_msgs.msg import JointTrajectory

    from dance_interfaces.action import ExecuteTrajectory
    from dance_nodes.qos import latched

    client = Client(ros_node)
    publisher = ros_node.create_publisher(JointTrajectory, "/dance_controller/joint_trajectory", latched())
    with driver(ros_graph, "mujoco_sim"):
        assert wait_for(ros_node, lambda: len(client.states) > 10, 60.0), ros_graph.log("mujoco_sim")[-2000:]
        node = ros_graph.processes["mujoco_sim"].pid
        control = [int(p) for task in os.listdir(f"/proc/{node}/task") for p in open(f"/proc/{node}/task/{task}/children").read().split()
                   if "spawn_main" in open(f"/proc/{p}/cmdline").read()]
        assert len(control) == 1, f"the node's spawned processes: {control}"
        os.kill(control[0], signal.SIGKILL)
        log = lambda: ros_graph.log("mujoco_sim")  # noqa: E731
        assert wait_for(ros_node, lambda: "the control loop's process has ended" in log(), 10.0), log()[-2000:]
        assert wait_for(ros_node, lambda: any(s.level == DiagnosticStatus.ERROR and "control process has ended" in s.message
                                              for s in client.robot_status()), 5.0), [s.message for s in client.robot_status()[-3:]]
        publisher.publish(client.trajectory(0.2))
        assert wait_for(ros_node, lambda: "trajectory refused: the control process has ended" in log(), 10.0), log()[-2000:]
        assert client.action.wait_for_server(timeout_sec=10.0)
        result = client.result(client.send(client.trajectory(0.2)))
        assert result.outcome == ExecuteTrajectory.Result.REJECTED and "control process has ended" in result.message, result.message
        assert log().count("the control loop's process has ended") == 1, "reported once"
        assert ros_graph.alive()["mujoco_sim"], "the node stays up"


def test_the_hardware_drivers_lifecycle_goes_to_rest_before_torque_off_and_comes_back(ros_graph: Any, ros_node: Any) -> None:
    """dynamixel_driver through its lifecycle services, as a lifecycle manager drives it: deactivate
    moves the raised arm slowly back to rest and only then switches torque off, /joint_states
    stop; cleanup lets go of the port and ends the control process; configure and activate bring
    torque and /joint_states back, holding the pose."""
    from lifecycle_msgs.msg import Transition
    from lifecycle_msgs.srv import ChangeState

    change = ros_node.create_client(ChangeState, "/dynamixel_driver/change_state")
    client = Client(ros_node)
    arm = _servo_of("r_shoulder_pitch")

    def transition(kind: int) -> None:
        assert change.wait_for_service(timeout_sec=30.0)
        response = client.wait(change.call_async(ChangeState.Request(transition=Transition(id=kind))), 60.0)
        assert response.success, f"transition {kind} failed: {ros_graph.log('dynamixel_driver')[-1500:]}"

    with driver(ros_graph, "dynamixel_driver") as bus:
        assert client.action.wait_for_server(timeout_sec=60.0), ros_graph.log("dynamixel_driver")[-2000:]
        result = client.result(client.send(client.trajectory(0.5, seconds=1.0, delay=0.0)))
        assert result.outcome == 0, result.message
        asked = time.monotonic()
        transition(Transition.TRANSITION_DEACTIVATE)
        assert bus.register(arm, "torque_enable") == 0, "torque off after deactivate"
        after = [(t, g) for t, g in bus.goals(arm) if t >= asked]
        ticks = np.array([g for _, g in after])
        assert after and after[-1][0] - after[0][0] >= 1.0, "a slow move of a second or more, not a drop"
        rest_tick = ticks[-1]
        assert abs(ticks[0] - rest_tick) > 100 and np.all(np.abs(np.diff(ticks)) < 40), "from the raised arm to rest, in small steps"
        count = len(client.states)
        time.sleep(0.5)
        wait_for(ros_node, lambda: False, 0.5)
        assert len(client.states) - count < 5, "no /joint_states while inactive"

        transition(Transition.TRANSITION_CLEANUP)
        node = ros_graph.processes["dynamixel_driver"].pid
        spawned = [p for task in os.listdir(f"/proc/{node}/task") for p in open(f"/proc/{node}/task/{task}/children").read().split()
                   if os.path.exists(f"/proc/{p}/cmdline") and "spawn_main" in open(f"/proc/{p}/cmdline").read()]
        assert not spawned, f"the control process outlived cleanup: {spawned}"

        transition(Transition.TRANSITION_CONFIGURE)
        transition(Transition.TRANSITION_ACTIVATE)
        assert bus.register(arm, "torque_enable") == 1, "torque on after activate"
        count = len(client.states)
        assert wait_for(ros_node, lambda: len(client.states) > count + 20, 10.0), "/joint_states back"
        result = client.result(client.send(client.trajectory(0.2, seconds=1.0, delay=0.0)))
        assert result.outcome == 0, result.message
