"""The errors of dance_description (no imports: the CLI sorts errors with it at start-up)."""


class RobotError(ValueError):
    """A robot name, folder or joint table that cannot be used; the message names it."""
