"""A small real campaign for the report tests, run once per session through the workflow.

Every stage runs as a user runs it - the project's rule files, the workflow profile,
Snakemake - on a budget that takes seconds: the system level on a small optimiser budget,
the component level with the analytic ZDT1 evaluator (no solver), the cell stage on the
thesis's Table 6-4 targets with one cell type and material, then the thesis comparison,
the provenance record and the page. About 2 minutes on 2 idle cores; the time limit allows
for a machine shared with other work.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
CAMPAIGN = "report-fixture"

SNAKEFILE = """\
configfile: "config.yaml"


report: "{root}/workflow/report/workflow.rst"


include: "{rules}/common.smk"
include: "{rules}/solver_helpers.smk"
include: "{rules}/system_helpers.smk"
include: "{rules}/component_helpers.smk"
include: "{rules}/cells_helpers.smk"
include: "{rules}/report_helpers.smk"
include: "{rules}/solver.smk"
include: "{rules}/system.smk"
include: "{rules}/component.smk"
include: "{rules}/cells.smk"
include: "{rules}/report.smk"


rule all:
    default_target: True
    input:
        final_outputs(config),
"""

CONFIG = {
    "campaign": CAMPAIGN,
    "system": {
        "budget": {
            "slsqp_starts": 1,
            "ga_population": 6,
            "ga_generations": 2,
            "nsga_population": 8,
            "nsga_generations": 2,
            "seed": 1,
        },
        "sweeps": {"points": 5},
    },
    "component": {"evaluator": "zdt1", "algorithm": {"population": 4, "evaluations": 8, "seed": 3}},
    "cells": {"targets": "thesis", "cell_types": ["cubic"], "materials": ["SS304"], "n_starts": 1},
}


def environment() -> dict:
    env = dict(os.environ)
    env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"
    return env


def snakemake(folder: Path, *arguments: str, timeout: float = 1500) -> subprocess.CompletedProcess:
    """Run the workflow's Snakemake in ``folder`` with the project's profile; fail the test on error."""
    done = subprocess.run(
        [str(BIN / "snakemake"), "--cores", "2", "--workflow-profile", str(ROOT / "profiles" / "default"), *arguments],
        cwd=folder,
        env=environment(),
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    if done.returncode != 0:
        pytest.fail(f"snakemake {' '.join(arguments)}: exit {done.returncode}\n{done.stderr[-5000:]}")
    return done


@pytest.fixture(scope="session")
def workflow_folder(tmp_path_factory) -> Path:
    """The folder the fixture campaign ran in (Snakefile, config.yaml, results/, .snakemake/)."""
    folder = tmp_path_factory.mktemp("report_campaign")
    (folder / "Snakefile").write_text(SNAKEFILE.format(root=ROOT, rules=ROOT / "workflow" / "rules"))
    (folder / "config.yaml").write_text(yaml.safe_dump(CONFIG))
    snakemake(folder, "--quiet", "all")
    return folder


@pytest.fixture(scope="session")
def campaign_dir(workflow_folder) -> Path:
    """results/<campaign> of the fixture campaign."""
    return workflow_folder / "results" / CAMPAIGN
