# A stranger's L-shaped hall (2026-12-24): racks, five landmarks, path studies; its first run's overlay is
# tests/data/lhall-overlay.yaml
# Stranger's L-shaped hall: a long south aisle (y=0), a north aisle (y=8) and an east aisle (x=40).
name: lhall
seed: 5
network:
  nodes:
    - {id: D1, x: 0, y: 0, kind: dock}
    - {id: A1, x: 8, y: 0}
    - {id: A2, x: 16, y: 0}
    - {id: A3, x: 24, y: 0}
    - {id: A4, x: 32, y: 0}
    - {id: C,  x: 40, y: 0}
    - {id: B1, x: 40, y: 8}
    - {id: B2, x: 40, y: 16}
    - {id: B3, x: 40, y: 24}
    - {id: D2, x: 40, y: 32, kind: dock}
    - {id: D3, x: 0, y: 8, kind: dock}
    - {id: E1, x: 16, y: 8}
    - {id: E2, x: 32, y: 8}
  edges:
    - {from: D1, to: A1, width: 1.2}
    - {from: A1, to: A2, width: 1.2}
    - {from: A2, to: A3, width: 1.2}
    - {from: A3, to: A4, width: 1.2}
    - {from: A4, to: C, width: 1.2}
    - {from: C, to: B1, width: 1.2}
    - {from: B1, to: B2, width: 1.2}
    - {from: B2, to: B3, width: 1.2}
    - {from: B3, to: D2, width: 1.2}
    - {from: D3, to: E1, width: 1.2}
    - {from: E1, to: E2, width: 1.2}
    - {from: E2, to: B1, width: 1.2}
    - {from: A2, to: E1, width: 1.2}
    - {from: A4, to: E2, width: 1.2}
  obstacles:
    - [[2, 2], [14, 2], [14, 6], [2, 6]]      # rack R1
    - [[18, 2], [30, 2], [30, 6], [18, 6]]    # rack R2
    - [[42, 4], [46, 4], [46, 28], [42, 28]]  # rack R3 along the east aisle
  landmarks:
    - {id: L1, x: 14, y: 2}
    - {id: L2, x: 18, y: 2}
    - {id: L3, x: 42, y: 4}
    - {id: L4, x: 42, y: 28}
robot:
  wheel_diameter: 0.15
  encoder_pulses: 2048
  wheel_base: 0.5
  odometry_noise: {k_left: 1.0e-4, k_right: 1.0e-4}
  range_sensor: {sigma: 0.02, max_range: 10, period: 1.0}
  error_model: odometry
  fix: ekf
localization:
  tolerance: {across: 0.05}
  paths:
    # gently curving run along the south aisle past L1/L2 (two landmarks) -- should pass
    - {id: south, control_points: [[6, 0], [12, 0.3], [16, -0.3], [20, 0.2], [26, 0]], speed: 1.0}
    # S-curve from the south aisle into the east aisle, through the landmark gap x=40, y=10..20 -- should violate
    - {id: corner_east, control_points: [[30, 0], [38, 0.5], [40, 6], [40.3, 14], [40, 22], [40, 30]], speed: 1.0}
    # spline along the west end of the south aisle (one landmark at most) at low speed
    - {id: west, control_points: [[0, 0], [4, 0.4], [8, 0]], speed: 0.5}
  map_matrix: {cell: 0.05, samples: 500}
simulation: {mode: open, duration: 1800, arrival_rate: 0.01}
