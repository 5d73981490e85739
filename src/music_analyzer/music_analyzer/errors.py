"""The errors of music_analyzer (no imports: the CLI sorts errors with it at start-up)."""


class AnalysisError(ValueError):
    """Audio, an analysis file or a parameter the analyzer cannot use; the message names the file
    or parameter and what was wrong."""
