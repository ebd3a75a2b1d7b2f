"""A generation's objectives and constraints from its evaluation records (eq 6.1).

Objectives (all minimised, eq 6.1): the maximum lateral deflection of the manoeuvre
(m), the inverse RMS contact area (1/m^2) and the maximum torsional deflection (rad), both
of the obstacle drive (trafficability/terrainability, Table 6-1). Constraints (feasible
when <= 0): ``g_compliance`` - the compliance matrix is positive definite
(:func:`lunarwheel.component.design_space.compliance_violation`); ``g_run`` - 1 when a run failed or
timed out, 0 otherwise. A design that is not ``ok`` gets the finite placeholder
``PLACEHOLDER_F`` in pymoo's F (pymoo ranks infeasible designs by constraint violation
only) and NaN in the named objective columns, with its status and reason.

For the analytic evaluator the objectives are ZDT1's f1, f2 and there are no constraints.
"""

from __future__ import annotations

import json

import pandas as pd

from .design_space import to_physical
from .evaluators import PLACEHOLDER_F, evaluator_for

__all__ = ["PLACEHOLDER_F", "generation_objectives", "read_records"]


def read_records(paths) -> list[dict]:
    """Load evaluation records (JSON files: one record, or the list of a batch job)."""
    records = []
    for path in paths:
        with open(path, encoding="utf-8") as stream:
            loaded = json.load(stream)
        records.extend(loaded if isinstance(loaded, list) else [loaded])
    return records


def _combine(records: list[dict]) -> tuple[str, str | None]:
    """Design status from its scenario records: the worst status wins."""
    for status in ("infeasible", "timeout", "failed"):
        bad = [r for r in records if r["status"] == status]
        if bad:
            if status == "infeasible":
                return status, bad[0]["reason"]
            return status, "; ".join(f"{r['scenario']}: {r['reason']}" for r in bad)
    return "ok", None


def generation_objectives(settings: dict, population: pd.DataFrame, records: list[dict]) -> pd.DataFrame:
    """One row per asked design: design (normalised and physical), status, objectives, F, G.

    Raises
    ------
    ValueError
        If a design lacks the record of one of its scenarios.
    """
    evaluator = evaluator_for(settings)
    scenarios = evaluator.scenarios
    by_design = {}
    for record in records:
        by_design.setdefault(record["index"], {})[record["scenario"]] = record
    x_columns = [c for c in population.columns if c.startswith("x_")]
    rows = []
    for _, design in population.iterrows():
        index = int(design["index"])
        found = by_design.get(index, {})
        missing = [s for s in scenarios if s not in found]
        if missing:
            raise ValueError(f"design {index} has no evaluation record for scenario {missing[0]}")
        recs = [found[s] for s in scenarios]
        x = design[x_columns].to_numpy(dtype=float)
        physical = to_physical(x, settings["design_space"], settings["layers"])
        status, reason = _combine(recs)
        row = {
            "generation": int(design["generation"]),
            "index": index,
            "design_id": design["design_id"],
            **{c: float(design[c]) for c in x_columns},
            **physical,
            "status": status,
            "reason": reason,
            "wall_time_s": float(sum(r.get("wall_time_s") or 0.0 for r in recs)),
            "solver_version": next((r["version"] for r in recs if r.get("version")), None),
            "libraries": next((r.get("libraries") for r in recs if r.get("libraries")), None),
        }
        for s in scenarios:
            row[f"deck_hash_{s}"] = found[s].get("key")
            # The solver's one-word failure and the checks a run failed (summary.json).
            row[f"failure_{s}"] = found[s].get("failure")
            checks = found[s].get("failed_checks")
            row[f"failed_checks_{s}"] = ",".join(checks) if checks is not None else None
        row.update(evaluator.design_columns(found, status, reason))
        rows.append(row)
    return pd.DataFrame(rows)
