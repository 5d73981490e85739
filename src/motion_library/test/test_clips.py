from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from dance_description import load_robot
from motion_library.clip import clip_from_dict, load_clip
from motion_library.errors import ClipError
from motion_library.library import DEFAULT_CLIPS, MotionLibrary

JOINTS = load_robot().joints


def clip(**changes: object) -> dict:
    raw: dict = {"name": "test_clip", "beats": 4, "tempo_bpm": 100, "tags": ["arms"], "mirrorable": True,
                 "keyframes": [{"beat": 0, "pose": {}}, {"beat": 2, "pose": {"l_elbow": 1.5}}, {"beat": 4, "pose": {}}]}
    raw.update(changes)
    return raw


@pytest.mark.parametrize("changes,message", [
    ({"keyframes": [{"beat": 0, "pose": {"l_wrist": 0.1}}]}, "keyframes[0].pose.l_wrist: unknown joint"),
    ({"keyframes": [{"beat": 2, "pose": {}}, {"beat": 1, "pose": {}}]}, "keyframes[1].beat: beat 1 is not after"),
    ({"keyframes": [{"beat": 5, "pose": {}}]}, "keyframes[0].beat: expected a beat in [0, 4]"),
    ({"keyframes": [{"beat": 1, "pose": {"l_elbow": 3.5}}]}, "outside the joint limits [0.0, 2.4]"),
    ({"tempo_bpm": -5}, "tempo_bpm: expected a tempo between 30 and 300"),
    ({"beats": 2.5}, "beats: expected a whole number"),
    ({"colour": "red"}, "colour: unknown field"),
    ({"keyframes": [{"beat": 1, "pose": {"l_elbow": "bent"}}]}, "expected a number of radians"),
])
def test_schema_errors_name_the_field_and_the_problem(changes: dict, message: str) -> None:
    with pytest.raises(ClipError) as error:
        clip_from_dict(clip(**changes), JOINTS, "wave.yaml")
    assert str(error.value).startswith("wave.yaml: ")
    assert message in str(error.value)


def test_malformed_file_and_name_mismatch(tmp_path: Path) -> None:
    bad = tmp_path / "broken.yaml"
    bad.write_text("name: [unclosed\n")
    with pytest.raises(ClipError, match="broken.yaml: malformed YAML"):
        load_clip(bad, JOINTS)
    other = tmp_path / "other.yaml"
    other.write_text(yaml.safe_dump(clip()))
    with pytest.raises(ClipError, match="differs from the file name"):
        load_clip(other, JOINTS)


def test_interpolation_is_smooth_holds_unnamed_joints_and_does_not_overshoot() -> None:
    c = clip_from_dict(clip(), JOINTS)
    elbow = JOINTS.index("l_elbow")
    fine = np.linspace(0, 4, 401)
    pose = c.pose_at(fine)
    assert pose[:, elbow].max() == pytest.approx(1.5) and pose[:, elbow].min() >= JOINTS.rest[elbow] - 1e-12
    others = [i for i in range(len(JOINTS.names)) if i != elbow]
    assert np.allclose(pose[:, others], JOINTS.rest[others])
    velocity = c.velocity_at(fine)
    assert np.max(np.abs(np.diff(velocity[:, elbow]))) < 0.05, "velocity is continuous"
    assert c.velocity_at(2.0)[elbow] == pytest.approx(0.0), "a keyframe extremum is a stop: a motion beat"
    times, positions, velocities = c.sample(tempo_bpm=120, rate_hz=100)
    assert times[-1] == pytest.approx(2.0)
    assert positions.shape == (times.size, 20) and velocities.shape == positions.shape


def test_mirroring_swaps_sides() -> None:
    c = clip_from_dict(clip(), JOINTS).mirror(JOINTS)
    assert c.key == "test_clip~mirrored"
    assert c.pose_at(2.0)[JOINTS.index("r_elbow")] == pytest.approx(1.5)


def test_empty_or_missing_library_folder(tmp_path: Path) -> None:
    with pytest.raises(ClipError, match="no clips"):
        MotionLibrary([tmp_path])
    with pytest.raises(ClipError, match="does not exist"):
        MotionLibrary([tmp_path / "missing"])


def test_default_library_spread_and_cache(tmp_path: Path) -> None:
    library = MotionLibrary()
    files = list(DEFAULT_CLIPS.glob("*.yaml"))
    assert len(files) >= 40
    tempi = [e.clip.tempo_bpm for e in library.entries]
    assert min(tempi) <= 85 and max(tempi) >= 150
    intensity = np.array([e.features.intensity for e in library.entries])
    assert intensity.max() > 5 * intensity.min()
    assert any(e.clip.mirrored for e in library.entries)
    assert library.reload() is False, "nothing changed: features come from the cache"


def test_the_bundled_clips_move_on_their_beats() -> None:
    """Played at its own tempo, every bundled clip has a speed minimum (a motion beat) at every
    beat, the slow and wide ones (sways, squats, reaches) as much as the quick ones: each count is
    a stop. The planner bars clips that miss the beats (a predicted bas under 0.3) where others fit."""
    from motion_library.features import predicted_alignment

    entries = MotionLibrary().entries
    alignment = {e.key: predicted_alignment(e.speed_profile, 60.0 / e.clip.tempo_bpm) for e in entries}
    assert min(alignment.values()) >= 0.8, sorted((round(a, 2), k) for k, a in alignment.items())[:5]
    wide = max(entries, key=lambda e: e.features.span)
    assert "squat" in wide.clip.tags and alignment[wide.key] >= 0.9


def test_an_edited_clip_file_invalidates_the_cache(tmp_path: Path) -> None:
    path = tmp_path / "test_clip.yaml"
    path.write_text(yaml.safe_dump(clip()))
    library = MotionLibrary([tmp_path])
    before = library.get("test_clip").features.intensity
    edited = clip()
    edited["keyframes"][1]["pose"] = {"l_elbow": 2.2}
    path.write_text(yaml.safe_dump(edited) + "# edited\n")
    assert library.reload() is True
    assert library.get("test_clip").features.intensity > before
