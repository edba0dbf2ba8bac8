# Targets whose paths cross (DESIGN.md §9): three pairs in straight lines meet at 30 s, at 28°,
# 28° and 14°, in clutter (p_D 0.95, one false detection per robot and step). The tracker models
# them as random walks (tracker.motion), so at a crossing two tracks see both targets' detections:
# GNN gives each detection to one track and may hand a track over to the other target (a switch,
# counted in summary.json); JPDA weighs both and mostly keeps them. Try --association jpda.
name: crossing
world: {width: 30, height: 30, detection_probability: 0.95, clutter_rate: 1}
dt: 0.5
steps: 120
seed: 4
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  range: {base: 0.0001, per_meter: 0.02}
  bearing: {base: 0.0001, per_meter: 0.004}
sensing: {max_range: 10}
measure: region
robots: {count: 6, sensor: range_bearing}  # placed uniformly at random with the seed
targets:   # 0.41 m/s; each known to about 0.3 m at the start
  - {motion: constant_velocity, position: [3, 10], velocity: [0.4, 0.1], process_noise: 0.0005, initial_covariance: 0.1}
  - {motion: constant_velocity, position: [3, 16], velocity: [0.4, -0.1], process_noise: 0.0005, initial_covariance: 0.1}
  - {motion: constant_velocity, position: [20, 2], velocity: [0.1, 0.4], process_noise: 0.0005, initial_covariance: 0.1}
  - {motion: constant_velocity, position: [26, 2], velocity: [-0.1, 0.4], process_noise: 0.0005, initial_covariance: 0.1}
  - {motion: constant_velocity, position: [3, 24], velocity: [0.4, -0.05], process_noise: 0.0005, initial_covariance: 0.1}
  - {motion: constant_velocity, position: [3, 21], velocity: [0.4, 0.05], process_noise: 0.0005, initial_covariance: 0.1}
tracker:
  team_size: 1
  association: gnn
  motion: random_walk      # the tracker does not know the velocities
  process_noise: 0.05      # m² per step: 0.22 m of spread for 0.2 m of motion
  confirm: [5, 7]
  miss_limit: 5
  birth_covariance: 0.02
  birth_process_noise: 0.05
outputs:
  snapshot_times: [0, 25, 30, 35]
  trail_seconds: 10
