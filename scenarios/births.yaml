# Targets that come and go (DESIGN.md §9): three targets from the start, four more born and two
# of them dying at fixed times, and Poisson births (one every 20 s on average, each living 30 s).
# Five robots measure range and bearing; three measure range only, so a target only they see is
# found where two of their range circles cross (both crossings start a track; the wrong one dies
# by M-of-N). summary.json gives each born target's time to its first confirmed track.
name: births
world:
  width: 30
  height: 30
  detection_probability: 0.9
  clutter_rate: 0.5
  births: {rate: 0.05, region: [[5, 5], [25, 25]], motion: random_walk, process_noise: 0.004, lifetime: 30}
dt: 0.5
steps: 240
seed: 5
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  range: {base: 0.0001, per_meter: 0.02}
  bearing: {base: 0.0001, per_meter: 0.004}
sensing: {max_range: 10}
measure: region
robots: {count: 8, sensor: [range_bearing, range_bearing, range, range_bearing, range_bearing, range, range_bearing, range]}
targets:
  - {motion: circular, center: [8, 8], turn_rate: 0.15, speed: 0.4, process_noise: 0.002, initial_covariance: 0.1}
  - {motion: circular, center: [22, 8], turn_rate: -0.15, speed: 0.4, process_noise: 0.002, initial_covariance: 0.1}
  - {motion: random_walk, position: [15, 22], process_noise: 0.004, initial_covariance: 0.1}
  - {motion: constant_velocity, position: [4, 15], velocity: [0.3, 0], process_noise: 0.002, birth: 10}
  - {motion: random_walk, position: [24, 24], process_noise: 0.004, birth: 25, death: 90}
  - {motion: circular, center: [15, 12], turn_rate: 0.2, speed: 0.4, process_noise: 0.002, birth: 40}
  - {motion: random_walk, position: [6, 26], process_noise: 0.004, birth: 60, death: 100}
tracker:
  team_size: 1
  association: gnn
  confirm: [4, 6]
  miss_limit: 5
  birth_covariance: 0.02
  birth_process_noise: 0.06
outputs:
  snapshot_times: [0, 30, 60, 100]
  trail_seconds: 15
