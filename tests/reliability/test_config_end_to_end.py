"""The config cases that used to run wrong, through the real workflow (``snakemake -n``).

Each is the default campaign (config/config.yaml) with one block changed, as a user would
write it. A bad value ends with one line naming the key before any job is planned; a
partial scenario block is planned with that scenario's own defaults, as the printed
command that writes ``campaign.json`` shows.
"""

import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]


def _dry_run(tmp_path, component: dict, name: str):
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    config["campaign"] = f"config-e2e-{name}"
    for key, value in component.items():
        config["component"][key] = value
    configfile = tmp_path / "campaign.yaml"
    # YAML as a user writes it: .nan and .inf spelled out
    configfile.write_text(yaml.safe_dump(config, sort_keys=False))
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    result = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "-p", "--configfile", str(configfile)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert not (ROOT / "results" / config["campaign"]).exists()  # a dry run writes nothing
    return result


@pytest.mark.parametrize(
    ("component", "named"),
    [
        ({"simulation": {"settle_damping": float("nan")}}, "component.simulation.settle_damping': nan is not a finite"),
        ({"simulation": {"timeout": float("nan")}}, "component.simulation.timeout': nan is not a finite"),
        ({"quasi_static": {"maneuver": {"dt": 1.0}}}, "component.quasi_static.maneuver.dt': 1.0 s would add at least"),
        ({"simulation": {"dt": 7.0e-5}}, "component.simulation.dt': no longer read; set component.quasi_static"),
    ],
    ids=["settle_damping_nan", "timeout_nan", "dt_1", "former_dt"],
)
def test_bad_values_stop_before_any_job_naming_the_key(tmp_path, component, named):
    result = _dry_run(tmp_path, component, "bad")
    assert result.returncode != 0
    errors = [line for line in result.stderr.splitlines() if line.startswith("lunarwheel: invalid config:")]
    assert len(errors) == 1 and f"config key '{named}" in errors[0], result.stderr[-2000:]
    assert "Job stats" not in result.stdout + result.stderr


def _planned_settings(output: str) -> dict:
    """The component settings in the printed command of write_campaign_settings."""
    for line in output.splitlines():
        command = line.strip().removeprefix("Shell command:").strip()
        if command.startswith("lunarwheel component settings"):
            words = shlex.split(re.sub(r"\s*>[^']*$", "", command))
            return json.loads(words[words.index("--settings") + 1])
    raise AssertionError("write_campaign_settings not planned:\n" + output[-2000:])


def test_partial_scenario_blocks_are_planned_with_their_own_defaults(tmp_path):
    component = {"scenarios": {"obstacle": {"load": 300.0, "vx": 0.1}, "maneuver": {"load": 300.0}}}
    result = _dry_run(tmp_path, component, "partial")
    assert result.returncode == 0, result.stderr[-2000:]
    scenarios = _planned_settings(result.stdout + result.stderr)["scenarios"]
    assert scenarios["obstacle"]["load"] == 300.0 and scenarios["obstacle"]["obstacle_height"] == 0.03
    assert scenarios["maneuver"]["load"] == 300.0 and scenarios["maneuver"]["vy"] == 0.3
