"""CSV writing with the report's number format: floats as ``%.10g``, None and NaN as empty."""

from __future__ import annotations

import csv
import math
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["fmt", "write_csv", "write_columns"]


def fmt(v: Any) -> str:
    """One CSV cell: floats ``%.10g`` (``-0`` as ``0``), bools ``true``/``false``, None/NaN empty."""
    if v is None:
        return ""
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        f = float(v)
        if math.isnan(f):
            return ""
        if math.isinf(f):
            return "inf" if f > 0 else "-inf"
        s = "%.10g" % f
        return "0" if s == "-0" else s
    return str(v)


def _float(f: float) -> str:
    if f != f:  # NaN
        return ""
    s = "%.10g" % f  # inf and -inf format as such
    return "0" if s == "-0" else s


def _bool(v: Any) -> str:
    return "true" if v else "false"


def _int(v: Any) -> str:
    return str(int(v))


def _none(v: Any) -> str:
    return ""


def _str(v: str) -> str:
    return v


# the cell formats of :func:`fmt` by exact type, so a table of a million cells is not a chain of isinstance
# tests per cell; any other type goes through fmt itself
_BY_TYPE = {float: _float, np.float64: _float, np.float32: lambda v: _float(float(v)), int: _int, np.int64: _int,
            np.int32: _int, bool: _bool, np.bool_: _bool, str: _str, type(None): _none}


_FLOATS = {float, np.float64}
_INTS = {int, np.int64, np.int32}
_BOOLS = {bool, np.bool_}


def _column(col: Sequence[Any]) -> tuple[list[str], bool]:
    """The cells of one column as :func:`fmt` writes them, and whether any may hold text (so
    could need csv quoting). A column of one kind (floats, ints, bools, strings) is formatted
    in one pass, any other cell by cell."""
    kinds = set(map(type, col))
    if kinds <= _FLOATS:
        if kinds and np.isnan(np.asarray(col, dtype=float)).all():
            return [""] * len(col), False
        out = ["%.10g" % v for v in col]  # inf and -inf format as fmt writes them
        if "nan" in out or "-0" in out:
            out = ["" if c == "nan" else "0" if c == "-0" else c for c in out]
        return out, False
    if kinds <= _INTS:
        return list(map(str, col)), False  # str of a numpy integer is str(int(v))
    if kinds == {str}:
        return list(col), True
    if kinds <= _BOOLS:
        return ["true" if v else "false" for v in col], False
    get = _BY_TYPE.get
    return [(get(type(v)) or fmt)(v) for v in col], True


_QUOTED = (",", '"', "\n", "\r")  # a cell holding one of these is quoted by csv (QUOTE_MINIMAL)


def write_csv(path: Path, header: Sequence[str], rows: Iterable[Sequence[Any]]) -> None:
    """Write ``rows`` under ``header`` with ``\\n`` line ends (byte-stable across platforms); cells as :func:`fmt`.

    The cells are formatted column by column (:func:`_column`); rows of two or more cells none
    of which csv would quote are joined by commas directly, others written by :mod:`csv`: the
    same bytes as formatting cell by cell and writing every row with :mod:`csv`.
    """
    rows = rows if isinstance(rows, list) else list(rows)
    widths = set(map(len, rows))
    if len(widths) == 1:
        _write(path, header, list(zip(*rows)))
    else:  # no rows, or ragged rows: cell by cell
        get = _BY_TYPE.get
        _write(path, header, None, ([(get(type(v)) or fmt)(v) for v in r] for r in rows))


def write_columns(path: Path, header: Sequence[str], columns: Sequence[Sequence[Any]]) -> None:
    """:func:`write_csv` of a table given by its columns (sequences or 1-D arrays, all as long,
    one per header entry); an array's elements are written as the Python scalars of ``tolist``
    (the same text as its numpy scalars)."""
    cols = [c.tolist() if isinstance(c, np.ndarray) else c for c in columns]
    if len(cols) != len(header) or len(set(map(len, cols))) > 1:
        raise ValueError("write_columns: one column per header entry, all of one length")
    if not cols or not len(cols[0]):
        _write(path, header, None, [])
    else:
        _write(path, header, cols)


def _write(path: Path, header: Sequence[str], columns: list | None, cells=None) -> None:
    body: str | None = None
    if columns is not None:
        cols = [_column(c) for c in columns]
        cells = zip(*[c for c, _ in cols])
        text = "\0".join("\0".join(c) for c, may in cols if may)
        if len(cols) > 1 and not any(ch in text for ch in _QUOTED):
            body = "\n".join(map(",".join, cells)) + "\n"
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(header)
        if body is None:
            w.writerows(cells)
        else:
            fh.write(body)
