"""``auto``: the exact solver when it proves the optimum in time, else the genetic algorithm too,
with the gap to the best bound."""

from __future__ import annotations

import time

from dance_planner.exact import exact
from dance_planner.objective import Objective
from dance_planner.search import EPS, SolverResult
from dance_planner.solvers import genetic

EXACT_NODE_LIMIT = 200_000
POLISH_SECONDS = 0.3  # the genetic algorithm's final local search, past its own budget


def auto(objective: Objective, seconds: float = 1.5) -> SolverResult:
    """Exact when it proves the optimum within 60 % of the time budget; else the better of that
    search's point and the genetic algorithm's in the time left, with the gap to the best bound.
    (Seeded with the exact search's polished point the genetic algorithm stays in its basin; from
    the Viterbi point it finds better ones.)"""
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
