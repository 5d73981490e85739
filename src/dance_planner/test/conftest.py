from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

SONG = Path(__file__).resolve().parents[2] / "dance" / "dance" / "songs" / "default.ogg"


@pytest.fixture(scope="session")
def default_plan():  # type: ignore[no-untyped-def]
    """The bundled song's plan, its problem rebuilt the way plan_dance builds it, and its assignment."""
    from dance_planner.planner import candidates_of, plan_dance, segments_of
    from dance_planner.problem import Problem, check_weights
    from motion_library.library import MotionLibrary
    from music_analyzer.analysis import analyze

    analysis, library = analyze(SONG), MotionLibrary()
    plan = plan_dance(analysis, library)
    problem = Problem(segments_of(analysis), candidates_of(library.entries, library.kinematics), check_weights({}),
                      float(library.robot.joints.velocity_limit.min()))
    keys = [e.key for e in library.entries]
    return plan, problem, np.array([keys.index(s.clip) for s in plan.segments])


@pytest.fixture(scope="session")
def turning_between_beats():  # type: ignore[no-untyped-def]
    """A factory of 16-beat clips that swing between two poses turning on the half beats: their
    speed minima fall between the beats, and they move at full speed through their first and last."""
    from dance_description import load_robot
    from motion_library.clip import Clip, clip_from_dict

    joints = load_robot().joints

    def clip(name: str, tempo_bpm: float, first: dict[str, float], second: dict[str, float]) -> Clip:
        middle = {n: (first[n] + second[n]) / 2 for n in first}
        turns = [{"beat": b + 0.5, "pose": second if b % 2 else first} for b in range(16)]
        keyframes = [{"beat": 0, "pose": middle}, *turns, {"beat": 16, "pose": middle}]
        return clip_from_dict({"name": name, "beats": 16, "tempo_bpm": tempo_bpm, "keyframes": keyframes}, joints)

    return clip
