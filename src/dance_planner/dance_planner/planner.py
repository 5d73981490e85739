"""From a music analysis and a motion library to a plan: candidates, search, synthesis, JSON."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from dance_description import RobotDescription
from dance_nodes.parameters import SOLVERS
from dance_planner import solvers
from dance_planner.auto import auto
from dance_planner.beat_snap import snap_to_beats
from dance_planner.errors import PlanningError
from dance_planner.exact import exact
from dance_planner.objective import Objective
from dance_planner.problem import CRITERIA, MAX_WARP, Candidates, Problem, Segments, check_weights
from dance_planner.search import SolverResult
from dance_planner.synthesis import Placement, Synthesis, synthesize
from motion_library.kinematics import Kinematics
from motion_library.library import ClipEntry, speed_profile_of
from music_analyzer.analysis import MusicAnalysis
from servo_driver.trajectory import Trajectory

BASELINES = ("lowest", "random", "beat-intensity")


class ClipSource(Protocol):
    """A MotionLibrary, or the clips a node fetched from the motion_library services."""

    entries: list[ClipEntry]
    robot: RobotDescription


@dataclass
class PlannedSegment:
    index: int
    label: str
    start: float
    end: float
    clip: str
    warp: float
    scores: dict[str, float]
    level: float = 1.0


@dataclass
class Plan:
    solver: str
    score: float
    weights: dict[str, float]
    criteria: dict[str, float]
    segments: list[PlannedSegment]
    synthesis: Synthesis
    joint_names: tuple[str, ...]
    rate_hz: float
    audio: str = ""
    proven_optimal: bool = False
    gap: float = 0.0
    seconds: float = 0.0
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {
            "solver": self.solver,
            "score": self.score,
            "weights": self.weights,
            "criteria": self.criteria,
            "proven_optimal": self.proven_optimal,
            "gap": self.gap,
            "solve_seconds": self.seconds,
            "audio": self.audio,
            "segments": [s.__dict__ for s in self.segments],
            "trajectory": {"joint_names": list(self.joint_names), "rate_hz": self.rate_hz,
                           "duration": float(self.synthesis.times[-1])},
            "notes": self.notes + self.synthesis.notes,
        }

    def to_json(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict(), indent=1) + "\n")


def candidates_of(entries: list[ClipEntry], kinematics: Kinematics | None = None) -> Candidates:
    """The planner's view of the clips; ``kinematics`` computes the speed profiles entries lack
    (clips that came in a message), without it their beat alignment is not judged."""
    peak, start_v, end_v = [], [], []
    profiles: list[np.ndarray] = []
    for entry in entries:
        profile = entry.speed_profile
        if profile is None and kinematics is not None:
            profile = speed_profile_of(entry.clip, kinematics)
        if profile is not None:
            profiles.append(profile)
        clip = entry.clip
        fine = np.linspace(0.0, clip.beats, clip.beats * 32 + 1)
        velocity = clip.velocity_at(fine)  # rad per beat
        peak.append(float(np.abs(velocity).max() * clip.tempo_bpm / 60.0))
        start_v.append(velocity[0])
        end_v.append(velocity[-1])
    return Candidates(
        keys=[e.key for e in entries],
        tempo_bpm=np.array([e.clip.tempo_bpm for e in entries]),
        features=np.array([[e.features.intensity, e.features.span, e.features.density] for e in entries]),
        peak_speed=np.array(peak),
        start_pose=np.array([e.clip.pose_at(0.0) for e in entries]),
        end_pose=np.array([e.clip.pose_at(float(e.clip.beats)) for e in entries]),
        start_velocity=np.array(start_v),
        end_velocity=np.array(end_v),
        base=[e.clip.name for e in entries],
        speed_profile=profiles if len(profiles) == len(entries) else None,
    )


def segments_of(analysis: MusicAnalysis) -> Segments:
    if not analysis.segments:
        raise PlanningError(f"{analysis.audio}: the analysis has no segments to plan")
    return Segments(
        tempo_bpm=np.array([s.tempo_bpm for s in analysis.segments]),
        labels="".join(s.label for s in analysis.segments),
        clusters=np.array([s.cluster for s in analysis.segments]),
        intensity=np.array([s.intensity for s in analysis.segments]),
        centroids=np.array(analysis.centroids),
    )


def _check_warp(problem: Problem, analysis: MusicAnalysis) -> None:
    """Every segment needs a feasible candidate: within MAX_WARP of its tempo and the speed limit."""
    for i in range(problem.n_segments):
        if problem.feasible[i].any():
            continue
        tempo = problem.segments.tempo_bpm[i]
        where = f"segment {i} ({analysis.segments[i].start:.1f} s, {tempo:.0f} BPM)"
        in_warp = np.flatnonzero(problem.warp[i] <= MAX_WARP)
        if in_warp.size:
            names = ", ".join(problem.candidates.keys[c] for c in in_warp[:3])
            raise PlanningError(f"{where}: the clips near its tempo ({names}) would exceed the robot's speed limit")
        closest = np.argsort(problem.warp[i])[:3]
        near = ", ".join(f"{problem.candidates.keys[c]} ({problem.candidates.tempo_bpm[c]:.0f} BPM, "
                         f"warp {problem.warp[i, c]:.0%})" for c in closest)
        raise PlanningError(f"{where} needs a clip near {tempo:.0f} BPM (or half/double) within {MAX_WARP:.0%} warp "
                            f"and none is; closest: {near}")


def solve(problem: Problem, solver: str = "auto", baseline: str | None = None, seed: int = 0) -> SolverResult:
    """Solve the clip-assignment ``problem``.

    Parameters
    ----------
    problem : Problem
        Segments, candidate clips and weights (see ``Problem``).
    solver : str
        ``auto``, ``exact``, ``exhaustive`` or ``genetic``.
    baseline : str, optional
        ``lowest``, ``random`` or ``beat-intensity`` instead of a solver.
    seed : int
        Seed of the stochastic solvers and baselines.
    Returns
    -------
    SolverResult
        The assignment (a candidate index per segment), its score, and the bound that proves it.

    Raises
    ------
    PlanningError
        An unknown solver or baseline.
    """
    if baseline is not None:
        if baseline not in BASELINES:
            raise PlanningError(f"unknown baseline {baseline!r}; choose one of {', '.join(BASELINES)}")
        if baseline == "lowest":
            result = auto(Objective.of(problem, sign=-1.0))
            result.value = -result.value
        elif baseline == "random":
            rng = np.random.default_rng(seed)
            x = np.array([rng.choice(np.flatnonzero(row)) for row in problem.feasible])
            result = SolverResult(x, 0.0, "random", False, 0.0, 0.0)
        else:
            only = {c: (problem.weights[c] if c in ("beat", "intensity") else 0.0) for c in CRITERIA}
            sub = Problem(problem.segments, problem.candidates, only, problem.velocity_limit)
            sub.possible, sub.feasible = problem.possible.copy(), problem.feasible.copy()  # the exclusions too
            result = exact(Objective.of(sub))
        result.solver = baseline
        return result
    objective = Objective.of(problem)
    if solver == "auto":
        return auto(objective)
    if solver == "exact":
        return exact(objective)
    if solver == "exhaustive":
        return solvers.exhaustive(objective)
    if solver == "genetic":
        return solvers.genetic(objective, seed=seed)
    raise PlanningError(f"unknown solver {solver!r}; choose one of {', '.join(SOLVERS)}")


def plan_dance(
    analysis: MusicAnalysis,
    library: ClipSource,
    weights: dict[str, float] | None = None,
    solver: str = "auto",
    baseline: str | None = None,
    rate_hz: float = 100.0,
    seed: int = 0,
    exclude: dict[int, set[str]] | None = None,
) -> Plan:
    """The clip sequence that best fits the music, and its joint trajectory.

    Parameters
    ----------
    analysis : MusicAnalysis
        The song's beats, segments, structure and intensity.
    library : ClipSource
        The motion library (its clip entries and the robot).
    weights : dict, optional
        Criterion name to weight (``beat``, ``repetition``, ``intensity``, ``transition``,
        ``connectivity``); criteria left out keep their defaults.
    solver : str
        ``auto``, ``exact``, ``exhaustive`` or ``genetic``.
    baseline : str, optional
        A baseline to plan with instead (``lowest``, ``random``, ``beat-intensity``), for comparison.
    rate_hz : float
        Sample rate of the synthesised trajectory, Hz.
    seed : int
        Seed of the stochastic solvers and baselines.
    exclude : dict, optional
        Segment index to the clip keys it must not get (physics_check.plan_standing's
        exclusions after a fall).

    Returns
    -------
    Plan
        Per segment the clip and its time warp, the score E and each criterion, whether it is
        proven optimal (or its gap), and the synthesised trajectory.

    Raises
    ------
    PlanningError
        An unknown solver, baseline or criterion, a negative weight, or no clip that can fill a
        segment within the 10 % time warp.
    """
    entries = library.entries
    if not entries:
        raise PlanningError("the motion library is empty")
    joints = library.robot.joints
    mismatch = [e.key for e in entries if tuple(e.clip.joint_names) != tuple(joints.names)]
    if mismatch:
        raise PlanningError(f"clips {', '.join(mismatch[:5])} do not use the robot's joints {', '.join(joints.names)}")
    kinematics = getattr(library, "kinematics", None) or Kinematics(library.robot)
    problem = Problem(segments_of(analysis), candidates_of(entries, kinematics), check_weights(weights or {}),
                      float(joints.velocity_limit.min()))
    keys = [e.key for e in entries]
    for segment, excluded in (exclude or {}).items():
        problem.exclude(segment, [c for c, key in enumerate(keys) if key in excluded])
    _check_warp(problem, analysis)
    result = solve(problem, solver, baseline, seed)
    x = result.assignment
    placements = [
        Placement(entries[c].clip, float(problem.level[i, c]), _first_beat(analysis, i), len(analysis.segments[i].beats))
        for i, c in enumerate(x)
    ]
    synthesis = synthesize(np.array(analysis.beats), placements, joints, rate_hz, analysis.duration)
    synthesis = snap_to_beats(synthesis, np.array(analysis.beats), kinematics, joints)
    objective = Objective.of(problem)
    criteria = objective.criteria(x)
    segments = [
        PlannedSegment(
            index=i,
            label=s.label,
            start=s.start,
            end=s.end,
            clip=entries[x[i]].key,
            warp=float(problem.warp[i, x[i]]),
            scores=objective.segment_scores(x, i),
            level=float(problem.level[i, x[i]]),
        )
        for i, s in enumerate(analysis.segments)
    ]
    return Plan(
        solver=result.solver,
        score=objective.score(x),
        weights=problem.weights,
        criteria=criteria,
        segments=segments,
        synthesis=synthesis,
        joint_names=joints.names,
        rate_hz=rate_hz,
        audio=analysis.audio,
        proven_optimal=result.proven_optimal,
        gap=result.gap,
        seconds=result.seconds,
    )


def _first_beat(analysis: MusicAnalysis, i: int) -> int:
    first = analysis.segments[i].beats[0]
    return int(np.argmin(np.abs(np.asarray(analysis.beats) - first)))


def parse_weights(text: str) -> dict[str, float]:
    """``beat=1,repetition=0.5`` to a dict, with errors that name the bad part."""
    out: dict[str, float] = {}
    for part in filter(None, (p.strip() for p in text.split(","))):
        name, sep, value = part.partition("=")
        if not sep:
            raise PlanningError(f"weight {part!r}: expected criterion=number")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise PlanningError(f"weight {part!r}: {value!r} is not a number") from None
    return check_weights(out)


def plan_trajectory(plan: Plan, start_time: float = 0.0, duration: float | None = None) -> Trajectory:
    """The plan's trajectory; its start (the first point) is ``preroll`` before the music starts.
    ``duration``: only the first seconds of music (a short try on hardware, a calibration)."""
    s = plan.synthesis
    times = s.times - s.times[0]
    keep = times <= s.preroll + duration if duration is not None else np.ones(times.size, dtype=bool)
    velocities = s.velocities[keep] if s.velocities is not None else None
    if duration is not None and velocities is not None:
        velocities[-1] = 0.0  # a cut trajectory ends at rest, not mid-swing
    return Trajectory(plan.joint_names, times[keep], s.positions[keep], velocities, start_time)
