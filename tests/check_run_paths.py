#!/usr/bin/env python3
"""Checks that the built binaries never look for libraries in the working directory.

The loader reads an empty run-path entry (`a::b`, a trailing `:`) as the working directory, so a
binary run from a folder holding a planted `libyaml-cpp.so.0.7` would load it. For every ELF file
given: its RPATH / RUNPATH has no empty entry. Then, from a scratch folder that holds a file named
after every library those files need (garbage, so loading one fails), each command after `--run`
still succeeds.

Usage: check_run_paths.py ELF... [--run COMMAND... [--run COMMAND...]]
"""
import re
import subprocess
import sys
import tempfile


def dynamic_section(path: str) -> str:
    return subprocess.run(["readelf", "-d", path], check=True, capture_output=True, text=True).stdout


def main() -> int:
    args = sys.argv[1:]
    files = args[:args.index("--run")] if "--run" in args else args
    commands, command = [], None
    for arg in args[len(files):]:
        if arg == "--run":
            command = []
            commands.append(command)
        else:
            command.append(arg)
    failures, needed = [], set()
    for path in files:
        section = dynamic_section(path)
        needed.update(re.findall(r"\(NEEDED\)\s+Shared library: \[(.+?)\]", section))
        for kind, value in re.findall(r"\((RPATH|RUNPATH)\)\s+Library r(?:un)?path: \[(.*?)\]", section):
            if "" in value.split(":"):
                failures.append(f"{path}: {kind} [{value}] has an empty entry (the working directory)")
    with tempfile.TemporaryDirectory(prefix="mrtt-planted-") as planted:
        for name in needed:
            with open(f"{planted}/{name}", "w") as lib:
                lib.write("not a library\n")
        for command in commands:
            run = subprocess.run(command, cwd=planted, capture_output=True, text=True)
            if run.returncode != 0:
                failures.append(f"{' '.join(command)}, run from a folder with planted {', '.join(sorted(needed))}: "
                                f"exit {run.returncode}: {run.stderr.strip()}")
    for failure in failures:
        print(failure, file=sys.stderr)
    print(f"{len(files)} binaries, {len(needed)} libraries planted, {len(commands)} commands: "
          f"{'FAILED' if failures else 'no run path reaches the working directory'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
