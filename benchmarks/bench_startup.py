"""Start-up benchmark: ``robotraffic --help`` against a plain ``python -c pass`` in the same run.

Run with ``.venv/bin/python benchmarks/bench_startup.py`` (``make bench`` runs it). Target (issue
"Warehouse-scale speed"): ``robotraffic --help`` ≤ 0.4 s on the 2-core development machine. The
median of 7 runs each is printed, and the ratio to the bare interpreter.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path


def median_seconds(cmd: list[str], runs: int = 7) -> float:
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    exe = str(Path(sys.executable).parent / "robotraffic")
    bare = median_seconds([sys.executable, "-c", "pass"])
    cli = median_seconds([exe, "--help"])
    imp = median_seconds([sys.executable, "-c", "import robotraffic.cli"])
    print("robotraffic start-up benchmark (median of 7 runs)")
    print(f"python -c pass: {bare:.3f} s; import robotraffic.cli: {imp:.3f} s; robotraffic --help: {cli:.3f} s "
          f"(x{cli / bare:.1f} of the bare interpreter; target <= 0.4 s: {'met' if cli <= 0.4 else 'NOT met'})")


if __name__ == "__main__":
    main()
