"""BVH motion capture: the parser (any channel order, End Sites) and forward kinematics.

A joint's global rotation is its parent's times its local rotation (its rotation channels, in
their order, intrinsic, in degrees); its position is its parent's plus the parent's rotation of
its offset (and of its own position channels, the root's usually).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from motion_library.errors import BvhError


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

    @property
    def frame_rate(self) -> float:
        return 1.0 / self.frame_time

    def children(self, joint: int) -> list[int]:
        return [k for k, j in enumerate(self.joints) if j.parent == joint]

    def local_translation(self, joint: int) -> np.ndarray:
        """(frames, 3) the joint's position channels (zero where it has none), in BVH units."""
        j = self.joints[joint]
        out = np.zeros((len(self.frames), 3))
        for k, channel in enumerate(j.channels):
            if channel.lower().endswith("position"):
                out[:, "xyz".index(channel[0].lower())] = self.frames[:, j.first_channel + k]
        return out

    def global_transforms(self) -> tuple[np.ndarray, list[Rotation]]:
        """(frames, joints, 3) positions and each joint's global rotation, in BVH units and axes."""
        n = len(self.frames)
        positions = np.zeros((n, len(self.joints), 3))
        rotations: list[Rotation] = []
        for k, joint in enumerate(self.joints):
            local = self.local_rotation(k)
            # position channels give the joint's place in its parent, replacing the offset (as Blender
            # and MotionBuilder write and read them); a joint without them sits at its offset
            has_position = any(c.lower().endswith("position") for c in joint.channels)
            offset = self.local_translation(k) if has_position else np.tile(joint.offset, (n, 1))
            if joint.parent < 0:
                positions[:, k] = offset
                rotations.append(local)
            else:
                parent = rotations[joint.parent]
                positions[:, k] = positions[:, joint.parent] + parent.apply(offset)
                rotations.append(parent * local)
        return positions, rotations

    def rest_positions(self) -> np.ndarray:
        """(joints, 3) positions of the skeleton with every rotation and position channel at zero."""
        out = np.zeros((len(self.joints), 3))
        for k, joint in enumerate(self.joints):
            out[k] = joint.offset + (out[joint.parent] if joint.parent >= 0 else 0.0)
        return out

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
            raise BvhError(f"{source}: the BVH ends inside the HIERARCHY")
        position += 1
        return tokens[position - 1]

    if not tokens or tokens[0].upper() != "HIERARCHY":
        raise BvhError(f"{source}: not a BVH file (it must start with HIERARCHY)")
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
            raise BvhError(f"{source}: expected 'Frames:' after MOTION")
        n_frames = int(take())
        if take().upper() != "FRAME" or take().upper() != "TIME:":
            raise BvhError(f"{source}: expected 'Frame Time:'")
        frame_time = float(take())
        values = np.array([float(t) for t in tokens[position:]])
    except (ValueError, IndexError) as error:
        raise BvhError(f"{source}: malformed BVH ({error})") from None
    if n_frames < 2:
        raise BvhError(f"{source}: {n_frames} frames of motion; a clip needs at least two")
    if values.size != n_frames * channel_count:
        raise BvhError(f"{source}: {values.size} motion values for {n_frames} frames of {channel_count} channels")
    if frame_time <= 0:
        raise BvhError(f"{source}: frame time must be positive, got {frame_time}")
    return Bvh(joints, values.reshape(n_frames, channel_count), frame_time)


def read_bvh(path: str | Path) -> Bvh:
    """The skeleton and motion of the BVH file at ``path``.

    Returns
    -------
    Bvh
        Joints (names, offsets, channels, parents), frames (n_frames, n_channels) in the file's
        units and degrees, and the frame time (s).

    Raises
    ------
    BvhError
        The file is missing or unreadable, not a BVH, malformed, has fewer than two frames, or its
        motion values do not match its channels.
    """
    path = Path(path)
    try:
        text = path.read_text(errors="replace")
    except OSError as error:
        raise BvhError(f"{path}: cannot read: {error}") from None
    return parse_bvh(text, str(path))
