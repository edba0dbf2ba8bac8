"""mrtt.quality_table: documented shapes and dtypes, and the exact optimum it implies for n = 1."""

import itertools
import subprocess

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

import mrtt


@pytest.mark.parametrize("robots, targets, team_size", [(6, 4, 1), (7, 3, 2), (6, 2, 3), (3, 5, 1)])
def test_shapes_and_dtypes(robots, targets, team_size):
    table = mrtt.quality_table(mrtt.random_instance(robots, targets, team_size, seed=2))
    teams = len(list(itertools.combinations(range(robots), team_size)))
    assert (table.num_robots, table.num_targets, table.team_size, table.num_teams) == (robots, targets, team_size, teams)
    assert table.teams.shape == (teams, team_size) and table.teams.dtype == np.int32
    assert table.actions.shape == (teams, targets, team_size) and table.actions.dtype == np.int32
    assert table.w.shape == (teams, targets) and table.w.dtype == np.float64
    assert all(a.flags.c_contiguous and not a.flags.writeable for a in (table.teams, table.actions, table.w))


def test_teams_are_every_combination_in_lexicographic_order():
    table = mrtt.quality_table(mrtt.random_instance(6, 2, 3, seed=1))
    assert table.teams.tolist() == [list(team) for team in itertools.combinations(range(6), 3)]


def test_actions_index_the_action_set_and_qualities_are_gains():
    table = mrtt.quality_table(mrtt.random_instance(5, 3, 2, seed=3))
    assert table.actions.min() >= 0 and table.actions.max() < 9  # the paper's 9 actions
    assert np.all(np.isfinite(table.w)) and np.all(table.w >= 0)  # an update never grows the trace


def test_arrays_outlive_the_table():
    w = mrtt.quality_table(mrtt.random_instance(4, 3, 1, seed=1)).w
    assert w.base is not None and w.shape == (4, 3) and np.all(np.isfinite(w))
    with pytest.raises(ValueError):
        w[0, 0] = 1.0


@pytest.mark.parametrize("seed", range(1, 9))
@pytest.mark.parametrize("robots, targets", [(8, 8), (10, 6), (5, 9)])
def test_optimal_for_single_robots_is_scipys_linear_sum_assignment(seed, robots, targets):
    step = mrtt.random_instance(robots, targets, 1, seed=seed)
    w = mrtt.quality_table(step).w
    rows, cols = linear_sum_assignment(w, maximize=True)
    result = mrtt.solve(step, "optimal")
    assert result.value == pytest.approx(w[rows, cols].sum(), rel=1e-12)
    # The assignment itself attains that value on the same table.
    assert sum(w[t.robots[0], t.target] for t in result.teams) == pytest.approx(result.value, rel=1e-12)


def test_best_actions_are_what_solve_reports():
    step = mrtt.random_instance(7, 3, 2, seed=6)
    table = mrtt.quality_table(step)
    index = {tuple(team): t for t, team in enumerate(table.teams.tolist())}
    for team in mrtt.solve(step).teams:
        t = index[tuple(team.robots)]
        assert table.actions[t, team.target].tolist() == team.actions
        assert table.w[t, team.target] == team.quality


def test_threads_build_the_same_table():
    step = mrtt.random_instance(9, 4, 2, seed=8)
    one, three = mrtt.quality_table(step), mrtt.quality_table(step, threads=3)
    assert np.array_equal(one.w, three.w) and np.array_equal(one.actions, three.actions)


def test_an_over_limit_table_names_the_keyword_where_the_cli_names_the_flag(tmp_path, cli_path):
    """One refusal, worded by each front end: max_memory= in Python, --max-memory in the CLI."""
    step = mrtt.random_instance(40, 10, 3, seed=1)
    with pytest.raises(mrtt.LimitExceeded) as refusal:
        mrtt.quality_table(step, max_memory="1M")
    message = str(refusal.value)
    assert "needs 2 MiB, above the limit of 1 MiB" in message
    assert "max_memory=" in message and "--" not in message
    assert isinstance(refusal.value, ValueError)
    assert (refusal.value.keyword, refusal.value.limit) == ("max_memory", 1024.0 ** 2)
    assert refusal.value.needed > refusal.value.limit
    with pytest.raises(mrtt.LimitExceeded, match="max_memory="):
        mrtt.solve(step, max_memory=1024 ** 2)
    assert mrtt.quality_table(step, max_memory="8M").num_teams == 9880

    path = tmp_path / "step.json"
    path.write_text(step.to_json())
    completed = subprocess.run([cli_path, "solve", "--max-memory", "1M", str(path)], capture_output=True, text=True)
    assert completed.returncode == 3
    assert "needs 2 MiB, above the limit of 1 MiB" in completed.stderr
    assert "--max-memory" in completed.stderr and "max_memory=" not in completed.stderr


@pytest.mark.parametrize("bad", [0, -5, "lots"])
def test_max_memory_must_be_a_size(bad):
    with pytest.raises(ValueError, match="^max_memory: "):
        mrtt.quality_table(mrtt.random_instance(3, 2, 1), max_memory=bad)
