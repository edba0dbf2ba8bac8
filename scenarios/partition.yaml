# The limited-sensing experiment decentralized, with a scheduled partition: every robot tracks on
# its own beliefs and plans for itself (distributed-greedy), all robots hear each other, but from
# t = 30 s to t = 60 s the radio splits the team into robots 0-2 and robots 3-5. Each group then
# fuses only its own measurements and plans without the other (both may claim one target), so
# the beliefs diverge; once the partition heals the measurements flow again and they re-converge.
name: partition
world: {width: 20, height: 20}
dt: 0.5
steps: 200
seed: 1
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  range: {base: 0.0001, per_meter: 0.1}
  bearing: {base: 0.0001, per_meter: 0.1}
robots:
  - {pose: [1, 1, 0.785], sensor: range}
  - {pose: [10, 1, 1.571], sensor: range}
  - {pose: [19, 1, 2.356], sensor: range}
  - {pose: [19, 19, -2.356], sensor: range}
  - {pose: [10, 19, -1.571], sensor: range}
  - {pose: [1, 19, -0.785], sensor: range}
targets:   # radius = speed / turn rate: 8, 6 and 4 m
  - {motion: circular, center: [10, 10], turn_rate: 0.15, speed: 1.2, phase: 0.0, process_noise: 0.01}
  - {motion: circular, center: [10, 10], turn_rate: 0.2, speed: 1.2, phase: 2.094, process_noise: 0.01}
  - {motion: circular, center: [10, 10], turn_rate: 0.3, speed: 1.2, phase: -2.094, process_noise: 0.01}
tracker:
  metric: trace
  team_size: 2
  algorithm: distributed-greedy
communication:
  comm_range: inf
  drop_probability: 0
  partitions: [{from_step: 60, to_step: 120, groups: [[0, 1, 2], [3, 4, 5]]}]
outputs:
  snapshot_times: [0, 45, 75]
  trail_seconds: 10
