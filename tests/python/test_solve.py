"""mrtt.solve: the CLI's results, every algorithm's invariants, threads and the GIL."""

import json
import threading
import time

import pytest

import mrtt


def without_seconds(result: dict) -> dict:
    return {key: value for key, value in result.items() if key != "seconds"}


@pytest.mark.parametrize("algorithm", ["greedy", "optimal", "exhaustive", "relaxed-hungarian", "lp-bound", "random"])
def test_to_dict_equals_the_cli_json(cli, tmp_path, algorithm):
    step = tmp_path / "step.json"
    cli("random-instance", "--robots", "7", "--targets", "3", "--team-size", "2", "--seed", "3", "-o", str(step))
    expected = json.loads(cli("solve", "--algorithm", algorithm, "--format", "json", str(step)))
    result = mrtt.solve(mrtt.Instance(step), algorithm)
    assert without_seconds(result.to_dict()) == without_seconds(expected)
    assert result.seconds > 0


def test_random_instance_equals_the_cli(cli):
    expected = json.loads(cli("random-instance", "--robots", "6", "--targets", "4", "--team-size", "1",
                              "--sensor", "mixed", "--seed", "9"))
    assert mrtt.random_instance(6, 4, 1, sensor="mixed", seed=9).to_dict() == expected


def test_result_attributes_match_to_dict():
    result = mrtt.solve(mrtt.random_instance(8, 4, 2, seed=1), "optimal")
    d = result.to_dict()
    assert result.algorithm == d["algorithm"] == "optimal"
    assert result.value == pytest.approx(sum(team.quality for team in result.teams))
    assert result.proven_optimal is True and result.relaxed is False
    assert [(t.target, t.robots, t.actions, t.quality) for t in result.teams] == [
        (a["target"], a["robots"], a["actions"], a["quality"]) for a in d["assignments"]]
    used = [robot for team in result.teams for robot in team.robots]
    assert len(used) == len(set(used)) == 8
    assert result.idle_robots == [] and result.uncovered_targets == []


def test_greedy_is_within_its_guarantee_of_the_optimum():
    for seed in range(1, 6):
        step = mrtt.random_instance(9, 3, 3, seed=seed)
        greedy, best = mrtt.solve(step).value, mrtt.solve(step, "optimal").value
        assert best / 4 <= greedy <= best + 1e-9
        assert mrtt.solve(step, "lp-bound").value >= best - 1e-9
        assert mrtt.solve(step, "relaxed-hungarian").relaxed


def test_greedy_has_no_proof_and_bounds_are_relaxed():
    step = mrtt.random_instance(6, 3, 2, seed=2)
    assert mrtt.solve(step).proven_optimal is None
    assert mrtt.solve(step).quality_table == "dense"  # no range limit: the dense table
    assert mrtt.solve(step, quality_table="sparse").quality_table == "sparse"
    assert mrtt.solve(step, quality_table="sparse").value == pytest.approx(mrtt.solve(step).value)
    with pytest.raises(ValueError, match="^quality_table: must be auto, dense or sparse"):
        mrtt.solve(step, quality_table="tight")
    assert mrtt.solve(step, "lp-bound").relaxed is True


def test_threads_do_not_change_the_result():
    step = mrtt.random_instance(12, 5, 2, seed=4)
    one, four = mrtt.solve(step, threads=1).to_dict(), mrtt.solve(step, threads=4).to_dict()
    assert without_seconds(one) == without_seconds(four)


def test_solve_accepts_what_instance_accepts(tmp_path):
    step = mrtt.random_instance(5, 2, 1, seed=5)
    path = tmp_path / "step.json"
    path.write_text(step.to_json())
    expected = without_seconds(mrtt.solve(step).to_dict())
    for source in (step.to_dict(), step.to_json(), str(path), path):
        assert without_seconds(mrtt.solve(source).to_dict()) == expected


def test_the_gil_is_released_while_solving():
    """While one thread is inside the C++ solver, another keeps running Python code."""
    step = mrtt.random_instance(20, 6, 4, seed=1)  # C(20, 4) teams × 6 targets × 9⁴ joint actions: ~0.3 s
    started = threading.Event()
    values = []

    def work():
        started.set()
        values.append(mrtt.solve(step).value)

    worker = threading.Thread(target=work)
    worker.start()
    started.wait()
    ticks = 0
    while worker.is_alive():  # holding the GIL, the solver would leave this loop no turn until it returns
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert ticks >= 20
    assert values == [mrtt.solve(step).value]


def test_two_threads_solve_concurrently():
    step = mrtt.random_instance(24, 8, 3, seed=1)
    values = []
    workers = [threading.Thread(target=lambda: values.append(mrtt.solve(step, "optimal").value)) for _ in range(2)]
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join(timeout=120)
    assert not any(worker.is_alive() for worker in workers)
    assert len(values) == 2 and values[0] == values[1]
