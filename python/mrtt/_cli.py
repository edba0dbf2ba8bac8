"""The ``mrtt`` command of a pip-installed package (its console entry point): the command-line
tool the package carries in ``mrtt/bin/``, run in this process's place."""

from __future__ import annotations

import os
import pathlib
import sys


def main() -> None:
    cli = pathlib.Path(__file__).resolve().with_name("bin") / "mrtt"
    if not os.access(cli, os.X_OK):
        sys.exit(f"mrtt: this copy of the Python package carries no command line ({cli} is missing): "
                 "pip install builds one in; a CMake build has it in its build tree, apps/mrtt/mrtt")
    os.execv(cli, [sys.argv[0], *sys.argv[1:]])
