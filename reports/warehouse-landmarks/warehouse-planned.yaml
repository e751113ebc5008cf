# warehouse with 3 planned landmark(s) from robotraffic plan-landmarks
name: warehouse-planned
seed: 2026
network:
  nodes:
  - id: r0c0
    x: 0.0
    y: 0.0
    kind: crossing
  - id: r0c1
    x: 5.0
    y: 0.0
    kind: crossing
  - id: r0c2
    x: 10.0
    y: 0.0
    kind: crossing
  - id: r0c3
    x: 15.0
    y: 0.0
    kind: crossing
  - id: r0c4
    x: 20.0
    y: 0.0
    kind: crossing
  - id: r0c5
    x: 25.0
    y: 0.0
    kind: crossing
  - id: r0c6
    x: 30.0
    y: 0.0
    kind: crossing
  - id: r0c7
    x: 35.0
    y: 0.0
    kind: crossing
  - id: r0c8
    x: 40.0
    y: 0.0
    kind: crossing
  - id: r0c9
    x: 45.0
    y: 0.0
    kind: crossing
  - id: r1c0
    x: 0.0
    y: 5.0
    kind: crossing
  - id: r1c1
    x: 5.0
    y: 5.0
    kind: crossing
  - id: r1c2
    x: 10.0
    y: 5.0
    kind: crossing
  - id: r1c3
    x: 15.0
    y: 5.0
    kind: crossing
  - id: r1c4
    x: 20.0
    y: 5.0
    kind: crossing
  - id: r1c5
    x: 25.0
    y: 5.0
    kind: crossing
  - id: r1c6
    x: 30.0
    y: 5.0
    kind: crossing
  - id: r1c7
    x: 35.0
    y: 5.0
    kind: crossing
  - id: r1c8
    x: 40.0
    y: 5.0
    kind: crossing
  - id: r1c9
    x: 45.0
    y: 5.0
    kind: crossing
  - id: r2c0
    x: 0.0
    y: 10.0
    kind: crossing
  - id: r2c1
    x: 5.0
    y: 10.0
    kind: crossing
  - id: r2c2
    x: 10.0
    y: 10.0
    kind: crossing
  - id: r2c3
    x: 15.0
    y: 10.0
    kind: crossing
  - id: r2c4
    x: 20.0
    y: 10.0
    kind: crossing
  - id: r2c5
    x: 25.0
    y: 10.0
    kind: crossing
  - id: r2c6
    x: 30.0
    y: 10.0
    kind: crossing
  - id: r2c7
    x: 35.0
    y: 10.0
    kind: crossing
  - id: r2c8
    x: 40.0
    y: 10.0
    kind: crossing
  - id: r2c9
    x: 45.0
    y: 10.0
    kind: crossing
  - id: r3c0
    x: 0.0
    y: 15.0
    kind: crossing
  - id: r3c1
    x: 5.0
    y: 15.0
    kind: crossing
  - id: r3c2
    x: 10.0
    y: 15.0
    kind: crossing
  - id: r3c3
    x: 15.0
    y: 15.0
    kind: crossing
  - id: r3c4
    x: 20.0
    y: 15.0
    kind: crossing
  - id: r3c5
    x: 25.0
    y: 15.0
    kind: crossing
  - id: r3c6
    x: 30.0
    y: 15.0
    kind: crossing
  - id: r3c7
    x: 35.0
    y: 15.0
    kind: crossing
  - id: r3c8
    x: 40.0
    y: 15.0
    kind: crossing
  - id: r3c9
    x: 45.0
    y: 15.0
    kind: crossing
  - id: r4c0
    x: 0.0
    y: 20.0
    kind: crossing
  - id: r4c1
    x: 5.0
    y: 20.0
    kind: crossing
  - id: r4c2
    x: 10.0
    y: 20.0
    kind: crossing
  - id: r4c3
    x: 15.0
    y: 20.0
    kind: crossing
  - id: r4c4
    x: 20.0
    y: 20.0
    kind: crossing
  - id: r4c5
    x: 25.0
    y: 20.0
    kind: crossing
  - id: r4c6
    x: 30.0
    y: 20.0
    kind: crossing
  - id: r4c7
    x: 35.0
    y: 20.0
    kind: crossing
  - id: r4c8
    x: 40.0
    y: 20.0
    kind: crossing
  - id: r4c9
    x: 45.0
    y: 20.0
    kind: crossing
  - id: r5c0
    x: 0.0
    y: 25.0
    kind: crossing
  - id: r5c1
    x: 5.0
    y: 25.0
    kind: crossing
  - id: r5c2
    x: 10.0
    y: 25.0
    kind: crossing
  - id: r5c3
    x: 15.0
    y: 25.0
    kind: crossing
  - id: r5c4
    x: 20.0
    y: 25.0
    kind: crossing
  - id: r5c5
    x: 25.0
    y: 25.0
    kind: crossing
  - id: r5c6
    x: 30.0
    y: 25.0
    kind: crossing
  - id: r5c7
    x: 35.0
    y: 25.0
    kind: crossing
  - id: r5c8
    x: 40.0
    y: 25.0
    kind: crossing
  - id: r5c9
    x: 45.0
    y: 25.0
    kind: crossing
  - id: r6c0
    x: 0.0
    y: 30.0
    kind: crossing
  - id: r6c1
    x: 5.0
    y: 30.0
    kind: crossing
  - id: r6c2
    x: 10.0
    y: 30.0
    kind: crossing
  - id: r6c3
    x: 15.0
    y: 30.0
    kind: crossing
  - id: r6c4
    x: 20.0
    y: 30.0
    kind: crossing
  - id: r6c5
    x: 25.0
    y: 30.0
    kind: crossing
  - id: r6c6
    x: 30.0
    y: 30.0
    kind: crossing
  - id: r6c7
    x: 35.0
    y: 30.0
    kind: crossing
  - id: r6c8
    x: 40.0
    y: 30.0
    kind: crossing
  - id: r6c9
    x: 45.0
    y: 30.0
    kind: crossing
  - id: r7c0
    x: 0.0
    y: 35.0
    kind: crossing
  - id: r7c1
    x: 5.0
    y: 35.0
    kind: crossing
  - id: r7c2
    x: 10.0
    y: 35.0
    kind: crossing
  - id: r7c3
    x: 15.0
    y: 35.0
    kind: crossing
  - id: r7c4
    x: 20.0
    y: 35.0
    kind: crossing
  - id: r7c5
    x: 25.0
    y: 35.0
    kind: crossing
  - id: r7c6
    x: 30.0
    y: 35.0
    kind: crossing
  - id: r7c7
    x: 35.0
    y: 35.0
    kind: crossing
  - id: r7c8
    x: 40.0
    y: 35.0
    kind: crossing
  - id: r7c9
    x: 45.0
    y: 35.0
    kind: crossing
  - id: r8c0
    x: 0.0
    y: 40.0
    kind: crossing
  - id: r8c1
    x: 5.0
    y: 40.0
    kind: crossing
  - id: r8c2
    x: 10.0
    y: 40.0
    kind: crossing
  - id: r8c3
    x: 15.0
    y: 40.0
    kind: crossing
  - id: r8c4
    x: 20.0
    y: 40.0
    kind: crossing
  - id: r8c5
    x: 25.0
    y: 40.0
    kind: crossing
  - id: r8c6
    x: 30.0
    y: 40.0
    kind: crossing
  - id: r8c7
    x: 35.0
    y: 40.0
    kind: crossing
  - id: r8c8
    x: 40.0
    y: 40.0
    kind: crossing
  - id: r8c9
    x: 45.0
    y: 40.0
    kind: crossing
  - id: r9c0
    x: 0.0
    y: 45.0
    kind: crossing
  - id: r9c1
    x: 5.0
    y: 45.0
    kind: crossing
  - id: r9c2
    x: 10.0
    y: 45.0
    kind: crossing
  - id: r9c3
    x: 15.0
    y: 45.0
    kind: crossing
  - id: r9c4
    x: 20.0
    y: 45.0
    kind: crossing
  - id: r9c5
    x: 25.0
    y: 45.0
    kind: crossing
  - id: r9c6
    x: 30.0
    y: 45.0
    kind: crossing
  - id: r9c7
    x: 35.0
    y: 45.0
    kind: crossing
  - id: r9c8
    x: 40.0
    y: 45.0
    kind: crossing
  - id: r9c9
    x: 45.0
    y: 45.0
    kind: crossing
  - id: W1
    x: -5.0
    y: 10.0
    kind: dock
  - id: W2
    x: -5.0
    y: 25.0
    kind: dock
  - id: W3
    x: -5.0
    y: 40.0
    kind: dock
  - id: E1
    x: 50.0
    y: 10.0
    kind: dock
  - id: E2
    x: 50.0
    y: 25.0
    kind: dock
  - id: E3
    x: 50.0
    y: 40.0
    kind: dock
  edges:
  - from: r0c0
    to: r0c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c0
    to: r1c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c1
    to: r0c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c1
    to: r1c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c2
    to: r0c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c2
    to: r1c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c3
    to: r0c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c3
    to: r1c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c4
    to: r0c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c4
    to: r1c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c5
    to: r0c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c5
    to: r1c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c6
    to: r0c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c6
    to: r1c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c7
    to: r0c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c7
    to: r1c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c8
    to: r0c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c8
    to: r1c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r0c9
    to: r1c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c0
    to: r1c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c0
    to: r2c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c1
    to: r1c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c1
    to: r2c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c2
    to: r1c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c2
    to: r2c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c3
    to: r1c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c3
    to: r2c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c4
    to: r1c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c4
    to: r2c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c5
    to: r1c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c5
    to: r2c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c6
    to: r1c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c6
    to: r2c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c7
    to: r1c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c7
    to: r2c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c8
    to: r1c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c8
    to: r2c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r1c9
    to: r2c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c0
    to: r2c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c0
    to: r3c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c1
    to: r2c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c1
    to: r3c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c2
    to: r2c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c2
    to: r3c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c3
    to: r2c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c3
    to: r3c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c4
    to: r2c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c4
    to: r3c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c5
    to: r2c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c5
    to: r3c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c6
    to: r2c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c6
    to: r3c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c7
    to: r2c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c7
    to: r3c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c8
    to: r2c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c8
    to: r3c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r2c9
    to: r3c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c0
    to: r3c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c0
    to: r4c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c1
    to: r3c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c1
    to: r4c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c2
    to: r3c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c2
    to: r4c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c3
    to: r3c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c3
    to: r4c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c4
    to: r3c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c4
    to: r4c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c5
    to: r3c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c5
    to: r4c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c6
    to: r3c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c6
    to: r4c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c7
    to: r3c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c7
    to: r4c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c8
    to: r3c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c8
    to: r4c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r3c9
    to: r4c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c0
    to: r4c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c0
    to: r5c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c1
    to: r4c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c1
    to: r5c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c2
    to: r4c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c2
    to: r5c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c3
    to: r4c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c3
    to: r5c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c4
    to: r4c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c4
    to: r5c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c5
    to: r4c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c5
    to: r5c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c6
    to: r4c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c6
    to: r5c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c7
    to: r4c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c7
    to: r5c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c8
    to: r4c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c8
    to: r5c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r4c9
    to: r5c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c0
    to: r5c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c0
    to: r6c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c1
    to: r5c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c1
    to: r6c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c2
    to: r5c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c2
    to: r6c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c3
    to: r5c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c3
    to: r6c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c4
    to: r5c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c4
    to: r6c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c5
    to: r5c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c5
    to: r6c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c6
    to: r5c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c6
    to: r6c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c7
    to: r5c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c7
    to: r6c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c8
    to: r5c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c8
    to: r6c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r5c9
    to: r6c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c0
    to: r6c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c0
    to: r7c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c1
    to: r6c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c1
    to: r7c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c2
    to: r6c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c2
    to: r7c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c3
    to: r6c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c3
    to: r7c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c4
    to: r6c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c4
    to: r7c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c5
    to: r6c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c5
    to: r7c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c6
    to: r6c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c6
    to: r7c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c7
    to: r6c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c7
    to: r7c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c8
    to: r6c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c8
    to: r7c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r6c9
    to: r7c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c0
    to: r7c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c0
    to: r8c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c1
    to: r7c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c1
    to: r8c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c2
    to: r7c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c2
    to: r8c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c3
    to: r7c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c3
    to: r8c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c4
    to: r7c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c4
    to: r8c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c5
    to: r7c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c5
    to: r8c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c6
    to: r7c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c6
    to: r8c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c7
    to: r7c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c7
    to: r8c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c8
    to: r7c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c8
    to: r8c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r7c9
    to: r8c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c0
    to: r8c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c0
    to: r9c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c1
    to: r8c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c1
    to: r9c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c2
    to: r8c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c2
    to: r9c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c3
    to: r8c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c3
    to: r9c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c4
    to: r8c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c4
    to: r9c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c5
    to: r8c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c5
    to: r9c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c6
    to: r8c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c6
    to: r9c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c7
    to: r8c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c7
    to: r9c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c8
    to: r8c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c8
    to: r9c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r8c9
    to: r9c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r9c0
    to: r9c1
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r9c1
    to: r9c2
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r9c2
    to: r9c3
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r9c3
    to: r9c4
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r9c4
    to: r9c5
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r9c5
    to: r9c6
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r9c6
    to: r9c7
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r9c7
    to: r9c8
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: r9c8
    to: r9c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: W1
    to: r2c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: W2
    to: r5c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: W3
    to: r8c0
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: E1
    to: r2c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: E2
    to: r5c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  - from: E3
    to: r8c9
    lanes: 1
    width: 1.2
    priority: 0
    oneway: false
    single_lane: false
  obstacles:
  - - - 0.8
      - 0.8
    - - 4.2
      - 0.8
    - - 4.2
      - 4.2
    - - 0.8
      - 4.2
  - - - 15.8
      - 0.8
    - - 19.2
      - 0.8
    - - 19.2
      - 4.2
    - - 15.8
      - 4.2
  - - - 30.8
      - 0.8
    - - 34.2
      - 0.8
    - - 34.2
      - 4.2
    - - 30.8
      - 4.2
  - - - 0.8
      - 5.8
    - - 4.2
      - 5.8
    - - 4.2
      - 9.2
    - - 0.8
      - 9.2
  - - - 15.8
      - 5.8
    - - 19.2
      - 5.8
    - - 19.2
      - 9.2
    - - 15.8
      - 9.2
  - - - 30.8
      - 5.8
    - - 34.2
      - 5.8
    - - 34.2
      - 9.2
    - - 30.8
      - 9.2
  - - - 0.8
      - 10.8
    - - 4.2
      - 10.8
    - - 4.2
      - 14.2
    - - 0.8
      - 14.2
  - - - 15.8
      - 10.8
    - - 19.2
      - 10.8
    - - 19.2
      - 14.2
    - - 15.8
      - 14.2
  - - - 30.8
      - 10.8
    - - 34.2
      - 10.8
    - - 34.2
      - 14.2
    - - 30.8
      - 14.2
  - - - 0.8
      - 15.8
    - - 4.2
      - 15.8
    - - 4.2
      - 19.2
    - - 0.8
      - 19.2
  - - - 15.8
      - 15.8
    - - 19.2
      - 15.8
    - - 19.2
      - 19.2
    - - 15.8
      - 19.2
  - - - 30.8
      - 15.8
    - - 34.2
      - 15.8
    - - 34.2
      - 19.2
    - - 30.8
      - 19.2
  - - - 0.8
      - 20.8
    - - 4.2
      - 20.8
    - - 4.2
      - 24.2
    - - 0.8
      - 24.2
  - - - 15.8
      - 20.8
    - - 19.2
      - 20.8
    - - 19.2
      - 24.2
    - - 15.8
      - 24.2
  - - - 30.8
      - 20.8
    - - 34.2
      - 20.8
    - - 34.2
      - 24.2
    - - 30.8
      - 24.2
  - - - 0.8
      - 25.8
    - - 4.2
      - 25.8
    - - 4.2
      - 29.2
    - - 0.8
      - 29.2
  - - - 15.8
      - 25.8
    - - 19.2
      - 25.8
    - - 19.2
      - 29.2
    - - 15.8
      - 29.2
  - - - 30.8
      - 25.8
    - - 34.2
      - 25.8
    - - 34.2
      - 29.2
    - - 30.8
      - 29.2
  - - - 0.8
      - 30.8
    - - 4.2
      - 30.8
    - - 4.2
      - 34.2
    - - 0.8
      - 34.2
  - - - 15.8
      - 30.8
    - - 19.2
      - 30.8
    - - 19.2
      - 34.2
    - - 15.8
      - 34.2
  - - - 30.8
      - 30.8
    - - 34.2
      - 30.8
    - - 34.2
      - 34.2
    - - 30.8
      - 34.2
  - - - 0.8
      - 35.8
    - - 4.2
      - 35.8
    - - 4.2
      - 39.2
    - - 0.8
      - 39.2
  - - - 15.8
      - 35.8
    - - 19.2
      - 35.8
    - - 19.2
      - 39.2
    - - 15.8
      - 39.2
  - - - 30.8
      - 35.8
    - - 34.2
      - 35.8
    - - 34.2
      - 39.2
    - - 30.8
      - 39.2
  - - - 0.8
      - 40.8
    - - 4.2
      - 40.8
    - - 4.2
      - 44.2
    - - 0.8
      - 44.2
  - - - 15.8
      - 40.8
    - - 19.2
      - 40.8
    - - 19.2
      - 44.2
    - - 15.8
      - 44.2
  - - - 30.8
      - 40.8
    - - 34.2
      - 40.8
    - - 34.2
      - 44.2
    - - 30.8
      - 44.2
  landmarks:
  - id: L1
    x: 12.5
    y: 12.5
  - id: L2
    x: 27.5
    y: 32.5
  - id: L3
    x: 12.5
    y: 32.5
  - id: P1
    x: 36.0
    y: 16.0
  - id: P2
    x: 41.0
    y: 36.0
  - id: P3
    x: 26.0
    y: 11.0
demand:
- from: W1
  to: E1
  share: 1.0
- from: W1
  to: E2
  share: 1.0
- from: W1
  to: E3
  share: 1.0
- from: W2
  to: E1
  share: 1.0
- from: W2
  to: E2
  share: 1.0
- from: W2
  to: E3
  share: 1.0
- from: W3
  to: E1
  share: 1.0
- from: W3
  to: E2
  share: 1.0
- from: W3
  to: E3
  share: 1.0
loads:
  rule: no-backtrack
  method: exact
  eps: 0.0
  samples: 100000
  se_target: 0.003
simulation:
  mode: fleet
  duration: 3600.0
  warmup: 300.0
  arrival_rate: 0.05
  fleet:
    robots: 30
    start: spread
    backlog: false
  speed: 1.0
  crossing_time: 1.0
  dwell: 15.0
  routing: shortest-unless-occupied
  traffic_control: avoid-deadlocks
  stall_timeout: 600.0
  on_gridlock: halt
  replications: 1
  record: []
robot:
  wheel_diameter: 0.15
  gear_ratio: 1.0
  encoder_pulses: 2048
  wheel_base: 0.5
  odometry_noise:
    k_left: 0.0002
    k_right: 0.0002
  systematic:
    diameter_ratio: 1.0
    wheel_base_ratio: 1.0
  range_sensor:
    sigma: 0.02
    max_range: 15.0
    period: 1.0
  error_model: odometry
  fix: ekf
localization:
  tolerance:
    across: 0.1
  paths:
  - id: main-aisle
    control_points:
    - - 0.0
      - 25.0
    - - 22.5
      - 25.0
    - - 45.0
      - 25.0
    corner_radius: 1.0
    speed: 1.0
    trigger: false
  map_matrix:
    cell: 0.05
    samples: 1000
validation:
  tolerance: 0.02
limits:
  max_states: 3000000
  auto_exact_states: 400000
  max_samples: 20000000
  max_steps: 100000
  loads_seconds: 900.0
  max_hops: 50000000
  max_runs: 10000
  max_waiting: 2000
  max_study_steps: 2000000
  max_map_points: 200000000
