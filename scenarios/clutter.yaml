# Unlabelled detections with misses and false alarms (DESIGN.md §9): eight range-and-bearing robots
# whose sensors reach 10 m, each detecting every target in its region (measure: region) with
# probability 0.9 and reporting on average two false detections per step (clutter uniform in range
# and bearing). Eight targets circle in a 30 x 30 m world; the tracker (association gnn; try
# --association jpda or known) starts with them as confirmed tracks and must keep them apart from
# the clutter's tentative tracks. GOSPA (c = 2 m) per step is in steps.csv, the tracks in tracks.csv.
name: clutter
world: {width: 30, height: 30, detection_probability: 0.9, clutter_rate: 2}
dt: 0.5
steps: 200
seed: 7
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  range: {base: 0.0001, per_meter: 0.02}
  bearing: {base: 0.0001, per_meter: 0.004}
sensing: {max_range: 10}
measure: region
robots: {count: 8, sensor: range_bearing}  # placed uniformly at random with the seed
targets:   # 0.4 m/s on circles of radius 2.7 m, each known to about 0.3 m at the start (its prior)
  - {motion: circular, center: [6, 6], turn_rate: 0.15, speed: 0.4, phase: 0.0, process_noise: 0.002, initial_covariance: 0.1}
  - {motion: circular, center: [15, 5], turn_rate: -0.15, speed: 0.4, phase: 0.8, process_noise: 0.002, initial_covariance: 0.1}
  - {motion: circular, center: [24, 6], turn_rate: 0.15, speed: 0.4, phase: 1.6, process_noise: 0.002, initial_covariance: 0.1}
  - {motion: circular, center: [25, 15], turn_rate: -0.15, speed: 0.4, phase: 2.4, process_noise: 0.002, initial_covariance: 0.1}
  - {motion: circular, center: [24, 24], turn_rate: 0.15, speed: 0.4, phase: 3.2, process_noise: 0.002, initial_covariance: 0.1}
  - {motion: circular, center: [15, 25], turn_rate: -0.15, speed: 0.4, phase: 4.0, process_noise: 0.002, initial_covariance: 0.1}
  - {motion: circular, center: [6, 24], turn_rate: 0.15, speed: 0.4, phase: 4.8, process_noise: 0.002, initial_covariance: 0.1}
  - {motion: circular, center: [15, 15], turn_rate: 0.15, speed: 0.4, phase: 5.6, process_noise: 0.002, initial_covariance: 0.1}
tracker:
  team_size: 1
  association: gnn
  confirm: [6, 8]          # M of N steps with a hit: a clutter track is rarely hit six times in eight
  miss_limit: 5            # one robot with p_D 0.9 misses three steps running once in 1000
  birth_covariance: 0.02
  birth_process_noise: 0.06  # a found track moves as a random walk: 0.25 m per step for 0.2 m of motion
outputs:
  snapshot_times: [0, 30, 60, 100]
  trail_seconds: 15
