"""Shared fixtures of the Python binding's tests (ctest python.Bindings sets the environment)."""

import os
import pathlib
import subprocess

import pytest

import covnav

SOURCE_ROOT = pathlib.Path(__file__).resolve().parents[2]


def _in_ci():
    return os.environ.get("CI") in ("true", "1")


def _program(variable):
    path = os.environ.get(variable)
    if not path:
        pytest.skip(f"${variable} is not set (ctest python.Bindings sets it)")
    return path


@pytest.fixture(scope="session")
def cli():
    """The covnav command line."""
    return _program("COVNAV_CLI")


@pytest.fixture(scope="session")
def reference():
    """Runs tests/python/cpp_reference.cpp with string arguments; returns its stdout."""
    path = _program("COVNAV_PYTHON_REFERENCE")

    def run(*args):
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True, check=False)
        assert done.returncode == 0, done.stderr
        return done.stdout

    return run


@pytest.fixture(scope="session")
def eth_file():
    """biwi_eth's test file of the shared ETH/UCY data (skipped without it, failed in CI)."""
    root = covnav.data_root()
    path = pathlib.Path(root or "", "eth", "test", "biwi_eth.txt")
    if not root or not path.is_file():
        if _in_ci():
            pytest.fail("the ETH/UCY data is missing (set COVNAV_DATA)")
        pytest.skip("the ETH/UCY data is missing (set COVNAV_DATA)")
    return str(path)
