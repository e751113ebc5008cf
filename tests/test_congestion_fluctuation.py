"""The coherent fluctuation of the fleet's size (loads/congestion/fluctuation.py; issue 11, heavy traffic)."""

from __future__ import annotations

import math
import os
import sys

import numpy as np
import pytest

from robotraffic.loads.congestion import fluctuation as fl
from robotraffic.loads.congestion import predict_congestion

sys.path.insert(0, os.path.dirname(__file__))
from test_congestion import MERGE22, ONE_SECTION, _open, _toy_open  # noqa: E402


def _birth_death(lam: float, departures, n_max: int = 4000) -> tuple[float, float]:
    """Mean and variance of the exact birth–death law π(N) ∝ Π_{k ≤ N} λ / d(k) (detailed balance)."""
    n = np.arange(n_max)
    logp = np.concatenate([[0.0], np.cumsum(np.log(lam / departures(n[1:])))])
    p = np.exp(logp - logp.max())
    p /= p.sum()
    mean = float((n * p).sum())
    return mean, float(((n - mean) ** 2 * p).sum())


@pytest.mark.parametrize("t0, b, lam", [(30.0, 0.0, 3.0), (30.0, 0.3, 2.0), (30.0, 0.5, 1.5)])
def test_population_law_is_the_birth_death_of_the_robots_under_way(t0, b, lam):
    # Births λ, deaths d(N) = N / T(N) with T(N) = T0 + b N (each robot under way slows the others): at κ = 1
    # the diffusion law must be the birth–death's. b = 0 is M/G/∞ (Poisson, variance = mean); with the
    # feedback the variance is N* / (1 − ε), ε = b N* / T (2.5 and 4 times the mean here). The diffusion is a
    # continuous law on a grid: its mean sits about half a robot above the integer law's (0.47 here), the
    # variance within 0.3 %.
    x = np.arange(0.025, 4000.0, 0.05)
    p = fl.population_law(lam, x, x / (t0 + b * x), 1.0)
    mean = float((x * p).sum())
    var = float(((x - mean) ** 2 * p).sum())
    want_mean, want_var = _birth_death(lam, lambda n: n / (t0 + b * n))
    assert abs(mean - want_mean) < 0.6, (mean, want_mean)
    assert var == pytest.approx(want_var, rel=0.01)
    if b == 0:
        assert want_var == pytest.approx(want_mean, rel=1e-9)  # the oracle itself: Poisson
    else:
        n_star = lam * t0 / (1 - b * lam)
        eps = b * n_star / (t0 + b * n_star)
        assert want_var == pytest.approx(n_star / (1 - eps), rel=0.02)  # the linear-noise approximation


def test_population_law_spread_is_kappa_times_the_response():
    # The coherent mode alone: the noise scaled by κ, so near N* the variance is κ λ / d'(N*) (the linear-noise
    # approximation; d = N / T(N) with T = T0 + b N: d' = T0 / T²). Small κ makes the law Gaussian: within 1 %.
    t0, b, lam = 30.0, 0.3, 2.0
    n_star = lam * t0 / (1 - b * lam)
    slope = t0 / (t0 + b * n_star) ** 2
    for kappa in (0.05, 0.2):
        x = np.arange(0.0025, 600.0, 0.005)
        p = fl.population_law(lam, x, x / (t0 + b * x), kappa)
        mean = float((x * p).sum())
        var = float(((x - mean) ** 2 * p).sum())
        assert var == pytest.approx(kappa * lam / slope, rel=0.01), kappa
    with pytest.raises(ValueError):
        fl.population_law(lam, x, x / t0, 0.0)


def test_local_variance_is_the_response_of_one_queue_with_its_service_fixed():
    # The part of λ dN*/dλ that a queue's own formula holds: Pollaczek–Khinchine, L = λ² E[S²] / (2 (1 − λ E[S]))
    # robots waiting and λ E[S] served, responds to its arrival rate with λ ∂N/∂λ = N + L / (1 − ρ) — computed
    # here by a centred difference of the closed form, against local_variance's algebra.
    m1, m2 = 5.0, 40.0
    for lam in (0.05, 0.1, 0.18):
        def pop(r):
            return r * m1 + r**2 * m2 / (2 * (1 - r * m1))
        h = 1e-6 * lam
        response = lam * (pop(lam + h) - pop(lam - h)) / (2 * h)
        waiting = lam**2 * m2 / (2 * (1 - lam * m1))
        assert fl.local_variance(pop(lam), [(waiting, lam * m1)]) == pytest.approx(response, rel=1e-6)
    assert fl.local_variance(3.0, []) == 3.0  # robots travelling with fixed holds: M/G/∞, the mean


def test_quadratic_through_three_points():
    n3 = np.array([10.0, 12.0, 15.0])
    x = np.array([0.0, 11.0, 20.0])
    f = lambda v: 2.0 - 0.5 * v + 0.03 * v**2  # noqa: E731
    got = fl.quadratic_through(n3, np.array([f(n3), 2 * f(n3)]), x)
    assert np.allclose(got, [f(x), 2 * f(x)], rtol=0, atol=1e-12)


@pytest.mark.parametrize("rho", [0.5, 0.8])
def test_one_queue_has_no_coherent_fluctuation(rho):
    # A dock feeding one section (M/D/1, D = 10 s): all of N's spread is the queue's own, which its formula
    # holds, so V_local = λ dN*/dλ and the coherent part κ is 0 up to the finite difference's error — the
    # trip time stays the closed form ρ D / (2 (1 − ρ)) + D. The same on two Poisson streams into one server
    # (MERGE22, two-lane sections, ρ = 0.7).
    sc = _open(ONE_SECTION, rho / 10.0)
    fp = predict_congestion(sc, tol=1e-9)
    info = fp.fluctuation
    assert not info["applied"] and info["kappa"] < 0.01, info
    assert info["v_resp"] == pytest.approx(info["v_local"], rel=0.01)
    assert fp.trip_time[0] == pytest.approx(10.0 + rho * 10.0 / (2 * (1 - rho)), rel=1e-6)
    sc, net = _toy_open(MERGE22, 0.14)
    info = predict_congestion(sc, net, tol=1e-10).fluctuation
    assert not info["applied"] and info["kappa"] * info["v_resp"] < fl.MIN_EXCESS_VARIANCE, info


def test_fixed_point_without_the_fluctuation_is_the_mean_field():
    # fluctuation=False returns the fixed point as it was; with it, where the coherent mode is negligible, the
    # same numbers and a note saying why
    sc = _open(ONE_SECTION, 0.05)
    a = predict_congestion(sc, tol=1e-9, fluctuation=False)
    b = predict_congestion(sc, tol=1e-9)
    assert a.fluctuation == {} and a.fluctuation_mean_field is None
    assert np.array_equal(a.trip_time, b.trip_time) and np.array_equal(a.q, b.q)
    assert "negligible" in b.fluctuation["note"]


def test_warm_started_fixed_point_is_the_cold_one_in_fewer_iterates():
    # The fluctuation's fixed points at λ (1 ± 2 %) start from the one at λ (`_mean_field(start=...)`): the same
    # fixed point to the tolerance, reached in fewer iterates; the start's own arrays are not changed. The paper's
    # workspace in open mode at 0.2 trips/s (refusals and re-meetings in the state), a tolerance of 1e-9.
    from robotraffic.loads.congestion import fixed_point as fpm
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import load_scenario
    from robotraffic.sim.routing import SswCache

    sc0 = load_scenario(os.path.join(os.path.dirname(__file__), "..", "scenarios", "paper-four-docks.yaml"))
    sc = sc0.model_copy(update={"simulation": sc0.simulation.model_copy(update={"mode": "open", "arrival_rate": 0.2})})
    net = RoadNetwork(sc)
    kw = dict(damping=0.7, tol=1e-9, max_iter=400, eps=1e-9, max_states=200_000, samples=20_000, cache=SswCache(net),
              progress=None)
    base = fpm._mean_field(sc, net, arrival_rate=None, **kw)
    kept_q, kept_meet = base.q.copy(), {t: v.copy() for t, v in base.terms["meet"].items()}
    cold = fpm._mean_field(sc, net, arrival_rate=0.204, **kw)
    warm = fpm._mean_field(sc, net, arrival_rate=0.204, start=base, **kw)
    assert cold.status == warm.status == "converged"
    assert warm.iterations < cold.iterations, (warm.iterations, cold.iterations)
    assert np.allclose(warm.trip_time, cold.trip_time, rtol=1e-6), (warm.trip_time, cold.trip_time)
    assert np.abs(warm.q - cold.q).max() < 1e-7
    assert not np.allclose(warm.trip_time, base.trip_time, rtol=1e-3)  # a different rate: a different fixed point
    assert np.array_equal(base.q, kept_q)
    assert all(np.array_equal(base.terms["meet"][t], v) for t, v in kept_meet.items())


@pytest.mark.slow
def test_heavy_traffic_trip_time_with_the_fleets_fluctuation_against_the_simulation():
    # The two-lane 4 × 4 hall of bench_congestion.py at 1.35 trips/s (simulated busiest utilisation 0.75): the
    # number of robots under way drifts as a whole (variance about 4 times its mean, correlation time about
    # 300 s), which the mean field leaves out — its trip time was 6 % short over six seeds. 100,000 simulated
    # trips, σ of the mean trip time by 20 batch means (about 3,700 s each, ≫ the correlation time): the
    # prediction within the 5 % (plus 3 σ), and the mean field outside 3 σ of the simulation.
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "benchmarks"))
    import bench_congestion as bc

    from robotraffic.network import RoadNetwork
    from robotraffic.sim import simulate

    sc0 = bc.layout("hall4x4-l2")
    net = RoadNetwork(sc0)
    sc = bc.open_mode(sc0, 1.35, duration=300.0 + 100_000 / 1.35)
    fp = predict_congestion(sc, net, tol=1e-4, eps=bc.EPS, **bc.FP_BUDGET)
    assert fp.status == "converged" and fp.fluctuation["applied"], fp.fluctuation
    shares = {(a, b): s for a, b, s in sc.od_pairs()}
    weights = np.array([shares[(od.origin, od.destination)] for od in fp.per_od])
    predicted = float(weights @ fp.trip_time)
    mean_field = float(weights @ fp.fluctuation_mean_field[0])
    trips = sorted((r for r in simulate(sc, net)[0].completed() if r.depart >= sc.simulation.warmup),
                   key=lambda r: r.depart)
    batches = np.array([b.mean() for b in np.array_split(np.array([r.arrive - r.depart for r in trips]), 20)])
    sim, se = float(batches.mean()), float(batches.std(ddof=1) / math.sqrt(len(batches)))
    assert abs(predicted - sim) < 0.05 * sim + 3 * se, (predicted, sim, se)
    assert abs(mean_field - sim) > 3 * se, (mean_field, sim, se)


def test_summary_says_what_the_fluctuation_did_and_where_to_read_about_it():
    # The paper's workspace in open mode at 0.2 trips/s (a predicted busiest 0.60): the summary's sentence gives the
    # mean field's mean trip time over the pairs (the same mean as the summary's "Predicted mean trip time") and how
    # much longer the averaged ones are, and names a section of docs/loads.md that exists (a stranger found the
    # reference broken).
    from robotraffic.report.congestion_tables import fluctuation_text
    from robotraffic.scenario import load_scenario

    root = os.path.join(os.path.dirname(__file__), "..")
    sc0 = load_scenario(os.path.join(root, "scenarios", "paper-four-docks.yaml"))
    sc = sc0.model_copy(update={"simulation": sc0.simulation.model_copy(update={"mode": "open", "arrival_rate": 0.2})})
    fp = predict_congestion(sc)
    assert fp.fluctuation["applied"], fp.fluctuation
    mean_field = float(np.mean(fp.fluctuation_mean_field[0]))
    longer = float(np.mean(fp.trip_time)) / mean_field - 1
    assert longer > 0
    text = fluctuation_text(fp)
    assert f"alone gives {mean_field:.1f} s (these are {longer:.1%} longer)" in text, text
    # the same expansion at 2 % less and more traffic: every pair's trip time between the two
    lo, hi = fp.fluctuation["sensitivity"]
    assert np.all(lo < fp.trip_time) and np.all(fp.trip_time < hi), (lo, fp.trip_time, hi)
    title = text.split('docs/loads.md, "')[1].split('"')[0]
    assert f"**{title}**" in open(os.path.join(root, "docs", "loads.md"), encoding="utf-8").read(), title


def test_summary_says_when_the_fixed_point_stops_converging_just_above_the_rate():
    # the two reasons not to average that a reader must hear of: the trip times are the mean load's, likely short
    from types import SimpleNamespace

    from robotraffic.report.congestion_tables import fluctuation_text

    near = SimpleNamespace(fluctuation={"applied": False, "reason": fl.NEAR_CAPACITY}, fluctuation_mean_field=None)
    assert f"stops converging at {fl.DERIVATIVE_STEP:.0%} more traffic than this" in fluctuation_text(near)
    above = SimpleNamespace(fluctuation={"applied": False, "reason": fl.NO_CAPACITY_ABOVE, "capacity": 0.6473},
                            fluctuation_mean_field=None, kinds=["trip"], arrival_rate=0.66)
    assert "puts the network's capacity at 0.647 trips/s, not above this rate" in fluctuation_text(above)
    quiet = SimpleNamespace(fluctuation={"applied": False, "reason": fl.NEGLIGIBLE}, fluctuation_mean_field=None)
    assert fluctuation_text(quiet) == ""


def test_summary_near_the_capacity_gives_the_trip_times_at_a_little_less_and_more_traffic():
    # more than 1 % of the law past the expansion's capacity: the margin to it and the same model's mean trip time
    # (over the pairs, as the summary's) at SENSITIVITY_STEP less and more traffic — or no steady state
    from types import SimpleNamespace

    from robotraffic.report.congestion_tables import fluctuation_text

    info = {"applied": True, "variance": 400.0, "mean_n": 90.0, "beyond": 0.28, "capacity": 1.42,
            "sensitivity": (np.array([55.0, 60.0]), np.array([100.0, 112.0]))}
    pred = SimpleNamespace(fluctuation=info, fluctuation_mean_field=(np.array([55.0, 59.0]), None),
                           trip_time=np.array([63.0, 67.0]), kinds=["trip", "trip"], arrival_rate=1.38)
    text = fluctuation_text(pred)
    assert "For 28% of the time the fleet is then at the network's capacity" in text, text
    assert "(1.42 trips/s, 2.9% above this rate)" in text, text
    assert f"at {fl.SENSITIVITY_STEP:.0%} less traffic the same model gives 57.5 s, at 2% more 106.0 s." in text, text
    info["sensitivity"] = (np.array([55.0, 60.0]), None)
    assert "at 2% more no steady state (past the capacity)." in fluctuation_text(pred)
    info["beyond"] = 0.005
    assert "capacity" not in fluctuation_text(pred)


@pytest.mark.parametrize("rho", [0.3, 0.7])
def test_where_the_predicted_wait_is_spent(rho):
    # One dock feeding one 10 m section: every second of wait is at the origin, the M/D/1 queue's
    # W = ρ D / (2 (1 − ρ)) (D = 10 s); nothing at a section's end or a way on, and no coherent part (one queue).
    from robotraffic.report.congestion_tables import wait_parts, wait_text

    fp = predict_congestion(_open(ONE_SECTION, rho / 10.0), tol=1e-9)
    parts = wait_parts(fp)
    want = rho * 10.0 / (2 * (1 - rho))
    assert parts["origin"] == pytest.approx(want, rel=1e-6)
    assert parts["ahead"] == parts["way_on"] == parts["overlap"] == parts["fleet"] == 0.0
    assert f"{want:.1f} s on average is waiting: {want:.1f} s at its origin" in wait_text(fp)


@pytest.mark.parametrize("name, rate", [("paper-four-docks", 0.2), ("paper-production", 0.1)])
def test_wait_parts_add_up_to_the_predicted_wait_per_trip(name, rate):
    # open mode on the paper's workspace at 0.2 trips/s (equal shares) and the production scenario at 0.1 (shares 6,
    # 1 and 0.5: a mean over the pairs is not one per trip), with crossings, refusals and the fleet's fluctuation: the
    # parts, each from its own term of the fixed point, add up to the mean predicted wait per trip (the pairs
    # weighted by the scenario's demand shares), the coherent part is the averaged trip times less the mean field's,
    # and the summary's predicted mean trip time is the per-trip one
    from robotraffic.report.congestion_tables import congestion_markdown, pair_rows, wait_parts
    from robotraffic.scenario import load_scenario

    sc0 = load_scenario(os.path.join(os.path.dirname(__file__), "..", "scenarios", f"{name}.yaml"))
    sc = sc0.model_copy(update={"simulation": sc0.simulation.model_copy(update={"mode": "open", "arrival_rate": rate})})
    fp = predict_congestion(sc)
    assert fp.status == "converged" and fp.fluctuation_mean_field is not None
    w = wait_parts(fp)
    assert w["origin"] > 0 and w["ahead"] > 0 and w["way_on"] > 0 and w["overlap"] >= 0
    own = w["origin"] + w["ahead"] + w["way_on"] - w["overlap"]
    if sc.demand:
        share = {(d.from_, d.to): d.share for d in sc.demand}
        weights = [share[(od.origin, od.destination)] for od in fp.per_od]
    else:  # every ordered pair of docks, equal shares
        weights = [1.0] * len(fp.per_od)
    assert own + w["fleet"] == pytest.approx(float(np.average(fp.trip_wait, weights=weights)), rel=1e-12)
    assert w["fleet"] == pytest.approx(float(np.average(fp.trip_time - fp.fluctuation_mean_field[0],
                                                        weights=weights)), rel=1e-9)
    assert own == pytest.approx(float(np.average(fp.fluctuation_mean_field[1], weights=weights)), rel=1e-9)
    per_trip = float(np.average(fp.trip_time, weights=weights))
    if name == "paper-production":
        assert abs(per_trip - float(np.mean(fp.trip_time))) > 0.1  # the case guards the weighting
    text = congestion_markdown(fp, [], pair_rows(fp), None)
    assert f"Predicted mean trip time of the trips: {per_trip:.1f} s (per trip" in text, text


def test_the_runs_own_trip_times_beside_the_predicted_ones():
    # simulated_pair_times: per (origin, destination, kind) the completed trips after the warm-up (empty trips and
    # warm-up trips left out); simulated_text: means per trip over the pairs both have (each pair weighted by its
    # simulated trips, the prediction too), the prediction's error
    from types import SimpleNamespace

    from robotraffic.report.congestion_tables import simulated_pair_times, simulated_text
    from robotraffic.sim.records import TripRecord

    net = SimpleNamespace(node_ids=["A", "B", "C"])

    def trip(kind, o, d, depart, arrive, wait):
        return TripRecord(0, 0, 0, kind, o, d, depart, arrive, 1.0, wait, 0, (o, d))

    trips = [trip("loaded", 0, 1, 50.0, 90.0, 1.0),  # in the warm-up: left out
             trip("loaded", 0, 1, 150.0, 190.0, 4.0), trip("loaded", 0, 1, 200.0, 260.0, 8.0),
             trip("empty", 1, 0, 300.0, 320.0, 0.0), trip("loaded", 1, 2, 400.0, 430.0, 3.0)]
    run = SimpleNamespace(warmup=100.0, completed=lambda: trips)
    sim = simulated_pair_times(net, [run])
    assert sim == {("A", "B", "loaded"): (50.0, 6.0, 2), ("B", "C", "loaded"): (30.0, 3.0, 1)}
    pairs = [("A", "B", "loaded", 45.0, 5.0, "converged"), ("B", "C", "loaded", 33.0, 2.0, "converged"),
             ("C", "A", "loaded", 99.0, 9.0, "converged")]  # no simulated trip: not in the comparison
    text = simulated_text(pairs, sim)
    # simulated (2 × 50 + 30) / 3 = 43.3 s, (2 × 6 + 3) / 3 = 5.0 s; predicted (2 × 45 + 33) / 3 = 41.0 s,
    # (2 × 5 + 2) / 3 = 4.0 s; 41 / 43.33 − 1 = −5.4 %
    assert "over the 2 pairs it completed trips of (3 trips after the warm-up): 43.3 s a trip, 5.0 s of it " \
           "waiting, against 41.0 s and 4.0 s predicted for the same trips (the prediction -5.4%)." in text, text
    assert simulated_text(pairs, {}) == "" and simulated_text(pairs, None) == ""


def test_a_capacity_no_place_fills_is_a_fold_not_averaged_over():
    # a stranger's cross-dock at 0.08 trips/s: busiest utilisation 0.49, the expansion's capacity 4.7 % above the
    # rate, 69 % of the law past it: averaged 164.6 s against 86.0 s simulated (+89 %), the mean field 88.6 s.
    # Three fixed points whose T rises steeply (a capacity close above) while the busiest place stays half busy
    from types import SimpleNamespace

    from robotraffic.report.congestion_tables import fluctuation_text

    def fp(rate, t, u):
        return SimpleNamespace(arrival_rate=rate, status="converged", rates=np.array([rate]),
                               trip_time=np.array([t]), trip_wait=np.array([t - 40.0]), max_utilisation=u)

    lam = 0.08
    pts = {lam * 0.98: fp(lam * 0.98, 75.0, 0.48), lam: fp(lam, 88.6, 0.493), lam * 1.02: fp(lam * 1.02, 110.0, 0.504)}
    base = pts[lam]
    with_queues = SimpleNamespace()  # waiting_queues(base, net) reads the network: no queue of its own here
    import robotraffic.loads.congestion.fluctuation as flm

    real = flm.waiting_queues
    flm.waiting_queues = lambda b, n: []
    try:
        info = flm.coherent_average(base, with_queues, lambda r: pts[min(pts, key=lambda k: abs(k - r))])
        assert info.get("reason") == fl.FOLD and not info["applied"], info
        assert 0.0838 < info["capacity"] < 0.0839  # 4.8 % above the rate, as the stranger's
        assert info["utilisation_at_capacity"] < fl.FOLD_UTILISATION
        # the same three points with the busiest place filling towards the capacity: averaged
        pts2 = {r: fp(r, f.trip_time[0], u) for (r, f), u in zip(sorted(pts.items()), (0.80, 0.86, 0.93))}
        info2 = flm.coherent_average(pts2[lam], with_queues, lambda r: pts2[min(pts2, key=lambda k: abs(k - r))])
        assert info2["applied"] and info2["utilisation_at_capacity"] >= fl.FOLD_UTILISATION, info2
    finally:
        flm.waiting_queues = real
    pred = SimpleNamespace(fluctuation=info, fluctuation_mean_field=None, kinds=["trip"], arrival_rate=lam)
    text = fluctuation_text(pred)
    assert "although no place would be busier than" in text and "a fold of the model" in text, text
