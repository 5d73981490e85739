"""``auto``: the exact solver when it proves the optimum within its budget, else the genetic
algorithm too, with the gap to the best bound.

The budget counts work, not seconds (as CP-SAT's deterministic time and Gurobi's WorkLimit do):
Lagrangian table entries at the root, search nodes weighted by their size, fitness entries of the
genetic algorithm. So a song's plan does not depend on the machine's speed or load; the largest problems of
bench/bench_planner.py take up to 2.3 s here. ``seconds`` is only a ceiling, for a machine many
times slower (past it the plan is the best found so far).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from dance_planner.exact import ROOT_ITERATIONS, exact
from dance_planner.objective import Objective
from dance_planner.search import EPS, SolverResult
from dance_planner.solvers import genetic

DUAL_WORK = 2.4e8  # table entries, (segments + pairs) x K x K an iteration: about 0.6 s here
MIN_ITERATIONS = 4  # a few steps make the bound useful even where one costs much of the budget
MIN_NODES = 256  # the search's deadline is looked at every 256 nodes
SEARCH_WORK = 3e7  # node units, NODE_UNITS + K x (1 + pairs a segment) a node: about 0.5 s
NODE_UNITS = 500  # a node's fixed cost (Python), in the units of one candidate
GENETIC_WORK = 3e7  # population x segments x (K + 60) a generation: about 0.4 s
POPULATION = 32
GENERATIONS = (10, 300)  # the genetic algorithm's fewest and most (its own default)
CEILING_SECONDS = 30.0


@dataclass(frozen=True)
class Budget:
    iterations: int  # the exact solver's subgradient iterations at the root
    nodes: int  # its branch-and-bound nodes
    generations: int  # the genetic algorithm's


def budget(objective: Objective) -> Budget:
    """The work ``auto`` may spend on ``objective``: a function of its size alone."""
    n, k = objective.n, objective.k
    pairs = len(objective.pairs)
    iterations = int(DUAL_WORK // ((n + pairs) * k * k))
    nodes = int(SEARCH_WORK // (NODE_UNITS + k * (1 + 2 * pairs / n)))
    generations = int(GENETIC_WORK // (POPULATION * n * (k + 60)))
    fewest, most = GENERATIONS
    return Budget(max(MIN_ITERATIONS, min(ROOT_ITERATIONS, iterations)), max(MIN_NODES, nodes),
                  max(fewest, min(most, generations)))


def auto(objective: Objective, seconds: float = CEILING_SECONDS) -> SolverResult:
    """Exact when it proves the optimum within its budget; else the better of that search's point
    and the genetic algorithm's, with the gap to the best bound. (Seeded with the exact search's
    polished point the genetic algorithm stays in its basin; from the Viterbi point it finds
    better ones.)"""
    start = time.perf_counter()
    work = budget(objective)
    result = exact(objective, node_limit=work.nodes, iterations=work.iterations, seconds=0.6 * seconds)
    if not result.proven_optimal:
        left = seconds - (time.perf_counter() - start)
        searched = genetic(objective, seconds=left, population=POPULATION, generations=work.generations, patience=200)
        if searched.value > result.value + EPS:
            result = SolverResult(searched.assignment, searched.value, "auto", False,
                                  min(result.upper_bound, searched.upper_bound), 0.0, result.nodes)
    result.solver = "auto"
    result.seconds = time.perf_counter() - start
    return result
