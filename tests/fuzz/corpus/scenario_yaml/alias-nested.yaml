# Aliases of aliases: 4 robots x 3 lists x 2 actions, each expanded from one anchor.
name: nested
world: {width: 10, height: 10}
steps: 2
actions: &set [&stop [0, 0], &go [1, 0], *go, *stop]
robots:
  - {pose: &p [2, 2, 0], actions: *set}
  - {pose: *p, actions: [*stop, *go]}
  - {pose: [8, 8, 0], actions: *set}
targets: [{motion: random_walk, position: [5, 5]}]
