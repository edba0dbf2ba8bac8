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
