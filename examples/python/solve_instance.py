"""Solve one planning step: pairs of range-only robots for four targets, greedy and exact."""

import mrtt

step = mrtt.random_instance(10, 4, 2, seed=7)
plan = mrtt.solve(step)  # the paper's greedy Algorithm 2
best = mrtt.solve(step, "optimal", threads=2)  # the exact MILP optimum

actions = step.to_dict()["actions"]
for team in plan.teams:
    moves = ", ".join(f"robot {r} [v {actions[a][0]}, w {actions[a][1]}]" for r, a in zip(team.robots, team.actions))
    print(f"target {team.target}: {moves}  quality {team.quality:.4f}")
print(f"greedy {plan.value:.4f}, optimal {best.value:.4f} (proven: {best.proven_optimal}), "
      f"ratio {plan.value / best.value:.4f}")

# The paper's guarantee for pairs: greedy is within a factor 1/3 of the optimum.
assert best.value / 3 <= plan.value <= best.value + 1e-9
