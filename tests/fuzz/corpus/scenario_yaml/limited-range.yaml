# Sensors that see only so far (DESIGN.md §7): eight range-and-bearing robots whose sensors reach
# 6 m, one robot per target (team size 1), eight targets circling or driving about points 13 m
# apart in a 40 x 40 m world. At the start most targets are out of every robot's reach: a robot
# with no target in reach that needs it heads for the nearest target no team covers, and once a
# target is in range its robot must keep it there.
name: limited-range
world: {width: 40, height: 40}
dt: 0.5
steps: 300
seed: 5
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  range: {base: 0.0001, per_meter: 0.05}
  bearing: {base: 0.0001, per_meter: 0.01}
sensing: {max_range: 6}                    # every robot's; a robot may also give its own
robots: {count: 8, sensor: range_bearing}  # placed uniformly at random with the seed
targets:   # 0.5 m/s on circles of radius 3.3 m; the last drives slowly across the middle
  - {motion: circular, center: [7, 7], turn_rate: 0.15, speed: 0.5, phase: 0.0, process_noise: 0.002}
  - {motion: circular, center: [20, 6], turn_rate: -0.15, speed: 0.5, phase: 0.8, process_noise: 0.002}
  - {motion: circular, center: [33, 7], turn_rate: 0.15, speed: 0.5, phase: 1.6, process_noise: 0.002}
  - {motion: circular, center: [34, 20], turn_rate: -0.15, speed: 0.5, phase: 2.4, process_noise: 0.002}
  - {motion: circular, center: [33, 33], turn_rate: 0.15, speed: 0.5, phase: 3.2, process_noise: 0.002}
  - {motion: circular, center: [20, 34], turn_rate: -0.15, speed: 0.5, phase: 4.0, process_noise: 0.002}
  - {motion: circular, center: [7, 33], turn_rate: 0.15, speed: 0.5, phase: 4.8, process_noise: 0.002}
  - {motion: waypoints, points: [[6, 20], [20, 20]], speed: 0.3, loop: false, process_noise: 0.002}
tracker: {team_size: 1}
outputs:
  snapshot_times: [0, 50, 100, 150]
  trail_seconds: 15
