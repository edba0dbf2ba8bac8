#!/usr/bin/env python3
"""Checks the library's layers (docs/architecture.md): a file in a folder includes only headers of
its own folder or of folders below it. Private headers at the top of src/ (parallel.hpp, ...)
take the layer of the highest folder they include, so an indirect include counts too.

Usage: check_layers.py SOURCE_DIR   (the project root; exits 1 and names every violation)
"""
import pathlib
import re
import sys

LAYERS = ["model", "estimation", "problem", "quality", "assign", "resilient", "decentralized",
          "solve", "tracking", "sim", "experiment", "format", "report"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def folder_of(header: str):
    """The layer folder of an included path, "" for a top-level header, None for an outside one."""
    parts = header.removeprefix("mrtt/").split("/")
    if len(parts) == 1:
        return ""
    return parts[0] if parts[0] in LAYERS else None


def main() -> int:
    root = pathlib.Path(sys.argv[1])
    files = [p for base in (root / "include" / "mrtt", root / "src") for p in base.rglob("*.[hc]pp")]
    includes = {p: INCLUDE.findall(p.read_text()) for p in files}
    top_private = {p.name: p for p in (root / "src").glob("*.hpp")}

    def rank(header: str, seen=()):
        folder = folder_of(header)
        if folder:
            return LAYERS.index(folder)
        if folder == "" and header in top_private and header not in seen:
            inner = [rank(h, seen + (header,)) for h in includes[top_private[header]]]
            return max([r for r in inner if r is not None], default=-1)
        return -1 if folder == "" else None

    violations = []
    for path, headers in includes.items():
        relative = path.relative_to(root)
        parts = relative.parts[2:] if relative.parts[0] == "include" else relative.parts[1:]
        if len(parts) < 2 or parts[0] not in LAYERS:
            continue  # the umbrella header and the private helpers themselves
        own = LAYERS.index(parts[0])
        for header in headers:
            r = rank(header)
            if r is not None and r > own:
                violations.append(f"{relative}: {parts[0]}/ includes {header} ({LAYERS[r]}/, a layer above)")
    print("\n".join(violations + [f"{len(files)} files, {len(violations)} layer violations"]))
    return int(bool(violations))


if __name__ == "__main__":
    sys.exit(main())
