"""Helpers of the component campaign tests: a scratch workflow folder and Snakemake runs.

Each campaign test runs Snakemake in its own temporary folder with a Snakefile that
includes the component and solver rule files of the project and the project's workflow
profile (the flags a user gets), so the runs exercise exactly the rules users run.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
PROFILE = ROOT / "profiles" / "default"
BIN = Path(sys.executable).parent

SNAKEFILE = """\
configfile: "config.yaml"


include: "{rules}/common.smk"
include: "{rules}/solver_helpers.smk"
include: "{rules}/component_helpers.smk"
include: "{rules}/campaign_state.smk"
include: "{rules}/solver.smk"
include: "{rules}/component.smk"


rule all:
    input:
        component_final_outputs(config),
    default_target: True
"""

# Columns that are measured, not computed: they legitimately differ between two runs.
MEASURED = ["wall_time_s"]


def environment() -> dict:
    """The test interpreter's bin folder first on PATH (rules call the `lunarwheel` command)."""
    env = dict(os.environ)
    env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"
    return env


def make_workflow(folder: Path, config: dict, rules: Path = ROOT / "workflow" / "rules") -> Path:
    """Write the scratch Snakefile (including the rule files in ``rules``) and config.yaml."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "Snakefile").write_text(SNAKEFILE.format(rules=rules))
    (folder / "config.yaml").write_text(yaml.safe_dump(config))
    return folder


def archive_target(config: dict) -> str:
    """The archive of a campaign (the target of the loop-only tests)."""
    return f"results/{config['campaign']}/component/archive.parquet"


def snakemake_command(cores: int = 2, *targets: str) -> list[str]:
    """The user's command (plus the explicit profile, since the Snakefile is a scratch one)."""
    return [
        str(BIN / "snakemake"),
        *(targets or ["all"]),
        "--cores",
        str(cores),
        "--workflow-profile",
        str(PROFILE),
        "--quiet",
        "all",
    ]


def run_snakemake(folder: Path, cores: int = 2, *targets: str, timeout: float = 300) -> subprocess.CompletedProcess:
    """Run Snakemake to completion in ``folder``; fail the test with its log otherwise."""
    done = subprocess.run(
        snakemake_command(cores, *targets),
        cwd=folder,
        env=environment(),
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    if done.returncode != 0:
        pytest.fail(f"snakemake exit {done.returncode}\n{done.stdout[-3000:]}\n{done.stderr[-5000:]}")
    return done


def comparable(archive: pd.DataFrame) -> pd.DataFrame:
    """The archive without its measured columns."""
    return archive.drop(columns=[c for c in MEASURED if c in archive.columns])


def zdt1_config(campaign: str, population: int = 6, evaluations: int = 18, seed: int = 7, layers: int = 1) -> dict:
    """A small analytic campaign."""
    mesh = {"radial": 6} if layers == 6 else {}
    return {
        "campaign": campaign,
        "component": {
            "evaluator": "zdt1",
            "layers": layers,
            "mesh": mesh,
            "algorithm": {"population": population, "evaluations": evaluations, "seed": seed},
        },
    }


#: The quasi-static policy of the tests' 16-sided wheels, which bounce on their corners when
#: rolled faster than the real rates: the real rates, the stable step, 0.3 s of settling and 75 1/s of drive damping; the
#: objectives measured after the ramp (a fifth of each drive).
TINY_WHEEL_POLICY = {
    "maneuver": {"dt": 0.0, "compression": 1.0, "settle_time": 0.3, "ramp": 0.1, "startup": 0.0, "drive_damping": 75.0},
    "obstacle": {
        "dt": 0.0,
        "compression": 1.0,
        "settle_time": 0.3,
        "ramp": 0.4,
        "startup": 0.0,
        "drive_damping": 75.0,
        "drive_time": 2.0,
    },
}
