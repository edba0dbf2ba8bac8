#!/usr/bin/env python3
"""The quality table for n = 2 as a Python user would write it with numpy: vectorised over
(action, action, target) for every pair of robots. The speed baseline of docs/performance.md.

Reads an instance written by `mrtt random-instance` (shared actions, range or range_bearing /
bearing sensors, trace metric) and prints the median seconds of --repeat runs and the sum of all
w(S, j), which must equal the C++ table's.
"""
import argparse
import itertools
import json
import statistics
import time

import numpy as np


def information_terms(instance):
    """(N, A, M, 2, 2) information H^T R^-1 H of every robot after every action about every target."""
    dt = instance["dt"]
    actions = np.array(instance["actions"], dtype=float)  # (A, 2)
    poses = np.array([r["pose"] for r in instance["robots"]], dtype=float)  # (N, 3)
    means = np.array([t["mean"] for t in instance["targets"]], dtype=float)  # (M, 2)
    theta = poses[:, None, 2]
    px = poses[:, None, 0] + actions[None, :, 0] * dt * np.cos(theta)
    py = poses[:, None, 1] + actions[None, :, 0] * dt * np.sin(theta)
    d = means[None, None, :, :] - np.stack([px, py], axis=-1)[:, :, None, :]  # (N, A, M, 2)
    r2 = np.sum(d * d, axis=-1)
    r = np.sqrt(r2)
    u = d / r[..., None]
    t = np.stack([-u[..., 1], u[..., 0]], axis=-1)
    noise = instance["sensor_noise"]
    info = np.zeros(d.shape[:-1] + (2, 2))
    for i, robot in enumerate(instance["robots"]):
        if robot["sensor"] in ("range", "range_bearing"):
            var = noise["range"]["base"] + noise["range"]["per_meter"] * r[i]
            info[i] += u[i, ..., :, None] * u[i, ..., None, :] / var[..., None, None]
        if robot["sensor"] in ("bearing", "range_bearing"):
            var = noise["bearing"]["base"] + noise["bearing"]["per_meter"] * r[i]
            info[i] += t[i, ..., :, None] * t[i, ..., None, :] / (r2[i] * var)[..., None, None]
    return info


def quality_table(instance):
    info = information_terms(instance)
    priors = np.linalg.inv(np.array([t["covariance"] for t in instance["targets"]], dtype=float))  # (M, 2, 2)
    prior_trace = np.trace(np.array([t["covariance"] for t in instance["targets"]]), axis1=1, axis2=2)
    n_robots = info.shape[0]
    table = []
    for i, k in itertools.combinations(range(n_robots), 2):
        y = priors[None, None] + info[i][:, None] + info[k][None, :]  # (A, A, M, 2, 2)
        trace_posterior = np.trace(np.linalg.inv(y), axis1=-2, axis2=-1)
        table.append(prior_trace - trace_posterior.min(axis=(0, 1)))
    return np.array(table)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("instance")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    with open(args.instance) as f:
        instance = json.load(f)
    if instance["team_size"] != 2 or instance["metric"] != "trace":
        raise SystemExit("numpy_baseline.py: only team_size 2 with the trace metric")
    times = []
    for _ in range(args.repeat):
        start = time.perf_counter()
        table = quality_table(instance)
        times.append(time.perf_counter() - start)
    print(json.dumps({"median_seconds": statistics.median(times), "sum_w": float(table.sum())}))


if __name__ == "__main__":
    main()
