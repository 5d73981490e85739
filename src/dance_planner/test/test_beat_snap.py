"""Beat snapping moves the trajectory's motion beats onto the music's beats, within the speed limit."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dance_planner.beat_snap import MAX_STRETCH, _warp, matches, snap_to_beats
from dance_planner.synthesis import Placement, Synthesis, synthesize
from motion_library.features import motion_beat_times
from motion_library.library import MotionLibrary

SONG = Path(__file__).resolve().parents[2] / "dance" / "dance" / "songs" / "default.ogg"


@pytest.fixture(scope="module")
def library() -> MotionLibrary:
    return MotionLibrary()


def _swing(library: MotionLibrary, late: float, amplitude: float = 0.4) -> tuple[Synthesis, np.ndarray]:
    """An arm swinging every beat at 120 BPM, its stops ``late`` s after the beats."""
    joints = library.robot.joints
    times = np.arange(0.0, 12.0, 0.01)
    beats = np.arange(0.5, 11.6, 0.5)
    positions = np.tile(joints.rest, (times.size, 1))
    arm = joints.index("l_shoulder_pitch")
    positions[:, arm] += amplitude * np.cos(np.pi * (times - late) / 0.5)
    velocities = np.gradient(positions, times, axis=0)
    peak = float((np.abs(velocities) / joints.velocity_limit).max())
    return Synthesis(times, positions, velocities, beats, peak_speed_ratio=peak), beats


def _offsets(library: MotionLibrary, synthesis: Synthesis, beats: np.ndarray) -> np.ndarray:
    found = motion_beat_times(synthesis.times, synthesis.positions, library.kinematics)
    inner = beats[(beats > 1.0) & (beats < synthesis.times[-1] - 1.0)]
    return found[np.abs(inner[:, None] - found[None, :]).argmin(axis=1)] - inner


def test_late_stops_are_moved_onto_the_beats(library: MotionLibrary) -> None:
    synthesis, beats = _swing(library, late=0.06)
    assert np.median(np.abs(_offsets(library, synthesis, beats))) == pytest.approx(0.06, abs=0.01)
    snapped = snap_to_beats(synthesis, beats, library.kinematics, library.robot.joints)
    assert np.max(np.abs(_offsets(library, snapped, beats))) < 0.008
    assert any("beat snapping moved" in n for n in snapped.notes)
    assert snapped.peak_speed_ratio <= max(1.0, synthesis.peak_speed_ratio) + 1e-6


def test_snapping_never_makes_a_move_faster_than_the_speed_limit(library: MotionLibrary) -> None:
    joints = library.robot.joints
    arm = joints.index("l_shoulder_pitch")
    # amplitude at 97 % of the speed limit: snapping may stretch time, never above the limit
    amplitude = 0.97 * joints.velocity_limit[arm] * 0.5 / np.pi
    synthesis, beats = _swing(library, late=0.06, amplitude=amplitude)
    snapped = snap_to_beats(synthesis, beats, library.kinematics, joints)
    assert snapped.peak_speed_ratio <= 1.0 + 1e-3


def test_matches_are_one_to_one_and_within_reach() -> None:
    music = np.array([1.0, 2.0, 3.0, 4.0])
    motion = np.array([1.05, 1.96, 2.04, 3.5])
    targets, sources = matches(music, motion, reach=0.1)
    assert targets.tolist() == [1.0, 2.0] and sources.tolist() == [1.05, 1.96]


def test_warp_is_monotone_and_bounded_even_for_alternating_shifts() -> None:
    times = np.arange(0.0, 20.0, 0.01)
    targets = np.arange(2.0, 18.0, 0.5)
    sources = targets + np.where(np.arange(targets.size) % 2 == 0, 0.12, -0.12)
    phi = _warp(times, targets, sources, beat=0.5)
    slope = np.gradient(phi, times)
    assert np.all(np.abs(slope - 1.0) <= MAX_STRETCH + 1e-6)
    assert phi[0] == pytest.approx(times[0]) and phi[-1] == pytest.approx(times[-1])
    far = (times < 1.0) | (times > 19.0)
    assert np.allclose(phi[far], times[far]), "the identity far from any match"


def test_segments_land_still_on_their_first_and_last_beats(library: MotionLibrary, turning_between_beats) -> None:  # type: ignore[no-untyped-def]
    joints = library.robot.joints
    beats = np.arange(0.0, 20.0, 0.5)
    clip = turning_between_beats("swing_through", 120, {"l_shoulder_pitch": 0.2}, {"l_shoulder_pitch": 1.0})
    placements = [Placement(clip, 1.0, 0, 16), Placement(clip, 1.0, 16, 16)]
    synthesis = synthesize(beats, placements, joints, 100.0, 20.0)
    speed = np.abs(synthesis.velocities).max(axis=1)
    at = [int(np.argmin(np.abs(synthesis.times - beats[k]))) for k in (16, 32)]
    assert np.all(speed[at] < 0.05 * speed.max()), "the junction is a stop, not a kink"
    assert np.abs(clip.velocity_at(np.array([0.0, 16.0]))).max() > 0.1, "the clip itself does not stop there"


def test_planned_dance_has_its_motion_beats_on_the_music_beats(library: MotionLibrary) -> None:
    from dance_planner.planner import plan_dance
    from music_analyzer.analysis import analyze

    analysis = analyze(SONG)
    plan = plan_dance(analysis, library)
    beats = np.array(analysis.beats)
    beats = beats[(beats > plan.segments[0].start) & (beats < plan.segments[-1].end)]
    found = motion_beat_times(plan.synthesis.times, plan.synthesis.positions, library.kinematics)
    offsets = np.abs(found[np.abs(beats[:, None] - found[None, :]).argmin(axis=1)] - beats)
    accented = offsets <= 0.1
    assert accented.mean() > 0.8
    assert np.median(offsets[accented]) < 0.008 and np.percentile(offsets[accented], 95) < 0.02
