"""Rerun triggers are deliberate (profiles/default/config.yaml, component.smk).

On a finished campaign (run with the stand-in solver of fake_wheelsim.py):

- rebuilding the solver (a newer binary, same ``--version``) reruns nothing;
- a cosmetic edit of the rule file reruns nothing;
- new trade-off weights rerun the trade-off steps only, never an evaluation;
- a changed setting that defines the optimisation (the seed) under the same campaign name
  stops with one error naming the results folder.
"""

import os
import shutil
import subprocess
import time

import yaml
from campaign_helpers import ROOT, environment, make_workflow, run_snakemake, snakemake_command
from test_campaign_failures import FAKE


def _dry_run(folder):
    return subprocess.run(
        snakemake_command(2, "all", "-n"), cwd=folder, env=environment(), capture_output=True, text=True, timeout=120
    )


def test_what_does_and_does_not_rerun(tmp_path):
    rules = tmp_path / "rules"
    shutil.copytree(ROOT / "workflow" / "rules", rules, ignore=shutil.ignore_patterns("*.pyc"))
    solver = tmp_path / "wheelsim"
    shutil.copy(FAKE, solver)
    config = {
        "campaign": "reruns",
        "component": {
            "evaluator": "wheelsim",
            "solver": str(solver),
            "mesh": {"radial": 1, "circumferential": 8, "axial": 1},
            "algorithm": {"population": 4, "evaluations": 4, "seed": 20},
        },
    }
    folder = make_workflow(tmp_path / "wf", config, rules=rules)
    run_snakemake(folder, 2)
    assert "Nothing to be done" in _dry_run(folder).stdout

    # Rebuild the solver: same sources, same version, newer file.
    later = time.time() + 10
    os.utime(solver, (later, later))
    assert "Nothing to be done" in _dry_run(folder).stdout

    # Cosmetic edit of the rules (a comment and the spacing of a command).
    text = (rules / "component.smk").read_text()
    text = text.replace("> {log} 2>&1", ">  {log}  2>&1").replace(
        "rule evaluate_batch:", "# evaluations\nrule evaluate_batch:"
    )
    (rules / "component.smk").write_text(text)
    assert "Nothing to be done" in _dry_run(folder).stdout

    # New trade-off weights: trade-offs and figures only.
    config["component"]["tradeoffs"] = {"TO-1": [0.5, 0.25, 0.25]}
    (folder / "config.yaml").write_text(yaml.safe_dump(config))
    planned = _dry_run(folder).stdout
    assert "select_tradeoffs" in planned
    for rule in ("evaluate_batch", "ask_population", "tell_generation", "write_mesh"):
        assert f"rule {rule}:" not in planned, planned

    # Another seed is another campaign: refused, with the folder named.
    config["component"]["algorithm"]["seed"] = 21
    (folder / "config.yaml").write_text(yaml.safe_dump(config))
    refused = _dry_run(folder)
    assert refused.returncode != 0
    message = refused.stdout + refused.stderr
    assert "other component settings" in message and "results/reruns/component" in message
