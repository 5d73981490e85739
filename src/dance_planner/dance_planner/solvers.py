"""The paper's solvers over an Objective: exhaustive search and the genetic algorithm (exact.py
has branch and bound, auto.py the choice between them)."""

from __future__ import annotations

import itertools
import time

import numpy as np

from dance_planner.errors import PlanningError
from dance_planner.objective import Objective
from dance_planner.search import EPS, SolverResult, feasible_lists, local_search, root_bound

MAX_EXHAUSTIVE = 5_000_000


def exhaustive(objective: Objective) -> SolverResult:
    start = time.perf_counter()
    lists = feasible_lists(objective)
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


def genetic(objective: Objective, seed: int = 0, population: int = 64, generations: int = 300,
            patience: int = 60, seconds: float = 5.0, incumbent: np.ndarray | None = None) -> SolverResult:
    """The paper's proposal: a genetic algorithm, with label-aware crossover and mutation. The
    population starts from ``incumbent`` (default: the Viterbi assignment) and random ones."""
    start = time.perf_counter()
    rng = np.random.default_rng(seed)
    lists = feasible_lists(objective)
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
