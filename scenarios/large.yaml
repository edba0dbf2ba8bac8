# The paper's largest case, closed loop: 50 range-only robots track 25 targets in pairs
# (N = 50, M = 25, team size 2) in a 60 x 60 m world. Targets circle about five centres,
# with turn rates and directions varying; robots start at random.
name: large
world: {width: 60, height: 60}
dt: 0.5
steps: 200
seed: 4
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  range: {base: 0.0001, per_meter: 0.1}
robots: {count: 50, sensor: range}
targets:
  - {motion: circular, center: [15, 15], turn_rate: 0.1, speed: 1.0, phase: 0.0, process_noise: 0.01}
  - {motion: circular, center: [45, 15], turn_rate: 0.1, speed: 1.0, phase: 0.754, process_noise: 0.01}
  - {motion: circular, center: [30, 30], turn_rate: 0.1, speed: 1.0, phase: 1.508, process_noise: 0.01}
  - {motion: circular, center: [15, 45], turn_rate: 0.1, speed: 1.0, phase: 2.262, process_noise: 0.01}
  - {motion: circular, center: [45, 45], turn_rate: 0.1, speed: 1.0, phase: 3.016, process_noise: 0.01}
  - {motion: circular, center: [15, 15], turn_rate: -0.15, speed: 1.0, phase: 3.77, process_noise: 0.01}
  - {motion: circular, center: [45, 15], turn_rate: -0.15, speed: 1.0, phase: 4.524, process_noise: 0.01}
  - {motion: circular, center: [30, 30], turn_rate: -0.15, speed: 1.0, phase: 5.278, process_noise: 0.01}
  - {motion: circular, center: [15, 45], turn_rate: -0.15, speed: 1.0, phase: 6.032, process_noise: 0.01}
  - {motion: circular, center: [45, 45], turn_rate: -0.15, speed: 1.0, phase: 6.786, process_noise: 0.01}
  - {motion: circular, center: [15, 15], turn_rate: 0.2, speed: 1.0, phase: 7.54, process_noise: 0.01}
  - {motion: circular, center: [45, 15], turn_rate: 0.2, speed: 1.0, phase: 8.294, process_noise: 0.01}
  - {motion: circular, center: [30, 30], turn_rate: 0.2, speed: 1.0, phase: 9.048, process_noise: 0.01}
  - {motion: circular, center: [15, 45], turn_rate: 0.2, speed: 1.0, phase: 9.802, process_noise: 0.01}
  - {motion: circular, center: [45, 45], turn_rate: 0.2, speed: 1.0, phase: 10.556, process_noise: 0.01}
  - {motion: circular, center: [15, 15], turn_rate: -0.3, speed: 1.0, phase: 11.31, process_noise: 0.01}
  - {motion: circular, center: [45, 15], turn_rate: -0.3, speed: 1.0, phase: 12.064, process_noise: 0.01}
  - {motion: circular, center: [30, 30], turn_rate: -0.3, speed: 1.0, phase: 12.818, process_noise: 0.01}
  - {motion: circular, center: [15, 45], turn_rate: -0.3, speed: 1.0, phase: 13.572, process_noise: 0.01}
  - {motion: circular, center: [45, 45], turn_rate: -0.3, speed: 1.0, phase: 14.326, process_noise: 0.01}
  - {motion: circular, center: [15, 15], turn_rate: 0.4, speed: 1.0, phase: 15.08, process_noise: 0.01}
  - {motion: circular, center: [45, 15], turn_rate: 0.4, speed: 1.0, phase: 15.834, process_noise: 0.01}
  - {motion: circular, center: [30, 30], turn_rate: 0.4, speed: 1.0, phase: 16.588, process_noise: 0.01}
  - {motion: circular, center: [15, 45], turn_rate: 0.4, speed: 1.0, phase: 17.342, process_noise: 0.01}
  - {motion: circular, center: [45, 45], turn_rate: 0.4, speed: 1.0, phase: 18.096, process_noise: 0.01}
tracker: {team_size: 2}
outputs: {snapshot_times: [0, 30, 60], trail_seconds: 10}
