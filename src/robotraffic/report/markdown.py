"""Markdown tables that are never printed empty: a table without rows becomes a sentence."""

from __future__ import annotations

from collections.abc import Iterable

__all__ = ["table"]


def table(header: str, rule: str, rows: Iterable[str], empty: str) -> list[str]:
    """Lines of a markdown table, or ``[empty]`` (a sentence such as "No crossings.") without rows.

    >>> table("| a |", "|---|", [], "Nothing to list.")
    ['Nothing to list.']
    >>> table("| a |", "|---|", ["| 1 |"], "Nothing to list.")
    ['| a |', '|---|', '| 1 |']
    """
    rows = list(rows)
    return [header, rule, *rows] if rows else [empty]
