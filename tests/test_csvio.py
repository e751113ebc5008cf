"""The column-wise CSV writer against formatting every cell with ``fmt`` and writing with csv."""

from __future__ import annotations

import csv
import io

import numpy as np
import pytest

from robotraffic.report.csvio import fmt, write_csv


def reference(header, rows) -> bytes:
    """The writer as it was: every cell through fmt, then the csv module."""
    buf = io.StringIO(newline="")
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows([fmt(v) for v in r] for r in rows)
    return buf.getvalue().encode("utf-8")


SPECIAL = [0.0, -0.0, np.nan, -np.nan, np.inf, -np.inf, 1e-320, 5e-324, 1.7976931348623157e308, 0.1, 1 / 3,
           123456789.12345, -2.5e-7, 1e16, 123456789012.0]


def random_column(rng, kind, n):
    if kind == "float":
        v = rng.choice([rng.normal() * 10.0 ** rng.integers(-12, 14), *SPECIAL], size=n).tolist() if n else []
        return [float(x) for x in v]
    if kind == "np.float64":
        return list(np.array(random_column(rng, "float", n)))  # numpy scalars
    if kind == "np.float32":
        with np.errstate(over="ignore"):
            return list(np.array(random_column(rng, "float", n), dtype=np.float32))
    if kind == "int":
        return [int(x) for x in rng.integers(-10**12, 10**12, n)]
    if kind == "np.int64":
        return list(rng.integers(-10**12, 10**12, n))
    if kind == "np.int32":
        return list(rng.integers(-1000, 1000, n).astype(np.int32))
    if kind == "bool":
        return [bool(x) for x in rng.integers(0, 2, n)]
    if kind == "np.bool_":
        return list(rng.integers(0, 2, n).astype(bool))
    if kind == "str":
        pool = ["a", "b c", "x,y", 'q"uote', "line\nbreak", "", "r\rr", " lead", "ü"]
        return [pool[i] for i in rng.integers(0, len(pool), n)]
    if kind == "mixed":  # None, floats, ints, strings and bools in one column
        pool = [None, 1.5, -0.0, np.nan, 3, np.int64(4), "s", True, np.float64(2.25), np.bool_(False)]
        return [pool[i] for i in rng.integers(0, len(pool), n)]
    raise ValueError(kind)


KINDS = ["float", "np.float64", "np.float32", "int", "np.int64", "np.int32", "bool", "np.bool_", "str", "mixed"]


@pytest.mark.parametrize("seed", range(30))
def test_same_bytes_as_cell_by_cell(tmp_path, seed):
    rng = np.random.default_rng(seed)
    n = int(rng.choice([0, 1, 2, 7, 200]))
    kinds = [KINDS[i] for i in rng.integers(0, len(KINDS), int(rng.integers(1, 8)))]
    cols = [random_column(rng, k, n) for k in kinds]
    header = [f"c{i}" for i in range(len(cols))]
    rows = list(zip(*cols)) if n else []
    f = tmp_path / "t.csv"
    write_csv(f, header, iter(rows))  # a generator, as most callers pass
    assert f.read_bytes() == reference(header, rows)


def test_single_empty_cell_rows_and_ragged_rows(tmp_path):
    """A row of one empty cell is quoted by csv (""); ragged rows are written as given."""
    f = tmp_path / "t.csv"
    for rows in ([(None,), (np.nan,), ("",)], [(1.0, 2), (3.0,), ("a", "b", None)]):
        write_csv(f, ["h"], rows)
        assert f.read_bytes() == reference(["h"], rows)


@pytest.mark.parametrize("seed", range(10))
def test_columns_same_bytes_as_rows(tmp_path, seed):
    """write_columns of arrays and lists = write_csv of the row tuples (numpy scalars)."""
    from robotraffic.report.csvio import write_columns

    rng = np.random.default_rng(seed)
    n = int(rng.choice([1, 3, 100]))
    with np.errstate(over="ignore"):
        cols = [np.array(random_column(rng, "float", n)), np.array(random_column(rng, "float", n), dtype=np.float32),
                rng.integers(-5, 5, n), rng.integers(0, 2, n).astype(bool), random_column(rng, "str", n),
                random_column(rng, "mixed", n)]
    header = [f"c{i}" for i in range(len(cols))]
    rows = list(zip(*cols))  # numpy scalars from the arrays
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    write_columns(a, header, cols)
    write_csv(b, header, rows)
    assert a.read_bytes() == b.read_bytes() == reference(header, rows)
    with pytest.raises(ValueError):
        write_columns(a, header, cols[:-1])
