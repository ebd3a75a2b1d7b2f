"""End to end: ``lunarwheel verify run`` and ``plot`` on a tiny campaign (tiny_campaign.py).

The tiny wheel (0.2 m, one cubic SS304 cell of 2 cm, 10 N) runs both scenarios in wheelsim
in about 15 s. Its drives are short (the maneuver's ground carries 1.3 of the load on
average, and its row says so in ``status`` and ``reason``); what is checked is the stage: the cell chosen, one row per scenario with the
objectives the scenario defines, errors that follow from them and from the inputs, strut
utilisations from the frames, counts that match the mesh, and one-line errors on bad input.
"""

import json
import math

import pandas as pd
import pytest
from tiny_campaign import COMPONENT, TARGETS, TRADEOFF, VERIFICATION, write_tiny_campaign

from lunarwheel.cli import main
from lunarwheel.verification.stage import select_cells

SOLVER = "solver/build/wheelsim"


def _run(paths, tmp_path, settings=VERIFICATION):
    return main(
        [
            "verify",
            "run",
            "--settings",
            json.dumps(settings),
            "--component-settings",
            json.dumps(COMPONENT),
            "--tradeoffs",
            str(paths["tradeoffs.parquet"]),
            "--cells",
            str(paths["cells.parquet"]),
            "--targets",
            str(paths["targets.json"]),
            "--mesh-info",
            str(paths["mesh.json"]),
            "--solver",
            SOLVER,
            "--workdir",
            str(tmp_path / "runs"),
            "--output",
            str(tmp_path / "errors.parquet"),
        ]
    )


@pytest.fixture(scope="module")
def verified(tmp_path_factory):
    tmp_path = tmp_path_factory.mktemp("verify")
    paths = write_tiny_campaign(tmp_path / "inputs")
    assert _run(paths, tmp_path) == 0
    return tmp_path, pd.read_parquet(tmp_path / "errors.parquet")


def test_only_feasible_full_fits_are_verified(verified):
    _, table = verified
    assert set(table["cell"]) == {"cubic"} and set(table["material"]) == {"SS304"}
    assert list(table["scenario"]) == ["maneuver", "obstacle"]
    assert set(table["status"]) <= {"ok", "failed"} and table["reason"].notna().all() == (table["status"] != "ok").all()


def test_each_row_carries_its_scenarios_objectives_and_their_errors(verified):
    _, table = verified
    maneuver, obstacle = table.iloc[0], table.iloc[1]
    assert maneuver["max_lateral_deflection"] > 0 and math.isnan(maneuver["rms_contact_area"])
    assert obstacle["rms_contact_area"] > 0 and obstacle["max_torsional_deflection"] > 0
    assert math.isnan(obstacle["max_lateral_deflection"])
    expected = maneuver["max_lateral_deflection"] / TRADEOFF["max_lateral_deflection"] - 1
    assert maneuver["e_y1"] == pytest.approx(expected)
    assert obstacle["e_y2"] == pytest.approx(obstacle["rms_contact_area"] / TRADEOFF["rms_contact_area"] - 1)
    y = TARGETS["y_targets"]
    assert obstacle["e_sys_y3"] == pytest.approx(obstacle["max_torsional_deflection"] / y["torsional_deflection"] - 1)
    assert maneuver["K_L_eq"] == pytest.approx(
        y["lateral_deflection"] * TARGETS["K_L"] / maneuver["max_lateral_deflection"]
    )


def test_counts_utilisation_and_frames(verified):
    tmp_path, table = verified
    row = table.iloc[0]
    # 24 cells around, 2 across, 2 radially: cubic strut count of the cylindrical closed form
    n_t, n_y, n_r = row["cells_around"], row["cells_across"], row["cells_radial"]
    assert (n_t, n_y, n_r) == (24, 2, 2)
    assert row["n_struts"] == n_t * (n_y + 1) * n_r + n_t * n_y * (n_r + 1) + n_t * (n_y + 1) * (n_r + 1)
    assert row["n_shells"] == 32 * 2
    for _, r in table.iterrows():
        assert r["yield_utilisation"] >= 0 and r["buckling_utilisation"] >= 0
        assert r["yield_strut"].startswith("S1_") and 0 <= r["yield_time"] <= 1.0
        assert (tmp_path / "runs" / "MT_cubic_SS304" / r["scenario"] / "frames.pvd").is_file()
        assert r["steps"] > 0 and r["wall_time_s"] > 0


def test_plots_are_drawn(verified, tmp_path):
    folder, _ = verified
    objectives, system = tmp_path / "objectives.png", tmp_path / "system.png"
    code = main(
        [
            "verify",
            "plot",
            "--errors",
            str(folder / "errors.parquet"),
            "--objectives",
            str(objectives),
            "--system",
            str(system),
        ]
    )
    assert code == 0 and objectives.stat().st_size > 1000 and system.stat().st_size > 1000


def test_missing_column_is_one_line_and_writes_nothing(tmp_path, capsys):
    paths = write_tiny_campaign(tmp_path / "inputs")
    pd.read_parquet(paths["cells.parquet"]).drop(columns="params").to_parquet(paths["cells.parquet"])
    assert _run(paths, tmp_path) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["lunarwheel verify: cells.parquet: missing column(s) ['params']"]
    assert not (tmp_path / "errors.parquet").exists()


def test_select_cells_takes_the_smallest_e_s_of_the_feasible_full_fits():
    cells = pd.DataFrame(
        {
            "tradeoff": ["ML"] * 4 + ["MT"],
            "cell": ["cubic", "fcc", "bcc", "cubic", "cubic"],
            "material": ["SS304", "SS304", "SS304", "PP", "PP"],
            "fit": ["all", "all", "all", "G_zx", "all"],
            "feasible": [True, True, False, True, True],
            "e_s": [0.3, 0.2, 0.01, 0.001, 0.5],
        }
    )
    pick = select_cells(cells, 1)
    assert list(zip(pick["tradeoff"], pick["cell"])) == [("ML", "fcc"), ("MT", "cubic")]
    assert list(select_cells(cells, 2)["cell"]) == ["fcc", "cubic", "cubic"]
    assert list(select_cells(cells, 2, ["cubic"])["e_s"]) == [0.3, 0.5]
