"""End to end: ``lunarwheel verify run`` and ``plot`` on a tiny campaign (tiny_campaign.py).

The tiny wheel (0.2 m, one cubic SS304 cell of 2 cm, 10 N) runs both scenarios in wheelsim
in about 15 s. Its drives are short (the maneuver's ground carries 1.3 of the load on
average, and its row says so in ``status`` and ``reason``); what is checked is the stage: the cell chosen, one row per scenario with the
objectives the scenario defines, errors that follow from them and from the inputs, strut
utilisations from the frames, counts that match the mesh, and one-line errors on bad input.
"""

import importlib.util
import json
import math
from pathlib import Path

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


def test_struts_are_subdivided_and_their_buckling_read_from_the_direct_model(verified):
    _, table = verified
    for _, r in table.iterrows():
        assert r["strut_elements"] == 4 and r["imperfection"] == 1e-3  # the schema's defaults
        assert r["n_nodes"] > 3 * r["n_struts"]  # three inner nodes per strut
        assert r["buckling_strut"].startswith("S1_") and r["buckled_struts"] >= 0
        # the peak strut's bow over its initial bow: at least its own (>= 1 / (1 - P / P_cr))
        assert r["buckling_bow"] > 0 and math.isfinite(r["buckling_bow"])
        assert r["cell_buckling_utilisation"] == pytest.approx(0.2)
        # 4e-5 s was refused for the mass it adds; the step the stage cut it to was run
        assert r["dt_target"] < VERIFICATION["dt"] and r["dt_used"] <= r["dt_target"] * (1 + 1e-9)
        assert "added mass" not in str(r["reason"])


def test_errors_parquet_carries_units_and_descriptions(verified):
    """Every column of errors.parquet described, read by pyarrow and DuckDB (the report's checker)."""
    spec = importlib.util.spec_from_file_location(
        "parquet_units", Path(__file__).parents[1] / "report" / "parquet_units.py"
    )
    units = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(units)
    folder, table = verified
    assert units.check_units(folder / "errors.parquet", "verify/errors") == len(table.columns)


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


def test_the_reports_answer_gives_the_verified_objectives_and_margins(verified, tmp_path):
    """The page's answer, from a results folder holding the tiny campaign's hand-offs and its
    errors.parquet: the recommended wheel's verified objectives are the lattice runs', its
    e_k and lattice / target follow from them, its strut margins are the runs' peaks."""
    from lunarwheel.report.campaign import read_campaign
    from lunarwheel.report.sections import section_answer, section_verification
    from lunarwheel.report.tables import format_value

    folder, table = verified
    paths = write_tiny_campaign(tmp_path / "inputs")
    campaign = tmp_path / "results" / "tiny"
    for stage in ("system", "component", "cells", "verify"):
        (campaign / stage).mkdir(parents=True)
    targets = {**TARGETS, "objective": "f7", "reading": "reconstructed", "objective_reason": "the tiny case"}
    (campaign / "system" / "targets.json").write_text(json.dumps(targets))
    pd.read_parquet(paths["tradeoffs.parquet"]).to_parquet(campaign / "component" / "tradeoffs.parquet")
    cells = pd.read_parquet(paths["cells.parquet"]).assign(model="closed_form", mean_abs_error=0.5)
    cells.to_parquet(campaign / "cells" / "cells.parquet")
    (campaign / "verify" / "errors.parquet").write_bytes((folder / "errors.parquet").read_bytes())
    answer = section_answer(read_campaign(campaign)).body
    assert "Not verified" not in answer and "Verified: the cubic lattice of SS304" in answer
    maneuver, obstacle = table.iloc[0], table.iloc[1]
    lateral = maneuver["max_lateral_deflection"]
    assert format_value(lateral * 1e3) in answer  # mm
    assert format_value(100.0 * (lateral / TRADEOFF["max_lateral_deflection"] - 1.0)) in answer  # e_k in %
    assert format_value(lateral / TARGETS["y_targets"]["lateral_deflection"]) in answer  # lattice / target
    assert format_value(obstacle["rms_contact_area"]) in answer
    for row in (maneuver, obstacle):
        assert format_value(row["buckling_utilisation"]) in answer and str(row["buckling_strut"]) in answer
        assert format_value(row["yield_utilisation"]) in answer
    section = section_verification(read_campaign(campaign)).body
    assert "Table 6-10" in section and "1 lattice wheel" in section
    # the tiny cell was called feasible: if a strut of it yields or buckles, the section says so
    over = (table["buckling_utilisation"] > 1.0) | (table["yield_utilisation"] > 1.0)
    assert ("in the direct model" in section) == bool(over.any())
    # without errors.parquet the answer says how to verify
    (campaign / "verify" / "errors.parquet").unlink()
    answer = section_answer(read_campaign(campaign)).body
    assert "Not verified:</b> the verification stage has not run" in answer
    assert "snakemake --cores all verify" in answer and "make verify" in answer


def test_trade_offs_with_the_same_cell_share_its_runs(monkeypatch, tmp_path):
    """Two trade-offs fitted to the same cell are one lattice wheel: simulated once, each
    row measured against its own trade-off (e_k from its homogeneous objectives)."""
    from lunarwheel.config import validate_section
    from lunarwheel.verification import stage
    from lunarwheel.verification.coupling import component_errors

    calls = []

    def simulate(row, tradeoff, *args):
        calls.append(row["tradeoff"])
        objectives = {"maneuver": {"max_lateral_deflection": 3e-3}, "obstacle": {"rms_contact_area": 5e-4}}
        out = []
        for scenario, own in objectives.items():
            values = {
                c: own.get(c, math.nan)
                for c in ("max_lateral_deflection", "rms_contact_area", "max_torsional_deflection")
            }
            homogeneous = {c: float(tradeoff[c]) for c in values}
            errors = component_errors(values, homogeneous)
            out.append({"tradeoff": row["tradeoff"], "scenario": scenario, **values, **errors})
        return out

    monkeypatch.setattr(stage, "_wheel_rows", simulate)
    paths = write_tiny_campaign(tmp_path)
    tradeoffs = pd.read_parquet(paths["tradeoffs.parquet"])
    tradeoffs = pd.concat([tradeoffs, tradeoffs.assign(tradeoff="TO-1", max_lateral_deflection=6e-3)])
    cells = pd.read_parquet(paths["cells.parquet"])
    cells = pd.concat([cells, cells.iloc[:1].assign(tradeoff="TO-1", e_s=0.7)])
    settings = validate_section({}, "verification")
    component = validate_section(COMPONENT, "component")
    table = stage.verify_campaign(settings, component, tradeoffs, cells, TARGETS, {}, SOLVER, tmp_path / "runs")
    assert calls == ["MT"] and list(table["tradeoff"]) == ["MT", "MT", "TO-1", "TO-1"]
    assert table["e_y1"].iloc[0] == pytest.approx(3e-3 / TRADEOFF["max_lateral_deflection"] - 1)
    assert table["e_y1"].iloc[2] == pytest.approx(3e-3 / 6e-3 - 1)
    assert table["e_y2"].iloc[3] == pytest.approx(5e-4 / TRADEOFF["rms_contact_area"] - 1)
    assert table["e_s_cell"].iloc[2] == 0.7 and table["homogeneous_max_lateral_deflection"].iloc[2] == 6e-3
