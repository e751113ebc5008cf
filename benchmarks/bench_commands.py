"""Command benchmark: whole ``robotraffic`` commands against baselines measured in the same run.

Run with ``.venv/bin/python benchmarks/bench_commands.py [--quick]`` (``make bench`` runs it).
Targets (issue 13, "Warehouse-scale speed"):

1. ``robotraffic loads`` on the 5 × 5 grid (corner to corner, edge-simple, exact; the summary's rule
   comparison included), the whole command as a user runs it: ≤ 1.0 s. Baseline: a plain
   ``python -c pass`` start; medians of several runs each, with and without figures. With figures the
   command's time is set by the figure helper's critical path (report/figure_worker.py: the helper
   imports matplotlib while the command computes, and draws while it writes the report); that path is
   also printed in CPU seconds of each process, which a machine busy with other jobs does not inflate
   the way it inflates wall time (:func:`helper_timeline`).
2. ``robotraffic run`` on the 20 × 20 grid (bench_sim's: 8 docks, 6 m aisles, landmarks every 4
   aisles), 140 robots, 8 simulated hours, fleet mode with a backlog, every robot carrying its
   position-error state, no-backtrack loads (exact, memoryless):
   * everything but the simulation (start-up, scenario, loads, validation, planning, report) ≤ 25 %
     of the simulation stage's time (``timings_seconds.simulation`` of manifest.json);
   * the whole command ≤ 3 × a bare SimPy loop doing the same number of hops
     (:func:`bench_sim.bare_simpy_hops`: Resources only, no routing, records or error state).
   The stage timings of manifest.json are printed too, and the non-simulation stages' own time: on
   two or more cores the loads, the rule comparison and the critical points run in a helper process
   beside the simulation (``robotraffic.study``, ``overlap``), so their time is not all wall time;
   ``--serial`` also times the command with them in sequence (``ROBOTRAFFIC_OVERLAP=0``). The
   overlapped run is forced (``ROBOTRAFFIC_OVERLAP=1``); by default the command overlaps only when
   the load average leaves a core free.

Absolute seconds depend on how loaded the shared machine is: the load average is printed.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_sim import bare_simpy_hops, grid_fleet  # noqa: E402

from robotraffic.generators import grid_document  # noqa: E402
from robotraffic.network import RoadNetwork  # noqa: E402

EXE = [sys.executable, "-m", "robotraffic.cli"]


def load_average() -> str:
    try:
        return " ".join(Path("/proc/loadavg").read_text().split()[:3])
    except OSError:
        return "?"


def wall(cmd: list[str], env=None) -> float:
    return timed(cmd, env)[0]


def children_cpu() -> float:
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def timed(cmd: list[str], env=None) -> tuple[float, float]:
    """(wall, CPU) seconds of one run of ``cmd``; CPU = user + system of it and its children
    (on a shared machine contention inflates CPU time far less than wall time)."""
    t0, c0 = time.perf_counter(), children_cpu()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True, env=env)
    return time.perf_counter() - t0, children_cpu() - c0


def median_wall(cmd: list[str], runs: int, env=None) -> float:
    return statistics.median(wall(cmd, env) for _ in range(runs))


def loads_row(tmp: Path, runs: int) -> None:
    d = grid_document(5, 5)
    d["name"] = "grid-5x5"
    d["loads"] = {"rule": "edge-simple", "method": "exact"}
    f = tmp / "grid5.yaml"
    f.write_text(yaml.safe_dump(d, sort_keys=False))
    wall([*EXE, "loads", str(f), "--out", str(tmp / "warm"), "--no-figures"])  # warm the file caches once
    bare = median_wall([sys.executable, "-c", "pass"], runs)
    plain = median_wall([*EXE, "loads", str(f), "--out", str(tmp / "g5"), "--no-figures"], runs)
    fig_cmd = [*EXE, "loads", str(f), "--out", str(tmp / "g5f")]
    figs = median_wall(fig_cmd, runs)  # the default: the figure helper when a core is free
    helper = {v: median_wall(fig_cmd, max(3, runs // 2), dict(os.environ, ROBOTRAFFIC_OVERLAP=v)) for v in ("1", "0")}
    timings = json.loads((tmp / "g5" / "manifest.json").read_text())["timings_seconds"]
    print(f"loads, 5x5 grid, edge-simple exact (median of {runs}): {plain:.2f} s without figures = "
          f"x{plain / bare:.0f} of python -c pass ({bare:.3f} s); target <= 1.0 s: "
          f"{'met' if plain <= 1.0 else 'NOT met'}; with figures {figs:.2f} s (the default), "
          f"{helper['1']:.2f} s with the figure helper forced (ROBOTRAFFIC_OVERLAP=1), {helper['0']:.2f} s without it; "
          "stages " + ", ".join(f"{k} {v:.2f} s" for k, v in timings.items()))
    print("  " + helper_timeline(f, tmp, max(3, runs // 2)))


_TIMELINE = r"""
import json, os, sys, time
from robotraffic.report import figure_worker as fw
marks, log = {}, os.environ["TIMELINE_LOG"]
main_pid = os.getpid()

def mark(what):
    now = time.process_time()
    if os.getpid() == main_pid:
        if what == "send" and "finish" not in marks:
            marks[what] = now  # the last job sent before the report collects the PNG (a draft goes first)
        else:
            marks.setdefault(what, now)
    else:  # the helper: its own CPU clock, from the fork
        with open(log, "a") as f:
            f.write(json.dumps([what, now]) + "\n")

_recv, _send, _init, _finish = fw._recv, fw._send, fw._Helper.__init__, fw.finish
def recv(fd):
    mark("recv")  # in the helper: its first call comes after the imports and the warm-up
    out = _recv(fd)
    mark("job")
    return out
def send(fd, obj):
    mark("send")  # in the parent: the figure sent; in the helper: the PNG drawn
    return _send(fd, obj)
def init(self):
    mark("fork")
    _init(self)
def finish():
    if fw._PENDING:
        mark("finish")
    _finish()
    if "finish" in marks:
        marks.setdefault("finished", time.process_time())
fw._recv, fw._send, fw._Helper.__init__, fw.finish = recv, send, init, finish
_send_frame = getattr(fw, "_send_frame", None)  # where the parent's jobs go out
if _send_frame is not None:
    def send_frame(fd, frame):
        mark("send")
        return _send_frame(fd, frame)
    fw._send_frame = send_frame
from robotraffic.cli import main
main(sys.argv[1:])
mark("end")
print(json.dumps(marks))
"""


def helper_timeline(f: Path, tmp: Path, runs: int) -> str:
    """The figure helper's critical path in CPU seconds of each process (other jobs' use of the cores
    does not count): the parent until it sends the figure, the helper ready (fork + matplotlib's
    import + warm-up, and the load map's draft when the command sent one), the helper's draw, the parent's work after the send; the command's critical
    path with figures against the parent's CPU time without figures. A busy machine slows both
    alike, so the ratio estimates a quiet machine's: quiet seconds ≈ ratio × the no-figures command."""
    rows = []
    for i in range(runs):
        log = tmp / f"timeline{i}.jsonl"
        env = dict(os.environ, ROBOTRAFFIC_OVERLAP="1", TIMELINE_LOG=str(log))
        out = subprocess.run([sys.executable, "-c", _TIMELINE, "loads", str(f), "--out", str(tmp / "tl")], env=env,
                             capture_output=True, text=True, check=True).stdout
        p = json.loads(out.strip().splitlines()[-1])
        c = {}
        for line in log.read_text().splitlines():  # the helper's marks up to its first PNG: the job drawn
            what, t = json.loads(line)           # is the last received, after a draft when there is one
            if "send" not in c:
                c[what] = t
        env["ROBOTRAFFIC_OVERLAP"] = "0"
        out0 = subprocess.run([sys.executable, "-c", _TIMELINE, "loads", str(f), "--out", str(tmp / "tl0"),
                               "--no-figures"], env=env, capture_output=True, text=True, check=True).stdout
        bare = json.loads(out0.strip().splitlines()[-1])["end"]
        ready, draw = p["fork"] + c["recv"], c["send"] - c["job"]  # ready: for the job it drew (draft done)
        crit = max(max(p["send"], ready) + draw, p.get("finish", 0.0)) + (p["end"] - p.get("finished", p["end"]))
        rows.append((p["send"], ready, draw, crit, bare))
    med = [statistics.median(r[k] for r in rows) for k in range(5)]
    return (f"figure helper, CPU seconds (median of {runs}): parent sends the figure at {med[0]:.2f}, helper ready at "
            f"{med[1]:.2f}, draws {med[2]:.2f}; critical path {med[3]:.2f} against {med[4]:.2f} without figures = "
            f"x{med[3] / med[4]:.2f} (on a quiet machine the command with figures ≈ x{med[3] / med[4]:.2f} the one "
            "without)")


def run_row(tmp: Path, quick: bool, serial: bool = False, bare_runs: int = 3) -> None:
    duration = 3600.0 if quick else 8 * 3600.0
    sc = grid_fleet(20, 140, duration, robot=True)
    d = sc.model_dump(by_alias=True, exclude_none=True)
    d["name"] = "grid-20x20-fleet"
    d["loads"] = {"rule": "no-backtrack"}
    f = tmp / "grid20.yaml"
    f.write_text(yaml.safe_dump(d, sort_keys=False))
    out = tmp / ("g20s" if serial else "g20")
    env = dict(os.environ, ROBOTRAFFIC_OVERLAP="0" if serial else "1")  # the command's default also looks at the load
    t_cmd, c_cmd = timed([*EXE, "run", str(f), "--out", str(out), "--no-figures"], env=env)
    timings = json.loads((out / "manifest.json").read_text())["timings_seconds"]
    sim = timings["simulation"]
    hops = int(re.search(r"\| hops \(section traversals\) \| (\d+) \|", (out / "summary.md").read_text()).group(1))
    net = RoadNetwork(sc)
    # the baseline is timed as often as asked (median): one run of it moved by ±15 % on an idle machine
    bares, cpus = [], []
    for _ in range(bare_runs):
        c0 = time.process_time()
        t_bare, hops_bare = bare_simpy_hops(net, 140, max(hops // 140, 1), 1.0, 1.0)
        cpus.append((time.process_time() - c0) * hops / max(hops_bare, 1))
        bares.append(t_bare * hops / max(hops_bare, 1))
    bare_same, bare_cpu = statistics.median(bares), statistics.median(cpus)
    rest = t_cmd - sim
    work = sum(v for k, v in timings.items() if k not in ("simulation", "waiting for the analytic stages"))
    how = ("analytic stages in sequence (ROBOTRAFFIC_OVERLAP=0)" if serial else
           "loads, rule comparison and planning beside the simulation (ROBOTRAFFIC_OVERLAP=1)")
    print(f"run, 20x20 grid, 140 robots, {duration / 3600:g} h fleet, error state on, {how}: whole command "
          f"{t_cmd:.1f} s, simulation {sim:.1f} s ({hops} hops); stages "
          + ", ".join(f"{k} {v:.2f} s" for k, v in timings.items()))
    staged = sum(v for k, v in timings.items() if k != "waiting for the analytic stages")
    print(f"  everything but the simulation {rest:.1f} s = {rest / sim:.0%} of the simulation (target <= 25 %: "
          f"{'met' if rest <= 0.25 * sim else 'NOT met'}); the non-simulation stages' own time {work:.1f} s = "
          f"{work / sim:.0%}" + (f"; outside the stages (start-up, scenario, work estimate, report) {t_cmd - staged:.1f} s"
                                 if serial else ""))
    spread = f", median of {len(bares)}: " + " / ".join(f"{b:.1f}" for b in bares) if len(bares) > 1 else ""
    print(f"  whole command / bare SimPy loop of the same {hops} hops ({bare_same:.1f} s{spread}): x{t_cmd / bare_same:.2f} "
          f"(target <= 3: {'met' if t_cmd <= 3 * bare_same else 'NOT met'}); in CPU time {c_cmd:.1f} s / {bare_cpu:.1f} s: "
          f"x{c_cmd / bare_cpu:.2f}" + ("" if serial else " (the helper process's CPU included)"))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="1 simulated hour instead of 8; fewer repetitions")
    ap.add_argument("--only", choices=("loads", "run"), default=None)
    ap.add_argument("--serial", action="store_true", help="also the run with the analytic stages in sequence")
    args = ap.parse_args()
    print(f"robotraffic command benchmark (load average {load_average()}, {os.cpu_count()} cores)")
    with tempfile.TemporaryDirectory() as tmp:
        if args.only in (None, "loads"):
            loads_row(Path(tmp), 3 if args.quick else 7)
        if args.only in (None, "run"):
            run_row(Path(tmp), args.quick, bare_runs=1 if args.quick else 3)
            if args.serial:
                run_row(Path(tmp), args.quick, serial=True, bare_runs=1 if args.quick else 3)
                a, b = Path(tmp) / "g20", Path(tmp) / "g20s"
                same = all((a / f.name).read_bytes() == f.read_bytes() for f in b.glob("*.csv"))
                print(f"  reports of both runs identical (every CSV byte for byte): {'yes' if same else 'NO'}")
    print(f"load average at the end: {load_average()}")


if __name__ == "__main__":
    main()
