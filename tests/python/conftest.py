"""Shared fixtures for the Python module's tests: the module (ctest runs them on the package pip installed
into a virtual environment, from outside the source tree), the CLI, the shared data (tests that need it
skip, with a message, where it is absent) and an output folder."""
import json
import os
import subprocess
from pathlib import Path

import pytest

import airbrush

CLI = os.environ.get("AIRBRUSH_CLI", "")
# ctest names the folder the module must come from, so a stray copy on the path cannot pass for it.
EXPECTED_PACKAGE_DIR = os.environ.get("AIRBRUSH_EXPECTED_PACKAGE_DIR")
if EXPECTED_PACKAGE_DIR and not Path(airbrush.__file__).is_relative_to(EXPECTED_PACKAGE_DIR):
    raise pytest.UsageError(f"airbrush was imported from {airbrush.__file__}, not from {EXPECTED_PACKAGE_DIR}")
SHARED = Path(os.environ.get("AIRBRUSH_SHARED_DATA", Path(__file__).resolve().parents[3] / "shared" / "data"))


def run_cli(*args, check=True):
    """Runs the airbrush CLI; its stdout parsed as JSON when it printed any."""
    if not CLI:
        pytest.skip("AIRBRUSH_CLI is not set (run through ctest)")
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=300)
    if check:
        assert r.returncode == 0, r.stderr
    return json.loads(r.stdout) if r.stdout.strip() else None


@pytest.fixture
def out(tmp_path_factory, request):
    base = os.environ.get("AIRBRUSH_TEST_OUTPUT")
    if base:
        d = Path(base) / "python" / request.node.name
        d.mkdir(parents=True, exist_ok=True)
        return d
    return tmp_path_factory.mktemp(request.node.name)


@pytest.fixture
def shared():
    if not SHARED.is_dir():
        pytest.skip(f"{SHARED} is absent")
    return SHARED


@pytest.fixture(scope="session")
def head():
    return airbrush.Mesh.load("builtin:head")
