"""The ``robotraffic`` command line (typer). DESIGN §4.

Exit codes: 0 success, 2 bad input (one line ``robotraffic: error: FILE: FIELD.PATH: what is
wrong``, no traceback), 1 internal error (set ``ROBOTRAFFIC_DEBUG=1`` for the traceback).
"""

from __future__ import annotations

import json
import os
import re
import sys
import time
import traceback
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Optional

import typer
from rich.console import Console

from .errors import BudgetExceeded, ScenarioError

if TYPE_CHECKING:  # pydantic and the models load with the first command that reads a scenario
    from rich.progress import Progress

    from .scenario import Scenario

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    help="Traffic loads, fleet simulation and position error of mobile robots.",
    pretty_exceptions_enable=False,
)
err = Console(stderr=True)
out = Console(soft_wrap=True)  # lines stay whole when piped (grep, logs)


class _BadInput(Exception):
    def __init__(self, line: str):
        self.line = line


class _ExitCode(Exception):
    def __init__(self, code: int):
        self.code = code


ScenarioArg = Annotated[Path, typer.Argument(help="scenario YAML file")]
OutOpt = Annotated[Optional[Path], typer.Option("--out", help="report folder (default reports/<name>)")]
NoFiguresOpt = Annotated[bool, typer.Option("--no-figures", help="skip the PNG figures")]
NoCongestionOpt = Annotated[bool, typer.Option(
    "--no-congestion", help="skip the congestion models (the fixed point's predicted loads, waits and trip times, "
    "and the measured-q loads of validation.csv): minutes on some fleets where the simulation takes seconds")]
SetOpt = Annotated[Optional[list[str]], typer.Option(
    "--set", metavar="KEY=VALUE", help="change one setting for this command (a dotted scenario key, as sweep's: "
    "simulation.arrival_rate=0.2, network.edges.A-B.lanes=2); repeat for more; the summary names them")]


def _load(path: Path) -> Scenario:
    from .scenario import load_scenario

    return load_scenario(path)


def _name_file(exc: ScenarioError, scenario: Path) -> None:
    """An error of a ``--set`` option names the scenario file first, as every other error does
    (``FILE: --set KEY=V1,V2: 0.05 is given twice``)."""
    if not exc.file:
        exc.file = str(scenario)
    elif exc.file.startswith("--set"):
        exc.file = f"{scenario}: {exc.file}"


def _settings(sc: Scenario, scenario: Path, texts: list[str] | None, command: str,
              options: dict[str, tuple[str, object]] | None = None) -> tuple[Scenario, list]:
    """The scenario with ``--set KEY=VALUE`` options applied (``sweep.apply_settings``), and the changes
    (key, the file's value or None, the value) for the summary; one value per key (several are a sweep).
    ``options``: the command's own options that set a key too (``{"--seed": ("seed", value or None)}``): given
    with a ``--set`` of that key they are refused (the option would win under a summary naming the --set)."""
    if not texts:
        return sc, []
    keys = {t.partition("=")[0].strip() for t in texts}
    for opt, (key, value) in (options or {}).items():
        if value is not None and key in keys:
            raise _BadInput(f"{scenario}: {opt}: --set {key} sets it too; give one of them")
    from .sweep import apply_settings, parse_grid

    for text in texts:  # one value each: the sweep's wording (KEY=V1,V2, "add replications") would mislead here
        key, eq, vals = text.partition("=")
        if not eq:
            raise _BadInput(f"{scenario}: --set {text}: expected KEY=VALUE (no '=')")
        n = len(vals.split(","))
        if n > 1:
            raise _BadInput(f"{scenario}: --set {key.strip()}: {command} takes one value per key (got {n}); "
                            "`robotraffic sweep` runs several")

    try:
        grid = parse_grid(texts)
    except ScenarioError as exc:
        _name_file(exc, scenario)
        exc.message = exc.message.replace("give its values in one", "give it once")
        raise
    try:
        new, changes = apply_settings(sc, {k: v[0] for k, v in grid.items()}, file=str(scenario))
    except ScenarioError as exc:
        _name_file(exc, scenario)
        raise
    fleet = new.simulation.mode == "fleet"
    for k, _, _ in changes:  # valid, but a stranger's open-mode --set simulation.fleet.robots went unsaid
        if k.startswith("simulation.fleet.") and not fleet:
            _warn(f"--set {k}: open mode has no fleet, so this changes nothing")
        elif k == "simulation.arrival_rate" and fleet and new.simulation.fleet.backlog:
            _warn(f"--set {k}: with simulation.fleet.backlog the robots draw their tasks as they free up, so the "
                  "arrival rate changes nothing")
    return new, changes


def _override(sc: Scenario, scenario: Path, options: dict[str, tuple[tuple[str, ...], object]]) -> Scenario:
    """Apply command-line options to the scenario and validate the result like the file itself.

    ``options``: option name -> (field path in the scenario, value or None to leave the file's).
    A value that the file would not accept is bad input naming the option
    (``FILE: --seed: Input should be greater than or equal to 0``).
    """
    given = {opt: (loc, v) for opt, (loc, v) in options.items() if v is not None}
    if not given:
        return sc
    from .scenario import parse_scenario

    doc = sc.model_dump(by_alias=True, exclude_none=True)
    for loc, v in given.values():
        node = doc
        for part in loc[:-1]:
            node = node.setdefault(part, {})
        node[loc[-1]] = v
    try:
        return parse_scenario(doc, file=str(scenario))
    except ScenarioError as exc:
        for opt, (loc, v) in given.items():
            if tuple(exc.path[: len(loc)]) == loc:
                exc.path = (opt,)
                exc.message = f"{exc.message} (got {v!r})"
                break
        else:
            exc.message += " (after applying " + ", ".join(f"{o} {v}" for o, (_, v) in given.items()) + ")"
        raise


def _changes_words(changes: list) -> str:
    """``--set simulation.arrival_rate=0.2 (the file: 0.1)``, joined: what ``check`` prints."""
    from .sweep import setting_words, was_words

    return ", ".join(f"--set {k}={setting_words(v)} ({was_words(was, v)})" for k, was, v in changes)


_NUMBER_TEXT = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")


def _count(n: int, word: str, plural: str | None = None) -> str:
    """``1 obstacle``, ``3 obstacles``."""
    return f"{n} {word if n == 1 else (plural or word + 's')}"


def _positive(scenario: Path, option: str, value: float | None) -> None:
    if value is not None and not (value > 0 and value != float("inf")):
        raise _BadInput(f"{scenario}: {option}: must be a positive finite number, not {value!r}")


def _dest(scenario: Path, dest: Path, option: str = "--out") -> Path:
    """The report folder, checked before any work: it may exist only as a folder, and must be creatable."""
    dest = Path(dest)
    if dest.exists() and not dest.is_dir():
        raise _BadInput(f"{scenario}: {option}: {dest} is a file, not a report folder; give a folder")
    from .report.folder import not_replaceable

    why = not_replaceable(dest)
    if why:
        raise _BadInput(f"{scenario}: {option}: {why}")
    parent = dest.absolute().parent
    for up in (parent, *parent.parents):  # a file where a folder of the path should be
        if up.exists():
            if not up.is_dir():
                raise _BadInput(f"{scenario}: {option}: {up} is a file, not a folder")
            break
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise _BadInput(f"{scenario}: {option}: cannot create {parent}: {exc.strerror or exc}") from None
    # the report is built in a temporary sibling folder and renamed into place: try that now, before any
    # work (os.access does not tell, e.g. for root in /proc)
    import tempfile

    from .report.folder import TMP_PREFIX

    try:
        probe = tempfile.mkdtemp(prefix=f"{TMP_PREFIX}{os.getpid()}-", dir=parent)
        os.rmdir(probe)
    except OSError as exc:
        raise _BadInput(f"{scenario}: {option}: cannot create a report folder in {parent} "
                        f"({exc.strerror or exc})") from None
    return dest


def dijkstra_paths(succ: dict[str, dict[str, dict[str, float]]], source: str) -> dict[str, list[str]]:
    """Shortest ways by ``weight`` from ``source`` to every reachable node: node lists.

    The algorithm of ``networkx.single_source_dijkstra_path`` step for step (a heap of
    (distance, insertion count, node); a node's way is replaced only by a strictly shorter
    one), so ties between equal ways are broken the same way (tested against networkx).
    ``succ``: tail -> head -> edge data, in networkx's adjacency order.
    """
    import heapq
    from itertools import count

    dist: dict[str, float] = {}
    seen: dict[str, float] = {source: 0}
    pred: dict[str, str] = {}
    c = count()
    fringe: list = [(0, next(c), source)]
    while fringe:
        d_v, _, v = heapq.heappop(fringe)
        if v in dist:
            continue
        dist[v] = d_v
        for u, e in succ.get(v, {}).items():
            vu = d_v + e.get("weight", 1)
            if u in dist:
                continue
            if u not in seen or vu < seen[u]:
                seen[u] = vu
                heapq.heappush(fringe, (vu, next(c), u))
                pred[u] = v
    paths = {source: [source]}
    for v in list(dist)[1:]:
        paths[v] = paths[pred[v]] + [v]
    return paths


def work_estimate(sc: Scenario) -> tuple[float, str]:
    """About how many section traversals (hops) one replication needs, and how that was reckoned.

    Open mode: trips (arrival rate × duration, or ``trips``) × the demand-weighted number of
    sections on the shortest way. Fleet mode adds the empty trip from a destination to the next
    origin; with a backlog the robots never idle: robots × duration × hops per task cycle / cycle
    time (driving at speed, crossing time per hop, dwell). Cheap: one Dijkstra per dock.
    """
    import math

    from .scenario import DirectedWeight

    nodes = {n.id: n for n in sc.network.nodes}
    g: dict[str, dict[str, dict[str, float]]] = {}  # tail -> head -> {weight, time}, as a networkx DiGraph
    for e in sc.network.edges:
        a, b = nodes[e.from_], nodes[e.to]
        length = e.length if e.length is not None else math.hypot(a.x - b.x, a.y - b.y)
        w = e.weight if e.weight is not None else length
        wf, wb = (w.forward, w.backward) if isinstance(w, DirectedWeight) else (w, w)
        v = min(sc.simulation.speed, e.speed_limit or math.inf)
        g.setdefault(e.from_, {}).setdefault(e.to, {}).update(weight=wf, time=length / v)
        g.setdefault(e.to, {})
        if not e.oneway:
            g[e.to].setdefault(e.from_, {}).update(weight=wb, time=length / v)
    pairs = sc.od_pairs()
    docks = {a for a, _, _ in pairs} | {b for _, b, _ in pairs}
    paths = {d: dijkstra_paths(g, d) for d in docks}

    def hops_and_time(a: str, b: str) -> tuple[float, float]:
        p = paths[a].get(b)
        if p is None or len(p) < 2:
            return 0.0, 0.0
        t = sum(g[u][v]["time"] for u, v in zip(p, p[1:])) + (len(p) - 1) * sc.simulation.crossing_time
        return float(len(p) - 1), t

    loaded = [(s, *hops_and_time(a, b)) for a, b, s in pairs]
    per_task, task_time = sum(s * h for s, h, _ in loaded), sum(s * t for s, _, t in loaded)
    sim = sc.simulation
    fleet = sim.mode == "fleet"
    if fleet:  # the empty trip: from the destination of one task to the origin of the next
        origin_share: dict[str, float] = {}
        for a, _, s in pairs:
            origin_share[a] = origin_share.get(a, 0.0) + s
        for _, b, s in pairs:
            for a, so in origin_share.items():
                h, t = hops_and_time(b, a)
                per_task += s * so * h
                task_time += s * so * t
    if sim.trips is not None:
        return sim.trips * per_task, f"{sim.trips} trips × {per_task:.1f} sections per {'task' if fleet else 'trip'}"
    duration = sim.effective_duration or 0.0
    if fleet and sim.fleet.backlog:
        cycle = task_time + sim.dwell
        per_robot = duration * per_task / cycle if cycle > 0 else 0.0
        return sim.fleet.robots * per_robot, (
            f"{sim.fleet.robots} robots × {_count_words(duration)} s / {cycle:.1f} s per task cycle × {per_task:.1f} sections "
            "(backlog: the robots never idle)")
    return sim.arrival_rate * duration * per_task, (
        f"arrival rate {sim.arrival_rate:g}/s × {_count_words(duration)} s × {per_task:.1f} sections per "
        + ("task, empty trip included" if fleet else "trip"))


def _workers_used(workers: int, res) -> int:
    """The processes a sweep ran: ``--workers``, but no more than its runs (the executor starts no more)."""
    return max(1, min(workers, len(res.runs) + len(res.failures)))


def _count_words(x: float) -> str:
    """A count for a sentence: with thousands separators, or in exponent form past a quadrillion (a 300-digit
    hop count is no one's number)."""
    return f"{x:,.0f}" if x < 1e15 else f"{x:.3g}"


def _work_line(sc: Scenario) -> tuple[float, str]:
    hops, how = work_estimate(sc)
    reps = sc.simulation.replications
    line = (f"about {_count_words(hops)} section traversals (hops) per replication ({how})"
            + (f", {reps} replications" if reps > 1 else "") + f"; limits.max_hops {sc.limits.max_hops:,}")
    return hops, line


def _refuse_over_budget(sc: Scenario, scenario: Path, where: str = "") -> None:
    """Bad input, before any work, when the work estimate (:func:`work_estimate`, the one ``check``
    prints) exceeds ``limits.max_hops``: a saturated network serves few trips, so the engine's own
    hop limit might never be reached while the arrivals pile up for minutes. ``where``: the sweep
    point (``--set KEY=VALUE``) the scenario is, said in the message."""
    hops, how = work_estimate(sc)
    limit = sc.limits.max_hops
    if not hops > limit:
        return
    sim = sc.simulation
    if sim.trips is not None:
        field, advice = "simulation.trips", "lower simulation.trips, or raise limits.max_hops"
    elif sim.mode == "fleet" and sim.fleet.backlog:
        field, advice = "simulation.duration", "shorten the duration or use fewer robots, or raise limits.max_hops"
    else:
        field, advice = ("simulation.arrival_rate × simulation.duration",
                         "lower the rate or the duration, or raise limits.max_hops")
    raise _BadInput(f"{scenario}: {field}: {where}{how}: about {_count_words(hops)} hops per replication > "
                    f"limits.max_hops={limit:,}; {advice}")


def _refuse_too_many_runs(sc: Scenario, scenario: Path, points: int = 1, per_point: int | None = None,
                          what: str = "") -> None:
    """Bad input, before any work, when ``points`` × replications exceeds ``limits.max_runs`` (a billion
    replications filled 20 GB with the sweep's task list before the first run). ``per_point``: the
    replications a point may reach (``--max-replications``), default ``simulation.replications``."""
    reps = sc.simulation.replications if per_point is None else per_point
    runs, limit = points * reps, sc.limits.max_runs
    if runs <= limit:
        return
    field = "--max-replications" if per_point is not None else "--replications (simulation.replications)"
    how = f"{points:,} {what or 'points'} × {reps:,} replications = {runs:,} runs" if points > 1 else f"{runs:,} replications"
    raise _BadInput(f"{scenario}: {field}: {how} > limits.max_runs={limit:,}; give fewer, or raise limits.max_runs")


def _expand(sc: Scenario, scenario: Path, grid: dict) -> list[tuple[dict, dict]]:
    """``sweep.expand_grid`` with a refused value reported against the scenario file (before the
    progress bar starts)."""
    from .sweep import expand_grid

    try:
        return expand_grid(sc, grid, file=str(scenario))
    except ScenarioError as exc:
        _name_file(exc, scenario)
        raise


def _refuse_grid_over_budget(scenario: Path, points: list[tuple[dict, dict]], robots: bool = False) -> None:
    """:func:`_refuse_over_budget` for every point of a sweep's grid (``sweep.expand_grid``'s points,
    each with its own estimate); ``robots``: the grid is fleet-size's ``--robots``, named so."""
    from .scenario import parse_scenario

    for params, doc in points:
        where = (f"at --robots {next(iter(params.values()))}: " if robots
                 else "at --set " + ", ".join(f"{k}={v}" for k, v in params.items()) + ": ")
        _refuse_over_budget(parse_scenario(doc, file=str(scenario)), scenario, where)


def _default_out(scenario: Scenario) -> Path:
    return Path("reports") / scenario.name


def _progress() -> Progress:
    from rich.progress import BarColumn, Progress, ProgressColumn, TextColumn, TimeElapsedColumn
    from rich.text import Text

    class _Count(ProgressColumn):
        """``done/total`` of a stage; nothing for a stage without a known total (never ``0/None``)."""

        def render(self, task) -> Text:
            if task.total is None:
                return Text("")
            return Text(f"{task.completed:,.0f}/{task.total:,.0f}")

    return Progress(
        TextColumn("[progress.description]{task.description}"), BarColumn(), _Count(),
        TimeElapsedColumn(), console=err, transient=True, disable=not err.is_terminal,
    )


def _budget(file: Path, section: str, exc: BudgetExceeded) -> _BadInput:
    return _BadInput(f"{file}: {section}: {exc}")


def _analytic(sc: Scenario, net, scenario: Path, prog: Progress):
    """Analytic loads (through the study's loads cache) with a progress bar over the OD pairs;
    budgets become bad input."""
    from .study import scenario_loads

    task = prog.add_task("analytic loads", total=len(sc.od_pairs()))
    try:
        return scenario_loads(sc, net, progress=lambda done, total, pair: prog.update(task, completed=done))
    except BudgetExceeded as exc:
        raise _budget(scenario, "loads", exc) from None


def _study(sc: Scenario, net, scenario: Path, prog: Progress, **kwargs):
    """:func:`robotraffic.study.study` with a progress bar per stage; budgets become bad input."""
    from .study import study

    tasks: dict[str, object] = {}

    def advance(stage: str, done: float, total: float | None) -> None:
        if stage not in tasks:
            tasks[stage] = prog.add_task(stage, total=total)
        prog.update(tasks[stage], completed=done, total=total)

    try:
        return study(sc, net, progress=advance, notice=lambda line: prog.console.print(line, highlight=False,
                                                                                        soft_wrap=True), **kwargs)
    except BudgetExceeded as exc:
        raise _budget(scenario, getattr(exc, "field", None) or "loads", exc) from None


def _refuse_study_budget(sc: Scenario, scenario: Path, maps: bool = True) -> None:
    """Bad input, before any work, when a path study or its map matrix would pass ``limits``
    (:func:`robotraffic.localization.study.check_study_budgets`)."""
    from .localization.study import check_study_budgets

    try:
        check_study_budgets(sc, maps=maps)
    except BudgetExceeded as exc:
        raise _BadInput(f"{scenario}: {exc}") from None


def _layout_notes(sc: Scenario) -> list[str]:
    """One line per geometry finding — sections crossing away from a shared node, obstacles on the road or hiding
    a landmark (:func:`robotraffic.layout_checks.layout_notes`) — and per implausible simulation setting
    (:func:`robotraffic.layout_checks.simulation_notes`)."""
    from .layout_checks import demand_notes, layout_notes, localization_notes, simulation_notes

    return layout_notes(sc.network) + demand_notes(sc) + simulation_notes(sc) + localization_notes(sc)


def _warn_studies(studies) -> None:
    """Paths that leave their road sections, on stderr (the summary has them too)."""
    for w in getattr(studies, "warnings", None) or []:
        _warn(w)


def _print_loads_estimate(sc: Scenario) -> None:
    """``check``'s line on the loads' time: the estimate ``loads`` and ``run`` make before their work
    (:func:`robotraffic.loads.budget.estimate_loads`; it probes a few pairs, so it takes seconds on a large
    layout)."""
    from .loads.budget import estimate_loads
    from .network import RoadNetwork

    try:
        with err.status("estimating the loads' time ..."):
            est = estimate_loads(sc, RoadNetwork(sc))
    except BudgetExceeded as exc:
        out.print(f"  loads estimate: [yellow]not made[/yellow]: {exc}", highlight=False, soft_wrap=True)
        return
    out.print(f"  loads estimate: {est.describe()}; limits.loads_seconds {est.limit:g}", highlight=False,
              soft_wrap=True)
    if est.exceeds:
        out.print(f"  [yellow]note[/yellow]: that is more than limits.loads_seconds={est.limit:g}: loads and run refuse "
                  f"this scenario ({est.advice()})", highlight=False, soft_wrap=True)


@app.command()
def check(scenario: Annotated[Path, typer.Argument(help="scenario YAML file")], set_: SetOpt = None) -> None:
    """Validate a scenario file and print a summary."""
    sc, changes = _settings(_load(scenario), scenario, set_, "check")
    _refuse_study_budget(sc, scenario)
    net = sc.network
    docks = sum(1 for n in net.nodes if n.kind == "dock")
    out.print(f"[bold]{scenario}[/bold]: valid scenario '{sc.name}' (seed {sc.seed})"
              + (f" with {_changes_words(changes)}" if changes else ""), soft_wrap=True)
    out.print(f"  network: {_count(len(net.nodes), 'node')} ({_count(docks, 'dock')}), "
              f"{_count(len(net.edges), 'road section')}, {_count(len(net.obstacles), 'obstacle')}, "
              f"{_count(len(net.landmarks), 'landmark')}")
    touched = {e.from_ for e in net.edges} | {e.to for e in net.edges}
    alone = [n.id for n in net.nodes if n.id not in touched]
    if alone:
        out.print(f"  [yellow]note[/yellow]: {len(alone)} node(s) without any road section (no robot can reach them): "
                  + ", ".join(alone[:10]) + (" ..." if len(alone) > 10 else ""))
    for line in _layout_notes(sc):
        out.print(f"  [yellow]note[/yellow]: {line}", highlight=False, soft_wrap=True)
    pairs = sc.od_pairs()
    out.print(f"  demand: {len(pairs)} origin-destination pairs"
              + ("" if sc.demand else " (every ordered pair of docks, equal shares)"))
    out.print(f"  loads: rule {sc.loads.rule}, method {sc.loads.method}")
    sim = sc.simulation
    stop = f"{sim.trips} trips" if sim.trips else f"{sim.effective_duration:g} s"
    out.print(f"  simulation: {sim.mode} mode ({sim.traffic_words}), {stop}, routing {sim.routing}, "
              f"traffic control {sim.traffic_control}")
    if sim.traffic_control == "avoid-deadlocks":
        from .sim.control import guarantee_problems, guarantee_remedy

        problems = guarantee_problems(sc)
        if problems:
            out.print("  traffic control: avoid-deadlocks, [yellow]outside its guarantee[/yellow] (docs/simulation.md): "
                      + "; ".join(problems) + f"; the gridlock watchdog (stall_timeout {sim.stall_timeout:g} s, "
                      f"on_gridlock {sim.on_gridlock}) stays the safety net; {guarantee_remedy(sim.on_gridlock)}", soft_wrap=True)
        else:
            out.print("  traffic control: avoid-deadlocks, inside its guarantee (no circular wait can form)",
                      soft_wrap=True)
    else:
        out.print(f"  traffic control: hold-and-wait: deadlocks can form; each is detected when it closes and "
                  f"resolved by re-routing or else "
                  f"{'ends the run' if sim.on_gridlock == 'halt' else 'cleared by an operator move'} "
                  f"(on_gridlock {sim.on_gridlock}) "
                  f"(watchdog: stall_timeout {sim.stall_timeout:g} s)", soft_wrap=True)
    hops, work = _work_line(sc)
    out.print(f"  work: {work}", highlight=False, soft_wrap=True)
    if hops > sc.limits.max_hops:
        out.print(f"  [yellow]note[/yellow]: that is more than limits.max_hops={sc.limits.max_hops:,}: run, sweep and "
                  "fleet-size refuse this scenario (lower the rate or duration, or raise limits.max_hops)",
                  highlight=False, soft_wrap=True)
    _print_loads_estimate(sc)
    if sc.robot is not None:
        out.print(f"  robot: error model {sc.robot.error_model}, fix {sc.robot.fix}")
    if sc.localization is not None:
        out.print(f"  localization: {_count(len(sc.localization.paths), 'path study', 'path studies')}")


@app.command()
def schema() -> None:
    """Print the JSON Schema of the scenario format."""
    from .scenario import scenario_schema

    sys.stdout.write(json.dumps(scenario_schema(), indent=2) + "\n")


@app.command()
def loads(
    scenario: ScenarioArg,
    out_dir: OutOpt = None,
    no_figures: NoFiguresOpt = False,
    set_: SetOpt = None,
    no_congestion: NoCongestionOpt = False,
) -> None:
    """Analytic loads ξ only: per-pair and demand-weighted node and section loads."""
    from .network import RoadNetwork
    from .report import loads_map_values, write_report
    from .report.figure_worker import draft_loads_map, loads_map_early, overlapped

    with overlapped(not no_figures):  # matplotlib loads in a helper process while the loads are computed
        sc, changes = _settings(_load(scenario), scenario, set_, "loads")
        dest = _dest(scenario, out_dir or _default_out(sc))
        net = RoadNetwork(sc)
        if not no_figures:
            draft_loads_map(sc, net)  # the helper (if any) draws the map's static part meanwhile
        pairs = sc.od_pairs()
        t0 = time.monotonic()

        def early_map(res) -> None:  # the helper (if any) draws the map while the rules are compared
            loads_map_early(sc, net, *loads_map_values(sc, net, res))

        with _progress() as prog:
            st = _study(sc, net, scenario, prog, simulation=False, localization=False, planning=False,
                        on_loads=None if no_figures else early_map, congestion=not no_congestion)
        write_report(dest, st, scenario_file=str(scenario), argv=sys.argv[1:], figures=not no_figures,
                     settings=changes)
        _warn_saturation(st)
    out.print(f"loads ({st.loads.rule}) for {_count(len(pairs), 'pair')} in {time.monotonic() - t0:.2f} s -> {dest}/summary.md")


@app.command()
def uncertainty(
    scenario: ScenarioArg,
    out_dir: OutOpt = None,
    no_figures: NoFiguresOpt = False,
    set_: SetOpt = None,
) -> None:
    """Path studies of §3 only: σ along the paths, map matrices, speed limits."""
    from .network import RoadNetwork
    from .report import write_report

    sc, changes = _settings(_load(scenario), scenario, set_, "uncertainty")
    dest = _dest(scenario, out_dir or _default_out(sc))
    if sc.localization is None or not sc.localization.paths:
        raise _BadInput(f"{scenario}: localization.paths: no path studies in this scenario")
    _refuse_study_budget(sc, scenario)
    from .layout_checks import layout_notes, localization_notes

    for line in layout_notes(sc.network) + localization_notes(sc):  # as run warns them (and the summary says)
        _warn(line)
    net = RoadNetwork(sc)
    t0 = time.monotonic()
    with _progress() as prog:
        st = _study(sc, net, scenario, prog, loads=False, simulation=False, localization=True, planning=False)
    studies = st.studies
    write_report(dest, st, scenario_file=str(scenario), argv=sys.argv[1:], figures=not no_figures, settings=changes)
    _warn_studies(studies)
    out.print(f"{_count(len(studies.results), 'path study', 'path studies')} in {time.monotonic() - t0:.1f} s "
              f"-> {dest}/summary.md")


@app.command()
def run(
    scenario: ScenarioArg,
    out_dir: OutOpt = None,
    seed: Annotated[Optional[int], typer.Option("--seed", help="override the scenario's seed")] = None,
    replications: Annotated[Optional[int], typer.Option("--replications", help="override simulation.replications")] = None,
    workers: Annotated[int, typer.Option("--workers", min=1, help="processes for the replications")] = 1,
    overlay: Annotated[Optional[Path], typer.Option("--overlay", help="speed-limit overlay (speed_limits_overlay.yaml)")] = None,
    replay: Annotated[bool, typer.Option("--replay", help="also hops.csv, replay.html and figures/replay.gif "
                                         "(docs/replay.md)")] = False,
    no_figures: NoFiguresOpt = False,
    set_: SetOpt = None,
    no_congestion: NoCongestionOpt = False,
) -> None:
    """Analytic loads, the fleet simulation and the validation of one against the other."""
    from .network import RoadNetwork
    from .report import write_report

    sc, changes = _settings(_load(scenario), scenario, set_, "run", options={
        "--seed": ("seed", seed), "--replications": ("simulation.replications", replications)})
    dest = _dest(scenario, out_dir or _default_out(sc))
    applied = None
    if overlay is not None:
        from .scenario import load_overlay

        sc, caps = load_overlay(sc, overlay, file=str(scenario))
        applied = (str(overlay), caps)
    sc = _override(sc, scenario, {"--seed": (("seed",), seed),
                                  "--replications": (("simulation", "replications"), replications),
                                  "--replay": (("simulation", "record"),
                                               ["hops"] if replay and "hops" not in sc.simulation.record else None)})
    _refuse_over_budget(sc, scenario)
    _refuse_too_many_runs(sc, scenario)
    _refuse_study_budget(sc, scenario)
    _, work = _work_line(sc)
    out.print(f"simulation work: {work}", highlight=False, soft_wrap=True)
    for line in _layout_notes(sc):
        _warn(line)
    net = RoadNetwork(sc)
    t0 = time.monotonic()
    with _progress() as prog:
        st = _study(sc, net, scenario, prog, workers=workers, congestion=not no_congestion)
    write_report(dest, st, scenario_file=str(scenario), argv=sys.argv[1:], figures=not no_figures, replay=replay,
                 overlay=applied, settings=changes)
    results, val, studies = st.runs, st.validation, st.studies
    _warn_replications(results)
    _warn_studies(studies)
    _warn_saturation(st, capped=len(applied[1]) if applied is not None else 0)
    from .report import STILL_OVER, caps_still_over

    still = caps_still_over(st, applied)
    if still:
        _warn(f"{STILL_OVER}: {still} (a landmark nearer their entry helps where no cap does: summary.md)")
    from .report.sim_tables import verdict_line

    done = sum(1 for r in results for t in r.trips if t[7] is not None)
    delivered = sum(len(r.delivered()) for r in results)
    measured = sum(1 for r in results for t in r.trips if t[7] is not None and t[6] >= sc.simulation.warmup)
    # the summary's words: delivered after the warm-up (throughput) and, of those, appeared after it (trip times)
    out.print(f"{done} trips completed in all, {delivered} delivered after the warm-up ({measured} of them appeared "
              f"after it: the trip times); {verdict_line(val, sc.simulation.routing)}; in {time.monotonic() - t0:.1f} s "
              f"-> {dest}/summary.md", highlight=False)
    if replay:
        out.print(f"replay: {dest}/replay.html (open it in a browser), {dest}/hops.csv"
                  + (" (no figures/replay.gif: --no-figures)" if no_figures else ""), highlight=False)


def _warn(line: str) -> None:
    err.print(f"robotraffic: warning: {line}", markup=False, highlight=False, soft_wrap=True)


def _warn_saturation(st, capped: int = 0) -> None:
    """What saturated (the simulation, the congestion fixed point), on stderr; the summary opens with it too.
    ``capped``: sections a speed-limit overlay capped."""
    from .report import saturation_notes

    for line in saturation_notes(st, capped=capped):
        _warn(line)


def _warn_replications(results) -> None:
    """The simulation's warnings on stderr; a frozen replication (halted or gridlocked) is one line."""
    from .report.sim_tables import frozen_line
    from .sim.records import halted_by

    for res_i in results:
        if res_i.frozen:
            prefix = f"replication {res_i.replication}: "
            halt = f"{halted_by(res_i.halt_reason)} at t={res_i.end_time:.1f} s: "
            detail = "; ".join(w.removeprefix(prefix).removeprefix(halt) for w in res_i.warnings
                               if w.startswith(prefix + halt))  # the rest is in the frozen line already
            _warn(frozen_line(res_i) + (f" ({detail})" if detail else ""))
            if res_i.starved_warning:  # robots that waited a stall_timeout while the others moved: not the halt's
                _warn(res_i.starved_warning)
            continue
        for w in res_i.warnings:
            _warn(w)


def _check_executor(scenario: Path, executor: str, scheduler: str | None = None) -> None:
    if executor not in ("local", "dask"):
        raise _BadInput(f"{scenario}: --executor: must be local or dask, not {executor!r}")
    if scheduler and executor != "dask":
        raise _BadInput(f"{scenario}: --scheduler: applies only with --executor dask (the local executor runs here)")
    if executor == "dask":
        try:
            import distributed  # noqa: F401
        except ImportError:
            raise _BadInput(f"{scenario}: --executor: dask is not installed; pip install 'robotraffic[dask]'") from None


@app.command(name="sweep")
def sweep_cmd(
    scenario: ScenarioArg,
    set_: Annotated[list[str], typer.Option("--set", help="KEY=V1,V2,... (dotted scenario key); repeat for a grid")],
    replications: Annotated[Optional[int], typer.Option("--replications", help="per point")] = None,
    workers: Annotated[int, typer.Option("--workers", min=1, help="processes (local) or LocalCluster workers")] = 1,
    executor: Annotated[str, typer.Option("--executor", help="local | dask")] = "local",
    scheduler: Annotated[Optional[str], typer.Option("--scheduler", help="dask scheduler address, e.g. tcp://host:8786")] = None,
    warmup: Annotated[str, typer.Option("--warmup", help="fixed (the scenario's warmup) | mser5")] = "fixed",
    target_halfwidth: Annotated[Optional[float], typer.Option("--target-halfwidth", help="add replications until the 95 % interval of --metric is at most ± this")] = None,
    metric: Annotated[Optional[str], typer.Option("--metric", help="metric for --target-halfwidth (default mean_wait)")] = None,
    max_replications: Annotated[Optional[int], typer.Option("--max-replications", min=2, help="with --target-halfwidth: at most this many per point (default 100)")] = None,
    out_dir: Annotated[Optional[Path], typer.Option("--out", help="report folder (default reports/<name>-sweep)")] = None,
    no_figures: NoFiguresOpt = False,
) -> None:
    """Replications over the factorial grid of --set values; sweep.csv and sweep_summary.csv."""
    from .report.sweep_report import write_sweep_report
    from .sweep import parse_grid, sweep

    sc = _load(scenario)
    dest = _dest(scenario, out_dir or Path("reports") / f"{sc.name}-sweep")
    sc = _override(sc, scenario, {"--replications": (("simulation", "replications"), replications)})
    _positive(scenario, "--target-halfwidth", target_halfwidth)
    if target_halfwidth is None and max_replications is not None:
        raise _BadInput(f"{scenario}: --max-replications: applies only with --target-halfwidth (the replications "
                        "it may add); give --replications for a fixed number")
    if target_halfwidth is None and metric is not None:
        raise _BadInput(f"{scenario}: --metric: applies only with --target-halfwidth (the metric whose interval it "
                        "narrows); sweep.csv has every metric anyway")
    metric = "mean_wait" if metric is None else metric
    max_replications = 100 if max_replications is None else max_replications
    if target_halfwidth is not None and sc.simulation.replications > max_replications:
        raise _BadInput(f"{scenario}: --max-replications: {max_replications} is fewer than the "
                        f"{sc.simulation.replications} replications to start with (--replications or "
                        "simulation.replications)")
    _check_executor(scenario, executor, scheduler)
    try:
        grid = parse_grid(set_)
    except ScenarioError as exc:
        _name_file(exc, scenario)
        raise
    points = _expand(sc, scenario, grid)
    _refuse_too_many_runs(sc, scenario, len(points))
    if target_halfwidth is not None:
        _refuse_too_many_runs(sc, scenario, len(points), max_replications)
    _refuse_grid_over_budget(scenario, points)
    for line in _ineffective_keys(sc, grid):
        _warn(line)
    t0 = time.monotonic()
    with _progress() as prog:
        task = prog.add_task("sweep", total=None)
        try:
            res = sweep(sc, grid, replications, executor=executor, workers=workers, scheduler=scheduler,
                        warmup=warmup, target_halfwidth=target_halfwidth, target_metric=metric,
                        max_replications=max_replications, file=str(scenario),
                        progress=lambda done, total: prog.update(task, completed=done, total=total))
        except ScenarioError as exc:
            exc.file = str(scenario)
            raise
    write_sweep_report(dest, sc, res, argv=sys.argv[1:], figures=not no_figures, wall_seconds=time.monotonic() - t0,
                       executor=executor, workers=_workers_used(workers, res))
    for f in res.failures.to_dict("records"):
        what = ", ".join(f"{k}={v}" for k, v in f.items())
        err.print(f"robotraffic: warning: run failed: {what}", markup=False, highlight=False)
    from .report.sweep_report import collapse_lines, frozen_points, saturated_points

    for line in saturated_points(res, sc) + frozen_points(res):
        _warn(line)
    for line in collapse_lines(res, sc):
        _warn(f"collapse: {line}")
    from .report.sweep_report import target_line

    if res.target and res.target["missed"]:
        _warn(target_line(res))
    out.print(f"{_count(len(res.runs), 'run')}, {len(res.failures)} failed, in {time.monotonic() - t0:.1f} s -> {dest}/summary.md")
    if res.interrupted:
        err.print("robotraffic: interrupted; the finished runs are in sweep.csv", markup=False)
        raise _ExitCode(130)


def _ineffective_keys(sc: Scenario, grid: dict) -> list[str]:
    """Swept keys that change nothing in this scenario's simulation mode (unless the mode is swept too):
    ``simulation.fleet.*`` in open mode, ``simulation.arrival_rate`` in fleet mode with a backlog (the
    robots draw their tasks as they free up)."""
    keys = set(grid)
    modes = set(grid.get("simulation.mode", [sc.simulation.mode]))
    backlog = set(grid.get("simulation.fleet.backlog", [sc.simulation.fleet.backlog]))
    out = []
    if modes == {"open"}:
        out += [f"--set {k}: open mode has no fleet, so this changes nothing (replication r of every point "
                "uses the same random streams: the points repeat the same runs)" for k in sorted(keys) if k.startswith("simulation.fleet.")]
    out += [f"--set {k}: the sweep's columns come from the fleet simulation, and a path study of "
            "localization.paths is not part of it (`robotraffic uncertainty` runs them), so this changes nothing"
            for k in sorted(keys) if k.startswith("localization.paths")]
    if modes == {"fleet"} and backlog == {True} and "simulation.arrival_rate" in keys:
        out.append("--set simulation.arrival_rate: with simulation.fleet.backlog the robots draw their tasks as "
                   "they free up, so the arrival rate changes nothing (replication r of every point uses the same random streams: the points repeat the same runs)")
    return out


def _parse_robots(scenario: Path, text: str) -> list[int]:
    try:
        robots = [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        robots = []
    if not robots or any(n < 1 for n in robots):
        raise _BadInput(f"{scenario}: --robots: expected fleet sizes of at least 1 robot, e.g. 10,20,40, not {text!r}")
    twice = sorted({n for n in robots if robots.count(n) > 1})
    if twice:  # as sweep's --set: a value given twice is a mistake, not a wish for more replications
        raise _BadInput(f"{scenario}: --robots: {', '.join(map(str, twice))} is given twice; give each fleet size "
                        "once (--replications sets the runs per size)")
    return sorted(robots)


@app.command(name="fleet-size")
def fleet_size_cmd(
    scenario: ScenarioArg,
    robots: Annotated[str, typer.Option("--robots", help="fleet sizes to compare, e.g. 10,20,40")],
    replications: Annotated[Optional[int], typer.Option("--replications", help="per fleet size")] = None,
    workers: Annotated[int, typer.Option("--workers", min=1, help="processes (local) or LocalCluster workers")] = 1,
    executor: Annotated[str, typer.Option("--executor", help="local | dask")] = "local",
    scheduler: Annotated[Optional[str], typer.Option("--scheduler", help="dask scheduler address, e.g. tcp://host:8786")] = None,
    out_dir: Annotated[Optional[Path], typer.Option("--out", help="report folder (default reports/<name>-fleet-size)")] = None,
    no_figures: NoFiguresOpt = False,
    set_: SetOpt = None,
) -> None:
    """Tasks served per hour against fleet size (a sweep over simulation.fleet.robots): the knee and any collapse."""
    from .report.fleet_report import write_fleet_size_report
    from .sweep import FLEET_KEY, fleet_size_table, knee_and_collapse, sweep

    if any(t.partition("=")[0].strip() == FLEET_KEY for t in set_ or []):
        raise _BadInput(f"{scenario}: --set {FLEET_KEY}: --robots gives the fleet sizes")
    sc, changes = _settings(_load(scenario), scenario, set_, "fleet-size",
                            options={"--replications": ("simulation.replications", replications)})
    dest = _dest(scenario, out_dir or Path("reports") / f"{sc.name}-fleet-size")
    if sc.simulation.mode != "fleet":
        raise ScenarioError("fleet-size needs mode: fleet", ("simulation", "mode"), file=str(scenario))
    sc = _override(sc, scenario, {"--replications": (("simulation", "replications"), replications)})
    _check_executor(scenario, executor, scheduler)
    sizes = _parse_robots(scenario, robots)
    points = _expand(sc, scenario, {FLEET_KEY: sizes})
    _refuse_too_many_runs(sc, scenario, len(points), what="fleet sizes")
    _refuse_grid_over_budget(scenario, points, robots=True)
    t0 = time.monotonic()
    with _progress() as prog:
        task = prog.add_task("fleet sizes", total=None)
        try:
            res = sweep(sc, {FLEET_KEY: sizes}, replications, executor=executor, workers=workers, scheduler=scheduler,
                        file=str(scenario), progress=lambda done, total: prog.update(task, completed=done, total=total))
        except ScenarioError as exc:
            exc.file = str(scenario)
            raise
    table = fleet_size_table(res, sizes)
    write_fleet_size_report(dest, sc, res, table, argv=sys.argv[1:], figures=not no_figures,
                            wall_seconds=time.monotonic() - t0, executor=executor, workers=_workers_used(workers, res),
                            settings=changes)
    for f in res.failures.to_dict("records"):
        _warn("run failed: " + ", ".join(f"{k}={v}" for k, v in f.items()))
    for r in table.itertuples():
        if r.halted_runs > 0:
            _warn(f"{int(r.robots)} robots: {int(r.gridlocks)} freeze(s) (gridlocks or unresolved deadlocks), {int(r.halted_runs)} of "
                  f"{int(r.replications)} runs halted; tasks/h there count the whole shift (nothing is served "
                  "after a freeze), and a size with halted runs is no knee")
        elif r.gridlocks > 0:
            _warn(f"{int(r.robots)} robots: {int(r.gridlocks)} freeze(s) that operator moves cleared (on_gridlock: "
                  "clear; no run halted): the runs went on, and their tasks/h include robots moved by hand")
    from .report.sim_tables import SERVED_SHARE, pct

    from .report.fleet_report import none_serves, shortfall_reason

    for r in table.itertuples():
        if r.served_share < SERVED_SHARE:
            _warn(f"{int(r.robots)} robots: the fleet served {pct(r.served_share)} of the tasks that arrived "
                  f"after the warm-up ({shortfall_reason(table, int(r.robots))})")
    from .layout_checks import oversized_fleets

    places, big = oversized_fleets(sc.network, sizes)
    if big:
        _warn(f"--robots: {', '.join(f'{n:,}' for n in big)} robots for a network of {places} places (section lanes "
              "and capacity-limited nodes): at most that many drive at once, the others wait at their docks, which "
              "the simulation lets hold any number")
    verdict = knee_and_collapse(table)
    from .report.fleet_report import all_froze

    knee = (("no knee: every fleet size tried had runs halted by a freeze" if all_froze(table) else "no task served")
            if verdict["knee"] is None else f"knee at {verdict['knee']} robots ({verdict['knee_tph']:.1f} tasks/h)")
    from .report.fleet_report import guarantee_line, knee_words

    beyond = knee_words(table, verdict)
    if verdict["knee"] is not None and beyond:
        knee += f" among the sizes that ran without a freeze ({beyond})"
    why = guarantee_line(sc, table)
    if why:
        _warn(why)
    if verdict["knee"] is not None and verdict["knee"] == max(sizes):
        if verdict["knee_share"] >= SERVED_SHARE:
            knee += ", the largest fleet tried, which serves the tasks offered (the task rate sets the throughput)"
        else:
            knee += ", the largest fleet tried: throughput may still rise, try larger fleets"
    offered = none_serves(table, sc)
    if offered is not None:
        knee += f"; no fleet size tried serves the {offered:.1f} tasks/h offered"
    collapse = f", collapse at {', '.join(map(str, verdict['collapse']))}" if verdict["collapse"] else ""
    out.print(f"{_count(len(res.runs), 'run')} over {_count(len(sizes), 'fleet size')}, {knee}{collapse}, "
              f"in {time.monotonic() - t0:.1f} s -> {dest}/summary.md")
    if res.interrupted:
        err.print("robotraffic: interrupted; the finished runs are in sweep.csv", markup=False)
        raise _ExitCode(130)


@app.command(name="plan-landmarks")
def plan_landmarks_cmd(
    scenario: ScenarioArg,
    budget: Annotated[int, typer.Option("--budget", min=1, help="landmarks to add at most")] = 3,
    candidates: Annotated[str, typer.Option("--candidates", help="comma list of corners, crossings, grid")] = "corners,crossings",
    grid_spacing: Annotated[float, typer.Option("--grid-spacing", min=0.1, help="metres between grid candidates")] = 5.0,
    out_dir: Annotated[Optional[Path], typer.Option("--out", help="report folder (default reports/<name>-landmarks)")] = None,
    no_figures: NoFiguresOpt = False,
) -> None:
    """Choose up to --budget landmark sites that lower the load-weighted violation probability."""
    from .network import RoadNetwork
    from .planning import (candidate_sites, critical_points, fleet_objective, new_landmark_ids, plan_landmarks,
                           section_risks)
    from .report.landmark_report import write_landmark_report

    sc = _load(scenario)
    dest = _dest(scenario, out_dir or Path("reports") / f"{sc.name}-landmarks")
    kinds = [k.strip() for k in candidates.split(",") if k.strip()]
    bad = [k for k in kinds if k not in ("corners", "crossings", "grid")]
    if bad or not kinds:
        raise _BadInput(f"{scenario}: --candidates: use corners, crossings and/or grid, not {','.join(bad) or '(nothing)'}")
    net = RoadNetwork(sc)
    if sc.robot is None:
        _warn("the scenario has no robot: section: the plan is for the default robot and tolerance "
              "(robotraffic schema gives their values)")
    t0 = time.monotonic()
    with _progress() as prog:
        res = _analytic(sc, net, scenario, prog)
        task = prog.add_task("landmark plan (section studies)", total=None)
        site_counts: dict = {}
        sites = candidate_sites(sc, net, kinds, grid_spacing, counts=site_counts)
        if len(sites) == 0:
            raise _BadInput(f"{scenario}: --candidates: no candidate sites of kind {candidates}")
        if len(sites) > 500:
            _warn(f"{len(sites)} candidate sites: the first step studies every loaded section within sensor range "
                  "of each, which takes a while (a larger --grid-spacing, or fewer --candidates kinds, shortens it)")
        risks = section_risks(sc, net)  # the current landmarks' risks: computed once for the plan and the table
        chosen, before, after, trace = plan_landmarks(
            sc, net, res, sites, budget, risks=risks,
            progress=lambda done, total: prog.update(task, completed=done, total=total))
        doc = sc.model_dump(by_alias=True, exclude_none=True)
        ids = new_landmark_ids(sc, len(chosen))
        new = [{"id": lid, "x": float(x), "y": float(y)} for lid, (x, y) in zip(ids, chosen)]
        doc["network"]["landmarks"] = [*doc["network"].get("landmarks", []), *new]
        doc["name"] = f"{sc.name}-planned"  # its own default report folder: a run of it does not replace the original's
        planned = parse_scenario_doc(doc, str(scenario))
        crit_before = critical_points(sc, net, res, risks)
        crit_after = critical_points(planned, RoadNetwork(planned), res)
        prog.add_task("fleet simulation before and after (confirms the plan)", total=None)
        measured = (fleet_objective(sc, res)[0], fleet_objective(planned, res)[0])
    from .planning import out_of_reach

    from .report.landmark_report import negligible

    unreached = [] if negligible(after) else out_of_reach(planned, net, crit_after, after, sites)
    write_landmark_report(dest, sc, planned, net, res, new, before, after, trace, crit_before, crit_after,
                          argv=sys.argv[1:], figures=not no_figures, measured=measured, unreached=unreached,
                          kinds=kinds)
    from .report.landmark_report import unreached_line

    if unreached:
        _warn(unreached_line(planned, unreached, kinds))

    left = site_counts.get("in_corridors", 0)
    out.print(f"{len(new)} landmark(s) chosen from {len(sites)} sites"
              + (f" ({left} more left out: inside a driving corridor)" if left else "")
              + f": load-weighted violation {before:.3g} -> {after:.3g} "
              f"claimed by the planner, {measured[0]:.3g} -> {measured[1]:.3g} measured by the fleet simulation"
              + ((" (negligible before: nothing is at risk by this objective)" if negligible(measured[0]) else
                  " (negligible before by the planner's sections, not by the fleet's: judge the plan by the fleet)")
                 if negligible(before) else "")
              + f" in {time.monotonic() - t0:.1f} s -> {dest}/summary.md")


def parse_scenario_doc(doc: dict, file: str) -> Scenario:
    from .scenario import parse_scenario

    return parse_scenario(doc, file=file)


@app.command()
def convert(
    source: Annotated[Path, typer.Argument(help="layout: network.graphml, nodes.csv (with SECTIONS), a VDA LIF "
                                                "JSON file or an openTCS model XML")],
    sections: Annotated[Optional[Path], typer.Argument(help="sections.csv when SOURCE is a nodes CSV")] = None,
    fmt: Annotated[Optional[str], typer.Option("--from", help="graphml | csv | lif | opentcs (default: from the "
                                                              "file name)")] = None,
    layout: Annotated[Optional[str], typer.Option("--layout", help="LIF: the layoutId, when the file has several")] = None,
    vehicle_type: Annotated[Optional[str], typer.Option("--vehicle-type", help="LIF: the vehicleTypeId, when the "
                                                                             "layout serves several")] = None,
    out_file: Annotated[Path, typer.Option("--out", help="scenario YAML to write")] = Path("scenario.yaml"),
    name: Annotated[Optional[str], typer.Option("--name", help="scenario name (default: a LIF layout's layoutName, else the file's stem)")] = None,
    force: Annotated[bool, typer.Option("--force", help="replace an existing --out file convert did not write")] = False,
) -> None:
    """Import a layout (GraphML, CSV pair, VDA LIF, openTCS plant model) into a scenario file."""
    import yaml

    from .interchange import convert_layout

    if out_file.is_dir():
        raise _BadInput(f"{source}: --out: {out_file} is a folder; give the scenario file to write")
    _refuse_overwrite(out_file, [source, sections], source, "convert", force)
    conv = convert_layout(source, fmt.strip().lower() if fmt else None, sections=sections, layout=layout,
                          vehicle_type=vehicle_type, name=name)
    for line in conv.warnings:
        _warn(line)
    header = f"# converted by robotraffic from {source.name}: {conv.source}\n"
    header += "".join(f"# note: {line}\n" for line in conv.warnings)
    _write_atomic(out_file, header + yaml.safe_dump(conv.document, sort_keys=False, allow_unicode=True), source)
    network = conv.document["network"]
    oneway = sum(1 for e in network["edges"] if e.get("oneway"))
    docks = sum(1 for n in network["nodes"] if n.get("kind") == "dock")
    out.print(f"{len(network['nodes'])} nodes ({docks} docks), {len(network['edges'])} sections ({oneway} oneway) "
              f"-> {out_file}")


def _refuse_overwrite(out_file: Path, inputs: list[Path], source: Path, command: str, force: bool,
                      fmt: str | None = None) -> None:
    """Refuse an ``--out`` that is one of the command's input files (always) or an existing file that the command
    did not write (unless ``force``): a scenario, layout or anything else of the user's is never replaced unasked."""
    here = out_file.resolve()
    for f in inputs:
        if f is not None and Path(f).exists() and Path(f).resolve() == here:
            raise _BadInput(f"{source}: --out: {out_file} is the file being read; give another path")
    if force or not out_file.exists():
        return
    from .report.folder import report_of

    folder = report_of(out_file)
    if folder is not None:  # a file of a report folder: replacing it would make the report lie
        raise _BadInput(f"{source}: --out: {out_file} is part of the report in {folder}; write elsewhere, or --force "
                        "to replace it")
    try:
        head = out_file.read_text(encoding="utf-8", errors="replace")[:4096]
    except OSError:
        head = ""
    ours = (head.startswith("# converted by robotraffic from ") if command == "convert"
            else '"creator": "robotraffic"' in head if fmt == "lif"
            else 'attr.name="weight_forward"' in head)  # an earlier export in the same format
    if not ours:
        what = f"a {'LIF' if fmt == 'lif' else 'GraphML'} file" if command == "export" else "a file"
        raise _BadInput(f"{source}: --out: {out_file} exists and is not {what} `robotraffic {command}` wrote; give "
                        "another path, or --force to replace it")


def _write_atomic(dest: Path, text: str, source: Path) -> None:
    """Write ``text`` to a temporary file beside ``dest`` and rename it into place (nothing half written)."""
    tmp = dest.with_name(f".{dest.name}.tmp")
    try:
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(dest)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise _BadInput(f"{source}: --out: cannot write {dest}: {exc.strerror or exc}") from None


@app.command(name="export")
def export_cmd(
    scenario: ScenarioArg,
    to: Annotated[str, typer.Option("--to", help="lif | graphml")],
    out_file: Annotated[Path, typer.Option("--out", help="file to write (LIF JSON or GraphML)")],
    vehicle_type: Annotated[str, typer.Option("--vehicle-type", help="LIF: the vehicleTypeId to write")] = (
        "robotraffic.robot"),
    force: Annotated[bool, typer.Option("--force", help="replace an existing --out file export did not write")] = False,
) -> None:
    """Write a scenario's road network as a VDA LIF layout or as GraphML."""
    from .network import RoadNetwork

    fmt = to.strip().lower()
    if fmt not in ("lif", "graphml"):
        raise _BadInput(f"{scenario}: --to: use lif or graphml, not {to!r}")
    if out_file.is_dir():
        raise _BadInput(f"{scenario}: --out: {out_file} is a folder; give the file to write")
    _refuse_overwrite(out_file, [scenario], scenario, "export", force, fmt)
    # where the file goes, before any work or warning: the folder must exist
    parent = out_file.absolute().parent
    if not parent.is_dir():
        raise _BadInput(f"{scenario}: --out: {parent} is not an existing folder; create it or give another path")
    suffix = out_file.name.lower()
    expect = (".json",) if fmt == "lif" else (".graphml", ".xml")
    if not suffix.endswith(expect):  # convert guesses the format from the name: a GraphML x.json reads as LIF
        _warn(f"--out: {out_file.name} is written as {'VDA LIF (JSON)' if fmt == 'lif' else 'GraphML'}, but its "
              f"name does not end in {' or '.join(expect)}: `robotraffic convert` guesses the format from the "
              f"name, so give --from {'lif' if fmt == 'lif' else 'graphml'} when reading it back")
    sc = _load(scenario)
    net = RoadNetwork(sc)
    if fmt == "lif":
        from .interchange import lif_document

        doc, warnings = lif_document(sc, net, vehicle_type=vehicle_type)
        for line in warnings:
            _warn(line)
        _write_atomic(out_file, json.dumps(doc, indent=2, ensure_ascii=False) + "\n", scenario)
        layout = doc["layouts"][0]
        out.print(f"LIF {doc['metaInformation']['lifVersion']}: {len(layout['nodes'])} nodes, {len(layout['edges'])} "
                  f"edges, {len(layout['stations'])} stations -> {out_file}")
    else:
        from .interchange import export_graphml
        from .interchange._build import not_in_layout

        for line in not_in_layout(sc, "GraphML"):
            _warn(line)
        tmp = out_file.with_name(f".{out_file.name}.tmp")
        try:
            export_graphml(tmp, net, name=sc.name)
            tmp.replace(out_file)
        except OSError as exc:
            tmp.unlink(missing_ok=True)
            raise _BadInput(f"{scenario}: --out: cannot write {out_file}: {exc.strerror or exc}") from None
        out.print(f"GraphML: {len(net.node_ids)} nodes, {len(net.sections)} sections -> {out_file}")


def _terminate_as_interrupt() -> None:
    """SIGTERM stops a run like Ctrl-C: reports are atomic, so nothing half written is left."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return

    def handler(signum, frame):  # noqa: ARG001
        raise KeyboardInterrupt

    try:
        signal.signal(signal.SIGTERM, handler)
    except (ValueError, OSError):  # pragma: no cover - not in the main thread of the main interpreter
        pass


def _usage_line(exc, args: list[str]) -> str:
    """``FILE: --option: what is wrong`` for a click usage error (bad option value, unknown option, ...)."""
    ctx = getattr(exc, "ctx", None)
    file = None
    if ctx is not None:
        file = ctx.params.get("scenario") or ctx.params.get("source")
    if file is None:  # the first argument after the command that names a file (not the value of the bad option)
        bad = getattr(exc, "option_name", None)
        file = next((a for i, a in enumerate(args[1:], 1)
                     if not a.startswith("-") and Path(a).suffix and not (bad and args[i - 1] == bad)), None)
    if file is None:
        file = "robotraffic " + (args[0] if args else "")
    msg = None
    param = getattr(exc, "param", None)
    opts = getattr(param, "opts", None) or []
    where = opts[0] if opts and opts[0].startswith("-") else None
    if where is None and getattr(exc, "option_name", None):
        where = exc.option_name
        if type(exc).__name__ == "NoSuchOption":
            near = getattr(exc, "possibilities", None) or []
            msg = "no such option" + (f" (did you mean {', '.join(near)}?)" if near else "")
    if where is None and param is not None and getattr(param, "name", None):
        where = f"argument {param.name.upper()}"
    msg = msg or getattr(exc, "message", None) or exc.format_message()
    if type(exc).__name__ == "MissingParameter":
        msg = "required option is missing" if where and where.startswith("-") else "required argument is missing"
    line = " ".join(str(msg).split())
    if where and where.startswith("-") and "(got " not in line and type(exc).__name__ == "BadParameter":
        given = next((args[i + 1] for i, a in enumerate(args[:-1]) if a == where), None)
        given = given or next((a.split("=", 1)[1] for a in args if a.startswith(where + "=")), None)
        if given is not None:  # a number as the option values' own messages give it (got 0), text quoted
            line += f" (got {given})" if _NUMBER_TEXT.fullmatch(given.strip()) else f" (got {given!r})"
    return f"{file}: {where}: {line}" if where else f"{file}: {line}"


def main(argv: list[str] | None = None) -> int:
    """Console entry point; returns the exit code."""
    args = sys.argv[1:] if argv is None else argv
    # no pydantic plugins in the command line: looking for them scans the metadata of every installed
    # distribution (≈ 0.04 s) before the first scenario model is built; a value set by the user wins
    os.environ.setdefault("PYDANTIC_DISABLE_PLUGINS", "__all__")
    _terminate_as_interrupt()
    try:
        rv = app(args=args, prog_name="robotraffic", standalone_mode=False)
        if rv == 130:  # typer turns Ctrl-C (and our SIGTERM) into an exit code 130
            err.print("robotraffic: interrupted; nothing was written", markup=False)
            return 130
        if isinstance(rv, int) and not isinstance(rv, bool):
            return rv
    except ScenarioError as exc:
        err.print(f"robotraffic: error: {exc.one_line()}", markup=False, highlight=False, soft_wrap=True)
        return 2
    except _BadInput as exc:
        err.print(f"robotraffic: error: {exc.line}", markup=False, highlight=False, soft_wrap=True)
        return 2
    except _ExitCode as exc:
        return exc.code
    except KeyboardInterrupt:
        err.print("robotraffic: interrupted; nothing was written", markup=False)
        return 130
    except (BrokenPipeError, SystemExit) as exc:
        # `robotraffic check X | head -1`: the reader left, not a failure (click turns the
        # BrokenPipeError into SystemExit(1)); any other SystemExit goes on as it was
        if isinstance(exc, SystemExit) and not isinstance(exc.__context__, BrokenPipeError):
            raise
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no second error at exit
        except OSError:
            pass
        return 0
    except Exception as exc:  # noqa: BLE001 - the last line of defence
        # click's (typer's vendored click's) own exceptions: usage errors, --help exits, aborts
        name = type(exc).__name__
        if name == "Exit":
            code = getattr(exc, "exit_code", None)
            return int(code if code is not None else (exc.args[0] if exc.args else 0))
        if name == "Abort":
            err.print("robotraffic: interrupted", markup=False)
            return 130
        if hasattr(exc, "show") and hasattr(exc, "exit_code"):
            if int(exc.exit_code) == 2 and hasattr(exc, "format_message"):  # a usage error: one line, like a field
                err.print(f"robotraffic: error: {_usage_line(exc, args)}", markup=False, highlight=False,
                          soft_wrap=True)
                return 2
            exc.show()
            return int(exc.exit_code)
        if os.environ.get("ROBOTRAFFIC_DEBUG"):
            traceback.print_exc()
        msg = " ".join(str(exc).split()) or type(exc).__name__
        err.print(f"robotraffic: internal error: {type(exc).__name__}: {msg}", markup=False, highlight=False)
        return 1
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
