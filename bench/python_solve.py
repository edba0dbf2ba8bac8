#!/usr/bin/env python3
"""A Python user's planning call: `mrtt.solve(instance, "greedy")` from an Instance loaded once,
each call fresh (no table kept by the caller), timed alone in this process.

Usage: python_solve.py INSTANCE [--repeat R]. Prints JSON: the median, min and max seconds of R
calls, and the first call's seconds (which pays for the thread's table being allocated).
Needs the mrtt module on PYTHONPATH.
"""
import argparse
import json
import statistics
import time

import mrtt


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("instance")
    parser.add_argument("--repeat", type=int, default=200)
    args = parser.parse_args()
    if args.repeat < 1:
        parser.error("--repeat must be at least 1")
    instance = mrtt.Instance(args.instance)
    seconds = []
    for _ in range(args.repeat):
        start = time.perf_counter()
        mrtt.solve(instance, "greedy")
        seconds.append(time.perf_counter() - start)
    print(json.dumps({"median_seconds": statistics.median(seconds), "min_seconds": min(seconds),
                      "max_seconds": max(seconds), "first_call_seconds": seconds[0], "repeat": args.repeat}))


if __name__ == "__main__":
    main()
