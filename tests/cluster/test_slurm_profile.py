"""profiles/slurm as a file: what the cluster tests cannot see by running it."""

from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]


def _profile(name: str) -> dict:
    return yaml.safe_load((ROOT / "profiles" / name / "config.yaml").read_text())


def test_profile_repeats_the_resume_flags_of_the_default_profile():
    """It also works as --workflow-profile, which replaces profiles/default instead of adding to it."""
    slurm, default = _profile("slurm"), _profile("default")
    assert {key: slurm.get(key) for key in default} == default


def test_status_checks_stay_on_squeue_at_slurms_default_min_job_age():
    """The plugin drops squeue for sacct (which hangs without accounting) when MinJobAge
    (Slurm's default: 300 s) is below three times the initial status wait."""
    slurm = _profile("slurm")
    assert slurm["executor"] == "slurm" and slurm["slurm-status-command"] == "squeue"
    assert 3 * slurm["slurm-init-seconds-before-status-checks"] <= 300


def test_evaluations_are_batched_not_grouped():
    """Snakemake 9.27.1's --group-components below a generation runs evaluations twice
    (README, "Cluster"): the profile batches them (component.evaluations_per_job) instead,
    each batch job asking for the profile's threads."""
    slurm = _profile("slurm")
    assert not {"groups", "group-components"} & set(slurm)
    assert slurm["set-threads"]["evaluate_batch"] >= 1
    assert "evaluate_batch" not in slurm.get("set-resources", {})  # its runtime follows the batch


def _localrules(smk: Path) -> set[str]:
    lines = smk.read_text().splitlines()
    start = lines.index("localrules:") + 1
    names = set()
    for line in lines[start:]:
        if not line.startswith("    "):
            break
        names.add(line.strip().rstrip(","))
    return names


def test_light_component_steps_never_become_slurm_jobs():
    """Each Slurm job costs seconds before its step starts; the steps of a generation
    other than its evaluations take a second of Python and run beside Snakemake."""
    local = _localrules(ROOT / "workflow" / "rules" / "component.smk")
    assert {"ask_population", "collect_objectives", "tell_generation", "write_progress", "write_archive"} <= local
    assert not {"evaluate_batch", "rerun_tradeoff"} & local
