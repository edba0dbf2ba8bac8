# Each list holds ten of the one before: 10^8 actions once expanded, from under 1 KB.
name: bomb
robots:
  - {pose: [0, 1, 0], actions: &a1 [[0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0]]}
  - {pose: [1, 1, 0], actions: &a2 [*a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1]}
  - {pose: [2, 1, 0], actions: &a3 [*a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2]}
  - {pose: [3, 1, 0], actions: &a4 [*a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3]}
  - {pose: [4, 1, 0], actions: &a5 [*a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4]}
  - {pose: [5, 1, 0], actions: &a6 [*a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5]}
  - {pose: [6, 1, 0], actions: &a7 [*a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6]}
  - {pose: [7, 1, 0], actions: &a8 [*a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7]}
targets: [{motion: random_walk, position: [5, 5]}]
