"""Resume is exact: a campaign killed at any moment and restarted gives the same archive.

Snakemake and all its jobs are killed with SIGKILL (the whole session, as a power loss
would) at several points: during the first evaluations, between an ask and its
evaluations, right after a tell. Each time the very same command is run again. The final
archive must equal the uninterrupted campaign's (the package's in-process runner, shown
equal to the workflow in test_campaign_exact), and no evaluation may have been run twice:
``evaluations.log`` gets one line per real evaluation, so every key appears once.
"""

import os
import signal
import subprocess
import time
from pathlib import Path

import pandas as pd
import pytest
from campaign_helpers import archive_target, comparable, environment, make_workflow, snakemake_command, zdt1_config

from lunarwheel.component.local import run_campaign_local
from lunarwheel.component.progress import MEASURED_COLUMNS


def _session_pids(sid: int) -> list[int]:
    out = subprocess.run(["ps", "-eo", "pid=,sid="], capture_output=True, text=True).stdout
    return [int(p) for p, s in (line.split() for line in out.splitlines()) if int(s) == sid]


def _kill_when(folder: Path, target: str, ready, timeout: float = 120.0) -> bool:
    """Start the campaign in its own session; SIGKILL the session once ``ready()`` holds.

    Returns False if the campaign finished before the condition was seen.
    """
    process = subprocess.Popen(
        snakemake_command(2, target),
        cwd=folder,
        env=environment(),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    deadline = time.monotonic() + timeout
    try:
        while not ready():
            if process.poll() is not None:
                return False
            if time.monotonic() > deadline:
                pytest.fail("kill condition not reached in time")
            time.sleep(0.05)
        for pid in _session_pids(process.pid):
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        process.wait()
        while _session_pids(process.pid):  # jobs of the session are gone before restarting
            time.sleep(0.05)
        return True
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()


def _log_lines(component: Path) -> list[str]:
    path = component / "evaluations.log"
    return path.read_text().splitlines() if path.exists() else []


def test_killed_campaign_resumes_exactly(tmp_path):
    config = zdt1_config("resume", population=4, evaluations=12, seed=5)
    folder = make_workflow(tmp_path / "wf", config)
    component = folder / "results" / "resume" / "component"
    target = archive_target(config)

    kill_points = [
        lambda: len(_log_lines(component)) >= 2,  # during generation 0's evaluations
        lambda: (component / "gen_001" / "population.parquet").exists(),  # between ask and evaluations
        lambda: (component / "gen_001" / "state.json").exists(),  # right after a tell
    ]
    kills = sum(_kill_when(folder, target, ready) for ready in kill_points)
    assert kills >= 2, "the campaign finished before it could be interrupted"
    progress_target = f"results/{config['campaign']}/component/progress.csv"
    done = subprocess.run(
        snakemake_command(2, target, progress_target),
        cwd=folder,
        env=environment(),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr[-3000:]

    reference = tmp_path / "reference" / "component"
    run_campaign_local(reference, config["component"])
    resumed = pd.read_parquet(component / "archive.parquet")
    pd.testing.assert_frame_equal(comparable(resumed), comparable(pd.read_parquet(reference / "archive.parquet")))

    keys = [line.split()[1] for line in _log_lines(component)]
    assert len(keys) == len(set(keys)), "a finished evaluation was run again"
    assert set(keys) == {f"key={k}" for k in resumed["deck_hash_analytic"]}
    progress = pd.read_csv(component / "progress.csv")
    assert list(progress["generation"]) == [0, 1, 2]
    reference_progress = pd.read_csv(reference / "progress.csv")
    pd.testing.assert_frame_equal(
        progress.drop(columns=list(MEASURED_COLUMNS)),
        reference_progress.drop(columns=list(MEASURED_COLUMNS)),
        check_exact=True,
    )
