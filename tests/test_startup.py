"""Start fast: the command line does not import the heavy libraries before a command needs them."""

from __future__ import annotations

import subprocess
import sys


def _modules_after(code: str) -> set[str]:
    out = subprocess.run([sys.executable, "-c", code + "; import sys; print(' '.join(sys.modules))"],
                         capture_output=True, text=True, check=True).stdout
    return set(out.split())


def test_importing_the_cli_imports_no_scipy_stats_pandas_or_matplotlib():
    mods = _modules_after("import robotraffic.cli")
    assert not {"scipy.stats", "pandas", "matplotlib", "scipy.sparse", "networkx"} & mods


def test_the_package_exports_load_on_first_use_and_sweep_stays_the_function():
    mods = _modules_after("import robotraffic")
    assert "robotraffic.sim" not in mods and "robotraffic.loads" not in mods
    code = ("import robotraffic.sweep, robotraffic; assert callable(robotraffic.sweep), robotraffic.sweep; "
            "from robotraffic import simulate, study, RoadNetwork, load_scenario; "
            "assert robotraffic.sweep.__module__ == 'robotraffic.sweep'")
    subprocess.run([sys.executable, "-c", code], check=True)
