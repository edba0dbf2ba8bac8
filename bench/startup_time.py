#!/usr/bin/env python3
"""Start-up time of a command against an empty C++ program, both run from this process.

Usage: startup_time.py EMPTY_PROGRAM COMMAND... Prints JSON: the median seconds of 30 runs of
COMMAND and of EMPTY_PROGRAM (its own `int main() {}`), run alternately so both see the same load.
"""
import json
import statistics
import subprocess
import sys
import time

RUNS = 30


def seconds(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    empty, command = [sys.argv[1]], sys.argv[2:]
    seconds(command)  # the first run reads the libraries from disk
    times, empty_times = [], []
    for _ in range(RUNS):
        times.append(seconds(command))
        empty_times.append(seconds(empty))
    print(json.dumps({"command": " ".join(command), "median_seconds": statistics.median(times),
                      "empty_median_seconds": statistics.median(empty_times), "runs": RUNS}))


if __name__ == "__main__":
    main()
