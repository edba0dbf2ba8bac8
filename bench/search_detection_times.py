#!/usr/bin/env python3
"""Issue 33's search figures (docs/tracking.md, "Search"): each seed of a search scenario run alone
with its search map and again without its `search` section (the planner's idle policy), and per
target to be found (a target with a `birth`), the time from its birth to its first detection; a
target never detected counts as after the run. Prints, per policy, the targets found (confirmed),
the runs that found them all, and the median and 90th percentile of the times.

Usage: search_detection_times.py MRTT_CLI SCENARIO [--seeds FIRST:COUNT] (default: the scenario's
seed and the 19 after it, as `mrtt simulate --trials 20` runs). The targets are read from the
scenario's one-line entries under `targets:`."""
import argparse
import csv
import math
import pathlib
import re
import subprocess
import tempfile


def runs(cli, text, seeds, scratch, name):
    """Per run, from steps.csv: each target's first time alive, first detection and first step
    paired with a confirmed track."""
    scenario = scratch / f"{name}.yaml"
    scenario.write_text(text)
    for seed in seeds:
        out = scratch / f"{name}-{seed}"
        subprocess.run([cli, "simulate", scenario, "--seed", str(seed), "--out", out], check=True, capture_output=True)
        alive, detected, tracked = {}, {}, {}
        for row in csv.DictReader(open(out / "steps.csv")):
            j, time = int(row["target"]), float(row["time"])
            if row["true_x"] != "": alive.setdefault(j, time)
            if row["measured"] == "1": detected.setdefault(j, time)
            if row["track"] not in ("", "-1"): tracked.setdefault(j, time)
        yield alive, detected, tracked


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("scenario", type=pathlib.Path)
    parser.add_argument("--seeds", help="FIRST:COUNT")
    args = parser.parse_args()
    text = args.scenario.read_text()
    first, count = (int(v) for v in args.seeds.split(":")) if args.seeds else (int(re.search(r"^seed: (\d+)", text, re.M).group(1)), 20)
    to_find = [j for j, target in enumerate(re.findall(r"^  - \{.*\}$", text.split("\ntargets:", 1)[1], re.M)) if "birth:" in target]
    policies = {"search the map": text, "idle policy": re.sub(r"^search: .*\n", "", text, flags=re.M)}
    with tempfile.TemporaryDirectory(prefix="mrtt-search-") as scratch:
        for name, variant in policies.items():
            times, confirmed, all_found = [], 0, 0
            for alive, detected, tracked in runs(args.cli, variant, range(first, first + count), pathlib.Path(scratch), name.split()[0]):
                times += [detected[j] - alive[j] if j in detected else math.inf for j in to_find]
                found = sum(j in tracked for j in to_find)
                confirmed += found
                all_found += found == len(to_find)
            times.sort()
            median, ninety = times[len(times) // 2], times[math.ceil(0.9 * len(times)) - 1]
            show = lambda t: f"{t:.1f} s" if math.isfinite(t) else "after the run"
            print(f"{name}: {confirmed} of {len(times)} found ({100 * confirmed / len(times):.1f} %), all found in {all_found} of {count} runs, "
                  f"detected {sum(math.isfinite(t) for t in times)}, median time to first detection {show(median)}, 90 % within {show(ninety)}")


if __name__ == "__main__":
    main()
