"""The mapping problem as arrays: segments x candidate clips, and the five criteria.

With x_i the candidate assigned to segment i (N segments, K candidates):
  C1 beat         mean_i b(w_i) a_i^(1/2),  w = min_m |T_seg * m / T_clip - 1| over m in {1/2, 1, 2},
                  b(w) = 1 - w / 0.1 for w <= 0.1, else 0 (the minimum); a the clip's own Beat
                  Alignment Score played at that tempo and level (motion_library.features.predicted_alignment): the
                  tempo may match while the moves' speed minima fall between the beats, and such a clip
                  gets no C1; the square root keeps one that hits some of them in the running
  C2 repetition   mean over same-label pairs (i < j) of sim(x_i, x_j); 1 when no label repeats.
                  sim = 1 for the same clip, else exp(-|f_i - f_j|) on standardised (I, S, D)
  C3 intensity    mean_i 1 - |music intensity_i - motion intensity(x_i)|, both in [0, 1]
  C4 transition   mean over boundaries of 1 - |dm_i - dx(x_i, x_i+1)|, dm the centroid distance
                  of the two segments' clusters over the song's largest, dx the same in motion
                  feature space over the library's largest
  C5 connectivity mean over boundaries of 1 - d / d_max, d = |dq| / 1 rad + |dv| / 4 rad per beat
                  the pose and velocity jump from x_i's last frame to x_i+1's first, d_max the
                  largest such jump between any two candidates
E = sum_c k_c E_Cc, computed in objective.py alone. Hard constraints: a clip is possible for a
segment when it needs at most MAX_WARP of time warp (at its best level: a beat match within
10 %) and, played so, its peak joint speed stays within the robot's speed limit; it is feasible
(a candidate) when it is possible and, if any possible clip's predicted alignment reaches
MIN_ALIGNMENT, its own does. This module holds the terms; the objective combines them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.spatial.distance import cdist

from dance_nodes.parameters import CRITERIA, DANCE_PLANNER
from dance_planner.errors import PlanningError
from motion_library.features import predicted_alignment
from music_analyzer.features import min_max_scale

DEFAULT_WEIGHTS = {c: float(DANCE_PLANNER[f"weights.{c}"].default) for c in CRITERIA}  # type: ignore[arg-type]
MAX_WARP = 0.1
LEVELS = (0.5, 1.0, 2.0)
# C1 weighs a clip's predicted alignment a as FLOOR + (1 - FLOOR) a^EXPONENT (bench/eval_dance.py
# compares such terms on the dance itself)
ALIGNMENT_EXPONENT = 0.5
ALIGNMENT_FLOOR = 0.0
# where some clip the robot can play in tempo lands its moves on the beats (predicted alignment at
# least this), a clip whose moves miss them is no candidate (bench/eval_dance.py compares values)
MIN_ALIGNMENT = 0.3
POSE_SCALE = 1.0  # rad
VELOCITY_SCALE = 4.0  # rad per beat


def check_weights(weights: dict[str, float]) -> dict[str, float]:
    unknown = set(weights) - set(CRITERIA)
    if unknown:
        raise PlanningError(f"unknown criteria {', '.join(sorted(unknown))}; the criteria are {', '.join(CRITERIA)}")
    full = {**DEFAULT_WEIGHTS, **{k: float(v) for k, v in weights.items()}}
    bad = [f"{k}={v}" for k, v in full.items() if not np.isfinite(v) or v < 0]
    if bad:
        raise PlanningError(f"weights must be finite and >= 0, got {', '.join(bad)}")
    if sum(full.values()) <= 0:
        raise PlanningError("at least one weight must be positive")
    return full


@dataclass
class Candidates:
    """What the planner needs of K candidate clips (or motion-graph pieces)."""

    keys: list[str]
    tempo_bpm: np.ndarray  # (K,) native tempo
    features: np.ndarray  # (K, 3) intensity, span, density
    peak_speed: np.ndarray  # (K,) rad/s at native tempo
    start_pose: np.ndarray  # (K, J)
    end_pose: np.ndarray  # (K, J)
    start_velocity: np.ndarray  # (K, J) rad per beat
    end_velocity: np.ndarray  # (K, J) rad per beat
    base: list[str] = field(default_factory=list)  # the clip each candidate comes from (for C2)
    speed_profile: list[np.ndarray] | None = None  # (K,) features.speed_profile; None: alignment 1
    _pairs: tuple[np.ndarray, np.ndarray, np.ndarray] | None = field(default=None, repr=False, compare=False)

    def pair_terms(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(K, K) similarity (C2), motion distance (C4) and connectivity (C5) of every pair of
        candidates; they depend on the candidates alone, so a planner that builds many problems
        over the same candidates (the online one, a bar at a time) computes them once."""
        if self._pairs is None:
            standard = (self.features - self.features.mean(axis=0)) / (self.features.std(axis=0) + 1e-12)
            distance = cdist(standard, standard)
            similarity = np.exp(-distance)
            base = np.asarray(self.base or self.keys)
            similarity = np.where(base[:, None] == base[None, :], np.maximum(similarity, 0.9), similarity)
            np.fill_diagonal(similarity, 1.0)
            jump = cdist(self.end_pose, self.start_pose) / POSE_SCALE + cdist(self.end_velocity, self.start_velocity) / VELOCITY_SCALE
            connectivity = 1.0 - jump / jump.max() if jump.max() > 0 else np.ones_like(jump)
            self._pairs = (similarity, distance / (distance.max() + 1e-12), connectivity)
        return self._pairs


@dataclass
class Segments:
    """What the planner needs of N music segments."""

    tempo_bpm: np.ndarray  # (N,)
    labels: str
    clusters: np.ndarray  # (N,)
    intensity: np.ndarray  # (N,) in [0, 1]
    centroids: np.ndarray  # (n_clusters, n_features)


def _on_beat_where_possible(possible: np.ndarray, alignment: np.ndarray) -> np.ndarray:
    """Of the possible candidates (of each row: a segment), those whose predicted alignment reaches
    MIN_ALIGNMENT, where any does; all of them where none does."""
    on_beat = possible & (alignment >= MIN_ALIGNMENT)
    return np.where(on_beat.any(axis=-1, keepdims=True), on_beat, possible)


@dataclass
class Problem:
    segments: Segments
    candidates: Candidates
    weights: dict[str, float]
    velocity_limit: float
    max_warp: float = MAX_WARP  # the time warp a candidate may need at most (C1 falls to 0 there)
    levels: tuple[float, ...] = LEVELS  # clip beats a music beat the candidates may be danced at
    # derived
    warp: np.ndarray = field(init=False)
    level: np.ndarray = field(init=False)
    alignment: np.ndarray = field(init=False)  # (N, K) in [0, 1]
    possible: np.ndarray = field(init=False)  # (N, K) within MAX_WARP and the speed limit, not excluded
    feasible: np.ndarray = field(init=False)  # (N, K) the candidates: possible, and on the beat where any possible one is
    unary: dict[str, np.ndarray] = field(init=False)  # (N, K) per criterion, in [0, 1]
    similarity: np.ndarray = field(init=False)  # (K, K)
    motion_distance: np.ndarray = field(init=False)  # (K, K) in [0, 1]
    music_change: np.ndarray = field(init=False)  # (N - 1,) in [0, 1]
    connectivity: np.ndarray = field(init=False)  # (K, K)
    pairs: np.ndarray = field(init=False)  # (P, 2) same-label segment pairs

    def __post_init__(self) -> None:
        seg, cand = self.segments, self.candidates
        n, k = seg.tempo_bpm.size, len(cand.keys)
        if n == 0:
            raise PlanningError("the analysis has no segments to plan")
        if k == 0:
            raise PlanningError("the motion library has no clips")
        self.weights = check_weights(self.weights)
        ratio = seg.tempo_bpm[:, None] / cand.tempo_bpm[None, :]
        warps = np.stack([np.abs(ratio * m - 1.0) for m in self.levels])
        best = np.argmin(warps, axis=0)
        self.warp = np.take_along_axis(warps, best[None], axis=0)[0]
        self.level = np.asarray(self.levels)[best]
        speed = cand.peak_speed[None, :] * ratio * self.level
        self.possible = (speed <= self.velocity_limit * (1 + 1e-9)) & (self.warp <= self.max_warp)
        beat = np.where(self.warp <= self.max_warp, 1.0 - self.warp / self.max_warp, 0.0)
        self.alignment = self._alignment(beat > 0)
        self.feasible = _on_beat_where_possible(self.possible, self.alignment)
        # a clip whose moves miss the beats must lose C1, yet a penalty harsher than the root weakens
        # C1 against the other criteria (src/dance_planner/README.md: the exponents compared)
        beat = beat * (ALIGNMENT_FLOOR + (1.0 - ALIGNMENT_FLOOR) * self.alignment ** ALIGNMENT_EXPONENT)
        intensity = min_max_scale(cand.features[:, 0])
        self.unary = {
            "beat": beat,
            "intensity": 1.0 - np.abs(seg.intensity[:, None] - intensity[None, :]),
        }
        self.similarity, self.motion_distance, self.connectivity = cand.pair_terms()
        cd = np.linalg.norm(seg.centroids[seg.clusters[:-1]] - seg.centroids[seg.clusters[1:]], axis=1)
        all_cd = np.linalg.norm(seg.centroids[:, None] - seg.centroids[None, :], axis=-1)
        self.music_change = cd / all_cd.max() if all_cd.max() > 0 else np.zeros(max(n - 1, 0))
        labels = np.array(list(seg.labels))
        i, j = np.triu_indices(n, 1)
        keep = labels[i] == labels[j]
        self.pairs = np.column_stack([i[keep], j[keep]])

    def exclude(self, segment: int, candidates: list[int]) -> None:
        """``candidates`` are no longer possible for ``segment`` (the physics check's exclusions after a
        fall); the candidates of that segment follow."""
        self.possible[segment, candidates] = False
        self.feasible[segment] = _on_beat_where_possible(self.possible[segment], self.alignment[segment])

    def _alignment(self, needed: np.ndarray) -> np.ndarray:
        """a of C1 where ``needed`` (elsewhere the tempo term is 0 anyway), once per clip, level and tempo."""
        profiles = self.candidates.speed_profile
        alignment = np.ones(needed.shape)
        if profiles is None:
            return alignment
        known: dict[tuple[int, float, float], float] = {}
        for i, k in zip(*np.nonzero(needed)):
            level = float(self.level[i, k])
            seconds_per_beat = round(60.0 / (float(self.segments.tempo_bpm[i]) * level), 3)
            key = (int(k), level, seconds_per_beat)
            if key not in known:
                known[key] = predicted_alignment(profiles[k], seconds_per_beat, level)
            alignment[i, k] = known[key]
        return alignment

    @property
    def n_segments(self) -> int:
        return int(self.segments.tempo_bpm.size)

    @property
    def n_candidates(self) -> int:
        return len(self.candidates.keys)
