name: paper-sufficient
world: {width: 20, height: 20}
dt: 0.5
steps: 200
seed: 1
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  range: {base: 0.0001, per_meter: 0.1}     # m², grows linearly with distance
  bearing: {base: 0.0001, per_meter: 0.1}   # rad²
robots:
  - {pose: [1, 1, 0.785], sensor: range_bearing}
  - {pose: [19, 1, 2.356], sensor: range_bearing}
  - {pose: [19, 19, -2.356], sensor: range_bearing}
  - {pose: [1, 19, -0.785], sensor: range_bearing}
targets:   # radius = speed / turn rate: 8, 6, 4 and 2 m
  - {motion: circular, center: [10, 10], turn_rate: 0.15, speed: 1.2, phase: 0.0, process_noise: 0.01}
  - {motion: circular, center: [10, 10], turn_rate: 0.2, speed: 1.2, phase: 1.571, process_noise: 0.01}
  - {motion: circular, center: [10, 10], turn_rate: 0.3, speed: 1.2, phase: 3.142, process_noise: 0.01}
  - {motion: circular, center: [10, 10], turn_rate: 0.6, speed: 1.2, phase: -1.571, process_noise: 0.01}
tracker:
  metric: trace
  team_size: 1
  algorithm: greedy
outputs:
  snapshot_times: [0, 30, 60]   # seconds
  trail_seconds: 10
