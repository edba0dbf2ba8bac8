"""Three robots plan for themselves: each runs an mrtt.RobotPlanner, and Python lists are the radio.

Every planner sees only its own view of the step (its pose, sensor and actions, and the targets'
estimates). Each round, every robot broadcasts the bytes its outbox gives, and the robots within
radio range (here a chain: 0 - 1 - 2) receive them. On a connected, lossless chain gather (and
distributed-greedy) decide exactly what the centralized greedy does.
"""

import mrtt

ALGORITHM = "gather"  # or "distributed-greedy", "auction": the same loop runs them

step = mrtt.random_instance(3, 2, 1, seed=11)  # 3 robots, 2 targets, one robot per target
robots = step.to_dict()["robots"]
neighbours = {0: [1], 1: [0, 2], 2: [1]}  # who hears whom

planners = []
for robot in range(3):
    # What robot knows before any message: itself as the only robot, every target, the settings.
    view = step.to_dict()
    view["robots"] = [robots[robot]]
    planners.append(mrtt.RobotPlanner(ALGORITHM, view, robot, num_robots=3))

sent = 0
rounds = 0
while not all(p.decided for p in planners) and rounds < 200:
    rounds += 1
    air = [p.outbox() for p in planners]  # the messages on the air this round (None: silent)
    for robot, message in enumerate(air):
        if message is None:
            continue
        sent += len(message)
        for listener in neighbours[robot]:
            planners[listener].receive(message)

for p in planners:
    d = p.decision
    print(f"robot {p.robot}: " + ("idle" if d is None else f"target {d['target']}, action {d['actions'][0]}"))
print(f"{rounds} rounds, {sent} bytes broadcast")

central = mrtt.solve(step)
decided = sorted((p.decision["target"], p.robot, p.decision["actions"][0]) for p in planners if p.decision)
expected = sorted((t.target, t.robots[0], t.actions[0]) for t in central.teams)
assert decided == expected, (decided, expected)
print("the same teams and actions as the centralized greedy")
