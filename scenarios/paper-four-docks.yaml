# Paper Fig. 4 (first case): robots move between every pair of the four docks,
# all pairs equally likely (no demand list = every ordered pair of docks, equal shares).
name: paper-four-docks
seed: 7
network:
  # Fig. 1: a 40 m x 40 m hall, docks A-D on the walls, a straight main aisle A-l-C
  # through the middle crossing l, routes round the top (e-f-g) and bottom (n-k-m).
  nodes:
    - {id: A, x: 0, y: 20, kind: dock}
    - {id: B, x: 20, y: 40, kind: dock}
    - {id: C, x: 40, y: 20, kind: dock}
    - {id: D, x: 20, y: 0, kind: dock}
    - {id: e, x: 10, y: 30}
    - {id: f, x: 20, y: 30}
    - {id: g, x: 30, y: 30}
    - {id: l, x: 20, y: 20}
    - {id: n, x: 10, y: 10}
    - {id: k, x: 20, y: 10}
    - {id: m, x: 30, y: 10}
  edges:
    - {from: A, to: l}
    - {from: l, to: C}
    - {from: A, to: e}
    - {from: e, to: f}
    - {from: f, to: g}
    - {from: g, to: C}
    - {from: A, to: n}
    - {from: n, to: k}
    - {from: k, to: m}
    - {from: m, to: C}
    - {from: f, to: l}
    - {from: l, to: k}
    - {from: B, to: f}
    - {from: D, to: k}
loads: {rule: edge-simple, method: exact}
simulation:
  mode: open
  duration: 144000              # 40 h: about 240 trips per pair, so every pair is compared
  arrival_rate: 0.02
  speed: 1.0
  crossing_time: 1.0
  routing: shortest-unless-occupied
