# An alias inside its own anchor: a list that holds itself.
name: self
robots: &r [{pose: [1, 1, 0], actions: *r}]
targets: [{motion: random_walk, position: [5, 5]}]
