"""mrtt.solve over a radio (communication=, Result.network) and mrtt.RobotPlanner with the caller's transport."""

import math
import random

import pytest

import mrtt


def step():
    return mrtt.random_instance(6, 3, 2, seed=5)


def test_gather_all_to_all_is_the_centralized_greedy_and_reports_the_network():
    greedy = mrtt.solve(step())
    assert greedy.network is None
    result = mrtt.solve(step(), "gather", communication={"comm_range": math.inf, "seed": 3})
    assert [(t.target, t.robots, t.actions) for t in result.teams] == [
        (t.target, t.robots, t.actions) for t in greedy.teams]
    assert result.value == greedy.value
    n = result.network
    assert n.diameter == 1
    assert n.deliveries == 5 * n.broadcasts  # every robot hears the five others
    assert n.bytes > 0 and n.rounds >= 1
    assert n.evaluations_max * 6 >= n.evaluations_total > 0
    assert n.duplicated_robots == n.undecided_robots == n.unmatched_robots == []
    assert result.to_dict()["network"]["bytes"] == n.bytes


# Issue 30, item 17: diameter was -1 for a disconnected graph where the result JSON says null.
def test_a_disconnected_graphs_diameter_is_none_as_in_the_json():
    result = mrtt.solve(step(), "gather", communication={"comm_range": 0.0})
    assert result.network.diameter is None
    assert result.to_dict()["network"]["diameter"] is None


def test_communication_none_takes_the_instances_own_object():
    source = step().to_dict()
    source["communication"] = {"drop_probability": 1.0}
    assert mrtt.solve(source, "gather").network.deliveries == 0
    assert mrtt.solve(source, "gather", communication={}).network.deliveries > 0  # the given dict wins


@pytest.mark.parametrize("fields, message", [
    ({"comm_range": -1}, "communication.comm_range: must be >= 0"),
    ({"drop_probability": 2}, "communication.drop_probability: must be in [0, 1]"),
    ({"hops": 0}, "communication.hops: must be >= 1"),
    ({"links": [[0, 7]]}, "communication.links[0][1]: no robot 7"),
    ({"range": 3}, "communication.range: unknown key"),
])
def test_bad_communication_names_the_field(fields, message):
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        mrtt.solve(step(), "gather", communication=fields)
    with pytest.raises(TypeError):
        mrtt.solve(step(), "gather", communication=[("hops", 1)])


def run_over_lists(planners, neighbours, max_rounds=500):
    """The caller's radio: every round, each broadcast reaches the sender's neighbours."""
    rounds = 0
    while not all(p.decided for p in planners) and rounds < max_rounds:
        rounds += 1
        air = [p.outbox() for p in planners]
        for sender, message in enumerate(air):
            if message is not None:
                assert isinstance(message, bytes)
                for listener in neighbours[sender]:
                    planners[listener].receive(message)
    return rounds


def test_robot_planners_over_python_lists_equal_the_simulated_radio():
    instance = step()
    robots = instance.to_dict()["robots"]
    everyone = {i: [k for k in range(6) if k != i] for i in range(6)}
    whole = [mrtt.RobotPlanner("gather", instance, i) for i in range(6)]
    views = []
    for i in range(6):
        view = instance.to_dict()
        view["robots"] = [robots[i]]
        views.append(mrtt.RobotPlanner("gather", view, i, num_robots=6))
    rounds = run_over_lists(whole, everyone)
    assert run_over_lists(views, everyone) == rounds
    simulated = mrtt.solve(instance, "gather")
    assert rounds == simulated.network.rounds
    teams = {(t.target, tuple(t.robots), tuple(t.actions)) for t in simulated.teams}
    for planners in (whole, views):
        decided = {(p.decision["target"], tuple(p.decision["team"]), tuple(p.decision["actions"]))
                   for p in planners if p.decision is not None}
        assert decided == teams
        assert sum(p.evaluations for p in planners) == simulated.network.evaluations_total


def test_robot_planners_told_of_a_lossy_transport_decide_what_the_lossless_ones_do():
    instance = step()
    everyone = {i: [k for k in range(6) if k != i] for i in range(6)}
    lossless = [mrtt.RobotPlanner("distributed-greedy", instance, i) for i in range(6)]
    run_over_lists(lossless, everyone)
    lossy = [mrtt.RobotPlanner("distributed-greedy", instance, i, drop_probability=0.5) for i in range(6)]
    draws = random.Random(32)
    rounds = 0
    while not all(p.decided for p in lossy) and rounds < 10_000:
        rounds += 1
        air = [p.outbox() for p in lossy]
        for sender, message in enumerate(air):
            for listener in everyone[sender]:
                if message is not None and draws.random() >= 0.5:  # half the deliveries are lost
                    lossy[listener].receive(message)
    assert [p.decision for p in lossy] == [p.decision for p in lossless]
    assert not any(p.timed_out for p in lossy)


def test_robot_planner_refuses_bad_input():
    with pytest.raises(ValueError, match="robot"):
        mrtt.RobotPlanner("gather", step(), 6)
    with pytest.raises(ValueError, match="num_robots"):
        mrtt.RobotPlanner("gather", step().to_dict(), 0, num_robots=6)  # the whole step is not one robot's view
    with pytest.raises(TypeError, match="dict"):
        mrtt.RobotPlanner("gather", step(), 0, num_robots=6)
    with pytest.raises(ValueError, match="algorithm"):
        mrtt.RobotPlanner("teleport", step(), 0)
    for drop in (1.5, math.nan):
        with pytest.raises(ValueError, match="drop_probability"):
            mrtt.RobotPlanner("gather", step(), 0, drop_probability=drop)
    planner = mrtt.RobotPlanner("gather", step(), 0)
    planner.outbox()
    with pytest.raises(ValueError, match="message"):
        planner.receive(b"\x01\x00")
    assert not planner.decided and planner.decision is None


@pytest.mark.parametrize("algorithm", ["gather", "distributed-greedy", "auction"])
def test_a_planner_past_max_rounds_decides_idle_and_says_so(algorithm):
    # Issue 30: past max_rounds a planner stayed undecided for ever, so this loop never ended.
    instance = mrtt.random_instance(5, 3, 2, seed=5)
    everyone = {i: [k for k in range(5) if k != i] for i in range(5)}
    planners = [mrtt.RobotPlanner(algorithm, instance, i, max_rounds=1) for i in range(5)]
    lone = mrtt.RobotPlanner(algorithm, instance, 0, max_rounds=1)  # hears nobody
    assert run_over_lists(planners, everyone) <= 2
    assert lone.outbox() is not None and not lone.decided and not lone.timed_out
    assert lone.outbox() is None
    assert lone.decided and lone.timed_out and lone.decision is None and lone.decided_round == 1
    for p in planners:
        assert p.decided and p.outbox() is None
        if p.timed_out:
            assert p.decision is None and p.decided_round == 1
