"""The mapping problem as arrays: segments x candidate clips, and the five criteria.

With x_i the candidate assigned to segment i (N segments, K candidates):
  C1 beat         mean_i b(w_i) (1/2 + a_i / 2),  w = min_m |T_seg * m / T_clip - 1| over m in {1/2, 1, 2},
                  b(w) = 1 - w / 0.1 for w <= 0.1, else 0 (the minimum); a the clip's own Beat
                  Alignment Score played at that tempo and level (motion_library.features.predicted_alignment): the
                  tempo may match while the moves' speed minima fall between the beats
  C2 repetition   mean over same-label pairs (i < j) of sim(x_i, x_j); 1 when no label repeats.
                  sim = 1 for the same clip, else exp(-|f_i - f_j|) on standardised (I, S, D)
  C3 intensity    mean_i 1 - |music intensity_i - motion intensity(x_i)|, both in [0, 1]
  C4 transition   mean over boundaries of 1 - |dm_i - dx(x_i, x_i+1)|, dm the centroid distance
                  of the two segments' clusters over the song's largest, dx the same in motion
                  feature space over the library's largest
  C5 connectivity mean over boundaries of 1 - d / d_max, d = |dq| / 1 rad + |dv| / 4 rad per beat
                  the pose and velocity jump from x_i's last frame to x_i+1's first, d_max the
                  largest such jump between any two candidates
E = sum_c k_c E_Cc. Hard constraint: a candidate is feasible for a segment when, played at the
warp it needs, its peak joint speed stays within the robot's speed limit.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from motion_library.features import predicted_alignment

CRITERIA = ("beat", "repetition", "intensity", "transition", "connectivity")
DEFAULT_WEIGHTS = {"beat": 1.0, "repetition": 1.0, "intensity": 1.0, "transition": 1.0, "connectivity": 1.0}
MAX_WARP = 0.1
LEVELS = (0.5, 1.0, 2.0)
ALIGNMENT_FLOOR = 0.5  # a tempo match counts half even when the moves' speed minima miss the beats
POSE_SCALE = 1.0  # rad
VELOCITY_SCALE = 4.0  # rad per beat


class PlanningError(ValueError):
    """An input the planner cannot plan from; the message says which and what was expected."""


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


@dataclass
class Segments:
    """What the planner needs of N music segments."""

    tempo_bpm: np.ndarray  # (N,)
    labels: str
    clusters: np.ndarray  # (N,)
    intensity: np.ndarray  # (N,) in [0, 1]
    centroids: np.ndarray  # (n_clusters, n_features)


@dataclass
class Problem:
    segments: Segments
    candidates: Candidates
    weights: dict[str, float]
    velocity_limit: float
    # derived
    warp: np.ndarray = field(init=False)
    level: np.ndarray = field(init=False)
    alignment: np.ndarray = field(init=False)  # (N, K) in [0, 1]
    feasible: np.ndarray = field(init=False)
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
        warps = np.stack([np.abs(ratio * m - 1.0) for m in LEVELS])
        best = np.argmin(warps, axis=0)
        self.warp = np.take_along_axis(warps, best[None], axis=0)[0]
        self.level = np.asarray(LEVELS)[best]
        speed = cand.peak_speed[None, :] * ratio * self.level
        self.feasible = speed <= self.velocity_limit * (1 + 1e-9)
        beat = np.where(self.warp <= MAX_WARP, 1.0 - self.warp / MAX_WARP, 0.0)
        self.alignment = self._alignment(beat > 0)
        beat = beat * (ALIGNMENT_FLOOR + (1.0 - ALIGNMENT_FLOOR) * self.alignment)
        intensity = _unit(cand.features[:, 0])
        self.unary = {
            "beat": beat,
            "intensity": 1.0 - np.abs(seg.intensity[:, None] - intensity[None, :]),
        }
        standard = (cand.features - cand.features.mean(axis=0)) / (cand.features.std(axis=0) + 1e-12)
        distance = np.linalg.norm(standard[:, None] - standard[None, :], axis=-1)
        self.similarity = np.exp(-distance)
        base = cand.base or cand.keys
        same = np.array([[a == b for b in base] for a in base])
        self.similarity = np.where(same, np.maximum(self.similarity, 0.9), self.similarity)
        np.fill_diagonal(self.similarity, 1.0)
        self.motion_distance = distance / (distance.max() + 1e-12)
        cd = np.linalg.norm(seg.centroids[seg.clusters[:-1]] - seg.centroids[seg.clusters[1:]], axis=1)
        all_cd = np.linalg.norm(seg.centroids[:, None] - seg.centroids[None, :], axis=-1)
        self.music_change = cd / all_cd.max() if all_cd.max() > 0 else np.zeros(max(n - 1, 0))
        dq = np.linalg.norm(cand.end_pose[:, None] - cand.start_pose[None, :], axis=-1)
        dv = np.linalg.norm(cand.end_velocity[:, None] - cand.start_velocity[None, :], axis=-1)
        jump = dq / POSE_SCALE + dv / VELOCITY_SCALE
        self.connectivity = 1.0 - jump / jump.max() if jump.max() > 0 else np.ones_like(jump)
        labels = np.array(list(seg.labels))
        i, j = np.triu_indices(n, 1)
        keep = labels[i] == labels[j]
        self.pairs = np.column_stack([i[keep], j[keep]])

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

    # -- the objective, split for the solvers --
    def unary_total(self) -> np.ndarray:
        """(N, K) weighted unary terms; infeasible candidates are -inf."""
        n = self.n_segments
        w = self.weights
        total = (w["beat"] * self.unary["beat"] + w["intensity"] * self.unary["intensity"]) / n
        return np.where(self.feasible, total, -np.inf)

    def pairwise_total(self, boundary: int) -> np.ndarray:
        """(K, K) weighted terms between segment ``boundary`` and the next."""
        n = self.n_segments
        w = self.weights
        transition = 1.0 - np.abs(self.music_change[boundary] - self.motion_distance)
        return (w["transition"] * transition + w["connectivity"] * self.connectivity) / max(n - 1, 1)

    def repetition_weight(self) -> float:
        return self.weights["repetition"] / len(self.pairs) if len(self.pairs) else 0.0

    def criteria(self, assignment: np.ndarray) -> dict[str, float]:
        """Each criterion E_C in [0, 1] for an assignment (N,) of candidate indices."""
        x = np.asarray(assignment)
        n = x.size
        rows = np.arange(n)
        out = {
            "beat": float(self.unary["beat"][rows, x].mean()),
            "intensity": float(self.unary["intensity"][rows, x].mean()),
            "repetition": float(self.similarity[x[self.pairs[:, 0]], x[self.pairs[:, 1]]].mean()) if len(self.pairs) else 1.0,
        }
        if n > 1:
            dx = self.motion_distance[x[:-1], x[1:]]
            out["transition"] = float(np.mean(1.0 - np.abs(self.music_change - dx)))
            out["connectivity"] = float(self.connectivity[x[:-1], x[1:]].mean())
        else:
            out["transition"] = out["connectivity"] = 1.0
        return {c: out[c] for c in CRITERIA}

    def score(self, assignment: np.ndarray) -> float:
        terms = self.criteria(assignment)
        return float(sum(self.weights[c] * terms[c] for c in CRITERIA))

    def is_feasible(self, assignment: np.ndarray) -> bool:
        x = np.asarray(assignment)
        return bool(self.feasible[np.arange(x.size), x].all())

    def segment_scores(self, assignment: np.ndarray, i: int) -> dict[str, float]:
        """Segment i's share of each criterion, for the plan's per-segment table."""
        x = np.asarray(assignment)
        n = x.size
        partners = [b if a == i else a for a, b in self.pairs if i in (a, b)]
        scores = {
            "beat": float(self.unary["beat"][i, x[i]]),
            "intensity": float(self.unary["intensity"][i, x[i]]),
            "repetition": float(np.mean([self.similarity[x[i], x[j]] for j in partners])) if partners else 1.0,
        }
        if i + 1 < n:
            scores["transition"] = float(1.0 - abs(self.music_change[i] - self.motion_distance[x[i], x[i + 1]]))
            scores["connectivity"] = float(self.connectivity[x[i], x[i + 1]])
        else:
            scores["transition"] = scores["connectivity"] = 1.0
        return {c: scores[c] for c in CRITERIA}


def _unit(values: np.ndarray) -> np.ndarray:
    span = values.max() - values.min()
    return (values - values.min()) / span if span > 1e-12 else np.full(values.size, 0.5)
