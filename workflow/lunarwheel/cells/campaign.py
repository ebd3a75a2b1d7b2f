"""The cell stage: every trade-off x cell type x base material, as one table.

Targets are the component campaign's trade-offs (``component/tradeoffs.parquet``, with their
strain histories) or the thesis's own Table 6-4 (with the representative strain envelope of
:func:`lunarwheel.cells.strain_states.representative_states`). Each row of the result is one
fit of :func:`lunarwheel.cells.optimise.fit_cell`: the full fit of eq 6.5 and the
single-property variants of Tables 6-7 and 6-8.
"""

from __future__ import annotations

import json
import logging
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd

from lunarwheel.cells.cell_types import get_cell_type
from lunarwheel.cells.elastic import PROPERTIES
from lunarwheel.cells.materials import get_material
from lunarwheel.cells.optimise import Bounds, fit_cell, relative_errors
from lunarwheel.cells.strain_states import extreme_states, history_sources, representative_states
from lunarwheel.cells.tradeoffs_thesis import thesis_tradeoffs

__all__ = ["load_targets", "cell_size_max", "strain_sets", "run_cells", "PARAM_COLUMNS"]

log = logging.getLogger(__name__)

PARAM_COLUMNS = (
    "t_cell",
    "t_vertical",
    "L_cell",
    "H_cell",
    "theta_cell",
    "L_x",
    "L_y",
    "L_z",
    "t_x",
    "t_y",
    "t_z",
    "t_xy",
    "t_yz",
    "t_zx",
    "t_body",
)
_TARGET_COLUMNS = ("tradeoff", "rho_rel") + PROPERTIES


def load_targets(cells_config, tradeoffs_path=None):
    """Targets as a trade-off table, from the campaign or from thesis Table 6-4.

    Parameters
    ----------
    cells_config : dict
        The validated ``config["cells"]``.
    tradeoffs_path : path, optional
        ``component/tradeoffs.parquet``; required when ``targets`` is ``campaign``.

    Raises
    ------
    ValueError
        If the campaign table is missing or lacks a column (named).
    """
    if cells_config["targets"] == "thesis":
        table = thesis_tradeoffs()
        table["strains_maneuver"] = None
        table["strains_obstacle"] = None
        return table
    if tradeoffs_path is None:
        raise ValueError("cells: targets is 'campaign' but no tradeoffs.parquet was given")
    table = _per_layer(pd.read_parquet(tradeoffs_path))
    needed = list(_TARGET_COLUMNS) + ["strains_maneuver", "strains_obstacle"]
    missing = [c for c in needed if c not in table.columns]
    if missing:
        raise ValueError(f"{tradeoffs_path}: missing column(s) {missing}")
    return table


def _per_layer(table):
    """Graded wheels (columns ``E_xx_L1``..): one target row per layer, ``tradeoff`` ``ML/L1``.

    The layers share the trade-off's strain histories (all elements, a conservative set).
    """
    if "E_xx" in table.columns or "E_xx_L1" not in table.columns:
        return table
    layers = sorted({int(c.rsplit("_L", 1)[1]) for c in table.columns if c.startswith("E_xx_L")})
    rows = []
    for _, row in table.iterrows():
        for layer in layers:
            out = {
                k: v for k, v in row.items() if not any(k == f"{n}_L{m}" for n in _TARGET_COLUMNS[1:] for m in layers)
            }
            out.update({n: row[f"{n}_L{layer}"] for n in _TARGET_COLUMNS[1:]})
            out["tradeoff"] = f"{row['tradeoff']}/L{layer}"
            rows.append(out)
    return pd.DataFrame(rows)


def cell_size_max(cells_config, targets_json=None):
    """Largest cell edge ``(D_w - D_h) / 10`` (m), eq 6.5, unless the config fixes it.

    Geometry from the system level's ``targets.json`` (keys ``D_w``, ``D_h``) when given,
    else from ``config["cells"]["D_w"]`` and ``["D_h"]``.
    """
    if cells_config["cell_length_max"] is not None:
        return float(cells_config["cell_length_max"])
    D_w, D_h = cells_config["D_w"], cells_config["D_h"]
    if targets_json is not None:
        with open(targets_json, encoding="utf-8") as handle:
            geometry = json.load(handle)
        try:
            D_w, D_h = float(geometry["D_w"]), float(geometry["D_h"])
        except KeyError as exc:
            raise ValueError(f"{targets_json}: no key {exc}") from None
    if not D_w > D_h > 0:
        raise ValueError(f"cells: need D_w > D_h > 0 for the cell size bound, got D_w={D_w}, D_h={D_h}")
    return (D_w - D_h) / 10.0


def strain_sets(row, cells_config, root="."):
    """Reduced and full strain-state sets of one trade-off, and where they come from.

    Returns
    -------
    reduced : ndarray, shape (k, 6)
    full : list of ndarray
    source : str
        ``histories`` or ``representative``.
    """
    paths = [row.get("strains_maneuver"), row.get("strains_obstacle")]
    if cells_config["targets"] == "campaign":
        # A campaign's cells are checked against its own strain histories, never a stand-in.
        for column, path in zip(("strains_maneuver", "strains_obstacle"), paths):
            if not (isinstance(path, str) and path):
                raise ValueError(f"cells: trade-off {row['tradeoff']} has no strain history ({column} is empty)")
            if not (Path(root) / path).is_file():
                raise ValueError(f"cells: trade-off {row['tradeoff']}: strain history {Path(root) / path} is missing")
    if all(isinstance(p, str) and p for p in paths):
        axes = row.get("strain_axes")
        full = history_sources([Path(root) / p for p in paths], axes if isinstance(axes, str) else None)
        reduced = extreme_states(full, n_random=cells_config["envelope_directions"], seed=cells_config["seed"])
        return reduced, full, "histories"
    rep = cells_config["representative"]
    target = {k: float(row[k]) for k in PROPERTIES}
    states = representative_states(target, rep["wheel_load"], rep["contact_area"], rep["friction"])
    return states, [states], "representative"


def _jobs(targets, cells_config):
    for _, row in targets.iterrows():
        for material in cells_config["materials"]:
            for cell in cells_config["cell_types"]:
                yield row, cell, material, None
            for variant in cells_config["single_property_fits"]:
                yield row, variant["cell"], material, variant["property"]


def _fit_row(args):
    row, cell, material_name, prop, cells_config, L_max, root = args
    material = get_material(material_name)
    reduced, full, source = strain_sets(row, cells_config, root)
    target = {k: float(row[k]) for k in PROPERTIES}
    bounds = Bounds(
        t_min=cells_config["t_min"],
        t_max=cells_config["t_max"],
        L_min=cells_config["cell_length_min"],
        L_max=L_max,
        slenderness_min=cells_config["slenderness_min"],
    )
    res = fit_cell(
        cell,
        material,
        target,
        states=reduced,
        full_states=full,
        fit=None if prop is None else (prop,),
        bounds=bounds,
        n_starts=cells_config["n_starts"],
        seed=cells_config["seed"],
        yield_safety=cells_config["yield_safety"],
        buckling_safety=cells_config["buckling_safety"],
        buckling_length_factor=cells_config["buckling_length_factor"],
        timoshenko=cells_config["timoshenko"],
        maxiter=cells_config["maxiter"],
    )
    ct = get_cell_type(cell)
    all_errors = relative_errors(res.properties, target, ct.properties)
    feas = res.feasibility
    out = {
        "tradeoff": row["tradeoff"],
        "cell": cell,
        "model": ct.model,
        "material": material_name,
        "fit": "all" if prop is None else prop,
        "n_fitted": len(res.fit),
    }
    out.update({c: res.params.get(c, np.nan) for c in PARAM_COLUMNS})
    out["params"] = json.dumps(res.params)
    out.update({k: res.properties.get(k, np.nan) for k in PROPERTIES})
    out.update({f"target_{k}": target[k] for k in PROPERTIES})
    out.update({f"err_{k}": all_errors.get(k, np.nan) for k in PROPERTIES})
    out.update(
        {
            "e_s": res.e_s,
            "mean_abs_error": res.mean_abs_error,
            "rho_rel": res.rho_rel,
            "target_rho_rel": float(row["rho_rel"]),
            "density": res.rho_rel * material.density,
            "yield_utilisation": feas.yield_utilisation,
            "buckling_utilisation": feas.buckling_utilisation,
            "feasible": res.feasible,
            "critical_strut": feas.critical_strut,
            "yield_strut": feas.yield_strut,
            "buckling_strut": feas.buckling_strut,
            "slenderness": res.slenderness,
            "n_states": feas.n_states,
            "strain_source": source,
            "n_evaluations": res.n_evaluations,
        }
    )
    return out


def run_cells(cells_config, targets, L_max, root=".", jobs=1):
    """Fit every trade-off x cell type x material (and the single-property variants).

    Parameters
    ----------
    cells_config : dict
        The validated ``config["cells"]``.
    targets : pandas.DataFrame
        From :func:`load_targets`.
    L_max : float
        Largest cell edge (m).
    root : path
        Project root the strain-history paths are relative to.
    jobs : int
        Worker processes.

    Returns
    -------
    pandas.DataFrame
        One row per fit (columns documented in ``results/README.md``).
    """
    tasks = [
        (row, cell, mat, prop, cells_config, L_max, str(root)) for row, cell, mat, prop in _jobs(targets, cells_config)
    ]
    log.info("cells: %d fits (%d trade-offs), cell edge at most %.4g m", len(tasks), len(targets), L_max)
    rows = []
    if jobs > 1:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            for out in pool.map(_fit_row, tasks):
                rows.append(out)
                _log_row(out)
    else:
        for task in tasks:
            out = _fit_row(task)
            rows.append(out)
            _log_row(out)
    return pd.DataFrame(rows)


def _log_row(out):
    log.info(
        "%s %s %s fit=%s: mean |error| %.3g %%, feasible %s (yield %.3g, buckling %.3g, %s)",
        out["tradeoff"],
        out["cell"],
        out["material"],
        out["fit"],
        100 * out["mean_abs_error"],
        out["feasible"],
        out["yield_utilisation"],
        out["buckling_utilisation"],
        out["critical_strut"],
    )
