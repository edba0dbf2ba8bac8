# The decentralized closed loop at a larger scale: 12 range-only robots plan in pairs for 6 targets
# in a 40 x 40 m world, each on its own beliefs (distributed-greedy). They hear each other within
# 16 m, which keeps the graph connected but far from complete; a measurement is relayed over at
# most 3 hops, and every delivery is lost with probability 0.1, so the robots' beliefs spread a
# little and their plans may claim one target twice.
name: decentralized
world: {width: 40, height: 40}
dt: 0.5
steps: 200
seed: 1
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  range: {base: 0.0001, per_meter: 0.1}
  bearing: {base: 0.0001, per_meter: 0.1}
robots:   # a 4 x 3 grid, 12 m apart
  - {pose: [2, 8, 0.785], sensor: range}
  - {pose: [14, 8, 1.571], sensor: range}
  - {pose: [26, 8, 1.571], sensor: range}
  - {pose: [38, 8, 2.356], sensor: range}
  - {pose: [2, 20, 0], sensor: range}
  - {pose: [14, 20, 0], sensor: range}
  - {pose: [26, 20, 3.142], sensor: range}
  - {pose: [38, 20, 3.142], sensor: range}
  - {pose: [2, 32, -0.785], sensor: range}
  - {pose: [14, 32, -1.571], sensor: range}
  - {pose: [26, 32, -1.571], sensor: range}
  - {pose: [38, 32, -2.356], sensor: range}
targets:
  - {motion: circular, center: [12, 12], turn_rate: 0.2, speed: 1.2, phase: 0.0, process_noise: 0.01}
  - {motion: circular, center: [28, 12], turn_rate: -0.2, speed: 1.2, phase: 1.571, process_noise: 0.01}
  - {motion: circular, center: [12, 28], turn_rate: 0.15, speed: 1.2, phase: 3.142, process_noise: 0.01}
  - {motion: circular, center: [28, 28], turn_rate: -0.15, speed: 1.2, phase: -1.571, process_noise: 0.01}
  - {motion: circular, center: [20, 20], turn_rate: 0.1, speed: 1.2, phase: 0.785, process_noise: 0.01}
  - {motion: waypoints, points: [[6, 20], [20, 6], [34, 20], [20, 34]], speed: 1.0, process_noise: 0.01}
tracker:
  metric: trace
  team_size: 2
  algorithm: distributed-greedy
communication: {comm_range: 16, drop_probability: 0.1, hops: 3, max_rounds: 100}
outputs:
  snapshot_times: [0, 30, 60, 90]
  trail_seconds: 10
