"""Track two crossing targets from unlabelled, cluttered range-and-bearing detections of two robots.

Each step, both robots' scans (numpy arrays of [range, bearing], false detections mixed in, some
targets missed) go to one JPDA tracker step; the confirmed tracks follow the targets.
"""

import math

import numpy as np

import mrtt

rng = np.random.default_rng(3)
robots = np.array([[0.0, 0.0, 0.0], [20.0, 0.0, math.pi]])  # x, y, theta
start = np.array([[2.0, 2.0], [2.0, 12.0]])
velocity = np.array([[1.0, 0.5], [1.0, -0.5]])  # the paths cross at step 10
tracker = mrtt.Tracker(
    association="jpda",
    detection_probability=0.9,
    clutter_rate=1.0,
    clutter_range=30.0,
    sensor_noise={"range": {"base": 0.01, "per_meter": 0}, "bearing": {"base": 1e-4, "per_meter": 0}},
    birth_model={"process_noise": [[0.2, 0], [0, 0.2]]},
)

for k in range(20):
    truth = start + k * velocity
    scans = []
    for i, (x, y, theta) in enumerate(robots):
        seen = truth[rng.uniform(size=len(truth)) < 0.9]
        clutter = rng.uniform([0, 0], [30, 15], (rng.poisson(1.0), 2))
        d = np.vstack([seen, clutter]) - [x, y]
        detections = np.column_stack([np.hypot(d[:, 0], d[:, 1]), np.arctan2(d[:, 1], d[:, 0]) - theta])
        detections += rng.normal(0, [0.1, 0.01], detections.shape)
        scans.append({"robot": i, "pose": [x, y, theta], "sensor": {"kind": "range_bearing"},
                      "detections": rng.permutation(detections)})
    tracker.step(float(k), scans)

tracks = tracker.tracks
confirmed = tracks.status == "confirmed"
truth = start + 19 * velocity
for track_id, mean in zip(tracks.ids[confirmed], tracks.means[confirmed]):
    error = np.min(np.linalg.norm(truth - mean, axis=1))
    print(f"track {track_id}: ({mean[0]:.2f}, {mean[1]:.2f}), {error:.2f} m from the nearest target")

# Each target has a confirmed track within 1 m at the end.
for target in truth:
    assert np.min(np.linalg.norm(tracks.means[confirmed] - target, axis=1)) < 1.0, target
