# The limited-sensing experiment with two spare robots and an attack: at t = 30 s, once the step's
# plan is made, the two robots whose loss costs that plan most fail for good (an adversary who
# knows the plan, docs/resilience.md). Greedy leaves the spares idle, so the attack takes a whole
# pair; run it with --algorithm resilient-greedy to plan with backups that survive it.
name: attack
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
  - {pose: [1, 10, 0], sensor: range}
  - {pose: [19, 10, 3.142], sensor: range}
targets:   # radius = speed / turn rate: 8, 6 and 4 m
  - {motion: circular, center: [10, 10], turn_rate: 0.15, speed: 1.2, phase: 0.0, process_noise: 0.01}
  - {motion: circular, center: [10, 10], turn_rate: 0.2, speed: 1.2, phase: 2.094, process_noise: 0.01}
  - {motion: circular, center: [10, 10], turn_rate: 0.3, speed: 1.2, phase: -2.094, process_noise: 0.01}
tracker:
  metric: trace
  team_size: 2
  algorithm: greedy
outputs:
  snapshot_times: [0, 30, 60]
  trail_seconds: 10
failures:
  - {adversarial: 2, step: 60}
