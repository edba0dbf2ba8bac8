"""mrtt.Instance and mrtt.random_instance: every source, round trips, and bad input."""

import json
import subprocess

import numpy as np
import pytest

import mrtt

STEP = {
    "team_size": 1,
    "robots": [{"pose": [1.0, 2.0, 0.3], "sensor": "range"}, {"pose": [4.0, 0.5, -1.2], "sensor": "bearing"}],
    "targets": [{"mean": [3.0, 3.0], "covariance": [[2.1, 0.0], [0.0, 2.1]]}],
}


def test_dict_json_and_path_give_the_same_instance(tmp_path):
    path = tmp_path / "step.json"
    path.write_text(json.dumps(STEP))
    expected = mrtt.Instance(STEP).to_dict()
    for source in (json.dumps(STEP), "  \n" + json.dumps(STEP), str(path), path, mrtt.Instance(STEP)):
        assert mrtt.Instance(source).to_dict() == expected


def test_defaults_are_filled_in_and_round_trip():
    step = mrtt.Instance(STEP)
    d = step.to_dict()
    assert (step.team_size, step.dt, step.metric, step.num_robots, step.num_targets) == (1, 0.5, "trace", 2, 1)
    assert len(d["actions"]) == 9 and d["metric"] == "trace"
    assert mrtt.Instance(d).to_dict() == d
    assert json.loads(step.to_json()) == d


def test_numpy_arrays_are_accepted_in_dicts():
    step = dict(STEP, targets=[{"mean": np.array([3.0, 3.0]), "covariance": 2.1 * np.eye(2)}], dt=np.float64(0.5))
    assert mrtt.Instance(step).to_dict() == mrtt.Instance(STEP).to_dict()


@pytest.mark.parametrize(
    "change, message",
    [
        ({"targets": [{"mean": [0, 0], "covariance": [[1, 0], [0, -1]]}]}, "targets[0].covariance: not positive definite"),
        ({"team_size": 0}, "team_size"),
        ({"team_size": 3}, "team_size: 3 is larger than the 2 robots"),
        ({"metric": "volume"}, "metric"),
        ({"colour": "red"}, "colour"),
        ({"robots": [{"pose": [0, 0], "sensor": "range"}]}, "robots[0].pose"),
        ({"robots": [{"pose": [0, 0, 0], "sensor": "sonar"}]}, "robots[0].sensor"),
    ],
)
def test_bad_input_raises_value_error_naming_the_field(change, message):
    with pytest.raises(ValueError) as error:
        mrtt.Instance(dict(STEP, **change))
    assert message in str(error.value)


@pytest.mark.parametrize("number", [float("nan"), float("inf"), np.float64("-inf"), np.array([np.nan, 0.0, 0.0])])
def test_a_non_finite_number_in_a_dict_names_its_field(number):
    pose = number if isinstance(number, np.ndarray) else [number, 0.0, 0.0]
    step = dict(STEP, robots=[{"pose": pose, "sensor": "range"}, STEP["robots"][1]])
    with pytest.raises(ValueError, match=r"^robots\[0\]\.pose\[0\]: not a finite number$"):  # was a JSON syntax error
        mrtt.Instance(step)


def test_errors_carry_the_cli_message(cli_path, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(dict(STEP, dt=-1)))
    with pytest.raises(ValueError) as error:
        mrtt.Instance(path)
    completed = subprocess.run([cli_path, "solve", str(path)], capture_output=True, text=True)
    assert completed.returncode == 2
    assert completed.stderr.strip() == f"mrtt: error: {error.value}"
    assert str(path) in str(error.value) and "dt" in str(error.value)


def test_a_missing_file_is_file_not_found_and_malformed_json_a_value_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such file") as error:
        mrtt.Instance(tmp_path / "no-such.json")
    assert error.value.filename == str(tmp_path / "no-such.json")
    with pytest.raises(ValueError):
        mrtt.Instance('{"team_size": ')


def test_other_types_are_type_errors():
    with pytest.raises(TypeError, match="expected an mrtt.Instance"):
        mrtt.Instance(42)
    with pytest.raises(TypeError, match="not JSON serializable"):
        mrtt.Instance(dict(STEP, dt=object()))


def test_option_errors_name_the_argument():
    step = mrtt.Instance(STEP)
    with pytest.raises(ValueError, match=r'^algorithm: unknown algorithm "best"'):
        mrtt.solve(step, "best")
    with pytest.raises(ValueError, match="^threads: must be at least 1"):
        mrtt.solve(step, threads=0)
    with pytest.raises(ValueError, match="^time_limit: must be positive"):
        mrtt.solve(step, "optimal", time_limit=0)
    with pytest.raises(ValueError, match=r'^sensor: unknown sensor "sonar"'):
        mrtt.random_instance(4, 2, 1, sensor="sonar")


def test_exhaustive_refusal_names_the_keyword_arguments():
    with pytest.raises(mrtt.LimitExceeded, match='max_combinations=, or use algorithm="optimal"$') as refusal:
        mrtt.solve(mrtt.random_instance(20, 10, 2, seed=1), "exhaustive", max_combinations=10)
    assert isinstance(refusal.value, ValueError)
    assert (refusal.value.keyword, refusal.value.limit) == ("max_combinations", 10.0)


def test_random_instance_draws_the_requested_step():
    step = mrtt.random_instance(8, 3, 2, sensor=["bearing"], seed=4, world=50.0)
    d = step.to_dict()
    assert (step.num_robots, step.num_targets, step.team_size) == (8, 3, 2)
    assert {robot["sensor"] for robot in d["robots"]} == {"bearing"}
    assert max(robot["pose"][0] for robot in d["robots"]) > 10.0
    assert d == mrtt.random_instance(8, 3, 2, sensor=["bearing"], seed=4, world=50.0).to_dict()
    assert d != mrtt.random_instance(8, 3, 2, sensor=["bearing"], seed=5, world=50.0).to_dict()


def test_sensing_limits_per_robot_and_shared_round_trip_and_name_bad_fields():
    step = dict(STEP, sensing={"max_range": 6.0, "fov": None}, unicycle="turn_then_move")
    step["robots"] = [dict(STEP["robots"][0], fov=1.5), dict(STEP["robots"][1], max_range=None)]
    instance = mrtt.Instance(step)
    assert instance.sensing_regions == [(6.0, 1.5), (float("inf"), 2 * np.pi)]
    assert instance.unicycle == "turn_then_move"
    assert mrtt.Instance(instance.to_dict()).to_dict() == instance.to_dict()
    with pytest.raises(ValueError, match=r"robots\[1\]\.fov: must be > 0"):
        mrtt.Instance(dict(STEP, robots=[STEP["robots"][0], dict(STEP["robots"][1], fov=-1)]))
    with pytest.raises(ValueError, match=r"sensing\.max_range: must be > 0"):
        mrtt.Instance(dict(STEP, sensing={"max_range": 0}))


def test_a_target_out_of_reach_is_uncovered_with_the_reason():
    step = dict(STEP, sensing={"max_range": 3.0})
    step["targets"] = STEP["targets"] + [{"mean": [40.0, 40.0], "covariance": [[1.0, 0.0], [0.0, 1.0]]}]
    result = mrtt.solve(step)
    assert result.uncovered_targets == [1]
    assert result.uncovered_reasons == {1: "nothing in reach"}
    assert result.to_dict()["uncovered_reasons"] == {"1": "nothing in reach"}
