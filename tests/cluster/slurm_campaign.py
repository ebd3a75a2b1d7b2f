"""Running a scratch campaign through profiles/slurm, the way a user on a login node does.

The command is the README's (``snakemake --profile profiles/slurm``) plus the explicit
default workflow profile, since the Snakefile is a scratch one outside the project.
Snakemake's output goes to ``snakemake-N.log`` in the campaign folder (one per run).
"""

from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

import pytest
from campaign_helpers import BIN, ROOT, environment

__all__ = [
    "SLURM_PROFILE",
    "DEFAULT_PROFILE",
    "slurm_command",
    "start_campaign",
    "wait_campaign",
    "run_campaign",
    "kill_session",
    "batch_jobs",
    "log_keys",
]

SLURM_PROFILE = ROOT / "profiles" / "slurm"
DEFAULT_PROFILE = ROOT / "profiles" / "default"


def slurm_command(*targets: str, options: tuple[str, ...] = ()) -> list[str]:
    """``snakemake TARGETS --profile profiles/slurm`` (with the workflow profile)."""
    return [
        str(BIN / "snakemake"),
        *targets,
        "--profile",
        str(SLURM_PROFILE),
        "--workflow-profile",
        str(DEFAULT_PROFILE),
        *options,
    ]


def _next_log(folder: Path) -> Path:
    number = 1
    while (folder / f"snakemake-{number}.log").exists():
        number += 1
    return folder / f"snakemake-{number}.log"


def start_campaign(cluster, folder: Path, command: list[str]) -> tuple[subprocess.Popen, Path]:
    """Start Snakemake in its own session (so a kill takes it and only it)."""
    log = _next_log(folder)
    with open(log, "wb") as stream:
        process = subprocess.Popen(
            command,
            cwd=folder,
            env={**cluster.env, "PATH": environment()["PATH"]},
            stdout=stream,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
    return process, log


def wait_campaign(cluster, process: subprocess.Popen, log: Path, timeout: float = 400) -> None:
    """Wait for a started campaign; fail the test with Snakemake's log and the queue unless it succeeds."""
    try:
        code = process.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        kill_session(process)
        pytest.fail(
            f"snakemake on Slurm did not finish in {timeout:g} s; queue {cluster.active_jobs()}\n"
            f"{log.read_text()[-5000:]}"
        )
    if code != 0:
        pytest.fail(f"snakemake on Slurm exit {code}\n{log.read_text()[-5000:]}")


def run_campaign(cluster, folder: Path, command: list[str], timeout: float = 400) -> float:
    """Run to completion (see wait_campaign); returns the seconds it took."""
    start = time.monotonic()
    process, log = start_campaign(cluster, folder, command)
    wait_campaign(cluster, process, log, timeout)
    return time.monotonic() - start


def kill_session(process: subprocess.Popen) -> None:
    """SIGKILL Snakemake and everything of its session (a lost login node); its Slurm jobs live on."""
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    process.wait()


def batch_jobs(cluster, folder: Path, state: str = "RUNNING") -> list[int]:
    """Slurm job ids of the campaign's evaluate_batch jobs in ``state``, oldest first.

    The plugin's job comment (squeue's %k) starts with ``rule_<rule name>``.
    """
    return sorted(
        int(job)
        for job, job_state, comment, _ in cluster.active_jobs(folder)
        if comment.startswith("rule_evaluate_batch") and job_state == state
    )


def log_keys(component: Path) -> list[str]:
    """Evaluation keys of ``evaluations.log``: one line per evaluation actually run."""
    path = component / "evaluations.log"
    if not path.exists():
        return []
    return [line.split()[1].removeprefix("key=") for line in path.read_text().splitlines()]
