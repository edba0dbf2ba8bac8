name: mixed-sensors
world: {width: 20, height: 20}
dt: 0.5
steps: 200
seed: 2
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  range: {base: 0.0001, per_meter: 0.05}
  bearing: {base: 0.0001, per_meter: 0.005}
robots: {count: 6, sensor: [range, bearing]}
targets:
  - {motion: waypoints, points: [[4, 4], [16, 4], [16, 16], [4, 16]], speed: 1.0, loop: true, process_noise: 0.01}
  - {motion: constant_velocity, position: [2, 10], velocity: [0.08, 0.02], process_noise: 0.01}
  - {motion: random_walk, position: [12, 12], process_noise: 0.02}
tracker: {team_size: 2}
