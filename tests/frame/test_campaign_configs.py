"""The shipped campaigns validate, and the workflow refuses a bad config before any job.

The refusals run the real ``snakemake`` on the real Snakefile (dry run), as a user would.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from lunarwheel.config import ConfigError, load_config

ROOT = Path(__file__).resolve().parents[2]
CAMPAIGNS = sorted((ROOT / "config").glob("*.yaml"))


@pytest.mark.parametrize("path", CAMPAIGNS, ids=[path.name for path in CAMPAIGNS])
def test_shipped_campaign_is_valid(path):
    config = load_config(path)
    assert config["campaign"]
    assert {"system", "component", "cells"} <= set(config)


def _dry_run(tmp_path, text, quiet=True):
    configfile = tmp_path / "campaign.yaml"
    configfile.write_text(text)
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", *(["--quiet"] if quiet else []), "--configfile", str(configfile)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.mark.parametrize(
    ("text", "named"),
    [
        ("campaign: typo\nsystem:\n  readng: printed\n", "config key 'system.readng': unknown key"),
        (
            "campaign: negative\nsystem:\n  bounds:\n    D_w: [-0.61, 0.61]\n",
            "config key 'system.bounds.D_w.0': -0.61 is less than or equal to the minimum of 0",
        ),
        ("campaign: 'bad name/with slash'\n", "config key 'campaign'"),
    ],
)
def test_workflow_refuses_bad_config_naming_the_key(tmp_path, text, named):
    result = _dry_run(tmp_path, text)
    assert result.returncode != 0
    assert f"lunarwheel: invalid config: {named}" in result.stderr
    assert "Job stats" not in result.stdout + result.stderr  # stopped before any job


def test_load_config_refuses_typo_in_a_shipped_campaign(tmp_path):
    text = (ROOT / "config" / "config.yaml").read_text() + "\ncompnent: {}\n"
    path = tmp_path / "typo.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=r"typo\.yaml: config key 'compnent': unknown key"):
        load_config(path)


def test_default_campaign_dry_run_plans_every_stage(tmp_path):
    """The default campaign's DAG reaches every stage and the report (a fresh results folder)."""
    text = (ROOT / "config" / "config.yaml").read_text().replace("campaign: default", "campaign: dry-run-check")
    result = _dry_run(tmp_path, text, quiet=False)
    assert result.returncode == 0, result.stderr[-2000:]
    log = result.stdout + result.stderr
    for rule in ("optimise_system", "ask_population", "evaluate_batch", "tell_generation", "write_report"):
        assert rule in log
    assert not (ROOT / "results" / "dry-run-check").exists()  # a dry run writes no results
