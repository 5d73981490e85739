"""The errors of the dance package (no imports: the CLI sorts errors with it at start-up)."""


class DanceError(Exception):
    """A command's input that cannot be used; the message names it and what was expected."""


class CliError(DanceError):
    pass


class CalibrationError(DanceError):
    pass


class VideoError(DanceError):
    pass


class BagError(DanceError):
    pass
