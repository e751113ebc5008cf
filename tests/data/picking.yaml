# A stranger's distribution-centre picking area (2026-12-24): two-lane main loop, one-way aisles, single-lane connectors
name: dc-pick3-24
seed: 11
network:
  nodes:
    # main loop crossings
    - {id: C1, x: 0, y: 0}
    - {id: C2, x: 20, y: 0, capacity: 2}
    - {id: C3, x: 40, y: 0, capacity: 2}
    - {id: C4, x: 60, y: 0}
    - {id: C5, x: 60, y: 30}
    - {id: C6, x: 40, y: 30}
    - {id: C7, x: 20, y: 30}
    - {id: C8, x: 0, y: 30}
    # mid-aisle crossings
    - {id: W1, x: 20, y: 15}
    - {id: W2, x: 40, y: 15}
    # docks
    - {id: IN, x: -8, y: 0, kind: dock}
    - {id: P1, x: 20, y: -8, kind: dock}
    - {id: P2, x: 40, y: -8, kind: dock}
    - {id: P3, x: 60, y: -8, kind: dock}
    - {id: S1, x: 20, y: 38, kind: dock}
    - {id: S2, x: 40, y: 38, kind: dock}
    - {id: S3, x: 0, y: 38, kind: dock}
    - {id: OUT, x: 68, y: 30, kind: dock}
  edges:
    # two-lane main loop
    - {from: C1, to: C2, lanes: 2, speed_limit: 1.5}
    - {from: C2, to: C3, lanes: 2, speed_limit: 1.5}
    - {from: C3, to: C4, lanes: 2, speed_limit: 1.5}
    - {from: C4, to: C5, lanes: 2, speed_limit: 1.5}
    - {from: C5, to: C6, lanes: 2, speed_limit: 1.5}
    - {from: C6, to: C7, lanes: 2, speed_limit: 1.5}
    - {from: C7, to: C8, lanes: 2, speed_limit: 1.5}
    - {from: C8, to: C1, lanes: 2, speed_limit: 1.5}
    # one-way aisles
    - {from: C2, to: W1, oneway: true, speed_limit: 0.8}
    - {from: W1, to: C7, oneway: true, speed_limit: 0.8}
    - {from: C6, to: W2, oneway: true, speed_limit: 0.8}
    - {from: W2, to: C3, oneway: true, speed_limit: 0.8}
    # single-lane two-way connectors
    - {from: W1, to: W2, single_lane: true, speed_limit: 1.0}
    - {from: W2, to: C5, single_lane: true, speed_limit: 1.0}
    # dock spurs
    - {from: IN, to: C1, speed_limit: 0.5}
    - {from: P1, to: C2, speed_limit: 0.5}
    - {from: P2, to: C3, speed_limit: 0.5}
    - {from: P3, to: C4, speed_limit: 0.5}
    - {from: S1, to: C7, speed_limit: 0.5}
    - {from: S2, to: C6, speed_limit: 0.5}
    - {from: S3, to: C8, speed_limit: 0.5}
    - {from: OUT, to: C5, speed_limit: 0.5}
demand:
  # put-away from inbound
  - {from: IN, to: S1, share: 3}
  - {from: IN, to: S2, share: 1}
  - {from: IN, to: S3, share: 2}
  # replenishment storage -> pick stations
  - {from: S1, to: P1, share: 4}
  - {from: S1, to: P2, share: 2}
  - {from: S3, to: P3, share: 2}
  - {from: S2, to: P2, share: 1}
  # picked goods -> outbound
  - {from: P1, to: OUT, share: 6}
  - {from: P2, to: OUT, share: 3}
  - {from: P3, to: OUT, share: 2}
simulation:
  mode: fleet
  duration: 14400
  warmup: 1800
  arrival_rate: 0.04
  fleet: {robots: 24, start: spread, backlog: true}
  speed: 1.2
  crossing_time: 2.0
  dwell: 20
  routing: shortest-unless-occupied
  traffic_control: avoid-deadlocks
  replications: 3
