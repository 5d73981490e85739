from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from dance_description import load_robot
from motion_library.bvh import BVH_TO_ROBOT, GROUPS, SCHEMES, T_POSE, euler_sequence, import_bvh, parse_bvh
from motion_library.clip import ClipError, clip_from_dict

ROBOT = load_robot()
JOINTS = ROBOT.joints

HAND_WRITTEN = """HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT LeftArm
  {
    OFFSET 10 40 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    End Site
    {
      OFFSET 25 0 0
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.1
0 90 0 0 0 0  0 0 0
0 90 0 0 0 0  0 0 -90
0 90 0 0 0 0  0 0 -45
"""


def test_hand_written_bvh_parses_with_its_channel_order() -> None:
    bvh = parse_bvh(HAND_WRITTEN)
    assert [j.name for j in bvh.joints] == ["Hips", "LeftArm", "LeftArm_end"]
    assert bvh.joints[1].channels == ["Xrotation", "Yrotation", "Zrotation"] and bvh.joints[1].first_channel == 6
    assert bvh.frames.shape == (3, 9) and bvh.frame_time == pytest.approx(0.1)
    rotation = bvh.local_rotation(1)
    assert np.allclose(rotation[1].as_euler("XYZ", degrees=True), [0, 0, -90])


def write_bvh(poses: np.ndarray, frame_time: float, scheme: str = "cmu") -> str:
    """A BVH of the robot's motion in ``scheme``'s naming (the inverse of the import)."""
    convert = Rotation.from_matrix(BVH_TO_ROBOT)
    names = SCHEMES[scheme]
    lines = ["HIERARCHY", "ROOT Hips", "{", "  OFFSET 0 0 0", "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"]
    for group in GROUPS:
        lines += [f"  JOINT {names[group]}", "  {", "    OFFSET 0 1 0", "    CHANNELS 3 Zrotation Xrotation Yrotation",
                  "    End Site", "    {", "      OFFSET 0 1 0", "    }", "  }"]
    lines += ["}", "MOTION", f"Frames: {len(poses)}", f"Frame Time: {frame_time}"]
    for pose in poses:
        values = [0.0] * 6
        for group, members in GROUPS.items():
            angles = [sign * (pose[JOINTS.index(name)] - T_POSE.get(name, 0.0)) for name, _, sign in members]
            angles += [0.0] * (3 - len(angles))
            in_robot = Rotation.from_euler(euler_sequence(group), angles)
            values += list((convert.inv() * in_robot * convert).as_euler("ZXY", degrees=True))
        lines.append(" ".join(f"{v:.6f}" for v in values))
    return "\n".join(lines) + "\n"


def test_round_trip_through_bvh_recovers_the_clip(tmp_path: Path) -> None:
    raw = {"name": "source", "beats": 4, "tempo_bpm": 120, "keyframes": [
        {"beat": 0, "pose": {}},
        {"beat": 1, "pose": {"l_shoulder_pitch": 0.8, "l_shoulder_roll": 0.6, "r_elbow": 1.2, "l_hip_pitch": 0.5, "l_knee": 0.9, "l_ankle_pitch": 0.3}},
        {"beat": 2, "pose": {"r_shoulder_pitch": -0.5, "r_shoulder_roll": -0.9, "head_pan": 0.4, "head_tilt": 0.2, "r_hip_roll": -0.2}},
        {"beat": 3, "pose": {"l_hip_yaw": 0.3, "l_hip_roll": 0.2, "l_ankle_roll": -0.2, "l_elbow": 0.7}}, {"beat": 4, "pose": {}}]}
    source = clip_from_dict(raw, JOINTS)
    times = np.arange(0, 2.0 + 1e-9, 1 / 60)
    poses = source.pose_at(times * 2.0)
    path = tmp_path / "dance.bvh"
    path.write_text(write_bvh(poses, 1 / 60))
    clip, info = import_bvh(path, ROBOT, bpm=120, beats=4)
    assert info["scheme"] == "cmu" and info["clamped_values"] == 0 and clip.beats == 4
    assert np.allclose(clip.keyframe_poses, source.pose_at(np.arange(5.0)), atol=1e-5)


def test_tempo_is_found_from_the_motion(tmp_path: Path) -> None:
    raw = {"name": "bounce", "beats": 8, "tempo_bpm": 100, "keyframes": [
        {"beat": b, "pose": {"l_elbow": 1.5 if b % 2 else 0.2, "r_elbow": 1.5 if b % 2 else 0.2}} for b in range(9)]}
    source = clip_from_dict(raw, JOINTS)
    times = np.arange(0, 8 * 0.6 + 1e-9, 1 / 60)
    path = tmp_path / "bounce.bvh"
    path.write_text(write_bvh(source.pose_at(times / 0.6), 1 / 60, scheme="mixamo"))
    clip, info = import_bvh(path, ROBOT, beats=4)
    assert info["bpm_from"] == "motion" and info["scheme"] == "mixamo"
    assert clip.tempo_bpm == pytest.approx(100, rel=0.05)


def test_unknown_skeleton_names_what_it_could_not_map(tmp_path: Path) -> None:
    path = tmp_path / "robot.bvh"
    path.write_text(HAND_WRITTEN.replace("LeftArm", "Tentacle"))
    with pytest.raises(ClipError, match="unknown skeleton.*Tentacle.*known naming schemes"):
        import_bvh(path, ROBOT, bpm=120)
    path.write_text(HAND_WRITTEN)
    with pytest.raises(ClipError, match=r"could not map .*RightArm \(r_shoulder_pitch, r_shoulder_roll\)"):
        import_bvh(path, ROBOT, bpm=120)


def test_malformed_bvh(tmp_path: Path) -> None:
    path = tmp_path / "bad.bvh"
    path.write_text("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0\n")
    with pytest.raises(ClipError, match="bad.bvh"):
        import_bvh(path, ROBOT, bpm=120)
    path.write_text("not a bvh")
    with pytest.raises(ClipError, match="not a BVH file"):
        import_bvh(path, ROBOT, bpm=120)
