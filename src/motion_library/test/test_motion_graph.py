"""The motion graph: pieces, edges where poses and velocities meet, compositions the planner can use."""

from __future__ import annotations

import numpy as np
import pytest

from motion_library.library import MotionLibrary
from motion_library.motion_graph import TOLERANCE, MotionGraph, transition_cost, with_compositions

LIBRARY = MotionLibrary()


@pytest.fixture(scope="module")
def graph() -> MotionGraph:
    return MotionGraph.build([e.clip for e in LIBRARY.entries], beats_per_piece=4)


def test_edges_join_only_close_pieces_and_keep_each_clip_in_order(graph: MotionGraph) -> None:
    assert len(graph.pieces) == sum(e.clip.beats // 4 for e in LIBRARY.entries)
    for i, edges in graph.edges.items():
        piece = graph.pieces[i]
        for cost, j in edges:
            other = graph.pieces[j]
            follows = other.clip is piece.clip and other.start_beat == piece.start_beat + piece.beats
            assert follows or cost <= TOLERANCE + 1e-9
            assert cost == pytest.approx(transition_cost(piece, other))
    crossings = sum(len(graph.crossing(i)) for i in graph.edges)
    assert crossings > 20, "clips connect to other clips"


def test_a_composition_is_smooth_within_limits_and_made_of_its_pieces(graph: MotionGraph) -> None:
    joints = LIBRARY.robot.joints
    clips = graph.compositions(10, pieces_per_clip=4, seed=1)
    assert len(clips) == 10 and len({c.description for c in clips}) == 10
    for clip in clips:
        parts = clip.description.split(" + ")
        assert clip.beats == 16 and len(parts) == 4 and len({p.split("[")[0] for p in parts}) >= 2
        beats = np.linspace(0, clip.beats, 1601)
        poses = clip.pose_at(beats)
        assert np.all(joints.within_limits(poses))
        jump = np.abs(np.diff(poses, axis=0)).max()
        assert jump < 0.05, f"{clip.name}: no jump at a junction ({jump:.3f} rad in 1/100 beat)"
        velocity = clip.velocity_at(beats)
        assert np.isfinite(velocity).all() and np.abs(np.diff(velocity, axis=0)).max() < 0.5, "continuous velocity"


def test_the_planner_dances_compositions_alone() -> None:
    from pathlib import Path

    from dance_planner.planner import plan_dance
    from music_analyzer.analysis import analyze

    analysis = analyze(Path(__file__).resolve().parents[2] / "dance" / "dance" / "songs" / "default.ogg")
    full = with_compositions(LIBRARY.entries, LIBRARY.robot, 40)
    assert full.composed == 40 and len(full.entries) == len(LIBRARY.entries) + 40
    composed_only = type(full)(full.entries[-40:], LIBRARY.robot, full.graph, 40)
    plan = plan_dance(analysis, composed_only, None)
    assert all(s.clip.startswith("graph_") for s in plan.segments)
    assert np.all(LIBRARY.robot.joints.within_limits(plan.synthesis.positions))
