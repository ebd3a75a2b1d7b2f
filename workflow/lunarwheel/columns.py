"""The column catalog: unit and description of every column of every Parquet table written.

One table, used twice: :func:`write_table` stores each column's ``unit`` and
``description`` in the Parquet schema (pyarrow field metadata, readable by any Parquet
reader, e.g. ``pyarrow.parquet.read_schema(path).field("K_V").metadata`` or DuckDB's
``parquet_schema``), and the report takes its table headers from :func:`column_info`.

Tables are named by their place in the results folder (``system/optima``,
``component/archive``, ...). A column is described by the first pattern of its table that
matches its name (``fnmatch`` patterns such as ``err_*``); families shared by several
tables (the design in physical units, the objectives) are written once below. Units are SI
as stored; ``-`` is dimensionless; a text column has unit ``text``.
"""

from __future__ import annotations

import fnmatch
import io
import json

from .atomic_io import write_bytes_atomic

__all__ = [
    "CATALOG",
    "METRIC_UNITS",
    "column_info",
    "undescribed",
    "schema_with_units",
    "table_bytes",
    "write_table",
    "read_units",
]

# --- families of columns shared by several tables ----------------------------------------

_SYSTEM_DESIGN = [
    ("D_w", "m", "wheel diameter"),
    ("b_w", "m", "wheel width"),
    ("D_h", "m", "hub diameter"),
    ("K_V", "N/m", "vertical wheel stiffness"),
    ("K_L", "N/m", "lateral wheel stiffness"),
    ("K_T", "N m/rad", "torsional wheel stiffness"),
]
# Units of the system metrics (columns of optima/fronts, values of sweeps' `metric`).
METRIC_UNITS = {
    "P_total": ("W", "mean mission power"),
    "P_climb": ("W", "power climbing the design slope"),
    "P_level": ("W", "power on level ground"),
    "P_turn": ("W", "power turning (skid steer)"),
    "P_empty": ("W", "hauling power, bucket empty"),
    "P_full": ("W", "hauling power, bucket full"),
    "P_ex": ("W", "excavation power"),
    "P_weighted": ("W", "weighted power of the mission profile"),
    "E_total": ("J", "mission energy"),
    "E_level": ("J", "energy on level ground"),
    "L_total": ("m", "berm-building distance driven"),
    "t_total": ("s", "berm-building time"),
    "payload": ("kg", "payload per trip"),
    "trips": ("-", "trips to build the berm"),
}
_MISSION_METRICS = [(name, unit, text) for name, (unit, text) in METRIC_UNITS.items()]

_MATERIAL = [
    ("rho_rel", "-", "relative density of the wheel material"),
    ("E_??", "Pa", "Young's modulus of the homogeneous wheel material (axes x forward, y axle, z up)"),
    ("G_??", "Pa", "shear modulus of the homogeneous wheel material"),
    ("nu_??", "-", "Poisson's ratio of the homogeneous wheel material"),
]
# The graded wheel: the same ten per radial layer, suffixed _L1 .. _L6.
_LAYERED = [(f"{pattern}_L?", unit, f"{text}, layer N (from the hub)") for pattern, unit, text in _MATERIAL]

_WHEEL_OBJECTIVES = [
    (
        "max_lateral_deflection",
        "m",
        "maximum lateral deflection of the hub in the skid-steer manoeuvre (objective 1, eq 6.1)",
    ),
    ("rms_contact_area", "m^2", "RMS contact area driving over the step (eq 6.1)"),
    ("inverse_rms_contact_area", "1/m^2", "inverse RMS contact area (objective 2, eq 6.1)"),
    ("max_torsional_deflection", "rad", "maximum torsional deflection driving over the step (objective 3, eq 6.1)"),
    ("f1", "-", "ZDT1 objective 1 (analytic evaluator)"),
    ("f2", "-", "ZDT1 objective 2 (analytic evaluator)"),
]

_EVALUATION = [
    ("evaluation", "-", "evaluation number in the campaign (order of evaluation)"),
    ("generation", "-", "NSGA-II generation"),
    ("index", "-", "row of the design in its generation's population"),
    ("design_id", "text", "hash of the design's canonical values"),
    ("x_*", "-", "normalised design variable in [0, 1]"),
    *_MATERIAL,
    *_LAYERED,
    ("status", "text", "ok, infeasible (compliance not positive definite), failed or timeout"),
    ("reason", "text", "why the design is not ok (solver message, constraint)"),
    ("wall_time_s", "s", "solver wall time of the design's runs (all scenarios)"),
    ("solver_version", "text", "wheelsim --version of the runs"),
    ("libraries", "text", "Python library versions of the evaluation"),
    ("deck_hash_*", "text", "evaluation key of the scenario's run (deck text + solver version)"),
    ("failure_*", "text", "the solver's failure of the scenario's run (summary.json: nan, jacobian, energy, ...)"),
    ("failed_checks_*", "text", "the scenario's failed trust checks, comma separated (empty: all passed)"),
    ("g_compliance", "-", "constraint: largest eigenvalue sign test of the compliance matrix (feasible < 0)"),
    ("g_run", "-", "constraint: 1 when a run failed or timed out"),
    *_WHEEL_OBJECTIVES,
    ("F_*", "objective unit", "pymoo's minimised objective k (1e9 when not ok)"),
    ("G_*", "-", "pymoo's inequality constraint k (feasible <= 0)"),
]

_CELL_PROPERTIES = [
    ("E_??", "Pa", "effective Young's modulus of the cell"),
    ("G_??", "Pa", "effective shear modulus of the cell"),
    ("nu_??", "-", "effective Poisson's ratio of the cell"),
    ("target_rho_rel", "-", "relative density of the trade-off material"),
    ("target_E_??", "Pa", "Young's modulus of the trade-off material (target)"),
    ("target_G_??", "Pa", "shear modulus of the trade-off material (target)"),
    ("target_nu_??", "-", "Poisson's ratio of the trade-off material (target)"),
    ("err_*", "-", "relative error of the cell's property against the target (0.1 = 10 %)"),
]

# --- the tables ---------------------------------------------------------------------------

CATALOG: dict[str, list[tuple[str, str, str]]] = {
    "system/optima": [
        ("reading", "text", "reading of the thesis's chapter 4 equations (printed or reconstructed)"),
        ("objective", "text", "single objective minimised (f1..f14, Tables 4-7 and 4-8)"),
        ("mission", "text", "prospecting or berm building"),
        *_SYSTEM_DESIGN,
        *_MISSION_METRICS,
        ("C_DP", "-", "drawbar-pull coefficient"),
        ("C_r", "-", "rolling-resistance coefficient"),
        ("eta_d", "-", "tractive efficiency"),
        ("C_st", "-", "skid-steer resistance coefficient"),
        ("eta_st", "-", "steering efficiency"),
        ("sinkage", "m", "static sinkage"),
        ("contact_area", "m^2", "contact patch area"),
        ("g_hub", "m", "constraint: hub clearance (feasible <= 0)"),
        ("g_climb", "-", "constraint: climbing the design slope (feasible <= 0)"),
        ("g_dig", "-", "constraint: excavating (feasible <= 0)"),
        ("objective_value", "objective unit", "value of the minimised objective at the optimum"),
        ("slsqp_converged_starts", "-", "SLSQP starts that converged"),
        ("slsqp_spread", "-", "relative spread of the converged SLSQP optima"),
        ("ga_value", "objective unit", "best value of the genetic-algorithm check"),
        ("ga_gap", "-", "(GA value - SLSQP value) / |SLSQP value|"),
        ("evaluations", "-", "model evaluations spent"),
    ],
    "system/fronts": [
        ("reading", "text", "reading of chapter 4 the front is computed in"),
        ("mission", "text", "prospecting or berm building"),
        *_SYSTEM_DESIGN,
        ("f?", "objective unit", "objective of the mission (f1..f6 in W or J, f7..f14 in m, s, W, J)"),
        ("f??", "objective unit", "objective of the mission (f1..f6 in W or J, f7..f14 in m, s, W, J)"),
    ],
    "system/sweeps": [
        ("study", "text", "Appendix A study (figure) the sweep belongs to"),
        ("parameter", "text", "swept parameter"),
        ("x", "parameter unit", "value of the swept parameter (SI)"),
        ("x_normalised", "-", "swept value over its nominal value"),
        ("metric", "text", "metric computed (unit in METRIC_UNITS)"),
        ("value", "metric unit", "value of the metric (SI)"),
    ],
    "component/population": [
        ("generation", "-", "NSGA-II generation"),
        ("index", "-", "row of the design in the population"),
        ("design_id", "text", "hash of the design's canonical values"),
        ("x_*", "-", "normalised design variable in [0, 1]"),
    ],
    "component/objectives": _EVALUATION,
    "component/archive": _EVALUATION,
    "component/pareto": _EVALUATION,
    "component/selected": [
        ("tradeoff", "text", "trade-off design (ML, MA, MT, TO-1..3, thesis Table 6-3)"),
        ("score", "-", "eq 6.4 score of the chosen design (smaller is better)"),
        *_EVALUATION,
    ],
    "component/tradeoffs": [
        ("tradeoff", "text", "trade-off design (ML, MA, MT, TO-1..3, thesis Table 6-3)"),
        *_EVALUATION,
        ("score", "-", "eq 6.4 score of the chosen design (smaller is better)"),
        ("strains_*", "path", "element strain history of the scenario's re-run"),
        ("frames_*", "path", "ParaView series (frames.pvd) of the scenario's re-run"),
        ("strain_axes", "text", "which design axes the strain components 1, 2, 3 are"),
    ],
    "cells/cells": [
        ("tradeoff", "text", "trade-off material the cell is fitted to"),
        ("cell", "text", "unit-cell type"),
        ("model", "text", "closed form or numerical homogenisation"),
        ("material", "text", "base material of the struts"),
        ("fit", "text", "properties fitted: all, or the one named"),
        ("n_fitted", "-", "number of properties fitted"),
        ("t_*", "m", "strut thickness (per direction where the cell has several)"),
        ("L_*", "m", "cell edge length (per direction where the cell has several)"),
        ("H_cell", "m", "cell height (honeycomb)"),
        ("theta_cell", "rad", "cell wall angle (honeycomb)"),
        ("params", "text", "the cell's parameters as JSON (SI)"),
        ("rho_rel", "-", "relative density of the cell"),
        *_CELL_PROPERTIES,
        ("e_s", "-", "mean squared relative error of the fitted properties"),
        ("mean_abs_error", "-", "mean absolute relative error of the fitted properties"),
        ("density", "kg/m^3", "effective density of the cell"),
        ("yield_utilisation", "-", "largest strut stress over the yield stress / safety factor (feasible <= 1)"),
        (
            "buckling_utilisation",
            "-",
            "largest strut load over the Euler buckling load / safety factor (feasible <= 1)",
        ),
        ("feasible", "-", "no strut yields or buckles under the trade-off's strain history"),
        ("critical_strut", "text", "strut with the largest utilisation"),
        ("yield_strut", "text", "strut with the largest yield utilisation"),
        ("buckling_strut", "text", "strut with the largest buckling utilisation"),
        ("slenderness", "-", "strut length over thickness"),
        ("n_states", "-", "strain states checked"),
        ("strain_source", "text", "where the checked strains come from"),
        ("n_evaluations", "-", "model evaluations of the fit"),
    ],
    "verify/errors": [
        ("tradeoff", "text", "trade-off design the verified cell was fitted to"),
        ("cell", "text", "unit-cell type of the lattice wheel"),
        ("material", "text", "base material of the struts"),
        ("arrangement", "text", "how the cells fill the annulus (cylindrical or cartesian)"),
        ("scenario", "text", "drive scenario of the run (maneuver or obstacle, thesis Table 6-1)"),
        ("status", "text", "ok, failed or timeout (the solver's run)"),
        ("reason", "text", "why the run is not ok (solver message)"),
        ("e_s_cell", "-", "the cell's mean squared relative property error in the cell stage (eq 6.5)"),
        ("rho_rel_cell", "-", "the cell's relative density"),
        ("cell_feasible", "-", "the cell stage called the cell feasible (no strut yields or buckles)"),
        ("cell_yield_utilisation", "-", "the cell stage's yield utilisation of the cell (feasible <= 1)"),
        ("cell_buckling_utilisation", "-", "the cell stage's buckling utilisation of the cell (feasible <= 1)"),
        *(
            (name, unit, f"lattice wheel: {text} (NaN on the other scenario's row)")
            for name, unit, text in _WHEEL_OBJECTIVES
        ),
        *(
            (f"homogeneous_{name}", unit, f"the homogeneous trade-off: {text}")
            for name, unit, text in _WHEEL_OBJECTIVES
        ),
        ("e_y?", "-", "component error e_k = lattice / homogeneous - 1 of objective k (thesis Table 6-10)"),
        ("sys_y1", "m", "system target of the lateral deflection, q_1 = R_L / K_L (eq 6.6, targets.json)"),
        ("sys_y2", "m^2", "system target of the contact area, q_2 (eq 6.8, targets.json)"),
        ("sys_y3", "rad", "system target of the torsional deflection, q_3 = T_w / K_T (eq 6.7, targets.json)"),
        ("e_sys_y?", "-", "system error: lattice objective k / its system target - 1 (thesis Table 6-11)"),
        ("K_L_eq", "N/m", "lateral stiffness the lattice wheel shows the system level through q_1 (eq 6.6)"),
        ("K_V_eq", "N/m", "vertical stiffness the lattice wheel shows the system level through q_2 (eq 6.8)"),
        ("K_T_eq", "N m/rad", "torsional stiffness the lattice wheel shows the system level through q_3 (eq 6.7)"),
        ("yield_utilisation", "-", "peak strut axial stress over the yield stress, over struts and frames"),
        ("yield_strut", "text", "element of the peak yield utilisation (S<layer>_<k>#<element>)"),
        ("yield_time", "s", "time of the peak yield utilisation"),
        (
            "buckling_utilisation",
            "-",
            "peak strut compression over its pinned Euler load (the cell stage's rule), over struts and frames",
        ),
        ("buckling_strut", "text", "strut of the peak buckling utilisation (S<layer>_<k>#<strut>)"),
        ("buckling_time", "s", "time of the peak buckling utilisation"),
        ("buckling_bow", "-", "that strut's bow then over its initial bow (1/(1 - P/P_cr) below its load)"),
        ("buckled_struts", "-", "struts whose compression reached their pinned Euler load in some frame"),
        ("n_struts", "-", "struts of the lattice wheel"),
        ("strut_elements", "-", "beam elements per strut"),
        ("imperfection", "-", "initial half-sine bow of every strut, amplitude over length"),
        ("n_shells", "-", "tread shells the strut ends are tied to"),
        ("n_nodes", "-", "nodes of the lattice wheel's mesh"),
        ("cells_around", "-", "cells around the wheel (cylindrical arrangement)"),
        ("cells_across", "-", "cells across the wheel's width"),
        ("cells_radial", "-", "cells from hub to tread (cylindrical arrangement)"),
        ("strut_volume", "m^3", "volume of the struts"),
        ("steps", "-", "solver time steps of the run"),
        ("dt_target", "s", "target step of the mass scaling (verification.dt, cut where the solver refused it)"),
        ("dt_used", "s", "solver time step"),
        ("added_mass_ratio", "-", "mass added by mass scaling over the physical mass"),
        ("wall_time_s", "s", "wall time of the run"),
        ("frames", "path", "ParaView series (frames.pvd) of the run"),
        ("solver_version", "text", "wheelsim --version of the run"),
    ],
    "thesis_comparison": [
        ("table", "text", "thesis table"),
        ("quantity", "text", "what is compared"),
        ("unit", "text", "unit of the thesis and project values"),
        ("thesis", "column unit", "value printed in the thesis"),
        ("project", "column unit", "value the project computes"),
        ("difference", "-", "project/thesis - 1 (relative) or project - thesis (percentage points)"),
        ("difference_kind", "text", "relative or points"),
        ("tolerance", "-", "largest difference counted as reproduced"),
        ("status", "text", "reproduced or differs"),
        ("reason", "text", "documented reason where the values differ"),
    ],
}


def column_info(table: str, column: str) -> tuple[str, str] | None:
    """(unit, description) of ``column`` in ``table``, or None if the catalog lacks it.

    Raises
    ------
    KeyError
        If the catalog has no table of that name.
    """
    if table not in CATALOG:
        raise KeyError(f"column catalog: no table {table!r} (known: {', '.join(CATALOG)})")
    for pattern, unit, description in CATALOG[table]:
        if fnmatch.fnmatchcase(column, pattern):
            return unit, description
    return None


def undescribed(table: str, columns) -> list[str]:
    """The columns of ``columns`` the catalog does not describe for ``table``."""
    return [column for column in columns if column_info(table, column) is None]


def schema_with_units(arrow_table, table: str):
    """``arrow_table`` with each described field's ``unit`` and ``description`` metadata set,
    and the whole catalog entry of the table in the schema metadata (key ``lunarwheel.columns``)."""
    import pyarrow as pa

    fields, described = [], {}
    for field in arrow_table.schema:
        info = column_info(table, field.name)
        if info is not None:
            unit, description = info
            described[field.name] = {"unit": unit, "description": description}
            field = field.with_metadata({**(field.metadata or {}), b"unit": unit, b"description": description})
        fields.append(field)
    metadata = dict(arrow_table.schema.metadata or {})
    metadata[b"lunarwheel.table"] = table.encode()
    metadata[b"lunarwheel.columns"] = json.dumps(described, sort_keys=True).encode()
    return arrow_table.cast(pa.schema(fields, metadata=metadata))


def table_bytes(frame, table: str) -> bytes:
    """The Parquet bytes of a DataFrame with the units of ``table`` in its schema.

    Columns the catalog does not describe are written without units (the tests hold the
    catalog complete for every table the workflow writes); deterministic bytes, no index, so
    a recomputed table can be compared with a sealed hash.
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    arrow_table = schema_with_units(pa.Table.from_pandas(frame, preserve_index=False), table)
    buffer = io.BytesIO()
    pq.write_table(arrow_table, buffer)
    return buffer.getvalue()


def write_table(path, frame, table: str):
    """Write :func:`table_bytes` of ``frame`` to ``path`` atomically."""
    return write_bytes_atomic(path, table_bytes(frame, table))


def read_units(path) -> dict[str, tuple[str, str]]:
    """{column: (unit, description)} from a Parquet file's field metadata (only the described)."""
    import pyarrow.parquet as pq

    units = {}
    for field in pq.read_schema(path):
        metadata = field.metadata or {}
        if b"unit" in metadata:
            units[field.name] = (metadata[b"unit"].decode(), metadata[b"description"].decode())
    return units
