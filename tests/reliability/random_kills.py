"""Random SIGKILLs across one default-like campaign, each followed by the same command.

The campaign is the default one's component stage (``config/config.yaml``: the wheelsim
evaluator, its two scenarios, population 10, seed 1) up to its archive, on a coarser mesh
and with 30 evaluations (``--full``: the default's own mesh and 40 evaluations).
At twenty moments spread over the campaign (each after a random number of finished
evaluations, plus a random delay) one of three things is killed with SIGKILL: Snakemake
alone (its running jobs go on as orphans), one running solver (the job fails and
Snakemake retries it), or Snakemake's whole process group (a power loss). After a Snakemake or group kill
the very same command is started again at once; after a solver kill the run goes on. At
the end the archive must equal that of the same campaign run uninterrupted (the
package's in-process runner, with its own cache), no evaluation may appear twice in
``evaluations.log`` and no temporary folder or file may be left.

Run as a script it prints what it did and measured::

    .venv/bin/python tests/reliability/random_kills.py --kills 20 --seed 1 --out /tmp/kills [--full]

``test_random_kills.py`` runs it the same way (marked slow).
"""

from __future__ import annotations

import argparse
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))

from fault_campaign import (  # noqa: E402
    archive_target,
    assert_same_archive,
    component_of,
    journal_keys,
    kill_pids,
    leftover_temporaries,
    make_workflow,
    run_campaign_local,
    start,
    wait_session_gone,
)

ROOT = Path(__file__).resolve().parents[2]
SOLVER = ROOT / "solver" / "build" / "wheelsim"
KINDS = ("snakemake", "solver", "group")


def default_like_config(full: bool = False, campaign: str = "kills") -> dict:
    """The default campaign's component block (solver by its absolute path).

    Unless ``full``, on a coarser mesh (2 x 16 x 2 elements instead of 2 x 96 x 4) and
    with 30 evaluations instead of 40: the same evaluator, scenarios, population, seed and
    workflow, at a fraction of the solver time, so that twenty kills fit a test run. The
    coarse wheel drives at the real rates with 0.3 s of settling and 75 1/s of drive
    damping, the objectives from the end of the ramp: a 16-sided wheel rolled 4 times
    faster bounces on its corners, runs the solver refuses as untrusted.
    """
    default = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    component = {**default["component"], "solver": str(SOLVER)}
    if not full:
        component["mesh"] = {"radial": 2, "circumferential": 16, "axial": 2}
        component["algorithm"] = {**component["algorithm"], "evaluations": 30}
        coarse = {"dt": 0.0, "compression": 1.0, "settle_time": 0.3, "startup": 0.0, "drive_damping": 75.0}
        component["quasi_static"] = {"maneuver": {**coarse, "ramp": 0.1}, "obstacle": {**coarse, "ramp": 0.1}}
    return {"campaign": campaign, "component": component}


def _solver_pids(sid: int) -> list[int]:
    out = subprocess.run(["ps", "-eo", "pid=,sid=,args="], capture_output=True, text=True).stdout
    pids = []
    for line in out.splitlines():
        pid, session, *args = line.split(maxsplit=2)
        if int(session) == sid and args and args[0].split()[0] == str(SOLVER):
            pids.append(int(pid))
    return pids


def _sleep_while_running(process, seconds: float) -> bool:
    """Sleep up to ``seconds``; return False if the run ended meanwhile."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if process.poll() is not None:
            return False
        time.sleep(0.05)
    return process.poll() is None


def random_kills(folder: Path, config: dict, kills: int = 20, seed: int = 1, say=print) -> dict:
    """Kill the campaign in ``folder`` ``kills`` times at random and resume it; return the figures.

    Raises AssertionError if the final archive, the journal or the folder is not right.
    """
    rng = random.Random(seed)
    component = component_of(folder, config)
    target = archive_target(config)
    # Kill points spread over the campaign: after a random number of finished
    # evaluations (of at most 2 x the budget, less the never-run infeasible designs), plus
    # a random delay, so that asks, evaluations, collects and tells are all hit.
    runs_expected = 2 * config["component"]["algorithm"]["evaluations"]
    points = sorted(rng.uniform(0, 0.8 * runs_expected) for _ in range(kills))
    sessions, done, runs = [], [], 0
    process = None
    began = time.monotonic()
    for point in points:
        kind = rng.choice(KINDS)
        delay = rng.uniform(0.0, 4.0)
        while True:
            if process is None or process.poll() is not None:
                if process is not None and process.returncode == 0:
                    break  # the campaign ended before this kill
                process = start(folder, target, log=folder / f"snakemake-{runs}.log")
                sessions.append(process.pid)
                runs += 1
            if len(journal_keys(component)) >= point:
                break
            time.sleep(0.05)
        if process.returncode == 0 or not _sleep_while_running(process, delay):
            continue
        if kind == "solver":
            deadline = time.monotonic() + 30
            while not (pids := _solver_pids(process.pid)) and time.monotonic() < deadline and process.poll() is None:
                time.sleep(0.05)
            if not pids:
                continue
            kill_pids([rng.choice(pids)])
        elif kind == "snakemake":
            kill_pids([process.pid])
            process.wait()
        else:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
            wait_session_gone(process.pid)
        done.append(kind)
        say(
            f"kill {len(done)}: {kind} at {time.monotonic() - began:.1f} s "
            f"({len(journal_keys(component))} evaluations done)"
        )
    for attempt in range(3):
        if process.poll() is None:
            process.wait()
        if process.returncode == 0:
            break
        process = start(folder, target, log=folder / f"snakemake-{runs}.log")
        sessions.append(process.pid)
        runs += 1
    assert process.returncode == 0, (folder / f"snakemake-{runs - 1}.log").read_text()[-3000:]
    for sid in sessions:
        wait_session_gone(sid)
    campaign_time = time.monotonic() - began

    reference = folder.parent / "reference" / "component"
    shutil.rmtree(reference, ignore_errors=True)
    run_campaign_local(reference, config["component"])
    archive = assert_same_archive(component, reference)
    keys = journal_keys(component)
    twice = sorted({k for k in keys if keys.count(k) > 1})
    assert not twice, f"evaluations run twice: {twice}"
    run_keys = {f"key={k}" for s in ("maneuver", "obstacle") for k in archive[f"deck_hash_{s}"].dropna()}
    assert set(keys) == run_keys, "the journal holds other evaluations than the archive"
    # The solver's verdict reaches the archive: an ok run failed no check.
    ok = archive[archive["status"] == "ok"]
    for scenario in ("maneuver", "obstacle"):
        assert ok[f"failure_{scenario}"].isna().all() and (ok[f"failed_checks_{scenario}"] == "").all()
    leftovers = leftover_temporaries(folder / "results")
    assert leftovers == [], leftovers
    figures = {
        "kills": len(done),
        "by_kind": {kind: done.count(kind) for kind in KINDS},
        "snakemake_runs": runs,
        "evaluations_logged": len(keys),
        "campaign_s": round(campaign_time, 1),
        "archive_rows": len(archive),
    }
    say(json.dumps(figures))
    return figures


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kills", type=int, default=20)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", required=True, help="scratch folder (emptied first)")
    parser.add_argument("--full", action="store_true", help="the default campaign's own mesh and budget")
    args = parser.parse_args(argv)
    out = Path(args.out)
    shutil.rmtree(out, ignore_errors=True)
    config = default_like_config(args.full)
    folder = make_workflow(out / "wf", config)
    figures = random_kills(folder, config, args.kills, args.seed)
    return 0 if figures["kills"] == args.kills else 1


if __name__ == "__main__":
    sys.exit(main())
