"""What ``robotraffic run`` computes, as a Python API: :func:`study` → :class:`Study`, :func:`write_report`,
:func:`critical_points` (re-exported by the package, imported on first use)."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import BudgetExceeded
from .loads import LoadsResult, analytic_loads
from .network import RoadNetwork
from .scenario import Scenario
from .sim import SimResult
from .validation import validate

__all__ = ["Study", "study", "critical_points", "write_report"]


@dataclass
class Study:
    """Everything ``robotraffic run`` computes for one scenario (see :func:`study`).

    Attributes
    ----------
    scenario : Scenario
    net : RoadNetwork
    loads : LoadsResult
        Analytic loads ξ per pair and in total.
    runs : list of SimResult or None
        One per replication (None with ``simulation=False``).
    validation : Validation or None
        Empirical against analytic loads (None without runs).
    studies : localization.study.Studies or None
        Path studies (None when the scenario has no ``localization``); ``studies.warnings``
        lists paths that leave their road sections.
    critical : list of tuple or None
        Rows of ``critical_points.csv``, most critical first.
    timings : dict
        Wall-clock seconds per stage (loads, simulation, validation, localization, planning).
    """

    scenario: Scenario
    net: RoadNetwork
    loads: LoadsResult
    runs: list[SimResult] | None = None
    validation: Any = None
    studies: Any = None
    critical: list[tuple] | None = None
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def warnings(self) -> list[str]:
        """The simulation's and the path studies' warnings (what the CLI prints on stderr)."""
        out = [w for r in self.runs or [] for w in r.warnings]
        return out + list(getattr(self.studies, "warnings", None) or [])


def _stage(exc: BudgetExceeded, where: str) -> BudgetExceeded:
    if not getattr(exc, "field", None):
        exc.field = where  # the scenario section to name in the one-line error
    return exc


def study(
    scenario: Scenario,
    net: RoadNetwork | None = None,
    *,
    simulation: bool = True,
    workers: int = 1,
    progress: Callable[[str, float, float | None], None] | None = None,
) -> Study:
    """Compute what ``robotraffic run`` reports: loads, runs, validation, path studies, critical points.

    The command line's ``run`` is this function followed by :func:`write_report`.

    Parameters
    ----------
    scenario : Scenario
    net : RoadNetwork, optional
        Built from the scenario when not given.
    simulation : bool
        False: analytic loads, path studies and critical points only (no runs, no validation).
    workers : int
        Processes for the replications (the results do not depend on it).
    progress : callable, optional
        ``progress(stage, done, total)`` as the work advances; stage is ``"analytic loads"``
        (done/total pairs), ``"simulation"`` (simulated seconds over all replications),
        ``"path studies"`` or ``"planning"`` (total None: no measure of the work).

    Returns
    -------
    Study

    Raises
    ------
    BudgetExceeded
        A work limit of ``scenario.limits``; its ``field`` attribute names the scenario
        section (``loads``, ``simulation`` or ``localization``).

    Examples
    --------
    >>> import yaml, robotraffic
    >>> doc = yaml.safe_load(open("scenarios/paper-two-docks.yaml"))
    >>> doc["simulation"] = {"duration": 600}
    >>> st = robotraffic.study(robotraffic.parse_scenario(doc))
    >>> st.loads.rule, len(st.runs), st.studies is None
    ('edge-simple', 1, True)
    >>> st.runs[0].trips_frame(st.net)[["origin", "destination"]].drop_duplicates().values.tolist()
    [['A', 'C']]
    >>> sorted({row[0] for row in st.critical})       # critical points: sections and crossings
    ['node', 'section']
    """
    net = net if net is not None else RoadNetwork(scenario)
    say = progress or (lambda stage, done, total: None)
    timings: dict[str, float] = {}
    t0 = time.monotonic()
    n_pairs = len(scenario.od_pairs())
    say("analytic loads", 0, n_pairs)
    try:
        res = analytic_loads(scenario, net, progress=lambda done, total, pair: say("analytic loads", done, total))
    except BudgetExceeded as exc:
        raise _stage(exc, "loads") from None
    timings["loads"] = time.monotonic() - t0
    out = Study(scenario, net, res, timings=timings)
    if simulation:
        from .sim import run_replications

        reps = scenario.simulation.replications
        end = scenario.simulation.effective_duration
        say("simulation", 0, reps * (end or 1))
        t1 = time.monotonic()
        try:
            out.runs = run_replications(
                scenario, net, workers=workers,
                progress=lambda rep, now: say("simulation", rep * (end or 1) + (now if end else 1), reps * (end or 1)))
        except BudgetExceeded as exc:
            raise _stage(exc, "simulation") from None
        timings["simulation"] = time.monotonic() - t1
        t2 = time.monotonic()
        try:
            out.validation = validate(scenario, net, out.runs, res)
        except BudgetExceeded as exc:
            raise _stage(exc, "loads") from None
        timings["validation"] = time.monotonic() - t2
    if scenario.localization is not None:
        from .localization.study import run_studies

        say("path studies", 0, None)
        t3 = time.monotonic()
        try:
            out.studies = run_studies(scenario, net)
        except BudgetExceeded as exc:
            raise _stage(exc, "localization") from None
        timings["localization"] = time.monotonic() - t3
    say("planning", 0, None)
    t4 = time.monotonic()
    out.critical = critical_points(scenario, net, res)
    timings["planning"] = time.monotonic() - t4
    return out


def critical_points(scenario: Scenario, net: RoadNetwork | None = None, loads: LoadsResult | None = None) -> list[tuple]:
    """Critical points: road sections and crossings ranked by load × violation probability.

    The rows of ``critical_points.csv`` (element_type, element, xi, p_violation, score,
    recommendation), most critical first; :func:`robotraffic.planning.critical_points` with
    the analytic loads computed when not given.

    Parameters
    ----------
    scenario : Scenario
    net : RoadNetwork, optional
        Built from the scenario when not given.
    loads : LoadsResult, optional
        The analytic loads ξ weighting each element; computed when not given.

    Returns
    -------
    list of tuple
        (element_type, element, xi, p_violation, score, recommendation), highest score first.

    Examples
    --------
    >>> from robotraffic import critical_points, load_scenario
    >>> rows = critical_points(load_scenario("scenarios/paper-two-docks.yaml"))
    >>> len(rows), len(rows[0])                       # 14 sections and 7 crossings, 6 columns
    (21, 6)
    >>> scores = [r[4] for r in rows]
    >>> scores == sorted(scores, reverse=True)
    True
    """
    from .planning import critical_points as _critical

    net = net if net is not None else RoadNetwork(scenario)
    loads = loads if loads is not None else analytic_loads(scenario, net)
    return _critical(scenario, net, loads)


def write_report(
    folder: str | Path,
    result: Study,
    *,
    figures: bool = True,
    scenario_file: str | None = None,
    argv: list[str] | None = None,
    replay: bool = False,
) -> Path:
    """Write the report folder of a :class:`Study` (what ``robotraffic run`` writes), atomically.

    Parameters
    ----------
    folder : path-like
        The report folder; replaced as a whole (written to a temporary folder and renamed).
    result : Study
        From :func:`study`.
    figures : bool
        False: no PNG figures (faster).
    scenario_file : str, optional
        Recorded in ``manifest.json`` with its sha256.
    argv : list of str, optional
        The command line recorded in ``manifest.json`` and in the summary's "Reproduce".
    replay : bool
        Also ``replay.html`` and ``figures/replay.gif`` (``run --replay``); the study's runs
        must have recorded their hops (``simulation.record: [hops]``, docs/replay.md).

    Returns
    -------
    pathlib.Path
        The folder.

    Examples
    --------
    >>> import tempfile, yaml, robotraffic
    >>> doc = yaml.safe_load(open("scenarios/paper-two-docks.yaml"))
    >>> doc["simulation"] = {"duration": 300}
    >>> st = robotraffic.study(robotraffic.parse_scenario(doc))
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     folder = robotraffic.write_report(Path(tmp) / "report", st, figures=False)
    ...     [(folder / f).is_file() for f in ("summary.md", "trips.csv", "edge_loads.csv", "critical_points.csv")]
    [True, True, True, True]
    """
    from .report import write_report as _write

    return _write(folder, result.scenario, result.net, result.loads, scenario_file=scenario_file, argv=argv or [],
                  figures=figures, sim_results=result.runs, validation=result.validation, studies=result.studies,
                  critical=result.critical, timings=result.timings, replay=replay)
