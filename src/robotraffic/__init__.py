"""robotraffic: traffic loads, fleet simulation and position error of mobile robots (AGVs).

Implements and extends Vogel, Vajda, Vajta, "Simulation methods for traffic control and
position estimation of mobile robots". The public API:

>>> from robotraffic import load_scenario, analytic_loads, RoadNetwork   # doctest: +SKIP
"""

from .errors import BudgetExceeded, ScenarioError
from .loads import LoadsResult, ODLoads, analytic_loads
from .network import RoadNetwork
from .scenario import Scenario, load_scenario, parse_scenario
from .sim import SimResult, simulate
from .sweep import sweep
from .validation import validate

__version__ = "0.1.0"

__all__ = [
    "Scenario",
    "load_scenario",
    "parse_scenario",
    "RoadNetwork",
    "analytic_loads",
    "LoadsResult",
    "ODLoads",
    "simulate",
    "SimResult",
    "validate",
    "sweep",
    "ScenarioError",
    "BudgetExceeded",
    "__version__",
]
