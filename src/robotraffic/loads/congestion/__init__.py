"""Congestion loads: ξ of shortest-unless-occupied routing (DESIGN §3 "Congestion loads").

One module per piece of the model (docs/loads.md, "Congestion loads"):

* :mod:`.decisions` — congestion ξ of one origin-destination pair for given blocking
  probabilities q(b, a): the decision rule, the exact merged-state enumeration, Monte Carlo;
* :mod:`.measured` — q as a simulation counted it, and the node-visit error of a model;
* :mod:`.fixed_point` — :func:`predict_congestion`, q predicted without a simulation;
* :mod:`.blocking` — its queueing formulas (occupancy laws, the own stream's spacing, residuals);
* :mod:`.refusals` — avoid-deadlocks' refusals of free sections in it;
* :mod:`.remeet` — a diverted robot finding the robot that blocked it again where their ways merge;
* :mod:`.dispatch` — fleet mode's empty trips under the simulation's dispatch.

The names below are the public ones; import them from here.
"""

from .decisions import (
    CongestionLoads,
    StateBudgetExceeded,
    choice_probabilities,
    congestion_loads,
    q_array,
    shortest_way_loads,
    state_budget,
)
from .dispatch import empty_trip_shares
from .fixed_point import CongestionPrediction, predict_congestion
from .measured import MeasuredQ, measured_q, node_visit_mae

__all__ = [
    "CongestionLoads",
    "choice_probabilities",
    "congestion_loads",
    "shortest_way_loads",
    "measured_q",
    "MeasuredQ",
    "q_array",
    "node_visit_mae",
    "predict_congestion",
    "CongestionPrediction",
    "empty_trip_shares",
    "state_budget",
    "StateBudgetExceeded",
]
