"""mrtt.robust_value, mrtt.greedy_attack and the resilient algorithms (DESIGN.md §8)."""

import json

import pytest

import mrtt


@pytest.mark.parametrize("algorithm", ["resilient-greedy", "backup-greedy", "robust-local-search", "robust-optimal"])
def test_the_robust_value_is_the_worst_recount_and_bounds_the_greedy_attack(algorithm):
    step = mrtt.random_instance(6, 2, 2, seed=5)
    plan = mrtt.solve(step, algorithm, attacks=2)
    assert len(plan.backups) == 2
    worst = mrtt.robust_value(step, plan, 2)
    assert len(worst.robots) == 2
    assert mrtt.robust_value(step, plan, 0).value == pytest.approx(plan.value, abs=1e-12)
    assert mrtt.robust_value(step, plan, 1).value >= worst.value >= mrtt.robust_value(step, plan, 3).value
    assert mrtt.greedy_attack(step, plan, 2).value >= worst.value - 1e-12
    assert plan.robustness.robust_value == worst.value
    assert plan.robustness.attack == worst.robots
    assert plan.robustness.attack_exact


def test_to_dict_equals_the_cli_json_with_attacks(cli, tmp_path):
    step = tmp_path / "step.json"
    cli("random-instance", "--robots", "8", "--targets", "3", "--team-size", "2", "--seed", "2", "-o", str(step))
    expected = json.loads(cli("solve", "--algorithm", "backup-greedy", "--attacks", "1", "--format", "json", str(step)))
    result = mrtt.solve(mrtt.Instance(step), "backup-greedy", attacks=1).to_dict()
    del expected["seconds"], result["seconds"]
    assert result == expected


def test_robust_optimal_beats_greedy_and_refuses_large_instances():
    step = mrtt.random_instance(6, 2, 2, seed=7)
    optimum = mrtt.solve(step, "robust-optimal", attacks=1).robustness.robust_value
    assert optimum >= mrtt.solve(step, attacks=1).robustness.robust_value - 1e-12
    with pytest.raises(mrtt.LimitExceeded) as refusal:
        mrtt.solve(step, "robust-optimal", attacks=1, max_evaluations=10)
    assert refusal.value.keyword == "max_evaluations"
    with pytest.raises(ValueError, match="attacks"):
        mrtt.solve(step, attacks=-1)


@pytest.mark.parametrize("bad", [float("nan"), -5, 0])
def test_every_count_limit_must_be_a_number_above_zero(bad):
    # Issue 30: max_combinations=nan switched the exhaustive guard off; -5 and 0 were accepted.
    step = mrtt.random_instance(6, 2, 2, seed=7)
    for keyword in ("max_combinations", "max_evaluations", "max_removal_sets"):
        with pytest.raises(ValueError, match=f"^{keyword}: must be a number > 0"):
            mrtt.solve(step, "exhaustive", attacks=1, **{keyword: bad})
    plan = mrtt.solve(step)
    with pytest.raises(ValueError, match="^max_combinations: must be a number > 0"):
        mrtt.robust_value(step, plan, 1, max_combinations=bad)
    with pytest.raises(ValueError, match="^max_combinations: must be a number > 0"):
        mrtt.compare(targets=[1], trials=1, algorithms=["greedy"], max_combinations=bad)


def test_the_resilient_algorithms_refuse_above_their_evaluations_and_the_attack_falls_back():
    # Issue 30: backup-greedy took 44 s on this step, and the exact attack of C(50, 5) sets was the default.
    step = mrtt.random_instance(100, 50, 1, seed=4)
    with pytest.raises(mrtt.LimitExceeded, match="^backup-greedy: about 1.06e[+]08 evaluations") as refusal:
        mrtt.solve(step, "backup-greedy", attacks=1)
    assert refusal.value.keyword == "max_evaluations"
    fifty = mrtt.random_instance(50, 50, 1, seed=4)
    assert not mrtt.solve(fifty, attacks=5).robustness.attack_exact
    assert mrtt.solve(fifty, attacks=5, max_removal_sets=1e7).robustness.attack_exact
