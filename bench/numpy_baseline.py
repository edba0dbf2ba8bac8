#!/usr/bin/env python3
"""The quality table for n = 2 as a skilled numpy user would write it: the information terms of
every (robot, action, target) in one vectorised pass, then every pair of robots × joint action ×
target at once, in chunks of pairs, with the 2×2 inverse in closed form
(tr Y⁻¹ = (a + c) / (a·c − b²)). The speed baseline of docs/performance.md.

Reads an instance written by `mrtt random-instance` (shared actions, range, bearing or
range_bearing sensors, distance-dependent noise, no sensing limits, trace metric) and prints the
median seconds of --repeat runs and the sum of all w(S, j). With --check it also compares every
w(S, j) with the library's table (`mrtt.quality_table`, the Python module on PYTHONPATH) and exits
with status 1 if one differs by more than 1e-9 relative.
"""
import argparse
import json
import math
import statistics
import sys
import time

import numpy as np

CHUNK_ELEMENTS = 1 << 16  # pairs × joint actions × targets per chunk: five buffers of 0.5 MiB, allocated once


def information_terms(instance):
    """a, b, c of the information H^T R^-1 H, each (N, A, M): robot, action, target."""
    dt = instance["dt"]
    actions = np.array(instance["actions"], dtype=float)  # (A, 2)
    poses = np.array([r["pose"] for r in instance["robots"]], dtype=float)  # (N, 3)
    means = np.array([t["mean"] for t in instance["targets"]], dtype=float)  # (M, 2)
    theta = poses[:, None, 2]
    px = poses[:, None, 0] + actions[None, :, 0] * dt * np.cos(theta)  # (N, A)
    py = poses[:, None, 1] + actions[None, :, 0] * dt * np.sin(theta)
    dx = means[None, None, :, 0] - px[..., None]  # (N, A, M)
    dy = means[None, None, :, 1] - py[..., None]
    r2 = dx * dx + dy * dy
    r = np.sqrt(r2)
    sensors = [robot["sensor"] for robot in instance["robots"]]
    ranging = np.array([s in ("range", "range_bearing") for s in sensors], dtype=float)[:, None, None]
    bearing = np.array([s in ("bearing", "range_bearing") for s in sensors], dtype=float)[:, None, None]
    noise = instance["sensor_noise"]
    radial = ranging / (noise["range"]["base"] + noise["range"]["per_meter"] * r)
    tangential = bearing / (r2 * (noise["bearing"]["base"] + noise["bearing"]["per_meter"] * r))
    xx, xy, yy = dx * dx / r2, dx * dy / r2, dy * dy / r2
    return radial * xx + tangential * yy, (radial - tangential) * xy, radial * yy + tangential * xx


def quality_table(instance):
    """w (pairs, M), pairs in lexicographic order: the prior trace minus the best posterior trace."""
    a, b, c = information_terms(instance)
    covariance = np.array([t["covariance"] for t in instance["targets"]], dtype=float)  # (M, 2, 2)
    p00, p01, p11 = covariance[:, 0, 0], 0.5 * (covariance[:, 0, 1] + covariance[:, 1, 0]), covariance[:, 1, 1]
    det = p00 * p11 - p01 * p01
    prior_a, prior_b, prior_c = p11 / det, -p01 / det, p00 / det
    first, second = np.triu_indices(a.shape[0], 1)
    actions, targets = a.shape[1], a.shape[2]
    chunk = max(1, CHUNK_ELEMENTS // (actions * actions * targets))
    table = np.empty((first.size, targets))
    # Preallocated buffers: fresh temporaries of this size would cost a page fault per page.
    ya, yb, yc, t1, t2 = (np.empty((chunk, actions, actions, targets)) for _ in range(5))
    for start in range(0, first.size, chunk):
        i, k = first[start:start + chunk], second[start:start + chunk]
        p = i.size  # (pairs, action of i, action of k, target)
        for y, prior, term in ((ya, prior_a, a), (yb, prior_b, b), (yc, prior_c, c)):
            np.add(prior, term[i][:, :, None, :], out=y[:p])
            y[:p] += term[k][:, None, :, :]
        np.multiply(ya[:p], yc[:p], out=t1[:p])
        np.multiply(yb[:p], yb[:p], out=t2[:p])
        t1[:p] -= t2[:p]  # det Y
        np.add(ya[:p], yc[:p], out=t2[:p])
        t2[:p] /= t1[:p]  # tr Y⁻¹
        table[start:start + chunk] = (p00 + p11) - t2[:p].min(axis=(1, 2))
    return table


def check_against_library(instance, table):
    """Largest relative difference between `table` and the library's w."""
    import mrtt  # noqa: PLC0415 (only --check needs the module)

    library = np.asarray(mrtt.quality_table(mrtt.Instance(instance)).w)
    return float(np.max(np.abs(table - library) / np.maximum(np.abs(library), 1e-300)))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("instance")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--check", action="store_true", help="compare every w with the library's table")
    args = parser.parse_args()
    with open(args.instance) as f:
        instance = json.load(f)
    if instance["team_size"] != 2 or instance["metric"] != "trace":
        raise SystemExit("numpy_baseline.py: only team_size 2 with the trace metric")
    limits = [r for r in instance["robots"] if any(key in r for key in ("max_range", "fov", "actions"))]
    if limits or any(key in instance for key in ("max_range", "fov")) or any(
            noise.get("per_radian", 0.0) for noise in instance["sensor_noise"].values()):
        raise SystemExit("numpy_baseline.py: sensing limits, per-robot actions and bearing-dependent noise are not modelled")
    times = []
    for _ in range(args.repeat):
        start = time.perf_counter()
        table = quality_table(instance)
        times.append(time.perf_counter() - start)
    result = {"median_seconds": statistics.median(times), "min_seconds": min(times), "max_seconds": max(times),
              "sum_w": float(table.sum())}
    if args.check:
        result["max_relative_difference"] = check_against_library(instance, table)
    print(json.dumps(result))
    if args.check and not result["max_relative_difference"] <= 1e-9:
        sys.exit(1)


if __name__ == "__main__":
    main()
