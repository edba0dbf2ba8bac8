"""mrtt.compare and mrtt.compare_frame: the CLI's rows, presets and options."""

import csv
import importlib.util

import pytest

import mrtt

COLUMNS = ["targets", "trial", "algorithm", "value", "seconds", "status", "note"]


def test_rows_equal_the_cli_results(cli, tmp_path):
    cli("compare", "--team-size", "2", "--targets", "1:3", "--trials", "3", "--algorithms", "greedy,optimal,lp-bound",
        "--seed", "5", "--out", str(tmp_path))
    with open(tmp_path / "results.csv", newline="") as file:
        expected = list(csv.DictReader(file))
    rows = mrtt.compare(team_size=2, targets=range(1, 4), trials=3, algorithms=["greedy", "optimal", "lp-bound"], seed=5)
    assert len(rows) == len(expected) == 3 * 3 * 3
    for row, line in zip(rows, expected):
        assert list(row) == COLUMNS
        assert (row["targets"], row["trial"], row["algorithm"], row["status"], row["note"]) == (
            int(line["targets"]), int(line["trial"]), line["algorithm"], line["status"], line["note"])
        assert row["value"] == pytest.approx(float(line["value"]), rel=1e-12)


def test_out_writes_the_cli_files(tmp_path):
    mrtt.compare(targets=[1, 2], trials=2, algorithms=["greedy"], out=tmp_path)
    assert {path.name for path in tmp_path.iterdir()} == {"results.csv", "summary.md", "comparison.svg",
                                                          "comparison.json"}
    with pytest.raises(FileExistsError, match="force=True"):
        mrtt.compare(targets=[1, 2], trials=2, algorithms=["greedy"], out=tmp_path)
    mrtt.compare(targets=[1, 2], trials=2, algorithms=["greedy"], out=tmp_path, force=True)


def test_a_preset_is_refined_by_explicit_options():
    rows = mrtt.compare(preset="paper-limited-small", trials=2, algorithms=["greedy", "optimal"])
    assert sorted({row["targets"] for row in rows}) == [1, 2, 3, 4]
    assert {row["trial"] for row in rows} == {0, 1}
    # Team size 2 from the preset: greedy is within a third of the optimum on every trial.
    values = {(row["targets"], row["trial"], row["algorithm"]): row["value"] for row in rows}
    for (m, trial, algorithm), value in values.items():
        if algorithm == "greedy":
            assert values[m, trial, "optimal"] / 3 <= value <= values[m, trial, "optimal"] + 1e-9


def test_shards_partition_the_trials_and_threads_do_not_matter():
    options = dict(targets=[2, 3], trials=3, algorithms=["greedy", "random"], seed=2)
    whole = mrtt.compare(**options, threads=2)
    parts = mrtt.compare(**options, shard=(0, 2)) + mrtt.compare(**options, shard=(1, 2))
    key = lambda row: (row["targets"], row["trial"], row["algorithm"])  # noqa: E731
    assert sorted((key(r), r["value"]) for r in parts) == sorted((key(r), r["value"]) for r in whole)


def test_statuses_and_skips():
    rows = mrtt.compare(team_size=2, targets=[6], trials=1, algorithms=["exhaustive", "relaxed-hungarian"],
                        max_combinations=10)
    assert [(row["algorithm"], row["status"]) for row in rows] == [("exhaustive", "skipped"),
                                                                   ("relaxed-hungarian", "bound")]
    assert rows[0]["note"]


def test_bad_options_are_value_errors():
    with pytest.raises(ValueError, match='^preset: unknown preset "paper"'):
        mrtt.compare(preset="paper")
    with pytest.raises(ValueError, match='^algorithms: unknown algorithm "fast"'):
        mrtt.compare(algorithms=["greedy", "fast"])
    with pytest.raises(ValueError, match="^sensor"):
        mrtt.compare(sensor="lidar")


@pytest.mark.skipif(importlib.util.find_spec("pandas") is None, reason="pandas is not installed")
def test_compare_frame_is_a_dataframe_of_the_rows():
    options = dict(targets=[1, 2], trials=2, algorithms=["greedy", "optimal"])
    frame = mrtt.compare_frame(**options)
    assert list(frame.columns) == COLUMNS and len(frame) == 8
    assert frame["value"].tolist() == [row["value"] for row in mrtt.compare(**options)]


@pytest.mark.skipif(importlib.util.find_spec("pandas") is not None, reason="pandas is installed")
def test_compare_frame_without_pandas_says_what_to_install():
    with pytest.raises(ImportError, match="needs pandas"):
        mrtt.compare_frame(targets=[1], trials=1)


# Issue 30, item 11: the sweeps' settings were missing from the rows, and Python had no keywords for them.
def test_the_sweeps_settings_are_in_the_rows_as_in_the_cli_results(cli, tmp_path):
    cli("compare", "--team-size", "2", "--targets", "1", "--trials", "2", "--algorithms", "greedy,gather",
        "--comm-range", "3,inf", "--drop", "0,0.2", "--attacks", "1,2", "--spare-robots", "1", "--out", str(tmp_path))
    with open(tmp_path / "results.csv", newline="") as file:
        expected = list(csv.DictReader(file))
    rows = mrtt.compare(team_size=2, targets=[1], trials=2, algorithms=["greedy", "gather"], comm_range=[3, float("inf")],
                        drop=[0, 0.2], attacks=[1, 2], spare_robots=1)
    assert len(rows) == len(expected) == 2 * (2 + 2 * 2 * 2)
    assert list(rows[0]) == list(expected[0])  # the CLI's columns, in its order
    for row, line in zip(rows, expected):
        assert row["attacks"] == int(line["attacks"])
        assert row["robust_value"] == pytest.approx(float(line["robust_value"]), rel=1e-12)
        assert row["attack_exact"] == (line["attack_exact"] == "true")
        assert row["attack"] == [int(r) for r in line["attack"].split()]
        if row["algorithm"] == "gather":
            assert row["comm_range"] == float(line["comm_range"])
            assert row["drop_probability"] == float(line["drop_probability"])
            assert row["bytes"] == int(line["bytes"])
            assert row["diameter"] == (None if line["diameter"] == "-1" else int(line["diameter"]))
        else:
            assert row["comm_range"] is None and line["comm_range"] == ""


def test_the_resilient_and_loss_presets_rows_can_be_told_apart():
    rows = mrtt.compare(preset="resilient-small", targets=[1], trials=1, algorithms=["greedy", "backup-greedy"])
    assert sorted((r["algorithm"], r["attacks"]) for r in rows) == sorted(
        (a, alpha) for a in ("greedy", "backup-greedy") for alpha in (1, 2, 3))
    assert all(r["robust_value"] <= r["value"] + 1e-12 for r in rows)
    rows = mrtt.compare(preset="decentralized-loss", targets=[2], trials=1, algorithms=["gather"])
    assert [r["drop_probability"] for r in rows] == [0, 0.1, 0.3, 0.5, 0.7, 0.9]


def test_repeated_settings_count_once_and_bad_ones_name_the_keyword():
    rows = mrtt.compare(targets=[1], trials=1, algorithms=["greedy"], attacks=[1, 1])
    assert len(rows) == 1
    with pytest.raises(ValueError, match="^attacks: must be robot failures >= 0"):
        mrtt.compare(targets=[1], trials=1, algorithms=["greedy"], attacks=[-1])
    with pytest.raises(ValueError, match="^comm_range: must be >= 0"):
        mrtt.compare(targets=[1], trials=1, algorithms=["gather"], comm_range=[-1])
    with pytest.raises(ValueError, match="only the decentralized algorithms"):
        mrtt.compare(targets=[1], trials=1, algorithms=["greedy"], drop=[0.1])
    with pytest.raises(ValueError, match="^max_evaluations: must be a number > 0"):
        mrtt.compare(targets=[1], trials=1, algorithms=["greedy"], max_evaluations=0)


def test_max_evaluations_skips_robust_optimal_above_it():
    rows = mrtt.compare(targets=[1], trials=1, algorithms=["robust-optimal"], attacks=[1], spare_robots=1,
                        max_evaluations=1)
    assert rows[0]["status"] == "skipped" and "above the limit of 1" in rows[0]["note"]


def test_max_removal_sets_bounds_the_exact_attack_as_the_cli_flag_does():
    exact = mrtt.compare(targets=[3], trials=1, algorithms=["greedy"], attacks=[2])
    bounded = mrtt.compare(targets=[3], trials=1, algorithms=["greedy"], attacks=[2], max_removal_sets=1)
    assert exact[0]["attack_exact"] is True and bounded[0]["attack_exact"] is False
    assert bounded[0]["robust_value"] >= exact[0]["robust_value"]  # the greedy attack bounds the worst case from above
    with pytest.raises(ValueError, match="^max_removal_sets: must be a number > 0, got nan"):
        mrtt.compare(targets=[1], trials=1, algorithms=["greedy"], attacks=[1], max_removal_sets=float("nan"))
