"""Same seed, same results: run ``robotraffic run`` with a reference source tree and with this one, compare every CSV.

Run with ``make check-same [REF=git-revision]`` (default HEAD: the working tree against the last commit), or
``.venv/bin/python benchmarks/check_same_results.py --ref SRC [--only NAME] [--keep DIR]`` with SRC a
reference tree's ``src`` folder.

For a change that must not alter a single result (issue 13: speed only), each case — the bundled
scenarios (scenarios/*.yaml, ``make demo``'s default among them), each also under the other
traffic control and routing policies on a few of them, and bench_commands' 20 × 20 grid fleet
(140 robots, error state on) for a short duration — is run twice, once with ``PYTHONPATH=REF``
(default: main's checkout) and once with this tree's ``src``, and every ``*.csv`` of both report
folders (sub-folders too) is compared byte for byte; the lists of CSV files must be the same as well.
Exit status 1 when anything differs.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))


def grid20(duration: float) -> dict:
    from bench_sim import grid_fleet

    sc = grid_fleet(20, 140, duration, robot=True)
    d = sc.model_dump(by_alias=True, exclude_none=True)
    d["name"] = "grid-20x20-fleet"
    d["loads"] = {"rule": "no-backtrack"}
    return d


def cases(grid_duration: float) -> list[tuple[str, dict]]:
    out = []
    for f in sorted((ROOT / "scenarios").glob("*.yaml")):
        out.append((f.stem, yaml.safe_load(f.read_text())))
    g = grid20(grid_duration)
    out.append(("grid20", g))
    variants = {"traffic_control": ["hold-and-wait", "avoid-deadlocks"],
                "routing": ["statistical", "shortest", "shortest-unless-occupied"]}
    for name in ("paper-four-docks", "paper-constriction", "warehouse", "grid20"):
        base = dict(out)[name]
        sim = base.get("simulation", {})
        for key, values in variants.items():
            have = sim.get(key, "avoid-deadlocks" if key == "traffic_control" else "shortest-unless-occupied")
            for v in values:
                if v == have:
                    continue
                d = yaml.safe_load(yaml.safe_dump(base))
                d.setdefault("simulation", {})[key] = v
                out.append((f"{name}+{v}", d))
    return out


def run(src: Path, scenario: Path, out: Path) -> tuple[float, int, str]:
    env = dict(os.environ, PYTHONPATH=str(src), ROBOTRAFFIC_OVERLAP="0")
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "robotraffic.cli", "run", str(scenario), "--out", str(out), "--no-figures"],
                       env=env, capture_output=True, text=True)
    return time.perf_counter() - t0, p.returncode, p.stderr.strip().splitlines()[-1:] and p.stderr.strip().splitlines()[-1]


def compare(a: Path, b: Path) -> list[str]:
    fa = {p.relative_to(a) for p in a.rglob("*.csv")}
    fb = {p.relative_to(b) for p in b.rglob("*.csv")}
    bad = [f"only in reference: {f}" for f in sorted(fa - fb)] + [f"only in this tree: {f}" for f in sorted(fb - fa)]
    bad += [f"differs: {f}" for f in sorted(fa & fb) if (a / f).read_bytes() != (b / f).read_bytes()]
    return bad


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--ref", required=True, help="reference source tree's src folder (PYTHONPATH)")
    ap.add_argument("--only", action="append", help="case names (repeatable; default all)")
    ap.add_argument("--grid-duration", type=float, default=1800.0, help="simulated seconds of the 20x20 case")
    ap.add_argument("--keep", default=None, help="keep the report folders here")
    args = ap.parse_args()
    mine = ROOT / "src"
    failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(args.keep or tmp)
        work.mkdir(parents=True, exist_ok=True)
        for name, doc in cases(args.grid_duration):
            if args.only and name not in args.only:
                continue
            f = work / f"{name}.yaml"
            f.write_text(yaml.safe_dump(doc, sort_keys=False))
            ta, ra, ea = run(Path(args.ref), f, work / name / "ref")
            tb, rb, eb = run(mine, f, work / name / "new")
            if ra != rb:
                print(f"{name}: exit status {ra} (reference) vs {rb} (this tree): {ea!r} / {eb!r}")
                failed += 1
                continue
            bad = compare(work / name / "ref", work / name / "new")
            n = len(list((work / name / "new").rglob("*.csv")))
            print(f"{name}: {'identical' if not bad else 'DIFFERENT'} ({n} CSVs; exit {ra}; reference {ta:.1f} s, "
                  f"this tree {tb:.1f} s)" + "".join(f"\n    {x}" for x in bad), flush=True)
            failed += bool(bad)
    print("all identical" if not failed else f"{failed} case(s) differ")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
