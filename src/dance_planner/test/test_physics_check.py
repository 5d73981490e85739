"""A plan whose dance falls in MuJoCo is planned again without the clip it fell in."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from dance_description import RobotDescription, load_robot
from dance_planner.errors import PlanningError
from dance_planner.physics_check import fall_time, plan_standing
from dance_planner.planner import plan_dance
from motion_library.clip import clip_from_dict
from motion_library.kinematics import Kinematics
from motion_library.library import ClipEntry, MotionLibrary, analyse
from music_analyzer.analysis import MusicAnalysis

LEAN = {"l_hip_roll": 0.7, "r_hip_roll": 0.4, "l_ankle_roll": -0.5, "r_ankle_roll": -0.5, "l_knee": 0.0, "r_knee": 0.0,
        "l_hip_pitch": -0.9, "r_hip_pitch": -0.9, "l_shoulder_pitch": -2.9, "r_shoulder_pitch": -2.9}


@dataclass
class Clips:
    entries: list[ClipEntry]
    robot: RobotDescription


@pytest.fixture(scope="module")
def with_a_toppling_clip(default_analysis: MusicAnalysis) -> Clips:
    """Calmer composed clips near the song's tempo and a big, intense clip that topples the robot: it
    leans over and swings its arms on every beat (its moves land on the beats, so it is a candidate)."""
    robot = load_robot()
    kinematics = Kinematics(robot)
    swing = {**LEAN, "l_shoulder_pitch": -2.2, "r_shoulder_pitch": -2.2}
    keyframes = [{"beat": 0, "pose": {}}] + [{"beat": b, "pose": LEAN if b % 2 else swing} for b in range(2, 15)] + [{"beat": 16, "pose": {}}]
    raw = {"name": "topple", "beats": 16, "tempo_bpm": round(default_analysis.tempo_bpm, 1), "keyframes": keyframes}
    topple = analyse(clip_from_dict(raw, robot.joints), kinematics)
    near = [e for e in MotionLibrary(["composed"]).entries if abs(e.clip.tempo_bpm / default_analysis.tempo_bpm - 1) < 0.1
            and e.features.intensity < 0.8 * topple.features.intensity][:6]
    return Clips([topple, *near], robot)


@pytest.fixture(scope="module")
def default_analysis() -> MusicAnalysis:
    from pathlib import Path

    from music_analyzer.analysis import analyze

    return analyze(Path(__file__).resolve().parents[2] / "dance" / "dance" / "songs" / "default.ogg")


def test_a_plan_that_falls_is_planned_again_without_the_clip(with_a_toppling_clip: Clips, default_analysis: MusicAnalysis) -> None:
    weights = {"intensity": 10.0}  # the toppling clip is the most intense: the planner wants it
    first = plan_dance(default_analysis, with_a_toppling_clip, weights)
    assert "topple" in {s.clip for s in first.segments}
    assert fall_time(first, with_a_toppling_clip) is not None, "the toppling clip falls in MuJoCo"
    standing = plan_standing(default_analysis, with_a_toppling_clip, weights)
    assert not standing.fell and standing.rounds >= 2
    assert [clip for clip, _ in standing.fallen][0] == "topple"
    assert "topple" not in {s.clip for s in standing.plan.segments}
    assert fall_time(standing.plan, with_a_toppling_clip) is None
    assert "physics check: the robot fell in topple" in standing.summary()


def test_a_plan_that_still_falls_when_the_rounds_run_out_is_refused(with_a_toppling_clip: Clips,
                                                                    default_analysis: MusicAnalysis) -> None:
    weights = {"intensity": 10.0}
    with pytest.raises(PlanningError, match=r"no plan stands: the physics check tried 1 .*the robot fell in topple"):
        plan_standing(default_analysis, with_a_toppling_clip, weights, rounds=1)
    measured = plan_standing(default_analysis, with_a_toppling_clip, weights, rounds=1, accept_falling=True)
    assert measured.fell and "topple" in {s.clip for s in measured.plan.segments}


def test_a_plan_that_stands_is_simulated_once(default_analysis: MusicAnalysis) -> None:
    standing = plan_standing(default_analysis, MotionLibrary(["composed"]))
    assert standing.rounds == 1 and not standing.fallen and standing.summary() == ""
