# Cameras: bearing-only robots that see 12 m within a 70° field of view about their heading, in
# pairs (team size 2). A pair triangulates its target, so both members must keep it in view:
# they turn to face it as they follow it, and a robot with no target in view that needs it turns
# and drives towards the nearest target no team covers.
name: cameras
world: {width: 30, height: 30}
dt: 0.5
steps: 300
seed: 6
actions: {speeds: [0, 1.5, -1.5], turn_rates: [0, 0.7, -0.7]}
sensor_noise:
  bearing: {base: 0.0001, per_meter: 0.002}
sensing: {max_range: 12, fov: 1.2217}   # 70° = 1.2217 rad
robots: {count: 8, sensor: bearing}     # placed uniformly at random with the seed
targets:
  - {motion: circular, center: [10, 10], turn_rate: 0.12, speed: 0.6, phase: 0.0, process_noise: 0.002}
  - {motion: circular, center: [20, 20], turn_rate: -0.1, speed: 0.6, phase: 2.0, process_noise: 0.002}
  - {motion: waypoints, points: [[5, 25], [25, 25], [25, 5]], speed: 0.5, loop: false, process_noise: 0.002}
  - {motion: constant_velocity, position: [22, 4], velocity: [-0.1, 0.08], process_noise: 0.002}
tracker: {team_size: 2}
outputs:
  snapshot_times: [0, 50, 100, 150]
  trail_seconds: 15
