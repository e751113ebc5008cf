"""replay.html in a real browser: Debian's chromium driven by playwright (no browser download).

The page is opened from file:// with every network request refused; the test presses play,
advances the time slider, switches the replication, and reads back where the page drew every
robot (``window.replay.positions()``, metres) — checked against hops.csv interpolated here
(tests/test_replay.py: :func:`interpolate`, written apart from the package). A screenshot is
kept in tests/artifacts/replay.png for a human to look at (that folder's content is not
committed; .gitignore).
"""

from __future__ import annotations

import math
import os
import shutil
from pathlib import Path

import pytest

from helpers import write_yaml
from test_replay import by_robot, expected_open, geometry, hall_doc, interpolate, open_doc, read_csv

ARTIFACTS = Path(__file__).parent / "artifacts"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run"]


def _chromium() -> str | None:
    for p in (os.environ.get("ROBOTRAFFIC_CHROMIUM"), "/usr/bin/chromium", shutil.which("chromium"),
              shutil.which("chromium-browser")):
        if p and Path(p).is_file() and os.access(p, os.X_OK):
            return p
    return None


CHROMIUM = _chromium()
try:
    from playwright.sync_api import sync_playwright
except ImportError:  # pragma: no cover
    sync_playwright = None

pytestmark = [
    pytest.mark.skipif(sync_playwright is None, reason="playwright is not installed (pip install -e '.[test]')"),
    pytest.mark.skipif(CHROMIUM is None, reason="no Chromium found at /usr/bin/chromium or on PATH (Debian: "
                       "apt-get install chromium; .ci/run does it); the browser test of replay.html is skipped"),
]


@pytest.fixture(scope="module")
def replay_report(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("replay")
    d = hall_doc(duration=600.0)
    from robotraffic.cli import main

    assert main(["run", str(write_yaml(tmp, d)), "--replay", "--out", str(tmp / "rep")]) == 0
    return tmp / "rep", d


def _expected(rep: Path, d: dict, replication: int, t: float) -> dict[str, tuple[float, float]]:
    tau, xy = geometry(d)
    groups = by_robot(read_csv(rep / "hops.csv"))
    return {str(robot): interpolate(hs, tau, xy, t) for (r, robot), hs in groups.items() if r == replication}


def _check(page, rep, d, replication, expected=None):
    t = page.evaluate("window.replay.time()")
    drawn = page.evaluate("window.replay.positions()")
    want = (expected or _expected)(rep, d, replication, t)
    assert drawn.keys() == want.keys(), (t, sorted(drawn), sorted(want))
    for robot, p in drawn.items():
        assert math.dist(p, want[robot]) < 1e-3, (replication, t, robot, p, want[robot])  # times kept to 0.1 ms
    marks = page.evaluate("window.replay.markers()")  # the marker centres on the canvas, near those positions
    slack = page.evaluate("window.replay.markerSlack()")
    assert marks.keys() == drawn.keys()
    for robot, m in marks.items():
        assert math.dist(m, page.evaluate(f"window.replay.toCanvas({drawn[robot][0]}, {drawn[robot][1]})")) <= slack
    return t, drawn


def test_replay_in_chromium(replay_report):
    rep, d = replay_report
    requests, errors = [], []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        try:
            page = browser.new_page(viewport={"width": 1280, "height": 760})
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)

            def refuse(route):
                if not route.request.url.startswith(("file:", "data:", "about:")):
                    requests.append(route.request.url)
                    route.abort()
                else:
                    route.continue_()

            page.route("**/*", refuse)
            page.goto((rep / "replay.html").resolve().as_uri())
            page.wait_for_function("window.replay !== undefined")
            assert "replay" in page.title()
            end = page.evaluate("window.replay.end()")
            assert end > 500
            # at t = 0 every robot stands at its start
            _check(page, rep, d, 0)
            # play at the highest speed: simulated time advances, robots move
            page.select_option("#speed", "300")
            page.click("#play")
            page.wait_for_function("window.replay.time() > 20", timeout=15000)
            assert page.evaluate("window.replay.playing()")
            page.click("#play")  # pause
            assert not page.evaluate("window.replay.playing()")
            t_paused, _ = _check(page, rep, d, 0)
            # advance the slider with the keyboard and by setting it, as a user drags it
            page.focus("#slider")
            for _ in range(40):
                page.keyboard.press("ArrowRight")
            t_keys, _ = _check(page, rep, d, 0)
            assert t_keys > t_paused
            page.fill("#slider", str(round(end * 0.37, 3)))
            t_set, drawn = _check(page, rep, d, 0)
            assert abs(t_set - end * 0.37) < 1e-6
            moving = sum(1 for r, hs in by_robot(read_csv(rep / "hops.csv")).items() if r[0] == 0)
            assert len(drawn) == moving == d["simulation"]["fleet"]["robots"]
            # many more instants, through the page's own seek
            for frac in (0.013, 0.2, 0.5, 0.77, 0.999):
                page.evaluate(f"window.replay.seek({end * frac})")
                _check(page, rep, d, 0)
            # a deadlock or gridlock is marked at its time
            deadlocks = [x for x in read_csv(rep / "deadlocks.csv") if x["replication"] == "0"]
            assert deadlocks
            ev = deadlocks[len(deadlocks) // 2]
            page.evaluate(f"window.replay.seek({float(ev['time'])})")
            marked = page.evaluate("window.replay.events()")
            assert any(abs(m["time"] - float(ev["time"])) < 1e-3 and m["kind"] == ev["kind"]
                       and [str(r) for r in m["robots"]] == ev["robots"].split() for m in marked)
            # the other replication
            page.select_option("#rep", "1")
            assert page.evaluate("window.replay.replication()") == 1
            page.evaluate(f"window.replay.seek({end * 0.61})")
            _check(page, rep, d, 1)
            page.evaluate(f"window.replay.seek({end * 0.23})")
            page.select_option("#rep", "0")
            _check(page, rep, d, 0)
            # at every event's time the labels of the events shown do not overlap (they did: two
            # deadlocks among neighbouring robots wrote their names over each other)
            stacked = 0
            for x in deadlocks:
                page.evaluate(f"window.replay.seek({float(x['time']) + 0.5})")
                boxes = page.evaluate("window.replay.eventLabels()")
                assert len(boxes) <= len(page.evaluate("window.replay.events()"))
                for i, a in enumerate(boxes):
                    for b in boxes[i + 1:]:
                        assert not (a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]), (x["time"], a, b)
                stacked = max(stacked, len(boxes))
            assert stacked >= 2  # the hall has moments with two events shown at once: the case was exercised
            page.evaluate(f"window.replay.seek({float(ev['time']) + 0.5})")  # the picture: a deadlock marked
            assert page.evaluate("window.replay.events()")
            ARTIFACTS.mkdir(exist_ok=True)
            page.screenshot(path=str(ARTIFACTS / "replay.png"))
        finally:
            browser.close()
    assert not requests, requests  # nothing asked of the network
    assert not errors, errors
    assert (ARTIFACTS / "replay.png").stat().st_size > 10_000


def test_open_mode_replay_in_chromium(tmp_path):
    """Open mode: robots appear at their origin when their trip departs and vanish on arrival."""
    d = open_doc()
    from robotraffic.cli import main

    assert main(["run", str(write_yaml(tmp_path, d)), "--replay", "--no-figures", "--out", str(tmp_path / "r")]) == 0
    rep = tmp_path / "r"
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        try:
            page = browser.new_page()
            page.goto((rep / "replay.html").resolve().as_uri())
            page.wait_for_function("window.replay !== undefined")
            counts = []
            for t in range(0, 1200, 37):
                page.evaluate(f"window.replay.seek({t + 0.25})")
                _, drawn = _check(page, rep, d, 0, expected_open)
                counts.append(len(drawn))
        finally:
            browser.close()
    assert max(counts) >= 2 and min(counts) == 0  # robots come and go


def test_sections_of_several_lanes_get_a_white_centre_line_in_chromium(tmp_path):
    """As on the maps: a two-lane section is drawn with a white dashed centre line, and the legend says so."""
    d = open_doc(duration=60.0)
    d["network"]["edges"][0]["lanes"] = 2  # A - l: two lanes per direction; A - e (edge 2) keeps one
    from robotraffic.cli import main

    assert main(["run", str(write_yaml(tmp_path, d)), "--replay", "--no-figures", "--out", str(tmp_path / "r")]) == 0
    xy = {n["id"]: (n["x"], n["y"]) for n in d["network"]["nodes"]}
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        try:
            page = browser.new_page()
            page.goto((tmp_path / "r" / "replay.html").resolve().as_uri())
            page.wait_for_function("window.replay !== undefined")
            page.evaluate("window.replay.seek(0)")
            shown = page.evaluate("getComputedStyle(document.getElementById('lanes-legend')).display")

            def whites(a, b):  # pixels along the middle half brighter than an idle section (#ccc, 204)
                pts = []
                for k in range(40):
                    f = 0.25 + 0.5 * k / 39
                    x, y = (xy[a][0] + f * (xy[b][0] - xy[a][0]), xy[a][1] + f * (xy[b][1] - xy[a][1]))
                    pts.append(page.evaluate(f"window.replay.toCanvas({x}, {y})"))
                return page.evaluate("""pts => { const c = document.getElementById('view').getContext('2d');
                    return pts.filter(([x, y]) => { const d = c.getImageData(Math.round(x), Math.round(y), 1, 1).data;
                                                    return d[0] > 220 && d[1] > 220 && d[2] > 220; }).length; }""", pts)

            two, one = whites("A", "l"), whites("A", "e")
        finally:
            browser.close()
    assert shown != "none"
    assert two >= 5 and one == 0, (two, one)
