# Hospital basement (a stranger-tester's layout, 2026-12-24): a two-way main corridor (y = 0), single-lane side
# corridors to six docks, a one-way loop around the central core (lift lobby at its top).
name: hospital-basement
seed: 11
network:
  nodes:
    # main corridor crossings
    - {id: M0, x: 0,  y: 0}
    - {id: M1, x: 20, y: 0}
    - {id: M2, x: 40, y: 0}
    - {id: M3, x: 60, y: 0}
    - {id: M4, x: 80, y: 0}
    # one-way loop around the core
    - {id: LA, x: 30, y: 10}
    - {id: LE, x: 40, y: 10}
    - {id: LB, x: 50, y: 10}
    - {id: LC, x: 50, y: 25}
    - {id: LT, x: 40, y: 25}
    - {id: LD, x: 30, y: 25}
    # side corridor waypoints
    - {id: S1, x: 20, y: -12, kind: waypoint}
    # docks
    - {id: PHARM,   x: 0,  y: -20, kind: dock}
    - {id: KITCHEN, x: 20, y: -25, kind: dock}
    - {id: LAUNDRY, x: 80, y: -20, kind: dock}
    - {id: LIFT1,   x: 60, y: 20,  kind: dock, capacity: 2}
    - {id: LIFT2,   x: 40, y: 40,  kind: dock, capacity: 2}
    - {id: LIFT3,   x: 0,  y: 25,  kind: dock, capacity: 2}
  edges:
    # main corridor, two-way
    - {from: M0, to: M1, width: 2.4}
    - {from: M1, to: M2, width: 2.4, speed_limit: 0.6}   # past the kitchen: slow
    - {from: M2, to: M3, width: 2.4}
    - {from: M3, to: M4, width: 2.4}
    # loop access
    - {from: M2, to: LE, width: 2.0, priority: 1}
    # one-way loop, counter-clockwise: LA -> LE -> LB -> LC -> LT -> LD -> LA
    - {from: LA, to: LE, oneway: true, width: 2.0}
    - {from: LE, to: LB, oneway: true, width: 2.0}
    - {from: LB, to: LC, oneway: true, width: 2.0}
    - {from: LC, to: LT, oneway: true, width: 2.0}
    - {from: LT, to: LD, oneway: true, width: 2.0}
    - {from: LD, to: LA, oneway: true, width: 2.0}
    - {from: LA, to: M1, width: 2.0}                     # second loop access from the west
    # single-lane side corridors
    - {from: M0, to: PHARM,   single_lane: true, width: 1.4, speed_limit: 0.5}
    - {from: M1, to: S1,      single_lane: true, width: 1.4}
    - {from: S1, to: KITCHEN, single_lane: true, width: 1.4, speed_limit: 0.5}
    - {from: M4, to: LAUNDRY, single_lane: true, width: 1.4}
    - {from: M3, to: LIFT1,   single_lane: true, width: 1.4}
    - {from: LT, to: LIFT2,   single_lane: true, width: 1.4}
    - {from: M0, to: LIFT3,   single_lane: true, width: 1.4}
  obstacles:
    - [[32, 12], [48, 12], [48, 23], [32, 23]]     # the central core (lifts, shafts)
  landmarks:
    - {id: LM1, x: 10, y: 3}
    - {id: LM2, x: 45, y: -3}
    - {id: LM3, x: 70, y: 3}
    - {id: LM4, x: 32, y: 12}
    - {id: LM5, x: 48, y: 23}
demand:
  - {from: PHARM,   to: LIFT1,   share: 2}
  - {from: PHARM,   to: LIFT2,   share: 2}
  - {from: PHARM,   to: LIFT3,   share: 2}
  - {from: KITCHEN, to: LIFT1,   share: 3}
  - {from: KITCHEN, to: LIFT2,   share: 3}
  - {from: KITCHEN, to: LIFT3,   share: 3}
  - {from: LIFT1,   to: LAUNDRY, share: 1.5}
  - {from: LIFT2,   to: LAUNDRY, share: 1.5}
  - {from: LIFT3,   to: LAUNDRY, share: 1.5}
  - {from: LIFT1,   to: KITCHEN, share: 1}
  - {from: LIFT2,   to: KITCHEN, share: 1}
  - {from: LIFT3,   to: KITCHEN, share: 1}
loads:
  rule: edge-simple
  method: auto
simulation:
  mode: open
  duration: 14400
  warmup: 600
  arrival_rate: 0.01
  speed: 1.0
  crossing_time: 2.0
  routing: shortest-unless-occupied
  traffic_control: avoid-deadlocks
  replications: 2
robot:
  wheel_diameter: 0.2
  encoder_pulses: 4096
  wheel_base: 0.55
  odometry_noise: {k_left: 2.0e-4, k_right: 2.0e-4}
  range_sensor: {sigma: 0.03, max_range: 25, period: 1.0}
localization:
  tolerance: {across: 0.08}
  paths:
    - {id: pharm-to-lift2, nodes: [PHARM, M0, M1, M2, LE, LB, LC, LT, LIFT2], speed: 1.0, corner_radius: 1.0}
    - {id: kitchen-corridor, control_points: [[20, -25], [20, -12], [20, 0], [30, 0], [40, 0]], speed: 0.8}
  map_matrix: {cell: 0.1, samples: 500}
