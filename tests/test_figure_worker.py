"""The loads command's figure helper (report/figure_worker.py) and the pyplot-free figures (figures.py).

* With the helper forced on, the command's process never imports matplotlib and the report is the
  same bytes, PNG included, as without it; a helper that died is replaced by drawing in-process.
* The figures drawn on a bare Figure with one draw give the same PNG bytes as pyplot's figures
  saved the old way (``plt.subplots``, ``tight_layout``, ``savefig``, which draws twice).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from robotraffic.generators import grid_document

ROOT = Path(__file__).resolve().parents[1]


def _grid(tmp_path: Path) -> Path:
    d = grid_document(4, 4)
    d["network"]["landmarks"] = [{"id": "L1", "x": 15.0, "y": 5.0}]
    d["network"]["edges"][0]["oneway"] = True
    d["loads"] = {"rule": "edge-simple", "method": "exact"}
    f = tmp_path / "g.yaml"
    f.write_text(yaml.safe_dump(d))
    return f


def _run(code: str, overlap: str) -> str:
    env = dict(os.environ, ROBOTRAFFIC_OVERLAP=overlap)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env).stdout


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and p.name not in ("manifest.json", "summary.md")}


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the helper forks on Linux only")
def test_helper_draws_the_same_report_and_the_command_never_imports_matplotlib(tmp_path):
    f = _grid(tmp_path)
    outs = {}
    for overlap in ("1", "0"):
        out = tmp_path / f"r{overlap}"
        code = (f"import sys; from robotraffic.cli import main; rc = main(['loads', {str(f)!r}, '--out', {str(out)!r}]); "
                "lean = 'matplotlib.lines' in sys.modules and 'antialiased' not in (sys.modules['matplotlib.lines']"
                ".Line2D.set.__doc__ or ''); print(rc, 'matplotlib' in sys.modules, lean)")
        outs[overlap] = _run(code, overlap).split("\n")[-2]
    # with the helper, matplotlib stayed out of the command; without, the command imported it lean
    assert outs == {"1": "0 False False", "0": "0 True True"}
    a, b = _files(tmp_path / "r1"), _files(tmp_path / "r0")
    assert "figures/loads_map.png" in a and a == b  # every CSV, the GraphML and the PNG, byte for byte
    strip = lambda p: p.read_text().replace(str(p.parent), "OUT")  # noqa: E731 - the reproduce line names the folder
    assert strip(tmp_path / "r1" / "summary.md") == strip(tmp_path / "r0" / "summary.md")


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the helper forks on Linux only")
def test_a_dead_helper_is_replaced_by_drawing_in_process(tmp_path):
    f = _grid(tmp_path)
    code = f"""
import os, signal, sys
from robotraffic.network import RoadNetwork
from robotraffic.scenario import load_scenario
from robotraffic.loads import analytic_loads, section_loads
from robotraffic.report import figure_worker as fw
sc = load_scenario({str(f)!r}); net = RoadNetwork(sc); res = analytic_loads(sc, net)
fwd, bwd = section_loads(net, res.arc_traversals)
with fw.overlapped() as on:
    fw.loads_map({str(tmp_path / 'a.png')!r}, sc, net, res.node_xi, fwd + bwd, "t")
    fw.finish()  # the helper's PNG written
    before = 'matplotlib' in sys.modules
    os.kill(fw._ACTIVE.pid, signal.SIGKILL); os.waitpid(fw._ACTIVE.pid, 0)
    fw.loads_map({str(tmp_path / 'b.png')!r}, sc, net, res.node_xi, fwd + bwd, "t")
print(on, before, 'matplotlib' in sys.modules)
"""
    assert _run(code, "1").split("\n")[-2] == "True False True"  # the first in the helper, the second here
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()


def test_when_to_fork(monkeypatch):
    from robotraffic.report import figure_worker as fw

    for value, want in (("1", True), ("yes", True), ("0", False), ("", False), ("false", False)):
        monkeypatch.setenv("ROBOTRAFFIC_OVERLAP", value)
        assert fw.wanted() is (want and sys.platform.startswith("linux")), value
    monkeypatch.delenv("ROBOTRAFFIC_OVERLAP")
    monkeypatch.setattr(os, "getloadavg", lambda: (99.0, 99.0, 99.0))
    assert fw.wanted() is False  # no free core
    import threading

    monkeypatch.setenv("ROBOTRAFFIC_OVERLAP", "1")
    monkeypatch.setattr(threading, "active_count", lambda: 2)
    assert fw.wanted() is False  # never fork a process with other threads


def test_bare_figures_give_pyplots_bytes(tmp_path, monkeypatch):
    """The old way, pyplot and a two-draw savefig, as the independent reference for every figure kind."""
    from types import SimpleNamespace

    import matplotlib.pyplot as plt
    import numpy as np

    from robotraffic.loads import analytic_loads, section_loads
    from robotraffic.network import RoadNetwork
    from robotraffic.report import figures
    from robotraffic.scenario import load_scenario

    sc = load_scenario(_grid(tmp_path))
    net = RoadNetwork(sc)
    res = analytic_loads(sc, net)
    fwd, bwd = section_loads(net, res.arc_traversals)
    rows = [("r0c0", "r3c3", "node", f"n{i}", 0.1 * i, 0.1 * i + 0.02 * (-1) ** i, 100, 0.05 * i, 0.1 * i + 0.1, 0.5,
             i % 3 != 0) for i in range(1, 8)]
    ell = SimpleNamespace(rows=[(float(i), float(i), float(i), 0.0, 0.05 + 0.01 * i, 0.03, 0.001, 0.04, 0.03, ev)
                                for i, ev in enumerate(["predict", "fix", "predict", "no-fix"])])
    path_xy = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    run = SimpleNamespace(rows=[(0, s, 0, 0, 0, 0, 0, 0.01 * s, 0.02 + 0.001 * s) for s in range(20)])
    freq = np.zeros((40, 40))
    freq[18:22, 5:35] = 0.3
    draws = {
        "loads": lambda p: figures.loads_map(p, sc, net, res.node_xi, fwd + bwd, "t"),
        "validation": lambda p: figures.validation_scatter(p, rows, "t"),
        "ellipses": lambda p: figures.ellipses(p, sc, ell, path_xy, "t"),
        "sigma": lambda p: figures.sigma_profile(p, [run], ["a"], 0.05, "t"),
        "map_matrix": lambda p: figures.map_matrix_image(p, sc, freq, (-1.0, 39.0, -20.0, 20.0), path_xy, "t", 0.05),
    }
    for name, draw in draws.items():
        draw(tmp_path / f"{name}-new.png")

    def old_new_figure(nrows=1, ncols=1, *, figsize, dpi, layout=None, **kw):
        return plt.subplots(nrows, ncols, figsize=figsize, dpi=dpi, layout=layout, **kw)

    def old_save(fig, path, *, tight=True):  # the same zlib level (the pixels are compared below)
        if tight:
            fig.tight_layout()
        fig.savefig(path, pil_kwargs={"compress_level": figures.PNG_COMPRESS_LEVEL})
        plt.close(fig)

    monkeypatch.setattr(figures, "new_figure", old_new_figure)
    monkeypatch.setattr(figures, "save", old_save)
    for name, draw in draws.items():
        draw(tmp_path / f"{name}-old.png")
        assert (tmp_path / f"{name}-new.png").read_bytes() == (tmp_path / f"{name}-old.png").read_bytes(), name


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the helper forks on Linux only")
def test_loads_map_returns_at_once_and_finish_writes_the_helpers_png(tmp_path):
    """The helper writes no file: the PNG exists only once finish() (or leaving the block) wrote the
    bytes it sent back, the same bytes as drawn in-process; an error in the block drops the pending
    figure and kills the helper."""
    f = _grid(tmp_path)
    code = f"""
import os, sys
from pathlib import Path
from robotraffic.network import RoadNetwork
from robotraffic.scenario import load_scenario
from robotraffic.loads import analytic_loads, section_loads
from robotraffic.report import figure_worker as fw
sc = load_scenario({str(f)!r}); net = RoadNetwork(sc); res = analytic_loads(sc, net)
fwd, bwd = section_loads(net, res.arc_traversals)
a, b, c = (Path({str(tmp_path)!r}) / n for n in ("a.png", "b.png", "c.png"))
with fw.overlapped() as on:
    fw.loads_map(a, sc, net, res.node_xi, fwd + bwd, "t")
    fw.loads_map(b, sc, net, res.node_xi, 2 * (fwd + bwd), "t2")
    sent = (a.exists(), b.exists(), len(fw._PENDING))
    fw.finish()
    done = (a.exists(), b.exists(), len(fw._PENDING))
pid = None
try:
    with fw.overlapped():
        pid = fw._ACTIVE.pid
        fw.loads_map(c, sc, net, res.node_xi, fwd + bwd, "t")
        raise KeyError("boom")
except KeyError:
    pass
try:
    os.kill(pid, 0)
    alive = True
except ProcessLookupError:
    alive = False
print(on, sent, done, c.exists(), alive, 'matplotlib' in sys.modules)
"""
    assert _run(code, "1").split("\n")[-2] == "True (False, False, 2) (True, True, 0) False False False"
    code_here = f"""
from pathlib import Path
from robotraffic.network import RoadNetwork
from robotraffic.scenario import load_scenario
from robotraffic.loads import analytic_loads, section_loads
from robotraffic.report import figures
sc = load_scenario({str(f)!r}); net = RoadNetwork(sc); res = analytic_loads(sc, net)
fwd, bwd = section_loads(net, res.arc_traversals)
figures.loads_map(Path({str(tmp_path / "a0.png")!r}), sc, net, res.node_xi, fwd + bwd, "t")
figures.loads_map(Path({str(tmp_path / "b0.png")!r}), sc, net, res.node_xi, 2 * (fwd + bwd), "t2")
print("ok")
"""
    _run(code_here, "0")
    for n in ("a", "b"):
        assert (tmp_path / f"{n}.png").read_bytes() == (tmp_path / f"{n}0.png").read_bytes(), n


def test_lean_matplotlib_skips_only_documentation():
    """In a fresh process the helper's import leaves Artist.set undocumented (the time it saves) and
    the figures' code paths working; once matplotlib's Artists are imported it does nothing."""
    code = """
from robotraffic.report import figure_worker as fw
first = fw.lean_matplotlib()
from matplotlib.lines import Line2D
from robotraffic.report import figures
print(first, Line2D.set.__doc__ is None or "antialiased" not in Line2D.set.__doc__, fw.lean_matplotlib())
"""
    assert _run(code, "0").split("\n")[-2] == "True True False"
    code = "from matplotlib.lines import Line2D; print('antialiased' in Line2D.set.__doc__)"
    assert _run(code, "0").split("\n")[-2] == "True"  # what it skips: the property list of set()


def test_the_png_level_changes_bytes_not_pixels(tmp_path, monkeypatch):
    import numpy as np
    from PIL import Image

    from robotraffic.loads import analytic_loads, section_loads
    from robotraffic.network import RoadNetwork
    from robotraffic.report import figures
    from robotraffic.scenario import load_scenario

    sc = load_scenario(_grid(tmp_path))
    net = RoadNetwork(sc)
    res = analytic_loads(sc, net)
    fwd, bwd = section_loads(net, res.arc_traversals)
    figures.loads_map(tmp_path / "a.png", sc, net, res.node_xi, fwd + bwd, "t")
    monkeypatch.setattr(figures, "PNG_COMPRESS_LEVEL", 6)  # PIL's default
    figures.loads_map(tmp_path / "b.png", sc, net, res.node_xi, fwd + bwd, "t")
    a, b = ((tmp_path / n).read_bytes() for n in ("a.png", "b.png"))
    assert a != b
    pa, pb = (np.asarray(Image.open(tmp_path / n)) for n in ("a.png", "b.png"))
    assert pa.shape == pb.shape and pa.shape[0] > 100 and np.array_equal(pa, pb)


def test_font_tables_read_once_give_the_same_png(tmp_path):
    """The helper's cache of font tables (figure_worker.font_tables_once) changes no pixel: every
    figure kind drawn with and without it, in fresh processes, the same bytes."""
    f = _grid(tmp_path)
    code = f"""
import sys
from pathlib import Path
from robotraffic.network import RoadNetwork
from robotraffic.scenario import load_scenario
from robotraffic.loads import analytic_loads, section_loads
from robotraffic.report import figure_worker as fw, figures
once = sys.argv[1] == "1"
if once:
    assert fw.font_tables_once() and not fw.font_tables_once()
sc = load_scenario({str(f)!r}); net = RoadNetwork(sc); res = analytic_loads(sc, net)
fwd, bwd = section_loads(net, res.arc_traversals)
rows = [("r0c0", "r3c3", "node", f"n{{i}}", 0.1 * i, 0.12 * i, 100, 0.05 * i, 0.1 * i + 0.1, 0.5, i % 3 != 0)
        for i in range(1, 8)]
out = Path({str(tmp_path)!r})
figures.loads_map(out / f"l{{int(once)}}.png", sc, net, res.node_xi, fwd + bwd, "t")
figures.validation_scatter(out / f"v{{int(once)}}.png", rows, "t")
print("ok")
"""
    for once in ("0", "1"):
        r = subprocess.run([sys.executable, "-c", code, once], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    for n in ("l", "v"):
        assert (tmp_path / f"{n}0.png").read_bytes() == (tmp_path / f"{n}1.png").read_bytes(), n


def _old_loads_map(path, scenario, net, node_xi, section_xi, title, label="load ξ (node: visit probability; "
                   "section: passes per trip)"):
    """figures.loads_map as it was before it was split into draft / ahead / finish: every artist made
    with its values, in one go (the independent reference of the tests below)."""
    import matplotlib as mpl
    import numpy as np
    from matplotlib.collections import LineCollection
    from matplotlib.legend_handler import HandlerTuple
    from matplotlib.lines import Line2D
    from matplotlib.patches import Polygon

    from robotraffic.report import figures

    fig, ax = figures.new_figure(figsize=figures.MAP_FIGSIZE, dpi=110)
    for poly in scenario.network.obstacles:
        ax.add_patch(Polygon(np.array(poly), closed=True, facecolor="0.85", edgecolor="0.5", zorder=0))
    vmax = max(float(section_xi.max(initial=0.0)), float(node_xi.max(initial=0.0)), 1e-12)
    cmap = mpl.colormaps[figures.LOADS_CMAP]
    segs = [net.xy[[s.u, s.v]] for s in net.sections]
    widths = 1.0 + 7.0 * section_xi / vmax
    single = np.array([s.single_lane for s in net.sections], dtype=bool)
    for sel, style, gid in ((~single, "solid", "sections"), (single, (0, (1.2, 0.8)), "single-lane")):
        if sel.any():
            ax.add_collection(LineCollection([segs[i] for i in np.flatnonzero(sel)], colors=cmap(section_xi[sel] / vmax),
                                             linewidths=widths[sel], linestyles=style, zorder=1, gid=gid,
                                             capstyle="butt"))
    multi = np.array([s.lanes > 1 and not s.single_lane for s in net.sections], dtype=bool)
    if multi.any():
        ax.add_collection(LineCollection([segs[i] for i in np.flatnonzero(multi)], colors="white",
                                         linewidths=0.8, linestyles=(0, (4, 3)), zorder=1.2, gid="multi-lane"))
    figures.oneway_arrows(ax, net)
    dock = np.array([k == "dock" for k in net.kind])
    sc = ax.scatter(net.xy[~dock, 0], net.xy[~dock, 1], c=node_xi[~dock], cmap=cmap, vmin=0, vmax=vmax,
                    s=40 + 260 * node_xi[~dock] / vmax, edgecolors="k", zorder=2, label="crossing")
    ax.scatter(net.xy[dock, 0], net.xy[dock, 1], c=node_xi[dock], cmap=cmap, vmin=0, vmax=vmax,
               s=140, marker="s", edgecolors="k", zorder=2, label="dock")
    box = {"boxstyle": "round,pad=0.15", "fc": "white", "ec": "0.6", "lw": 0.4, "alpha": 0.9}
    for i, nid in enumerate(net.node_ids):
        ax.annotate(nid, net.xy[i], xytext=(10, 8), textcoords="offset points", fontsize=7, zorder=5, bbox=box,
                    gid="node-label")
    if scenario.network.landmarks:
        lm = np.array([[m.x, m.y] for m in scenario.network.landmarks])
        ax.scatter(lm[:, 0], lm[:, 1], marker="*", s=120, c="tab:red", zorder=3, label="landmark")
        for m in scenario.network.landmarks:
            ax.annotate(m.id, (m.x, m.y), xytext=(7, -12), textcoords="offset points", fontsize=7, color="tab:red",
                        zorder=5, bbox=box, gid="landmark-label")
    if any(s.oneway for s in net.sections):
        ax.plot([], [], color="k", marker=">", ls="-", lw=1, ms=5, label="one-way (arrow: direction)")
    if single.any():
        ax.plot([], [], color="0.3", ls=(0, (1.2, 0.8)), lw=3, label="single lane (both ways, one at a time)")
    handles, labels = ax.get_legend_handles_labels()
    legend_kw = {}
    if multi.any():
        lanes = sorted({s.lanes for s in net.sections if s.lanes > 1 and not s.single_lane})
        handles.append((Line2D([], [], color="0.3", lw=3), Line2D([], [], color="white", lw=0.8, ls=(0, (4, 3)))))
        labels.append(f"{' or '.join(map(str, lanes))} lanes per direction (white centre line)")
        legend_kw["handler_map"] = {tuple: HandlerTuple(ndivide=None)}
    cb = fig.colorbar(sc, ax=ax)
    cb.set_label(label)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.margins(0.08)
    ax.set_title(title, fontsize=10)
    ax.legend(handles, labels, **figures.MAP_LEGEND, **legend_kw)
    figures.save(fig, path)


def _lanes_grid(tmp_path: Path) -> Path:
    """The 4 × 4 grid with a landmark, a one-way, a two-lane and a single-lane section: every branch of the map."""
    d = yaml.safe_load(_grid(tmp_path).read_text())
    d["network"]["edges"][1]["lanes"] = 2
    d["network"]["edges"][2]["single_lane"] = True
    f = tmp_path / "lanes.yaml"
    f.write_text(yaml.safe_dump(d))
    return f


@pytest.mark.slow  # ≈ 17 s of pixel comparisons (make test-slow)
def test_a_drafted_load_map_is_the_one_drawn_in_one_go(tmp_path):
    """draft → ahead (tick artists, text layout: the helper's work while the loads are computed) →
    finish gives the bytes of the map made in one go with its values (the code before the split),
    for loads of every scale (the colour bar's ticks and offset text follow vmax: 1e-4 … 1e3, and
    all zeros), with and without the ahead step, and with another figure drawn in between."""
    import numpy as np

    from robotraffic.loads import analytic_loads, section_loads
    from robotraffic.network import RoadNetwork
    from robotraffic.report import figures
    from robotraffic.scenario import load_scenario

    sc = load_scenario(_lanes_grid(tmp_path))
    net = RoadNetwork(sc)
    assert any(s.lanes > 1 for s in net.sections) and any(s.single_lane for s in net.sections)
    res = analytic_loads(sc, net)
    fwd, bwd = section_loads(net, res.arc_traversals)
    for scale in (1.0, 1e-4, 1e3, 0.0):
        node, sec = scale * res.node_xi, scale * (fwd + bwd)
        _old_loads_map(tmp_path / "old.png", sc, net, node, sec, f"t {scale}")
        want = (tmp_path / "old.png").read_bytes()
        d1, d2 = figures.loads_map_draft(sc, net), figures.loads_map_draft(sc, net)
        figures.loads_map_ahead(d1)
        figures.validation_scatter(tmp_path / "other.png", [("a", "b", "node", "n", 0.2, 0.3, 10, 0.1, 0.5, 0.5, True)],
                                   "x")
        figures.loads_map_finish(d1, tmp_path / "ahead.png", node, sec, f"t {scale}")
        figures.loads_map_finish(d2, tmp_path / "plain.png", node, sec, f"t {scale}")
        figures.loads_map(tmp_path / "whole.png", sc, net, node, sec, f"t {scale}")
        for name in ("ahead", "plain", "whole"):
            assert (tmp_path / f"{name}.png").read_bytes() == want, (scale, name)
    with pytest.raises(ValueError):  # values that do not fit the draft are refused, not drawn
        figures.loads_map_finish(figures.loads_map_draft(sc, net), tmp_path / "x.png", res.node_xi[:-1], fwd + bwd, "t")
    with pytest.raises(ValueError):
        figures.loads_map_finish(figures.loads_map_draft(sc, net), tmp_path / "x.png", res.node_xi * np.nan, fwd, "t")


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the helper forks on Linux only")
def test_the_helper_finishes_the_draft_it_was_sent(tmp_path):
    """draft_loads_map before the loads: the helper drafts the map, loads_map sends only the values and
    the helper finishes that draft (it answers "draft"), with the bytes of the map drawn in one go in
    this process; a loads_map of other objects than the drafted ones is drawn whole."""
    f = _lanes_grid(tmp_path)
    code = f"""
import sys
from pathlib import Path
from robotraffic.network import RoadNetwork
from robotraffic.scenario import load_scenario
from robotraffic.loads import analytic_loads, section_loads
from robotraffic.report import figure_worker as fw
sc = load_scenario({str(f)!r}); net = RoadNetwork(sc)
out = Path({str(tmp_path)!r})
got = []
with fw.overlapped() as on:
    fw.draft_loads_map(sc, net)
    res = analytic_loads(sc, net); fwd, bwd = section_loads(net, res.arc_traversals)
    fw.loads_map(out / "a.png", sc, net, res.node_xi, fwd + bwd, "t")
    fw.loads_map(out / "b.png", load_scenario({str(f)!r}), net, res.node_xi, 3 * (fwd + bwd), "t3")
    for _ in range(2):
        fw._PENDING.pop(0)
        done, value = fw._ACTIVE.receive()
        got.append((done, value[0]))
        (out / ("a.png", "b.png")[len(got) - 1]).write_bytes(value[1])
print(on, got, 'matplotlib' in sys.modules)
"""
    assert _run(code, "1").split("\n")[-2] == "True [(True, 'draft'), (True, None)] False"
    from robotraffic.loads import analytic_loads, section_loads
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import load_scenario

    sc = load_scenario(f)
    net = RoadNetwork(sc)
    res = analytic_loads(sc, net)
    fwd, bwd = section_loads(net, res.arc_traversals)
    _old_loads_map(tmp_path / "a0.png", sc, net, res.node_xi, fwd + bwd, "t")
    _old_loads_map(tmp_path / "b0.png", sc, net, res.node_xi, 3 * (fwd + bwd), "t3")
    for n in ("a", "b"):
        assert (tmp_path / f"{n}.png").read_bytes() == (tmp_path / f"{n}0.png").read_bytes(), n


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the helper forks on Linux only")
def test_a_load_map_sent_early_is_claimed_only_by_the_same_arguments(tmp_path):
    """loads_map_early (``loads`` sends the map before its rule comparison): the report's loads_map
    with the same arguments sends nothing more and gets the helper's PNG (finished from the draft);
    other values are drawn anew and the early map's reply is dropped; the PNGs are those of the
    map drawn in one go."""
    f = _lanes_grid(tmp_path)
    code = f"""
import sys
from pathlib import Path
from robotraffic.network import RoadNetwork
from robotraffic.scenario import load_scenario
from robotraffic.loads import analytic_loads, section_loads
from robotraffic.report import figure_worker as fw
sc = load_scenario({str(f)!r}); net = RoadNetwork(sc)
out = Path({str(tmp_path)!r})
sent = []
with fw.overlapped() as on:
    submit = fw._ACTIVE.submit
    fw._ACTIVE.submit = lambda name, *a, **k: sent.append(name) or submit(name, *a, **k)
    fw.draft_loads_map(sc, net)
    res = analytic_loads(sc, net); fwd, bwd = section_loads(net, res.arc_traversals)
    fw.loads_map_early(sc, net, res.node_xi, fwd + bwd, "t")
    fw.loads_map(out / "a.png", sc, net, res.node_xi.copy(), fwd + bwd, "t")  # equal values: claimed
    first = (list(sent), len(fw._PENDING))
    fw.loads_map_early(sc, net, res.node_xi, fwd + bwd, "t")
    fw.loads_map(out / "b.png", sc, net, res.node_xi, 2 * (fwd + bwd), "t")  # other values: drawn anew
    second = (list(sent), len(fw._PENDING))
print(on, first, second, len(fw._PENDING), 'matplotlib' in sys.modules)
"""
    assert _run(code, "1").split("\n")[-2] == (
        "True (['loads_map_draft', 'loads_map_finish'], 1) "
        "(['loads_map_draft', 'loads_map_finish', 'loads_map', 'loads_map'], 3) 0 False")
    from robotraffic.loads import analytic_loads, section_loads
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import load_scenario

    sc = load_scenario(f)
    net = RoadNetwork(sc)
    res = analytic_loads(sc, net)
    fwd, bwd = section_loads(net, res.arc_traversals)
    _old_loads_map(tmp_path / "a0.png", sc, net, res.node_xi, fwd + bwd, "t")
    _old_loads_map(tmp_path / "b0.png", sc, net, res.node_xi, 2 * (fwd + bwd), "t")
    for n in ("a", "b"):
        assert (tmp_path / f"{n}.png").read_bytes() == (tmp_path / f"{n}0.png").read_bytes(), n
