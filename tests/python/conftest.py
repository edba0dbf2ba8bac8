"""Shared fixtures of the Python tests: they import mrtt from the build tree (PYTHONPATH, set by ctest)."""

import os
import subprocess

import pytest


@pytest.fixture
def cli():
    """Runs the `mrtt` CLI built next to the module (MRTT_CLI) and returns its stdout."""
    path = os.environ.get("MRTT_CLI")
    if not path:
        pytest.skip("MRTT_CLI is not set: the CLI is not built (MRTT_BUILD_APPS=OFF)")

    def run(*args: str) -> str:
        return subprocess.run([path, *args], check=True, capture_output=True, text=True).stdout

    return run
