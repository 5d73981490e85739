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
