"""The sections of the report, in the order an engineer reads them: the answer first, then
each stage, the thesis beside the project, and where it all came from.

Each function takes the :class:`~lunarwheel.report.campaign.Campaign` and returns a
:class:`Section` (its anchor, title and HTML body). A stage that has not run says so in one
sentence: no section is an empty heading.
"""

from __future__ import annotations

import html
import json
import math
from dataclasses import dataclass
from datetime import UTC, datetime

import pandas as pd

from .figures import embedded_figure, pareto_3d
from .recommend import SCENARIO_OF_OBJECTIVE, TARGET_OF_OBJECTIVE, recommend, verified_rows
from .tables import Column, format_value, html_table, key_value_table

__all__ = ["Section", "SECTIONS", "build_sections"]

DEG = 180.0 / math.pi


@dataclass
class Section:
    anchor: str
    title: str
    body: str


def _p(text: str, cls: str = "") -> str:
    return f"<p{f' class={chr(34)}{cls}{chr(34)}' if cls else ''}>{html.escape(text)}</p>"


def _not_run(what: str, produced_by: str) -> str:
    return (
        f'<p class="notrun">not run: {html.escape(what)} ({html.escape(produced_by)} is not in the results folder)</p>'
    )


# Material columns of the homogeneous wheel, as an engineer reads them.
MATERIAL_COLUMNS = [
    Column("rho_rel", "rho_rel", "%", 100.0),
    *(Column(name) for name in ("E_xx", "E_yy", "E_zz", "G_xy", "G_yz", "G_zx")),
    *(Column(name) for name in ("nu_xy", "nu_yz", "nu_zx")),
]
WHEEL_OBJECTIVES = [
    Column("max_lateral_deflection", "max lateral deflection", "mm", 1e3),
    Column("rms_contact_area", "RMS contact area", "m^2"),
    Column("inverse_rms_contact_area", "1/RMS contact area", "1/m^2"),
    Column("max_torsional_deflection", "max torsional deflection", "deg", DEG),
]
CELL_COLUMNS = [
    Column("tradeoff", "trade-off"),
    Column("cell"),
    Column("material"),
    Column("model"),
    Column("t_cell", "t", "mm", 1e3),
    Column("L_cell", "L", "mm", 1e3),
    Column("H_cell", "H", "mm", 1e3),
    Column("theta_cell", "theta", "deg", DEG),
    Column("rho_rel", "rho_rel", "%", 100.0),
    Column("e_s"),
    Column("mean_abs_error", "mean |error|", "%", 100.0),
    Column("yield_utilisation", "yield utilisation"),
    Column("buckling_utilisation", "buckling utilisation"),
    Column("feasible"),
    Column("critical_strut", "critical strut"),
]


# --- the answer ---------------------------------------------------------------------------


def section_answer(campaign) -> Section:
    rec = recommend(campaign.targets, campaign.tradeoffs, campaign.cells)
    parts = []
    t = campaign.targets
    if t is None:
        parts.append(_not_run("wheel size and stiffness", "system/targets.json"))
    else:
        parts.append(
            key_value_table(
                [
                    ("wheel diameter D_w", format_value(t["D_w"]), "m"),
                    ("wheel width b_w", format_value(t["b_w"]), "m"),
                    ("hub diameter D_h", format_value(t["D_h"]), "m"),
                    ("vertical stiffness K_V", format_value(t["K_V"], 1e-3), "kN/m"),
                    ("lateral stiffness K_L", format_value(t["K_L"], 1e-3), "kN/m"),
                    ("torsional stiffness K_T", format_value(t["K_T"]), "N m/rad"),
                    ("wheel load W_w", format_value(t["W_w"]), "N"),
                    ("system optimum", f"{t['objective']} ({t['reading']} reading)", ""),
                ]
            )
        )
        parts.append(_p(f"Why {t['objective']}: {t['objective_reason']}.", "note"))
    parts.append(f'<p class="choice"><b>Trade-off chosen:</b> {html.escape(rec.why)}.</p>')
    if rec.cell is not None:
        cell = rec.cell
        parts.append(
            key_value_table(
                [
                    ("trade-off", str(cell["tradeoff"]), ""),
                    ("cell", f"{cell['cell']} ({cell['model']})", ""),
                    ("base material", str(cell["material"]), ""),
                    ("strut thickness t", format_value(cell.get("t_cell"), 1e3), "mm"),
                    ("cell size L", format_value(cell.get("L_cell"), 1e3), "mm"),
                    ("relative density", format_value(cell["rho_rel"], 100.0), "%"),
                    ("mean |property error|", format_value(cell["mean_abs_error"], 100.0), "%"),
                    ("yield utilisation (margin)", _margin(cell["yield_utilisation"]), ""),
                    ("buckling utilisation (margin)", _margin(cell["buckling_utilisation"]), ""),
                    ("critical strut", str(cell.get("critical_strut")), ""),
                    ("feasible (no strut yields or buckles)", format_value(bool(cell["feasible"])), ""),
                ]
            )
        )
    if rec.design is not None and t is not None and "max_lateral_deflection" in rec.design.index:
        rows = []
        for name, (key, label, unit, factor) in TARGET_OF_OBJECTIVE.items():
            value, target = float(rec.design[name]), float(t["y_targets"][key])
            rows.append(
                {
                    "objective": label,
                    "unit": unit,
                    "wheel": value * factor,
                    "system target": target * factor,
                    "wheel / target": value / target if target else math.nan,
                }
            )
        frame = pd.DataFrame(rows)
        parts.append(
            "<h3>Its objectives against the system level's targets (targets.json)</h3>"
            + html_table(frame, ["objective", "unit", "wheel", "system target", "wheel / target"])
        )
        parts.append(
            _p(
                "The system targets q_1..q_3 are what the chosen system optimum's stiffnesses imply at the FE "
                "scenarios' wheel load (eqs 6.6-6.8); the wheel's values are its component-level objectives on "
                "rigid ground (thesis section 6.3.2: rigid ground does not link the two levels exactly).",
                "note",
            )
        )
    elif rec.design is not None:
        parts.append(_p("The campaign's evaluator gives no wheel objectives to set against the targets.", "note"))
    if rec.cell is not None:
        parts.append(_verified_answer(campaign, rec))
    return Section("answer", "The recommended wheel", "\n".join(parts))


# The command that runs the verification stage and rebuilds this page (workflow/rules/verify.smk).
VERIFY_COMMAND = "snakemake --cores all verify"


def _verified_answer(campaign, rec) -> str:
    """The recommended wheel as a lattice, strut by strut: its verified objectives against
    the homogeneous trade-off and the system targets, and its struts' margins."""
    rows = verified_rows(campaign.errors, rec)
    if rows is None:
        if campaign.errors is None:
            why = "the verification stage has not run"
        else:
            why = "its cell is not among the verified wheels (verification.per_tradeoff, verification.cell_types)"
        return (
            f'<p class="notverified"><b>Not verified:</b> {html.escape(why)}; the objectives above are the '
            f"homogeneous wheel's. Run <code>{html.escape(VERIFY_COMMAND)}</code> (or <code>make verify</code>) "
            f"to simulate this wheel strut by strut and add its verified objectives and strut margins here.</p>"
        )
    by_scenario = {r["scenario"]: r for _, r in rows.iterrows()}
    t = campaign.targets
    table = []
    for name, (key, label, unit, factor) in TARGET_OF_OBJECTIVE.items():
        row = by_scenario.get(SCENARIO_OF_OBJECTIVE[name])
        if row is None:
            continue
        value, homogeneous = float(row[name]), float(row[f"homogeneous_{name}"])
        target = float(t["y_targets"][key]) if t else math.nan
        table.append(
            {
                "objective": label,
                "unit": unit,
                "scenario": row["scenario"],
                "run": row["status"],
                "lattice wheel": value * factor,
                "homogeneous": homogeneous * factor,
                "e_k (%)": 100.0 * (value / homogeneous - 1.0) if homogeneous else math.nan,
                "system target": target * factor,
                "lattice / target": value / target if target else math.nan,
            }
        )
    parts = [
        f"<h3>Verified: the {html.escape(str(rec.cell['cell']))} lattice of {html.escape(str(rec.cell['material']))} "
        "modelled strut by strut (verify/errors.parquet)</h3>",
        html_table(
            pd.DataFrame(table),
            [
                "objective",
                "unit",
                "scenario",
                "run",
                "lattice wheel",
                "homogeneous",
                "e_k (%)",
                "system target",
                "lattice / target",
            ],
        ),
        _p(
            "e_k: the lattice wheel against the homogeneous trade-off it stands for (thesis Table 6-10); "
            "lattice / target: how far it meets the system level's targets (Table 6-11; 1 = met exactly, a "
            "deflection below 1 is a stiffer wheel than the system level asked for).",
            "note",
        ),
    ]
    margins = []
    for scenario, row in by_scenario.items():
        margins += [
            (
                f"{scenario}: peak yield utilisation (margin)",
                f"{_margin(row['yield_utilisation'])}, strut {row['yield_strut']} at {format_value(row['yield_time'])} s",
                "",
            ),
            (
                f"{scenario}: peak buckling utilisation (margin)",
                f"{_margin(row['buckling_utilisation'])}, strut {row['buckling_strut']} at "
                f"{format_value(row['buckling_time'])} s, bow {format_value(row.get('buckling_bow'))} x its initial",
                "",
            ),
            (f"{scenario}: struts that reached their Euler load", format_value(row.get("buckled_struts")), ""),
        ]
    cell = rec.cell
    margins.append(
        (
            "the cell stage's prediction: yield / buckling utilisation",
            f"{format_value(cell['yield_utilisation'])} / {format_value(cell['buckling_utilisation'])}",
            "",
        )
    )
    parts.append("<h3>Its struts' margins in the direct model</h3>" + key_value_table(margins))
    worst = max(float(r["buckling_utilisation"]) for r in by_scenario.values())
    worst_yield = max(float(r["yield_utilisation"]) for r in by_scenario.values())
    if worst > 1.0 or worst_yield > 1.0:
        parts.append(
            _p(
                "A strut of this wheel"
                + (", which the cell stage called feasible," if bool(cell["feasible"]) else "")
                + " "
                + ("yields" if worst_yield > 1.0 else "")
                + (" and " if worst_yield > 1.0 and worst > 1.0 else "")
                + ("buckles" if worst > 1.0 else "")
                + " in the direct model (utilisation above 1): its margins above are negative.",
                "warning",
            )
        )
    parts.append(
        _p(
            "Yield: the axial stress of the strut elements (the frames carry no rotations, so the end bending "
            "stress the cell stage adds is not seen). Buckling: each strut's compression against its pin-ended "
            "Euler load, the cell stage's rule; the struts are several beam elements with an initial bow, so the "
            "direct model buckles them itself and the bow shows it.",
            "note",
        )
    )
    return "\n".join(parts)


def _margin(utilisation) -> str:
    if utilisation is None or (isinstance(utilisation, float) and math.isnan(utilisation)):
        return "–"
    return f"{format_value(utilisation)} ({format_value(100.0 * (1.0 - float(utilisation)))} %)"


# --- system level -------------------------------------------------------------------------

_OPTIMA_COLUMNS = [
    Column("objective"),
    Column("mission"),
    Column("D_w"),
    Column("b_w"),
    Column("K_V"),
    Column("K_L"),
    Column("K_T"),
    Column("P_total"),
    Column("E_total"),
    Column("L_total", "L_total", "km", 1e-3),
    Column("t_total", "t_total", "days", 1 / 86400.0),
    Column("sinkage", "sinkage", "mm", 1e3),
    Column("contact_area"),
]


def section_system(campaign) -> Section:
    if campaign.optima is None:
        return Section("system", "System level", _not_run("system optimisation", "system/optima.parquet"))
    reading = campaign.targets["reading"] if campaign.targets else "reconstructed"
    optima = campaign.optima
    used = optima[optima["reading"] == reading]
    parts = [
        _p(
            f"The 14 single-objective optima (thesis Tables 4-7 and 4-8) in the {reading} reading, the reading the "
            f"hand-off uses (system.reading). Each row is the wheel that minimises one objective."
        ),
        html_table(used, _OPTIMA_COLUMNS, "system/optima", shown=14),
    ]
    for other in sorted(set(optima["reading"]) - {reading}):
        rows = optima[optima["reading"] == other]
        parts.append(
            f"<details><summary>The same optima in the {html.escape(other)} reading (not the answer: "
            f"kept to show what the equations as printed give)</summary>"
            + html_table(rows, _OPTIMA_COLUMNS, "system/optima", shown=14)
            + "</details>"
        )
    if campaign.fronts is not None:
        fronts = campaign.fronts
        counts = fronts.groupby("mission").size().to_dict()
        parts.append(
            _p(
                "NSGA-II fronts of all the objectives of each mission: "
                + ", ".join(f"{mission} {n} non-dominated wheels" for mission, n in sorted(counts.items()))
                + "."
            )
        )
        shown = [Column("mission"), *(Column(c) for c in ("D_w", "b_w", "K_V", "K_L", "K_T"))]
        parts.append(
            "<details><summary>Front designs</summary>" + html_table(fronts, shown, "system/fronts", 0) + "</details>"
        )
    for name in ("fig_4_5_prospecting_optima.png", "fig_4_6_berm_optima.png"):
        path = campaign.figure("system", name)
        if path is not None:
            parts.append(embedded_figure(path))
    return Section("system", "System level (thesis chapter 4)", "\n".join(parts))


_PARAMETER_UNITS = {"D_w": "m", "b_w": "m", "K_V": "N/m", "K_L": "N/m", "K_T": "N m/rad", "C_D": "N s/m", "K_D": "N/m"}


def section_sweeps(campaign) -> Section:
    if campaign.sweeps is None:
        return Section("sweeps", "Parametric sweeps", _not_run("Appendix A sweeps", "system/sweeps.parquet"))
    sweeps = campaign.sweeps
    summary = (
        sweeps.groupby(["study", "parameter"], sort=False)
        .agg(points=("x", "nunique"), low=("x", "min"), high=("x", "max"), metrics=("metric", "nunique"))
        .reset_index()
    )
    summary["unit"] = [_PARAMETER_UNITS.get(p, "-") for p in summary["parameter"]]
    parts = [
        _p("Each swept parameter, its range and the number of metrics computed along it (thesis Appendix A)."),
        html_table(
            summary, ["study", "parameter", "unit", "low", "high", "points", "metrics"], caption="sweeps.parquet"
        ),
    ]
    figures = [p for p in campaign.stage_figures("system") if p.name.startswith("fig_A")]
    parts.extend(embedded_figure(p) for p in figures)
    return Section("sweeps", "Parametric sweeps (thesis Appendix A)", "\n".join(parts))


# --- component level ----------------------------------------------------------------------


# pymoo's objectives of the wheelsim campaign (eq 6.1), as the 3-D front shows them.
FRONT_AXES = {
    "F_0": ("max lateral deflection", "mm", 1e3),
    "F_1": ("1/RMS contact area", "1/m^2", 1.0),
    "F_2": ("max torsional deflection", "deg", DEG),
}


def section_component(campaign) -> Section:
    if campaign.archive is None:
        return Section("component", "Component level", _not_run("component campaign", "component/archive.parquet"))
    archive, pareto, settings = campaign.archive, campaign.pareto, campaign.settings
    status = archive["status"].value_counts().to_dict()
    parts = [
        _p(
            f"{len(archive)} designs evaluated with the {settings['evaluator']} evaluator "
            f"({', '.join(f'{n} {s}' for s, n in sorted(status.items()))}); "
            f"{0 if pareto is None else len(pareto)} are on the Pareto front."
        )
    ]
    if campaign.mesh:
        mesh = campaign.mesh
        parts.append(
            _p(
                f"Mesh: {mesh.get('n_nodes')} nodes, {mesh.get('n_hexahedra')} hexahedra, "
                f"{mesh.get('n_shells')} shells (component/mesh/mesh.json).",
                "note",
            )
        )
    if settings["evaluator"] == "wheelsim" and pareto is not None and len(pareto):
        parts.append(_front_3d(archive, pareto, campaign.tradeoffs))
    for name in ("objective_planes.png", "hypervolume.png"):
        path = campaign.figure("component", name)
        if path is not None:
            parts.append(embedded_figure(path))
    if pareto is not None and len(pareto):
        shown = [
            Column("evaluation"),
            Column("generation"),
            *MATERIAL_COLUMNS,
            *WHEEL_OBJECTIVES,
            Column("f1"),
            Column("f2"),
        ]
        parts.append("<h3>Pareto front</h3>" + html_table(pareto, shown, "component/pareto", shown=10))
    return Section("component", "Component level (thesis section 6.1)", "\n".join(parts))


def _front_3d(archive, pareto, tradeoffs) -> str:
    ok = archive[archive["status"] == "ok"].drop_duplicates("design_id")
    on_front = set(pareto["design_id"])
    chosen = {}
    if tradeoffs is not None:
        for _, row in tradeoffs.iterrows():
            chosen.setdefault(row["design_id"], []).append(row["tradeoff"])
    f_columns = ["F_0", "F_1", "F_2"]
    points = []
    for _, row in ok.iterrows():
        values = [float(row[c]) * FRONT_AXES[c][2] for c in f_columns]
        kind = "tradeoff" if row["design_id"] in chosen else ("pareto" if row["design_id"] in on_front else "archive")
        name = f"{'/'.join(chosen[row['design_id']])} " if row["design_id"] in chosen else ""
        label = f"{name}evaluation {int(row['evaluation'])}: " + ", ".join(
            f"{FRONT_AXES[c][0]} {format_value(v)} {FRONT_AXES[c][1]}" for c, v in zip(f_columns, values)
        )
        points.append((values, kind, label))
    axes = [f"{FRONT_AXES[c][0]} ({FRONT_AXES[c][1]})" for c in f_columns]
    return (
        "<h3>Pareto front in 3-D</h3>"
        + pareto_3d(points, axes)
        + _p(
            "grey: feasible designs; blue: Pareto front; red: trade-offs. Axes scaled to the range of each objective.",
            "note",
        )
    )


def section_progress(campaign) -> Section:
    if campaign.progress is None:
        return Section("progress", "Campaign progress", _not_run("progress per generation", "component/progress.csv"))
    progress = campaign.progress.copy()
    columns = [
        Column("generation", "generation", "-"),
        Column("evaluations_done", "evaluations done", "-"),
        Column("evaluations_total", "of", "-"),
        Column("evaluations_failed", "failed", "-"),
        Column("evaluations_infeasible", "infeasible", "-"),
        Column("runs", "solver runs", "-"),
        Column("runs_cached", "cached runs", "-"),
        Column("hypervolume", "hypervolume", "objective units"),
        Column("seconds_per_evaluation", "time per evaluation", "s"),
        Column("eta_s", "expected time left", "min", 1 / 60.0),
    ]
    note = _p(
        "One row per generation (component/progress.csv); the same line is printed in each generation's tell log. "
        "The time per evaluation is the generation's wall time (ask to tell) over its designs, all cores together; "
        "the time left assumes the campaign's mean generation time and the budget of the config that ran it.",
        "note",
    )
    return Section("progress", "Campaign progress", html_table(progress, columns, shown=12) + note)


def section_tradeoffs(campaign) -> Section:
    if campaign.tradeoffs is None:
        return Section("tradeoffs", "Trade-off designs", _not_run("trade-off selection", "component/tradeoffs.parquet"))
    tradeoffs = campaign.tradeoffs
    columns = [Column("tradeoff", "trade-off"), Column("score", "eq 6.4 score"), *MATERIAL_COLUMNS, *WHEEL_OBJECTIVES]
    columns += [Column("f1"), Column("f2")]
    parts = [
        _p(
            "The designs chosen from the archive by thesis Table 6-3 (ML, MA, MT: the best of one objective; TO-1..3: "
            "the weighted sums of eq 6.4), in physical units."
        ),
        html_table(tradeoffs, columns, "component/tradeoffs"),
    ]
    frame_columns = [c for c in tradeoffs.columns if c.startswith("frames_")]
    if frame_columns:
        rows = []
        for _, row in tradeoffs.iterrows():
            for column in frame_columns:
                rows.append({"trade-off": row["tradeoff"], "scenario": column[len("frames_") :], "frames": row[column]})
        paths = pd.DataFrame(rows)
        parts.append(
            "<h3>Frames to open in ParaView</h3>"
            + _p("Each re-run's ParaView series (File > Open, the .pvd file); paths relative to the project folder.")
            + html_table(paths, ["trade-off", "scenario", "frames"], shown=6)
        )
    path = campaign.figure("component", "tradeoff_objectives.png")
    if path is not None:
        parts.append(embedded_figure(path))
    return Section("tradeoffs", "Trade-off designs (thesis Table 6-4)", "\n".join(parts))


# --- the thesis's Table 6-4 wheels through this solver -----------------------------------

# Fig 6.4's three objectives: (key in the record, label, unit shown, factor from the record's unit).
# Torsion is compared in degrees, the unit the thesis reads Fig 6.4 in.
TABLE_6_4_OBJECTIVES = (
    ("max_lateral_deflection", "lateral deflection", "mm", 1e3),
    ("rms_contact_area", "RMS contact area", "m^2", 1.0),
    ("max_torsional_deflection_deg", "max torsion", "deg", 1.0),
)
# The static-stiffness evidence: (label, unit, wheelsim key, CalculiX key, closed-form key, closed-form kind).
TABLE_6_4_EVIDENCE = (
    ("torsional stiffness K_T", "N m/rad", "wheelsim_K_T", "calculix_K_T", "hand_K_T_exact", "exact"),
    ("lateral stiffness K_L", "N/m", "wheelsim_K_L", "calculix_K_L", "hand_K_L_upper_bound", "upper bound"),
)
TABLE_6_4_RECORD = "reference/table_6_4.json"


def _number(value):
    """A record's number, or None where the record holds none (a failed run: null or NaN)."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return None
    return float(value)


def _ratio(ours, thesis):
    ours, thesis = _number(ours), _number(thesis)
    return None if ours is None or thesis is None or thesis == 0.0 else ours / thesis


def _record_key(record: dict, key: str):
    try:
        return record[key]
    except KeyError:
        raise ValueError(f"{TABLE_6_4_RECORD}: no '{key}' (rewrite it with solver/bench/table_6_4.py)") from None


def table_6_4_objectives(record: dict) -> pd.DataFrame:
    """One row per Table 6-4 design: our objectives beside Fig 6.4's, and ours / thesis.

    Columns ``<key>`` (ours), ``thesis_<key>`` and ``ratio_<key>`` for each objective, in the
    record's units (m, m^2, deg); the thesis gives no numbers for the trade-offs, only bounds."""
    thesis = _record_key(record, "thesis_fig_6_4")
    rows = []
    for design, run in _record_key(record, "designs").items():
        row = {"design": design, "status": run.get("status"), "wheel_mass_kg": _number(run.get("wheel_mass_kg"))}
        for key, *_ in TABLE_6_4_OBJECTIVES:
            row[key] = _number(run.get(key))
            row[f"thesis_{key}"] = _number(thesis.get(design, {}).get(key))
            row[f"ratio_{key}"] = _ratio(row[key], row[f"thesis_{key}"])
        rows.append(row)
    return pd.DataFrame(rows)


def table_6_4_evidence(evidence: dict) -> pd.DataFrame:
    """The static stiffnesses of the MT core: wheelsim, CalculiX and the closed form."""
    rows = []
    for label, unit, ours, calculix, hand, kind in TABLE_6_4_EVIDENCE:
        rows.append(
            {
                "quantity": label,
                "unit": unit,
                "wheelsim": _number(evidence.get(ours)),
                "calculix": _number(evidence.get(calculix)),
                "closed_form": _number(evidence.get(hand)),
                "closed_form_kind": kind,
                "ratio_calculix": _ratio(evidence.get(ours), evidence.get(calculix)),
            }
        )
    return pd.DataFrame(rows)


def table_6_4_patch(evidence: dict) -> pd.DataFrame:
    """The banded wheel's ground patch under the MT runs' loads, in wheelsim and CalculiX."""
    rows = []
    for solver, key in (("wheelsim", "wheelsim_patch"), ("CalculiX", "calculix_patch")):
        patch = evidence.get(key)
        if patch:
            rows.append(
                {
                    "solver": solver,
                    "patch_nodes": patch.get("patch_nodes"),
                    "lateral_deflection": _number(patch.get("lateral_deflection")),
                    "torsional_deflection": _number(patch.get("torsional_deflection")),
                }
            )
    return pd.DataFrame(rows)


def _table_6_4_note(record: dict) -> str:
    """The record's mesh and settings, so a reader sees what the numbers were run on."""
    mesh = record.get("mesh") or {}
    simulation = record.get("simulation") or {}
    band = record.get("tread_band") or {}
    loads = record.get("loads") or {}
    parts = [
        f"Run with {record.get('config')} by solver/bench/table_6_4.py: mesh "
        f"{mesh.get('radial')} x {mesh.get('circumferential')} x {mesh.get('axial')} "
        "(radial x circumferential x axial hexahedra)",
        f"gravity {format_value(record.get('gravity'))} m/s^2",
        "loads " + ", ".join(f"{name} {format_value(value)} N" for name, value in loads.items()),
        f"base density {format_value(record.get('base_density'))} kg/m^3",
    ]
    if band.get("enabled"):
        parts.append(
            f"tread band {format_value(band.get('thickness'), 1e3)} mm, E {format_value(band.get('E'), 1e-9)} GPa, "
            f"nu {format_value(band.get('nu'))}"
        )
    if simulation:
        parts.append("deck " + ", ".join(f"{name} {format_value(value)}" for name, value in simulation.items()))
    return _p("; ".join(parts) + ".", "note")


def section_table_6_4(campaign) -> Section:
    anchor, title = "table-6-4", "Thesis Table 6-4 wheels through this solver (beside Fig 6.4)"
    record = campaign.table_6_4
    if record is None:
        return Section(anchor, title, _not_run("the Table 6-4 record", TABLE_6_4_RECORD))
    objectives = table_6_4_objectives(record)
    columns = [Column("design"), Column("status")]
    for key, label, unit, factor in TABLE_6_4_OBJECTIVES:
        columns += [
            Column(key, f"{label}, ours", unit, factor),
            Column(f"thesis_{key}", f"{label}, thesis", unit, factor),
            Column(f"ratio_{key}", f"{label}, ours / thesis", "-"),
        ]
    columns.append(Column("wheel_mass_kg", "core mass", "kg"))
    parts = [
        _p(
            "The six designs of thesis Table 6-4 (its relative densities and moduli), each run through both drive "
            "scenarios with the campaign's own mesh, decks, solver and objectives at thesis size, beside the values "
            "the thesis reads off Fig 6.4 (section 6.1.3). "
            f"The thesis gives the trade-offs only as bounds: {record.get('thesis_fig_6_4_tradeoffs') or '–'}."
        ),
        f'<div class="table-6-4">{html_table(objectives, columns, shown=len(objectives))}</div>',
    ]
    failed = objectives[objectives["status"] != "ok"]
    for _, row in failed.iterrows():
        reason = record["designs"][row["design"]].get("reason")
        parts.append(_p(f"{row['design']}: {row['status']}: {reason}", "note"))
    evidence = record.get("evidence")
    if evidence:
        stiffness_columns = [
            Column("quantity"),
            Column("unit", "unit", "text"),
            Column("wheelsim"),
            Column("calculix", "CalculiX"),
            Column("closed_form", "closed form"),
            Column("closed_form_kind", "closed form is"),
            Column("ratio_calculix", "wheelsim / CalculiX", "-"),
        ]
        mesh = evidence.get("mesh") or []
        parts.append(
            "<h3>Independent evidence: the MT core's static stiffness</h3>"
            + _p(
                "The same MT wheel loaded statically in wheelsim, in CalculiX (another finite-element solver) and by "
                f"the closed form of the orthotropic annulus, on the {' x '.join(str(n) for n in mesh)} mesh."
            )
            + f'<div class="table-6-4-evidence">{html_table(table_6_4_evidence(evidence), stiffness_columns)}</div>'
        )
        patch = table_6_4_patch(evidence)
        if len(patch):
            loads = evidence.get("patch_loads") or {}
            patch_columns = [
                Column("solver"),
                Column("patch_nodes", "patch nodes", "-"),
                Column("lateral_deflection", "lateral deflection", "mm", 1e3),
                Column("torsional_deflection", "torsional deflection", "deg", DEG),
            ]
            parts.append(
                _p(
                    "The banded wheel's ground patch under the MT runs' own loads (lateral force "
                    f"{format_value(loads.get('lateral_force'))} N, torque {format_value(loads.get('torque'))} N m):"
                )
                + html_table(patch, patch_columns)
            )
    else:
        parts.append(
            _p("The record holds no static-stiffness evidence (solver/bench/table_6_4.py --evidence).", "note")
        )
    reading = record.get("reading")
    if reading:
        parts.append("<h3>Which side is right</h3>" + _p(reading))
    parts.append(_table_6_4_note(record))
    return Section(anchor, title, "\n".join(parts))


# --- cells, verification ------------------------------------------------------------------


def section_cells(campaign) -> Section:
    if campaign.cells is None:
        return Section("cells", "Unit cells", _not_run("cell optimisation", "cells/cells.parquet"))
    cells = campaign.cells
    fitted = cells[cells["fit"] == "all"] if "fit" in cells.columns else cells
    best = fitted.sort_values("e_s", kind="stable").groupby(["tradeoff", "cell"], sort=False).head(1)
    best = best.sort_values(["tradeoff", "e_s"], kind="stable")
    feasible = int(fitted["feasible"].astype(bool).sum())
    parts = [
        _p(
            f"{len(cells)} fits: every trade-off x cell type x base material, fitted to all the properties and "
            f"to single properties (Tables 6-7, 6-8). {feasible} of the {len(fitted)} full fits are feasible "
            f"(no strut yields or buckles under the trade-off's strain history; utilisation <= 1 with the "
            f"config's safety factors). Below: the best material of each trade-off and cell type."
        ),
        html_table(best, CELL_COLUMNS, "cells/cells", shown=12),
        "<details><summary>Every fit</summary>"
        + html_table(cells, [Column("fit"), *CELL_COLUMNS], "cells/cells", shown=0)
        + "</details>",
    ]
    path = campaign.figure("cells", "cell_errors.png")
    if path is not None:
        parts.append(embedded_figure(path))
    return Section("cells", "Unit cells (thesis section 6.2)", "\n".join(parts))


def _per_wheel(errors):
    """One row per verified wheel: each objective from the row of the scenario that measures it."""
    keys = ["tradeoff", "cell", "material"]
    wheels = errors[keys].drop_duplicates().reset_index(drop=True)
    for name, scenario in SCENARIO_OF_OBJECTIVE.items():
        part = errors[errors["scenario"] == scenario].drop_duplicates(keys)
        wanted = [c for c in (name, f"homogeneous_{name}") if c in part.columns]
        wheels = wheels.merge(part[keys + wanted], on=keys, how="left")
    for column in ("e_y1", "e_y2", "e_y3", "e_sys_y1", "e_sys_y2", "e_sys_y3", "K_L_eq", "K_V_eq", "K_T_eq"):
        if column in errors.columns:
            wheels[column] = [
                errors.loc[
                    (errors["tradeoff"] == w["tradeoff"])
                    & (errors["cell"] == w["cell"])
                    & (errors["material"] == w["material"]),
                    column,
                ].max()
                for _, w in wheels.iterrows()
            ]
    return wheels


_VERIFIED_OBJECTIVES = [
    Column("tradeoff", "trade-off"),
    Column("cell"),
    Column("material"),
    Column("max_lateral_deflection", "lateral deflection", "mm", 1e3),
    Column("homogeneous_max_lateral_deflection", "homogeneous", "mm", 1e3),
    Column("e_y1", "e_y1", "%", 100.0),
    Column("rms_contact_area", "RMS contact area", "m^2"),
    Column("homogeneous_rms_contact_area", "homogeneous", "m^2"),
    Column("e_y2", "e_y2", "%", 100.0),
    Column("max_torsional_deflection", "torsional deflection", "deg", DEG),
    Column("homogeneous_max_torsional_deflection", "homogeneous", "deg", DEG),
    Column("e_y3", "e_y3", "%", 100.0),
]
_VERIFIED_SYSTEM = [
    Column("tradeoff", "trade-off"),
    Column("cell"),
    Column("material"),
    Column("e_sys_y1", "e_sys,1 lateral", "%", 100.0),
    Column("e_sys_y2", "e_sys,2 area", "%", 100.0),
    Column("e_sys_y3", "e_sys,3 torsion", "%", 100.0),
    Column("K_L_eq", "K_L through q_1"),
    Column("K_V_eq", "K_V through q_2"),
    Column("K_T_eq", "K_T through q_3"),
]
_VERIFIED_STRUTS = [
    Column("tradeoff", "trade-off"),
    Column("cell"),
    Column("material"),
    Column("scenario"),
    Column("status"),
    Column("yield_utilisation", "peak yield utilisation"),
    Column("yield_strut", "strut"),
    Column("buckling_utilisation", "peak buckling utilisation"),
    Column("buckling_strut", "strut"),
    Column("buckling_time", "at"),
    Column("buckling_bow", "bow / initial"),
    Column("buckled_struts", "struts at Euler load"),
    Column("cell_yield_utilisation", "cell stage: yield"),
    Column("cell_buckling_utilisation", "cell stage: buckling"),
    Column("cell_feasible", "cell stage: feasible"),
]
_VERIFIED_RUNS = [
    Column("tradeoff", "trade-off"),
    Column("cell"),
    Column("material"),
    Column("scenario"),
    Column("status"),
    Column("reason"),
    Column("n_struts", "struts"),
    Column("strut_elements", "elements per strut"),
    Column("n_nodes", "nodes"),
    Column("steps"),
    Column("added_mass_ratio", "added mass ratio"),
    Column("wall_time_s", "wall time"),
    Column("frames", "frames (ParaView)"),
]


def section_verification(campaign) -> Section:
    if campaign.errors is None:
        return Section(
            "verification",
            "Verification",
            _not_run("verification of the lattice wheel (thesis section 6.3)", "verify/errors.parquet")
            + _p(f"Run {VERIFY_COMMAND} (make verify) to simulate the trade-offs' best cells strut by strut."),
        )
    errors = campaign.errors
    if errors.empty:
        return Section(
            "verification",
            "Verification (thesis section 6.3)",
            _p("The verification stage ran, but no cell of the cell stage is feasible: no lattice wheel to verify."),
        )
    status = errors["status"].value_counts().to_dict()
    wheels = _per_wheel(errors)
    parts = [
        _p(
            f"{len(wheels)} lattice wheel{'s' if len(wheels) != 1 else ''} modelled strut by strut, each in both drive scenarios "
            f"({', '.join(f'{n} runs {s}' for s, n in sorted(status.items()))}), against the homogeneous trade-off "
            "it stands for (e_k, thesis Table 6-10) and the system level's targets (Table 6-11)."
        ),
        "<h3>Objectives against the homogeneous trade-offs (Table 6-10)</h3>"
        + html_table(wheels, _VERIFIED_OBJECTIVES, "verify/errors"),
        "<h3>Against the system targets (Table 6-11)</h3>" + html_table(wheels, _VERIFIED_SYSTEM, "verify/errors"),
        "<h3>Struts</h3>" + html_table(errors, _VERIFIED_STRUTS, "verify/errors"),
    ]
    bad = errors[
        errors["cell_feasible"].astype(bool)
        & ((errors["yield_utilisation"] > 1.0) | (errors["buckling_utilisation"] > 1.0))
    ]
    for _, row in bad.iterrows():
        what = []
        if row["yield_utilisation"] > 1.0:
            what.append(
                f"yields (axial stress {format_value(row['yield_utilisation'])} x the yield stress, strut "
                f"{row['yield_strut']} at {format_value(row['yield_time'])} s)"
            )
        if row["buckling_utilisation"] > 1.0:
            what.append(
                f"buckles (compression {format_value(row['buckling_utilisation'])} x its Euler load, strut "
                f"{row['buckling_strut']} at {format_value(row['buckling_time'])} s)"
            )
        parts.append(
            _p(
                f"The cell stage called the {row['cell']} cell of {row['material']} for {row['tradeoff']} feasible; "
                f"in the direct model, {row['scenario']} drive, a strut " + " and ".join(what) + ".",
                "warning",
            )
        )
    parts.append(
        "<details><summary>The runs</summary>" + html_table(errors, _VERIFIED_RUNS, "verify/errors", 0) + "</details>"
    )
    parts.extend(embedded_figure(p) for p in campaign.stage_figures("verify"))
    return Section("verification", "Verification (thesis section 6.3)", "\n".join(parts))


# --- the thesis beside the project --------------------------------------------------------

THESIS_COLUMNS = ["quantity", "unit", "thesis", "project", "difference", "status", "reason"]


def thesis_rows(comparison: pd.DataFrame) -> pd.DataFrame:
    """The comparison rows as shown: the difference in % or percentage points."""
    shown = comparison.copy()
    relative = shown["difference_kind"] == "relative"
    shown["difference"] = [
        f"{format_value(100.0 * d)} %" if rel else f"{format_value(d)} pts"
        for d, rel in zip(shown["difference"], relative)
    ]
    return shown


def section_thesis(campaign) -> Section:
    if campaign.comparison is None:
        return Section(
            "thesis", "The thesis beside the project", _not_run("thesis comparison", "thesis_comparison.parquet")
        )
    comparison = campaign.comparison
    counts = comparison["status"].value_counts().to_dict()
    parts = [
        _p(
            f"Every value of the thesis the project reproduces (lunarwheel.thesis_comparison.comparison_table(), the "
            f"table its tests assert): {len(comparison)} values, "
            + ", ".join(f"{n} {s}" for s, n in sorted(counts.items()))
            + ". The difference is project/thesis - 1 in %, or the project's minus the thesis's percentage error in "
            "points; where it exceeds the tolerance the documented reason is given."
        )
    ]
    shown = thesis_rows(comparison)
    for table, rows in shown.groupby("table", sort=False):
        n_diff = int((rows["status"] == "differs").sum())
        parts.append(
            f'<details class="thesis" data-table="{html.escape(table)}"><summary>Table {html.escape(table)}: '
            f"{len(rows)} values, {n_diff} differ</summary>"
            + html_table(rows, THESIS_COLUMNS, "thesis_comparison", shown=len(rows))
            + "</details>"
        )
    return Section("thesis", "The thesis beside the project", "\n".join(parts))


# --- provenance ---------------------------------------------------------------------------


def _evaluation_counts(campaign) -> str:
    folder = campaign.folder / "component"
    records = []
    for path in sorted(folder.glob("gen_*/evals/*.json")):
        with open(path, encoding="utf-8") as stream:
            loaded = json.load(stream)
        # A batch job's file holds the list of its records.
        records.extend(loaded if isinstance(loaded, list) else [loaded])
    journal = folder / "evaluations.log"
    real = journal.read_text(encoding="utf-8").splitlines() if journal.is_file() else []
    runs = [r for r in records if r.get("status") not in ("absent", "infeasible")]
    cached = sum(bool(r.get("cached")) for r in runs)
    parts = [
        _p(
            f"{len(records)} evaluation records (design x scenario): {len(runs)} solver runs, {cached} of them served "
            f"from the evaluation cache (same deck and solver version); {len(real)} runs actually simulated "
            f"(evaluations.log, including the trade-off re-runs)."
        )
    ]
    if campaign.archive is not None:
        bad = campaign.archive[campaign.archive["status"] != "ok"]
        if len(bad):
            reasons = bad.groupby(["status", "reason"], dropna=False).size().reset_index(name="designs")
            parts.append(html_table(reasons, ["status", "reason", "designs"], caption="designs not ok, and why"))
        else:
            parts.append(_p("Every design evaluated ok."))
    return "\n".join(parts)


def section_provenance(campaign) -> Section:
    prov = campaign.provenance
    parts = []
    if prov is None:
        parts.append(
            _not_run("provenance record", "provenance.json")
            + _p("Rebuild with the workflow (snakemake) to record the commit, config, versions and stage times.")
        )
    else:
        git = prov.get("git") or {}
        machine = prov.get("machine") or {}
        libraries = prov.get("libraries") or {}
        memory = machine.get("memory_bytes")
        parts.append(
            key_value_table(
                [
                    ("git commit", f"{git.get('commit')}{' (uncommitted changes)' if git.get('dirty') else ''}", ""),
                    ("commit", str(git.get("describe")), ""),
                    ("solver", str(prov.get("solver")), ""),
                    ("libraries", ", ".join(f"{k} {v}" for k, v in libraries.items()), ""),
                    ("machine", f"{machine.get('host')}: {machine.get('platform')}, {machine.get('processor')}", ""),
                    ("cores", str(machine.get("cores")), ""),
                    ("memory", format_value(memory / 2**30) if memory else "–", "GiB"),
                ]
            )
        )
        from .provenance import stage_times

        stages = stage_times(prov.get("jobs") or [])
        if stages:
            frame = pd.DataFrame(stages)
            frame["started"] = [datetime.fromtimestamp(s, UTC).strftime("%Y-%m-%d %H:%M:%S") for s in frame["start"]]
            frame["ended"] = [datetime.fromtimestamp(s, UTC).strftime("%H:%M:%S") for s in frame["end"]]
            columns = [
                Column("stage"),
                Column("jobs", "jobs", "-"),
                Column("started", "started", "UTC"),
                Column("ended", "ended", "UTC"),
                Column("span_s", "wall time", "s"),
                Column("job_seconds", "sum of job times", "s"),
            ]
            parts.append("<h3>When and how long each stage ran</h3>" + html_table(frame, columns))
            parts.append(_p("From Snakemake's job records; jobs of one stage overlap on several cores.", "note"))
        else:
            parts.append(_p("No Snakemake job records (the campaign was not run by the workflow here).", "note"))
        config = prov.get("config")
        if config is not None:
            text = json.dumps(config, indent=1, sort_keys=True)
            parts.append(
                f"<details><summary>The full resolved config</summary><pre>{html.escape(text)}</pre></details>"
            )
    parts.append("<h3>Evaluations</h3>" + _evaluation_counts(campaign))
    return Section("provenance", "Provenance", "\n".join(parts))


SECTIONS = (
    section_answer,
    section_system,
    section_sweeps,
    section_component,
    section_progress,
    section_tradeoffs,
    section_table_6_4,
    section_cells,
    section_verification,
    section_thesis,
    section_provenance,
)


def build_sections(campaign) -> list[Section]:
    """Every section of the page, in order."""
    return [make(campaign) for make in SECTIONS]
