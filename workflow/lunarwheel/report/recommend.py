"""The recommended wheel: the answer the report gives first.

Size and stiffnesses are the system level's hand-off (``system/targets.json``). The
trade-off and its realisation come from the cell stage: among the cells fitted to every
property (``fit == "all"``) in which no strut yields or buckles, the one closest to its
trade-off's material (smallest ``e_s``, the mean squared relative error of its properties);
the trade-off it realises is the recommended one. When no cell is feasible the closest cell
is named anyway, marked infeasible, so the page says what is missing instead of guessing.
The trade-off's objectives are set against the system level's component targets
(``y_targets``: q_1 lateral deflection, q_2 contact area, q_3 torsional deflection,
eqs 6.6-6.8).
"""

from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

__all__ = ["Recommendation", "TARGET_OF_OBJECTIVE", "SCENARIO_OF_OBJECTIVE", "recommend", "verified_rows"]

# tradeoffs.parquet objective -> (targets.json y_targets key, label, unit shown, factor)
TARGET_OF_OBJECTIVE = {
    "max_lateral_deflection": ("lateral_deflection", "max lateral deflection (q_1)", "mm", 1e3),
    "rms_contact_area": ("contact_area", "RMS contact area (q_2)", "m^2", 1.0),
    "max_torsional_deflection": ("torsional_deflection", "max torsional deflection (q_3)", "deg", 57.29577951308232),
}


# Each objective is measured in one drive scenario (thesis Table 6-1): its row of errors.parquet.
SCENARIO_OF_OBJECTIVE = {
    "max_lateral_deflection": "maneuver",
    "rms_contact_area": "obstacle",
    "max_torsional_deflection": "obstacle",
}


@dataclass
class Recommendation:
    """The recommended wheel; any part may be missing when its stage did not run."""

    targets: dict | None
    tradeoff: str | None
    cell: pd.Series | None
    design: pd.Series | None
    feasible_cells: int
    why: str


def recommend(targets, tradeoffs, cells) -> Recommendation:
    """Choose the recommended trade-off and cell (see the module docstring)."""
    if cells is None or cells.empty:
        return Recommendation(targets, None, None, None, 0, "the cell stage has not run: no trade-off is realised yet")
    fitted = cells[cells["fit"] == "all"] if "fit" in cells.columns else cells
    feasible = fitted[fitted["feasible"].astype(bool)]
    pool = feasible if len(feasible) else fitted
    best = pool.sort_values("e_s", kind="stable").iloc[0]
    tradeoff = str(best["tradeoff"])
    design = None
    if tradeoffs is not None and "tradeoff" in tradeoffs.columns:
        base = tradeoff.split("/")[0]  # graded wheels: "ML/L1" is layer 1 of ML
        match = tradeoffs[tradeoffs["tradeoff"] == base]
        design = match.iloc[0] if len(match) else None
    if len(feasible):
        why = (
            f"{tradeoff}: of the {len(feasible)} cells fitted to all their properties (nine, or the four in-plane "
            f"ones of a planar cell) in which no strut yields or buckles, its {best['cell']} cell of "
            f"{best['material']} matches its material most closely "
            f"(smallest e_s, eq 6.5)"
        )
    else:
        why = (
            f"no fitted cell is feasible (every one has a strut that yields or buckles); the closest, "
            f"{best['cell']} of {best['material']} for {tradeoff}, is shown, infeasible"
        )
    return Recommendation(targets, tradeoff, best, design, len(feasible), why)


def verified_rows(errors, rec: Recommendation):
    """The rows of ``verify/errors.parquet`` of the recommended wheel (its trade-off, cell
    and base material, one per scenario), or None when it was not verified."""
    if errors is None or rec.cell is None or errors.empty:
        return None
    pick = errors[
        (errors["tradeoff"] == rec.cell["tradeoff"])
        & (errors["cell"] == rec.cell["cell"])
        & (errors["material"] == rec.cell["material"])
    ]
    return pick if len(pick) else None
