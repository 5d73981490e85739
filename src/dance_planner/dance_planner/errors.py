"""The errors of dance_planner (no imports: the CLI sorts errors with it at start-up)."""


class PlanningError(ValueError):
    """An input the planner cannot plan from; the message says which and what was expected."""
