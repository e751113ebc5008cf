"""Report folders: CSV tables, ``summary.md``, ``manifest.json`` and figures (DESIGN §5)."""

from __future__ import annotations

import hashlib
import json
import platform
from importlib import metadata
from pathlib import Path

import numpy as np

from ..loads.result import LoadsResult, section_loads
from ..network import RoadNetwork
from ..scenario import Scenario
from .markdown import table
from .csvio import fmt
from .figures_words import COLOUR_SCALE_WORDS
from .folder import atomic_folder
from .loads_tables import write_loads_csvs

__all__ = ["write_report", "write_loads_report", "atomic_folder", "manifest", "saturation_notes"]

_PACKAGES = ("robotraffic", "numpy", "scipy", "networkx", "pandas", "matplotlib", "pydantic", "simpy", "PyYAML")


def manifest(scenario_file: str | None, scenario: Scenario, argv: list[str], timings: dict[str, float],
             settings: list[tuple[str, object, object]] | None = None) -> dict:
    """What produced a report: scenario hash, seed, versions, command line, wall-clock timings; ``settings``
    (the ``--set KEY=VALUE`` the command applied to the file) as ``{key: value}``."""
    sha = None
    if scenario_file is not None and Path(scenario_file).is_file():
        sha = hashlib.sha256(Path(scenario_file).read_bytes()).hexdigest()
    versions = {}
    for pkg in _PACKAGES:
        try:
            versions[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            versions[pkg] = None
    return {
        "scenario": scenario_file,
        "scenario_sha256": sha,
        "name": scenario.name,
        "seed": scenario.seed,
        "python": platform.python_version(),
        "versions": versions,
        "command": argv,
        **({"settings": {k: v for k, _, v in settings}} if settings else {}),
        "timings_seconds": {k: round(v, 4) for k, v in timings.items()},
    }


def settings_paragraph(settings: list) -> str:
    """``**Changed on the command line:** `KEY` = VALUE (the file: WAS); ...``: a report's ``--set`` changes."""
    from ..sweep import setting_words, was_words

    return "**Changed on the command line:** " + "; ".join(
        f"`{k}` = {setting_words(v)} ({was_words(was, v)})" for k, was, v in settings) + \
        ". Everything below is of the scenario so changed."


def _sentence_start(note: str) -> str:
    """A note as a sentence: its first letter upper case, unless it opens with a field path
    (``network.landmarks: ...``, ``localization.paths.3: ...``), which keeps its case."""
    head = note.split(" ", 1)[0].rstrip(":")
    if "." in head and head[:1].islower():
        return note
    return note[:1].upper() + note[1:]


def demand_sentence(scenario: Scenario) -> str:
    """What the demand is, said outright when the file gives none (every ordered pair of docks)."""
    pairs = scenario.od_pairs()
    if not scenario.demand:
        docks = sum(1 for n in scenario.network.nodes if n.kind == "dock")
        return (f"Demand: **none given in the scenario, so every ordered pair of the {docks} docks with equal "
                f"shares** ({len(pairs)} origin-destination pairs, 1/{len(pairs)} each); give `demand:` to say "
                "where the traffic really goes.")
    from ..layout_checks import demand_notes

    notes = demand_notes(scenario)
    return (f"Demand: {len(pairs)} origin-destination pair(s) from the scenario's `demand:` list, shares "
            "normalised to sum 1" + (" (" + "; ".join(notes) + ")" if notes else "") + ".")


def _top(names: list[str], values: np.ndarray, k: int = 8) -> list[tuple[str, float]]:
    order = sorted(range(len(names)), key=lambda i: (-values[i], names[i]))
    return [(names[i], float(values[i])) for i in order[:k]]


PAIR_ROWS = 40
"""Pairs listed in the summary's loads table; past it the largest shares, and how many more (loads_meta.csv)."""

RANK_SLACK = 0.005
"""A pruning bound on the totals above this may reorder the busiest nodes and sections: the summary's tables
then give each row's upper end and say the order is not certain."""


def total_bound(res: LoadsResult) -> float:
    """What pruning may have left out of a demand-weighted total: Σ_k share_k · bound_k over the pairs
    (exact enumeration pruned at ``loads.eps``; 0 for Monte Carlo pairs, whose error is their standard
    error). Every total node ξ, and every section's passes under the two simple rules (a trip passes a
    section once at most), lies in [value, value + this]."""
    return float(sum(od.share * od.bound for od in res.per_od if od.bound))


def loads_map_values(scenario: Scenario, net: RoadNetwork, res: LoadsResult) -> tuple[np.ndarray, np.ndarray, str]:
    """What the report's load map shows: the node loads ξ, each section's traversals per trip
    (both directions summed) and the title; ``loads`` also sends them to the figure helper as soon
    as the loads are known (``figure_worker.loads_map_early``). Pruned loads are lower bounds: the
    title says so, with how much higher each may be."""
    fwd, bwd = section_loads(net, res.arc_traversals)
    title = f"{scenario.name}: loads ξ, rule {res.rule}"
    b = total_bound(res)
    if b > RANK_SLACK:
        title += f"\nlower bounds: pruned at eps = {scenario.loads.eps:g}, each load may be up to {b:.3g} higher"
    return res.node_xi, fwd + bwd, title


def loads_markdown(scenario: Scenario, net: RoadNetwork, res: LoadsResult, figure: str | None) -> str:
    """The loads part of ``summary.md``."""
    fwd, bwd = section_loads(net, res.arc_traversals)
    sec_xi = fwd + bwd
    crossing_ids = [nid for nid, k in zip(net.node_ids, net.kind) if k != "dock"]
    cross_idx = [net.index[c] for c in crossing_ids]
    lines = [
        "## Analytic loads",
        "",
        f"Rule **{res.rule}** (docs/loads.md): at each node a trip picks an admissible road section e = (u, x) "
        "with probability p ∝ 1/d, d = l(e) + ssw(x, t) on the network without the sections it may not use. "
        "ξ of a node is the probability that a trip visits it; ξ of a section is the expected number "
        "of passes per trip. Totals weight each origin-destination pair by its demand share.",
        "",
        "| origin | destination | share | method | trips | states | bound | note |",
        "|---|---|---:|---|---:|---:|---:|---|",
    ]
    # the largest shares first past PAIR_ROWS (a fleet of 40 docks has 1,560 pairs: the table ran to 1,600
    # lines ahead of everything else); loads_meta.csv has every pair
    shown = res.per_od if len(res.per_od) <= PAIR_ROWS else sorted(
        res.per_od, key=lambda od: (-od.share, od.origin, od.destination))[:PAIR_ROWS]
    for od in shown:
        lines.append(
            f"| {od.origin} | {od.destination} | {fmt(round(od.share, 6))} | {od.method} | "
            f"{fmt(od.trips_enumerated)} | {od.states} | {fmt(od.bound) or '—'} | {od.note} |"
        )
    if len(shown) < len(res.per_od):
        methods: dict[str, int] = {}
        for od in res.per_od:
            methods[od.method] = methods.get(od.method, 0) + 1
        lines += ["", f"… and {len(res.per_od) - len(shown):,} more pairs (the {PAIR_ROWS} of the largest shares "
                  f"above; every pair in `loads_meta.csv`). In all {len(res.per_od):,} pairs: "
                  + ", ".join(f"{n:,} {m}" for m, n in sorted(methods.items())) + "."]
    mc = [od for od in res.per_od if od.node_xi_se is not None]
    if mc:
        worst = max(float(np.max(od.node_xi_se)) for od in mc)
        lines += ["", f"Monte Carlo pairs: largest standard error of a node ξ is {worst:.2g} (σ/√N); their *trips* "
                  "and *states* are the trips sampled and the steps they took."]
    b = res.bound
    tb = total_bound(res)
    wide = tb > RANK_SLACK  # the pruned mass may reorder the tables below
    simple = res.rule in ("edge-simple", "node-simple")  # a trip passes a section once at most
    if b:
        lines += ["", f"Pruning with eps = {scenario.loads.eps:g} dropped at most {b:.3g} probability per pair: "
                  f"every exact ξ lies in [ξ, ξ + bound]; the demand-weighted totals in [ξ, ξ + {tb:.3g}]."]
    if wide:
        lines += ["", f"**Pruned: the loads below are lower bounds**, each up to {tb:.3g} higher (the column "
                  "*at most*): where that exceeds the gaps between rows, their order, and which node or section "
                  "carries the most, is not certain. Lower `loads.eps` (0 prunes nothing) for a ranking."]
    lines += ["", "### Most loaded crossings and waypoints", ""]
    lines += table("| node | ξ (visit probability) | expected visits |" + (" ξ at most |" if wide else ""),
                   "|---|---:|---:|" + ("---:|" if wide else ""),
                   [f"| {nid} | {v:.4f} | {res.node_visits[net.index[nid]]:.4f} |" + (f" {min(v + tb, 1.0):.4f} |"
                                                                                      if wide else "")
                    for nid, v in (_top(crossing_ids, res.node_xi[cross_idx]) if crossing_ids else [])],
                   "No crossings or waypoints: every node is a dock.")
    lines += ["", "### Most loaded road sections", ""]
    sec_names = [s.id for s in net.sections]
    sec_rows = []
    for sid, v in _top(sec_names, sec_xi):
        s = net.sections[net.section_index[sid]]
        sec_rows.append(
            f"| {sid} | {net.node_ids[s.u]} | {net.node_ids[s.v]} | {fwd[s.index]:.4f} | {bwd[s.index]:.4f} | {v:.4f} |"
            + (f" {min(v + tb, 1.0):.4f} |" if wide and simple else "")
        )
    lines += table("| section | from | to | ξ forward | ξ backward | ξ |" + (" ξ at most |" if wide and simple else ""),
                   "|---|---|---|---:|---:|---:|" + ("---:|" if wide and simple else ""), sec_rows,
                   "No road sections.")
    if figure:
        lines += [
            "",
            f"![Load map]({figure})",
            "",
            f"*Load map: thicker sections, larger nodes and colour {COLOUR_SCALE_WORDS} (colour bar) carry "
            "more traffic; "
            "look for the crossings where the load concentrates — landmarks belong there first (§2).*",
        ]
    lines += [
        "",
        "Files: `node_loads.csv`, `edge_loads.csv` (totals), `node_loads_by_od.csv`, "
        "`edge_loads_by_od.csv` (per pair), `loads_meta.csv` (method, states, bound).",
    ]
    return "\n".join(lines)


def rule_comparison(net: RoadNetwork, by_rule: dict[str, LoadsResult | None] | None) -> str | None:
    """Where the load peaks under each rule, by visit probability and by expected passes (§2, Fig. 4).

    Sets the result against the paper's statement that the middle crossing carries the most load;
    the middle crossing is the crossing nearest the centroid of all nodes. ``by_rule``: the loads
    under each rule (None: out of reach of the limits), from :func:`robotraffic.study.rule_loads`;
    None (no comparison made) gives None.
    """
    if by_rule is None:
        return None
    crossings = [i for i, k in enumerate(net.kind) if k != "dock"]
    if not crossings:
        return None
    centre = net.xy.mean(axis=0)
    dist = {i: float(np.hypot(*(net.xy[i] - centre))) for i in crossings}
    nearest = min(dist.values())
    middles = [i for i in crossings if dist[i] <= nearest + 1e-9 * max(1.0, nearest)]
    names = [net.node_ids[i] for i in middles]
    if len(middles) == 1:
        which = f"here that is **{names[0]}** (the crossing nearest the centre of the network)"
    else:
        which = (f"here {len(middles)} crossings tie as nearest the centre of the network ({nearest:.2f} m): "
                 + ", ".join(f"**{n}**" for n in names) + "; the statement is taken to hold when any of them is first")
    lines = [
        "## Where the load concentrates, rule by rule",
        "",
        f"The paper (§2, Fig. 4) finds the highest load at the middle crossing; {which}. Nodes other than docks "
        "only (crossings and waypoints); nodes tied for the highest load are all named:",
        "",
        "| rule | highest visit probability ξ | highest expected visits | middle crossing first by ξ | by visits |",
        "|---|---|---|---|---|",
    ]
    holds = 0
    pruned = {rule: total_bound(res) for rule, res in by_rule.items() if res is not None}
    wide = {rule: b for rule, b in pruned.items() if b > RANK_SLACK}
    if wide:  # a column for each rule's pruning, and a warning where it may reorder the peaks
        lines[-2] = lines[-2] + " pruned: each load up to |"
        lines[-1] = lines[-1] + "---:|"
    for rule, res in by_rule.items():
        if res is None:
            lines.append(f"| {rule} | out of reach (limits) | | | |" + (" |" if wide else ""))
            continue
        xi = {i: float(res.node_xi[i]) for i in crossings}
        vis = {i: float(res.node_visits[i]) for i in crossings}
        top_xi = [i for i in crossings if xi[i] >= max(xi.values()) - 1e-12]
        top_v = [i for i in crossings if vis[i] >= max(vis.values()) - 1e-12]
        holds_xi = any(i in top_xi for i in middles)
        holds_v = any(i in top_v for i in middles)
        holds += int(holds_xi) + int(holds_v)

        def tops(ids, val):
            text = ", ".join(net.node_ids[i] for i in ids) + f" ({val[ids[0]]:.3f})"
            return text + (f", a tie of {len(ids)}" if len(ids) > 1 else "")

        lines.append(
            f"| {rule} | {tops(top_xi, xi)} | {tops(top_v, vis)} | "
            f"{'yes' if holds_xi else 'no'} | {'yes' if holds_v else 'no'} |"
            + ((f" +{pruned[rule]:.3g} |" if pruned[rule] > 0 else " exact |") if wide else "")
        )
    lines += ["", f"Here the statement holds in {holds} of the {2 * len(by_rule)} rule × measure combinations. "
              "Whether it holds depends on the rule and on the measure: visit probability counts a trip once, "
              "expected visits counts every pass, and the memoryless rules let trips return."]
    if wide:
        lines += ["", f"**Pruned rules:** {', '.join(wide)} {'were' if len(wide) > 1 else 'was'} enumerated with "
                  "`loads.eps` pruning, so their loads are lower bounds (each up to the figure in the last "
                  "column higher): their peaks, and the verdicts on them, are not certain."]
    return "\n".join(lines)


def _congestion_nodes_part(tmp: Path, scenario: Scenario, net: RoadNetwork, validation, pred=None) -> list[str]:
    """``figures/congestion_nodes.png`` and its summary lines, when validation.csv carries a congestion
    model (within ``study.CONGESTION_MAX_STATES``) and compared some node; else nothing."""
    from .congestion_figures import MODEL_STYLE, congestion_nodes, node_totals, nodes_caption

    rows = node_totals(validation.table, dict(zip(net.node_ids, net.kind)))
    present = [m for m in MODEL_STYLE if rows and all(np.isfinite(r[m]) for r in rows)]
    if not rows or not any(m.startswith("congestion") for m in present):
        return []
    idle = [r["node"] for r in rows if r["visits"] == 0 and all(r[m] == 0 for m in present)]
    if len(idle) == len(rows):
        return []
    errors = {name: mae for name, mae, *_ in validation.model_errors()}
    fig = "figures/congestion_nodes.png"
    shown = congestion_nodes(tmp / fig, rows, f"{scenario.name}: node visits, load models against the simulation",
                             f"routing {scenario.simulation.routing}", errors)
    absent = [MODEL_STYLE[m][0] + (f" (its fixed point {pred.status}: no steady state to compare)"
                                   if m == "congestion" and pred is not None and pred.status != "converged" else "")
              for m in MODEL_STYLE if m not in present]
    return [f"![Load models against the simulation, node by node]({fig})", "",
            nodes_caption(len(rows), len(shown), absent, idle), ""]


def _busier_direction(occ_rows: dict, section: str) -> float:
    """The busy fraction the occupancy map draws for a section: the larger of its own (lanes summed over
    both directions) and each direction's, so a direction that is always full is not drawn half busy."""
    vals = [occ_rows.get(("section", section), 0.0)]
    vals += [occ_rows.get(("section_direction", f"{section}:{d}"), 0.0) for d in ("forward", "backward")]
    vals = [v for v in vals if v == v]  # NaN: not measured
    return max(vals, default=0.0)


def run_carried(st, line: str | None = ...) -> bool | str | None:
    """Whether the study's own simulation delivered the traffic offered: None without a simulation (``loads``),
    ``"froze"`` when a freeze halted a replication, ``"starved"`` when it delivered the traffic but robots waited a
    ``stall_timeout`` while others moved, else True unless it saturated — ``line``, the
    :func:`~.sim_tables.saturation_line` of the runs when the caller has it (computed here otherwise)."""
    if not st.runs:
        return None
    from .sim_tables import frozen_halts, saturation_line

    if frozen_halts(st.runs):
        return "froze"
    carried = (saturation_line(st.scenario, st.runs) if line is ... else line) is None
    if carried and any(r.starved[0] for r in st.runs):  # robots idle a stall_timeout while others moved
        return "starved"
    return carried


def saturation_notes(st, capped: int = 0) -> list[str]:
    """What saturated, one sentence each (no final stop): the simulation (open mode: offered against
    served, the unfinished trips) and the congestion fixed point (``saturated`` and its places, not
    converged, or converged outside the validated range) when the scenario's routing is the one it
    models (shortest-unless-occupied; under another its section says what it is). The summary opens
    with them in bold and the command line prints them as warnings on stderr."""
    from .congestion_tables import CONGESTION_ROUTING, congestion_warning

    out = []
    carried = None
    if st.runs:
        from .sim_tables import saturation_line

        line = saturation_line(st.scenario, st.runs, capped=capped)
        carried = run_carried(st, line)
        if line:
            out.append(line)
        from .sim_tables import buffer_line, pooled_occupancy

        line = buffer_line(st.scenario, st.net, pooled_occupancy(st.runs))
        if line:
            out.append(line)
    routing = st.scenario.simulation.routing
    sim = st.scenario.simulation
    backlog = sim.mode == "fleet" and sim.fleet.backlog
    line = (congestion_warning(st.congestion, routing, backlog=backlog, carried=carried, fleet=sim.mode == "fleet")
            if routing == CONGESTION_ROUTING else None)
    if line:
        out.append(line)
    return out


STILL_OVER = "capped sections still over their rule's target in the fleet"


def caps_still_over(st, overlay: tuple[str, dict] | None) -> str:
    """:func:`_caps_still_over` of a study's simulation (the summary's bold warning; the command line prints it)."""
    if overlay is None or not st.runs:
        return ""
    from .sim_tables import pooled_position_errors

    return _caps_still_over(st.scenario, overlay[1], pooled_position_errors(st.runs), overlay_rules(overlay[0]))


def overlay_rules(path: str) -> dict[str, str]:
    """The rule that set each cap of a speed-limit overlay, from the comment ``run`` writes beside it
    (``LB-LC: 0.88  # tolerance: ...`` / ``# corridor: ...``); {} for an overlay without them."""
    import re

    from ..planning import RULE_CORRIDOR, RULE_TOLERANCE

    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return {}
    names = "|".join(re.escape(rule.split(":")[0]) for rule in (RULE_CORRIDOR, RULE_TOLERANCE))
    return {m.group(1): m.group(2) for m in re.finditer(rf"^\s+(\S+):\s*\S+\s*#\s*({names}):", text, re.M)}


def _caps_still_over(scenario, applied: dict, pos, rules: dict | None = None) -> str:
    """The capped sections whose fleet-measured largest σ across (position_error.csv) is still above the target of
    the rule that set the cap — ``localization.tolerance.across`` (the tolerance rule, and a cap of unknown rule),
    a third of the half width (the corridor rule: 3σ within it; half width 3 × the tolerance without a ``width``) —
    in words ("" when none, or without the figures)."""
    loc = scenario.localization
    if not applied or pos is None or loc is None:
        return ""
    tol = loc.tolerance.across
    from ..localization.violation import half_width

    rules = rules or {}
    widths = {e.section_id: e.width for e in scenario.network.edges}

    def target(name: str) -> float:
        return half_width(widths[name], tol) / 3 if rules.get(name) == "corridor" else tol

    over = sorted((r[1], float(r[4]), target(r[1])) for r in pos if r[0] == "section" and r[1] in applied and r[2]
                  and float(r[4]) > target(r[1]))
    return "; ".join(f"{name} (cap {applied[name]:g} m/s, {rules.get(name, 'tolerance')} rule: max σ across {sig:.3f} m "
                     f"against {tgt:.3g} m)" for name, sig, tgt in over[:8]) + ("; ..." if len(over) > 8 else "")


def _measured(scenario, runs) -> bool:
    from .sim_tables import unmeasured_line

    return unmeasured_line(scenario, runs) is None


def write_report(
    dest: str | Path,
    st,
    *,
    scenario_file: str | None,
    argv: list[str],
    figures: bool = True,
    replay: bool = False,
    overlay: tuple[str, dict[str, float]] | None = None,
    settings: list[tuple[str, object, object]] | None = None,
) -> Path:
    """Write the report folder of a :class:`robotraffic.study.Study` atomically: the loads when it has
    them, the simulation and validation, path studies and critical points when it has them.

    ``settings``: (key, the file's value or None, the value set) of the command's ``--set KEY=VALUE``
    options (``sweep.apply_settings``): the summary names them under its title, the manifest keeps them.

    ``overlay``: (file, {section: m/s}) of a speed-limit overlay ``run --overlay`` applied: the summary
    says so, and the ``speed_limits_overlay.yaml`` it writes keeps those caps (the lower where the
    new study caps a section too), so that it can be applied to the original scenario in their place.

    Renders only: every number comes from ``st`` (computed once by :func:`robotraffic.study.study`).
    ``replay``: also ``replay.html`` and ``figures/replay.gif`` (the runs must have recorded
    their hops, ``simulation.record: [hops]``); ``hops.csv`` is written whenever they did.
    """
    scenario, net, res = st.scenario, st.net, st.loads
    sim_results, validation, studies, critical = st.runs, st.validation, st.studies, st.critical
    dest = Path(dest)
    if replay and not (sim_results and all(r.hop_records is not None for r in sim_results)):
        raise ValueError("a replay needs runs that recorded their hops: simulation.record: [hops]")
    timings = dict(st.timings or ({"loads": res.seconds} if res is not None else {}))
    occ = pos = None
    if sim_results is not None:
        from .sim_tables import pooled_occupancy, pooled_position_errors

        occ, pos = pooled_occupancy(sim_results), pooled_position_errors(sim_results)
    with atomic_folder(dest) as tmp:
        if res is not None:
            write_loads_csvs(tmp, net, res)
        figs: dict[str, str] = {}
        if figures:
            from .figure_worker import loads_map, validation_scatter  # in the figure helper when there is one

            (tmp / "figures").mkdir()
            if res is not None:
                figs["loads"] = "figures/loads_map.png"
                loads_map(tmp / figs["loads"], scenario, net, *loads_map_values(scenario, net, res))
            if sim_results is not None and _measured(scenario, sim_results):
                occ_rows = {(r[0], r[1]): r[2] for r in occ}
                node_busy = np.nan_to_num(np.array([occ_rows.get(("node", nid), 0.0) for nid in net.node_ids]))
                # a node without a capacity (a dock, a waypoint, unless given one) has robots present but no
                # fraction of a capacity: drawn hollow, not as idle
                node_busy = np.where(np.array([c is not None for c in net.capacity]), node_busy, np.nan)
                # a two-way section: its busier direction (a full direction is a queue, whatever the other does)
                sec_busy = np.array([_busier_direction(occ_rows, sec.id) for sec in net.sections])
                figs["occupancy"] = "figures/occupancy_map.png"
                loads_map(tmp / figs["occupancy"], scenario, net, node_busy, np.nan_to_num(sec_busy),
                          f"{scenario.name}: occupancy ({scenario.simulation.routing})",
                          label="busy fraction (robots present / capacity)", scale=1.0,
                          no_value="white: no capacity, so no busy fraction (robots present: occupancy.csv)")
            if validation is not None and validation.rows:
                figs["validation"] = "figures/validation_scatter.png"
                validation_scatter(tmp / figs["validation"], validation.rows,
                                   f"{scenario.name}: simulated vs analytic ({scenario.simulation.routing})")
        parts = [f"# {scenario.name}", ""]
        if settings:
            parts += [settings_paragraph(settings), ""]
        if sim_results is not None:
            from .sim_tables import frozen_markdown

            for line in frozen_markdown(sim_results):
                parts += [line, ""]  # a paragraph each: adjacent lines would merge into one
        for n in saturation_notes(st, capped=len(overlay[1]) if overlay is not None else 0):
            parts += [f"**Warning: {n[0].upper()}{n[1:]}.**", ""]
        from ..layout_checks import layout_notes, localization_notes

        if overlay is not None:
            ofile, applied = overlay
            shown = ", ".join(f"{k} {v:g} m/s" for k, v in sorted(applied.items())[:8])
            import yaml

            (tmp / "applied_overlay.yaml").write_text(
                f"# the speed-limit overlay this run applied (a copy of {ofile})\n"
                + yaml.safe_dump({"speed_limits": dict(sorted(applied.items()))}, default_flow_style=False),
                encoding="utf-8")
            what = ("no cap: it is empty, so nothing changed." if not applied else
                    f"{len(applied)} cap(s) ({shown}{', ...' if len(applied) > 8 else ''}): each such section drives "
                    "at most that speed (the lower of it and its own `speed_limit`). The simulation and the section "
                    "studies of the critical points and speed limits use the capped network; the path studies of "
                    "`localization.paths` drive their own `speed`.")
            parts += [f"**Speed-limit overlay applied:** `{ofile}` (copied to `applied_overlay.yaml`), {what}", ""]
            still = _caps_still_over(scenario, applied, pos)
            if still:
                parts += [f"**Warning: {STILL_OVER}:** {still}. The caps "
                          "come from section studies that enter each section with a fix-sized "
                          "covariance; a robot arriving from a stretch without fixes enters with more, which no cap "
                          "on this section removes — a landmark nearer its entry does (critical points below).", ""]
        parts += [
            f"Network: {net.n_nodes} nodes ({sum(k == 'dock' for k in net.kind)} docks), "
            f"{net.n_sections} road sections; seed {scenario.seed}.",
            "",
            *(f"**Layout: {_sentence_start(n)}.**\n" for n in layout_notes(scenario.network)
              + localization_notes(scenario)),
            demand_sentence(scenario),
            "",
        ]
        if res is not None:
            parts += [loads_markdown(scenario, net, res, figs.get("loads")), ""]
            comparison = rule_comparison(net, st.rule_loads)
            if comparison:
                parts += [comparison, ""]
        if sim_results is not None:
            from .sim_tables import sim_markdown, write_sim_csvs

            write_sim_csvs(tmp, net, sim_results, validation, occupancy=occ, position_errors=pos)
            parts += [sim_markdown(scenario, net, sim_results, validation, figs, occupancy=occ,
                                   position_errors=pos), ""]
            if figures and validation is not None and validation.table is not None:
                parts += _congestion_nodes_part(tmp, scenario, net, validation, st.congestion)
            from .replay import recorded

            if recorded(sim_results):
                from .replay import replay_gif, replay_markdown, write_hops_csv, write_replay_html

                write_hops_csv(tmp, net, sim_results)
                data = gif = None
                if replay:
                    data = write_replay_html(tmp / "replay.html", scenario, net, sim_results)
                    if figures:
                        gif = replay_gif(tmp / "figures" / "replay.gif", scenario, net, data)
                parts += [*replay_markdown(sim_results, data, gif, "figures/replay.gif" if gif else None), ""]
        if studies is not None and studies.results:
            from .loc_tables import loc_markdown, write_loc_csvs, write_loc_figures

            write_loc_csvs(tmp, studies)
            loc_figs = {}
            if figures:
                loc_figs = write_loc_figures(tmp, scenario, studies)
            parts += [loc_markdown(scenario, studies, loc_figs, st.speed_caps, overlay=critical is not None), ""]
        if res is not None and (st.congestion is not None or st.congestion_note):
            from .congestion_tables import (
                congestion_markdown,
                congestion_rows,
                pair_rows,
                simulated_pair_times,
                write_congestion_csvs,
            )

            rows = pairs = []
            if st.congestion is not None:
                rows = congestion_rows(net, res, st.congestion, st.congestion_shortest)
                pairs = pair_rows(st.congestion)
                write_congestion_csvs(tmp, rows, pairs)
            parts += [congestion_markdown(st.congestion, rows, pairs, st.congestion_note,
                                          routing=scenario.simulation.routing,
                                          backlog=scenario.simulation.mode == "fleet" and scenario.simulation.fleet.backlog,
                                          carried=run_carried(st),
                                          simulated=simulated_pair_times(net, st.runs) if st.runs else None),
                      ""]
        from ..interchange.graphml import export_graphml

        export_graphml(tmp / "network.graphml", net, res, occ, pos, name=scenario.name)
        if critical is not None:
            from ..planning import speed_overlay_rules, with_fleet
            from .plan_tables import plan_markdown, write_plan_files

            critical = with_fleet(critical, pos)  # the fleet's measure beside the section study's
            limits = st.speed_caps[0] if st.speed_caps is not None else None
            applied = overlay[1] if overlay is not None else None  # kept: the new overlay replaces the old one
            rules = speed_overlay_rules(critical, limits, applied)
            write_plan_files(tmp, critical, rules)
            from .sim_tables import empty_trips_line

            parts += [plan_markdown(critical, rules, default_robot=scenario.robot is None,
                                    empty_line=empty_trips_line(scenario, net, sim_results)), ""]
        reproduce = " ".join(["robotraffic", *argv]) if argv else "robotraffic loads SCENARIO"
        parts += ["## Reproduce", "", f"`{reproduce}` (seed {scenario.seed})", ""]
        (tmp / "summary.md").write_text("\n".join(parts), encoding="utf-8")
        (tmp / "manifest.json").write_text(
            json.dumps(manifest(scenario_file, scenario, argv, timings, settings), indent=2) + "\n", encoding="utf-8"
        )
        if figures:
            from .figure_worker import finish

            finish()  # the figures the helper drew meanwhile (figure_worker.loads_map returns at once)
    return dest


def write_loads_report(dest, st, *, scenario_file, argv, figures=True) -> Path:
    """The ``robotraffic loads`` report: :func:`write_report` of a study without simulation."""
    return write_report(dest, st, scenario_file=scenario_file, argv=argv, figures=figures)
