"""robotraffic: traffic loads, fleet simulation and position error of mobile robots (AGVs).

Implements and extends Vogel, Vajda, Vajta, "Simulation methods for traffic control and
position estimation of mobile robots". The public API (README "Python API"):

- scenarios: :func:`load_scenario`, :func:`parse_scenario`, :class:`Scenario`, :class:`RoadNetwork`;
- analytic loads: :func:`analytic_loads` → :class:`LoadsResult` (``edge_loads_frame(net)``);
- simulation: :func:`simulate` → one :class:`SimResult` per replication (``trips_frame(net)``);
  :func:`validate`, :func:`sweep`;
- what ``robotraffic run`` computes, as one object: :func:`study` → :class:`Study`, and its
  report folder: :func:`write_report`;
- the parts on their own: :func:`run_studies` (path studies, ``robotraffic uncertainty``) and
  :func:`critical_points` (planning).

The examples run as doctests from the repository root (they read ``scenarios/``).

>>> from robotraffic import load_scenario, analytic_loads, RoadNetwork   # doctest: +SKIP
"""

from __future__ import annotations

import sys
import types
from typing import Any

__version__ = "0.1.0"

# name -> module that defines it; imported on first use (module __getattr__, PEP 562), so that
# ``import robotraffic.cli`` (every command, ``--help`` too) does not pay for scipy, pandas or
# matplotlib before it needs them
_EXPORTS = {
    "Scenario": "scenario", "load_scenario": "scenario", "parse_scenario": "scenario",
    "RoadNetwork": "network",
    "analytic_loads": "loads", "LoadsResult": "loads", "ODLoads": "loads",
    "simulate": "sim", "SimResult": "sim",
    "validate": "validation",
    "sweep": "sweep",
    "Study": "api", "study": "api", "write_report": "api", "critical_points": "api",
    "run_studies": "localization.study",
    "ScenarioError": "errors", "BudgetExceeded": "errors",
}

__all__ = [*_EXPORTS, "__version__"]


SUBMODULES = ("generators", "planning", "interchange", "localization", "loads", "sim", "sweep", "layout_checks")
"""Submodules the README uses as ``robotraffic.generators.grid_document(...)``: imported on first access."""


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    from importlib import import_module

    if module is None and name in SUBMODULES:
        return import_module(f".{name}", __name__)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

    value = getattr(import_module(f".{module}", __name__), name)
    globals()[name] = value  # the next access is a plain attribute
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_EXPORTS])


class _Package(types.ModuleType):
    """``robotraffic.sweep`` and ``robotraffic.study`` are functions, as they always were, although
    both are also submodules: importing a submodule must not replace the function (the module stays
    in ``sys.modules["robotraffic.sweep"]``, ``sys.modules["robotraffic.study"]``)."""

    def __setattr__(self, name: str, value: Any) -> None:
        if name in ("sweep", "study") and isinstance(value, types.ModuleType):
            value = getattr(value, name)
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
