# A tiny 2 x 4 grid (10 m between crossings) that freezes the fleet simulation of today's
# engine: three robots, a backlog of tasks between four docks, two of the docks take one
# robot at a time and four sections are single-lane. With the seed below the robots stop
# moving for good at t = 1206 s (283 section traversals) while the run is not halted.
name: tiny-grid
seed: 39
network:
  nodes:
    - {id: r0c0, x: 0, y: 0, kind: dock, capacity: 1}
    - {id: r0c1, x: 10, y: 0}
    - {id: r0c2, x: 20, y: 0}
    - {id: r0c3, x: 30, y: 0, kind: dock}
    - {id: r1c0, x: 0, y: 10, kind: dock}
    - {id: r1c1, x: 10, y: 10}
    - {id: r1c2, x: 20, y: 10}
    - {id: r1c3, x: 30, y: 10, kind: dock, capacity: 1}
  edges:
    - {from: r0c0, to: r0c1, single_lane: true}
    - {from: r0c1, to: r0c2, single_lane: true}
    - {from: r0c2, to: r0c3}
    - {from: r1c0, to: r1c1, single_lane: true}
    - {from: r1c1, to: r1c2}
    - {from: r1c2, to: r1c3}
    - {from: r0c0, to: r1c0}
    - {from: r0c1, to: r1c1, single_lane: true}
    - {from: r0c2, to: r1c2}
    - {from: r0c3, to: r1c3}
simulation:
  mode: fleet
  duration: 20000
  fleet: {robots: 3, backlog: true}
  speed: 1.0
  crossing_time: 1.0
  dwell: 10
  routing: shortest-unless-occupied
