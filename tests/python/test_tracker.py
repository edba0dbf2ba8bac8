"""mrtt.Tracker: numpy in and out, the same tracks as `mrtt track`, and every bad input named."""

import json
import math
import pathlib

import numpy as np
import pytest

import mrtt

# Noise with no growth in range, so that a new track's covariance is a closed formula.
NOISE = {"range": {"base": 0.01, "per_meter": 0}, "bearing": {"base": 0.0004, "per_meter": 0}}


def test_a_range_bearing_detection_starts_a_track_at_its_point_with_the_linearised_covariance():
    birth = [[0.5, 0.1], [0.1, 0.3]]
    tracker = mrtt.Tracker(sensor_noise=NOISE, birth_covariance=birth)
    x, y, theta, r, b = 2.0, -1.0, 0.7, 6.0, -0.4
    report = tracker.update(0.0, np.array([x, y, theta]), "range_bearing", np.array([[r, b]]))
    assert report == {"born": [0], "deleted": [], "detections": 1, "gnn_clusters": 0}
    tracks = tracker.tracks
    assert len(tracks) == 1 and tracks.ids.tolist() == [0] and tracks.status.tolist() == ["tentative"]
    phi = theta + b
    np.testing.assert_allclose(tracks.means[0], [x + r * math.cos(phi), y + r * math.sin(phi)], rtol=0, atol=1e-12)
    jacobian = np.array([[math.cos(phi), -r * math.sin(phi)], [math.sin(phi), r * math.cos(phi)]])
    expected = jacobian @ np.diag([0.01, 0.0004]) @ jacobian.T + np.array(birth)
    np.testing.assert_allclose(tracks.covariances[0], expected, rtol=1e-12, atol=1e-15)
    assert tracks.hits.tolist() == [1] and tracks.birth_times.tolist() == [0.0]


def test_confirmation_after_m_of_n_and_deletion_after_miss_limit():
    tracker = mrtt.Tracker(confirm=[2, 3], miss_limit=2, association="jpda")
    seen = np.array([[5.0, 0.2]])
    none = np.zeros((0, 2))
    statuses = []
    for k, detections in enumerate([seen, seen, none, none]):
        tracker.update(float(k), [0, 0, 0], "range_bearing", detections, max_range=20)
        statuses.append(tracker.tracks.status.tolist())
    assert statuses == [["tentative"], ["confirmed"], ["confirmed"], []]
    assert tracker.time == 3.0 and tracker.association == "jpda"


def recorded_scans(rng, steps=10, robots=3, targets=4):
    """Scans of walking targets seen by range-and-bearing robots, with clutter: scans.jsonl lines."""
    positions = rng.uniform(0, 20, (targets, 2))
    velocities = rng.uniform(-1, 1, (targets, 2))
    poses = np.column_stack([rng.uniform(0, 20, (robots, 2)), rng.uniform(-math.pi, math.pi, robots)])
    lines = []
    for k in range(steps):
        for i, (x, y, theta) in enumerate(poses):
            points = np.vstack([positions[rng.uniform(size=targets) < 0.9], rng.uniform(0, 20, (rng.integers(0, 3), 2))])
            d = points - [x, y]
            detections = np.column_stack([np.hypot(d[:, 0], d[:, 1]), np.arctan2(d[:, 1], d[:, 0]) - theta])
            detections += rng.normal(0, 0.05, detections.shape)
            lines.append({"stamp": 0.5 * k, "robot": i, "pose": [x, y, theta],
                          "sensor": {"kind": "range_bearing", "max_range": None}, "detections": detections.tolist()})
        positions += 0.5 * velocities
    return lines


@pytest.mark.parametrize("association", ["gnn", "jpda"])
def test_the_same_tracks_as_mrtt_track(association, cli, tmp_path):
    settings = {"detection_probability": 0.9, "clutter_rate": 1, "dt": 0.5, "sensor_noise": NOISE,
                "birth_model": {"process_noise": [[0.1, 0], [0, 0.1]]}}
    lines = recorded_scans(np.random.default_rng(4))
    (tmp_path / "scans.jsonl").write_text("".join(json.dumps(line) + "\n" for line in lines))
    (tmp_path / "tracker.json").write_text(json.dumps(settings))
    cli("track", str(tmp_path / "scans.jsonl"), "--tracker", str(tmp_path / "tracker.json"),
        "--association", association, "--out", str(tmp_path / "out"))
    rows = [row.split(",") for row in (tmp_path / "out" / "tracks.csv").read_text().splitlines()[1:]]
    last_step = max(int(row[0]) for row in rows)
    last = [row for row in rows if int(row[0]) == last_step and row[3] != "deleted"]

    tracker = mrtt.Tracker(settings, association=association)
    for stamp in sorted({line["stamp"] for line in lines}):
        tracker.step(stamp, [{k: v for k, v in line.items() if k != "stamp"} for line in lines if line["stamp"] == stamp])
    tracks = tracker.tracks
    assert len(tracks) == len(last) > 0
    assert tracks.ids.tolist() == [int(row[2]) for row in last]
    assert tracks.status.tolist() == [row[3] for row in last]
    assert tracks.means.tolist() == [[float(row[4]), float(row[5])] for row in last]  # bit for bit
    assert tracks.covariances[:, 0, 1].tolist() == [float(row[7]) for row in last]
    # A settings file reads as its dict does.
    from_file = mrtt.Tracker(tmp_path / "tracker.json", association=association)
    assert repr(from_file) == repr(mrtt.Tracker(settings, association=association))


def test_the_callers_dicts_are_left_alone():
    settings = {"clutter_rate": 1.0}
    scan = {"pose": [0, 0, 0], "sensor": {"kind": "range", "max_range": math.inf}, "detections": [[3.0]]}
    tracker = mrtt.Tracker(settings, detection_probability=0.8)
    tracker.step(0.0, [scan])
    assert settings == {"clutter_rate": 1.0}
    assert "stamp" not in scan and scan["sensor"]["max_range"] == math.inf


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda: mrtt.Tracker(detection_probability=0.0), "detection_probability: must be in (0, 1]"),
        (lambda: mrtt.Tracker(detection_probability=1.5), "detection_probability: must be in (0, 1]"),
        (lambda: mrtt.Tracker(clutter_rate=-1), "clutter_rate: must be finite and >= 0"),
        (lambda: mrtt.Tracker(clutter_rate=math.nan), "clutter_rate: not a finite number"),
        (lambda: mrtt.Tracker(confirm=[3, 2]), "confirm: must be [M, N] with 1 <= M <= N, got [3, 2]"),
        (lambda: mrtt.Tracker(association="known"), "association: unknown association \"known\""),
        (lambda: mrtt.Tracker(gate=0.9), "gate: unknown key"),
    ],
)
def test_bad_settings_are_named(make, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[").replace("]", r"\]")):
        make()


def test_bad_scans_are_named():
    tracker = mrtt.Tracker()
    tracker.update(1.0, [0, 0, 0], "bearing", [[0.1]])
    cases = [
        (lambda: tracker.update(2.0, [0, 0, 0], "bearing", np.array([[0.1, 3.0]])),
         "detections[0]: a bearing sensor measures 1 values, got 2"),
        (lambda: tracker.update(2.0, [0, 0, 0], "range_bearing", np.array([[np.nan, 0.1]])),
         "detections[0][0]: not a finite number"),
        (lambda: tracker.update(2.0, [0, np.inf, 0], "range", [[1.0]]), "pose[1]: not a finite number"),
        (lambda: tracker.update(0.5, [0, 0, 0], "bearing", [[0.1]]), "stamp: must be finite and not before"),
        (lambda: tracker.update(2.0, [0, 0, 0], "sonar", [[0.1]]), "sensor.kind: unknown sensor \"sonar\""),
        (lambda: tracker.step(2.0, [{"pose": [0, 0, 0], "sensor": {"kind": "range"}, "detections": [], "x": 1}]),
         "scans[0]: x: unknown key"),
    ]
    for call, message in cases:
        with pytest.raises(ValueError) as error:
            call()
        assert message in str(error.value)
    assert tracker.time == 1.0, "a refused scan is no step"


def test_a_missing_settings_file_is_an_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        mrtt.Tracker(pathlib.Path(tmp_path / "none.json"))
    with pytest.raises(TypeError):
        mrtt.Tracker(tmp_path / "none.json", clutter_rate=1)
