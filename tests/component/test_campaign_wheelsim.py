"""The campaign on the real solver: plausible objectives, a non-trivial front, trade-offs.

A small campaign (coarse mesh, two generations) runs every rule of the component stage
with wheelsim, figures included. Checks, from physics rather than pinned numbers:

- at least 3 non-dominated designs;
- RMS contact area between 0 and the wheel's projected area b_w x D_w; lateral deflection
  and the tread's torsional displacement (angle x D_w/2) below the radial gap between hub
  and tread, (D_w - D_h)/2 - a wheel cannot deflect further than its own thickness;
- each trade-off is re-run with strains on: the element strain history is readable, has
  one label per hexahedron, and the re-run reproduces the archived objectives exactly
  (the strain output does not change the physics);
- ``tradeoffs.parquet`` has the columns the cell stage reads.

The embedded default config (config/config.yaml) is run the same way in the slow test,
covered by tests/bench/bench_campaign.py.
"""

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from campaign_helpers import ROOT, TINY_WHEEL_POLICY, make_workflow, run_snakemake

from lunarwheel.component.design_space import variable_names
from lunarwheel.wheelsim.strains import read_strain_history

SOLVER = ROOT / "solver" / "build" / "wheelsim"
pytestmark = pytest.mark.skipif(not SOLVER.exists(), reason="wheelsim not built (make -C solver)")

# The component section the embedded default campaign uses when config/config.yaml has none.
DEFAULT_COMPONENT = {
    "evaluator": "wheelsim",
    "mesh": {"radial": 2, "circumferential": 96, "axial": 4},
    "tread_band": {"enabled": False},
    "quasi_static": {"maneuver": {"dt": 0.0, "settle_time": 0.2}, "obstacle": {"dt": 0.0, "settle_time": 0.2}},
    "algorithm": {"population": 10, "evaluations": 40, "seed": 1},
}


def _check_campaign(folder: Path, campaign: str, component: dict) -> None:
    base = folder / "results" / campaign / "component"
    archive = pd.read_parquet(base / "archive.parquet")
    pareto = pd.read_parquet(base / "pareto.parquet")
    d_w, b_w, d_h = 0.61, 0.254, 0.3
    gap = (d_w - d_h) / 2.0
    assert len(pareto) >= 3, archive[["status", "reason"]].to_string()
    assert (pareto["status"] == "ok").all()
    assert ((pareto["rms_contact_area"] > 0) & (pareto["rms_contact_area"] < b_w * d_w)).all()
    assert (pareto["max_lateral_deflection"].abs() < gap).all()
    assert (pareto["max_torsional_deflection"].abs() * d_w / 2.0 < gap).all()
    assert archive["solver_version"].dropna().str.startswith("wheelsim ").all()

    tradeoffs = pd.read_parquet(base / "tradeoffs.parquet")
    assert list(tradeoffs["tradeoff"]) == ["ML", "MA", "MT", "TO-1", "TO-2", "TO-3"]
    expected = [
        "tradeoff",
        *variable_names(1),
        "max_lateral_deflection",
        "rms_contact_area",
        "max_torsional_deflection",
        "strains_maneuver",
        "strains_obstacle",
    ]
    assert set(expected) <= set(tradeoffs.columns)
    ml = tradeoffs.set_index("tradeoff").loc["ML"]
    assert ml["max_lateral_deflection"] == archive.loc[archive["status"] == "ok", "max_lateral_deflection"].min()
    with open(base / "mesh" / "mesh.json") as stream:
        n_hex = json.load(stream)["n_hexahedra"]
    for _, row in tradeoffs.iterrows():
        for scenario in ("maneuver", "obstacle"):
            times, labels, strains = read_strain_history(folder / row[f"strains_{scenario}"])
            assert len(labels) == n_hex and strains.shape[1:] == (n_hex, 6) and len(times) > 2
            assert np.isfinite(strains).all()
        record = json.loads((base / "tradeoffs" / f"{row['tradeoff']}_maneuver.json").read_text())
        assert record["max_lateral_deflection"] == row["max_lateral_deflection"]
    for figure in ("objective_planes", "tradeoff_objectives", "hypervolume"):
        assert (base / "figures" / f"{figure}.png").stat().st_size > 1000


def test_small_campaign_on_wheelsim(tmp_path):
    """A tiny wheel (2 x 16 x 2, no band) at the real rates (``TINY_WHEEL_POLICY``): a
    16-sided wheel rolled 4 times faster bounces on its corners (the ground carried 0.23 to
    0.62 of the load over the manoeuvre's measured part, runs the solver rightly refuses)."""
    component = {
        "evaluator": "wheelsim",
        "solver": str(SOLVER),
        "mesh": {"radial": 2, "circumferential": 16, "axial": 2},
        "quasi_static": TINY_WHEEL_POLICY,
        "algorithm": {"population": 6, "evaluations": 12, "seed": 4},
    }
    folder = make_workflow(tmp_path / "wf", {"campaign": "small", "component": component})
    run_snakemake(folder, 2, timeout=600)
    _check_campaign(folder, "small", component)


@pytest.mark.slow
def test_default_campaign_on_wheelsim(tmp_path, request):
    if "slow" not in (request.config.getoption("markexpr") or ""):
        pytest.skip("several minutes on the real solver: run with -m slow")
    with open(ROOT / "config" / "config.yaml") as stream:
        config = yaml.safe_load(stream) or {}
    component = dict(config.get("component") or DEFAULT_COMPONENT)
    component["solver"] = str(SOLVER)
    folder = make_workflow(tmp_path / "wf", {"campaign": "default", "component": component})
    run_snakemake(folder, 2, timeout=1800)
    _check_campaign(folder, "default", component)
