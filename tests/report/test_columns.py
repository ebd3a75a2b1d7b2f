"""The column catalog: units and descriptions land in the Parquet schema (pyarrow field
metadata) and the data round-trips unchanged."""

from __future__ import annotations

import pandas as pd
import pyarrow.parquet as pq
import pytest

from lunarwheel.columns import CATALOG, column_info, read_units, undescribed, write_table


def test_units_and_descriptions_are_in_the_field_metadata(tmp_path):
    frame = pd.DataFrame({"D_w": [0.61], "K_V": [2090.0], "objective": ["f7"], "unlisted": [1]})
    path = write_table(tmp_path / "optima.parquet", frame, "system/optima")
    schema = pq.read_schema(path)
    assert schema.field("K_V").metadata == {b"unit": b"N/m", b"description": b"vertical wheel stiffness"}
    assert schema.field("objective").metadata[b"unit"] == b"text"
    assert schema.field("unlisted").metadata is None  # written, without a unit: the tests catch it
    assert read_units(path)["D_w"] == ("m", "wheel diameter")
    pd.testing.assert_frame_equal(pd.read_parquet(path), frame)
    assert not list(tmp_path.glob(".*"))  # written through a temporary name, nothing left


def test_patterns_describe_families_of_columns():
    assert column_info("cells/cells", "err_G_zx")[0] == "-"
    assert column_info("cells/cells", "target_E_yy")[0] == "Pa"
    assert column_info("component/archive", "E_zz_L3") == (
        "Pa",
        "Young's modulus of the homogeneous wheel material (axes x forward, y axle, z up), layer N (from the hub)",
    )
    assert column_info("component/archive", "deck_hash_obstacle")[0] == "text"
    assert undescribed("component/archive", ["F_0", "G_1", "x_07", "nonsense"]) == ["nonsense"]
    with pytest.raises(KeyError, match="no table 'system/optimum'"):
        column_info("system/optimum", "K_V")
    for table, entries in CATALOG.items():
        assert all(unit and description for _, unit, description in entries), table
