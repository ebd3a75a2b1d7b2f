"""A generation's objectives and constraints from its evaluation records (eq 6.1).

Objectives (all minimised, eq 6.1): the maximum lateral deflection of the manoeuvre
(m), the inverse RMS contact area (1/m^2) and the maximum torsional deflection (rad), both
of the obstacle drive (trafficability/terrainability, Table 6-1). Constraints (feasible
when <= 0): ``g_compliance`` - the compliance matrix is positive definite
(:func:`lunarwheel.design_space.compliance_violation`); ``g_run`` - 1 when a run failed or
timed out, 0 otherwise. A design that is not ``ok`` gets the finite placeholder
``PLACEHOLDER_F`` in pymoo's F (pymoo ranks infeasible designs by constraint violation
only) and NaN in the named objective columns, with its status and reason.

For the analytic evaluator the objectives are ZDT1's f1, f2 and there are no constraints.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd

from .design_space import to_physical, variable_names
from .component_config import objective_names, scenario_names

__all__ = ["PLACEHOLDER_F", "OBJECTIVE_SOURCES", "generation_objectives", "read_records"]

PLACEHOLDER_F = 1.0e9
# objective column -> (scenario, summary field, transform)
OBJECTIVE_SOURCES = {
    "max_lateral_deflection": ("maneuver", "max_lateral_deflection"),
    "rms_contact_area": ("obstacle", "rms_contact_area"),
    "max_torsional_deflection": ("obstacle", "max_torsional_deflection"),
}
# Smallest constraint value given to a design that is not positive definite, so that a
# singular compliance (g = 0 exactly) still counts as a violation.
_MIN_VIOLATION = 1e-12


def read_records(paths) -> list[dict]:
    """Load evaluation records (JSON files)."""
    records = []
    for path in paths:
        with open(path, encoding="utf-8") as stream:
            records.append(json.load(stream))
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
    scenarios = scenario_names(settings)
    by_design = {}
    for record in records:
        by_design.setdefault(record["index"], {})[record["scenario"]] = record
    names = variable_names(settings["layers"])
    x_columns = [c for c in population.columns if c.startswith("x_")]
    zdt1 = settings["evaluator"] == "zdt1"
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
            "generation": int(design["generation"]), "index": index, "design_id": design["design_id"],
            **{c: float(design[c]) for c in x_columns}, **physical,
            "status": status, "reason": reason,
            "wall_time_s": float(sum(r.get("wall_time_s") or 0.0 for r in recs)),
            "solver_version": next((r["version"] for r in recs if r.get("version")), None),
            "libraries": next((r.get("libraries") for r in recs if r.get("libraries")), None),
        }
        for s in scenarios:
            row[f"deck_hash_{s}"] = found[s].get("key")
        if zdt1:
            f = [recs[0]["f1"], recs[0]["f2"]]
            row.update({"f1": f[0], "f2": f[1]})
            row.update({f"F_{k}": v for k, v in enumerate(f)})
            rows.append(row)
            continue
        values = {name: found[s].get(field) for name, (s, field) in OBJECTIVE_SOURCES.items()}
        if status == "ok":
            bad = [n for n, v in values.items() if v is None or not math.isfinite(v)]
            if bad:
                status, reason = "failed", f"solver gave no finite {bad[0]}"
            elif not values["rms_contact_area"] > 0.0:
                status, reason = "failed", "obstacle: no ground contact (RMS contact area 0)"
            row["status"], row["reason"] = status, reason
        g = float(recs[0]["g_compliance"])
        row["g_compliance"] = max(g, _MIN_VIOLATION) if status == "infeasible" else g
        row["g_run"] = 1.0 if status in ("failed", "timeout") else 0.0
        if status == "ok":
            row.update(values)
            f = [values["max_lateral_deflection"], 1.0 / values["rms_contact_area"], values["max_torsional_deflection"]]
        else:
            row.update({name: math.nan for name in values})
            f = [PLACEHOLDER_F] * 3
        row["inverse_rms_contact_area"] = f[1] if status == "ok" else math.nan
        row.update({f"F_{k}": v for k, v in enumerate(f)})
        row["G_0"], row["G_1"] = row["g_compliance"], row["g_run"]
        rows.append(row)
    return pd.DataFrame(rows)


def main(argv=None) -> int:
    import argparse
    import sys

    from .atomic_io import write_parquet_atomic
    from .component_config import component_settings

    parser = argparse.ArgumentParser(prog="python -m lunarwheel.objectives", description="collect a generation's objectives")
    parser.add_argument("--campaign", required=True, help="campaign.json")
    parser.add_argument("--population", required=True, help="population.parquet")
    parser.add_argument("--output", required=True, help="output objectives.parquet")
    parser.add_argument("records", nargs="+", help="evaluation records (.json)")
    args = parser.parse_args(argv)
    try:
        with open(args.campaign, encoding="utf-8") as stream:
            settings = component_settings(json.load(stream)["settings"])
        population = pd.read_parquet(args.population)
        frame = generation_objectives(settings, population, [r for r in read_records(args.records) if r["status"] != "absent"])
    except (OSError, ValueError) as exc:
        print(f"lunarwheel.objectives: {exc}", file=sys.stderr)
        return 2
    write_parquet_atomic(args.output, frame)
    counts = frame["status"].value_counts().to_dict()
    print(f"objectives: {len(frame)} designs, " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main())
