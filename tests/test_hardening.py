"""Hardening: fuzzed scenario files, interrupted runs, budgets, invariants under load."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import SCENARIOS

from robotraffic.cli import main
from robotraffic.generators import grid_document
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.sim import FleetSimulation
from robotraffic.sim.records import TRIP_COLUMNS

FUZZ = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                       HealthCheck.function_scoped_fixture])


@st.composite
def valid_docs(draw):
    n = draw(st.integers(3, 7))
    ids = draw(st.lists(st.text(alphabet="abcXYZé_-0123456789ü", min_size=1, max_size=6), min_size=n, max_size=n,
                        unique=True))
    coords = draw(st.lists(st.tuples(st.integers(-50, 50), st.integers(-50, 50)), min_size=n, max_size=n, unique=True))
    nodes = [{"id": i, "x": float(x), "y": float(y)} for i, (x, y) in zip(ids, coords)]
    nodes[0]["kind"] = nodes[-1]["kind"] = "dock"
    edges = [{"from": ids[i], "to": ids[i + 1]} for i in range(n - 1)]
    extra = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=4))
    have = {frozenset((e["from"], e["to"])) for e in edges}
    for a, b in extra:
        if a != b and frozenset((ids[a], ids[b])) not in have:
            have.add(frozenset((ids[a], ids[b])))
            e = {"from": ids[a], "to": ids[b]}
            if draw(st.booleans()):
                e["weight"] = {"forward": draw(st.floats(1, 50)), "backward": draw(st.floats(1, 50))}
            if draw(st.booleans()):
                e["lanes"] = draw(st.integers(1, 3))
            edges.append(e)
    doc = {
        "name": "fuzz", "seed": draw(st.integers(0, 2**32)),
        "network": {"nodes": nodes, "edges": edges},
        "loads": {"rule": draw(st.sampled_from(["edge-simple", "node-simple", "no-backtrack", "unrestricted"])),
                  "samples": 500},
        "simulation": {"mode": draw(st.sampled_from(["open", "fleet"])), "duration": 300.0, "arrival_rate": 0.05,
                       "fleet": {"robots": draw(st.integers(1, 4))},
                       "routing": draw(st.sampled_from(["shortest", "statistical", "shortest-unless-occupied"]))},
    }
    if draw(st.booleans()):
        doc["robot"] = {"fix": draw(st.sampled_from(["ekf", "reset"]))}
        doc["network"]["landmarks"] = [{"id": "L1", "x": 0.0, "y": 5.0}, {"id": "L2", "x": 10.0, "y": -5.0}]
    return doc


JUNK = [None, "x", -1, 0, 1e308, -1e308, float("nan"), float("inf"), [], {}, "ünï cödé", True, [1, 2, 3] * 200,
        {"deep": {"er": [None]}}, 10**30, "1e3", -0.0]


def paths(obj, prefix=()):
    yield prefix
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from paths(v, (*prefix, k))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from paths(v, (*prefix, i))


def mutate(doc, path, how, junk):
    import copy

    d = copy.deepcopy(doc)
    if not path:
        return junk
    node = d
    for p in path[:-1]:
        node = node[p]
    last = path[-1]
    if how == "delete" and isinstance(node, dict):
        del node[last]
    elif how == "unknown" and isinstance(node, dict):
        node[f"{last}_typo"] = 1
    else:
        node[last] = junk
    return d


def run_cli(tmp_path, capsys, doc, *cmd):
    f = tmp_path / "fuzz.yaml"
    f.write_text(yaml.safe_dump(doc, allow_unicode=True) if not isinstance(doc, str) else doc, encoding="utf-8")
    code = main([cmd[0], str(f), *cmd[1:], "--out", str(tmp_path / "out"), "--no-figures"])
    cap = capsys.readouterr()
    return code, cap.err, f


@pytest.mark.slow
@FUZZ
@given(doc=valid_docs())
def test_valid_generated_scenarios_run_loads_and_a_short_run(tmp_path_factory, capsys, doc):
    """40 generated scenarios (about 100 s on the 2-core machine: `make test-slow`); 8 in the quick suite."""
    _valid_scenario_runs(tmp_path_factory, capsys, doc)


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                 HealthCheck.function_scoped_fixture])
@given(doc=valid_docs())
def test_valid_generated_scenarios_run_loads_and_a_short_run_quick(tmp_path_factory, capsys, doc):
    _valid_scenario_runs(tmp_path_factory, capsys, doc)


def _valid_scenario_runs(tmp_path_factory, capsys, doc):
    tmp = tmp_path_factory.mktemp("v")
    code, err, _ = run_cli(tmp, capsys, doc, "loads")
    assert code == 0, err
    code, err, _ = run_cli(tmp, capsys, doc, "run")
    assert code == 0, err
    out = tmp / "out"
    trips = (out / "trips.csv").read_text().splitlines()
    assert trips[0] == ",".join(TRIP_COLUMNS)
    ids = {n["id"] for n in doc["network"]["nodes"]}
    for line in trips[1:]:  # every trip: known places, arrival after departure when it arrived
        row = line.split(",")
        assert row[4] in ids and row[5] in ids and set(row[11].split()) <= ids
        assert row[7] == "" or float(row[7]) >= float(row[6])
    meta = (out / "sim_meta.csv").read_text().splitlines()
    reps = doc.get("simulation", {}).get("replications", 1)
    assert len(meta) == 1 + reps  # how every replication ended is written down
    for line in meta[1:]:  # a halted replication names why; a healthy one has no reason
        row = line.split(",")
        assert (row[2] == "1") == (row[3] in ("deadlock", "gridlock"))


@FUZZ
@given(doc=valid_docs(), data=st.data())
def test_mutated_scenarios_fail_cleanly_or_run(tmp_path_factory, capsys, doc, data):
    tmp = tmp_path_factory.mktemp("m")
    all_paths = list(paths(doc))
    path = data.draw(st.sampled_from(all_paths))
    how = data.draw(st.sampled_from(["replace", "delete", "unknown"]))
    junk = data.draw(st.sampled_from(JUNK))
    bad = mutate(doc, path, how, junk)
    code, err, f = run_cli(tmp, capsys, bad, "loads")
    assert code in (0, 2), err
    assert "Traceback" not in err and "internal error" not in err
    if code == 2:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"robotraffic: error: {f}: "), err
        assert not (tmp / "out").exists()


@pytest.mark.parametrize("text", ["\x00\x01\x02", "a: [", "- - - -", "{{{", "'unterminated", "!!python/object:os.system x",
                                  "&a [*a]", "network: !!binary aGVsbG8="])
def test_hostile_files_fail_cleanly(tmp_path, capsys, text):
    code, err, f = run_cli(tmp_path, capsys, text, "loads")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err


def long_run_file(tmp_path):
    d = yaml.safe_load((SCENARIOS / "paper-four-docks.yaml").read_text())
    d["simulation"] = {"mode": "open", "duration": 3000 * 86400.0, "arrival_rate": 0.02}  # minutes of work
    p = tmp_path / "long.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_interrupted_run_keeps_the_previous_report(tmp_path, capsys, sig):
    dest = tmp_path / "reports" / "r"
    assert main(["run", str(SCENARIOS / "paper-four-docks.yaml"), "--out", str(dest), "--no-figures"]) == 0
    capsys.readouterr()
    before = {p.name: p.read_bytes() for p in dest.iterdir() if p.is_file()}
    exe = Path(sys.executable).parent / "robotraffic"
    from helpers import INTERRUPTIBLE

    proc = subprocess.Popen([exe, "run", str(long_run_file(tmp_path)), "--out", str(dest), "--no-figures"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **INTERRUPTIBLE)
    time.sleep(4)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "interrupted" in err and "Traceback" not in err
    after = {p.name: p.read_bytes() for p in dest.iterdir() if p.is_file()}
    assert after == before
    assert [p.name for p in (tmp_path / "reports").iterdir()] == ["r"]


def test_kill_9_leaves_only_a_temporary_folder_that_the_next_run_removes(tmp_path, capsys):
    dest = tmp_path / "reports" / "r"
    exe = Path(sys.executable).parent / "robotraffic"
    f = long_run_file(tmp_path)
    proc = subprocess.Popen([exe, "run", str(f), "--out", str(dest), "--no-figures"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(4)
    proc.kill()
    proc.wait(timeout=30)
    left = list((tmp_path / "reports").iterdir()) if (tmp_path / "reports").exists() else []
    assert not dest.exists()
    assert all(p.name.startswith(".robotraffic-tmp-") for p in left)
    assert main(["run", str(SCENARIOS / "paper-two-docks.yaml"), "--out", str(dest), "--no-figures"]) == 0
    capsys.readouterr()
    assert [p.name for p in (tmp_path / "reports").iterdir()] == ["r"]


BUDGETS = [
    ({"loads": {"method": "monte-carlo", "samples": 50_000}, "limits": {"max_samples": 1000}}, "loads", "limits.max_samples=1000"),
    ({"loads": {"method": "monte-carlo", "rule": "unrestricted", "samples": 100}, "limits": {"max_steps": 2}}, "loads", "limits.max_steps=2"),
    ({"simulation": {"duration": 100000.0, "arrival_rate": 0.1}, "limits": {"max_hops": 50}}, "simulation.arrival_rate × simulation.duration",
     "limits.max_hops=50"),
    ({"localization": {"paths": [{"id": "p", "control_points": [[0, 0], [500, 0]], "speed": 1}]},
      "limits": {"max_study_steps": 1000}}, "localization", "limits.max_study_steps=1000"),
    ({"localization": {"paths": [{"id": "p", "control_points": [[0, 0], [50, 0]], "speed": 1}],
                       "map_matrix": {"samples": 1_000_000}}}, "localization", "limits.max_map_points="),
]


@pytest.mark.parametrize("extra,section,setting", BUDGETS)
def test_every_budget_names_its_setting(tmp_path, capsys, extra, section, setting):
    d = yaml.safe_load((SCENARIOS / "paper-two-docks.yaml").read_text())
    for k, v in extra.items():
        d[k] = {**d.get(k, {}), **v}
    f = tmp_path / "b.yaml"
    f.write_text(yaml.safe_dump(d))
    code = main(["run", str(f), "--out", str(tmp_path / "o"), "--no-figures"])
    err = [ln for ln in capsys.readouterr().err.strip().splitlines() if ln.strip()]
    warnings = [ln for ln in err if ln.startswith("robotraffic: warning:")]
    if setting.startswith("limits.max_hops"):  # foreseen before the run starts: refused, not warned about
        assert not warnings, err
    err = [ln for ln in err if ln not in warnings]
    assert code == 2 and len(err) == 1, err
    # a path study's budget is refused before any work, naming its own field (localization.paths.N, map_matrix.*)
    prefix = f"robotraffic: error: {f}: {section}" + ("." if section == "localization" else ": ")
    assert err[0].startswith(prefix) and setting in err[0], err
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("control", [pytest.param("hold-and-wait", marks=pytest.mark.slow), "avoid-deadlocks"])
def test_invariants_on_a_congested_warehouse(control):  # hold-and-wait (≈ 9 s) under make test-slow
    d = grid_document(6, 6, spacing=6.0, docks=[(0, 0), (0, 5), (5, 0), (5, 5), (2, 0), (3, 5)],
                      demand=[((0, 0), (5, 5), 1), ((5, 5), (0, 0), 1), ((0, 5), (5, 0), 1), ((5, 0), (0, 5), 1),
                              ((2, 0), (3, 5), 1), ((3, 5), (2, 0), 1)])
    for i, e in enumerate(d["network"]["edges"]):
        if i % 4 == 0:
            e["single_lane"] = True
    d["simulation"] = {"mode": "fleet", "duration": 4000.0, "fleet": {"robots": 24, "backlog": True}, "dwell": 2,
                       "routing": "shortest-unless-occupied", "traffic_control": control}
    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    sim = FleetSimulation(sc, net)
    sim.start()
    steps = 0
    leaving = {}  # section slot name -> node ids it leaves from
    arriving = {}  # section slot name -> node ids it leads to
    for a, slot in enumerate(sim.arc_slot):
        leaving.setdefault(slot.name, set()).add(net.node_ids[net.tail[a]])
        arriving.setdefault(slot.name, set()).add(net.node_ids[net.head[a]])
    try:
        while sim.env.peek() < 4000:
            sim.env.step()
            steps += 1
            bad = sim.check_invariants()
            assert not bad, (sim.env.now, bad)
            places = sim.robot_places()
            assert len(places) == 24, (sim.env.now, len(places))  # robot count conserved
            for rid, p in places.items():  # each robot in one place, or granted a section it has yet to enter
                # (avoid-deadlocks: a robot at the end of a section granted the crossing ahead holds its exit too)
                assert len(p) == 1 or (len(p) == 2 and (
                    p[0] in leaving.get(p[1], ()) or arriving.get(p[0], set()) & leaving.get(p[1], set())
                    or arriving.get(p[1], set()) & leaving.get(p[0], set()))), (rid, p)
    except Exception as exc:  # only hold-and-wait may end early, and only by a halt it records
        assert control == "hold-and-wait" and type(exc).__name__ == "_Halt", exc
        assert sim.result.halted and sim.result.halt_reason in ("deadlock", "gridlock")
        assert "run ended" in sim.result.deadlocks[-1].resolution
    sim._close()
    res = sim.result
    ids = [t[0] for t in res.trips]
    assert len(ids) == len(set(ids))  # each trip listed once
    started = sim._trip_no
    arrived = sum(1 for t in res.trips if t[7] is not None)
    stuck = sum(1 for t in res.trips if t[7] is None)
    assert arrived + stuck == started  # every trip arrives or is listed as under way / stuck
    assert steps > 5000
    if control == "hold-and-wait":
        assert len(res.deadlocks) > 0  # it was congested
        if res.halted:
            assert stuck > 0 and res.halt_reason in ("deadlock", "gridlock")
    else:  # inside the guarantee (every dock unlimited): no circular wait ever, the fleet keeps moving
        assert not res.deadlocks and not res.halted and res.stuck_robots == 0
        assert any(t.arrive is not None and t.arrive > 3600 for t in res.trips)
