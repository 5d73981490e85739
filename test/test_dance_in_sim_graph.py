"""The whole sim graph (music player on its null output): /joint_states follow the planned dance."""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from rclpy.time import Time
from ros_graph import select
from test_graph import LATCHED, SONG, wait_for


def test_joint_states_follow_the_planned_dance(ros_graph: Any, ros_node: Any) -> None:
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
    from sensor_msgs.msg import JointState
    from trajectory_msgs.msg import JointTrajectory

    from dance_interfaces.msg import Beat, DancePlan

    trajectories: list[JointTrajectory] = []
    plans: list[DancePlan] = []
    states: list[tuple[float, np.ndarray]] = []
    beats: list[Beat] = []
    diagnostics: list[DiagnosticArray] = []
    ros_node.create_subscription(JointTrajectory, "/dance/trajectory", trajectories.append, LATCHED)
    ros_node.create_subscription(DancePlan, "/dance/plan", plans.append, LATCHED)
    ros_node.create_subscription(Beat, "/music/beat", beats.append, 50)
    ros_node.create_subscription(DiagnosticArray, "/diagnostics", diagnostics.append, 10)
    names: list[str] = []

    def on_state(msg: JointState) -> None:
        names[:] = list(msg.name)
        states.append((Time.from_msg(msg.header.stamp).nanoseconds * 1e-9, np.array(msg.position)))

    ros_node.create_subscription(JointState, "/joint_states", on_state, 50)
    ros_graph.start(select(["music_analyzer", "music_player", "motion_library", "dance_planner", "mujoco_sim"]), {"music": SONG})
    assert wait_for(ros_node, lambda: bool(trajectories and plans), 120.0), {n: ros_graph.log(n)[-1500:] for n in ros_graph.processes}
    trajectory = trajectories[0]
    start = Time.from_msg(trajectory.header.stamp).nanoseconds * 1e-9
    music_start = Time.from_msg(plans[0].header.stamp).nanoseconds * 1e-9
    first_segment = plans[0].segments[0].start
    until = music_start + first_segment + 8.0
    assert wait_for(ros_node, lambda: bool(states) and states[-1][0] > until, until - time.time() + 30.0)

    times = np.array([p.time_from_start.sec + p.time_from_start.nanosec * 1e-9 for p in trajectory.points]) + start
    planned = np.array([p.positions for p in trajectory.points])
    order = [list(trajectory.joint_names).index(n) for n in names]
    window = [(t, q) for t, q in states if music_start + first_segment <= t <= until]
    assert len(window) > 200, "joint states at the control rate during the dance"
    measured = np.array([q for _, q in window])
    expected = np.column_stack([np.interp([t for t, _ in window], times, planned[:, j]) for j in order])
    rmse = float(np.sqrt(np.mean((measured - expected) ** 2)))
    moved = float(np.ptp(measured, axis=0).max())
    assert moved > 0.15, f"the robot dances, it does not stand still (range {moved:.3f} rad): {ros_graph.log('mujoco_sim')[-3000:]}"
    assert rmse < 0.12, f"joint states follow the plan (RMSE {rmse:.3f} rad)"
    robot = [s for d in diagnostics for s in d.status if s.name.endswith(": robot")]
    assert robot and all(s.level == DiagnosticStatus.OK for s in robot), [s.message for s in robot]
    heard = [b for b in beats if b.segment_index >= 0]
    assert heard and heard[0].label == plans[0].segments[0].label, \
        (f"{len(beats)} beats, segments {[b.segment_index for b in beats[:8]]}, first segment at {first_segment:.2f} s: "
         f"{ros_graph.log('music_player')[-1500:]}")
    assert all(ros_graph.alive().values())


def test_the_same_dance_on_dynamixel_servos_through_the_bus_emulator(ros_graph: Any, ros_node: Any) -> None:
    """sim:=false: dynamixel_driver on the real dynamixel-sdk, the emulator on a pseudo-terminal;
    the plan reaches the driver as an ExecuteTrajectory goal (execution:=action)."""
    from trajectory_msgs.msg import JointTrajectory

    from dance_interfaces.msg import DancePlan
    from servo_driver.dynamixel.config import load_bus_config
    from servo_driver.dynamixel.emulator import BusEmulator
    from servo_driver.dynamixel.models import model
    from servo_driver.dynamixel.units import ticks_to_rad

    config = load_bus_config("humanoid20_dynamixel")
    trajectories: list[JointTrajectory] = []
    plans: list[DancePlan] = []
    ros_node.create_subscription(JointTrajectory, "/dance/trajectory", trajectories.append, LATCHED)
    ros_node.create_subscription(DancePlan, "/dance/plan", plans.append, LATCHED)
    with BusEmulator({s.id: s.model for s in config.servos}, baudrate=config.baudrate) as bus:
        nodes = select(["music_analyzer", "motion_library", "dance_planner", "dynamixel_driver"], sim=False)
        ros_graph.start(nodes, {"music": SONG, "port": bus.device, "baudrate": str(config.baudrate), "execution": "action"})
        assert wait_for(ros_node, lambda: bool(trajectories and plans), 120.0), {n: ros_graph.log(n)[-1500:] for n in ros_graph.processes}
        trajectory = trajectories[0]
        start = Time.from_msg(trajectory.header.stamp).nanoseconds * 1e-9
        music_start = Time.from_msg(plans[0].header.stamp).nanoseconds * 1e-9
        until = music_start + plans[0].segments[0].start + 6.0
        wait_for(ros_node, lambda: time.time() > until, until - time.time() + 5.0)
        times = np.array([p.time_from_start.sec + p.time_from_start.nanosec * 1e-9 for p in trajectory.points]) + start
        planned = np.array([p.positions for p in trajectory.points])
        names = list(trajectory.joint_names)
        offset = time.time() - time.monotonic()  # the emulator logs monotonic time
        errors = []
        for servo in config.servos:
            goals = [(t + offset, g) for t, g in bus.goals(servo.id) if music_start + 1.0 <= t + offset <= until]
            assert len(goals) > 200, f"{servo.joint}: goals reach the bus at the control rate: {ros_graph.log('dynamixel_driver')[-2000:]}"
            x = model("XM430-W350")
            goal_rad = ticks_to_rad(np.array([g for _, g in goals]), 1.0, 0.0, x.rad_per_tick, x.center_tick)
            expected = np.interp([t for t, _ in goals], times, planned[:, names.index(servo.joint)])
            errors.append(np.sqrt(np.mean((goal_rad - expected) ** 2)))
        worst = config.servos[int(np.argmax(errors))].joint
        assert max(errors) < 0.05, f"the servos' goals follow the plan (worst: {worst}, RMSE {max(errors):.3f} rad): {ros_graph.log('dynamixel_driver')[-2000:]}"
        assert ros_graph.alive()["dynamixel_driver"]
        assert "tracking error" in ros_graph.log("dance_planner"), "the planner hears the goal's feedback"
