# partition.yaml's detections variant (DESIGN.md §6, §9): the same six robots, targets and
# scheduled partition (robots 0-2 and 3-5 cannot hear each other from t = 30 s to t = 60 s), but
# the robots report unlabelled detections, miss targets (p_D 0.9) and see clutter, and each robot
# runs its own tracker on the scans that reach it. During the partition each group tracks only
# its own scans, so the robots' confirmed tracks diverge (belief_gospa_mean / _max in steps.csv);
# once it heals every robot holds every scan again and the beliefs re-converge in position.
name: partition-clutter
world: {width: 20, height: 20, detection_probability: 0.9, clutter_rate: 1}
dt: 0.5
steps: 200
seed: 1
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  range: {base: 0.0001, per_meter: 0.02}
  bearing: {base: 0.0001, per_meter: 0.004}
sensing: {max_range: 12}
measure: region
robots:
  - {pose: [1, 1, 0.785], sensor: range_bearing}
  - {pose: [10, 1, 1.571], sensor: range_bearing}
  - {pose: [19, 1, 2.356], sensor: range_bearing}
  - {pose: [19, 19, -2.356], sensor: range_bearing}
  - {pose: [10, 19, -1.571], sensor: range_bearing}
  - {pose: [1, 19, -0.785], sensor: range_bearing}
targets:   # radius = speed / turn rate: 8, 6 and 4 m
  - {motion: circular, center: [10, 10], turn_rate: 0.15, speed: 1.2, phase: 0.0, process_noise: 0.01, initial_covariance: 0.1}
  - {motion: circular, center: [10, 10], turn_rate: 0.2, speed: 1.2, phase: 2.094, process_noise: 0.01, initial_covariance: 0.1}
  - {motion: circular, center: [10, 10], turn_rate: 0.3, speed: 1.2, phase: -2.094, process_noise: 0.01, initial_covariance: 0.1}
tracker:
  metric: trace
  team_size: 2
  algorithm: distributed-greedy
  association: gnn
  confirm: [4, 6]
  miss_limit: 5
  birth_covariance: 0.02
  birth_process_noise: 0.06
communication:
  comm_range: inf
  drop_probability: 0
  partitions: [{from_step: 60, to_step: 120, groups: [[0, 1, 2], [3, 4, 5]]}]
outputs:
  snapshot_times: [0, 45, 75]
  trail_seconds: 10
