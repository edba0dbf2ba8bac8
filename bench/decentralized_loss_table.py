#!/usr/bin/env python3
"""Issue 32's table: what packet loss costs the decentralized planners.

For seeds S = 1..20: `mrtt random-instance --robots 24 --targets 12 --team-size 2 --seed S`, then
`mrtt solve --algorithm A --comm-range 4 --drop D --format json`; prints, per algorithm and drop,
the mean and least value relative to the centralized greedy on the same instance, the robots
reported duplicated / unmatched / undecided, and the mean rounds and bytes per robot. Then the
duplicate count of n = 1, N = 12, M = 6 on an all-to-all radio at drop 0.7 over the same seeds,
and rounds and bytes per robot against the diameter: one instance of N = 50, M = 25, n = 2
(seed 1) over comm ranges 2.75, 4 and 7 m (diameters 6, 4, 2) and all-to-all.

    bench/decentralized_loss_table.py build/default/apps/mrtt/mrtt
"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ALGORITHMS = ["gather", "auction", "distributed-greedy"]
DROPS = [0.0, 0.1, 0.3, 0.5, 0.7, 0.9]
SEEDS = range(1, 21)


def run(mrtt, *args):
    return subprocess.run([mrtt, *args], check=True, capture_output=True, text=True).stdout


def instance(mrtt, folder, robots, targets, team_size, seed):
    path = Path(folder) / f"r{robots}-t{targets}-n{team_size}-s{seed}.json"
    run(mrtt, "random-instance", "--robots", str(robots), "--targets", str(targets), "--team-size", str(team_size),
        "--seed", str(seed), "-o", str(path))
    return path


def solve(mrtt, path, algorithm, *radio):
    return json.loads(run(mrtt, "solve", "--algorithm", algorithm, *radio, "--format", "json", str(path)))


def main(mrtt):
    with tempfile.TemporaryDirectory() as folder:
        paths = [instance(mrtt, folder, 24, 12, 2, seed) for seed in SEEDS]
        greedy = [solve(mrtt, path, "greedy")["value"] for path in paths]
        print("| algorithm | drop | value / greedy: mean (min) | seeds below / above the lossless value |"
              " duplicated, unmatched, undecided robots | rounds | bytes per robot |")
        print("|---|---|---|---|---|---|---|")
        for algorithm in ALGORITHMS:
            lossless = []
            for drop in DROPS:
                ratios, lost, rounds, bytes_per_robot, values = [], [0, 0, 0], [], [], []
                for path, reference in zip(paths, greedy):
                    result = solve(mrtt, path, algorithm, "--comm-range", "4", "--drop", str(drop))
                    network = result["network"]
                    values.append(result["value"])
                    ratios.append(result["value"] / reference)
                    for k, field in enumerate(["duplicated_robots", "unmatched_robots", "undecided_robots"]):
                        lost[k] += len(network[field])
                    rounds.append(network["rounds"])
                    bytes_per_robot.append(network["bytes"] / 24)
                lossless = lossless or values
                below = sum(value < reference for value, reference in zip(values, lossless))
                above = sum(value > reference for value, reference in zip(values, lossless))
                mean = lambda values: sum(values) / len(values)
                print(f"| {algorithm} | {drop} | {mean(ratios):.4f} ({min(ratios):.3f}) | {below} / {above} |"
                      f" {lost[0]}, {lost[1]}, {lost[2]} |"
                      f" {mean(rounds):.0f} | {mean(bytes_per_robot):,.0f} |".replace(",", " ").replace("  ", ", "))
        print()
        small = [instance(mrtt, folder, 12, 6, 1, seed) for seed in SEEDS]
        for algorithm in ["auction", "distributed-greedy"]:
            duplicated = sum(len(solve(mrtt, path, algorithm, "--drop", "0.7")["network"]["duplicated_robots"]) for path in small)
            print(f"n = 1, N = 12, M = 6, all-to-all, drop 0.7: {algorithm} {duplicated} duplicated robots over 20 seeds")
        print()
        fleet = instance(mrtt, folder, 50, 25, 2, 1)
        print("value / rounds / bytes per robot")
        print("| algorithm | comm range (diameter) | " + " | ".join(f"drop {drop}" for drop in DROPS) + " |")
        print("|---|---|" + "---|" * len(DROPS))
        for algorithm in ALGORITHMS:
            for comm_range in ["2.75", "4", "7", "inf"]:
                cells, diameter = [], None
                for drop in DROPS:
                    result = solve(mrtt, fleet, algorithm, "--comm-range", comm_range, "--drop", str(drop))
                    network, diameter = result["network"], result["network"]["diameter"]
                    cells.append(f"{result['value']:.3f} / {network['rounds']} / {network['bytes'] // 50}")
                print(f"| {algorithm} | {comm_range} ({diameter}) | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/default/apps/mrtt/mrtt")
