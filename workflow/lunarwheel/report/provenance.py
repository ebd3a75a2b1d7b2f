"""Provenance of a campaign: what produced its results, recorded beside them.

``provenance.json`` (written by the workflow's last step before the page, so that the
report is rebuilt later from the results folder alone) holds:

- ``git``: the project's commit and whether the working tree had uncommitted changes;
- ``config``: the full resolved config of the run (schema defaults filled);
- ``libraries``: Python and the versions of the libraries the stages use; ``solver``: the
  output of ``wheelsim --version`` (its hash covers sources and flags);
- ``machine``: host name, platform, processor, cores and memory;
- ``jobs``: every job Snakemake ran for the campaign, from its metadata (``.snakemake/
  metadata``, one record per output file: rule, start and end time), as rule, stage,
  start and end (s since the epoch) - the stage times of the report.
"""

from __future__ import annotations

import base64
import json
import os
import platform
import subprocess
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

__all__ = ["LIBRARIES", "PROJECT_ROOT", "STAGE_OF_RULE", "collect_provenance", "snakemake_jobs", "stage_times"]

LIBRARIES = (
    "snakemake",
    "numpy",
    "pandas",
    "scipy",
    "pymoo",
    "meshio",
    "pyarrow",
    "matplotlib",
    "pyyaml",
    "jsonschema",
)

# The stage each rule belongs to (rules not listed count as "other").
STAGE_OF_RULE = {
    "build_solver": "solver",
    "optimise_system": "system",
    "compute_fronts": "system",
    "sweep_parameters": "system",
    "plot_system": "system",
    "write_campaign_settings": "component",
    "write_mesh": "component",
    "ask_population": "component",
    "evaluate_batch": "component",
    "collect_objectives": "component",
    "tell_generation": "component",
    "write_progress": "component",
    "write_archive": "component",
    "select_tradeoffs": "component",
    "rerun_tradeoff": "component",
    "write_tradeoffs": "component",
    "plot_component": "component",
    "optimise_cells": "cells",
    "plot_cells": "cells",
    "compare_thesis": "report",
    "write_provenance": "report",
    "write_report": "report",
}


def _git(root: Path) -> dict:
    def run(*args):
        done = subprocess.run(["git", *args], cwd=root, capture_output=True, text=True, timeout=30)
        return done.stdout.strip() if done.returncode == 0 else None

    commit = run("rev-parse", "HEAD")
    if commit is None:
        return {"commit": None, "dirty": None, "note": f"{root} is not a git working tree"}
    status = run("status", "--porcelain", "--untracked-files=no")
    return {"commit": commit, "dirty": bool(status), "describe": run("log", "-1", "--format=%h %cI %s")}


def _libraries() -> dict:
    found = {"python": platform.python_version()}
    for name in LIBRARIES:
        try:
            found[name] = version(name)
        except PackageNotFoundError:
            found[name] = None
    return found


def _solver(solver) -> str | None:
    if not solver or not Path(solver).is_file():
        return None
    done = subprocess.run([str(solver), "--version"], capture_output=True, text=True, timeout=30)
    return done.stdout.strip() or None


def _machine() -> dict:
    memory = None
    try:
        with open("/proc/meminfo", encoding="utf-8") as stream:
            for line in stream:
                if line.startswith("MemTotal:"):
                    memory = int(line.split()[1]) * 1024
    except OSError:
        pass
    return {
        "host": platform.node(),
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "cores": os.cpu_count(),
        "memory_bytes": memory,
    }


def snakemake_jobs(metadata_dir, campaign_dir) -> list[dict]:
    """The jobs of Snakemake's metadata whose outputs lie under ``campaign_dir``, one each.

    Snakemake keeps one record per output file, named by the file's path in base64; the
    outputs of one job share its rule, start and end time.
    """
    metadata_dir, prefix = Path(metadata_dir), Path(campaign_dir).as_posix().rstrip("/") + "/"
    jobs = {}
    # A long name is split into folders of 255 characters: the record's path joined again.
    entries = sorted(path for path in metadata_dir.rglob("*") if path.is_file()) if metadata_dir.is_dir() else []
    for entry in entries:
        try:
            output = base64.urlsafe_b64decode("".join(entry.relative_to(metadata_dir).parts)).decode("utf-8")
            with open(entry, encoding="utf-8") as stream:
                record = json.load(stream)
        except (ValueError, OSError, UnicodeDecodeError):
            continue  # not a metadata record of this Snakemake version
        if not output.startswith(prefix) or record.get("starttime") is None or record.get("endtime") is None:
            continue
        # The outputs of one job share its start; each has its own end (when it was written).
        key = (record["rule"], record["starttime"])
        job = jobs.setdefault(
            key,
            {"rule": record["rule"], "stage": STAGE_OF_RULE.get(record["rule"], "other"), "start": record["starttime"]},
        )
        job["end"] = max(job.get("end", record["endtime"]), record["endtime"])
    return sorted(jobs.values(), key=lambda job: job["start"])


def stage_times(jobs) -> list[dict]:
    """Per stage: jobs, first start, last end, span and the sum of the job durations (s)."""
    stages = {}
    for job in jobs:
        stage = stages.setdefault(job["stage"], {"stage": job["stage"], "jobs": 0, "start": job["start"], "end": 0.0})
        stage["jobs"] += 1
        stage["start"] = min(stage["start"], job["start"])
        stage["end"] = max(stage["end"], job["end"])
        stage["job_seconds"] = stage.get("job_seconds", 0.0) + (job["end"] - job["start"])
    for stage in stages.values():
        stage["span_s"] = stage["end"] - stage["start"]
    return sorted(stages.values(), key=lambda stage: stage["start"])


# The project the package was installed from (an editable install: its git working tree).
PROJECT_ROOT = Path(__file__).resolve().parents[3]


def collect_provenance(campaign_dir, config=None, solver=None, metadata_dir=".snakemake/metadata") -> dict:
    """The provenance record of ``campaign_dir`` (see the module docstring).

    ``metadata_dir`` is Snakemake's, in the folder the workflow runs in (the current one).
    """
    return {
        "campaign_dir": str(campaign_dir),
        "git": _git(PROJECT_ROOT),
        "config": config,
        "libraries": _libraries(),
        "solver": _solver(solver),
        "machine": _machine(),
        "jobs": snakemake_jobs(metadata_dir, campaign_dir),
    }
