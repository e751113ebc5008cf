# Assembly-line tugger layout (a stranger-tester's, 2026-12-24): one-way loop, two-lane main aisle, single-lane
# spurs to docks, two docks of capacity 1 (outside the avoid-deadlocks guarantee: its fleet deadlocks).
name: tugger
seed: 11
network:
  nodes:
    - {id: B0, x: 0, y: 0}
    - {id: B20, x: 20, y: 0}
    - {id: B40, x: 40, y: 0}
    - {id: B60, x: 60, y: 0}
    - {id: U60, x: 60, y: 20}
    - {id: U40, x: 40, y: 20}
    - {id: U20, x: 20, y: 20}
    - {id: U0, x: 0, y: 20}
    - {id: W, x: 0, y: 10, kind: waypoint}
    - {id: SM, x: -8, y: 10, kind: dock}           # supermarket
    - {id: D1, x: 20, y: -8, kind: dock}
    - {id: D2, x: 40, y: -8, kind: dock}
    - {id: D3, x: 20, y: 28, kind: dock, capacity: 1}
    - {id: D4, x: 40, y: 28, kind: dock, capacity: 1}
    - {id: EMPTY, x: 60, y: -8, kind: dock}
  edges:
    # main aisle, two lanes, one way eastbound
    - {from: B0, to: B20, oneway: true, lanes: 2, width: 3.0, priority: 1}
    - {from: B20, to: B40, oneway: true, lanes: 2, width: 3.0, priority: 1}
    - {from: B40, to: B60, oneway: true, lanes: 2, width: 3.0, priority: 1}
    # loop return
    - {from: B60, to: U60, oneway: true, width: 1.5}
    - {from: U60, to: U40, oneway: true, width: 1.5, speed_limit: 1.2}
    - {from: U40, to: U20, oneway: true, width: 1.5, speed_limit: 1.2}
    - {from: U20, to: U0, oneway: true, width: 1.5}
    - {from: U0, to: W, oneway: true, width: 1.5}
    - {from: W, to: B0, oneway: true, width: 1.5}
    # spurs: single-lane two-way
    - {from: W, to: SM, single_lane: true, speed_limit: 0.5, width: 1.2}
    - {from: B20, to: D1, single_lane: true, speed_limit: 0.5, width: 1.2}
    - {from: B40, to: D2, single_lane: true, speed_limit: 0.5, width: 1.2}
    - {from: U20, to: D3, single_lane: true, speed_limit: 0.5, width: 1.2}
    - {from: U40, to: D4, single_lane: true, speed_limit: 0.5, width: 1.2}
    - {from: B60, to: EMPTY, single_lane: true, speed_limit: 0.5, width: 1.2}
  obstacles:
    - [[5, 4], [15, 4], [15, 16], [5, 16]]
    - [[25, 4], [35, 4], [35, 16], [25, 16]]
    - [[45, 4], [55, 4], [55, 16], [45, 16]]
  landmarks:
    - {id: L1, x: 5, y: 4}
    - {id: L2, x: 15, y: 4}
    - {id: L3, x: 35, y: 4}
    - {id: L4, x: 55, y: 16}
    - {id: L5, x: 25, y: 16}
demand:
  - {from: SM, to: D1, share: 3}
  - {from: SM, to: D2, share: 3}
  - {from: SM, to: D3, share: 2}
  - {from: SM, to: D4, share: 2}
  - {from: D1, to: EMPTY, share: 1}
  - {from: D2, to: EMPTY, share: 1}
  - {from: D3, to: EMPTY, share: 1}
  - {from: D4, to: EMPTY, share: 1}
  - {from: EMPTY, to: SM, share: 4}
simulation:
  mode: fleet
  duration: 3600
  warmup: 300
  arrival_rate: 0.03
  fleet: {robots: 8}
  speed: 1.0
  crossing_time: 1.5
  dwell: 20
  replications: 2
robot:
  range_sensor: {sigma: 0.02, max_range: 20, period: 1.0}
localization:
  tolerance: {across: 0.10}
  paths:
    - {id: mainaisle, control_points: [[0, 0], [20, 0.2], [40, 0.2], [60, 0]], speed: 1.0}
    - {id: delivery, nodes: [SM, W, B0, B20, D1], corner_radius: 1.0}
