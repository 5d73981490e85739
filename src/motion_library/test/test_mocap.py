"""BVH takes of every skeleton family into clips the robot can dance."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from humanoids import BPM, FAMILIES, INVENTED_MAP, humanoid_bvh

from dance_description import load_robot
from motion_library.errors import BvhError
from motion_library.mocap.bvh import parse_bvh, read_bvh
from motion_library.mocap.importer import DWELL, KEYS_PER_BEAT, Importer, count_time
from motion_library.mocap.skeleton import find_skeleton

ROBOT = load_robot()
PUBLIC = Path(__file__).resolve().parents[3] / "data" / "mocap" / "bvhtools"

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


def public_take(name: str) -> Path:
    path = PUBLIC / name
    assert path.is_file(), f"{path} is missing: `make setup` downloads the public BVH takes"
    return path


def test_hand_written_bvh_parses_with_its_channel_order() -> None:
    bvh = parse_bvh(HAND_WRITTEN)
    assert [j.name for j in bvh.joints] == ["Hips", "LeftArm", "LeftArm_end"]
    assert bvh.joints[1].channels == ["Xrotation", "Yrotation", "Zrotation"] and bvh.joints[1].first_channel == 6
    assert bvh.frames.shape == (3, 9) and bvh.frame_time == pytest.approx(0.1)
    assert np.allclose(bvh.local_rotation(1)[1].as_euler("XYZ", degrees=True), [0, 0, -90])


@pytest.mark.parametrize("family", ["mixamo", "mocapbank", "biovision", "smpl"])
def test_every_family_is_found_by_its_names_whatever_its_unit_and_up_axis(family: str) -> None:
    bvh = parse_bvh(humanoid_bvh(family), family)
    skeleton = find_skeleton(bvh, family)
    assert skeleton.method == "names"
    names = FAMILIES[family].names
    found = {landmark: bvh.joints[k].name for landmark, k in skeleton.joints.items()}
    for landmark in ("l_shoulder", "l_elbow", "l_wrist", "r_shoulder", "l_hip", "l_knee", "l_ankle", "r_ankle", "head"):
        assert found[landmark] == names[landmark], landmark
    points = skeleton.positions(bvh)
    # the dancer's head is 1.52 m above its pelvis's origin, its left hand on its left, its toes in front
    assert np.mean(points["head"][:, 2]) == pytest.approx(1.52, abs=0.02)
    assert np.mean(points["l_wrist"][:, 1]) > 0.2 > -0.2 > np.mean(points["r_wrist"][:, 1])
    assert np.all(points["l_knee"][:, 2] < points["l_hip"][:, 2])


@pytest.mark.parametrize("take,unit", [("test.bvh", "cm"), ("test2.bvh", "cm"), ("test3.bvh", "m")])
def test_public_takes_are_found_by_their_names(take: str, unit: str) -> None:
    bvh = read_bvh(public_take(take))
    skeleton = find_skeleton(bvh, take)
    assert skeleton.method == "names" and skeleton.unit == unit
    points = skeleton.positions(bvh)
    height = np.median(points["head"][:, 2] - np.minimum(points["l_ankle"][:, 2], points["r_ankle"][:, 2]))
    assert 1.1 < height < 1.9  # a person, in metres, standing up (ankle to head)
    assert np.median(points["l_shoulder"][:, 1] - points["r_shoulder"][:, 1]) != 0


def test_invented_names_by_topology_and_by_a_mapping_file(tmp_path: Path) -> None:
    bvh = parse_bvh(humanoid_bvh("invented"), "invented")
    by_shape = find_skeleton(bvh, "invented")
    assert by_shape.method == "topology"
    mapping = tmp_path / "map.yaml"
    mapping.write_text(yaml.safe_dump(INVENTED_MAP))
    by_file = find_skeleton(bvh, "invented", mapping)
    assert by_file.method == "mapping file"
    for skeleton in (by_shape, by_file):
        found = {landmark: bvh.joints[k].name for landmark, k in skeleton.joints.items()}
        assert {k: found[k] for k in INVENTED_MAP if k in found} == {k: v for k, v in INVENTED_MAP.items() if k in found}


def test_bad_takes_get_one_clear_error(tmp_path: Path) -> None:
    no_legs = tmp_path / "no_legs.bvh"
    no_legs.write_text(humanoid_bvh("invented", parts=("pelvis", "spine", "chest", "neck", "head", "l_collar", "l_shoulder",
                                                       "l_elbow", "l_wrist", "r_collar", "r_shoulder", "r_elbow", "r_wrist")))
    with pytest.raises(BvhError, match=r"no_legs.bvh: cannot tell the humanoid's parts.*--map"):
        find_skeleton(read_bvh(no_legs), str(no_legs))
    empty = tmp_path / "empty.bvh"
    empty.write_text(humanoid_bvh("mixamo", frames=0))
    with pytest.raises(BvhError, match=r"empty.bvh: 0 frames of motion"):
        read_bvh(empty)
    mapping = tmp_path / "map.yaml"
    mapping.write_text(yaml.safe_dump({**INVENTED_MAP, "l_elbow": "PortElbow"}))
    with pytest.raises(BvhError, match=r"map.yaml: l_elbow: the BVH has no joint 'PortElbow'"):
        find_skeleton(parse_bvh(humanoid_bvh("invented")), "invented", mapping)
    mapping.write_text(yaml.safe_dump({"tail": "Keel"}))
    with pytest.raises(BvhError, match=r"'tail' is not a landmark"):
        find_skeleton(parse_bvh(humanoid_bvh("invented")), "invented", mapping)
    with pytest.raises(BvhError, match="not a BVH file"):
        parse_bvh("not a bvh", "x.bvh")


def test_a_take_becomes_clips_of_whole_bars_that_pass_the_physics_check(tmp_path: Path) -> None:
    take = tmp_path / "Sway Take.bvh"
    take.write_text(humanoid_bvh("mixamo"))
    clips, report = Importer(ROBOT).run(take, tmp_path / "clips")
    assert report.tempo_from == "motion" and report.tempo_bpm == pytest.approx(BPM, rel=0.03)
    assert report.skeleton == "names" and report.unit == "cm" and report.bars == 4
    assert [c.name for c in clips] == ["sway_take_bars_001_004"]
    clip = clips[0]
    assert clip.beats == 16 and clip.keyframe_poses.shape == (16 * KEYS_PER_BEAT + 1, len(ROBOT.joints.names))
    assert np.all(clip.keyframe_poses >= ROBOT.joints.lower - 1e-9) and np.all(clip.keyframe_poses <= ROBOT.joints.upper + 1e-9)
    result = report.clips[0]
    assert result.passed and result.direction_error_deg < 20.0 < result.rest_direction_error_deg
    # the robot's arms swing with the human's: its shoulders move through a wide range every other beat
    shoulder = clip.keyframe_poses[:, ROBOT.joints.names.index("l_shoulder_roll")]
    assert np.ptp(shoulder) > 0.5
    # what was written is what `dance clips --check` passes
    from dance.cli import main

    assert main(["clips", "--clips", str(tmp_path / "clips"), "--check", "--json", str(tmp_path / "check.json")]) == 0
    assert [c["clip"] for c in json.loads((tmp_path / "check.json").read_text())["checks"]] == ["sway_take_bars_001_004", "sway_take_bars_001_004~mirrored"]


def test_the_tempo_given_replaces_the_motions(tmp_path: Path) -> None:
    take = tmp_path / "sway.bvh"
    take.write_text(humanoid_bvh("smpl"))
    importer = Importer(ROBOT, check=False)
    _, report = importer.run(take, bpm=60.0, bars_per_clip=1)
    assert report.tempo_from == "user" and report.tempo_bpm == 60.0 and report.bars == 2
    with pytest.raises(BvhError, match="--bpm 900"):
        importer.run(take, bpm=900.0)
    with pytest.raises(BvhError, match="shorter than one clip of 16 beats"):
        importer.run(take, bpm=40.0)


def test_the_count_time_warp_slows_the_motion_on_every_count_and_keeps_the_counts() -> None:
    beat = np.linspace(0.0, 4.0, 4 * 96 + 1)
    warped = count_time(beat, DWELL)
    assert np.all(np.diff(warped) > 0), "the take runs forward"
    on_count = np.isclose(beat % 1.0, 0.0)
    assert np.allclose(warped[on_count], beat[on_count]), "each count shows the take's own count"
    rate = np.gradient(warped, beat)
    assert rate[on_count][1:-1] == pytest.approx(1.0 - DWELL, abs=0.01)
    assert rate[np.isclose(beat % 1.0, 0.5)] == pytest.approx(1.0 + DWELL, abs=0.01)
    assert np.array_equal(count_time(beat, 0.0), beat)


def test_a_public_take_is_imported_with_a_stop_on_every_count() -> None:
    """The dancer of bvhtools' test3 (not ours) stops on few counts: the take's own timing predicts
    a bas under 0.3 for most clips; slowed on the counts, most predict 0.7 or more."""
    importer = Importer(ROBOT, check=False)
    own_clips, own = importer.run(public_take("test3.bvh"), dwell=0.0)
    stressed_clips, stressed = importer.run(public_take("test3.bvh"))
    assert stressed.dwell == DWELL and [c.name for c in own.clips] == [c.name for c in stressed.clips]
    before = np.array([c.predicted_alignment for c in own.clips])
    after = np.array([c.predicted_alignment for c in stressed.clips])
    assert np.median(before) < 0.3 and np.median(after) >= 0.7, (before, after)
    assert np.mean(after > before) >= 0.9
    # the warp moves the motion in time between the counts: on each count the pose is the take's
    for a, b in zip(own_clips, stressed_clips):
        assert np.allclose(a.keyframe_poses[::KEYS_PER_BEAT], b.keyframe_poses[::KEYS_PER_BEAT])
        assert not np.allclose(a.keyframe_poses, b.keyframe_poses)
