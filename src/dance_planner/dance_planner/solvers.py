"""Solvers over an Objective: exhaustive (the paper's), exact branch and bound, genetic, local
search, and ``auto``, which picks by size and reports its optimality gap."""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass

import numpy as np

from dance_planner.objective import Objective
from dance_planner.problem import PlanningError

MAX_EXHAUSTIVE = 5_000_000
EXACT_NODE_LIMIT = 200_000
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


def _feasible_lists(objective: Objective) -> list[np.ndarray]:
    lists = [np.flatnonzero(np.isfinite(objective.unary[i])) for i in range(objective.n)]
    empty = [i for i, c in enumerate(lists) if c.size == 0]
    if empty:
        raise PlanningError(f"no feasible clip for segments {empty}")
    return lists


def root_bound(objective: Objective, v: list[np.ndarray] | None = None) -> float:
    v = objective.suffix_bounds() if v is None else v
    return float(np.max(v[0]) + objective.repetition * len(objective.pairs))


def exhaustive(objective: Objective) -> SolverResult:
    start = time.perf_counter()
    lists = _feasible_lists(objective)
    count = int(np.prod([len(c) for c in lists], dtype=float))
    if count > MAX_EXHAUSTIVE:
        raise PlanningError(
            f"exhaustive search over {count:.3g} combinations ({objective.n} segments) would not finish in "
            f"reasonable time (limit {MAX_EXHAUSTIVE:,}); use --solver exact or auto"
        )
    best_x, best = None, -np.inf
    combos = itertools.product(*lists)
    while True:
        chunk = np.array(list(itertools.islice(combos, 100_000)))
        if chunk.size == 0:
            break
        values = objective.values(chunk)
        i = int(np.argmax(values))
        if values[i] > best:
            best, best_x = float(values[i]), chunk[i].copy()
    assert best_x is not None
    return SolverResult(best_x, best, "exhaustive", True, best, time.perf_counter() - start, count)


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


def genetic(objective: Objective, seed: int = 0, population: int = 64, generations: int = 300,
            patience: int = 60, seconds: float = 5.0, incumbent: np.ndarray | None = None) -> SolverResult:
    """The paper's proposal: a genetic algorithm, with label-aware crossover and mutation. The
    population starts from ``incumbent`` (default: the Viterbi assignment) and random ones."""
    start = time.perf_counter()
    rng = np.random.default_rng(seed)
    lists = _feasible_lists(objective)
    n = objective.n
    labels = objective.labels
    label_members = [np.flatnonzero(labels == lab) for lab in np.unique(labels)]

    def random_assignment() -> np.ndarray:
        return np.array([rng.choice(c) for c in lists])

    first = objective.viterbi() if incumbent is None else np.asarray(incumbent)
    pop = np.array([first] + [random_assignment() for _ in range(population - 1)])
    fitness = objective.values(pop)
    best_i = int(np.argmax(fitness))
    best_x, best = pop[best_i].copy(), float(fitness[best_i])
    stale = 0
    for _ in range(generations):
        if stale >= patience or time.perf_counter() - start > seconds:
            break
        children = [best_x.copy()]
        while len(children) < population:
            a, b = (pop[max(rng.integers(population, size=3), key=lambda i: fitness[i])] for _ in range(2))
            child = a.copy()
            for members in label_members:
                if rng.random() < 0.5:
                    child[members] = b[members]
            if rng.random() < 0.5:
                i = int(rng.integers(n))
                child[i] = rng.choice(lists[i])
            if rng.random() < 0.3:
                i = int(rng.integers(n))
                members = np.flatnonzero(labels == labels[i])
                if np.isfinite(objective.unary[members, child[i]]).all():
                    child[members] = child[i]
            children.append(child)
        pop = np.array(children)
        fitness = objective.values(pop)
        i = int(np.argmax(fitness))
        if fitness[i] > best + EPS:
            best_x, best, stale = pop[i].copy(), float(fitness[i]), 0
        else:
            stale += 1
    polished = local_search(objective, best_x)
    value = objective.value(polished)
    if value > best:
        best_x, best = polished, value
    return SolverResult(best_x, best, "genetic", False, root_bound(objective), time.perf_counter() - start)


POLISH_SECONDS = 0.3  # the genetic algorithm's final local search, past its own budget


def auto(objective: Objective, seconds: float = 1.5) -> SolverResult:
    """Exact when it proves the optimum within 60 % of the time budget; else the better of that
    search's point and the genetic algorithm's in the time left, with the gap to the best bound.
    (Seeded with the exact search's polished point the genetic algorithm stays in its basin; from
    the Viterbi point it finds better ones.)"""
    from dance_planner.exact import exact

    start = time.perf_counter()
    result = exact(objective, node_limit=EXACT_NODE_LIMIT, seconds=0.6 * seconds)
    left = seconds - (time.perf_counter() - start) - POLISH_SECONDS
    if not result.proven_optimal and left > 0.05:
        searched = genetic(objective, seconds=left, population=32, patience=200)
        if searched.value > result.value + EPS:
            result = SolverResult(searched.assignment, searched.value, "auto", False,
                                  min(result.upper_bound, searched.upper_bound), 0.0, result.nodes)
    result.solver = "auto"
    result.seconds = time.perf_counter() - start
    return result
