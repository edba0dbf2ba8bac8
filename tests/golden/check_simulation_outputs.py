#!/usr/bin/env python3
"""Runs `mrtt simulate` on every shipped scenario and compares its output files with stored digests.

The stored copy (simulation_outputs.sha256) holds one SHA-256 per output file, taken with the
planning times masked: they are wall-clock measurements, the only part of the outputs that may
differ between two runs. Any other difference in any file means the simulation, or a writer,
changed its behaviour.

Usage: check_simulation_outputs.py MRTT_CLI SCENARIO_DIR DIGESTS [--update]
"""
import hashlib
import pathlib
import re
import subprocess
import sys

from digests import compare_or_update
import tempfile

FILES = ("steps.csv", "robots.csv", "summary.json", "snapshots.svg", "tracking.svg", "replay.html")
# summary.json: "planning_seconds": {"median": ..., "max": ...}; replay.html: per step "seconds":...
TIMES = (re.compile(rb'("median": |"max": )[-+0-9.eE]+'), re.compile(rb'("seconds":)[-+0-9.eE]+'))


def digest(path: pathlib.Path) -> str:
    text = path.read_bytes()
    for pattern in TIMES:
        text = pattern.sub(rb"\g<1>0", text)
    return hashlib.sha256(text).hexdigest()


def main() -> int:
    cli, scenario_dir, digests = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    update = "--update" in sys.argv[4:]
    actual = {}
    with tempfile.TemporaryDirectory() as tmp:
        for scenario in sorted(scenario_dir.glob("*.yaml")):
            out = pathlib.Path(tmp) / scenario.stem
            subprocess.run([cli, "simulate", str(scenario), "--out", str(out)], check=True,
                           stdout=subprocess.DEVNULL)
            for name in FILES:
                actual[f"{scenario.stem}/{name}"] = digest(out / name)
    return compare_or_update(actual, digests, update, "output files")


if __name__ == "__main__":
    sys.exit(main())
