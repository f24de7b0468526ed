"""Shared helpers of the unbolt pytest suite (run by CTest with PYTHONPATH=<build>/python, UNBOLT_CLI set)."""
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    """Runs the unbolt executable (UNBOLT_CLI): cli("plan", "--scenario", ...) -> CompletedProcess."""
    exe = os.environ.get("UNBOLT_CLI")
    if not exe:
        pytest.fail("UNBOLT_CLI is not set: run the suite through ctest (python.* tests)")

    def run(*args):
        return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, timeout=120)

    return run
