"""Defects found by this session's strangers (and leftovers of earlier ones), one test each."""

from __future__ import annotations

from robotraffic.report.sweep_report import over_100


def test_a_delivered_share_above_100_percent_is_explained():
    """A point whose delivered / offered share reads 101 % or more gets the sentence saying why (the warm-up's
    backlog delivered in the measured span); 100 % (rounded) and NaN (a backlog) get none."""
    assert over_100({0: (1.0, ""), 1: (0.999, ""), 2: (float("nan"), "")}) == ""
    text = over_100({0: (1.0, ""), 3: (1.04, ""), 5: (1.2, "")})
    assert "points 3, 5" in text and "backlog" in text
    assert "point 4:" not in text and over_100({4: (1.004, "")}) == ""  # shown as 100 %


# ---------------------------------------------------------------- stranger B: a picking area with single-lane connectors
def test_a_reservation_that_runs_out_wakes_its_watchers_even_if_another_robot_looked_first():
    """Turn-taking's reservation of a single-lane section runs out at ``reserved_until``; a robot that asked
    ``is_free`` at that very time cleared it, and the lapse due then found nothing to do — the robots waiting
    on the empty section were never woken (a stranger's fleet froze at t = 1,497 s, reported as a deadlock)."""
    import simpy

    from robotraffic.sim.records import Robot
    from robotraffic.sim.resources import Slot

    env = simpy.Environment()
    lane = Slot(env, "W2-C5", "section", 1)
    lane.fair = (10.0, 5.0)
    out, w, v = Robot(1, 0), Robot(2, 0), Robot(3, 0)
    env.run(until=20.0)
    w.waiting_on, w.wait_since, w.event = [], 0.0, env.event()
    assert lane.try_take(out, 1)
    lane.watch(w)
    looks = []
    # another robot looks at the lane at t = 25, scheduled before the reservation's lapse: it runs first then
    env.timeout(5.0).callbacks.append(lambda _e: looks.append(lane.is_free(1, Robot(4, 0))))
    lane.release(out)  # w has watched 20 s: held free for it until 25 s
    assert lane.reserved is w and lane.reserved_until == 25.0
    w.waiting_on, w.event = [], env.event()  # w was refused its crossing meanwhile: it watches again
    lane.watch(w)
    v.waiting_on, v.event = [], env.event()
    lane.watch(v)
    woken = []
    w.event.callbacks.append(lambda _e: woken.append(("w", env.now)))
    v.event.callbacks.append(lambda _e: woken.append(("v", env.now)))
    env.run(until=30.0)
    assert looks == [True]  # the reservation had run out: free for anyone
    assert sorted(woken) == [("v", 25.0), ("w", 25.0)]  # and the lapse woke both watchers
    assert lane.reserved is None


def test_a_fleet_inside_the_guarantee_with_single_lane_connectors_does_not_freeze(tmp_path, capsys):
    """The stranger's picking area (tests/data/picking.yaml: a two-lane loop, one-way aisles, two single-lane
    two-way connectors, backlog, no dock capacities — `check`: inside the guarantee) with 24 robots: replication 2
    halted by a 'deadlock' at t = 1,497 s (robots waiting on an empty connector, the lost wake-up above)."""
    import os

    from helpers import run_cli

    src = os.path.join(os.path.dirname(__file__), "data", "picking.yaml")
    code, _, se = run_cli(capsys, "run", src, "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    assert "halted" not in se and "deadlock" not in se and "gridlock" not in se, se
    assert not (tmp_path / "r" / "deadlocks.csv").exists() or len(
        (tmp_path / "r" / "deadlocks.csv").read_text().splitlines()) <= 1
