# Paper Fig. 9: the effect of slowing down. The constriction of Figs. 7-8 with a slow sensor (a fix
# every 3 s): at 1 m/s the error grows between fixes, at 0.5 m/s and 0.25 m/s (the slowing figure)
# it stays lower, and speed_limits.csv gives the speed that keeps it within the tolerance.
name: paper-slowing-down
seed: 9
network:
  nodes:
    - {id: S, x: 0, y: 0, kind: dock}
    - {id: m, x: 10, y: 1}
    - {id: E, x: 20, y: 0, kind: dock}
  edges:
    - {from: S, to: m, width: 1.2}
    - {from: m, to: E, width: 1.2}
  obstacles:
    - [[8, 2.5], [12, 2.5], [12, 6], [8, 6]]
    - [[8, -2.5], [12, -2.5], [12, -6], [8, -6]]
  landmarks:
    - {id: L1, x: 8, y: 2.5}
    - {id: L2, x: 12, y: -2.5}
robot:
  wheel_diameter: 0.15
  encoder_pulses: 2048
  wheel_base: 0.5
  odometry_noise: {k_left: 1.0e-4, k_right: 1.0e-4}
  range_sensor: {sigma: 0.02, max_range: 30, period: 3.0}
  error_model: odometry
  fix: ekf
localization:
  tolerance: {across: 0.05}
  paths:
    - {id: constriction, control_points: [[0, 0], [10, 1], [20, 0]], speed: 1.0}
  map_matrix: {cell: 0.05, samples: 2000}
simulation: {mode: open, duration: 3600, arrival_rate: 0.01}
