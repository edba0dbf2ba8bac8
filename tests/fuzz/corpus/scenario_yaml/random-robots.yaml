robots: {count: 4, sensor: [range, bearing]}
targets:
  - {motion: circular, center: [10, 10], turn_rate: -0.4, position: [12, 10]}
  - {motion: random_walk, position: [3, 3]}
tracker: {team_size: 2, algorithm: random}
steps: 4
