"""Fixture of the cluster tests: a private single-node Slurm for the whole session.

Without Slurm (or not as root) every cluster test is skipped with the reason; with
LUNARWHEEL_REQUIRE_SLURM=1 (set by .ci/run, which installs Slurm) the same reason fails the
tests instead, so CI can never pass them by skipping.
"""

import os
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "component"))  # campaign_helpers, fake_wheelsim.py

from slurm_cluster import SingleNodeSlurm, unavailable_reason  # noqa: E402


@pytest.fixture(scope="session")
def slurm():
    """The running cluster (munged, slurmctld, slurmd), stopped by PID at the end.

    8 announced CPUs: the failing-solver campaign's batch job (the profile's 4 threads) runs
    beside the other tests' jobs.
    """
    reason = unavailable_reason()
    if reason:
        if os.environ.get("LUNARWHEEL_REQUIRE_SLURM") == "1":
            pytest.fail(f"LUNARWHEEL_REQUIRE_SLURM=1 but {reason}")
        pytest.skip(reason)
    with SingleNodeSlurm(cpus=8) as cluster:
        yield cluster
