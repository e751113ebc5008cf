# A small hall: three parallel aisles (A1-A3, west to east, 15 m apart) crossed by two cross
# aisles (X1, X2, 20 m apart); a dock at each end of every aisle (W1-W3, E1-E3). The middle
# sections of A1 and A3 are one-way in opposite directions (east on A1, west on A3); A2 is a
# narrow aisle, single-lane over its whole length; the cross aisles are two-way, one lane each
# way. A saturating fleet (18 robots, a backlog of tasks) freezes today's engine: with the seed
# below the robots stop moving for good at t = 410 s (158 section traversals) while the run is
# not halted.
name: hall-small
seed: 98
network:
  nodes:
    - {id: W1, x: 0, y: 0, kind: dock}
    - {id: W2, x: 0, y: 15, kind: dock}
    - {id: W3, x: 0, y: 30, kind: dock}
    - {id: E1, x: 50, y: 0, kind: dock}
    - {id: E2, x: 50, y: 15, kind: dock}
    - {id: E3, x: 50, y: 30, kind: dock}
    - {id: a1x1, x: 15, y: 0}
    - {id: a1x2, x: 35, y: 0}
    - {id: a2x1, x: 15, y: 15}
    - {id: a2x2, x: 35, y: 15}
    - {id: a3x1, x: 15, y: 30}
    - {id: a3x2, x: 35, y: 30}
  edges:
    # aisles, west to east
    - {from: W1, to: a1x1}
    - {from: a1x1, to: a1x2, oneway: true}         # A1 eastbound only
    - {from: a1x2, to: E1}
    - {from: W2, to: a2x1, single_lane: true}       # A2 is a narrow aisle: one lane, both ways
    - {from: a2x1, to: a2x2, single_lane: true}
    - {from: a2x2, to: E2, single_lane: true}
    - {from: W3, to: a3x1}
    - {from: a3x2, to: a3x1, oneway: true}         # A3 westbound only
    - {from: a3x2, to: E3}
    # cross aisles, south to north
    - {from: a1x1, to: a2x1}
    - {from: a2x1, to: a3x1}
    - {from: a1x2, to: a2x2}
    - {from: a2x2, to: a3x2}
simulation:
  mode: fleet
  duration: 4000
  fleet: {robots: 18, backlog: true}
  speed: 1.0
  crossing_time: 1.0
  dwell: 10
  routing: shortest-unless-occupied
