"""The planner's shape: no import cycle among its modules, and the criteria of a plan are the
objective's (objective.py is the one place a plan is scored)."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "dance_planner"


def _imports() -> dict[str, set[str]]:
    """Every dance_planner module's dance_planner imports, at any depth (a lazy import counts)."""
    graph: dict[str, set[str]] = {}
    for path in PACKAGE.glob("*.py"):
        name = path.stem
        found: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("dance_planner"):
                parts = node.module.split(".")
                if len(parts) > 1:
                    found.add(parts[1])
                else:
                    found.update(alias.name for alias in node.names)
            elif isinstance(node, ast.Import):
                found.update(a.name.split(".")[1] for a in node.names if a.name.startswith("dance_planner."))
        graph[name] = found - {name}
    return graph


def test_no_import_cycle_in_the_planner() -> None:
    graph = _imports()
    assert {"objective", "search", "exact", "solvers", "auto"} <= set(graph)
    state: dict[str, int] = {}

    def visit(module: str, path: list[str]) -> None:
        state[module] = 1
        for target in sorted(graph.get(module, ())):
            assert state.get(target) != 1, f"import cycle: {' -> '.join(path + [module, target])}"
            if target not in state:
                visit(target, path + [module])
        state[module] = 2

    for module in sorted(graph):
        if module not in state:
            visit(module, [])


def test_criteria_are_scored_in_the_objective_alone() -> None:
    import dance_planner.objective

    for path in PACKAGE.glob("*.py"):
        if path.stem == "objective":
            continue
        text = path.read_text()
        assert "def criteria(" not in text and "def score(" not in text, f"{path.name} scores plans itself"
    assert hasattr(dance_planner.objective.Objective, "criteria")


def test_a_plans_reported_criteria_are_the_objectives(default_plan) -> None:  # type: ignore[no-untyped-def]
    from dance_planner.objective import Objective

    plan, problem, assignment = default_plan
    objective = Objective.of(problem)
    assert plan.criteria == pytest.approx(objective.criteria(assignment))
    assert plan.score == pytest.approx(objective.score(assignment))
    assert plan.score == pytest.approx(objective.value(assignment) + (0.0 if len(problem.pairs) else problem.weights["repetition"]))
    for segment in plan.segments:
        assert segment.scores == pytest.approx(objective.segment_scores(assignment, segment.index))
    assert np.isfinite(objective.unary[np.arange(assignment.size), assignment]).all(), "every chosen clip is feasible"
