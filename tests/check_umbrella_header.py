#!/usr/bin/env python3
"""Checks that the umbrella header include/mrtt/mrtt.hpp includes every public header, and only
headers that exist.

Usage: check_umbrella_header.py SOURCE_DIR   (the project root; exits 1 and names each one)
"""
import pathlib
import re
import sys


def main() -> int:
    include = pathlib.Path(sys.argv[1]) / "include"
    umbrella = include / "mrtt" / "mrtt.hpp"
    listed = set(re.findall(r'^\s*#\s*include\s+"(mrtt/[^"]+)"', umbrella.read_text(), re.M))
    public = {p.relative_to(include).as_posix() for p in (include / "mrtt").rglob("*.hpp")} - {"mrtt/mrtt.hpp"}
    problems = [f"mrtt.hpp omits {h}" for h in sorted(public - listed)]
    problems += [f"mrtt.hpp includes {h}, which is no public header" for h in sorted(listed - public)]
    print("\n".join(problems + [f"{len(public)} public headers, {len(problems)} problems"]))
    return int(bool(problems))


if __name__ == "__main__":
    sys.exit(main())
