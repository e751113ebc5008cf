"""Fleet-size studies, served tasks apart from empty trips, and replications that froze."""

import math

import pandas as pd
import pytest
import yaml
from scipy import stats

from conftest import SCENARIOS
from robotraffic.cli import main
from robotraffic.scenario import parse_scenario
from robotraffic.sim import simulate
from test_sim import RING

PAPER = SCENARIOS / "paper-four-docks.yaml"
WARMUP = 200.0
FLEET_COLUMNS = ["robots", "replications", "tasks_per_hour", "ci_low", "ci_high", "mean_trip_time", "mean_wait",
                 "gridlocks", "halted_runs", "served_share"]
META_COLUMNS = ["replication", "end_time", "halted", "halt_reason", "gridlock_time", "trips_completed",
                "tasks_served", "deadlocks_resolved", "stuck_robots"]


def fleet_doc(robots=2):
    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"mode": "fleet", "duration": 1500, "warmup": WARMUP, "arrival_rate": 0.05,
                       "fleet": {"robots": robots}, "dwell": 5}
    return d


def write(tmp_path, document, name):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(document))
    return p


def served_per_hour(robots, replications):
    """Loaded trips delivered after the warm-up (arrived then, whenever they started) per hour after it,
    straight from the simulation's records."""
    out = []
    for res in simulate(parse_scenario(fleet_doc(robots)), replications=replications):
        served = [t for t in res.trips if t.kind == "loaded" and t.arrive is not None and t.arrive >= WARMUP]
        out.append(3600.0 * len(served) / (res.end_time - WARMUP))
    return out


def test_fleet_size_end_to_end(tmp_path, capsys):
    f = write(tmp_path, fleet_doc(), "fleet.yaml")
    out = tmp_path / "fs"
    code = main(["fleet-size", str(f), "--robots", "4,1,2", "--replications", "2", "--out", str(out)])
    cap = capsys.readouterr()
    assert code == 0, cap.err
    lines = (out / "fleet_size.csv").read_text().splitlines()
    assert lines[0] == ",".join(FLEET_COLUMNS)
    table = pd.read_csv(out / "fleet_size.csv")
    assert list(table["robots"]) == [1, 2, 4] and list(table["replications"]) == [2, 2, 2]
    t975 = stats.t.ppf(0.975, 1)
    for row in table.itertuples():
        per_rep = served_per_hour(row.robots, 2)
        mean = sum(per_rep) / 2
        half = t975 * abs(per_rep[0] - per_rep[1]) / math.sqrt(2) / math.sqrt(2)  # s = |a - b| / sqrt(2)
        assert row.tasks_per_hour == pytest.approx(mean, rel=1e-9)
        assert row.ci_low == pytest.approx(max(mean - half, 0.0), rel=1e-9, abs=1e-9)
        assert row.ci_high == pytest.approx(mean + half, rel=1e-9)
        assert row.ci_low >= 0
    assert (table["tasks_per_hour"] > 0).all()
    # the knee, by hand from the CSV: the smallest fleet within 5 % of the best
    best = table["tasks_per_hour"].max()
    knee = min(r for r, v in zip(table["robots"], table["tasks_per_hour"]) if v >= 0.95 * best)
    text = (out / "summary.md").read_text()
    assert f"**Knee: {knee} robots**" in text
    assert "clipped at 0" in text
    best_at = int(table.loc[table["tasks_per_hour"].idxmax(), "robots"])
    dropped = [r for r, v in zip(table["robots"], table["tasks_per_hour"]) if r > best_at and v < 0.8 * best]
    frozen = table[(table["gridlocks"] > 0) | (table["halted_runs"] > 0)]
    halted = table[table["halted_runs"] > 0]
    assert ("**Collapse:**" in text) == bool(dropped or len(halted))  # gridlocks cleared by hand only: not a collapse
    assert ("**Freezes cleared by hand:**" in text) == bool(not dropped and not len(halted) and len(frozen))
    png = out / "figures" / "fleet_size.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 5000
    assert "figures/fleet_size.png" in text
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # the temp folder was renamed


def test_fleet_size_needs_fleet_mode(tmp_path, capsys):
    code = main(["fleet-size", str(PAPER), "--robots", "1,2", "--out", str(tmp_path / "x")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert err == [f"robotraffic: error: {PAPER}: simulation.mode: fleet-size needs mode: fleet"]
    assert not (tmp_path / "x").exists()
    f = write(tmp_path, fleet_doc(), "fleet.yaml")
    code = main(["fleet-size", str(f), "--robots", "0,2", "--out", str(tmp_path / "x")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "--robots" in err[0] and not (tmp_path / "x").exists()


def test_sim_meta_counts_trips_and_served_tasks(tmp_path, capsys):
    f = write(tmp_path, {**fleet_doc(3), "simulation": {**fleet_doc(3)["simulation"], "replications": 2}}, "f.yaml")
    out = tmp_path / "r"
    assert main(["run", str(f), "--out", str(out), "--no-figures"]) == 0, capsys.readouterr().err
    capsys.readouterr()
    assert (out / "sim_meta.csv").read_text().splitlines()[0] == ",".join(META_COLUMNS)
    meta = pd.read_csv(out / "sim_meta.csv", keep_default_na=False)
    trips = pd.read_csv(out / "trips.csv")
    assert list(meta["replication"]) == [0, 1]
    total_served = 0
    for row in meta.itertuples():
        mine = trips[(trips["replication"] == row.replication) & trips["arrive"].notna() & (trips["depart"] >= WARMUP)]
        assert row.trips_completed == len(mine) > 0
        # served: delivered after the warm-up, whenever the task's trip started
        arrived = trips[(trips["replication"] == row.replication) & (trips["arrive"] >= WARMUP)]
        assert row.tasks_served == int((arrived["kind"] == "loaded").sum())
        assert 0 < row.tasks_served < row.trips_completed  # empty trips are not tasks
        assert row.halted == 0 and row.halt_reason == "" and row.gridlock_time == "" and row.end_time == 1500
        total_served += row.tasks_served
    assert f"| tasks served (loaded trips delivered) after warm-up | {total_served} |" in (out / "summary.md").read_text()


def test_a_halted_run_is_warned_first_in_the_summary_and_on_stderr(tmp_path, capsys):
    f = write(tmp_path, RING, "ring.yaml")
    out = tmp_path / "r"
    code = main(["run", str(f), "--out", str(out), "--no-figures"])
    err = capsys.readouterr().err
    assert code == 0
    meta = pd.read_csv(out / "sim_meta.csv", keep_default_na=False)
    assert len(meta) == 1
    m = meta.iloc[0]
    dead = pd.read_csv(out / "deadlocks.csv")
    # an unresolvable deadlock is a freeze: gridlock_time is when it closed
    assert m["halted"] == 1 and m["halt_reason"] == "deadlock"
    assert float(m["gridlock_time"]) == pytest.approx(float(dead["time"].iloc[-1]))
    assert m["stuck_robots"] >= len(dead["robots"].iloc[0].split()) >= 4
    lines = (out / "summary.md").read_text().splitlines()
    assert lines[0] == "# t" and lines[1] == ""
    first = lines[2]
    assert first.startswith("**Warning:") and "replication 0" in first and "deadlock" in first
    assert f"{m['stuck_robots']} robot(s) blocked at the end" in first
    warned = [line for line in err.splitlines() if line.startswith("robotraffic: warning: replication 0")]
    assert len(warned) == 1 and "deadlock" in warned[0] and f"{m['stuck_robots']} robot(s) blocked" in warned[0]


def test_sweep_counts_tasks_and_flags_frozen_points(tmp_path, capsys):
    f = write(tmp_path, RING, "ring.yaml")
    out = tmp_path / "s"
    assert main(["sweep", str(f), "--set", "simulation.speed=1,2", "--replications", "2", "--no-figures",
                 "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "point 0 (simulation.speed=1): 2 of 2 runs halted by a deadlock or gridlock" in err  # on stderr too, not only in summary.md
    runs = pd.read_csv(out / "sweep.csv")
    for col in ("tasks_served", "tasks_per_hour", "gridlocks", "gridlock_time"):
        assert col in runs.columns
    # every run halts on the ring's unresolvable deadlock: a freeze, so gridlock_time is when it closed
    assert (runs["halted"] == 1).all() and (runs["gridlocks"] == 1).all()
    assert ((runs["gridlock_time"] > 0) & (runs["gridlock_time"] < 5000)).all()
    summary = pd.read_csv(out / "sweep_summary.csv")
    assert list(summary["frozen_runs"]) == [2, 2]
    assert "**Warning: the traffic froze at point 0" in (out / "summary.md").read_text()
    # a fleet sweep that runs through: served tasks are the loaded trips, frozen_runs 0
    g = write(tmp_path, fleet_doc(), "fleet.yaml")
    assert main(["sweep", str(g), "--set", "simulation.fleet.robots=2", "--replications", "1", "--no-figures",
                 "--out", str(tmp_path / "g")]) == 0
    capsys.readouterr()
    row = pd.read_csv(tmp_path / "g" / "sweep.csv").iloc[0]
    assert row["tasks_per_hour"] == pytest.approx(served_per_hour(2, 1)[0], rel=1e-9)
    assert row["tasks_served"] < row["trips"]
    assert pd.read_csv(tmp_path / "g" / "sweep_summary.csv")["frozen_runs"].tolist() == [0]
    text = (tmp_path / "g" / "summary.md").read_text()
    assert "runs froze" not in text
    # 2 robots with task cycles of ≈ 40 + 40 + 5 s serve at most ≈ 2 / 85 s = 0.024 tasks/s of the 0.05
    # offered: the point is marked saturated (fewer than 90 % of the tasks that arrived were served)
    assert row["tasks_served"] < 0.6 * row["tasks_offered"]
    assert "**Warning: saturated at point 0" in text
