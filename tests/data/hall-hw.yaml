# A stranger's production hall (2026-12-24): hold-and-wait with 30 robots and capacity-1 docks gridlocks
# at t = 50.9 s and the watchdog halts the run at 180 s (stall_timeout 120 s), before a 300 s warm-up.
# Small production hall: 2 rows of 4 machines (docks on spurs off a one-way loop aisle),
# a two-lane main aisle, a single-lane dead-end corridor to a charger, in/out docks.
name: hall-hw
seed: 11
network:
  nodes:
    # two-lane main aisle, y = 0
    - {id: M0, x: 0, y: 0}
    - {id: M2, x: 20, y: 0}
    - {id: M4, x: 40, y: 0}
    - {id: IN, x: -6, y: 0, kind: dock}
    - {id: OUT, x: 46, y: 0, kind: dock}
    # one-way loop aisle, y = 15
    - {id: U0, x: 0, y: 15}
    - {id: U5, x: 5, y: 15}
    - {id: U15, x: 15, y: 15}
    - {id: U20, x: 20, y: 15}
    - {id: U25, x: 25, y: 15}
    - {id: U35, x: 35, y: 15}
    - {id: U40, x: 40, y: 15}
    # machine row A (below the loop) and row B (above), docks on spurs
    - {id: A1, capacity: 1, x: 5, y: 10, kind: dock}
    - {id: A2, capacity: 1, x: 15, y: 10, kind: dock}
    - {id: A3, capacity: 1, x: 25, y: 10, kind: dock}
    - {id: A4, capacity: 1, x: 35, y: 10, kind: dock}
    - {id: B1, capacity: 1, x: 5, y: 20, kind: dock}
    - {id: B2, capacity: 1, x: 15, y: 20, kind: dock}
    - {id: B3, capacity: 1, x: 25, y: 20, kind: dock}
    - {id: B4, capacity: 1, x: 35, y: 20, kind: dock}
    # single-lane dead-end corridor to the charger
    - {id: W1, x: 20, y: -6, kind: waypoint}
    - {id: CHG, x: 20, y: -12, kind: dock}
  edges:
    - {from: IN, to: M0, width: 1.5}
    - {from: M0, to: M2, lanes: 2, width: 3.0}
    - {from: M2, to: M4, lanes: 2, width: 3.0}
    - {from: M4, to: OUT, width: 1.5}
    # loop: up on the west, east along y=15, down on the east
    - {from: M0, to: U0, oneway: true, width: 1.5}
    - {from: U0, to: U5, oneway: true, width: 1.5}
    - {from: U5, to: U15, oneway: true, width: 1.5}
    - {from: U15, to: U20, oneway: true, width: 1.5}
    - {from: U20, to: U25, oneway: true, width: 1.5}
    - {from: U25, to: U35, oneway: true, width: 1.5}
    - {from: U35, to: U40, oneway: true, width: 1.5}
    - {from: U40, to: M4, oneway: true, width: 1.5}
    # cross connector, single lane, two-way
    - {from: M2, to: U20, single_lane: true, width: 1.2}
    # spurs
    - {from: U5, to: A1, width: 1.2}
    - {from: U15, to: A2, width: 1.2}
    - {from: U25, to: A3, width: 1.2}
    - {from: U35, to: A4, width: 1.2}
    - {from: U5, to: B1, width: 1.2}
    - {from: U15, to: B2, width: 1.2}
    - {from: U25, to: B3, width: 1.2}
    - {from: U35, to: B4, width: 1.2}
    # dead end
    - {from: M2, to: W1, single_lane: true, width: 1.0, speed_limit: 0.5}
    - {from: W1, to: CHG, single_lane: true, width: 1.0, speed_limit: 0.5}
  obstacles:
    - [[8, 3], [12, 3], [12, 7], [8, 7]]
  landmarks:
    - {id: L1, x: 12, y: 3}
    - {id: L2, x: 30, y: 8}
demand:
  - {from: IN, to: A1, share: 2}
  - {from: IN, to: A2, share: 2}
  - {from: IN, to: A3, share: 2}
  - {from: IN, to: A4, share: 2}
  - {from: A1, to: B1, share: 1}
  - {from: A2, to: B2, share: 1}
  - {from: A3, to: B3, share: 1}
  - {from: A4, to: B4, share: 1}
  - {from: A1, to: B3, share: 1}
  - {from: A4, to: B2, share: 1}
  - {from: B1, to: OUT, share: 2}
  - {from: B2, to: OUT, share: 2}
  - {from: B3, to: OUT, share: 2}
  - {from: B4, to: OUT, share: 2}
  - {from: OUT, to: CHG, share: 0.5}
  - {from: CHG, to: IN, share: 0.5}
simulation:
  mode: fleet
  duration: 3600
  warmup: 300
  arrival_rate: 0.1
  fleet: {robots: 30, start: spread}
  traffic_control: hold-and-wait
  stall_timeout: 120
  dwell: 20
  speed: 1.0
  crossing_time: 1.0
robot:
  range_sensor: {sigma: 0.02, max_range: 30, period: 1.0}
localization:
  tolerance: {across: 0.10}
  paths:
    - {id: in-to-A2, nodes: [IN, M0, U0, U5, U15, A2], corner_radius: 1.0}
  map_matrix: {cell: 0.05, samples: 500}
