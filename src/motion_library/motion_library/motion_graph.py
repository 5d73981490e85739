"""The motion graph (the paper's future work): clips cut into beat-aligned pieces, pieces joined
where poses and velocities meet, and new clips composed by walking the graph.

A piece is ``beats_per_piece`` beats of a clip (one bar by default), starting on a bar of the
clip. Piece a -> piece b is an edge when a's last pose and velocity are within ``tolerance`` of
b's first (``transition_cost``: the joint-space distance of the poses, in rad, plus that of the
velocities, in rad per beat, times ``VELOCITY_WEIGHT``) and their native tempi are within 10 %
of each other (so a composition has one tempo). A clip's own next piece is always an edge. A
composition strings ``pieces_per_clip`` pieces along edges; at each junction the two poses are
averaged into one keyframe (the keyframes on either side that hold a pose into the junction, a
stop on its count, hold the average), and the curve through the keyframes is PCHIP like any clip's: so a
composed clip is continuous in position and velocity, and its beats stay on keyframes. Walks are
seeded and deterministic; each takes, at every step, one of the ``branching`` cheapest edges
that leave its clip, so compositions mix clips rather than replay one.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dance_description import RobotDescription
from motion_library.clip import Clip
from motion_library.kinematics import Kinematics
from motion_library.library import ClipEntry, analyse

VELOCITY_WEIGHT = 0.5  # rad per (rad/beat): velocity mismatch counts half as much as pose mismatch
TEMPO_TOLERANCE = 0.10
TOLERANCE = 0.6  # rad: about 0.13 rad a joint (RMS over 20), small enough to average at the junction


@dataclass(frozen=True)
class Piece:
    clip: Clip
    start_beat: int
    beats: int

    @property
    def name(self) -> str:
        return f"{self.clip.key}[{self.start_beat}:{self.start_beat + self.beats}]"

    def first(self) -> tuple[np.ndarray, np.ndarray]:
        return self.clip.pose_at(self.start_beat), self.clip.velocity_at(self.start_beat)

    def last(self) -> tuple[np.ndarray, np.ndarray]:
        end = self.start_beat + self.beats
        return self.clip.pose_at(end), self.clip.velocity_at(end)

    def keyframes(self) -> tuple[np.ndarray, np.ndarray]:
        """(beats from the piece's start, poses): the clip's keyframes inside, plus both ends."""
        end = self.start_beat + self.beats
        inside = self.clip.keyframe_beats[(self.clip.keyframe_beats > self.start_beat) & (self.clip.keyframe_beats < end)]
        beats = np.concatenate([[self.start_beat], inside, [end]])
        return beats - self.start_beat, self.clip.pose_at(beats)


def _hold(poses: np.ndarray, pose: np.ndarray) -> None:
    """Set ``poses[0]`` and the poses after it that hold it (equal to it) to ``pose``, in place."""
    held = poses[0].copy()
    for row in poses:
        if not np.allclose(row, held, atol=1e-9):
            break
        row[:] = pose


def cut(clip: Clip, beats_per_piece: int = 4) -> list[Piece]:
    return [Piece(clip, start, beats_per_piece) for start in range(0, clip.beats - beats_per_piece + 1, beats_per_piece)]


def transition_cost(a: Piece, b: Piece) -> float:
    pose_a, velocity_a = a.last()
    pose_b, velocity_b = b.first()
    return float(np.linalg.norm(pose_a - pose_b) + VELOCITY_WEIGHT * np.linalg.norm(velocity_a - velocity_b))


@dataclass
class MotionGraph:
    pieces: list[Piece]
    edges: dict[int, list[tuple[float, int]]] = field(default_factory=dict)  # piece -> [(cost, next piece)], cheapest first

    @classmethod
    def build(cls, clips: list[Clip], beats_per_piece: int = 4, tolerance: float = TOLERANCE) -> MotionGraph:
        pieces = [p for clip in clips for p in cut(clip, beats_per_piece)]
        n = len(pieces)
        last = np.array([np.concatenate([p.last()[0], VELOCITY_WEIGHT * p.last()[1]]) for p in pieces])
        first = np.array([np.concatenate([p.first()[0], VELOCITY_WEIGHT * p.first()[1]]) for p in pieces])
        tempo = np.array([p.clip.tempo_bpm for p in pieces])
        joints = pieces[0].clip.keyframe_poses.shape[1] if pieces else 0
        pose_gap = np.linalg.norm(last[:, None, :joints] - first[None, :, :joints], axis=-1)
        velocity_gap = np.linalg.norm(last[:, None, joints:] - first[None, :, joints:], axis=-1)
        cost = pose_gap + velocity_gap
        same_tempo = np.abs(tempo[:, None] / tempo[None, :] - 1.0) <= TEMPO_TOLERANCE
        graph = cls(pieces)
        for i in range(n):
            successors = [(float(cost[i, j]), int(j)) for j in np.flatnonzero((cost[i] <= tolerance) & same_tempo[i]) if j != i]
            following = i + 1 if i + 1 < n and pieces[i + 1].clip is pieces[i].clip and pieces[i + 1].start_beat == pieces[i].start_beat + pieces[i].beats else None
            if following is not None and following not in {j for _, j in successors}:
                successors.append((float(cost[i, following]), following))
            graph.edges[i] = sorted(successors)
        return graph

    @property
    def edge_count(self) -> int:
        return sum(len(e) for e in self.edges.values())

    def crossing(self, i: int) -> list[tuple[float, int]]:
        """Edges from piece i into another clip."""
        return [(c, j) for c, j in self.edges.get(i, []) if self.pieces[j].clip.key != self.pieces[i].clip.key]

    def walk(self, start: int, length: int, rng: np.random.Generator, branching: int = 3) -> list[int] | None:
        path = [start]
        while len(path) < length:
            options = [j for _, j in self.crossing(path[-1])[:branching] if j not in path]
            if not options:
                return None
            path.append(int(options[rng.integers(len(options))]))
        return path

    def compose(self, path: list[int], name: str) -> Clip:
        pieces = [self.pieces[i] for i in path]
        beats: list[np.ndarray] = []
        poses: list[np.ndarray] = []
        offset = 0
        for k, piece in enumerate(pieces):
            local_beats, local_poses = piece.keyframes()
            if k > 0:  # the junction: one keyframe, the mean of both poses, and a stop on it stays one
                mean = 0.5 * (poses[-1][-1] + local_poses[0])
                _hold(poses[-1][::-1], mean)
                _hold(local_poses, mean)
                local_beats, local_poses = local_beats[1:], local_poses[1:]
            beats.append(local_beats + offset)
            poses.append(local_poses.copy())
            offset += piece.beats
        first = pieces[0].clip
        return Clip(name=name, beats=offset, tempo_bpm=float(np.mean([p.clip.tempo_bpm for p in pieces])),
                    keyframe_beats=np.concatenate(beats), keyframe_poses=np.concatenate(poses), joint_names=first.joint_names,
                    tags=("motion_graph",), description=" + ".join(p.name for p in pieces), source="motion graph")

    def compositions(self, count: int, pieces_per_clip: int = 4, seed: int = 0, branching: int = 3) -> list[Clip]:
        """Up to ``count`` distinct composed clips of ``pieces_per_clip`` pieces."""
        rng = np.random.default_rng(seed)
        clips: list[Clip] = []
        seen: set[tuple[int, ...]] = set()
        by_clip: dict[str, list[int]] = {}
        for i in range(len(self.pieces)):
            if self.crossing(i):
                by_clip.setdefault(self.pieces[i].clip.key, []).append(i)
        starts = list(by_clip.values())  # round-robin over the clips, so every tempo gets compositions
        for attempt in range(20 * count):
            if len(clips) >= count or not starts:
                break
            group = starts[attempt % len(starts)]
            path = self.walk(int(group[rng.integers(len(group))]), pieces_per_clip, rng, branching)
            if path is None or tuple(path) in seen:
                continue
            seen.add(tuple(path))
            clips.append(self.compose(path, f"graph_{len(clips):03d}"))
        return clips


@dataclass
class WithCompositions:
    """A library's clips plus clips composed on its motion graph: what the planner takes as candidates."""

    entries: list[ClipEntry]
    robot: RobotDescription
    graph: MotionGraph
    composed: int


def with_compositions(entries: list[ClipEntry], robot: RobotDescription, count: int, beats_per_piece: int = 4,
                      tolerance: float = TOLERANCE, seed: int = 0) -> WithCompositions:
    """``entries`` and up to ``count`` compositions of them, as one candidate set."""
    graph = MotionGraph.build([e.clip for e in entries], beats_per_piece, tolerance)
    kinematics = Kinematics(robot)
    composed = [analyse(clip, kinematics) for clip in graph.compositions(count, seed=seed)]
    return WithCompositions(list(entries) + composed, robot, graph, len(composed))
