name: aliases
world: {width: 10, height: 10}
steps: 4
robots:
  - {pose: [1, 1, 0], sensor: range, actions: &slow [[0, 0], [0.5, 0.2], [0.5, -0.2]]}
  - {pose: [9, 1, 3.1], sensor: bearing, actions: *slow}
  - {pose: [5, 9, -1.5], actions: *slow}
targets:
  - &walker {motion: random_walk, position: &spot [3, 3], process_noise: 0.01}
  - {motion: constant_velocity, position: *spot, velocity: [0.1, 0]}
  - *walker
tracker: {team_size: 1}
