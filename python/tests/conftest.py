"""Shared fixtures. CTest (python/CMakeLists.txt) sets PYTHONPATH to the
built package, HEVSIM_PY_REFERENCE to the C++ reference program and
HEVSIM_SOURCE_DIR to the source tree."""

import glob
import os

import pytest

SOURCE_DIR = os.environ.get("HEVSIM_SOURCE_DIR",
                            os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..")))
DATA_DIR = os.path.join(SOURCE_DIR, "data")
# Every vehicle file: data/vehicles/ and the worked example(s) in data/vehicles/examples/.
VEHICLE_FILES = sorted(glob.glob(os.path.join(DATA_DIR, "vehicles", "*.json")) +
                       glob.glob(os.path.join(DATA_DIR, "vehicles", "examples", "*.json")))


@pytest.fixture(scope="session")
def vehicle_files():
    assert VEHICLE_FILES, f"no vehicle files in {DATA_DIR}/vehicles"
    return VEHICLE_FILES


@pytest.fixture(scope="session")
def reference_program():
    exe = os.environ.get("HEVSIM_PY_REFERENCE")
    if not exe or not os.path.isfile(exe):
        pytest.fail("HEVSIM_PY_REFERENCE must name the built hevsim_py_reference "
                    "(cmake --build <dir> --target hevsim_py_reference; run through ctest)")
    return exe


def pytest_sessionfinish(session, exitstatus):
    """No silent skips: a skipped test (a missing package, a missing
    environment) fails the run, since every package it could need is one
    that scripts/deps installs."""
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    skipped = reporter.stats.get("skipped", []) if reporter else []
    if skipped and session.exitstatus == 0:
        names = ", ".join(r.nodeid for r in skipped)
        reporter.write_line(f"hevsim: {len(skipped)} test(s) skipped, which counts as a failure: {names}", red=True)
        session.exitstatus = 1
