"""Synthetic planning instances of any size, for tests and benchmarks."""

from __future__ import annotations

import numpy as np

from dance_planner.problem import Candidates, Problem, Segments


def random_problem(n: int, k: int, seed: int = 0, labels: str | None = None, weights: dict | None = None) -> Problem:
    rng = np.random.default_rng(seed)
    letters = labels or "".join(rng.choice(list("ABC"), size=n))
    clusters = np.array([ord(c) - 65 for c in letters])
    clip_tempo = rng.uniform(90, 130, k)
    # each segment within 5 % of some clip's tempo: every segment has a candidate within the warp limit
    segment_tempo = rng.choice(clip_tempo, n) * rng.uniform(0.95, 1.05, n)
    segments = Segments(tempo_bpm=segment_tempo, labels=letters, clusters=clusters,
                        intensity=rng.uniform(0, 1, n), centroids=rng.normal(size=(3, 30)))
    candidates = Candidates(keys=[f"c{i}" for i in range(k)], tempo_bpm=clip_tempo,
                            features=rng.uniform(1, 10, (k, 3)), peak_speed=rng.uniform(1, 3, k),
                            start_pose=rng.normal(size=(k, 4)) * 0.3, end_pose=rng.normal(size=(k, 4)) * 0.3,
                            start_velocity=rng.normal(size=(k, 4)), end_velocity=rng.normal(size=(k, 4)))
    return Problem(segments, candidates, weights or {}, 3.36)
