# Written by a tester trying the tool as a stranger (not for this test): a tight cell whose capacity-1
# machine docks put it outside the avoid-deadlocks guarantee. With on_gridlock: clear the earlier
# operator move put robots on crossings and the run hung (robots re-deadlocked at the same instant).
# My second layout: a tight production cell. Two short aisles joined by a single-lane
# bridge, four capacity-1 machine docks on single-lane spurs, two unlimited buffer docks.
name: narrow-cell
seed: 5
network:
  nodes:
    - {id: B1, x: 0, y: 0, kind: dock}
    - {id: B2, x: 40, y: 0, kind: dock}
    - {id: M1, x: 10, y: 8, kind: dock, capacity: 1}
    - {id: M2, x: 10, y: -8, kind: dock, capacity: 1}
    - {id: M3, x: 30, y: 8, kind: dock, capacity: 1}
    - {id: M4, x: 30, y: -8, kind: dock, capacity: 1}
    - {id: w1, x: 5, y: 0}
    - {id: w2, x: 10, y: 0}
    - {id: w3, x: 15, y: 0}
    - {id: e1, x: 25, y: 0}
    - {id: e2, x: 30, y: 0}
    - {id: e3, x: 35, y: 0}
  edges:
    - {from: B1, to: w1}
    - {from: w1, to: w2}
    - {from: w2, to: w3}
    - {from: w3, to: e1, single_lane: true}
    - {from: e1, to: e2}
    - {from: e2, to: e3}
    - {from: e3, to: B2}
    - {from: w2, to: M1, single_lane: true}
    - {from: w2, to: M2, single_lane: true}
    - {from: e2, to: M3, single_lane: true}
    - {from: e2, to: M4, single_lane: true}
simulation:
  mode: fleet
  duration: 300
  warmup: 0
  fleet: {robots: 12, backlog: true}
  dwell: 20
  traffic_control: avoid-deadlocks
  stall_timeout: 120
  on_gridlock: clear
