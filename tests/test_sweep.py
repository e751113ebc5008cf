"""Sweeps: executor independence, failures, intervals, MSER-5, a real Dask scheduler."""

import math
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import SCENARIOS
from helpers import INTERRUPTIBLE, doc
from robotraffic.cli import main
from robotraffic.scenario import load_scenario, parse_scenario
from robotraffic.sweep import mser5, sweep, t_interval

PAPER = SCENARIOS / "paper-four-docks.yaml"
ARGS = ["--set", "simulation.arrival_rate=0.01,0.03", "--set", "simulation.fleet.robots=2,4",
        "--replications", "3", "--no-figures"]


def fleet_file(tmp_path):
    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"mode": "fleet", "duration": 1200, "fleet": {"robots": 2}, "dwell": 5}
    p = tmp_path / "fleet.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


def test_sweep_csv_is_identical_for_1_and_2_workers_and_dask(tmp_path, capsys):
    f = fleet_file(tmp_path)
    for name, extra in (("w1", []), ("w2", ["--workers", "2"]), ("dask", ["--executor", "dask", "--workers", "2"])):
        assert main(["sweep", str(f), *ARGS, *extra, "--out", str(tmp_path / name)]) == 0, capsys.readouterr().err
    ref = (tmp_path / "w1" / "sweep.csv").read_bytes()
    assert ref.count(b"\n") == 1 + 4 * 3
    for name in ("w2", "dask"):
        assert (tmp_path / name / "sweep.csv").read_bytes() == ref
        assert (tmp_path / name / "sweep_summary.csv").read_bytes() == (tmp_path / "w1" / "sweep_summary.csv").read_bytes()
    capsys.readouterr()


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_sweep_through_a_real_dask_scheduler_and_worker(tmp_path, capsys):
    dask = Path(sys.executable).parent / "dask"
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    env = {**os.environ, "DASK_DISTRIBUTED__WORKER__DAEMON": "False"}
    sched = subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    worker = None
    try:
        deadline = time.time() + 60
        while time.time() < deadline:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                time.sleep(0.3)
        worker = subprocess.Popen([dask, "worker", addr, "--nthreads", "1", "--nworkers", "1", "--no-dashboard"],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
        f = fleet_file(tmp_path)
        assert main(["sweep", str(f), *ARGS, "--executor", "dask", "--scheduler", addr, "--out", str(tmp_path / "d")]) == 0
        assert main(["sweep", str(f), *ARGS, "--out", str(tmp_path / "l")]) == 0
        assert (tmp_path / "d" / "sweep.csv").read_bytes() == (tmp_path / "l" / "sweep.csv").read_bytes()
    finally:
        for p in (worker, sched):
            if p is not None:
                p.terminate()
                try:
                    p.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    p.kill()
    capsys.readouterr()


def test_a_failing_run_does_not_sink_the_sweep(tmp_path, capsys, monkeypatch):
    sweep_module = sys.modules["robotraffic.sweep"]  # robotraffic.sweep is also the function

    real = sweep_module.run_point

    def failing(doc, replication, *args):  # a run that fails after it started (not foreseen up front)
        if doc["simulation"]["dwell"] == 5:
            raise RuntimeError("the run broke down")
        return real(doc, replication, *args)

    monkeypatch.setattr(sweep_module, "run_point", failing)
    f = fleet_file(tmp_path)
    code = main(["sweep", str(f), "--set", "simulation.dwell=5,6", "--replications", "2", "--no-figures",
                 "--out", str(tmp_path / "s")])
    err = capsys.readouterr().err
    assert code == 0 and "run failed" in err and "broke down" in err
    runs = (tmp_path / "s" / "sweep.csv").read_text().splitlines()
    fails = (tmp_path / "s" / "sweep_failures.csv").read_text().splitlines()
    assert len(runs) == 1 + 2 and len(fails) == 1 + 2
    assert fails[0] == "point,simulation.dwell,replication,seed,error"
    assert all(line.startswith("0,5,") for line in fails[1:])


def test_a_point_over_the_hop_limit_refuses_the_sweep_up_front(tmp_path, capsys):
    """The work estimate of each point (what `check` prints) against limits.max_hops, before any run."""
    from robotraffic.cli import work_estimate
    from robotraffic.scenario import load_scenario

    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"duration": 3600, "arrival_rate": 0.01}
    d["limits"] = {"max_hops": 500}
    f = tmp_path / "open.yaml"
    f.write_text(yaml.safe_dump(d))
    hops, _ = work_estimate(load_scenario(f))  # 0.01/s x 3600 s x 3 sections per trip (four docks) = 108
    assert hops == pytest.approx(108)
    code = main(["sweep", str(f), "--set", "simulation.arrival_rate=0.01,0.1", "--no-figures",
                 "--out", str(tmp_path / "s")])
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 1, lines
    assert lines[0].startswith(f"robotraffic: error: {f}: simulation.arrival_rate × simulation.duration: at --set simulation.arrival_rate=0.1: ")
    assert "about 1,080 hops per replication > limits.max_hops=500" in lines[0]
    assert not (tmp_path / "s").exists()


def test_bad_set_keys_are_bad_input(tmp_path, capsys):
    for arg, frag in (("simulation.speed=-1", "simulation.speed"), ("simulation.sped=1", "simulation.sped"),
                      ("nothing", "--set")):
        code = main(["sweep", str(PAPER), "--set", arg, "--out", str(tmp_path / "x")])
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2 and len(err) == 1 and frag in err[0] and err[0].startswith("robotraffic: error:"), err
    assert not (tmp_path / "x").exists()


def md1(lam=0.05, duration=3000.0, warmup=300.0, seed=0):
    return parse_scenario(doc(
        [("A", 0, 0, "dock"), ("B", 10, 0, "dock")], [{"from": "A", "to": "B"}],
        demand=[{"from": "A", "to": "B"}], seed=seed,
        simulation={"mode": "open", "duration": duration, "warmup": warmup, "arrival_rate": lam},
    ))


def coverage(n_intervals, reps, duration):
    wq = 0.5 * 10 / (2 * 0.5)  # M/D/1, rho = 0.5, D = 10 s: Pollaczek-Khinchine 5 s
    hits = 0
    for seed in range(n_intervals):
        res = sweep(md1(duration=duration, seed=seed), {"simulation.speed": [1.0]}, reps)
        lo, hi = res.summary.loc[0, "mean_wait_ci_low"], res.summary.loc[0, "mean_wait_ci_high"]
        hits += lo <= wq <= hi
    return hits / n_intervals


def test_t_interval_covers_the_md1_mean_wait():
    # 40 intervals of 8 replications: coverage ~ 0.95, binomial σ = sqrt(.95 .05 / 40) = 0.034; 4σ below
    assert coverage(40, 8, 6000.0) >= 0.95 - 4 * math.sqrt(0.95 * 0.05 / 40)


@pytest.mark.slow
def test_t_interval_coverage_long():
    # 200 intervals: σ = 0.015; both sides
    c = coverage(200, 10, 20000.0)
    assert abs(c - 0.95) <= 4 * math.sqrt(0.95 * 0.05 / 200)


def test_t_interval_and_mser5_by_hand():
    lo, hi = t_interval(np.array([1.0, 2.0, 3.0]))
    assert (lo + hi) / 2 == pytest.approx(2.0) and (hi - lo) / 2 == pytest.approx(4.302652729911275 / math.sqrt(3))
    rng = np.random.default_rng(0)
    y = np.concatenate([np.linspace(20, 0, 200), np.zeros(1800)]) + rng.standard_normal(2000)
    cut = mser5(y)
    assert 120 <= cut <= 400  # removes the initial transient, not the steady state


def test_target_halfwidth_adds_replications():
    res = sweep(md1(duration=3000.0), {"simulation.speed": [1.0]}, 2, target_halfwidth=1.0, max_replications=32)
    s = res.summary.iloc[0]
    assert s["replications"] > 2
    assert (s["mean_wait_ci_high"] - s["mean_wait_ci_low"]) / 2 <= 1.0 or s["replications"] == 32


def test_python_api_returns_dataframes():
    import robotraffic

    res = robotraffic.sweep(load_scenario(PAPER), {"simulation.arrival_rate": [0.01, 0.02]}, replications=2)
    assert list(res.runs["simulation.arrival_rate"]) == [0.01, 0.01, 0.02, 0.02]
    assert res.summary.shape[0] == 2 and "mean_wait_ci_low" in res.summary


@pytest.mark.parametrize("sig", ["SIGINT", "SIGTERM"])
def test_interrupting_a_sweep_keeps_the_finished_runs(tmp_path, sig):
    import signal

    exe = Path(sys.executable).parent / "robotraffic"
    out = tmp_path / "s"
    # the signal must come once some runs have finished: on a busy machine (or the first run after
    # installing, which compiles the kernels) the start-up alone may take longer than the first wait —
    # the command then rightly says it wrote nothing, or writes a sweep.csv without rows — so wait longer
    import shutil

    for wait in (6, 20, 45):
        shutil.rmtree(out, ignore_errors=True)
        proc = subprocess.Popen(
            [exe, "sweep", str(PAPER), "--set", "simulation.duration=4000,6000", "--set",
             "simulation.arrival_rate=0.1,0.2,0.3", "--replications", "200", "--workers", "2", "--no-figures",
             "--out", str(out)],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **INTERRUPTIBLE,
        )
        time.sleep(wait)
        proc.send_signal(getattr(signal, sig))
        _, err = proc.communicate(timeout=120)
        assert proc.returncode == 130, err
        assert "interrupted" in err and "Traceback" not in err
        if "nothing was written" in err:
            assert not out.exists(), "said nothing was written, yet wrote"
            continue
        rows = (out / "sweep.csv").read_text().splitlines()
        assert rows[0].startswith("point,simulation.duration,simulation.arrival_rate,replication")
        if len(rows) > 1:
            break
    else:
        pytest.fail("no run of the sweep finished within 45 s")
    assert 1 <= len(rows) - 1 < 1200
    assert "interrupted" in (out / "summary.md").read_text()
    assert [p.name for p in tmp_path.iterdir()] == ["s"]  # no temporary folder left behind


def test_offered_line_is_the_arrival_rate_and_a_stable_fleet_serves_it():
    """The dashed "offered" line of an arrival-rate sweep's throughput figure is 3600 λ (trips/h in
    open mode, tasks/h in fleet mode; only on that metric); below saturation the simulated throughput
    agrees with it: Poisson arrivals over the run, so the replications' mean is within 4 standard
    errors (σ from the replications' spread) of 3600 λ, less the trips under way at the end
    (λ × trip time, < 1 % here)."""
    from robotraffic.report.sweep_report import _offered_per_hour

    res = sweep(load_scenario(PAPER), {"simulation.arrival_rate": [0.01, 0.03]}, replications=4)
    x, y = _offered_per_hour(res.summary, "simulation.arrival_rate", "throughput_per_hour", "open")
    assert list(x) == [0.01, 0.03] and list(y) == [36.0, 108.0]
    assert _offered_per_hour(res.summary, "simulation.arrival_rate", "mean_wait", "open") is None
    assert _offered_per_hour(res.summary, "simulation.arrival_rate", "throughput_per_hour", "fleet") is None
    assert _offered_per_hour(res.summary, "simulation.speed", "throughput_per_hour", "open") is None
    for rate in (0.01, 0.03):
        runs = res.runs[res.runs["simulation.arrival_rate"] == rate]["throughput_per_hour"].to_numpy(dtype=float)
        se = runs.std(ddof=1) / math.sqrt(len(runs))
        assert abs(runs.mean() - 3600 * rate) <= 4 * se + 0.01 * 3600 * rate, (rate, runs)


def test_fleet_mode_sweep_counts_tasks_offered_and_marks_a_fleet_that_cannot_keep_up(tmp_path):
    """Fleet mode without a backlog: ``tasks_offered`` counts the tasks that arrived in the measured
    span — Poisson(λ · span), so within 4σ = 4 √(λ span) of λ · span — and a point where one robot gets
    far more tasks than it can serve (its task cycle is ≥ 40 s on the paper's workspace: at 0.2 tasks/s
    it serves at most an eighth) is marked saturated; at 0.002 tasks/s (one task per 500 s) it is not."""
    from robotraffic.report.sweep_report import point_saturation, saturated_points

    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"mode": "fleet", "duration": 3600, "warmup": 600, "fleet": {"robots": 1}, "dwell": 5}
    sc = parse_scenario(d)
    res = sweep(sc, {"simulation.arrival_rate": [0.002, 0.2]}, replications=2)
    span = 3600 - 600
    for rate in (0.002, 0.2):
        offered = res.runs[res.runs["simulation.arrival_rate"] == rate]["tasks_offered"].to_numpy(dtype=float)
        assert np.all(np.abs(offered - rate * span) <= 4 * math.sqrt(rate * span) + 1), (rate, offered)
    sat = point_saturation(res, sc)
    low, high = (int(res.summary.loc[res.summary["simulation.arrival_rate"] == r, "point"].iloc[0]) for r in (0.002, 0.2))
    assert "simulation (" in sat[high][1] and "% of the tasks served)" in sat[high][1] and sat[low][1] == ""
    lines = saturated_points(res, sc)
    assert len(lines) == 1 and "of the tasks that arrived" in lines[0], lines
    d["simulation"]["fleet"]["backlog"] = True  # tasks drawn as the robot frees up: nothing offered in excess
    res_b = sweep(parse_scenario(d), {"simulation.fleet.robots": [1]}, replications=1)
    assert res_b.runs["tasks_offered"].isna().all()
    assert all(m == "" for _, m in point_saturation(res_b, parse_scenario(d)).values())


def test_a_swept_key_that_changes_nothing_is_said(tmp_path, capsys):
    """Found by a stranger: `--set simulation.fleet.robots=5` on an open-mode scenario ran without a word."""
    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"mode": "open", "arrival_rate": 0.02, "duration": 300}
    p = tmp_path / "open.yaml"
    p.write_text(yaml.safe_dump(d))
    assert main(["sweep", str(p), "--set", "simulation.fleet.robots=2,5", "--no-figures",
                 "--out", str(tmp_path / "a")]) == 0
    err = capsys.readouterr().err
    assert "--set simulation.fleet.robots: open mode has no fleet, so this changes nothing" in err
    assert main(["sweep", str(p), "--set", "simulation.arrival_rate=0.01,0.02", "--no-figures",
                 "--out", str(tmp_path / "b")]) == 0
    assert "changes nothing" not in capsys.readouterr().err
    d["simulation"] = {"mode": "fleet", "duration": 300, "fleet": {"robots": 2, "backlog": True}}
    p.write_text(yaml.safe_dump(d))
    assert main(["sweep", str(p), "--set", "simulation.arrival_rate=0.01,0.02", "--no-figures",
                 "--out", str(tmp_path / "c")]) == 0
    assert "with simulation.fleet.backlog the robots draw their tasks" in capsys.readouterr().err


def test_collapse_is_named_when_more_offered_traffic_is_served_less():
    """Arrival-rate sweeps: a served rate below 80 % of the best at a lower rate is a collapse, said once
    per group; a rising or flat served rate is not (the summary rows are given by hand: served
    486 → 220 → 162 trips/h, the stranger's hall; and 36 → 108 → 180, a stable one)."""
    from types import SimpleNamespace

    import pandas as pd

    from robotraffic.report.sweep_report import collapse_lines

    sc = SimpleNamespace(simulation=SimpleNamespace(mode="open"))
    falling = SimpleNamespace(keys=["simulation.arrival_rate"], summary=pd.DataFrame(
        {"simulation.arrival_rate": [0.2, 0.6, 1.0], "throughput_per_hour_mean": [486.0, 220.0, 162.0]}))
    (line,) = collapse_lines(falling, sc)
    assert "served 486 trips/h at arrival rate 0.2, only 220 at 0.6" in line and "in each other's way" in line
    froze = SimpleNamespace(keys=falling.keys, summary=falling.summary.assign(frozen_runs=[0, 3, 3], replications=3))
    (line,) = collapse_lines(froze, sc)  # the tunnel stranger's: every run there halted on a deadlock
    assert "3 of 3 runs froze there" in line and "in each other's way" not in line
    rising = SimpleNamespace(keys=["simulation.arrival_rate"], summary=pd.DataFrame(
        {"simulation.arrival_rate": [0.01, 0.03, 0.05], "throughput_per_hour_mean": [36.0, 108.0, 180.0]}))
    assert collapse_lines(rising, sc) == []
    flat = SimpleNamespace(keys=["simulation.arrival_rate"], summary=pd.DataFrame(
        {"simulation.arrival_rate": [0.2, 0.6], "throughput_per_hour_mean": [486.0, 400.0]}))
    assert collapse_lines(flat, sc) == []  # 400 ≥ 0.8 × 486: saturated perhaps, not collapsed
    fleet = SimpleNamespace(simulation=SimpleNamespace(mode="fleet"))
    two = SimpleNamespace(keys=["simulation.arrival_rate", "simulation.fleet.robots"], summary=pd.DataFrame(
        {"simulation.arrival_rate": [0.1, 0.2, 0.1, 0.2], "simulation.fleet.robots": [2, 2, 8, 8],
         "tasks_per_hour_mean": [300.0, 310.0, 350.0, 200.0]}))
    (line,) = collapse_lines(two, fleet)
    assert line.startswith("simulation.fleet.robots=8: served 350 tasks/h at arrival rate 0.1, only 200 at 0.2")


@pytest.mark.parametrize("executor", ["local", "dask"])
def test_ctrl_c_ends_the_running_runs_at_once(tmp_path, executor):
    """Ctrl-C (SIGINT to the whole process group, as a terminal sends it) ends a sweep whose runs take
    minutes within seconds: the workers' runs are ended, not waited for (before, the local pool let each
    finish its run — 8–15 s on the warehouse, minutes here), and no worker prints a traceback."""
    import os
    import signal

    exe = Path(sys.executable).parent / "robotraffic"
    out = tmp_path / "s"
    proc = subprocess.Popen(
        [exe, "sweep", str(PAPER), "--set", "simulation.duration=3000000", "--set", "simulation.arrival_rate=0.2,0.3",
         "--replications", "2", "--workers", "2", "--executor", executor, "--no-figures", "--out", str(out)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True, **INTERRUPTIBLE,
    )
    time.sleep(15 if executor == "dask" else 6)  # the runs have started (a LocalCluster takes a few seconds)
    t0 = time.monotonic()
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    took = time.monotonic() - t0
    assert proc.returncode == 130, err
    assert "interrupted" in err and "Traceback" not in err and "WARNING" not in err, err
    assert took < 10, f"took {took:.1f} s to stop"
