# A stranger's layout (a helper's, ninth session, 2026-12-24; docs/loads.md, "A stranger's two-lane ring"): a check
# layout of issue 11's congestion model, not used while developing it (bench_congestion.py --layouts benchmarks/layouts/ring_hub.yaml).
# mine: a two-lane ring road (36 m x 24 m, 10 crossings) with four two-lane cross-links
# meeting at one central crossing HUB; 7 docks on 3 m one-lane spurs; open mode.
name: ring-hub
seed: 7
network:
  nodes:
    - {id: S0, x: 0, y: 0, kind: crossing, capacity: 1}
    - {id: S1, x: 12, y: 0, kind: crossing, capacity: 1}
    - {id: S2, x: 24, y: 0, kind: crossing, capacity: 1}
    - {id: S3, x: 36, y: 0, kind: crossing, capacity: 1}
    - {id: E1, x: 36, y: 12, kind: crossing, capacity: 1}
    - {id: N3, x: 36, y: 24, kind: crossing, capacity: 1}
    - {id: N2, x: 24, y: 24, kind: crossing, capacity: 1}
    - {id: N1, x: 12, y: 24, kind: crossing, capacity: 1}
    - {id: N0, x: 0, y: 24, kind: crossing, capacity: 1}
    - {id: W1, x: 0, y: 12, kind: crossing, capacity: 1}
    - {id: HUB, x: 18, y: 12, kind: crossing, capacity: 1}
    - {id: dA, x: 12, y: -3, kind: dock}
    - {id: dB, x: 24, y: -3, kind: dock}
    - {id: dC, x: 36, y: -3, kind: dock}
    - {id: dD, x: 39, y: 12, kind: dock}
    - {id: dE, x: 24, y: 27, kind: dock}
    - {id: dF, x: 12, y: 27, kind: dock}
    - {id: dG, x: -3, y: 12, kind: dock}
  edges:
    - {from: S0, to: S1, lanes: 2}
    - {from: S1, to: S2, lanes: 2}
    - {from: S2, to: S3, lanes: 2}
    - {from: S3, to: E1, lanes: 2}
    - {from: E1, to: N3, lanes: 2}
    - {from: N3, to: N2, lanes: 2}
    - {from: N2, to: N1, lanes: 2}
    - {from: N1, to: N0, lanes: 2}
    - {from: N0, to: W1, lanes: 2}
    - {from: W1, to: S0, lanes: 2}
    - {from: W1, to: HUB, lanes: 2}
    - {from: HUB, to: E1, lanes: 2}
    - {from: S1, to: HUB, lanes: 2}
    - {from: HUB, to: N2, lanes: 2}
    - {from: S1, to: dA, length: 3.0}
    - {from: S2, to: dB, length: 3.0}
    - {from: S3, to: dC, length: 3.0}
    - {from: E1, to: dD, length: 3.0}
    - {from: N2, to: dE, length: 3.0}
    - {from: N1, to: dF, length: 3.0}
    - {from: W1, to: dG, length: 3.0}
demand:
  - {from: dA, to: dB, share: 2}
  - {from: dA, to: dC, share: 2}
  - {from: dA, to: dD, share: 2}
  - {from: dA, to: dE, share: 2}
  - {from: dA, to: dF, share: 2}
  - {from: dA, to: dG, share: 2}
  - {from: dB, to: dA, share: 1}
  - {from: dB, to: dC, share: 1}
  - {from: dB, to: dD, share: 1}
  - {from: dB, to: dE, share: 1}
  - {from: dB, to: dF, share: 1}
  - {from: dB, to: dG, share: 1}
  - {from: dC, to: dA, share: 1}
  - {from: dC, to: dB, share: 1}
  - {from: dC, to: dD, share: 1}
  - {from: dC, to: dE, share: 1}
  - {from: dC, to: dF, share: 1}
  - {from: dC, to: dG, share: 1}
  - {from: dD, to: dA, share: 2}
  - {from: dD, to: dB, share: 2}
  - {from: dD, to: dC, share: 2}
  - {from: dD, to: dE, share: 2}
  - {from: dD, to: dF, share: 2}
  - {from: dD, to: dG, share: 2}
  - {from: dE, to: dA, share: 1}
  - {from: dE, to: dB, share: 1}
  - {from: dE, to: dC, share: 1}
  - {from: dE, to: dD, share: 1}
  - {from: dE, to: dF, share: 1}
  - {from: dE, to: dG, share: 1}
  - {from: dF, to: dA, share: 1}
  - {from: dF, to: dB, share: 1}
  - {from: dF, to: dC, share: 1}
  - {from: dF, to: dD, share: 1}
  - {from: dF, to: dE, share: 1}
  - {from: dF, to: dG, share: 1}
  - {from: dG, to: dA, share: 1}
  - {from: dG, to: dB, share: 1}
  - {from: dG, to: dC, share: 1}
  - {from: dG, to: dD, share: 1}
  - {from: dG, to: dE, share: 1}
  - {from: dG, to: dF, share: 1}
simulation:
  mode: open
  duration: 3600
  warmup: 300
  arrival_rate: 0.3
  speed: 1.0
  crossing_time: 1.0
  routing: shortest-unless-occupied
  traffic_control: avoid-deadlocks
