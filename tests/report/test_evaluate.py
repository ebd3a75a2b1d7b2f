"""``lunarwheel evaluate``: one wheel through the campaign's decks and solver.

The thesis's MT design (Table 6-4) is evaluated twice - by the command, and by the
campaign's own path (a population row, ``evaluate_design`` through the evaluation cache,
``generation_objectives``) - and the objectives must be the same floats, bit for bit: the
command adds nothing of its own between the design and the objectives. The command also
writes the run's ParaView frames.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import meshio
import numpy as np
import pandas as pd
import pytest
import yaml

from lunarwheel.cells.tradeoffs_thesis import thesis_tradeoffs
from lunarwheel.component.cache import EvaluationCache
from lunarwheel.component.design_space import BASE_NAMES, bounds, to_physical
from lunarwheel.component.evaluate import evaluate_design
from lunarwheel.component.mesh import write_wheel_mesh
from lunarwheel.component.objectives import generation_objectives
from lunarwheel.component.settings import component_settings

ROOT = Path(__file__).resolve().parents[2]
SOLVER = ROOT / "solver" / "build" / "wheelsim"
BIN = Path(sys.executable).parent
# The default campaign's settings on a coarser mesh (the comparison is exact at any mesh),
# with the objectives at the real rates: a 24-sided wheel rolled 4 times faster bounces on
# its corners (an untrusted run, which the solver refuses).
COMPONENT = {
    "evaluator": "wheelsim",
    "mesh": {"radial": 2, "circumferential": 24, "axial": 2},
    "quasi_static": {
        "maneuver": {
            "dt": 0.0,
            "compression": 1.0,
            "settle_time": 0.3,
            "ramp": 0.1,
            "startup": 0.0,
            "drive_damping": 75.0,
        },
        "obstacle": {"dt": 0.0, "settle_time": 0.3, "drive_damping": 75.0},
    },
    "tradeoffs": {"frames": 3},
}

pytestmark = pytest.mark.skipif(not SOLVER.exists(), reason="wheelsim is not built (make solver)")


def _mt_design(settings):
    """Table 6-4's MT material as the campaign would hold it: normalised, then physical."""
    mt = thesis_tradeoffs().set_index("tradeoff").loc["MT"]
    lower, upper = bounds(settings["design_space"], 1)
    x = (np.array([float(mt[name]) for name in BASE_NAMES]) - lower) / (upper - lower)
    assert ((x >= 0.0) & (x <= 1.0)).all(), "Table 6-4's MT lies outside the design space"
    return x, to_physical(x, settings["design_space"], 1)


def _campaign_objectives(settings, x, folder):
    population = pd.DataFrame(
        {"generation": [0], "index": [0], "design_id": ["mt"], **{f"x_{k:02d}": [v] for k, v in enumerate(x)}}
    )
    population.to_parquet(folder / "population.parquet", index=False)
    write_wheel_mesh(settings, folder / "mesh.inp", folder / "mesh.json")
    cache = EvaluationCache(folder / "evals", folder / "evaluations.log")
    records = [
        evaluate_design(
            settings,
            folder / "population.parquet",
            0,
            scenario,
            cache,
            str(SOLVER),
            folder / "mesh.inp",
            folder / "mesh.json",
        )
        for scenario in ("maneuver", "obstacle")
    ]
    return generation_objectives(settings, population, records).iloc[0]


def test_evaluate_gives_the_campaigns_objectives_bit_for_bit_and_writes_frames(tmp_path):
    config = {"campaign": "evaluate-check", "component": COMPONENT}
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    settings = component_settings(COMPONENT)
    x, physical = _mt_design(settings)
    (tmp_path / "mt.yaml").write_text(yaml.safe_dump({"material": physical}))
    done = subprocess.run(
        [
            str(BIN / "lunarwheel"),
            "evaluate",
            "mt.yaml",
            "--config",
            "config.yaml",
            "--solver",
            str(SOLVER),
            "--out",
            "mt",
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr
    assert "max torsional deflection:" in done.stdout
    result = json.loads((tmp_path / "mt" / "objectives.json").read_text())
    assert result["status"] == "ok" and result["design"] == physical

    (tmp_path / "campaign").mkdir()
    campaign = _campaign_objectives(settings, x, tmp_path / "campaign")
    assert campaign["status"] == "ok"
    for name in ("max_lateral_deflection", "rms_contact_area", "inverse_rms_contact_area", "max_torsional_deflection"):
        assert result[name] == float(campaign[name]), name  # exact equality: the same floats
    assert [result[f"F_{k}"] for k in range(3)] == [float(campaign[f"F_{k}"]) for k in range(3)]
    assert all(math.isfinite(result[f"F_{k}"]) and result[f"F_{k}"] > 0 for k in range(3))

    for scenario in ("maneuver", "obstacle"):
        frames = sorted((tmp_path / "mt" / scenario).glob("frame_*.vtu"))
        assert (tmp_path / "mt" / scenario / "frames.pvd").is_file() and len(frames) >= 2
        assert len(meshio.read(frames[-1]).points) == json.loads((tmp_path / "mt" / "mesh.json").read_text())["n_nodes"]


def test_evaluate_refuses_a_bad_design_file_in_one_line(tmp_path):
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump({"material": {"rho_rel": 0.2}}))
    done = subprocess.run(
        [str(BIN / "lunarwheel"), "evaluate", "bad.yaml", "--config", str(ROOT / "config" / "config.yaml")],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 2
    assert done.stderr.strip().splitlines() == [
        "lunarwheel evaluate: bad.yaml: material: missing 'E_xx' (needs " + ", ".join(BASE_NAMES) + ")"
    ]
    assert not (tmp_path / "results").exists()  # nothing half written
