name: small
world: {width: 10, height: 8}
dt: 0.25
steps: 5
seed: 3
actions: [[0, 0], [1, 0.5], [1, -0.5]]
sensor_noise: {range: {base: 0.001, per_meter: 0.05}, bearing: {per_meter: 0.01}}
robots:
  - {pose: [1, 1, 0], sensor: bearing}
  - {pose: [9, 1, 3.1], sensor: range, actions: [[0, 0], [0.5, 0]]}
  - {pose: [5, 7, -1.5]}
targets:
  - {motion: waypoints, points: [[2, 2], [8, 2], [8, 6]], speed: 0.8, loop: false, initial_error: [0.5, -0.5]}
  - {motion: constant_velocity, position: [5, 4], velocity: [0.1, 0], process_noise: [[0.01, 0], [0, 0.02]], initial_covariance: 2}
tracker: {metric: logdet, team_size: 1, algorithm: optimal, motion: random_walk, process_noise: 0.05}
failures: [{robot: 2, step: 2, recover: 4}]
outputs: {snapshot_times: [0, 1], trail_seconds: 0.5}
