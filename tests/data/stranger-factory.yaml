name: my-factory
seed: 11
network:
  nodes:
    - {id: IN1, x: 0, y: 0, kind: dock}
    - {id: IN2, x: 0, y: 10, kind: dock}
    - {id: c1, x: 6, y: 0}
    - {id: c2, x: 6, y: 10}
    - {id: c3, x: 16, y: 0}
    - {id: c4, x: 16, y: 10}
    - {id: c5, x: 26, y: 0}
    - {id: c6, x: 26, y: 10}
    - {id: w1, x: 11, y: 5, kind: waypoint}
    - {id: M1, x: 16, y: -6, kind: dock}
    - {id: M2, x: 16, y: 16, kind: dock}
    - {id: OUT1, x: 32, y: 0, kind: dock}
    - {id: OUT2, x: 32, y: 10, kind: dock}
    - {id: CH, x: 26, y: 16, kind: dock, capacity: 1}
  edges:
    - {from: IN1, to: c1}
    - {from: IN2, to: c2}
    - {from: c1, to: c2, single_lane: true}
    - {from: c1, to: c3, lanes: 2, speed_limit: 1.5}
    - {from: c2, to: c4, lanes: 2, speed_limit: 1.5}
    - {from: c1, to: w1, oneway: true}
    - {from: w1, to: c4, oneway: true}
    - {from: c3, to: c4, single_lane: true, speed_limit: 0.5, width: 1.2}
    - {from: c3, to: c5, priority: 1}
    - {from: c4, to: c6, priority: 1}
    - {from: c5, to: c6}
    - {from: c3, to: M1}
    - {from: c4, to: M2}
    - {from: c5, to: OUT1}
    - {from: c6, to: OUT2}
    - {from: c6, to: CH, oneway: true, speed_limit: 0.3}
    - {from: CH, to: M2, oneway: true, length: 12}
  obstacles: [[[9, 2], [13, 2], [13, 3], [9, 3]], [[19, 2], [23, 2], [23, 8], [19, 8]]]
  landmarks: [{id: L1, x: 9, y: 2}, {id: L2, x: 23, y: 8}, {id: L3, x: 16, y: 5}]
demand:
  - {from: IN1, to: M1, share: 3}
  - {from: IN2, to: M2, share: 3}
  - {from: M1, to: OUT1, share: 2}
  - {from: M2, to: OUT2, share: 2}
  - {from: IN1, to: OUT2, share: 1}
  - {from: OUT1, to: IN2, share: 1}
  - {from: IN1, to: CH, share: 0.5}
simulation:
  mode: open
  duration: 7200
  warmup: 600
  arrival_rate: 0.03
  speed: 1.0
  routing: shortest-unless-occupied
robot:
  range_sensor: {sigma: 0.02, max_range: 15, period: 1.0}
localization:
  tolerance: {across: 0.05}
  paths:
    - {id: in-to-out, nodes: [IN1, c1, c3, c5, OUT1], corner_radius: 1.0}
    - {id: diag, nodes: [IN1, c1, w1, c4, M2], corner_radius: 0.5}
  map_matrix: {cell: 0.1, samples: 300}
