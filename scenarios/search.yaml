# Searching for what nobody has found yet (DESIGN.md §10): eight range-and-bearing robots whose
# sensors reach 6 m leave a base in the south-west corner of a 40 x 40 m world. Of its ten targets
# only three are known at t = 0 (confirmed tracks with their priors); five more are there from the
# start but undiscovered (birth: 0: to be found, not given) and two appear later. The search map
# (1 m cells, seven targets expected, spread uniformly, and two births a minute) holds where the
# undiscovered ones may be. The robots the assignment leaves idle search it, each taking the
# action that expects to detect the most along its next 8 steps on the map as discounted by the
# robots before it; so does a tracking robot whose share of its team's quality is below
# find_value (1 m² of covariance trace per expected detection) times that. Remove the `search`
# section for the planner's idle policy (each idle robot heads for the nearest track) and compare
# with `--trials 20` (docs/tracking.md, "Search").
name: search
world:
  width: 40
  height: 40
  detection_probability: 0.9
  p_edge: 0.6
  clutter_rate: 0.2
dt: 0.5
steps: 120
seed: 11
actions: {speeds: [0, 2.0], turn_rates: [0, 0.8, -0.8]}
sensor_noise:
  range: {base: 0.0001, per_meter: 0.02}
  bearing: {base: 0.0001, per_meter: 0.004}
sensing: {max_range: 6}
measure: region
search: {cell: 1.0, expected_targets: 7, birth_rate: 0.033, find_value: 1, horizon: 8}
robots:
  - {pose: [2, 2, 0.785], sensor: range_bearing}
  - {pose: [4, 2, 0.785], sensor: range_bearing}
  - {pose: [6, 2, 0.785], sensor: range_bearing}
  - {pose: [8, 2, 0.785], sensor: range_bearing}
  - {pose: [2, 4, 0.785], sensor: range_bearing}
  - {pose: [4, 4, 0.785], sensor: range_bearing}
  - {pose: [6, 4, 0.785], sensor: range_bearing}
  - {pose: [8, 4, 0.785], sensor: range_bearing}
targets:
  # Known at the start.
  - {motion: circular, center: [10, 10], turn_rate: 0.12, speed: 0.3, phase: 0.0, process_noise: 0.002}
  - {motion: circular, center: [20, 6], turn_rate: -0.12, speed: 0.3, phase: 1.0, process_noise: 0.002}
  - {motion: circular, center: [6, 20], turn_rate: 0.12, speed: 0.3, phase: 2.0, process_noise: 0.002}
  # There from the start, undiscovered.
  - {motion: random_walk, position: [33, 8], process_noise: 0.002, birth: 0}
  - {motion: random_walk, position: [30, 30], process_noise: 0.002, birth: 0}
  - {motion: random_walk, position: [9, 34], process_noise: 0.002, birth: 0}
  - {motion: random_walk, position: [21, 21], process_noise: 0.002, birth: 0}
  - {motion: random_walk, position: [36, 20], process_noise: 0.002, birth: 0}
  # Appearing later.
  - {motion: random_walk, position: [26, 36], process_noise: 0.002, birth: 10}
  - {motion: random_walk, position: [14, 27], process_noise: 0.002, birth: 20}
tracker:
  team_size: 1
  association: gnn
  confirm: [2, 3]
  miss_limit: 4
  birth_covariance: 0.02
  birth_process_noise: 0.03
outputs:
  snapshot_times: [0, 15, 30, 60]
  trail_seconds: 10
