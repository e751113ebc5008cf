"""CSV writing with the report's number format: floats as ``%.10g``, None and NaN as empty."""

from __future__ import annotations

import csv
import math
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["fmt", "write_csv"]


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


def write_csv(path: Path, header: Sequence[str], rows: Iterable[Sequence[Any]]) -> None:
    """Write ``rows`` under ``header`` with ``\\n`` line ends (byte-stable across platforms); cells as :func:`fmt`."""
    get = _BY_TYPE.get
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(header)
        w.writerows([(get(type(v)) or fmt)(v) for v in r] for r in rows)
