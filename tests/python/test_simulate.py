"""mrtt.simulate: sources, documented arrays, determinism, overrides and the CLI's files."""

import json

import numpy as np
import pytest

import mrtt

SMALL = """
name: small
steps: 12
seed: 3
robots:
  - {pose: [2, 2, 0], sensor: range_bearing}
  - {pose: [8, 2, 1.5], sensor: range_bearing}
  - {pose: [5, 9, -1.5], sensor: range_bearing}
targets:
  - {motion: random_walk, position: [4, 5], process_noise: 0.02}
  - {motion: constant_velocity, position: [6, 4], velocity: [0.2, 0]}
"""


@pytest.fixture(scope="module")
def limited():
    return mrtt.simulate("paper-limited", steps=20)


def test_arrays_have_the_documented_shapes_and_dtypes(limited):
    s, n, m = limited.steps + 1, len(limited.scenario["robots"]), len(limited.scenario["targets"])
    expected = {
        "time": ((s,), np.float64), "truth": ((s, m, 2), np.float64), "estimate": ((s, m, 2), np.float64),
        "covariance": ((s, m, 2, 2), np.float64), "poses": ((s, n, 3), np.float64), "status": ((s, n), np.int8),
        "action": ((s, n), np.int32), "target": ((s, n), np.int32), "planned_value": ((s,), np.float64),
        "planning_seconds": ((s,), np.float64),
    }
    for name, (shape, dtype) in expected.items():
        array = getattr(limited, name)
        assert (array.shape, array.dtype) == (shape, dtype), name
    assert limited.steps == 20 and (n, m) == (6, 3)


def test_records_are_consistent(limited):
    dt = limited.scenario["dt"]
    assert np.allclose(limited.time, dt * np.arange(limited.steps + 1))
    cov = limited.covariance
    assert np.allclose(cov, cov.transpose(0, 1, 3, 2)) and np.all(np.linalg.eigvalsh(cov) > 0)
    # Step 0 is the initial state: no plan, nobody in a team.
    assert np.all(limited.target[0] == -1) and limited.planned_value[0] == 0
    # Afterwards every target gets a pair of robots (6 robots, 3 targets, team size 2).
    for k in range(1, limited.steps + 1):
        assert np.all(limited.status[k] == mrtt.RobotStatus.ASSIGNED)
        assert sorted(np.bincount(limited.target[k], minlength=3).tolist()) == [2, 2, 2]
    # Tracking shrinks the covariance from its initial size.
    trace = np.trace(cov, axis1=2, axis2=3).mean(axis=1)
    assert trace[-1] < trace[0]
    summary = limited.summary
    assert summary["final_covariance_trace"] == pytest.approx(trace[-1])
    assert summary["mean_covariance_trace"] == pytest.approx(trace[1:].mean())
    error = np.linalg.norm(limited.estimate - limited.truth, axis=2).mean(axis=1)
    assert summary["final_estimation_error"] == pytest.approx(error[-1])


def test_same_seed_same_run_and_another_seed_another():
    a, b = mrtt.simulate(SMALL), mrtt.simulate(SMALL, threads=2)
    for name in ("truth", "estimate", "covariance", "poses", "status", "action", "target", "planned_value"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    c = mrtt.simulate(SMALL, seed=4)
    assert not np.array_equal(a.truth, c.truth)


def test_every_source_gives_the_same_run(tmp_path):
    path = tmp_path / "small.yaml"
    path.write_text(SMALL)
    expected = mrtt.simulate(SMALL).estimate
    as_dict = mrtt.simulate(SMALL).scenario  # resolved: every default explicit
    for source in (str(path), path, as_dict):
        assert np.array_equal(mrtt.simulate(source).estimate, expected)


def test_overrides(limited):
    run = mrtt.simulate("paper-limited", steps=3, algorithm="optimal", seed=7)
    assert run.steps == 3 and run.truth.shape[0] == 4
    assert run.scenario["tracker"]["algorithm"] == "optimal" and run.scenario["seed"] == 7


def test_failed_robots_are_reported():
    run = mrtt.simulate("failures")
    failed = run.status == mrtt.RobotStatus.FAILED
    assert failed.any()
    assert np.all(run.action[failed] == -1) and np.all(run.target[failed] == -1)
    # A failed robot does not move.
    k, i = np.argwhere(failed[1:])[0] + (1, 0)
    assert np.array_equal(run.poses[k, i], run.poses[k - 1, i])


def test_bad_scenarios_raise_value_errors_naming_the_field():
    with pytest.raises(ValueError, match="no such file, and not a shipped scenario"):
        mrtt.simulate("paper-unlimited")
    with pytest.raises(ValueError, match=r"^<string>:\d+: .*steps"):
        mrtt.simulate(SMALL.replace("steps: 12", "steps: twelve"))
    with pytest.raises(ValueError, match="algorithm"):
        mrtt.simulate("paper-limited", algorithm="lp-bound")
    with pytest.raises(TypeError):
        mrtt.simulate(3.5)


def test_a_non_finite_number_in_a_scenario_dict_names_its_field():
    scenario = mrtt.simulate(SMALL, steps=0).scenario
    scenario["targets"][1]["position"] = [1.0, float("nan")]
    with pytest.raises(ValueError, match=r"^targets\[1\]\.position\[1\]: not a finite number$"):
        mrtt.simulate(scenario)


def test_a_file_named_like_a_shipped_scenario_wins(tmp_path, monkeypatch):
    (tmp_path / "failures").write_text("name: mine\nrobots: {count: 2}\ntargets: [{motion: random_walk, position: [5, 5]}]\n")
    monkeypatch.chdir(tmp_path)
    assert mrtt.simulate("failures", steps=1).scenario["name"] == "mine"
    assert mrtt.simulate("paper-limited", steps=1).scenario["name"] == "paper-limited"


def test_save_writes_the_cli_files(tmp_path, limited):
    files = limited.save(tmp_path / "run")
    assert sorted(f.name for f in files) == sorted(
        ["steps.csv", "robots.csv", "summary.json", "snapshots.svg", "tracking.svg", "replay.html"])
    written = json.loads((tmp_path / "run" / "summary.json").read_text())
    for name in ("mean_covariance_trace", "final_covariance_trace", "mean_estimation_error", "final_estimation_error"):
        assert written[name] == pytest.approx(limited.summary[name], rel=1e-12)
    with pytest.raises(FileExistsError, match=r"force=True"):
        limited.save(tmp_path / "run")
    limited.save(tmp_path / "run", force=True)


def test_the_decentralized_loop_gives_every_robots_own_beliefs():
    run = mrtt.simulate("partition", steps=140)
    s, n, m = run.steps + 1, 6, 3
    expected = {"beliefs": ((s, n, m, 2), np.float64), "belief_covariances": ((s, n, m, 2, 2), np.float64),
                "spread": ((s, m), np.float64), "rounds": ((s,), np.int64), "bytes": ((s,), np.int64)}
    for name, (shape, dtype) in expected.items():
        array = getattr(run, name)
        assert (array.shape, array.dtype) == (shape, dtype), name
    # The spread is the widest pair of robots' estimates, and the records show robot 0's.
    pairs = np.linalg.norm(run.beliefs[:, :, None] - run.beliefs[:, None, :], axis=4).max(axis=(1, 2))
    assert np.allclose(run.spread, pairs)
    assert np.array_equal(run.estimate, run.beliefs[:, 0])
    assert np.all(run.spread[1:60] == 0) and run.spread[60:120].max() > 0.2  # partitioned at steps 60..119
    assert run.summary["max_spread"] == pytest.approx(run.spread[1:].max())
    assert np.all(run.rounds[1:] > 0) and np.all(run.bytes[1:] > 0) and run.rounds[0] == 0
    assert run.summary["mean_rounds"] == pytest.approx(run.rounds[1:].mean())


def test_without_a_radio_every_robot_holds_the_teams_estimate(limited):
    assert np.array_equal(limited.beliefs, np.repeat(limited.estimate[:, None], 6, axis=1))
    assert np.all(limited.spread == 0) and np.all(limited.rounds == 0)


# Issue 30, item 17: a dict scenario refused math.inf, which YAML's inf and JSON's null mean, and
# prefixed its errors with "<dict>:1:", the line of the JSON it went through.
def test_a_scenario_dict_takes_inf_for_an_unlimited_range_and_its_errors_name_the_field():
    scenario = mrtt.simulate(SMALL, steps=0).scenario
    scenario["sensing"] = {"max_range": float("inf")}
    scenario["robots"][0]["max_range"] = float("inf")
    unlimited = mrtt.simulate(scenario, steps=3)
    assert np.array_equal(unlimited.estimate, mrtt.simulate(SMALL, steps=3).estimate)
    scenario["robots"][0]["max_range"] = -1
    with pytest.raises(ValueError, match=r"^robots\[0\]\.max_range: must be > 0, got -1"):
        mrtt.simulate(scenario)


def test_yaml_aliases_are_refused_by_max_memory_before_they_are_expanded():
    # Issue 30: one action list shared by 300 robots through an alias is measured expanded.
    actions = ", ".join(["[0.5, 0]"] * 300)
    robots = [f"  - {{pose: [1, 1, 0], actions: &A [{actions}]}}"] + ["  - {pose: [1, 1, 0], actions: *A}"] * 299
    text = "targets: [{motion: random_walk, position: [5, 5]}]\nrobots:\n" + "\n".join(robots) + "\n"
    with pytest.raises(mrtt.LimitExceeded, match="YAML aliases expanded.*raise the limit with max_memory=$") as refusal:
        mrtt.simulate(text, steps=0, max_memory="16M")
    assert refusal.value.keyword == "max_memory"
    assert mrtt.simulate(text, steps=0, max_memory="1G").steps == 0
    with pytest.raises(mrtt.LimitExceeded, match="above the limit of 100 B for an input file") as refusal:
        mrtt.simulate(SMALL, max_input_size=100)
    assert refusal.value.keyword == "max_input_size"


def test_max_evaluations_is_the_resilient_algorithms_limit_per_step():
    with pytest.raises(mrtt.LimitExceeded, match="above the limit of 1") as refusal:
        mrtt.simulate(SMALL, steps=2, algorithm="robust-optimal", max_evaluations=1)
    assert refusal.value.keyword == "max_evaluations"
    assert mrtt.simulate(SMALL, steps=2, algorithm="robust-optimal").steps == 2


PLACED = """
name: placed
steps: 10
robots: {count: 3, sensor: [range_bearing, range]}
targets:
  - {motion: circular, center: [10, 10], turn_rate: 0.2, speed: 1.0}
  - {motion: random_walk, position: [5, 5]}
"""


def test_simulate_trials_rows_are_single_runs_with_their_seeds():
    rows = mrtt.simulate_trials(PLACED, trials=3, algorithms=["greedy", "random"], seed=4, threads=2)
    assert [(r["trial"], r["seed"], r["algorithm"]) for r in rows] == [
        (t, 4 + t, a) for t in range(3) for a in ("greedy", "random")
    ]
    for row in rows:  # the oracle: one simulate() per seed and algorithm, its robots placed with that seed
        summary = mrtt.simulate(PLACED, seed=row["seed"], algorithm=row["algorithm"]).summary
        for key in ("mean_covariance_trace", "final_covariance_trace", "mean_estimation_error", "final_estimation_error"):
            assert row[key] == summary[key], key
    # A dict of the scenario, one thread and a shard: the same rows.
    as_dict = mrtt.simulate(PLACED, steps=0).scenario
    del as_dict["robots"]
    as_dict["robots"] = {"count": 3, "sensor": ["range_bearing", "range"]}
    as_dict["steps"] = 10
    assert mrtt.simulate_trials(as_dict, trials=3, algorithms=["greedy", "random"], seed=4, shard=(1, 2)) == rows[2:4]
    assert mrtt.simulate_trials(PLACED, trials=1)[0]["algorithm"] == "greedy"  # the scenario's own


def test_simulate_trials_refusals_name_the_keyword():
    for trials in (0, 100001):
        with pytest.raises(ValueError, match="^trials: must be between 1 and 100000"):
            mrtt.simulate_trials(PLACED, trials=trials)
    with pytest.raises(ValueError, match="^shard: "):
        mrtt.simulate_trials(PLACED, trials=2, shard=(2, 2))
    with pytest.raises(ValueError, match="^algorithms: unknown algorithm"):
        mrtt.simulate_trials(PLACED, trials=2, algorithms=["greedy", "magic"])
    with pytest.raises(ValueError, match="tracker.algorithm: lp-bound is an upper bound"):
        mrtt.simulate_trials(PLACED, trials=2, algorithms=["lp-bound"])
    with pytest.raises(ValueError, match="settings"):
        mrtt.simulate_trials(PLACED, trials=2, algorithms=["greedy", "greedy"])


def test_association_tracks_detections_and_its_summary_has_gospa(tmp_path):
    # clutter: the tracker of detections; its summary's GOSPA is summary.json's, and known mode
    # scores each target's estimate, which a direct GOSPA of the arrays reproduces.
    run = mrtt.simulate("clutter", steps=15, association="jpda")
    assert run.scenario["tracker"]["association"] == "jpda"
    run.save(tmp_path / "jpda")
    saved = json.loads((tmp_path / "jpda" / "summary.json").read_text())["detections"]
    for key in ("mean_gospa", "mean_gospa_localisation", "mean_gospa_missed", "mean_gospa_false", "track_switches"):
        assert run.summary[key] == saved[key], key
    known = mrtt.simulate("clutter", steps=15, association="known")
    errors = np.linalg.norm(known.estimate[1:] - known.truth[1:], axis=2)  # targets far apart: each its own estimate's partner
    c = run.scenario["tracker"]["gospa_cutoff"]  # known mode writes no tracker settings; the file's cut-off is the same
    direct = np.sqrt(np.where(errors < c, errors**2, c * c).sum(axis=1)).mean()
    assert known.summary["mean_gospa"] == pytest.approx(direct, rel=1e-12)
    assert known.summary["track_switches"] == 0 and known.summary["confirmation_delays"] == []
    with pytest.raises(ValueError, match="^association: unknown association"):
        mrtt.simulate("clutter", association="psychic")


def test_simulate_trials_runs_each_association_on_every_trial():
    rows = mrtt.simulate_trials("clutter", trials=2, steps=10, associations=["known", "gnn"])
    assert [(r["trial"], r["association"]) for r in rows] == [(0, "known"), (0, "gnn"), (1, "known"), (1, "gnn")]
    for row in rows:
        summary = mrtt.simulate("clutter", steps=10, seed=row["seed"], association=row["association"]).summary
        for key in ("mean_gospa", "mean_estimation_error", "track_switches", "never_confirmed"):
            assert row[key] == summary[key], key
        assert row["mean_confirmation_delay"] is None  # clutter's targets are all there from the start
    with pytest.raises(ValueError, match="^associations: unknown association"):
        mrtt.simulate_trials("clutter", trials=1, associations=["gnn", "magic"])
