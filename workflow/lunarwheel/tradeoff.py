"""Trade-off designs of the component campaign (thesis section 6.1.3, eq 6.4, Table 6-3).

From the feasible evaluations of the archive (each design once):

- ML: the minimum maximum lateral deflection; MA: the maximum RMS contact area (minimum
  of its inverse); MT: the minimum maximum torsional deflection;
- TO-1..3: the minimum of eq 6.4, (1/k) sum_k w_k y_k / max(y_k), with y = (max lateral
  deflection, 1/RMS contact area, max torsional deflection) and max(y_k) the largest value
  of objective k over the feasible evaluations (the normalisation of thesis Figure 6.3),
  weights from the config (Table 6-3). Ties go to the earliest evaluation.

Each trade-off design is run again on both scenarios with the element strain history on
(``*OUTPUT, STRAINS=YES``) for the cell stage; ``tradeoffs.parquet`` gives the design in
physical units, its objectives, the paths of the two ``strains.bin`` files and of the two
ParaView series (``frames.pvd``, columns ``frames_<scenario>``). The strain
components are in the solver's material axes 1, 2, 3; column ``strain_axes`` says which
design axes they are (cylindrical: 1 = z radial, 2 = x circumferential, 3 = y axial).

For the analytic ZDT1 evaluator the trade-offs are ML = min f1, MA = min f2 and TO-1..3
with the first two weights renormalised; there are no strain re-runs.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from .atomic_io import write_json_atomic, write_parquet_atomic
from .component_config import add_override_options, component_settings, load_campaign, scenario_names
from .deck import deck_text
from .design_space import variable_names
from .evaluate import _run_wheelsim, run_cached, solver_version

__all__ = ["tradeoff_names", "select_tradeoffs", "rerun_tradeoff", "tradeoff_table", "STRAIN_AXES"]

STRAIN_AXES = {
    "cylindrical": "1=z (radial), 2=x (circumferential), 3=y (axial)",
    "cartesian": "1=x, 2=y, 3=z",
}


def tradeoff_names(settings: dict) -> list[str]:
    """Trade-offs of the campaign, in the order of Table 6-4."""
    if settings["evaluator"] == "zdt1":
        return ["ML", "MA", "TO-1", "TO-2", "TO-3"]
    return ["ML", "MA", "MT", "TO-1", "TO-2", "TO-3"]


def select_tradeoffs(archive: pd.DataFrame, settings: dict) -> pd.DataFrame:
    """One archive row per trade-off, with columns ``tradeoff`` and ``score`` added.

    Raises
    ------
    ValueError
        If the archive has no feasible evaluation.
    """
    feasible = archive[archive["status"] == "ok"].drop_duplicates("design_id").reset_index(drop=True)
    if feasible.empty:
        raise ValueError("the archive has no feasible evaluation to choose trade-offs from")
    n_obj = 2 if settings["evaluator"] == "zdt1" else 3
    y = feasible[[f"F_{k}" for k in range(n_obj)]].to_numpy(dtype=float)
    # Largest value of each objective (Figure 6.3); guard an all-zero objective.
    scale = np.where(np.abs(y).max(axis=0) > 0.0, np.abs(y).max(axis=0), 1.0)
    normalised = y / scale
    rows = []
    for name in tradeoff_names(settings):
        if name in ("ML", "MA", "MT"):
            k = ("ML", "MA", "MT").index(name)
            score = normalised[:, k]
        else:
            w = np.asarray(settings["tradeoffs"][name][:n_obj], dtype=float)
            w = w / w.sum()
            score = normalised @ w / n_obj  # eq 6.4
        best = int(np.argmin(score))  # first minimum = earliest evaluation
        row = feasible.iloc[best].to_dict()
        row.update({"tradeoff": name, "score": float(score[best])})
        rows.append(row)
    frame = pd.DataFrame(rows)
    return frame[["tradeoff", "score"] + [c for c in frame.columns if c not in ("tradeoff", "score")]]


def rerun_tradeoff(settings: dict, component_dir, selected: pd.DataFrame, tradeoff: str, scenario: str, solver: str) -> dict:
    """Re-run one trade-off design on one scenario with strains on (cached by deck hash)."""
    component_dir = Path(component_dir)
    row = selected[selected["tradeoff"] == tradeoff]
    if row.empty:
        raise ValueError(f"trade-off {tradeoff} is not in the selection")
    row = row.iloc[0]
    physical = {name: float(row[name]) for name in variable_names(settings["layers"])}
    with open(component_dir / "mesh" / "mesh.json", encoding="utf-8") as stream:
        mesh_info = json.load(stream)
    deck = deck_text(settings, physical, scenario, "../../mesh/mesh.inp", mesh_info,
                     strain_interval=settings["tradeoffs"]["strain_interval"],
                     frames=settings["tradeoffs"]["frames"])
    timeout = settings["simulation"]["timeout"]
    result = run_cached(
        component_dir, deck, solver_version(solver), lambda wd: _run_wheelsim(solver, wd, timeout),
        f"tradeoff={tradeoff} scenario={scenario}",
    )
    strains = component_dir / "evals" / result["key"] / "strains.bin"
    frames = component_dir / "evals" / result["key"] / "frames.pvd"
    return {
        "tradeoff": tradeoff, "scenario": scenario, "design_id": row["design_id"],
        **{k: v for k, v in result.items() if k != "cached"},
        "strains": str(strains) if result["status"] == "ok" and strains.exists() else None,
        "frames": str(frames) if result["status"] == "ok" and frames.exists() else None,
    }


def tradeoff_table(selected: pd.DataFrame, records: list[dict], settings: dict) -> pd.DataFrame:
    """The ``tradeoffs.parquet`` contract of the cell stage (see the module docstring)."""
    names = variable_names(settings["layers"])
    objectives = (["f1", "f2"] if settings["evaluator"] == "zdt1"
                  else ["max_lateral_deflection", "rms_contact_area", "max_torsional_deflection"])
    table = selected[["tradeoff"] + names + objectives + ["design_id", "evaluation", "generation", "score"]].copy()
    for scenario in ("maneuver", "obstacle"):
        paths = {r["tradeoff"]: r.get("strains") for r in records if r["scenario"] == scenario}
        table[f"strains_{scenario}"] = [paths.get(t) for t in table["tradeoff"]]
        frames = {r["tradeoff"]: r.get("frames") for r in records if r["scenario"] == scenario}
        table[f"frames_{scenario}"] = [frames.get(t) for t in table["tradeoff"]]
    table["strain_axes"] = STRAIN_AXES[settings["material_axes"]]
    return table.reset_index(drop=True)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m lunarwheel.tradeoff", description="trade-off designs")
    sub = parser.add_subparsers(dest="command", required=True)
    select = sub.add_parser("select")
    select.add_argument("--campaign", required=True)
    select.add_argument("--archive", required=True)
    select.add_argument("--output", required=True)
    rerun = sub.add_parser("rerun")
    rerun.add_argument("--campaign", required=True)
    rerun.add_argument("--selected", required=True)
    rerun.add_argument("--tradeoff", required=True)
    rerun.add_argument("--scenario", required=True)
    rerun.add_argument("--solver", required=True)
    rerun.add_argument("--output", required=True)
    write = sub.add_parser("write")
    write.add_argument("--campaign", required=True)
    write.add_argument("--selected", required=True)
    write.add_argument("--output", required=True)
    write.add_argument("records", nargs="*")
    for command in (select, rerun, write):
        add_override_options(command)
    args = parser.parse_args(argv)
    try:
        settings = load_campaign(args.campaign, args)
        component_dir = Path(args.campaign).parent
        if args.command == "select":
            selected = select_tradeoffs(pd.read_parquet(args.archive), settings)
            write_parquet_atomic(args.output, selected)
            print(selected[["tradeoff", "design_id", "score"]].to_string(index=False))
        elif args.command == "rerun":
            record = rerun_tradeoff(settings, component_dir, pd.read_parquet(args.selected),
                                    args.tradeoff, args.scenario, args.solver)
            write_json_atomic(args.output, record)
            print(f"{args.tradeoff} {args.scenario}: {record['status']} {record.get('reason') or ''}")
        else:
            records = []
            for path in args.records:
                with open(path, encoding="utf-8") as stream:
                    records.append(json.load(stream))
            table = tradeoff_table(pd.read_parquet(args.selected), records, settings)
            write_parquet_atomic(args.output, table)
            print(table.to_string(index=False))
    except (OSError, ValueError, KeyError) as exc:
        print(f"lunarwheel.tradeoff: {exc}", file=sys.stderr)
        return 2
    except RuntimeError as exc:
        print(f"lunarwheel.tradeoff: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
