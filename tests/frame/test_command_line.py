"""The ``lunarwheel`` command: every stage and every command answers --help, bad input is one line.

Run through the console script ``make setup`` installs (``.venv/bin/lunarwheel``), as the
rules and a user call it. Also: a trade-off table whose strain history is missing stops the
cell stage before any fit, naming the file.
"""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from lunarwheel.cells.tradeoffs_thesis import thesis_tradeoffs
from lunarwheel.cli import main

LUNARWHEEL = Path(sys.executable).parent / "lunarwheel"
COMMANDS = {
    "system": ["all", "optimise", "fronts", "sweep", "plot"],
    "component": [
        "settings",
        "mesh",
        "ask",
        "evaluate",
        "collect",
        "tell",
        "progress",
        "archive",
        "select",
        "rerun",
        "tradeoffs",
        "plot",
        "local",
    ],
    "cells": ["optimise", "plot"],
    "evaluate": [],
    "report": ["compare", "provenance"],
}


def _run(*args, cwd=None):
    return subprocess.run([str(LUNARWHEEL), *args], capture_output=True, text=True, timeout=120, cwd=cwd)


def test_top_level_help_lists_every_stage():
    done = _run("--help")
    assert done.returncode == 0, done.stderr
    for stage in COMMANDS:
        assert f"  {stage} " in done.stdout


@pytest.mark.parametrize("stage", COMMANDS)
def test_every_stage_answers_help(stage):
    done = _run(stage, "--help")
    assert done.returncode == 0, f"lunarwheel {stage} --help: {done.stderr}"
    assert done.stdout.startswith(f"usage: lunarwheel {stage}"), done.stdout[:200]
    for name in COMMANDS[stage]:
        assert name in done.stdout


@pytest.mark.parametrize("stage", COMMANDS)
def test_every_command_answers_help(stage, capsys):
    """In-process (the same main the console script calls), one command after the other."""
    for name in COMMANDS[stage]:
        with pytest.raises(SystemExit) as exit_:
            main([stage, name, "--help"])
        assert exit_.value.code == 0
        assert capsys.readouterr().out.startswith(f"usage: lunarwheel {stage} {name}")


def test_unknown_stage_and_bad_file_are_one_line(tmp_path):
    done = _run("compnent")
    assert done.returncode == 2 and done.stderr.strip().splitlines() == [
        "lunarwheel: unknown stage 'compnent' (stages: system, component, cells, verify, evaluate, report)"
    ]
    done = _run(
        "component",
        "archive",
        "--campaign",
        str(tmp_path / "none.json"),
        "--generations",
        str(tmp_path),
        "--archive",
        "a.parquet",
        "--pareto",
        "p.parquet",
    )
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1 and "none.json" in done.stderr


def test_missing_strain_history_stops_the_cell_stage(tmp_path):
    table = thesis_tradeoffs().iloc[:1].copy()
    table["strains_maneuver"] = str(tmp_path / "ML_maneuver.strains.bin")
    table["strains_obstacle"] = str(tmp_path / "ML_obstacle.strains.bin")
    (tmp_path / "ML_obstacle.strains.bin").write_bytes(b"")
    table.to_parquet(tmp_path / "tradeoffs.parquet")
    settings = json.dumps({"targets": "campaign", "cell_types": ["cubic"], "materials": ["PP"]})
    done = _run(
        "cells",
        "optimise",
        "--settings",
        settings,
        "--tradeoffs",
        str(tmp_path / "tradeoffs.parquet"),
        "--output",
        str(tmp_path / "cells.parquet"),
    )
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    missing = tmp_path / "ML_maneuver.strains.bin"
    assert lines[-1] == f"lunarwheel cells: trade-off ML: strain history {missing} is missing"
    assert not (tmp_path / "cells.parquet").exists()
