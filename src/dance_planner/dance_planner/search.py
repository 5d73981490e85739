"""What the solvers share: their result, the feasible candidates, the static bound, and the
coordinate-ascent polish every solver ends with."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dance_planner.errors import PlanningError
from dance_planner.objective import Objective

EPS = 1e-12


@dataclass
class SolverResult:
    assignment: np.ndarray
    value: float
    solver: str
    proven_optimal: bool
    upper_bound: float
    seconds: float
    nodes: int = 0

    @property
    def gap(self) -> float:
        """Relative optimality gap (upper bound - value) / |upper bound|; 0 when proven."""
        if self.proven_optimal:
            return 0.0
        return float(max(0.0, self.upper_bound - self.value) / max(abs(self.upper_bound), EPS))


def feasible_lists(objective: Objective) -> list[np.ndarray]:
    lists = [np.flatnonzero(np.isfinite(objective.unary[i])) for i in range(objective.n)]
    empty = [i for i, c in enumerate(lists) if c.size == 0]
    if empty:
        raise PlanningError(f"no feasible clip for segments {empty}")
    return lists


def root_bound(objective: Objective, v: list[np.ndarray] | None = None) -> float:
    v = objective.suffix_bounds() if v is None else v
    return float(np.max(v[0]) + objective.repetition * len(objective.pairs))


def local_search(objective: Objective, x: np.ndarray, max_rounds: int = 50) -> np.ndarray:
    """Coordinate ascent: best candidate per segment, and per label block (one clip for all its segments)."""
    x = x.copy()
    current = objective.value(x)
    labels = objective.labels
    for _ in range(max_rounds):
        improved = False
        for i in range(objective.n):
            gain = objective.local_gain(x, i)
            best = int(np.argmax(gain))
            if gain[best] > gain[x[i]] + EPS:
                x[i] = best
                improved = True
        for label in np.unique(labels):
            members = np.flatnonzero(labels == label)
            if members.size < 2:
                continue
            trial = np.repeat(x[None, :], objective.k, axis=0)
            trial[:, members] = np.arange(objective.k)[:, None]
            values = objective.values(trial)
            best = int(np.argmax(values))
            if values[best] > objective.value(x) + EPS:
                x = trial[best]
                improved = True
        value = objective.value(x)
        if not improved or value <= current + EPS:
            break
        current = value
    return x
