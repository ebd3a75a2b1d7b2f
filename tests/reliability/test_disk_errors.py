"""A full disk is named: the path and "No space left on device", in the job log and on the terminal.

The evaluation cache of a real ZDT1 campaign is put on a tmpfs too small for it (a real
full disk: the kernel's ENOSPC, nothing injected). The run must stop with the cause and
the file in the failed job's log and in Snakemake's own output, lose no finished work,
and, once there is room again, the same command must finish with the uninterrupted
campaign's archive, no evaluation run twice and no temporary folder left. Mounting needs
root (as in CI, .ci/run); elsewhere the test is skipped, saying so.
"""

import subprocess

import pytest
from fault_campaign import (
    archive_target,
    assert_same_archive,
    component_of,
    journal_keys,
    leftover_temporaries,
    make_workflow,
    run,
    run_campaign_local,
    zdt1_config,
)

CONFIG = zdt1_config("diskfull", population=4, evaluations=12, seed=3)


def _mount(path, size):
    return subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(path)], capture_output=True)


def test_full_disk_is_named_and_the_campaign_resumes(tmp_path):
    folder = make_workflow(tmp_path / "wf", CONFIG)
    evals = component_of(folder, CONFIG) / "evals"
    evals.mkdir(parents=True)
    mounted = _mount(evals, "12k")  # three 4 KiB pages: the first entries fill it
    if mounted.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs (needs root): {mounted.stderr.decode().strip()}")
    try:
        full = run(folder, archive_target(CONFIG), quiet=False)
        assert full.returncode == 1
        logs = list((folder / "results" / "diskfull" / "logs" / "evaluate_batch").rglob("*.log"))
        named = [p.read_text() for p in logs if "No space left on device" in p.read_text()]
        assert named, "no job log names the cause"
        assert all("results/diskfull/component/evals/" in text for text in named), named[0]
        terminal = full.stdout + full.stderr
        assert "[Errno 28] No space left on device: 'results/diskfull/component/evals/" in terminal, terminal[-3000:]
        done_before = journal_keys(component_of(folder, CONFIG))

        subprocess.run(["mount", "-o", "remount,size=4m", str(evals)], check=True)
        resumed = run(folder, archive_target(CONFIG))
        assert resumed.returncode == 0, resumed.stderr[-3000:]
        reference = tmp_path / "reference" / "component"
        run_campaign_local(reference, CONFIG["component"])
        archive = assert_same_archive(component_of(folder, CONFIG), reference)
        keys = journal_keys(component_of(folder, CONFIG))
        assert keys[: len(done_before)] == done_before, "finished work was kept"
        assert len(keys) == len(set(keys)) and set(keys) == {f"key={k}" for k in archive["deck_hash_analytic"]}
        assert leftover_temporaries(folder / "results") == []
    finally:
        subprocess.run(["umount", str(evals)], capture_output=True)
