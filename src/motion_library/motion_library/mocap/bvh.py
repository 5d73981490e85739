"""BVH import: any skeleton and channel order, retargeted to the robot through a mapping table.

A BVH joint's local rotation (its channels, in their order, in degrees) is expressed in the
robot's frame (x forward, y left, z up) through the scheme's axis map, measured from the
scheme's rest pose (a T-pose: arms out), and decomposed into the robot joints it drives, in the
order of the robot's kinematic chain (e.g. hip yaw, roll, pitch). Values are clamped to the
joint limits (counted and reported). Beats come from the motion (kinematic beats: minima of
the mean joint speed) or from the BPM the user gives; the clip gets a keyframe on every beat.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from dance_description import RobotDescription
from motion_library.clip import Clip, ClipError
from motion_library.features import kinematic_beats
from motion_library.kinematics import Kinematics


@dataclass
class BvhJoint:
    name: str
    parent: int
    offset: np.ndarray
    channels: list[str] = field(default_factory=list)
    first_channel: int = 0


@dataclass
class Bvh:
    joints: list[BvhJoint]
    frames: np.ndarray  # (n_frames, n_channels)
    frame_time: float

    def index(self, name: str) -> int:
        return next(i for i, j in enumerate(self.joints) if j.name == name)

    def local_rotation(self, joint: int) -> Rotation:
        """Rotation of ``joint`` relative to its parent, every frame (BVH frame)."""
        j = self.joints[joint]
        axes = "".join(c[0].upper() for c in j.channels if c.lower().endswith("rotation"))
        columns = [j.first_channel + k for k, c in enumerate(j.channels) if c.lower().endswith("rotation")]
        if not axes:
            return Rotation.identity(len(self.frames))
        return Rotation.from_euler(axes, self.frames[:, columns], degrees=True)  # intrinsic, as BVH means it


def parse_bvh(text: str, source: str = "<bvh>") -> Bvh:
    tokens = re.findall(r"[^\s{}]+|[{}]", text)
    joints: list[BvhJoint] = []
    stack: list[int] = []
    position, channel_count = 0, 0

    def take() -> str:
        nonlocal position
        if position >= len(tokens):
            raise ClipError(f"{source}: the BVH ends inside the HIERARCHY")
        position += 1
        return tokens[position - 1]

    if not tokens or tokens[0].upper() != "HIERARCHY":
        raise ClipError(f"{source}: not a BVH file (it must start with HIERARCHY)")
    take()
    try:
        while position < len(tokens) and tokens[position].upper() != "MOTION":
            word = take()
            upper = word.upper()
            if upper in ("ROOT", "JOINT"):
                joints.append(BvhJoint(take(), stack[-1] if stack else -1, np.zeros(3)))
            elif upper == "END":
                take()
                joints.append(BvhJoint(f"{joints[stack[-1]].name}_end", stack[-1], np.zeros(3)))
            elif word == "{":
                stack.append(len(joints) - 1)
            elif word == "}":
                stack.pop()
            elif upper == "OFFSET":
                joints[stack[-1]].offset = np.array([float(take()) for _ in range(3)])
            elif upper == "CHANNELS":
                count = int(take())
                joints[stack[-1]].channels = [take() for _ in range(count)]
                joints[stack[-1]].first_channel = channel_count
                channel_count += count
        take()  # MOTION
        if take().upper() != "FRAMES:":
            raise ClipError(f"{source}: expected 'Frames:' after MOTION")
        n_frames = int(take())
        if take().upper() != "FRAME" or take().upper() != "TIME:":
            raise ClipError(f"{source}: expected 'Frame Time:'")
        frame_time = float(take())
        values = np.array([float(t) for t in tokens[position:]])
    except (ValueError, IndexError) as error:
        raise ClipError(f"{source}: malformed BVH ({error})") from None
    if n_frames < 2 or values.size != n_frames * channel_count:
        raise ClipError(f"{source}: {values.size} motion values for {n_frames} frames of {channel_count} channels")
    if frame_time <= 0:
        raise ClipError(f"{source}: frame time must be positive, got {frame_time}")
    return Bvh(joints, values.reshape(n_frames, channel_count), frame_time)


# -- mapping tables ---------------------------------------------------------------------------
# robot joint groups in chain order: (robot joints with their axis in the robot frame and sign)
GROUPS: dict[str, list[tuple[str, str, float]]] = {
    "head": [("head_pan", "z", 1.0), ("head_tilt", "y", -1.0)],
    "l_arm": [("l_shoulder_pitch", "y", -1.0), ("l_shoulder_roll", "x", 1.0)],
    "r_arm": [("r_shoulder_pitch", "y", -1.0), ("r_shoulder_roll", "x", 1.0)],
    "l_forearm": [("l_elbow", "y", -1.0)],
    "r_forearm": [("r_elbow", "y", -1.0)],
    "l_thigh": [("l_hip_yaw", "z", 1.0), ("l_hip_roll", "x", 1.0), ("l_hip_pitch", "y", -1.0)],
    "r_thigh": [("r_hip_yaw", "z", 1.0), ("r_hip_roll", "x", 1.0), ("r_hip_pitch", "y", -1.0)],
    "l_shin": [("l_knee", "y", 1.0)],
    "r_shin": [("r_knee", "y", 1.0)],
    "l_foot": [("l_ankle_pitch", "y", -1.0), ("l_ankle_roll", "x", 1.0)],
    "r_foot": [("r_ankle_pitch", "y", -1.0), ("r_ankle_roll", "x", 1.0)],
}
# T-pose rest: arms straight out sideways (shoulder roll +-90 deg in the robot's convention)
T_POSE = {"l_shoulder_roll": np.pi / 2, "r_shoulder_roll": -np.pi / 2}
SCHEMES: dict[str, dict[str, str]] = {
    "mixamo": {"head": "mixamorig:Head", "l_arm": "mixamorig:LeftArm", "r_arm": "mixamorig:RightArm",
               "l_forearm": "mixamorig:LeftForeArm", "r_forearm": "mixamorig:RightForeArm",
               "l_thigh": "mixamorig:LeftUpLeg", "r_thigh": "mixamorig:RightUpLeg", "l_shin": "mixamorig:LeftLeg",
               "r_shin": "mixamorig:RightLeg", "l_foot": "mixamorig:LeftFoot", "r_foot": "mixamorig:RightFoot"},
    "cmu": {"head": "Head", "l_arm": "LeftArm", "r_arm": "RightArm", "l_forearm": "LeftForeArm", "r_forearm": "RightForeArm",
            "l_thigh": "LeftUpLeg", "r_thigh": "RightUpLeg", "l_shin": "LeftLeg", "r_shin": "RightLeg",
            "l_foot": "LeftFoot", "r_foot": "RightFoot"},
    "biovision": {"head": "head", "l_arm": "lShldr", "r_arm": "rShldr", "l_forearm": "lForeArm", "r_forearm": "rForeArm",
                  "l_thigh": "lThigh", "r_thigh": "rThigh", "l_shin": "lShin", "r_shin": "rShin", "l_foot": "lFoot", "r_foot": "rFoot"},
}
# BVH is Y-up with the character facing +Z and its left on +X: robot (x, y, z) = BVH (z, x, y)
BVH_TO_ROBOT = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def euler_sequence(group: str) -> str:
    """Intrinsic axes of a group's joints in chain order, padded to three: R = R1(a1) R2(a2) R3(a3)."""
    axes = [axis.upper() for _, axis, _ in GROUPS[group]]
    return "".join(axes + [a for a in "XYZ" if a not in axes])[:3]


def detect_scheme(bvh: Bvh) -> tuple[str, list[str]]:
    """The scheme that maps the most groups, and the groups it cannot map."""
    names = {j.name for j in bvh.joints}
    best = max(SCHEMES, key=lambda s: sum(n in names for n in SCHEMES[s].values()))
    return best, [g for g, n in SCHEMES[best].items() if n not in names]


def retarget(bvh: Bvh, robot: RobotDescription, scheme: str | None = None, source: str = "<bvh>") -> tuple[np.ndarray, int, str]:
    """Robot joint positions per frame, the number of clamped values, and the scheme used."""
    scheme, missing = (scheme, [g for g, n in SCHEMES[scheme].items() if n not in {j.name for j in bvh.joints}]) if scheme else detect_scheme(bvh)
    if len(missing) == len(GROUPS):
        known = ", ".join(f"{s} ({SCHEMES[s]['l_arm']}, ...)" for s in SCHEMES)
        raise ClipError(f"{source}: unknown skeleton: none of its joints ({', '.join(j.name for j in bvh.joints[:8])}, ...) "
                        f"map to the robot; known naming schemes: {known}")
    if missing:
        unmapped = ", ".join(f"{SCHEMES[scheme][g]} ({', '.join(j for j, _, _ in GROUPS[g])})" for g in missing)
        raise ClipError(f"{source}: scheme {scheme}: could not map {unmapped}")
    joints = robot.joints
    poses = np.tile(joints.rest, (len(bvh.frames), 1))
    convert = Rotation.from_matrix(BVH_TO_ROBOT)
    for group, members in GROUPS.items():
        local = bvh.local_rotation(bvh.index(SCHEMES[scheme][group]))
        in_robot = convert * local * convert.inv()
        angles = in_robot.as_euler(euler_sequence(group), degrees=False)
        for k, (name, _, sign) in enumerate(members):
            poses[:, joints.index(name)] = sign * angles[:, k] + T_POSE.get(name, 0.0)
    clamped = np.clip(poses, joints.lower, joints.upper)
    return clamped, int(np.sum(np.abs(clamped - poses) > 1e-9)), scheme


def import_bvh(path: str | Path, robot: RobotDescription, name: str | None = None, bpm: float | None = None,
               beats: int = 16, scheme: str | None = None) -> tuple[Clip, dict[str, object]]:
    path = Path(path)
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as error:
        raise ClipError(f"{path}: cannot read: {error}") from None
    bvh = parse_bvh(text, str(path))
    poses, clamped, used = retarget(bvh, robot, scheme, str(path))
    rate = 1.0 / bvh.frame_time
    bpm_from = "user" if bpm is not None else "motion"
    if bpm is None:
        points = Kinematics(robot).points(poses)
        motion = kinematic_beats(points, rate, smoothing_frames=max(1.0, rate / 30))
        if motion.size < 3:
            raise ClipError(f"{path}: found {motion.size} motion beats, too few to tell the tempo; give --bpm")
        bpm = 60.0 / float(np.median(np.diff(motion)) / rate)
        bpm = float(np.clip(bpm, 40, 240))
    seconds_per_beat = 60.0 / bpm
    available = int((len(poses) - 1) * bvh.frame_time / seconds_per_beat)
    count = min(beats, available)
    if count < 1:
        raise ClipError(f"{path}: {len(poses) * bvh.frame_time:.2f} s of motion is shorter than one beat at {bpm:.0f} BPM")
    times = np.arange(len(poses)) * bvh.frame_time
    beat_times = np.arange(count + 1) * seconds_per_beat
    keyframes = np.column_stack([np.interp(beat_times, times, poses[:, j]) for j in range(poses.shape[1])])
    clip = Clip(name=name or re.sub(r"[^A-Za-z0-9_]+", "_", path.stem), beats=count, tempo_bpm=round(bpm, 2),
                keyframe_beats=np.arange(count + 1, dtype=float), keyframe_poses=keyframes,
                joint_names=robot.joints.names, tags=("imported", "bvh"), mirrorable=True,
                description=f"imported from {path.name} ({used} skeleton)")
    return clip, {"scheme": used, "clamped_values": clamped, "tempo_bpm": clip.tempo_bpm, "beats": count,
                  "frames": len(poses), "bpm_from": bpm_from}
