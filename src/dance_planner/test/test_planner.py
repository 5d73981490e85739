from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dance_planner.errors import PlanningError
from dance_planner.planner import plan_dance
from motion_library.kinematics import Kinematics
from motion_library.library import MotionLibrary
from music_analyzer.analysis import MusicAnalysis, analyze

SONG = Path(__file__).resolve().parents[2] / "dance" / "dance" / "songs" / "default.ogg"


@pytest.fixture(scope="module")
def analysis() -> MusicAnalysis:
    return analyze(SONG)


@pytest.fixture(scope="module")
def library() -> MotionLibrary:
    return MotionLibrary()


def test_plan_beats_the_baselines_on_every_total(analysis: MusicAnalysis, library: MotionLibrary) -> None:
    ours = plan_dance(analysis, library)
    assert ours.proven_optimal
    for baseline in ("beat-intensity", "random", "lowest"):
        other = plan_dance(analysis, library, baseline=baseline)
        assert ours.score > other.score, baseline
    lowest = plan_dance(analysis, library, baseline="lowest")
    assert lowest.score <= plan_dance(analysis, library, baseline="random").score


def test_every_clip_beat_lands_on_its_music_beat_within_one_control_period(analysis: MusicAnalysis, library: MotionLibrary) -> None:
    plan = plan_dance(analysis, library)
    s = plan.synthesis
    period = 1.0 / plan.rate_hz
    danced = np.array([b for b in analysis.beats if analysis.segments[0].start <= b < analysis.segments[-1].end])
    assert np.all(np.min(np.abs(s.motion_beats[:, None] - danced[None, :]), axis=0) < period / 2)
    # and the motion itself stops there: kinematic beats (joint-point speed minima) within 20 ms of the music beats
    kinematics = Kinematics(library.robot)
    points = kinematics.points(s.positions)
    speed = np.linalg.norm(np.diff(points, axis=0), axis=-1).mean(axis=1)
    minima = np.flatnonzero((speed[1:-1] <= speed[:-2]) & (speed[1:-1] <= speed[2:])) + 1
    stop_times = s.times[minima]
    hits = np.min(np.abs(stop_times[:, None] - danced[None, :]), axis=0)
    assert np.mean(hits <= 2 * period) > 0.85


def test_synthesised_trajectory_respects_the_limits(analysis: MusicAnalysis, library: MotionLibrary) -> None:
    joints = library.robot.joints
    for baseline in (None, "random", "lowest"):
        plan = plan_dance(analysis, library, baseline=baseline)
        s = plan.synthesis
        assert np.all(joints.within_limits(s.positions))
        if s.peak_speed_ratio > 1.0:
            assert any("speed" in n for n in s.notes), "speed over the limit is said in the plan"


def test_bad_plans(analysis: MusicAnalysis, library: MotionLibrary) -> None:
    import copy

    empty = copy.copy(analysis)
    empty.segments = []
    with pytest.raises(PlanningError, match="no segments"):
        plan_dance(empty, library)
    slow = copy.deepcopy(analysis)
    for s in slow.segments:
        s.beats = list(np.arange(16) * 60 / 30.0 + s.start)
    with pytest.raises(PlanningError, match="needs a clip near 30 BPM.*closest"):
        plan_dance(slow, library)
    with pytest.raises(PlanningError, match="unknown solver"):
        plan_dance(analysis, library, solver="psychic")


def test_beats_between_segments_hold_the_pose_rather_than_jump(library: MotionLibrary) -> None:
    """In 3/4 sixteen beats leave two beats before the next bar line: no jump to rest in the gap."""
    from dance_planner.synthesis import Placement, synthesize

    joints = library.robot.joints
    beats = np.arange(0.0, 24.0, 0.5)  # 120 BPM
    clip = library.get("walk_arms").clip
    placements = [Placement(clip, 1.0, 0, 16), Placement(clip, 1.0, 18, 16)]
    synthesis = synthesize(beats, placements, joints, 100.0, 24.0)
    assert synthesis.peak_speed_ratio <= 1.0, synthesis.notes
    gap = (synthesis.times > beats[16] + 0.01) & (synthesis.times < beats[18] - 0.01)
    assert np.allclose(synthesis.positions[gap], clip.pose_at(16.0), atol=1e-6)


def test_a_loud_fast_song_gets_clips_whose_moves_land_on_its_beats(library: MotionLibrary) -> None:
    """At 139 BPM the loudest clips within 10 % warp (hammer_time, hips_bounce) move with their speed
    minima between the beats, where the eye and the bas see no beat: they are no candidates while
    other clips land on the beats, and the plan takes those, however loud the music."""
    from dance_planner.planner import candidates_of, solve
    from dance_planner.problem import Problem, Segments, check_weights

    segments = Segments(tempo_bpm=np.full(6, 139.0), labels="ABABAB", clusters=np.array([0, 1] * 3),
                        intensity=np.array([1.0, 0.9] * 3), centroids=np.array([[0.0], [1.0]]))
    problem = Problem(segments, candidates_of(library.entries, library.kinematics), check_weights({}),
                      float(library.robot.joints.velocity_limit.min()))
    keys = [e.key for e in library.entries]
    for loud in ("hammer_time", "hips_bounce"):
        assert problem.possible[0, keys.index(loud)] and problem.alignment[0, keys.index(loud)] < 0.2
        assert not problem.feasible[0, keys.index(loud)]
    chosen = solve(problem).assignment
    alignment = problem.alignment[np.arange(6), chosen]
    assert alignment.min() >= 0.4, [(keys[k], round(a, 2)) for k, a in zip(chosen, alignment)]


@pytest.mark.parametrize("baseline", [None, "beat-intensity", "random", "lowest"])
def test_an_excluded_clip_is_not_planned_by_any_method(baseline: str | None, analysis: MusicAnalysis,
                                                      library: MotionLibrary) -> None:
    """The physics check excludes a clip from a segment after a fall: no method may plan it there."""
    first = plan_dance(analysis, library, baseline=baseline)
    again = plan_dance(analysis, library, baseline=baseline, exclude={0: {first.segments[0].clip}})
    assert again.segments[0].clip != first.segments[0].clip
