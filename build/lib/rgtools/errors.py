"""Exceptions a user can act on.

Every user-facing problem (a missing file, a malformed array, a bad option) raises a subclass of
:class:`RgtoolsError` with a one-line message that names the file or option, what was expected and what
was found. The CLI prints that line and exits with status 1; ``--debug`` shows the traceback.
"""

from __future__ import annotations

from pathlib import Path


class RgtoolsError(Exception):
    """Base class of every error the CLI reports as one line."""


class DataError(RgtoolsError):
    """A dataset file is missing, truncated or malformed."""

    def __init__(self, path: str | Path, problem: str):
        self.path = Path(path)
        self.problem = problem
        super().__init__(f"{path}: {problem}")

    def __reduce__(self):  # survive pickling across process pools and Ray tasks
        return (type(self), (self.path, self.problem))


class ConfigError(RgtoolsError):
    """An option or a combination of options is invalid."""


class MissingDependencyError(RgtoolsError):
    """An optional extra is needed for this feature."""
