"""live:=true on real rclpy over DDS: music_listener hears a file played in real time,
online_planner dances it on mujoco_sim, its stops on the predicted beats; a missing sound device is one line, and the node stays up;
when online_planner dies mid-dance the robot ends what it was sent and holds, standing, and the
other nodes run on."""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from rclpy.time import Time
from ros_graph import select
from test_graph import SONG, wait_for

from dance.report import against_reference
from motion_library.features import motion_beat_times
from motion_library.library import MotionLibrary

LIVE = ["music_listener", "motion_library", "online_planner", "mujoco_sim"]
DANCED = 20.0  # s of the dance measured against the predicted beats


def _seconds(stamp: Any) -> float:
    return Time.from_msg(stamp).nanoseconds * 1e-9


def test_the_listener_and_the_online_planner_dance_the_heard_song(ros_graph: Any, ros_node: Any) -> None:
    from sensor_msgs.msg import JointState

    from dance_interfaces.msg import BeatPrediction, LiveBar

    predictions: list[BeatPrediction] = []
    bars: list[LiveBar] = []
    states: list[np.ndarray] = []
    stamps: list[float] = []

    def on_state(msg: JointState) -> None:
        stamps.append(_seconds(msg.header.stamp))
        states.append(np.array(msg.position))

    ros_node.create_subscription(BeatPrediction, "/music/beat_prediction", predictions.append, 50)
    ros_node.create_subscription(LiveBar, "/music/live_bar", bars.append, 10)
    ros_node.create_subscription(JointState, "/joint_states", on_state, 50)
    ros_graph.start(select(LIVE, live=True), {"live": "true", "input": SONG})
    logs = lambda: {n: ros_graph.log(n)[-1500:] for n in ros_graph.processes}  # noqa: E731
    assert wait_for(ros_node, lambda: sum(p.has_beat for p in predictions) >= 8 and len(bars) >= 2, 60.0), logs()
    moving_from = len(states)

    def dancing() -> bool:  # the robot follows the heard beat: 100 states on, a joint has moved 0.15 rad
        dance = np.array(states[moving_from:])
        return dance.shape[0] > 100 and float(np.ptp(dance, axis=0).max()) > 0.15

    # a window of time, not of a count of states: how fast states come depends on how busy the cores are
    assert wait_for(ros_node, dancing, 20.0), logs()
    beats = [p for p in predictions if p.has_beat]
    assert all(_seconds(p.header.stamp) - _seconds(p.issued) >= 0.1 for p in beats), "each beat is published ahead"
    assert all(len(b.features) == 30 for b in bars)
    tempo = np.median([p.tempo_bpm for p in beats[-8:]])
    assert abs(tempo - 112.0) < 3.0, f"the bundled song's tempo, 112 BPM (got {tempo:.1f})"

    # the robot's stops (motion beats of the measured joints) land on the beats as last predicted
    measured_from = len(states)
    wait_for(ros_node, lambda: False, DANCED)
    final = {p.index: _seconds(p.header.stamp) for p in predictions if p.has_beat}
    times, positions = np.array(stamps[measured_from:]), np.array(states[measured_from:])
    motion = motion_beat_times(times, positions, MotionLibrary().kinematics)
    dance = against_reference(np.array(sorted(final.values())), times[0] + 1.0, times[-1] - 1.0, motion)
    print(f"hit rate {dance['hit_rate']:.2f}, bas {dance['bas']:.2f} (chance {dance['bas_chance']:.2f})")  # seen with pytest -s
    assert dance["hit_rate"] >= 0.9 and dance["bas"] >= 0.85, dance
    assert all(ros_graph.alive().values()), logs()


def test_a_missing_sound_device_is_one_line_and_the_node_stays_up(ros_graph: Any, ros_node: Any) -> None:
    ros_graph.start(select(["music_listener"], live=True), {"live": "true", "input": "no such sound card"})
    deadline = time.monotonic() + 20.0
    while time.monotonic() < deadline and "no such sound card" not in ros_graph.log("music_listener"):
        time.sleep(0.2)
    time.sleep(3.0)  # past a reopen attempt
    log = ros_graph.log("music_listener")
    errors = [line for line in log.splitlines() if "ERROR" in line]
    assert len(errors) == 1 and "no such sound card" in errors[0], log
    assert "Traceback" not in log
    assert ros_graph.alive() == {"music_listener": True}


def test_beat_predictions_that_arrive_after_their_beat_are_reported_and_the_planner_dances_on(
        ros_graph: Any, ros_node: Any) -> None:
    from trajectory_msgs.msg import JointTrajectory

    from dance_interfaces.msg import BeatPrediction

    trajectories: list[JointTrajectory] = []
    ros_node.create_subscription(JointTrajectory, "/dance_controller/joint_trajectory", trajectories.append, 10)
    publisher = ros_node.create_publisher(BeatPrediction, "/music/beat_prediction", 10)
    ros_graph.start(select(["motion_library", "online_planner"], live=True), {"live": "true"})
    assert wait_for(ros_node, lambda: "ready:" in ros_graph.log("online_planner"), 60.0), ros_graph.log("online_planner")
    # a prediction published before the planner's subscription is matched is lost (volatile QoS)
    assert wait_for(ros_node, lambda: publisher.get_subscription_count() > 0, 30.0), "online_planner subscribes the predictions"
    period = 60.0 / 112.0

    def predict(index: int, at: float) -> None:
        now = ros_node.get_clock().now()
        msg = BeatPrediction(index=index, bar_position=index % 4, beats_per_bar=4, tempo_bpm=112.0, confidence=0.9,
                             has_beat=True, issued=now.to_msg())
        msg.header.stamp = Time(nanoseconds=now.nanoseconds + int(at * 1e9)).to_msg()
        publisher.publish(msg)

    # a listener that fell behind: each beat heard three bars after it sounded
    for i in range(4):
        predict(i, -12 * period + i * period)
        wait_for(ros_node, lambda: False, 0.05)
    assert wait_for(ros_node, lambda: "after its beat" in ros_graph.log("online_planner"), 10.0), ros_graph.log("online_planner")
    assert not trajectories, "a beat already past moves nothing"
    for i in range(4, 8):  # caught up: beats ahead again are danced
        predict(i, 0.4)
        wait_for(ros_node, lambda: False, period)
    assert wait_for(ros_node, lambda: len(trajectories) > 0, 10.0), ros_graph.log("online_planner")
    log = ros_graph.log("online_planner")
    assert "Traceback" not in log and log.count("after its beat") == 1, log  # throttled: one line, not one a beat
    assert all(ros_graph.alive().values()), {n: ros_graph.log(n)[-1500:] for n in ros_graph.processes}


def test_the_online_planner_dying_mid_dance_leaves_the_robot_standing_still_and_the_rest_running(
        ros_graph: Any, ros_node: Any) -> None:
    import os
    import signal

    from sensor_msgs.msg import JointState

    from dance_interfaces.msg import BeatPrediction

    predictions: list[BeatPrediction] = []
    states: list[np.ndarray] = []
    ros_node.create_subscription(BeatPrediction, "/music/beat_prediction", predictions.append, 50)
    ros_node.create_subscription(JointState, "/joint_states", lambda m: states.append(np.array(m.position)), 50)
    ros_graph.start(select(LIVE, live=True), {"live": "true", "input": SONG})
    logs = lambda: {n: ros_graph.log(n)[-1500:] for n in ros_graph.processes}  # noqa: E731
    assert wait_for(ros_node, lambda: sum(p.has_beat for p in predictions) >= 8, 60.0), logs()
    moving_from = len(states)
    assert wait_for(ros_node, lambda: len(states) - moving_from > 100
                    and float(np.ptp(np.array(states[moving_from:]), axis=0).max()) > 0.15, 20.0), logs()

    os.killpg(ros_graph.processes["online_planner"].pid, signal.SIGKILL)
    # what the planner sent reaches at most two bars ahead (4.3 s at 112 BPM); then the driver holds
    wait_for(ros_node, lambda: False, 6.0)
    heard = len(predictions)
    held_from = len(states)
    wait_for(ros_node, lambda: False, 2.0)
    held = np.array(states[held_from:])
    assert held.shape[0] > 50, "the driver goes on publishing its joint states"
    assert float(np.ptp(held, axis=0).max()) < 0.01, "the robot holds its pose"
    assert len(predictions) > heard, "the listener goes on hearing the song"
    alive = ros_graph.alive()
    assert not alive.pop("online_planner") and all(alive.values()), logs()
    assert "fell" not in ros_graph.log("mujoco_sim"), ros_graph.log("mujoco_sim")[-1500:]
