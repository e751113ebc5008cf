# Paper Fig. 6: two markers not far enough from each other. Seen from most of the path the
# two lines of sight are nearly parallel, so the circles cut at a shallow angle and the fix is
# long and thin (GDOP = sqrt(2)/|sin(angle)|): the error across the course stays large.
name: paper-markers-close
seed: 6
network:
  nodes:
    - {id: S, x: 0, y: 0, kind: dock}
    - {id: E, x: 20, y: 0, kind: dock}
  edges:
    - {from: S, to: E, width: 1.0}
  landmarks:
    - {id: L1, x: 9.5, y: 6}
    - {id: L2, x: 10.5, y: 6}
robot:
  range_sensor: {sigma: 0.02, max_range: 30, period: 1.0}
localization:
  tolerance: {across: 0.05}
  paths:
    - {id: markers-close, control_points: [[0, 0], [20, 0]], speed: 1.0}
  map_matrix: {cell: 0.05, samples: 1000}
simulation: {mode: open, duration: 3600, arrival_rate: 0.01}
