"""Throughput counts what was delivered after the warm-up, so a saturated network shows its capacity.

Found by a stranger: at 1 trip/s on a small layout `run` reported 10.8 trips/h and a sweep called it a
"collapse", while trips.csv showed ≈ 338 trips/h reaching their destinations — the origins' queues serve
the warm-up's trips first, so almost none of the trips that appeared after it completed. The oracle here is
queueing theory: one section of D = 10 s fed by a dock is a single FIFO server; past ρ = 1 it is never idle,
so it delivers 1/D = 360 trips/h exactly (deterministic service: ±1 trip in the window); below ρ = 1 it
delivers what arrives, 3600 λ (Poisson: ±4 σ of the count).
"""

from __future__ import annotations

import math
import re

from helpers import doc, run_cli, write_yaml
from robotraffic.sweep import run_point

ONE_SECTION = doc([("s", 0, 0, "dock"), ("t", 10, 0, "dock")], [{"from": "s", "to": "t"}],
                  demand=[{"from": "s", "to": "t"}])
D = 10.0  # 10 m at 1 m/s: the section's service time


def _open(rate: float, duration: float, warmup: float = 300.0) -> dict:
    d = dict(ONE_SECTION)
    d["simulation"] = {"mode": "open", "arrival_rate": rate, "duration": duration, "warmup": warmup,
                       "replications": 1}
    d["seed"] = 3
    return d


def test_a_saturated_section_delivers_its_capacity():
    duration, warmup = 2000.0, 300.0
    row = run_point(_open(0.3, duration, warmup), 0)  # ρ = 3: 600 arrivals, never halted (max_waiting 2000)
    window = duration - warmup
    assert abs(row["throughput_per_hour"] - 3600 / D) <= 3600 * 1.0 / window + 1e-9, row["throughput_per_hour"]
    assert row["tasks_served"] == round(row["throughput_per_hour"] * window / 3600)
    assert row["tasks_per_hour"] == row["throughput_per_hour"]
    # the trips that appeared after the warm-up and completed (the old count) are fewer by the warm-up's
    # backlog, served first: 0.3 × 300 − 300 / D = 60 trips (Poisson σ ≈ sqrt(90) ≈ 9.5; 3 σ below: 31)
    assert row["trips"] < row["tasks_served"] - 31, (row["trips"], row["tasks_served"])


def test_below_saturation_the_section_delivers_what_arrives():
    rate, duration, warmup = 0.05, 40_300.0, 300.0  # ρ = 0.5; 2,000 arrivals expected in the window
    row = run_point(_open(rate, duration, warmup), 0)
    n = rate * (duration - warmup)
    got = row["throughput_per_hour"] * (duration - warmup) / 3600
    assert abs(got - n) < 4 * math.sqrt(n), (got, n)  # Poisson count: σ = sqrt(n) ≈ 45 trips
    assert abs(row["trips"] - got) <= 3  # steady state: the two counts differ only by the trips at the ends


def test_run_summary_and_saturation_line_count_deliveries(tmp_path, capsys):
    f = write_yaml(tmp_path, _open(0.3, 2000.0))
    code, out, err = run_cli(capsys, "run", f, "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    text = (tmp_path / "r" / "summary.md").read_text()
    thr = float(re.search(r"\| throughput \(trips delivered per hour after the warm-up\) \| ([0-9.]+) trips/h \|",
                          text).group(1))
    assert abs(thr - 3600 / D) <= 3600 / 1700 + 0.05
    # the saturation sentence: offered after the warm-up, delivered in that time, and the share
    m = re.search(r"(\d+) trips offered after the warm-up, (\d+) delivered in that time \((\d+) %\)", err)
    assert m, err
    offered, delivered = int(m.group(1)), int(m.group(2))
    assert abs(delivered - 1700 / D) <= 1
    assert abs(offered - 0.3 * 1700) < 4 * math.sqrt(0.3 * 1700)
    assert f"trips completed in all, {delivered} delivered after the warm-up (" in out


def test_an_out_folder_that_cannot_be_written_is_refused_before_any_work(tmp_path, capsys):
    f = write_yaml(tmp_path, _open(0.05, 100_000.0))  # a long run: refused at once, or the test would be slow
    code, out, err = run_cli(capsys, "run", f, "--out", "/proc/robotraffic-report")
    assert code == 2
    assert err.strip().count("\n") == 0 and "--out: cannot create a report folder in /proc" in err, err
    (tmp_path / "afile").write_text("x")
    code, out, err = run_cli(capsys, "run", f, "--out", tmp_path / "afile" / "out")
    assert code == 2
    assert f"--out: {tmp_path / 'afile'} is a file, not a folder" in err, err


def test_a_sweep_marks_saturation_by_deliveries_as_run_does():
    """The sweep's saturated mark and share use `run`'s count: delivered after the warm-up over offered after
    it (a stranger's sweep said 91 % unfinished where run said 15 % delivered, two bases mixed). Past ρ = 1
    the section delivers 1700 / D = 170 trips of ≈ 0.3 × 1700 = 510 offered: a third (±4 σ of the offered
    Poisson count); at ρ = 0.5 it delivers what arrives."""
    from robotraffic.report.sweep_report import point_saturation, saturated_points
    from robotraffic.scenario import parse_scenario
    from robotraffic.sweep import sweep

    sc = parse_scenario(_open(0.05, 2000.0))
    res = sweep(sc, {"simulation.arrival_rate": [0.05, 0.3]}, replications=1)
    sat = point_saturation(res, sc)
    low, high = sat[0], sat[1]
    assert low[1] == "" and low[0] > 0.85
    n = 0.3 * 1700
    assert high[1].startswith("simulation") and abs(high[0] - 170 / n) < 170 / (n - 4 * math.sqrt(n)) - 170 / n
    line = saturated_points(res, sc)[0]
    assert f"delivered {100 * high[0]:.0f} % of the trips offered after the warm-up" in line, line
