"""The one error type of the analyzer: its message names the file and what was wrong."""


class AnalysisError(ValueError):
    pass
