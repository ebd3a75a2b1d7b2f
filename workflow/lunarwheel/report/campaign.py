"""What a campaign's results folder holds, read once for the report.

Every stage writes under ``results/<campaign>/<stage>/`` (results/README.md); the report
reads nothing else. A file a stage has not written (a stage not run, a campaign stopped
half-way) is ``None`` here, and the sections say "not run" instead of showing an empty
heading.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

__all__ = ["Campaign", "read_campaign"]


def _table(path: Path):
    return pd.read_parquet(path) if path.is_file() else None


def _json(path: Path):
    if not path.is_file():
        return None
    with open(path, encoding="utf-8") as stream:
        return json.load(stream)


@dataclass
class Campaign:
    """The tables and records of one results folder (``None`` where a file is missing)."""

    folder: Path
    targets: dict | None = None
    optima: pd.DataFrame | None = None
    fronts: pd.DataFrame | None = None
    sweeps: pd.DataFrame | None = None
    settings: dict | None = None
    mesh: dict | None = None
    archive: pd.DataFrame | None = None
    pareto: pd.DataFrame | None = None
    tradeoffs: pd.DataFrame | None = None
    progress: pd.DataFrame | None = None
    cells: pd.DataFrame | None = None
    errors: pd.DataFrame | None = None
    comparison: pd.DataFrame | None = None
    table_6_4: dict | None = None
    provenance: dict | None = None
    figures: dict = field(default_factory=dict)

    @property
    def name(self) -> str:
        return self.folder.name

    def figure(self, stage: str, name: str) -> Path | None:
        """Path of figure ``name`` of ``stage`` if it was drawn."""
        path = self.folder / stage / "figures" / name
        return path if path.is_file() else None

    def stage_figures(self, stage: str) -> list[Path]:
        """Every figure of a stage, in name order."""
        return sorted((self.folder / stage / "figures").glob("*.png"))


def read_campaign(folder) -> Campaign:
    """Read the results folder ``results/<campaign>``."""
    folder = Path(folder)
    system, component = folder / "system", folder / "component"
    settings = _json(component / "campaign.json")
    return Campaign(
        folder=folder,
        targets=_json(system / "targets.json"),
        optima=_table(system / "optima.parquet"),
        fronts=_table(system / "fronts.parquet"),
        sweeps=_table(system / "sweeps.parquet"),
        settings=settings["settings"] if settings else None,
        mesh=_json(component / "mesh" / "mesh.json"),
        archive=_table(component / "archive.parquet"),
        pareto=_table(component / "pareto.parquet"),
        tradeoffs=_table(component / "tradeoffs.parquet"),
        progress=pd.read_csv(component / "progress.csv") if (component / "progress.csv").is_file() else None,
        cells=_table(folder / "cells" / "cells.parquet"),
        errors=_table(folder / "verify" / "errors.parquet"),
        comparison=_table(folder / "thesis_comparison.parquet"),
        # The thesis's Table 6-4 wheels through this solver (reference/table_6_4/objectives.json).
        table_6_4=_json(folder / "reference" / "table_6_4.json"),
        provenance=_json(folder / "provenance.json"),
    )
