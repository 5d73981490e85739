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


def test_a_clip_whose_moves_miss_the_beats_is_no_candidate(library: MotionLibrary, monkeypatch: pytest.MonkeyPatch,
                                                           turning_between_beats) -> None:  # type: ignore[no-untyped-def]
    """A clip that turns halfway between its beats has its speed minima there, where the eye and
    the bas see no beat: it is no candidate while other clips land on the beats, even where its
    intensity is the music's and intensity weighs ten times the rest; without the rule it is planned."""
    import dance_planner.problem
    from dance_planner.planner import candidates_of, solve
    from dance_planner.problem import MIN_ALIGNMENT, Problem, Segments, check_weights
    from motion_library.choreography import arms, legs
    from motion_library.library import analyse
    from music_analyzer.features import min_max_scale

    up = {**arms(1.2, 0.25, 0.5, 1.2, -0.25, 0.5), **legs(crouch=0.0)}
    down = {**arms(0.4, 0.25, 1.0, 0.4, -0.25, 1.0), **legs(crouch=0.25)}
    pump = turning_between_beats("off_beat_pump", 139, down, up)
    entries = [analyse(pump, library.kinematics), *library.entries]
    candidates = candidates_of(entries, library.kinematics)
    loudness = float(min_max_scale(candidates.features[:, 0])[0])
    segments = Segments(tempo_bpm=np.full(6, 139.0), labels="ABABAB", clusters=np.array([0, 1] * 3),
                        intensity=np.full(6, loudness), centroids=np.array([[0.0], [1.0]]))

    def plan() -> tuple[Problem, np.ndarray]:
        problem = Problem(segments, candidates, check_weights({"intensity": 10.0}), float(library.robot.joints.velocity_limit.min()))
        return problem, solve(problem).assignment

    problem, chosen = plan()
    assert problem.possible[:, 0].all() and problem.alignment[0, 0] < 0.1
    assert not problem.feasible[:, 0].any()
    alignment = problem.alignment[np.arange(6), chosen]
    assert 0 not in chosen and alignment.min() >= MIN_ALIGNMENT, [(entries[k].key, round(a, 2)) for k, a in zip(chosen, alignment)]
    monkeypatch.setattr(dance_planner.problem, "MIN_ALIGNMENT", 0.0)
    assert 0 in plan()[1], "without the rule the off-beat clip fits the music best"


@pytest.mark.parametrize("baseline", [None, "beat-intensity", "random", "lowest"])
def test_an_excluded_clip_is_not_planned_by_any_method(baseline: str | None, analysis: MusicAnalysis,
                                                      library: MotionLibrary) -> None:
    """The physics check excludes a clip from a segment after a fall: no method may plan it there."""
    first = plan_dance(analysis, library, baseline=baseline)
    again = plan_dance(analysis, library, baseline=baseline, exclude={0: {first.segments[0].clip}})
    assert again.segments[0].clip != first.segments[0].clip
