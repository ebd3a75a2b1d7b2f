"""Helpers of the fault-injection tests: a real campaign, an uninterrupted reference, counts.

A campaign here is the project's rules in a scratch folder (``campaign_helpers`` of
tests/component: the component and solver rule files plus the campaign lock and state
check of ``campaign_state.smk``, under the project's workflow profile), run by the very
``snakemake`` command a user types. The reference is the same campaign run in one process
by the package's own runner (``lunarwheel component local``, shown equal to the workflow
in tests/component/test_campaign_exact.py).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "component"))

from campaign_helpers import (  # noqa: E402
    archive_target,
    comparable,
    environment,
    make_workflow,
    snakemake_command,
    zdt1_config,
)

from lunarwheel.component.local import run_campaign_local  # noqa: E402

__all__ = [
    "archive_target",
    "comparable",
    "environment",
    "make_workflow",
    "snakemake_command",
    "zdt1_config",
    "run_campaign_local",
    "component_of",
    "run",
    "start",
    "journal_keys",
    "leftover_temporaries",
    "assert_same_archive",
    "flip_bit",
    "session_pids",
    "kill_pids",
]


def component_of(folder: Path, config: dict) -> Path:
    """The campaign's component results folder."""
    return folder / "results" / config["campaign"] / "component"


def run(
    folder: Path, *targets: str, cores: int = 2, quiet: bool = True, timeout: float = 400
) -> subprocess.CompletedProcess:
    """Run the user's command to its end (whatever its exit); return it.

    ``quiet=False`` drops ``--quiet all``: Snakemake then prints what a user's terminal shows.
    """
    command = snakemake_command(cores, *targets)
    if not quiet:
        command = command[: command.index("--quiet")]
    return subprocess.run(
        command,
        cwd=folder,
        env=environment(),
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def start(folder: Path, *targets: str, cores: int = 2, log: Path | None = None) -> subprocess.Popen:
    """Start the user's command in its own session (its jobs share its process group)."""
    stream = open(log, "w") if log else subprocess.DEVNULL  # noqa: SIM115 - closed by the child's exit
    return subprocess.Popen(
        snakemake_command(cores, *targets),
        cwd=folder,
        env=environment(),
        stdout=stream,
        stderr=subprocess.STDOUT if log else subprocess.DEVNULL,
        start_new_session=True,
    )


def journal_keys(component: Path) -> list[str]:
    """The evaluation key of every real (not cached) evaluation, one per line of the journal."""
    path = component / "evaluations.log"
    lines = path.read_text().splitlines() if path.exists() else []
    return [line.split()[1] for line in lines]


def leftover_temporaries(results: Path) -> list[Path]:
    """Build folders of evaluations and temporary files of atomic writes under ``results``."""
    found = [p for p in results.rglob(".tmp-*")]
    found += [p for p in results.rglob(".*.tmp") if p.is_file()]
    return sorted(found)


def assert_same_archive(component: Path, reference: Path) -> pd.DataFrame:
    """The campaign's archive equals the reference's (measured columns aside); return it."""
    archive = pd.read_parquet(component / "archive.parquet")
    pd.testing.assert_frame_equal(comparable(archive), comparable(pd.read_parquet(reference / "archive.parquet")))
    return archive


def flip_bit(path: Path, fraction: float = 0.5) -> int:
    """Flip one bit of ``path`` in place (same size); return the byte offset."""
    data = bytearray(path.read_bytes())
    offset = int(len(data) * fraction)
    data[offset] ^= 0x10
    path.write_bytes(bytes(data))
    return offset


def session_pids(sid: int) -> list[int]:
    """Live processes of session ``sid``."""
    out = subprocess.run(["ps", "-eo", "pid=,sid="], capture_output=True, text=True).stdout
    return [int(p) for p, s in (line.split() for line in out.splitlines()) if int(s) == sid]


def kill_pids(pids, sig=signal.SIGKILL) -> None:
    """Send ``sig`` to each of ``pids`` that still lives."""
    for pid in pids:
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass


def wait_session_gone(sid: int, timeout: float = 600) -> None:
    """Wait until no process of session ``sid`` is left (orphaned jobs finish their work)."""
    deadline = time.monotonic() + timeout
    while session_pids(sid):
        if time.monotonic() > deadline:
            raise TimeoutError(f"processes of session {sid} still running")
        time.sleep(0.1)
