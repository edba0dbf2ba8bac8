"""Shared fixtures of the Python tests: they import mrtt from the build tree (PYTHONPATH, set by ctest)."""

import os
import subprocess

import pytest


@pytest.fixture
def cli_path() -> str:
    """The `mrtt` CLI built next to the module (MRTT_CLI, set by ctest)."""
    path = os.environ.get("MRTT_CLI")
    if not path:
        pytest.skip("MRTT_CLI is not set: the CLI is not built (MRTT_BUILD_APPS=OFF)")
    return path


@pytest.fixture
def cli(cli_path):
    """Runs the CLI, which must succeed, and returns its stdout."""

    def run(*args: str) -> str:
        return subprocess.run([cli_path, *args], check=True, capture_output=True, text=True).stdout

    return run
