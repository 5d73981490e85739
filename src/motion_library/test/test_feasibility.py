"""A representative subset of the default library, composed and mocap clips, played in real
MuJoCo physics (the full check is ``dance clips --check``, run by bench/bench_clip_check.py)."""

from __future__ import annotations

import numpy as np
import pytest

from motion_library.clip import clip_from_dict
from motion_library.feasibility import check_clip
from motion_library.features import MotionFeatures
from motion_library.library import ClipEntry, MotionLibrary
from servo_driver.mujoco_backend import MujocoBackend

SUBSET = ["hype_mix", "star_jump", "weight_shift~mirrored", "disco_twist",
          "bvhtools_test_bars_061_064", "bvhtools_test3_bars_001_004~mirrored"]  # composed and mocap


@pytest.fixture(scope="module")
def library() -> MotionLibrary:
    return MotionLibrary(["composed", "mocap"])


@pytest.mark.parametrize("key", SUBSET)
def test_default_clip_is_feasible(library: MotionLibrary, key: str) -> None:
    check = check_clip(library.get(key), library.robot)
    assert check.passed, check.problems
    assert check.peak_speed_ratio < 0.7 and not check.fell and check.limit_violations == 0


def test_a_toppling_clip_fails_the_check(library: MotionLibrary) -> None:
    lean = {"l_hip_roll": 0.7, "r_hip_roll": 0.4, "l_ankle_roll": -0.5, "r_ankle_roll": -0.5, "l_knee": 0.0, "r_knee": 0.0,
            "l_hip_pitch": -0.9, "r_hip_pitch": -0.9, "l_shoulder_pitch": -2.9, "r_shoulder_pitch": -2.9}
    raw = {"name": "topple", "beats": 4, "tempo_bpm": 60, "keyframes": [{"beat": 0, "pose": {}}, {"beat": 2, "pose": lean}, {"beat": 4, "pose": lean}]}
    clip = clip_from_dict(raw, library.robot.joints)
    entry = ClipEntry(clip, MotionFeatures(0, 0, 0), np.zeros(0), 0.0)
    check = check_clip(entry, library.robot, MujocoBackend(robot=library.robot))
    assert not check.passed and check.fell
