# A stranger-tester's layout (2026-12-25, helper in a fresh clone), kept as written.
# Cross-docking hall 60 x 30 m: 7 inbound docks on the south wall (S1-S7), 7 outbound on the north
# wall (N1-N7). Dock roads along each wall are one-way (south eastbound, north westbound),
# four single-lane side aisles connect them to a two-lane main aisle at y=15.
name: crossdock-fleet
seed: 11
network:
  nodes:
    - {id: S1, x: 5, y: 0, kind: dock}
    - {id: N1, x: 5, y: 30, kind: dock}
    - {id: S2, x: 13, y: 0, kind: dock}
    - {id: N2, x: 13, y: 30, kind: dock}
    - {id: S3, x: 21, y: 0, kind: dock}
    - {id: N3, x: 21, y: 30, kind: dock}
    - {id: S4, x: 29, y: 0, kind: dock}
    - {id: N4, x: 29, y: 30, kind: dock}
    - {id: S5, x: 37, y: 0, kind: dock}
    - {id: N5, x: 37, y: 30, kind: dock}
    - {id: S6, x: 45, y: 0, kind: dock}
    - {id: N6, x: 45, y: 30, kind: dock}
    - {id: S7, x: 53, y: 0, kind: dock}
    - {id: N7, x: 53, y: 30, kind: dock}
    - {id: s1, x: 5, y: 4}
    - {id: n1, x: 5, y: 26}
    - {id: s2, x: 13, y: 4}
    - {id: n2, x: 13, y: 26}
    - {id: s3, x: 21, y: 4}
    - {id: n3, x: 21, y: 26}
    - {id: s4, x: 29, y: 4}
    - {id: n4, x: 29, y: 26}
    - {id: s5, x: 37, y: 4}
    - {id: n5, x: 37, y: 26}
    - {id: s6, x: 45, y: 4}
    - {id: n6, x: 45, y: 26}
    - {id: s7, x: 53, y: 4}
    - {id: n7, x: 53, y: 26}
    - {id: m1, x: 5, y: 15, capacity: 2}
    - {id: m3, x: 21, y: 15, capacity: 2}
    - {id: m5, x: 37, y: 15, capacity: 2}
    - {id: m7, x: 53, y: 15, capacity: 2}
  edges:
    - {from: S1, to: s1, speed_limit: 0.5, width: 1.2}
    - {from: N1, to: n1, speed_limit: 0.5, width: 1.2}
    - {from: S2, to: s2, speed_limit: 0.5, width: 1.2}
    - {from: N2, to: n2, speed_limit: 0.5, width: 1.2}
    - {from: S3, to: s3, speed_limit: 0.5, width: 1.2}
    - {from: N3, to: n3, speed_limit: 0.5, width: 1.2}
    - {from: S4, to: s4, speed_limit: 0.5, width: 1.2}
    - {from: N4, to: n4, speed_limit: 0.5, width: 1.2}
    - {from: S5, to: s5, speed_limit: 0.5, width: 1.2}
    - {from: N5, to: n5, speed_limit: 0.5, width: 1.2}
    - {from: S6, to: s6, speed_limit: 0.5, width: 1.2}
    - {from: N6, to: n6, speed_limit: 0.5, width: 1.2}
    - {from: S7, to: s7, speed_limit: 0.5, width: 1.2}
    - {from: N7, to: n7, speed_limit: 0.5, width: 1.2}
    - {from: s1, to: s2, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: n2, to: n1, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: s2, to: s3, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: n3, to: n2, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: s3, to: s4, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: n4, to: n3, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: s4, to: s5, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: n5, to: n4, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: s5, to: s6, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: n6, to: n5, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: s6, to: s7, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: n7, to: n6, oneway: true, speed_limit: 1.0, width: 1.5}
    - {from: s1, to: m1, single_lane: true, speed_limit: 0.8, width: 1.5}
    - {from: m1, to: n1, single_lane: true, speed_limit: 0.8, width: 1.5}
    - {from: s3, to: m3, single_lane: true, speed_limit: 0.8, width: 1.5}
    - {from: m3, to: n3, single_lane: true, speed_limit: 0.8, width: 1.5}
    - {from: s5, to: m5, single_lane: true, speed_limit: 0.8, width: 1.5}
    - {from: m5, to: n5, single_lane: true, speed_limit: 0.8, width: 1.5}
    - {from: s7, to: m7, single_lane: true, speed_limit: 0.8, width: 1.5}
    - {from: m7, to: n7, single_lane: true, speed_limit: 0.8, width: 1.5}
    - {from: m1, to: m3, lanes: 2, speed_limit: 1.6, width: 3.0, priority: 1}
    - {from: m3, to: m5, lanes: 2, speed_limit: 1.6, width: 3.0, priority: 1}
    - {from: m5, to: m7, lanes: 2, speed_limit: 1.6, width: 3.0, priority: 1}
  obstacles:   # staging lanes / racks between the side aisles
    - [[6.5, 5.5], [19.5, 5.5], [19.5, 13], [6.5, 13]]
    - [[6.5, 17], [19.5, 17], [19.5, 24.5], [6.5, 24.5]]
    - [[22.5, 5.5], [35.5, 5.5], [35.5, 13], [22.5, 13]]
    - [[22.5, 17], [35.5, 17], [35.5, 24.5], [22.5, 24.5]]
    - [[38.5, 5.5], [51.5, 5.5], [51.5, 13], [38.5, 13]]
    - [[38.5, 17], [51.5, 17], [51.5, 24.5], [38.5, 24.5]]
  landmarks:
    - {id: L1, x: 13, y: 13.5}
    - {id: L2, x: 29, y: 16.5}
    - {id: L3, x: 45, y: 13.5}
    - {id: L4, x: 2, y: 2}
demand:   # inbound doors feed outbound doors; the middle doors are busiest
  - {from: S1, to: N1, share: 1}
  - {from: S1, to: N2, share: 1}
  - {from: S1, to: N3, share: 1}
  - {from: S1, to: N4, share: 1}
  - {from: S1, to: N5, share: 1}
  - {from: S1, to: N6, share: 1}
  - {from: S1, to: N7, share: 1}
  - {from: S2, to: N1, share: 1}
  - {from: S2, to: N2, share: 1}
  - {from: S2, to: N3, share: 1}
  - {from: S2, to: N4, share: 1}
  - {from: S2, to: N5, share: 1}
  - {from: S2, to: N6, share: 1}
  - {from: S2, to: N7, share: 1}
  - {from: S3, to: N1, share: 2}
  - {from: S3, to: N2, share: 2}
  - {from: S3, to: N3, share: 2}
  - {from: S3, to: N4, share: 2}
  - {from: S3, to: N5, share: 2}
  - {from: S3, to: N6, share: 2}
  - {from: S3, to: N7, share: 2}
  - {from: S4, to: N1, share: 2}
  - {from: S4, to: N2, share: 2}
  - {from: S4, to: N3, share: 2}
  - {from: S4, to: N4, share: 2}
  - {from: S4, to: N5, share: 2}
  - {from: S4, to: N6, share: 2}
  - {from: S4, to: N7, share: 2}
  - {from: S5, to: N1, share: 2}
  - {from: S5, to: N2, share: 2}
  - {from: S5, to: N3, share: 2}
  - {from: S5, to: N4, share: 2}
  - {from: S5, to: N5, share: 2}
  - {from: S5, to: N6, share: 2}
  - {from: S5, to: N7, share: 2}
  - {from: S6, to: N1, share: 1}
  - {from: S6, to: N2, share: 1}
  - {from: S6, to: N3, share: 1}
  - {from: S6, to: N4, share: 1}
  - {from: S6, to: N5, share: 1}
  - {from: S6, to: N6, share: 1}
  - {from: S6, to: N7, share: 1}
  - {from: S7, to: N1, share: 1}
  - {from: S7, to: N2, share: 1}
  - {from: S7, to: N3, share: 1}
  - {from: S7, to: N4, share: 1}
  - {from: S7, to: N5, share: 1}
  - {from: S7, to: N6, share: 1}
  - {from: S7, to: N7, share: 1}
loads: {rule: edge-simple, method: auto}
simulation:
  mode: fleet
  duration: 3600
  warmup: 300
  arrival_rate: 0.12
  fleet: {robots: 25, start: spread, backlog: false}
  speed: 1.5
  crossing_time: 1.0
  dwell: 20
  routing: shortest-unless-occupied
  traffic_control: avoid-deadlocks
  stall_timeout: 300
  on_gridlock: halt
robot:
  odometry_noise: {k_left: 2.0e-4, k_right: 2.0e-4}
  range_sensor: {sigma: 0.02, max_range: 15, period: 1.0}
localization:
  tolerance: {across: 0.08}
  paths:
    - {id: main-aisle, nodes: [m1, m3, m5, m7], speed: 1.6}
    - {id: s1-to-n7, nodes: [S1, s1, m1, m3, m5, m7, n7, N7], speed: 1.0, corner_radius: 0.7}
  map_matrix: {cell: 0.05, samples: 500}
