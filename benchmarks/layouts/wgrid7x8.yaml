# generated: python benchmarks/layouts/make_wgrid.py 7 8 1,3,5 benchmarks/layouts/wgrid7x8.yaml
name: wgrid7x8
seed: 2026
network:
  nodes:
  - id: r0c0
    x: 0.0
    y: 0.0
  - id: r0c1
    x: 5.0
    y: 0.0
  - id: r0c2
    x: 10.0
    y: 0.0
  - id: r0c3
    x: 15.0
    y: 0.0
  - id: r0c4
    x: 20.0
    y: 0.0
  - id: r0c5
    x: 25.0
    y: 0.0
  - id: r0c6
    x: 30.0
    y: 0.0
  - id: r0c7
    x: 35.0
    y: 0.0
  - id: r1c0
    x: 0.0
    y: 5.0
  - id: r1c1
    x: 5.0
    y: 5.0
  - id: r1c2
    x: 10.0
    y: 5.0
  - id: r1c3
    x: 15.0
    y: 5.0
  - id: r1c4
    x: 20.0
    y: 5.0
  - id: r1c5
    x: 25.0
    y: 5.0
  - id: r1c6
    x: 30.0
    y: 5.0
  - id: r1c7
    x: 35.0
    y: 5.0
  - id: r2c0
    x: 0.0
    y: 10.0
  - id: r2c1
    x: 5.0
    y: 10.0
  - id: r2c2
    x: 10.0
    y: 10.0
  - id: r2c3
    x: 15.0
    y: 10.0
  - id: r2c4
    x: 20.0
    y: 10.0
  - id: r2c5
    x: 25.0
    y: 10.0
  - id: r2c6
    x: 30.0
    y: 10.0
  - id: r2c7
    x: 35.0
    y: 10.0
  - id: r3c0
    x: 0.0
    y: 15.0
  - id: r3c1
    x: 5.0
    y: 15.0
  - id: r3c2
    x: 10.0
    y: 15.0
  - id: r3c3
    x: 15.0
    y: 15.0
  - id: r3c4
    x: 20.0
    y: 15.0
  - id: r3c5
    x: 25.0
    y: 15.0
  - id: r3c6
    x: 30.0
    y: 15.0
  - id: r3c7
    x: 35.0
    y: 15.0
  - id: r4c0
    x: 0.0
    y: 20.0
  - id: r4c1
    x: 5.0
    y: 20.0
  - id: r4c2
    x: 10.0
    y: 20.0
  - id: r4c3
    x: 15.0
    y: 20.0
  - id: r4c4
    x: 20.0
    y: 20.0
  - id: r4c5
    x: 25.0
    y: 20.0
  - id: r4c6
    x: 30.0
    y: 20.0
  - id: r4c7
    x: 35.0
    y: 20.0
  - id: r5c0
    x: 0.0
    y: 25.0
  - id: r5c1
    x: 5.0
    y: 25.0
  - id: r5c2
    x: 10.0
    y: 25.0
  - id: r5c3
    x: 15.0
    y: 25.0
  - id: r5c4
    x: 20.0
    y: 25.0
  - id: r5c5
    x: 25.0
    y: 25.0
  - id: r5c6
    x: 30.0
    y: 25.0
  - id: r5c7
    x: 35.0
    y: 25.0
  - id: r6c0
    x: 0.0
    y: 30.0
  - id: r6c1
    x: 5.0
    y: 30.0
  - id: r6c2
    x: 10.0
    y: 30.0
  - id: r6c3
    x: 15.0
    y: 30.0
  - id: r6c4
    x: 20.0
    y: 30.0
  - id: r6c5
    x: 25.0
    y: 30.0
  - id: r6c6
    x: 30.0
    y: 30.0
  - id: r6c7
    x: 35.0
    y: 30.0
  - id: W1
    x: -5.0
    y: 5.0
    kind: dock
  - id: E1
    x: 40.0
    y: 5.0
    kind: dock
  - id: W2
    x: -5.0
    y: 15.0
    kind: dock
  - id: E2
    x: 40.0
    y: 15.0
    kind: dock
  - id: W3
    x: -5.0
    y: 25.0
    kind: dock
  - id: E3
    x: 40.0
    y: 25.0
    kind: dock
  edges:
  - from: r0c0
    to: r0c1
    width: 1.2
  - from: r0c0
    to: r1c0
    width: 1.2
  - from: r0c1
    to: r0c2
    width: 1.2
  - from: r0c1
    to: r1c1
    width: 1.2
  - from: r0c2
    to: r0c3
    width: 1.2
  - from: r0c2
    to: r1c2
    width: 1.2
  - from: r0c3
    to: r0c4
    width: 1.2
  - from: r0c3
    to: r1c3
    width: 1.2
  - from: r0c4
    to: r0c5
    width: 1.2
  - from: r0c4
    to: r1c4
    width: 1.2
  - from: r0c5
    to: r0c6
    width: 1.2
  - from: r0c5
    to: r1c5
    width: 1.2
  - from: r0c6
    to: r0c7
    width: 1.2
  - from: r0c6
    to: r1c6
    width: 1.2
  - from: r0c7
    to: r1c7
    width: 1.2
  - from: r1c0
    to: r1c1
    width: 1.2
  - from: r1c0
    to: r2c0
    width: 1.2
  - from: r1c1
    to: r1c2
    width: 1.2
  - from: r1c1
    to: r2c1
    width: 1.2
  - from: r1c2
    to: r1c3
    width: 1.2
  - from: r1c2
    to: r2c2
    width: 1.2
  - from: r1c3
    to: r1c4
    width: 1.2
  - from: r1c3
    to: r2c3
    width: 1.2
  - from: r1c4
    to: r1c5
    width: 1.2
  - from: r1c4
    to: r2c4
    width: 1.2
  - from: r1c5
    to: r1c6
    width: 1.2
  - from: r1c5
    to: r2c5
    width: 1.2
  - from: r1c6
    to: r1c7
    width: 1.2
  - from: r1c6
    to: r2c6
    width: 1.2
  - from: r1c7
    to: r2c7
    width: 1.2
  - from: r2c0
    to: r2c1
    width: 1.2
  - from: r2c0
    to: r3c0
    width: 1.2
  - from: r2c1
    to: r2c2
    width: 1.2
  - from: r2c1
    to: r3c1
    width: 1.2
  - from: r2c2
    to: r2c3
    width: 1.2
  - from: r2c2
    to: r3c2
    width: 1.2
  - from: r2c3
    to: r2c4
    width: 1.2
  - from: r2c3
    to: r3c3
    width: 1.2
  - from: r2c4
    to: r2c5
    width: 1.2
  - from: r2c4
    to: r3c4
    width: 1.2
  - from: r2c5
    to: r2c6
    width: 1.2
  - from: r2c5
    to: r3c5
    width: 1.2
  - from: r2c6
    to: r2c7
    width: 1.2
  - from: r2c6
    to: r3c6
    width: 1.2
  - from: r2c7
    to: r3c7
    width: 1.2
  - from: r3c0
    to: r3c1
    width: 1.2
  - from: r3c0
    to: r4c0
    width: 1.2
  - from: r3c1
    to: r3c2
    width: 1.2
  - from: r3c1
    to: r4c1
    width: 1.2
  - from: r3c2
    to: r3c3
    width: 1.2
  - from: r3c2
    to: r4c2
    width: 1.2
  - from: r3c3
    to: r3c4
    width: 1.2
  - from: r3c3
    to: r4c3
    width: 1.2
  - from: r3c4
    to: r3c5
    width: 1.2
  - from: r3c4
    to: r4c4
    width: 1.2
  - from: r3c5
    to: r3c6
    width: 1.2
  - from: r3c5
    to: r4c5
    width: 1.2
  - from: r3c6
    to: r3c7
    width: 1.2
  - from: r3c6
    to: r4c6
    width: 1.2
  - from: r3c7
    to: r4c7
    width: 1.2
  - from: r4c0
    to: r4c1
    width: 1.2
  - from: r4c0
    to: r5c0
    width: 1.2
  - from: r4c1
    to: r4c2
    width: 1.2
  - from: r4c1
    to: r5c1
    width: 1.2
  - from: r4c2
    to: r4c3
    width: 1.2
  - from: r4c2
    to: r5c2
    width: 1.2
  - from: r4c3
    to: r4c4
    width: 1.2
  - from: r4c3
    to: r5c3
    width: 1.2
  - from: r4c4
    to: r4c5
    width: 1.2
  - from: r4c4
    to: r5c4
    width: 1.2
  - from: r4c5
    to: r4c6
    width: 1.2
  - from: r4c5
    to: r5c5
    width: 1.2
  - from: r4c6
    to: r4c7
    width: 1.2
  - from: r4c6
    to: r5c6
    width: 1.2
  - from: r4c7
    to: r5c7
    width: 1.2
  - from: r5c0
    to: r5c1
    width: 1.2
  - from: r5c0
    to: r6c0
    width: 1.2
  - from: r5c1
    to: r5c2
    width: 1.2
  - from: r5c1
    to: r6c1
    width: 1.2
  - from: r5c2
    to: r5c3
    width: 1.2
  - from: r5c2
    to: r6c2
    width: 1.2
  - from: r5c3
    to: r5c4
    width: 1.2
  - from: r5c3
    to: r6c3
    width: 1.2
  - from: r5c4
    to: r5c5
    width: 1.2
  - from: r5c4
    to: r6c4
    width: 1.2
  - from: r5c5
    to: r5c6
    width: 1.2
  - from: r5c5
    to: r6c5
    width: 1.2
  - from: r5c6
    to: r5c7
    width: 1.2
  - from: r5c6
    to: r6c6
    width: 1.2
  - from: r5c7
    to: r6c7
    width: 1.2
  - from: r6c0
    to: r6c1
    width: 1.2
  - from: r6c1
    to: r6c2
    width: 1.2
  - from: r6c2
    to: r6c3
    width: 1.2
  - from: r6c3
    to: r6c4
    width: 1.2
  - from: r6c4
    to: r6c5
    width: 1.2
  - from: r6c5
    to: r6c6
    width: 1.2
  - from: r6c6
    to: r6c7
    width: 1.2
  - from: W1
    to: r1c0
    width: 1.2
  - from: E1
    to: r1c7
    width: 1.2
  - from: W2
    to: r3c0
    width: 1.2
  - from: E2
    to: r3c7
    width: 1.2
  - from: W3
    to: r5c0
    width: 1.2
  - from: E3
    to: r5c7
    width: 1.2
demand:
- from: W1
  to: E1
  share: 1
- from: W1
  to: E2
  share: 1
- from: W1
  to: E3
  share: 1
- from: W2
  to: E1
  share: 1
- from: W2
  to: E2
  share: 1
- from: W2
  to: E3
  share: 1
- from: W3
  to: E1
  share: 1
- from: W3
  to: E2
  share: 1
- from: W3
  to: E3
  share: 1
loads:
  rule: no-backtrack
  method: exact
simulation:
  mode: open
  duration: 3600
  warmup: 300
  arrival_rate: 0.1
  speed: 1.0
  crossing_time: 1.0
  routing: shortest-unless-occupied
