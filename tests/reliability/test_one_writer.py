"""One campaign, one writer: a second Snakemake is refused, a killed one's lock taken over.

The lock is ``results/<campaign>/.lock`` (lunarwheel.campaign_lock), held by the Snakemake
that runs the jobs. A second ``snakemake`` on the same campaign must stop at once naming
the holder (pid, host, start time) and leave the first run's work alone: the archive is
the uninterrupted one's and no evaluation runs twice. After a ``kill -9`` of Snakemake
alone (its running jobs go on as orphans) the same command takes the lock over, waits for
the orphans' evaluations instead of running them again, and leaves no temporary folder.
"""

import json
import signal
import socket
import time

import pytest
from fault_campaign import (
    archive_target,
    assert_same_archive,
    component_of,
    journal_keys,
    kill_pids,
    leftover_temporaries,
    make_workflow,
    run,
    run_campaign_local,
    start,
    wait_session_gone,
    zdt1_config,
)

# 25 generations: the first run must outlast a second Snakemake's start and a dry run
# (a generation of ZDT1 costs about a second, its light steps run inside Snakemake).
CONFIG = zdt1_config("writer", population=4, evaluations=100, seed=9)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    component = tmp_path_factory.mktemp("reference") / "component"
    run_campaign_local(component, CONFIG["component"])
    return component


def _wait_for(condition, process, timeout=120.0):
    deadline = time.monotonic() + timeout
    while not condition():
        if process.poll() is not None:
            pytest.fail(f"the campaign ended (exit {process.returncode}) before the condition held")
        if time.monotonic() > deadline:
            pytest.fail("condition not reached in time")
        time.sleep(0.05)


def _holder(folder):
    path = folder / "results" / CONFIG["campaign"] / ".lock"
    text = path.read_text() if path.exists() else ""
    return json.loads(text) if text.strip() else None


def _check_result(folder, reference):
    component = component_of(folder, CONFIG)
    archive = assert_same_archive(component, reference)
    keys = journal_keys(component)
    assert len(keys) == len(set(keys)), "an evaluation was run twice"
    assert set(keys) == {f"key={k}" for k in archive["deck_hash_analytic"]}
    assert leftover_temporaries(folder / "results") == []


def test_second_snakemake_is_refused_at_once(tmp_path, reference):
    folder = make_workflow(tmp_path / "wf", CONFIG)
    first = start(folder, archive_target(CONFIG), log=tmp_path / "first.log")
    try:
        _wait_for(lambda: _holder(folder) is not None, first)
        holder = _holder(folder)
        assert holder["pid"] == first.pid and holder["host"] == socket.gethostname()
        began = time.monotonic()
        second = run(folder, archive_target(CONFIG))
        refused_after = time.monotonic() - began
        # A dry run only reads the campaign: it takes no lock and is not refused.
        dry = run(folder, archive_target(CONFIG), "-n")
        assert first.poll() is None, "the first run must still be running to test the refusal"
        assert first.wait(timeout=400) == 0, (tmp_path / "first.log").read_text()[-3000:]
    finally:
        if first.poll() is None:
            kill_pids([first.pid])
    assert second.returncode == 1
    message = second.stderr.strip().splitlines()[-1]
    assert message.startswith(f"lunarwheel: results/{CONFIG['campaign']} is being written by another run")
    assert f"pid {first.pid} on {socket.gethostname()}, started " in message
    assert refused_after < 60.0
    assert dry.returncode == 0 and "being written by another run" not in dry.stderr, dry.stderr[-2000:]
    _check_result(folder, reference)
    assert _holder(folder) is None, "a clean exit empties the lock file"


def test_killed_snakemakes_lock_is_taken_over(tmp_path, reference):
    folder = make_workflow(tmp_path / "wf", CONFIG)
    component = component_of(folder, CONFIG)
    first = start(folder, archive_target(CONFIG))
    try:
        _wait_for(lambda: len(journal_keys(component)) >= 1 and _holder(folder) is not None, first)
        kill_pids([first.pid], signal.SIGKILL)  # Snakemake only: its jobs run on
        first.wait()
        resumed = run(folder, archive_target(CONFIG))
    finally:
        wait_session_gone(first.pid)
    assert resumed.returncode == 0, resumed.stderr[-4000:]
    assert f"took over the lock of results/{CONFIG['campaign']}/.lock from pid {first.pid} on " in resumed.stderr
    assert "which is no longer running" in resumed.stderr
    _check_result(folder, reference)
