"""Exceptions that carry a user-facing, one-line message.

The command line turns :class:`ScenarioError` into exit code 2 with the line
``robotraffic: error: FILE: FIELD.PATH: what is wrong`` and :class:`BudgetExceeded`
into exit code 2 as well (the scenario asks for more work than its limits allow).
"""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["ScenarioError", "BudgetExceeded", "format_path"]


def format_path(loc: Sequence[str | int]) -> str:
    """Join a pydantic-style location into a dotted field path.

    >>> format_path(("network", "edges", 3, "length"))
    'network.edges.3.length'
    """
    return ".".join(str(p) for p in loc) if loc else "(document)"


class ScenarioError(ValueError):
    """A scenario file (or a value overriding it) is invalid.

    Parameters
    ----------
    message : str
        What is wrong, in plain words.
    path : sequence of str or int, optional
        Location of the offending field in the document.
    file : str, optional
        The scenario file; filled in by :func:`robotraffic.scenario.load_scenario`.
    """

    def __init__(self, message: str, path: Sequence[str | int] = (), file: str | None = None):
        super().__init__(message)
        self.message = " ".join(str(message).split())  # always one line
        self.path = tuple(path)
        self.file = file

    def one_line(self) -> str:
        """``FILE: FIELD.PATH: message`` (without the ``robotraffic: error:`` prefix)."""
        parts = [self.file or "<scenario>"]
        if self.path:
            parts.append(format_path(self.path))
        parts.append(self.message)
        return ": ".join(parts)

    def __str__(self) -> str:
        return self.one_line()


class BudgetExceeded(RuntimeError):
    """A computation would exceed a work limit (states, samples, seconds).

    The message names the limit and the setting to change.
    """
