"""Units and descriptions of every column of a campaign's Parquet files, read back by two
independent readers: pyarrow (the field metadata ``unit`` and ``description``) and DuckDB
(the file's key-value metadata ``lunarwheel.columns`` through ``parquet_kv_metadata``, and
the data itself through its own Parquet reader).

Also a script: ``python tests/report/parquet_units.py results/default`` checks a campaign's
folder and prints one line per file.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pyarrow.parquet as pq

from lunarwheel.columns import column_info

# results/<campaign>/ path -> catalog table; generations' files by their name.
CAMPAIGN_TABLES = {
    "system/optima.parquet": "system/optima",
    "system/fronts.parquet": "system/fronts",
    "system/sweeps.parquet": "system/sweeps",
    "component/archive.parquet": "component/archive",
    "component/pareto.parquet": "component/pareto",
    "component/tradeoffs/selected.parquet": "component/selected",
    "component/tradeoffs.parquet": "component/tradeoffs",
    "cells/cells.parquet": "cells/cells",
    "thesis_comparison.parquet": "thesis_comparison",
    "verify/errors.parquet": "verify/errors",
}
GENERATION_TABLES = {"population.parquet": "component/population", "objectives.parquet": "component/objectives"}


def table_of(relative: str) -> str:
    """The catalog table of a file of the results folder (KeyError: a file nobody describes)."""
    if relative in CAMPAIGN_TABLES:
        return CAMPAIGN_TABLES[relative]
    parts = relative.split("/")
    if len(parts) == 3 and parts[0] == "component" and parts[1].startswith("gen_"):
        return GENERATION_TABLES[parts[2]]
    raise KeyError(f"{relative}: a Parquet file the column catalog does not know")


def check_units(path, table: str) -> int:
    """Assert every column of ``path`` has the catalog's unit and description, as pyarrow and
    as DuckDB read it, and that DuckDB reads the same rows; return the column count."""
    import duckdb

    schema = pq.read_schema(path)
    assert schema.metadata[b"lunarwheel.table"] == table.encode(), path
    expected = {}
    for field in schema:
        metadata = field.metadata or {}
        assert b"unit" in metadata and metadata[b"description"], f"{path}: column {field.name} has no unit"
        pair = (metadata[b"unit"].decode(), metadata[b"description"].decode())
        assert pair == column_info(table, field.name), f"{path}: column {field.name}"
        expected[field.name] = {"unit": pair[0], "description": pair[1]}
    with duckdb.connect() as db:
        kv = dict(db.execute("select key, value from parquet_kv_metadata(?)", [str(path)]).fetchall())
        assert json.loads(kv[b"lunarwheel.columns"]) == expected, f"{path}: DuckDB reads other units"
        assert kv[b"lunarwheel.table"] == table.encode()
        relation = db.execute("select * from read_parquet(?)", [str(path)])
        names = [d[0] for d in relation.description]
        rows = relation.fetchall()
    assert names == schema.names and len(rows) == pq.read_metadata(path).num_rows, path
    return len(expected)


def check_campaign(folder) -> dict[str, int]:
    """:func:`check_units` on every Parquet file under ``results/<campaign>``; {file: columns}."""
    folder = Path(folder)
    checked = {}
    for path in sorted(folder.rglob("*.parquet")):
        relative = path.relative_to(folder).as_posix()
        checked[relative] = check_units(path, table_of(relative))
    return checked


if __name__ == "__main__":
    for name, n in check_campaign(sys.argv[1]).items():
        print(f"{name}: {n} columns with unit and description (pyarrow and DuckDB)")
