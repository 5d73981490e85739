"""Plan and trajectory <-> messages; clips from the motion_library services."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from builtin_interfaces.msg import Duration, Time
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from dance_description import RobotDescription
from dance_interfaces.msg import ClipFeatures, DancePlan
from dance_interfaces.msg import PlannedSegment as PlannedSegmentMsg
from dance_planner.planner import Plan
from dance_planner.problem import CRITERIA
from motion_library.clip import Clip
from motion_library.features import MotionFeatures
from motion_library.library import ClipEntry
from servo_driver.trajectory import Trajectory

SAMPLES_PER_BEAT = 8


def stamp(seconds: float) -> Time:
    sec = int(np.floor(seconds))
    return Time(sec=sec, nanosec=int(round((seconds - sec) * 1e9)) % 1_000_000_000)


def duration(seconds: float) -> Duration:
    sec = int(np.floor(seconds))
    return Duration(sec=sec, nanosec=int(round((seconds - sec) * 1e9)) % 1_000_000_000)


def plan_msg(plan: Plan, start: float) -> DancePlan:
    msg = DancePlan(audio=plan.audio, solver=plan.solver, score=plan.score, criteria=list(CRITERIA),
                    weights=[plan.weights[c] for c in CRITERIA], criteria_scores=[plan.criteria[c] for c in CRITERIA],
                    notes=plan.notes + plan.synthesis.notes)
    msg.header.stamp = stamp(start)
    msg.segments = [
        PlannedSegmentMsg(index=s.index, label=s.label, start=s.start, end=s.end, clip=s.clip,
                          mirrored=s.clip.endswith("~mirrored"), warp=s.warp, criteria=list(CRITERIA),
                          scores=[s.scores[c] for c in CRITERIA])
        for s in plan.segments
    ]
    return msg


def trajectory_msg(plan: Plan, music_start: float, rate_hz: float) -> JointTrajectory:
    """The plan's trajectory; header stamp = its first point's time (``preroll`` before the music)."""
    s = plan.synthesis
    step = max(1, int(round(plan.rate_hz / rate_hz)))
    msg = JointTrajectory(joint_names=list(plan.joint_names))
    msg.header.stamp = stamp(music_start - s.preroll)
    t0 = s.times[0]
    for t, q, v in zip(s.times[::step], s.positions[::step], s.velocities[::step]):
        msg.points.append(JointTrajectoryPoint(positions=q.tolist(), velocities=v.tolist(), time_from_start=duration(t - t0)))
    return msg


def joint_trajectory_msg(trajectory: Trajectory) -> JointTrajectory:
    """``trajectory`` as a message; header stamp = its start time."""
    msg = JointTrajectory(joint_names=list(trajectory.joint_names))
    msg.header.stamp = stamp(trajectory.start_time)
    velocities = trajectory.velocities
    for i, (t, q) in enumerate(zip(trajectory.times, trajectory.positions)):
        v = velocities[i].tolist() if velocities is not None else []
        msg.points.append(JointTrajectoryPoint(positions=q.tolist(), velocities=v, time_from_start=duration(float(t))))
    return msg


@dataclass
class FetchedClips:
    entries: list[ClipEntry]
    robot: RobotDescription


def entry_from_service(features: ClipFeatures, trajectory: JointTrajectory, robot: RobotDescription) -> ClipEntry:
    """A ClipEntry rebuilt from GetClip's samples (taken at SAMPLES_PER_BEAT a beat) and ListClips' features."""
    order = [trajectory.joint_names.index(n) for n in robot.joints.names]
    times = np.array([p.time_from_start.sec + p.time_from_start.nanosec * 1e-9 for p in trajectory.points])
    poses = np.array([p.positions for p in trajectory.points])[:, order]
    name, _, _ = features.name.partition("~")
    clip = Clip(name=name, beats=int(features.n_beats), tempo_bpm=features.native_tempo_bpm,
                keyframe_beats=times * features.native_tempo_bpm / 60.0, keyframe_poses=poses,
                joint_names=robot.joints.names, tags=tuple(features.tags), mirrorable=features.mirrorable,
                mirrored=features.name.endswith("~mirrored"))
    return ClipEntry(clip=clip, features=MotionFeatures(features.intensity, features.span, features.density),
                     motion_beats=np.zeros(0), beat_agreement=float("nan"))
