from __future__ import annotations

import numpy as np
import pytest

from dance_planner.errors import PlanningError
from dance_planner.objective import Objective
from dance_planner.problem import Candidates, Problem, Segments, check_weights


def hand_made() -> Problem:
    # two segments A A at 100 BPM; clips: 0 at 100 BPM (no warp), 1 at 105 (5 %), 2 at 50 (double time,
    # no warp), 3 at 120 (16.7 %: minimum score); intensities 1, 2, 3, 4 -> 0, 1/3, 2/3, 1
    segments = Segments(tempo_bpm=np.array([100.0, 100.0]), labels="AA", clusters=np.array([0, 0]),
                        intensity=np.array([0.0, 1.0]), centroids=np.zeros((1, 30)))
    k = 4
    features = np.array([[1.0, 1, 1], [2.0, 1, 1], [3.0, 1, 1], [4.0, 1, 1]])
    poses = np.zeros((k, 2))
    candidates = Candidates(keys=["a", "b", "c", "d"], tempo_bpm=np.array([100.0, 105.0, 50.0, 120.0]), features=features,
                            peak_speed=np.ones(k), start_pose=poses, end_pose=poses, start_velocity=poses, end_velocity=poses)
    return Problem(segments, candidates, {}, 3.36)


def test_beat_criterion_falls_with_warp_and_is_minimal_beyond_ten_percent() -> None:
    p = hand_made()
    assert p.unary["beat"][0, 0] == pytest.approx(1.0)
    assert p.unary["beat"][0, 1] == pytest.approx(1 - abs(100 / 105 - 1) / 0.1)
    assert p.unary["beat"][0, 2] == pytest.approx(1.0), "double time counts"
    assert p.level[0, 2] == 0.5
    assert p.unary["beat"][0, 3] == 0.0


def test_repetition_is_one_for_the_same_clip_and_less_for_different() -> None:
    p = hand_made()
    assert Objective.of(p).criteria(np.array([0, 0]))["repetition"] == 1.0
    assert Objective.of(p).criteria(np.array([0, 3]))["repetition"] < Objective.of(p).criteria(np.array([0, 1]))["repetition"] < 1.0


def test_intensity_matches_music_and_motion_intensity() -> None:
    p = hand_made()
    assert Objective.of(p).criteria(np.array([0, 3]))["intensity"] == pytest.approx(1.0)
    assert Objective.of(p).criteria(np.array([3, 0]))["intensity"] == pytest.approx(0.0)


def test_transition_and_connectivity() -> None:
    p = hand_made()
    # same cluster on both sides: no music change, so the same motion (no motion change) scores 1
    assert Objective.of(p).criteria(np.array([1, 1]))["transition"] == pytest.approx(1.0)
    assert Objective.of(p).criteria(np.array([0, 3]))["transition"] == pytest.approx(0.0)
    assert Objective.of(p).criteria(np.array([0, 3]))["connectivity"] == pytest.approx(1.0), "identical poses connect perfectly"


def test_score_is_the_weighted_sum_of_the_criteria() -> None:
    weights = {"beat": 2.0, "repetition": 0.5, "intensity": 1.0, "transition": 0.0, "connectivity": 3.0}
    p = hand_made()
    p = Problem(p.segments, p.candidates, weights, 3.36)
    x = np.array([1, 2])
    terms = Objective.of(p).criteria(x)
    assert Objective.of(p).score(x) == pytest.approx(sum(weights[c] * terms[c] for c in terms))


@pytest.mark.parametrize("weights,message", [({"beat": -1}, "finite and >= 0"), ({"beat": float("nan")}, "finite"),
                                             ({"rhythm": 1}, "unknown criteria rhythm"),
                                             ({c: 0 for c in ("beat", "repetition", "intensity", "transition", "connectivity")}, "at least one")])
def test_bad_weights(weights: dict, message: str) -> None:
    with pytest.raises(PlanningError, match=message):
        check_weights(weights)


def test_speed_infeasible_candidates_are_excluded() -> None:
    p = hand_made()
    fast = Candidates(**{**p.candidates.__dict__, "peak_speed": np.array([1.0, 5.0, 1.0, 1.0])})
    q = Problem(p.segments, fast, {}, 3.36)
    assert not q.feasible[:, 1].any() and q.feasible[:, 0].all()


def test_beat_criterion_is_lost_for_a_clip_whose_speed_minima_fall_between_the_beats() -> None:
    from motion_library.features import PROFILE_FRAMES_PER_BEAT

    p = hand_made()
    beat = np.arange(16 * PROFILE_FRAMES_PER_BEAT) / PROFILE_FRAMES_PER_BEAT
    on_beat = np.abs(np.sin(np.pi * beat))  # still on every beat
    between = np.abs(np.cos(np.pi * beat))  # still halfway between
    profiles = [on_beat, between, on_beat, on_beat]
    aligned = Problem(p.segments, Candidates(**{**p.candidates.__dict__, "speed_profile": profiles}), {}, 3.36)
    assert aligned.alignment[0, 0] > 0.9 and aligned.alignment[0, 1] < 0.05
    assert aligned.unary["beat"][0, 0] == pytest.approx(p.unary["beat"][0, 0] * np.sqrt(aligned.alignment[0, 0]))
    assert p.unary["beat"][0, 1] > 0.5 and aligned.unary["beat"][0, 1] < 0.25 * p.unary["beat"][0, 1]


def test_a_clip_whose_moves_miss_the_beats_is_a_candidate_only_where_no_other_lands_on_them() -> None:
    from motion_library.features import PROFILE_FRAMES_PER_BEAT

    p = hand_made()
    beat = np.arange(16 * PROFILE_FRAMES_PER_BEAT) / PROFILE_FRAMES_PER_BEAT
    on_beat, between = np.abs(np.sin(np.pi * beat)), np.abs(np.cos(np.pi * beat))
    profiles = [on_beat, between, on_beat, on_beat]
    q = Problem(p.segments, Candidates(**{**p.candidates.__dict__, "speed_profile": profiles}), {}, 3.36)
    assert q.possible[0, 1] and not q.feasible[0, 1] and q.feasible[0, 0]
    on_beat_ones = [k for k in (0, 2, 3) if q.possible[0, k]]
    q.exclude(0, on_beat_ones)  # the physics check sent them back: the clip that misses the beats is what is left
    assert q.feasible[0, 1] and not q.feasible[0, on_beat_ones].any()
    assert not q.feasible[1, 1] and q.feasible[1, 0], "the other segments keep their on-beat candidates"
