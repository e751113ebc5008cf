# A stranger-tester's layout (2026-12-24, second session), kept as written (tests/test_stranger8.py).
# Cross-docking hall, 80 m x 40 m. Inbound docks IN1-IN8 on the south wall reached by
# one-lane two-way side aisles with short spurs; outbound docks OUT1-OUT4 on the north wall,
# served by a one-way loop (C1 -> N1 ... N5 -> C5) and a one-lane shortcut C3-N3.
# The main corridor along y = 20 is two-way with 2 robots per direction per section.
name: crossdock
seed: 4242
network:
  nodes:
    - {id: C1, x: 10, y: 20, capacity: 2}
    - {id: C2, x: 25, y: 20, capacity: 2}
    - {id: C3, x: 40, y: 20, capacity: 2}
    - {id: C4, x: 55, y: 20, capacity: 2}
    - {id: C5, x: 70, y: 20, capacity: 2}
    - {id: P1, x: 80, y: 20, kind: dock}
    - {id: S1, x: 10, y: 6}
    - {id: S2, x: 25, y: 6}
    - {id: S4, x: 55, y: 6}
    - {id: S5, x: 70, y: 6}
    - {id: IN1, x: 6, y: 0, kind: dock}
    - {id: IN2, x: 14, y: 0, kind: dock}
    - {id: IN3, x: 21, y: 0, kind: dock}
    - {id: IN4, x: 29, y: 0, kind: dock}
    - {id: IN5, x: 51, y: 0, kind: dock}
    - {id: IN6, x: 59, y: 0, kind: dock}
    - {id: IN7, x: 66, y: 0, kind: dock}
    - {id: IN8, x: 74, y: 0, kind: dock}
    - {id: N1, x: 10, y: 32}
    - {id: N2, x: 25, y: 32}
    - {id: N3, x: 40, y: 32}
    - {id: N4, x: 55, y: 32}
    - {id: N5, x: 70, y: 32}
    - {id: OUT1, x: 25, y: 38, kind: dock}
    - {id: OUT2, x: 36, y: 38, kind: dock}
    - {id: OUT3, x: 44, y: 38, kind: dock}
    - {id: OUT4, x: 55, y: 38, kind: dock}
  edges:
    # main corridor: two-way, 2 robots per direction, 3 m wide, 1.5 m/s
    - {from: C1, to: C2, lanes: 2, width: 3.0, speed_limit: 1.5, priority: 1}
    - {from: C2, to: C3, lanes: 2, width: 3.0, speed_limit: 1.5, priority: 1}
    - {from: C3, to: C4, lanes: 2, width: 3.0, speed_limit: 1.5, priority: 1}
    - {from: C4, to: C5, lanes: 2, width: 3.0, speed_limit: 1.5, priority: 1}
    - {from: C5, to: P1, width: 2.0}
    # side aisles: one lane, both directions
    - {from: C1, to: S1, single_lane: true, width: 1.4, speed_limit: 0.8}
    - {from: C2, to: S2, single_lane: true, width: 1.4, speed_limit: 0.8}
    - {from: C4, to: S4, single_lane: true, width: 1.4, speed_limit: 0.8}
    - {from: C5, to: S5, single_lane: true, width: 1.4, speed_limit: 0.8}
    # dock spurs
    - {from: S1, to: IN1, single_lane: true, width: 1.2, speed_limit: 0.5}
    - {from: S1, to: IN2, single_lane: true, width: 1.2, speed_limit: 0.5}
    - {from: S2, to: IN3, single_lane: true, width: 1.2, speed_limit: 0.5}
    - {from: S2, to: IN4, single_lane: true, width: 1.2, speed_limit: 0.5}
    - {from: S4, to: IN5, single_lane: true, width: 1.2, speed_limit: 0.5}
    - {from: S4, to: IN6, single_lane: true, width: 1.2, speed_limit: 0.5}
    - {from: S5, to: IN7, single_lane: true, width: 1.2, speed_limit: 0.5}
    - {from: S5, to: IN8, single_lane: true, width: 1.2, speed_limit: 0.5}
    # one-way loop to the outbound side
    - {from: C1, to: N1, oneway: true, width: 2.0}
    - {from: N1, to: N2, oneway: true, width: 2.0}
    - {from: N2, to: N3, oneway: true, width: 2.0}
    - {from: N3, to: N4, oneway: true, width: 2.0}
    - {from: N4, to: N5, oneway: true, width: 2.0}
    - {from: N5, to: C5, oneway: true, width: 2.0}
    # one-lane shortcut through the middle
    - {from: C3, to: N3, single_lane: true, width: 1.4, speed_limit: 0.8}
    # outbound spurs
    - {from: N2, to: OUT1, single_lane: true, width: 1.2, speed_limit: 0.5}
    - {from: N3, to: OUT2, single_lane: true, width: 1.2, speed_limit: 0.5}
    - {from: N3, to: OUT3, single_lane: true, width: 1.2, speed_limit: 0.5}
    - {from: N4, to: OUT4, single_lane: true, width: 1.2, speed_limit: 0.5}
  obstacles:
    - [[14, 4], [20, 4], [20, 16], [14, 16]]      # rack between aisles 1 and 2
    - [[60, 4], [65, 4], [65, 16], [60, 16]]      # rack between aisles 4 and 5
    - [[46, 25], [50, 25], [50, 28], [46, 28]]    # building column block
  landmarks:
    - {id: L1, x: 20, y: 16}
    - {id: L2, x: 46, y: 25}
    - {id: L3, x: 60, y: 16}
demand:
  - {from: IN1, to: OUT1, share: 3}
  - {from: IN1, to: OUT2, share: 1}
  - {from: IN1, to: OUT3, share: 1}
  - {from: IN1, to: OUT4, share: 1}
  - {from: IN2, to: OUT1, share: 1}
  - {from: IN2, to: OUT2, share: 1}
  - {from: IN2, to: OUT3, share: 1}
  - {from: IN2, to: OUT4, share: 1}
  - {from: IN3, to: OUT1, share: 1}
  - {from: IN3, to: OUT2, share: 1}
  - {from: IN3, to: OUT3, share: 1}
  - {from: IN3, to: OUT4, share: 1}
  - {from: IN4, to: OUT1, share: 1}
  - {from: IN4, to: OUT2, share: 1}
  - {from: IN4, to: OUT3, share: 1}
  - {from: IN4, to: OUT4, share: 1}
  - {from: IN5, to: OUT1, share: 1}
  - {from: IN5, to: OUT2, share: 1}
  - {from: IN5, to: OUT3, share: 1}
  - {from: IN5, to: OUT4, share: 1}
  - {from: IN6, to: OUT1, share: 1}
  - {from: IN6, to: OUT2, share: 1}
  - {from: IN6, to: OUT3, share: 1}
  - {from: IN6, to: OUT4, share: 1}
  - {from: IN7, to: OUT1, share: 1}
  - {from: IN7, to: OUT2, share: 1}
  - {from: IN7, to: OUT3, share: 1}
  - {from: IN7, to: OUT4, share: 1}
  - {from: IN8, to: OUT1, share: 1}
  - {from: IN8, to: OUT2, share: 1}
  - {from: IN8, to: OUT3, share: 1}
  - {from: IN8, to: OUT4, share: 1}
simulation:
  mode: open
  duration: 7200
  warmup: 600
  arrival_rate: 0.02
  fleet: {robots: 8, start: spread}
  speed: 1.2
  crossing_time: 1.5
  dwell: 30
  routing: shortest-unless-occupied
  replications: 2
robot:
  wheel_diameter: 0.2
  encoder_pulses: 4096
  wheel_base: 0.6
  odometry_noise: {k_left: 2.0e-4, k_right: 2.0e-4}
  range_sensor: {sigma: 0.02, max_range: 25, period: 0.5}
localization:
  tolerance: {across: 0.05}
  paths:
    - {id: corridor-to-aisle4, control_points: [[12, 20], [30, 20], [48, 20], [53, 17], [55, 12], [55, 7]], speed: 1.2}
    - {id: in1-to-out1, nodes: [IN1, S1, C1, N1, N2, OUT1], corner_radius: 0.6, speed: 0.8}
  map_matrix: {cell: 0.05, samples: 1000}
