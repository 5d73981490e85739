from __future__ import annotations

import time

import numpy as np
import pytest

from dance_planner import solvers
from dance_planner.auto import auto
from dance_planner.errors import PlanningError
from dance_planner.exact import exact
from dance_planner.objective import Objective
from dance_planner.synthetic import random_problem


@pytest.mark.parametrize("seed", range(25))
def test_exact_equals_exhaustive_on_small_random_instances(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n, k = int(rng.integers(2, 6)), int(rng.integers(3, 8))
    weights = {c: float(rng.uniform(0, 2)) for c in ("beat", "repetition", "intensity", "transition", "connectivity")}
    problem = random_problem(n, k, seed, weights=weights)
    objective = Objective.of(problem)
    brute = solvers.exhaustive(objective)
    proven = exact(objective)
    assert proven.proven_optimal
    assert proven.value == pytest.approx(brute.value, abs=1e-9)
    assert objective.score(proven.assignment) == pytest.approx(objective.score(brute.assignment), abs=1e-9)


def test_objective_value_is_the_problem_score() -> None:
    problem = random_problem(6, 5, 3, labels="ABABCA")
    objective = Objective.of(problem)
    rng = np.random.default_rng(0)
    for _ in range(20):  # feasible assignments: f and E agree on every one
        x = np.array([rng.choice(np.flatnonzero(row)) for row in problem.feasible])
        assert objective.value(x) == pytest.approx(objective.score(x))


def test_exhaustive_refuses_large_instances() -> None:
    with pytest.raises(PlanningError, match="would not finish in reasonable time"):
        solvers.exhaustive(Objective.of(random_problem(16, 40)))


def test_exact_proves_a_realistic_instance_and_beats_the_others() -> None:
    objective = Objective.of(random_problem(16, 40, 1))
    proven = exact(objective)
    assert proven.proven_optimal
    assert proven.value >= solvers.genetic(objective, seconds=1.0).value - 1e-9
    assert proven.value >= objective.value(objective.viterbi()) - 1e-9


def test_auto_reports_a_gap_when_it_cannot_prove() -> None:
    result = auto(Objective.of(random_problem(40, 120, 2)))
    assert result.upper_bound >= result.value - 1e-9
    assert 0.0 <= result.gap < 0.5


class _SlowMachine:
    """A clock that runs ``factor`` times fast: every step seems to take that much longer."""

    def __init__(self, factor: float) -> None:
        self.factor, self.origin = factor, time.perf_counter()

    def perf_counter(self) -> float:
        return self.origin + self.factor * (time.perf_counter() - self.origin)


@pytest.mark.parametrize("size", [(16, 125), (32, 196), (8, 640)])
def test_auto_plans_the_same_on_a_machine_ten_times_slower(size: tuple[int, int], monkeypatch: pytest.MonkeyPatch) -> None:
    import dance_planner.auto
    import dance_planner.exact

    objective = Objective.of(random_problem(*size, seed=7))
    here = auto(objective)
    assert not here.proven_optimal, "a problem where the budget binds"
    for module in (dance_planner.auto, dance_planner.exact, solvers):
        monkeypatch.setattr(module, "time", _SlowMachine(10.0))
    slow = auto(objective)
    assert np.array_equal(slow.assignment, here.assignment) and slow.value == here.value
