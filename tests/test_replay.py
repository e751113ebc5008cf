"""hops.csv and the replay (docs/replay.md), checked against the network, trips.csv and deadlocks.csv.

The checks read the CSVs and the scenario YAML only: travel times τ = length / min(speed,
speed_limit) are computed here from the scenario, not taken from the package.
"""

from __future__ import annotations

import copy
import csv
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from helpers import ONE_LINE, run_cli, write_yaml

DATA = Path(__file__).parent / "data"
EPS = 1e-6  # s: hops.csv keeps 10 significant digits (%.10g)


def hall_doc(**sim) -> dict:
    """The small hall of tests/data (18 robots, backlog), hold-and-wait, cleared by operator moves."""
    d = yaml.safe_load((DATA / "hall-small.yaml").read_text())
    d["simulation"].update({"traffic_control": "hold-and-wait", "on_gridlock": "clear", "duration": 900.0,
                            "replications": 2})
    d["simulation"].update(sim)
    return d


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def lengths(d: dict) -> dict[tuple[str, str], float]:
    """Arcs (u, x) -> length in metres (given, or Euclidean), from the scenario document alone."""
    xy = {n["id"]: (float(n["x"]), float(n["y"])) for n in d["network"]["nodes"]}
    out = {}
    for e in d["network"]["edges"]:
        a, b = e["from"], e["to"]
        out[(a, b)] = e.get("length") or math.dist(xy[a], xy[b])
        if not e.get("oneway"):
            out[(b, a)] = out[(a, b)]
    return out


def geometry(d: dict):
    """Arcs (u, x) -> travel time τ = length / min(speed, speed_limit), and node positions."""
    xy = {n["id"]: (float(n["x"]), float(n["y"])) for n in d["network"]["nodes"]}
    speed = d["simulation"].get("speed", 1.0)
    limit = {}
    for e in d["network"]["edges"]:
        limit[(e["from"], e["to"])] = limit[(e["to"], e["from"])] = e.get("speed_limit") or math.inf
    return {arc: ln / min(speed, limit[arc]) for arc, ln in lengths(d).items()}, xy


def by_robot(hops: list[dict]) -> dict[tuple[int, int], list[dict]]:
    out: dict[tuple[int, int], list[dict]] = {}
    for h in hops:
        out.setdefault((int(h["replication"]), int(h["robot"])), []).append(h)
    return out


def t_end(h: dict) -> float:
    return math.inf if h["t_end"] == "" else float(h["t_end"])


def operator_moves(deadlocks: list[dict]) -> set[tuple[int, float, int, str]]:
    """(replication, time, robot, to node) of every operator move deadlocks.csv reports."""
    out = set()
    for d in deadlocks:
        m = re.search(r"cleared: robot (\d+) moved by the operator from \S+ to (\S+)", d["resolution"])
        if m:
            out.add((int(d["replication"]), round(float(d["time"]), 6), int(m.group(1)), m.group(2)))
    return out


@pytest.fixture(scope="module")
def hall_report(tmp_path_factory):
    """The hall with ``simulation.record: hops`` (no --replay), and its document."""
    tmp = tmp_path_factory.mktemp("hall")
    d = hall_doc(record="hops")
    from robotraffic.cli import main

    assert main(["run", str(write_yaml(tmp, d)), "--out", str(tmp / "rep"), "--no-figures"]) == 0
    return tmp / "rep", d


def test_record_hops_writes_hops_csv_but_no_replay(hall_report):
    rep, _ = hall_report
    assert (rep / "hops.csv").is_file()
    assert not (rep / "replay.html").exists()
    header = (rep / "hops.csv").read_text().splitlines()[0]
    assert header == "replication,robot,trip,from,to,t_start,t_end"
    assert "## Replay" in (rep / "summary.md").read_text()


def test_hops_are_contiguous_along_sections_and_drive_at_speed(hall_report):
    """Every robot's hops chain in space and time; a driven hop runs along a section of the
    network and takes at least τ; an operator move (t_start == t_end, not a section) is one
    that deadlocks.csv reports; a trip without waits drives every hop in exactly τ."""
    rep, d = hall_report
    tau, _ = geometry(d)
    hops = read_csv(rep / "hops.csv")
    moves = operator_moves(read_csv(rep / "deadlocks.csv"))
    assert moves, "the scenario is meant to need operator moves"
    crossing_time = d["simulation"]["crossing_time"]
    kinds = {n["id"]: n.get("kind", "crossing") for n in d["network"]["nodes"]}
    jumps = set()
    for (r, robot), hs in by_robot(hops).items():
        for a, b in zip(hs, hs[1:]):
            assert a["to"] == b["from"], (r, robot, a, b)  # contiguous in space
            assert t_end(a) <= float(b["t_start"]) + EPS, (a, b)  # and in time
            if kinds[a["to"]] == "crossing" and a["t_start"] != a["t_end"] and b["t_start"] != b["t_end"]:
                assert float(b["t_start"]) - t_end(a) >= crossing_time - EPS  # the passage of the crossing
        for h in hs[:-1]:
            assert h["t_end"] != ""  # only the last hop may be under way at the end
        for h in hs:
            t0, t1 = float(h["t_start"]), t_end(h)
            if t0 == t1:  # an operator move
                jumps.add((r, round(t0, 6), robot, h["to"]))
                continue
            assert (h["from"], h["to"]) in tau, h  # along a section, in a direction it may be driven
            assert t1 - t0 >= tau[(h["from"], h["to"])] - EPS or h["t_end"] == ""
    assert jumps == moves


def test_trips_without_waits_drive_each_hop_in_exactly_tau(hall_report):
    rep, d = hall_report
    tau, _ = geometry(d)
    length_of = lengths(d)
    trips = {(int(t["replication"]), int(t["trip"])): t for t in read_csv(rep / "trips.csv")}
    per_trip: dict[tuple[int, int], list[dict]] = {}
    for h in read_csv(rep / "hops.csv"):
        per_trip.setdefault((int(h["replication"]), int(h["trip"])), []).append(h)
    exact = 0
    for key, hs in per_trip.items():
        trip = trips[key]
        driven = [h for h in hs if h["t_start"] != h["t_end"]]
        if trip["arrive"] and not any(h["t_start"] == h["t_end"] for h in hs):  # no operator move
            path = trip["path"].split()
            assert [h["from"] for h in hs] + [hs[-1]["to"]] == path  # the same way as trips.csv says
            assert float(hs[0]["t_start"]) >= float(trip["depart"]) - EPS
            assert t_end(hs[-1]) <= float(trip["arrive"]) + EPS
            length = sum(length_of[(h["from"], h["to"])] for h in hs)
            assert math.isclose(length, float(trip["length"]), rel_tol=1e-9)
        if float(trip["wait"]) == 0.0:
            for h in driven:
                if h["t_end"]:
                    assert abs(float(h["t_end"]) - float(h["t_start"]) - tau[(h["from"], h["to"])]) < EPS, h
                    exact += 1
    assert exact > 0


def test_a_lone_robot_never_waits_so_every_hop_takes_tau_and_every_crossing_its_passage(tmp_path, capsys):
    """One robot: nobody to wait for, so t_end − t_start = τ for every hop and a robot leaves a
    crossing exactly ``crossing_time`` after entering it (the passage is no part of a hop)."""
    d = hall_doc(duration=1500.0, replications=1, record=["hops"], fleet={"robots": 1, "backlog": True},
                 crossing_time=2.5)
    assert run_cli(capsys, "run", write_yaml(tmp_path, d), "--out", tmp_path / "r", "--no-figures")[0] == 0
    tau, _ = geometry(d)
    kinds = {n["id"]: n.get("kind", "crossing") for n in d["network"]["nodes"]}
    hops = read_csv(tmp_path / "r" / "hops.csv")
    assert len(hops) > 50 and {h["robot"] for h in hops} == {"1"}
    for h in hops:
        if h["t_end"]:
            assert abs(float(h["t_end"]) - float(h["t_start"]) - tau[(h["from"], h["to"])]) < EPS, h
    gaps = [float(b["t_start"]) - float(a["t_end"]) for a, b in zip(hops, hops[1:]) if kinds[a["to"]] == "crossing"]
    assert gaps and max(abs(g - 2.5) for g in gaps) < EPS


def test_recording_does_not_change_the_simulation(tmp_path, capsys):
    d = hall_doc(replications=1)
    plain = write_yaml(tmp_path, d, "plain.yaml")
    d2 = copy.deepcopy(d)
    d2["simulation"]["record"] = ["hops"]
    rec = write_yaml(tmp_path, d2, "rec.yaml")
    assert run_cli(capsys, "run", plain, "--out", tmp_path / "a", "--no-figures")[0] == 0
    assert run_cli(capsys, "run", rec, "--out", tmp_path / "b", "--no-figures")[0] == 0
    assert not (tmp_path / "a" / "hops.csv").exists()  # an ordinary run writes no hops
    assert "## Replay" not in (tmp_path / "a" / "summary.md").read_text()
    for name in ("trips.csv", "deadlocks.csv", "occupancy.csv"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name


def test_an_ordinary_simulation_keeps_no_hop_records():
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import parse_scenario
    from robotraffic.sim import simulate

    sc = parse_scenario(hall_doc(replications=1, duration=200.0))
    res = simulate(sc, RoadNetwork(sc))[0]
    assert res.hop_records is None and res.hops > 0


def test_same_seed_same_hops_and_replay_bytes(tmp_path, capsys):
    d = hall_doc(duration=400.0)
    p = write_yaml(tmp_path, d)
    for out, workers in (("a", "1"), ("b", "2")):  # replications in two processes: the same bytes
        assert run_cli(capsys, "run", p, "--replay", "--no-figures", "--workers", workers, "--out", tmp_path / out)[0] == 0
    for name in ("hops.csv", "replay.html"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    assert not (tmp_path / "a" / "figures" / "replay.gif").exists()  # --no-figures: no GIF


@pytest.mark.parametrize("value, words", [(["hop"], "unknown record 'hop'"), ([3], "unknown record 3"),
                                          ({"hops": 1}, "Input should be a valid list")])
def test_unknown_record_values_are_one_line_errors(tmp_path, capsys, value, words):
    d = hall_doc(record=value)
    code, out, err = run_cli(capsys, "run", write_yaml(tmp_path, d), "--out", tmp_path / "r")
    assert code == 2 and ONE_LINE.match(err), err
    assert "simulation.record" in err and words in err
    assert not (tmp_path / "r").exists()


def test_replay_html_is_self_contained_and_embeds_every_hop(tmp_path, capsys):
    d = hall_doc(duration=400.0)
    p = write_yaml(tmp_path, d)
    assert run_cli(capsys, "run", p, "--replay", "--out", tmp_path / "r")[0] == 0
    html = (tmp_path / "r" / "replay.html").read_text()
    assert not re.search(r"(src|href)\s*=\s*[\"']?(https?:|//)", html)  # nothing loaded from the network
    assert "<link" not in html and "fetch(" not in html and "XMLHttpRequest" not in html
    data = json.loads(re.search(r'<script id="replay-data" type="application/json">(.*?)</script>', html, re.S)
                      .group(1).replace("<\\/", "</"))
    hops = read_csv(tmp_path / "r" / "hops.csv")
    assert data["hops_shown"] == data["hops_total"] == len(hops) and data["left_out"] == ""
    embedded = sorted((r["replication"], b["id"], h[0], h[1], h[2]) for r in data["replications"]
                      for b in r["robots"] for h in b["hops"])
    ids = [n["id"] for n in data["nodes"]]
    from_csv = sorted((int(h["replication"]), int(h["robot"]), ids.index(h["from"]), ids.index(h["to"]),
                       round(float(h["t_start"]), 4)) for h in hops)
    assert embedded == from_csv
    summary = (tmp_path / "r" / "summary.md").read_text()
    assert "(replay.html)" in summary and "![Replay](figures/replay.gif)" in summary
    assert "Left out: nothing" in summary
    from PIL import Image

    gif = Image.open(tmp_path / "r" / "figures" / "replay.gif")
    assert 2 <= gif.n_frames <= 120 and gif.size[0] <= 800


def test_long_runs_are_sampled_to_a_common_time_and_say_so():
    """With a hop budget smaller than the run, every replication is cut at the same time T:
    exactly the ``budget`` earliest hops are kept and the page says what was left out."""
    from robotraffic.network import RoadNetwork
    from robotraffic.report.replay import replay_data
    from robotraffic.scenario import parse_scenario
    from robotraffic.sim import simulate

    sc = parse_scenario(hall_doc(duration=600.0, record=["hops"]))
    net = RoadNetwork(sc)
    results = simulate(sc, net)
    all_starts = sorted(h.t_start for r in results for h in r.hop_records)
    budget = len(all_starts) // 3
    data = replay_data(sc, net, results, budget=budget)
    cut = all_starts[budget]
    kept = [h for r in data["replications"] for b in r["robots"] for h in b["hops"]]
    assert len(kept) == sum(1 for t in all_starts if t < cut) <= budget
    assert all(h[2] < cut for h in kept)
    assert all(r["end"] <= cut + 1e-9 for r in data["replications"])
    assert all(ev[0] <= cut for r in data["replications"] for ev in r["events"])
    assert f"t = 0 to {cut:.1f} s" in data["left_out"] and f"{len(kept):,} of {len(all_starts):,}" in data["left_out"]


def interpolate(hops: list[dict], tau: dict, xy: dict, t: float) -> tuple[float, float] | None:
    """Where a fleet robot is at time t, from its hops alone (docs/replay.md), written apart from the package."""
    before = [h for h in hops if float(h["t_start"]) <= t]
    if not before:
        return xy[hops[0]["from"]] if hops else None
    h = before[-1]
    t0, t1 = float(h["t_start"]), t_end(h)
    if t < t1:
        f = min(1.0, (t - t0) / tau[(h["from"], h["to"])])
        (x0, y0), (x1, y1) = xy[h["from"]], xy[h["to"]]
        return x0 + f * (x1 - x0), y0 + f * (y1 - y0)
    return xy[h["to"]]


def test_python_positions_match_an_independent_interpolation(hall_report):
    """The positions the GIF draws (report.replay.positions_at) against :func:`interpolate`."""
    rep, d = hall_report
    from robotraffic.network import RoadNetwork
    from robotraffic.report.replay import positions_at, replay_data
    from robotraffic.scenario import parse_scenario
    from robotraffic.sim import simulate

    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    data = replay_data(sc, net, simulate(sc, net))
    tau, xy = geometry(d)
    groups = by_robot(read_csv(rep / "hops.csv"))
    travel = {(u, x): t for u, x, t in data["travel"]}
    rng = np.random.default_rng(5)
    for k, r in enumerate(data["replications"]):
        for t in rng.uniform(0, r["end"], 25):
            got = positions_at(net, travel, r["robots"], float(t))
            want = {robot: interpolate(hs, tau, xy, float(t)) for (rr, robot), hs in groups.items() if rr == k}
            assert got.keys() == want.keys()
            for robot, p in got.items():
                assert math.dist(p, want[robot]) < 1e-3, (t, robot, p, want[robot])


def open_doc(**sim) -> dict:
    """The paper's four docks in open mode: robots appear at their origin and leave at their destination."""
    from conftest import SCENARIOS

    d = yaml.safe_load((SCENARIOS / "paper-four-docks.yaml").read_text())
    d["simulation"].update({"duration": 1200.0, "arrival_rate": 0.08, "record": ["hops"]})
    d["simulation"].update(sim)
    return d


def expected_open(rep: Path, d: dict, replication: int, t: float) -> dict[str, tuple[float, float]]:
    """Open mode: a robot is there from its trip's departure to its arrival (trips.csv), at its
    origin until its first hop, then as :func:`interpolate` says."""
    tau, xy = geometry(d)
    groups = by_robot(read_csv(rep / "hops.csv"))
    out = {}
    for trip in read_csv(rep / "trips.csv"):
        if int(trip["replication"]) != replication:
            continue
        arrive = float(trip["arrive"]) if trip["arrive"] else math.inf
        if float(trip["depart"]) <= t < arrive:
            hs = groups.get((replication, int(trip["robot"])), [])
            out[trip["robot"]] = interpolate(hs, tau, xy, t) if hs and float(hs[0]["t_start"]) <= t else xy[trip["origin"]]
    return out


def test_open_mode_positions_follow_the_trips(tmp_path, capsys):
    d = open_doc()
    assert run_cli(capsys, "run", write_yaml(tmp_path, d), "--out", tmp_path / "r", "--no-figures")[0] == 0
    from robotraffic.network import RoadNetwork
    from robotraffic.report.replay import positions_at, replay_data
    from robotraffic.scenario import parse_scenario
    from robotraffic.sim import simulate

    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    data = replay_data(sc, net, simulate(sc, net))
    travel = {(u, x): t for u, x, t in data["travel"]}
    robots = data["replications"][0]["robots"]
    seen = 0
    for t in np.linspace(0, 1200, 241):
        got = {str(k): v for k, v in positions_at(net, travel, robots, float(t)).items()}
        want = expected_open(tmp_path / "r", d, 0, float(t))
        assert got.keys() == want.keys(), t
        for robot, p in got.items():
            assert math.dist(p, want[robot]) < 1e-3, (t, robot, p, want[robot])
        seen += len(got)
    assert seen > 100


def test_robots_are_coloured_by_the_trip_they_are_on_per_trips_csv(hall_report):
    """Loaded while on a loaded trip, at a stop (IDLE) between trips, from trips.csv alone (times
    within 2 s of a trip's start or end are skipped: crossing passage and dispatch sit there)."""
    rep, d = hall_report
    from robotraffic.network import RoadNetwork
    from robotraffic.report.replay import IDLE, positions_at, replay_data
    from robotraffic.scenario import parse_scenario
    from robotraffic.sim import simulate

    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    data = replay_data(sc, net, simulate(sc, net))
    travel = {(u, x): t for u, x, t in data["travel"]}
    trips = read_csv(rep / "trips.csv")
    rng = np.random.default_rng(11)
    seen = {"loaded": 0, "idle": 0}
    for k, r in enumerate(data["replications"]):
        mine = [t for t in trips if int(t["replication"]) == k]
        for t in rng.uniform(0, r["end"], 40):
            kinds: dict = {}
            positions_at(net, travel, r["robots"], float(t), kinds=kinds)
            for robot, code in kinds.items():
                own = [(float(x["depart"]), float(x["arrive"]) if x["arrive"] else math.inf, x["kind"])
                       for x in mine if int(x["robot"]) == robot]
                if any(abs(t - a) < 2 or abs(t - b) < 2 for a, b, _ in own):
                    continue
                on = [kind for a, b, kind in own if a <= t < b]
                if on == ["loaded"]:
                    assert code == 2, (k, t, robot, code)
                    seen["loaded"] += 1
                elif not on:
                    assert code == IDLE, (k, t, robot, code)
                    seen["idle"] += 1
    assert seen["loaded"] > 20 and seen["idle"] > 5, seen


def test_replay_gif_draws_the_one_way_arrows(tmp_path, monkeypatch):
    """The GIF's map has the maps' one-way arrowheads (the hall has two one-way aisles): its first frame
    differs from the same GIF drawn without them, and only a little (the arrowheads, not the robots)."""
    from PIL import Image

    import robotraffic.report.figures as figures
    from robotraffic.network import RoadNetwork
    from robotraffic.report.replay import replay_data, replay_gif
    from robotraffic.scenario import parse_scenario
    from robotraffic.sim import simulate

    sc = parse_scenario(hall_doc(duration=120.0, record=["hops"], replications=1))
    net = RoadNetwork(sc)
    assert sum(s.oneway for s in net.sections) == 2
    data = replay_data(sc, net, simulate(sc, net))
    replay_gif(tmp_path / "with.gif", sc, net, data, frames=3)
    calls = []
    monkeypatch.setattr(figures, "oneway_arrows", lambda ax, n, **kw: calls.append(n))
    replay_gif(tmp_path / "without.gif", sc, net, data, frames=3)
    assert calls == [net]
    a, b = (np.asarray(Image.open(tmp_path / f).convert("RGB"), dtype=int) for f in ("with.gif", "without.gif"))
    changed = np.any(a != b, axis=2)
    assert 20 <= changed.sum() <= 0.01 * changed.size, changed.sum()
