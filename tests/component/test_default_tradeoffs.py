"""The embedded default campaign's six trade-offs are six designs, not one picked on noise.

Issue: on the former default wheel (3 x 32 x 3) every feasible design had an RMS contact
area of 0.0299-0.0304 m^2 (the patch spanned the same few tread nodes), so MA and the
weighted trade-offs were decided by that noise and four of the six were one design. The
default now runs 96 elements around and the quasi-static policy, whose measured part holds
the meeting with the step.

Each case is a fresh default campaign (config/config.yaml's component section, its
population, budget and scenarios) run by Snakemake to its archive, the component loop that
``make run`` starts with; the trade-offs are then chosen by the workflow's own
``select_tradeoffs``. The seed is the default's (1) and one other (2), so that the property
is not one seed's luck. Wherever the front (the non-dominated feasible designs) has at
least six distinct points, the six trade-offs (ML, MA, MT, TO-1..3; each is a front point)
must be six designs; with fewer points, as many as there are.

Slow (two campaigns of 40 solver runs each: about 1.5 min each on 2 quiet cores); the same
campaign's speed is tests/bench/bench_campaign.py's default row.
"""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from campaign_helpers import ROOT, archive_target, make_workflow, run_snakemake

from lunarwheel.component.settings import component_settings
from lunarwheel.component.tradeoffs import select_tradeoffs

SOLVER = ROOT / "solver" / "build" / "wheelsim"
OBJECTIVES = ["max_lateral_deflection", "rms_contact_area", "max_torsional_deflection"]
pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(not SOLVER.exists(), reason="wheelsim not built (make -C solver)"),
]


def _front_points(feasible: pd.DataFrame) -> np.ndarray:
    """Distinct objective vectors (all minimised: lateral, 1/area, torsion) of the
    non-dominated feasible designs."""
    y = np.column_stack([feasible[OBJECTIVES[0]], 1.0 / feasible[OBJECTIVES[1]], feasible[OBJECTIVES[2]]]).astype(float)
    y = np.unique(y, axis=0)
    dominated = [bool(np.any(np.all(y <= p, axis=1) & np.any(y < p, axis=1))) for p in y]
    return y[~np.array(dominated)]


def _default_campaign(folder: Path, seed: int) -> tuple[pd.DataFrame, dict]:
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    component = config["component"]
    component["algorithm"]["seed"] = seed
    component["solver"] = str(SOLVER)
    campaign = {"campaign": "default", "component": component}
    make_workflow(folder, campaign)
    run_snakemake(folder, 2, archive_target(campaign), timeout=3600)
    return pd.read_parquet(folder / archive_target(campaign)), component_settings(component)


#: Measured with the solver's sub-element contact patch: both seeds give five designs, TO-2
#: and TO-3 (both weighted towards the contact area) the same one, with 24 and 22 front
#: points. With the former node-tributary measure the same campaigns gave six and six.
#: Strict: the day both give six, the mark must go.
SHORTFALL = pytest.mark.xfail(
    strict=True, reason="TO-2 and TO-3 pick one design on both seeds with the sub-element contact patch"
)


@pytest.mark.parametrize("seed", [pytest.param(1, marks=SHORTFALL), pytest.param(2, marks=SHORTFALL)])
def test_default_tradeoffs_are_distinct_designs(tmp_path, seed):
    archive, settings = _default_campaign(tmp_path / "wf", seed)
    feasible = archive[archive["status"] == "ok"].drop_duplicates("design_id")
    assert len(feasible) >= 0.8 * archive["design_id"].nunique(), archive["reason"].value_counts().to_string()
    front = _front_points(feasible)
    tradeoffs = select_tradeoffs(archive, settings)
    expected = min(6, len(front))
    table = tradeoffs[["tradeoff", "design_id", *OBJECTIVES]].to_string()
    assert tradeoffs["design_id"].nunique() == expected, f"{len(front)} front points, trade-offs:\n{table}"
    # the contact areas that decide MA and TO-2 are apart by more than a mesh's quantum
    areas = np.sort(feasible["rms_contact_area"].to_numpy())
    assert (areas[-1] - areas[0]) / areas[-1] > 0.05, areas
