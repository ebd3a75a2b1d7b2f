"""Fixtures of the wheelsim verification suite (helpers in ``wsharness.py``).

The solver is built once per session (``make -C solver``, under a lock so parallel workers
do not race); ``slow`` cases are skipped unless asked for.
"""

import os
import shutil
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

from wsharness import ASAN_BINARY, BINARY, make_solver, run_ok, write_case  # noqa: E402


def pytest_collection_modifyitems(config, items):
    """Skip ``slow`` cases unless asked for (``-m slow`` or LUNARWHEEL_SLOW=1): CI skips them,
    solver/bench/bench_wheel.py covers them."""
    markexpr = config.getoption("markexpr", default="") or ""
    if os.environ.get("LUNARWHEEL_SLOW") == "1" or ("slow" in markexpr and "not slow" not in markexpr):
        return
    skip = pytest.mark.skip(reason="slow: run with -m slow or LUNARWHEEL_SLOW=1 (covered by solver/bench)")
    here = Path(__file__).parent
    for item in items:
        if "slow" in item.keywords and here in Path(str(item.fspath)).parents:
            item.add_marker(skip)


def _private_copy(binary, tmp_path_factory):
    """Copy the fresh build aside, so a rebuild during the session cannot mix two solvers."""
    copy = tmp_path_factory.mktemp("bin") / binary.name
    shutil.copy2(binary, copy)
    return copy


@pytest.fixture(scope="session")
def wheelsim(tmp_path_factory):
    """Path of (a private copy of) the solver binary, built once per test session."""
    make_solver()
    assert BINARY.is_file(), f"make -C solver did not produce {BINARY}"
    return _private_copy(BINARY, tmp_path_factory)


@pytest.fixture(scope="session")
def wheelsim_asan(tmp_path_factory):
    """Path of (a private copy of) the AddressSanitizer/UBSan build (``make -C solver sanitize``)."""
    make_solver("sanitize")
    assert ASAN_BINARY.is_file(), f"make -C solver sanitize did not produce {ASAN_BINARY}"
    return _private_copy(ASAN_BINARY, tmp_path_factory)


@pytest.fixture
def case(tmp_path, wheelsim):
    """Write-and-run helper bound to the test's temporary folder: ``case(mesh, body) -> Run``."""

    def _case(mesh, body, name="case", **kwargs):
        deck = write_case(tmp_path / name, mesh, body)
        return run_ok(wheelsim, deck, **kwargs)

    return _case
