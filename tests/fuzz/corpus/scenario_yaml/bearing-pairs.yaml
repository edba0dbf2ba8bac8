name: bearing-pairs
world: {width: 20, height: 20}
dt: 0.5
steps: 200
seed: 3
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  bearing: {base: 0.0001, per_meter: 0.002}
robots: {count: 6, sensor: bearing}   # placed uniformly at random with the seed
targets:
  - {motion: circular, center: [10, 10], turn_rate: 0.15, speed: 1.2, phase: 0.0, process_noise: 0.01}
  - {motion: circular, center: [10, 10], turn_rate: -0.2, speed: 1.2, phase: 2.094, process_noise: 0.01}
  - {motion: circular, center: [10, 10], turn_rate: 0.3, speed: 1.2, phase: -2.094, process_noise: 0.01}
tracker: {team_size: 2}
