# Paper Fig. 4 (second case): a manufacturing node in A produces mostly for C,
# its products are also used in B and D, and there is a little traffic between C and D.
name: paper-production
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
demand:
  - {from: A, to: C, share: 6}
  - {from: A, to: B, share: 1}
  - {from: A, to: D, share: 1}
  - {from: C, to: D, share: 0.5}
  - {from: D, to: C, share: 0.5}
loads: {rule: edge-simple, method: exact}
