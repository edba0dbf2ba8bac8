#!/usr/bin/env python3
"""Runs `mrtt solve --format json` of every algorithm on every golden instance and compares the
results with stored digests.

Each instance is solved by every algorithm three ways: alone; with one robot failure to report
(`--attacks 1`: the resilient algorithms plan for it, every plan reports its worst case); and,
for the decentralized algorithms, over lossy range-limited radios, connected (with and without a
round cap) and partitioned. The digests are taken with the wall times ("seconds") masked, the
only part of a result that may differ between two runs.
Any other difference means an algorithm, or the result's writer, changed its behaviour.

Usage: check_solve_outputs.py MRTT_CLI INSTANCE_DIR DIGESTS [--update]
"""
import hashlib
import pathlib
import re
import subprocess
import sys

from digests import compare_or_update

ALGORITHMS = ("greedy", "optimal", "exhaustive", "relaxed-hungarian", "lp-bound", "random", "gather",
              "distributed-greedy", "auction", "resilient-greedy", "backup-greedy", "robust-local-search",
              "robust-optimal")
DECENTRALIZED = ("gather", "distributed-greedy", "auction")
SETTINGS = {"alone": [], "attacks": ["--attacks", "1"]}
# 10 m: graphs of diameter 1 and 2 on the golden instances; 5 m: most are disconnected. "radio"
# caps the rounds below the default (the auction repairs, sooner, on what met first); "lossy" is
# the same radio at the default (the auction's epochs: its lossless result).
RADIOS = {"radio": ["--comm-range", "10", "--drop", "0.2", "--max-rounds", "30"],
          "lossy": ["--comm-range", "10", "--drop", "0.2"],
          "partitioned": ["--comm-range", "5", "--drop", "0.1"]}
SECONDS = re.compile(rb'("seconds": *)[-+0-9.eE]+')


def digest(output: bytes) -> str:
    return hashlib.sha256(SECONDS.sub(rb"\g<1>0", output)).hexdigest()


def main() -> int:
    cli, instance_dir, digests = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    update = "--update" in sys.argv[4:]
    actual = {}
    for instance in sorted(instance_dir.glob("n*.json")):
        for algorithm in ALGORITHMS:
            settings = dict(SETTINGS)
            if algorithm in DECENTRALIZED:
                settings.update(RADIOS)
            for name, flags in settings.items():
                run = subprocess.run([cli, "solve", str(instance), "--algorithm", algorithm, "--format", "json", *flags],
                                     capture_output=True, check=False)
                key = f"{instance.stem}/{algorithm}/{name}"
                actual[key] = digest(run.stdout + b"exit " + str(run.returncode).encode())
    return compare_or_update(actual, digests, update, "results")


if __name__ == "__main__":
    sys.exit(main())
