"""Campaigns on a real Slurm are as trustworthy as local ones: same archive, same resume.

Every campaign runs through ``profiles/slurm`` (executor, resources, status command, the
threads of an evaluation batch) on a private single-node Slurm (``slurm_cluster.py``), with
the evaluations one per Slurm job (``component.evaluations_per_job: 1``) or batched (the
default, a generation in one Slurm job). Each archive is compared with the package's
in-process runner on the same config (the reference the local workflow is shown equal to in
tests/component/test_campaign_exact.py), all columns but the measured wall time:

- ZDT1, one evaluation per Slurm job: Snakemake is SIGKILLed with all its processes during
  the evaluations (a lost login node); its Slurm jobs live on. Once they have ended, the
  same command finishes the campaign.
- wheelsim (a tiny real mesh), batched, the batch job on one CPU (its evaluations one after
  the other): the running batch job is cancelled with ``scancel`` once an evaluation of it
  has finished, and so is its retry, until Snakemake gives up; the same command finishes.
- a failing solver (tests/component/fake_wheelsim.py: exit 2, exit 3, hangs past the
  timeout) inside a batch job on the profile's 4 CPUs: the failures are recorded as they
  are in process, and the generation is told and archived with its good designs. This
  campaign starts with the module and runs beside the others: a campaign is a chain of
  short jobs that mostly wait on Python start-up, so the node (8 announced CPUs) has room.

In the first two, ``evaluations.log`` (one line per evaluation actually run) must name
every key of the archive exactly once: nothing finished is run twice.
"""

import shutil
import time

import pandas as pd
import pytest
from campaign_helpers import ROOT, TINY_WHEEL_POLICY, archive_target, comparable, make_workflow, zdt1_config
from slurm_campaign import (
    batch_jobs,
    kill_session,
    log_keys,
    run_campaign,
    slurm_command,
    start_campaign,
    wait_campaign,
)

from lunarwheel.component.local import run_campaign_local

SOLVER = ROOT / "solver" / "build" / "wheelsim"
FAKE = ROOT / "tests" / "component" / "fake_wheelsim.py"


def _archive(component) -> pd.DataFrame:
    return comparable(pd.read_parquet(component / "archive.parquet"))


def _assert_each_key_once(component, archive: pd.DataFrame, scenarios) -> None:
    keys = log_keys(component)
    assert len(keys) == len(set(keys)), "an evaluation was run twice"
    archived = {key for scenario in scenarios for key in archive[f"deck_hash_{scenario}"].dropna()}
    assert set(keys) == archived


def test_killed_snakemake_resumes_on_slurm(slurm, tmp_path):
    config = zdt1_config("killed", population=4, evaluations=4, seed=5)
    config["component"]["evaluations_per_job"] = 1
    folder = make_workflow(tmp_path / "wf", config)
    component = folder / "results" / "killed" / "component"
    command = slurm_command(archive_target(config))

    process, log = start_campaign(slurm, folder, command)
    deadline = time.monotonic() + 240
    while not log_keys(component):  # the first evaluation of generation 0 is done
        assert process.poll() is None, f"campaign ended before the kill\n{log.read_text()[-3000:]}"
        assert time.monotonic() < deadline, f"no evaluation after 240 s\n{log.read_text()[-3000:]}"
        time.sleep(0.2)
    kill_session(process)
    assert not (component / "gen_000" / "state.json").exists()
    slurm.wait_idle(folder)  # the killed run's jobs end on their own

    run_campaign(slurm, folder, command)
    resumed = _archive(component)
    reference = tmp_path / "reference" / "component"
    run_campaign_local(reference, config["component"])
    pd.testing.assert_frame_equal(resumed, _archive(reference))
    _assert_each_key_once(component, resumed, ["analytic"])


@pytest.mark.skipif(not SOLVER.exists(), reason="wheelsim not built (make -C solver)")
def test_cancelled_batch_job_resumes_on_slurm_with_wheelsim(slurm, tmp_path):
    component_config = {
        "evaluator": "wheelsim",
        "solver": str(SOLVER),
        "mesh": {"radial": 2, "circumferential": 16, "axial": 2},
        "quasi_static": TINY_WHEEL_POLICY,
        "algorithm": {"population": 2, "evaluations": 2, "seed": 4},
    }
    config = {"campaign": "cancelled", "component": component_config}
    folder = make_workflow(tmp_path / "wf", config)
    component = folder / "results" / "cancelled" / "component"
    # One CPU: the batch's 4 evaluations run one after the other, so it can be cancelled
    # between two of them.
    command = slurm_command(archive_target(config), options=("--set-threads", "evaluate_batch=1"))

    # Cancel the running batch job once one of its evaluations is done, then its retry
    # (the profile allows one retry) as soon as it runs, so that Snakemake stops.
    process, log = start_campaign(slurm, folder, command)
    cancelled, requests, done_before = [], [], []
    deadline = time.monotonic() + 300
    while process.poll() is None:
        assert time.monotonic() < deadline, f"campaign neither failed nor finished\n{log.read_text()[-3000:]}"
        running = [job for job in batch_jobs(slurm, folder) if job not in cancelled]
        ready = len(cancelled) == 1 or (len(cancelled) == 0 and log_keys(component))
        if running and ready:
            requests.append(slurm.request(str(running[0])))
            done_before.append(len(log_keys(component)))
            slurm.scancel(str(running[0]))
            cancelled.append(running[0])
        time.sleep(0.2)
    assert len(cancelled) == 2 and process.returncode != 0, log.read_text()[-3000:]
    assert 1 <= done_before[0] < 4, done_before  # cancelled mid-way through its evaluations
    # One CPU, 4 rounds of the timeout (120 min) + 10 min: component_batch_runtime.
    assert requests == [(1, "8:10:00")] * 2
    slurm.wait_idle(folder)

    run_campaign(slurm, folder, command)
    records = [p.name for p in (component / "gen_000" / "evals").glob("*.json")]
    assert records == ["batch_0.json"]  # the generation's 4 evaluations in one batch
    resumed = _archive(component)
    reference = tmp_path / "reference" / "component"
    run_campaign_local(reference, component_config)
    pd.testing.assert_frame_equal(resumed, _archive(reference))
    assert (resumed["status"] == "ok").all()
    _assert_each_key_once(component, resumed, ["maneuver", "obstacle"])


def _with_fake_solver(folder):
    """The fake solver at the default, relative solver path (solver/build/wheelsim)."""
    (folder / "solver" / "build").mkdir(parents=True)
    shutil.copy(FAKE, folder / "solver" / "build" / "wheelsim")
    return folder


FAILURES = {
    "evaluator": "wheelsim",
    "mesh": {"radial": 1, "circumferential": 8, "axial": 1},
    # Long enough for the stand-in solver to start on a busy machine, short for the hang.
    "simulation": {"timeout": 5.0},
    # Seed 2 gives two good runs, one failed run and one timeout.
    "algorithm": {"population": 4, "evaluations": 4, "seed": 2},
}


@pytest.fixture(scope="module", autouse=True)
def failing_solver_campaign(slurm, tmp_path_factory):
    """The failing-solver campaign, started when the module starts; checked by its test."""
    config = {"campaign": "failures", "component": FAILURES}
    folder = _with_fake_solver(make_workflow(tmp_path_factory.mktemp("failures") / "wf", config))
    process, log = start_campaign(slurm, folder, slurm_command(archive_target(config)))
    yield folder, process, log
    if process.poll() is None:
        kill_session(process)


def test_solver_failure_inside_a_slurm_job_is_a_result(slurm, failing_solver_campaign, tmp_path):
    folder, process, log = failing_solver_campaign
    wait_campaign(slurm, process, log)
    archive = _archive(folder / "results" / "failures" / "component")

    reference = _with_fake_solver(tmp_path / "reference")
    run_campaign_local(reference / "component", FAILURES, solver=str(reference / "solver" / "build" / "wheelsim"))
    pd.testing.assert_frame_equal(archive, _archive(reference / "component"))
    assert {"ok", "failed", "timeout"} <= set(archive["status"])
    bad = archive[archive["status"].isin(["failed", "timeout"])]
    assert (bad["g_run"] == 1.0).all() and bad["max_lateral_deflection"].isna().all()
    assert bad["reason"].str.len().gt(0).all()
