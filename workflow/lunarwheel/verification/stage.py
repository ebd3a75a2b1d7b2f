"""The verification stage: each trade-off's best feasible cells as lattice wheels, both drives.

For every trade-off of ``component/tradeoffs.parquet`` the ``per_tradeoff`` feasible
full fits (``fit == "all"``) of ``cells/cells.parquet`` with the smallest ``e_s`` (optionally
only of the configured cell types) are built as lattice wheels
(:mod:`~lunarwheel.verification.lattice_wheel`), run in wheelsim in both scenarios of the
component campaign (:mod:`~lunarwheel.verification.deck`) and compared with the
homogeneous trade-off and the system targets (:mod:`~lunarwheel.verification.coupling`).
One row per wheel and scenario goes to ``verify/errors.parquet`` (columns in
results/README.md); a run that fails is a row with its status and reason, not a lost stage.
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import time
from pathlib import Path

import numpy as np
import pandas as pd

from ..atomic_io import write_bytes_atomic
from ..cells.cell_types import get_cell_type
from ..cells.materials import get_material
from ..component.evaluators import evaluator_for
from ..component.mesh import mesh_text
from ..config_relations import SOLVER_MAX_ADDED_MASS
from ..wheelsim.run import run_deck, solver_version
from ..wheelsim.summary import read_summary
from .coupling import component_errors, system_errors
from .deck import lattice_deck_text, tread_shell
from .lattice_wheel import build_lattice_wheel
from .struts import strut_utilisation

__all__ = ["select_cells", "cell_lattice", "smaller_dt", "verify_campaign", "SCENARIOS"]

log = logging.getLogger(__name__)

SCENARIOS = ("maneuver", "obstacle")


def select_cells(cells, per_tradeoff, cell_types=None):
    """The verified cells: per trade-off, the ``per_tradeoff`` feasible full fits of
    smallest ``e_s`` (of ``cell_types`` only, if given), three-dimensional or planar."""
    pick = cells[(cells["feasible"].astype(bool)) & (cells["fit"] == "all")]
    if cell_types:
        pick = pick[pick["cell"].isin(cell_types)]
    pick = pick.sort_values(["tradeoff", "e_s", "cell", "material"], kind="stable")
    return pick.groupby("tradeoff", sort=False).head(per_tradeoff).reset_index(drop=True)


def cell_lattice(row):
    """The fitted cell of a ``cells.parquet`` row as a Lattice."""
    cell_type = get_cell_type(row["cell"])
    params = json.loads(row["params"])
    missing = [name for name, _ in cell_type.params if name not in params]
    if missing:
        raise ValueError(f"cells row {row['tradeoff']}/{row['cell']}: params lack {missing}")
    return cell_type.lattice([params[name] for name, _ in cell_type.params])


def _arrangement(settings, component_settings):
    return settings["arrangement"] or component_settings["material_axes"]


def _objective_sources(component_settings):
    return evaluator_for(component_settings).sources


def smaller_dt(dt, conventional_ratio, limit=SOLVER_MAX_ADDED_MASS, margin=0.9):
    """A target step that the solver's added-mass bound admits, from a refused one.

    Mass scaling to ``dt`` gives an element limiting the step ``(dt / dt_e)^2`` times its
    mass, so the conventionally added mass grows as ``dt^2``: the step is cut by
    ``sqrt(limit / ratio)``, with a margin for the elements that stop needing scaling.
    """
    return dt * margin * math.sqrt(limit / conventional_ratio)


def _run_scaled(solver, folder, timeout, write_deck, dt, attempts=4):
    """Run the deck ``write_deck(dt)`` writes; when the solver refuses ``dt`` for the mass it
    would add (``added_mass``: struts of several short elements have a stable step well
    below the homogeneous wheel's), run again at :func:`smaller_dt`. Returns the result and
    the step asked for."""
    for _ in range(attempts):
        write_deck(dt)
        result = run_deck(solver, folder, timeout)
        ratio = read_summary(folder / "summary.json").get("added_mass_conventional_ratio")
        if result.get("failure") != "added_mass" or not dt or not ratio:
            break
        smaller = smaller_dt(dt, ratio)
        log.info("verify %s: dt %.3g s adds %.1f times the mass; again at %.3g s", folder, dt, ratio, smaller)
        dt = smaller
    return result, dt


def _wheel_rows(row, tradeoff, settings, component_settings, targets, geometry, solver, workdir):
    """Build one lattice wheel, run both scenarios, return its rows."""
    lattice = cell_lattice(row)
    material = get_material(row["material"])
    arrangement = _arrangement(settings, component_settings)
    band = settings["band"]
    wheel = build_lattice_wheel(
        geometry,
        [lattice],
        arrangement,
        (band["circumferential"], band["axial"]),
        settings["strut_elements"],
        settings["imperfection"],
    )
    text = mesh_text(wheel.mesh)
    sha = hashlib.sha256(text.encode("utf-8")).hexdigest()
    workdir.mkdir(parents=True, exist_ok=True)
    write_bytes_atomic(workdir / "wheel.inp", text.encode("utf-8"))
    shell = tread_shell(component_settings, settings["skin"])
    sim_settings = json.loads(json.dumps(component_settings))
    sources = _objective_sources(component_settings)
    homogeneous = {column: float(tradeoff[column]) for column in sources}
    rows = []
    for scenario in SCENARIOS:
        folder = workdir / scenario
        folder.mkdir(exist_ok=True)

        def write_deck(dt, folder=folder, scenario=scenario):
            sim_settings["quasi_static"][scenario]["dt"] = dt  # the lattice's own mass-scaling step
            deck = lattice_deck_text(
                sim_settings, scenario, wheel, [lattice], material, shell, "../wheel.inp", sha, settings["frames"]
            )
            write_bytes_atomic(folder / "deck.inp", deck.encode("utf-8"))

        start = time.perf_counter()
        result, dt_target = _run_scaled(solver, folder, settings["timeout"], write_deck, settings["dt"])
        wall = time.perf_counter() - start
        own = {c: result.get(field) for c, (s, field) in sources.items() if s == scenario}
        objectives = {c: (float(v) if v is not None else math.nan) for c, v in own.items()}
        util = strut_utilisation(folder / "frames.pvd", wheel, [lattice], material) if settings["frames"] else {}
        out = {
            "tradeoff": row["tradeoff"],
            "cell": row["cell"],
            "material": row["material"],
            "arrangement": arrangement,
            "scenario": scenario,
            "status": result["status"],
            "reason": result.get("reason"),
            "e_s_cell": float(row["e_s"]),
            "rho_rel_cell": float(row["rho_rel"]),
            **{c: objectives.get(c, math.nan) for c in sources},
            **{f"homogeneous_{c}": homogeneous[c] for c in sources},
            **component_errors(objectives, homogeneous),
            **system_errors(objectives, targets),
            "yield_utilisation": util.get("yield_utilisation", math.nan),
            "yield_strut": util.get("yield_strut"),
            "yield_time": util.get("yield_time", math.nan),
            "buckling_utilisation": util.get("buckling_utilisation", math.nan),
            "buckling_strut": util.get("buckling_strut"),
            "buckling_time": util.get("buckling_time", math.nan),
            "buckling_bow": util.get("buckling_bow", math.nan),
            "buckled_struts": util.get("buckled_struts", math.nan),
            "cell_yield_utilisation": float(row.get("yield_utilisation", math.nan)),
            "cell_buckling_utilisation": float(row.get("buckling_utilisation", math.nan)),
            "cell_feasible": bool(row["feasible"]),
            "n_struts": int(len(wheel.strut_ends)),
            "strut_elements": int(wheel.segments),
            "imperfection": float(wheel.imperfection),
            "n_shells": int(len(wheel.band)),
            "n_nodes": int(len(wheel.mesh.points)),
            "cells_around": wheel.counts[0].get("n_theta", np.nan),
            "cells_across": wheel.counts[0]["n_y"],
            "cells_radial": wheel.counts[0].get("n_r", np.nan),
            "strut_volume": float(np.sum(_areas(wheel, lattice) * wheel.strut_lengths())),
            "steps": result.get("steps"),
            "dt_target": dt_target,
            "dt_used": result.get("dt_used"),
            "added_mass_ratio": result.get("added_mass_ratio"),
            "wall_time_s": wall,
            "frames": str(folder / "frames.pvd") if settings["frames"] else None,
            "solver_version": solver_version(solver),
        }
        log.info(
            "verify %s %s %s %s: %s, %s (%.1f s)",
            out["tradeoff"],
            out["cell"],
            out["material"],
            scenario,
            out["status"],
            {c: objectives.get(c) for c in own},
            wall,
        )
        rows.append(out)
    return rows


def _retarget(run_row, cell_row, tradeoff, sources):
    """A row of a simulated wheel set against another trade-off fitted to the same cell:
    the trade-off, its cell row's fit figures, its homogeneous objectives and the e_k."""
    out = dict(run_row)
    homogeneous = {column: float(tradeoff[column]) for column in sources}
    objectives = {column: run_row[column] for column in sources}
    out.update(
        tradeoff=cell_row["tradeoff"],
        e_s_cell=float(cell_row["e_s"]),
        rho_rel_cell=float(cell_row["rho_rel"]),
        cell_feasible=bool(cell_row["feasible"]),
        cell_yield_utilisation=float(cell_row.get("yield_utilisation", math.nan)),
        cell_buckling_utilisation=float(cell_row.get("buckling_utilisation", math.nan)),
        **{f"homogeneous_{c}": homogeneous[c] for c in sources},
        **component_errors(objectives, homogeneous),
    )
    return out


def _areas(wheel, lattice):
    return lattice.sections()["A"][wheel.strut_index]


def verify_campaign(settings, component_settings, tradeoffs, cells, targets, geometry, solver, workdir):
    """Every verified wheel x scenario as one table.

    Parameters
    ----------
    settings : dict
        The validated ``verification`` section.
    component_settings : dict
        The validated ``component`` section (scenarios, simulation, band, material axes).
    tradeoffs, cells : pandas.DataFrame
        ``component/tradeoffs.parquet`` and ``cells/cells.parquet``.
    targets : dict
        ``system/targets.json``.
    geometry : dict
        ``D_w``, ``b_w``, ``D_h``, ``ground_gap`` (m) of the component mesh.
    solver : str
        Path of wheelsim.
    workdir : path
        Folder of the runs (``verify/runs/``).

    Raises
    ------
    ValueError
        If a table lacks a column the stage reads (named).
    """
    for name, table, needed in (
        ("tradeoffs.parquet", tradeoffs, ["tradeoff", *_objective_sources(component_settings)]),
        ("cells.parquet", cells, ["tradeoff", "cell", "material", "fit", "feasible", "e_s", "params", "rho_rel"]),
    ):
        missing = [c for c in needed if c not in table.columns]
        if missing:
            raise ValueError(f"{name}: missing column(s) {missing}")
    chosen = select_cells(cells, settings["per_tradeoff"], settings["cell_types"])
    by_name = tradeoffs.set_index("tradeoff")
    sources = _objective_sources(component_settings)
    rows = []
    simulated = {}  # (cell, material, params) -> the rows of its runs
    for _, row in chosen.iterrows():
        if row["tradeoff"] not in by_name.index:
            raise ValueError(f"cells.parquet: trade-off {row['tradeoff']!r} is not in tradeoffs.parquet")
        tradeoff = by_name.loc[row["tradeoff"]]
        key = (row["cell"], row["material"], row["params"])
        if key in simulated:
            # Trade-offs whose materials led to the same fitted cell are the same lattice
            # wheel: its runs (hours at full size) are taken once, measured against each.
            log.info(
                "verify %s: the same lattice wheel as %s; its runs reused",
                row["tradeoff"],
                simulated[key][0]["tradeoff"],
            )
            rows += [_retarget(r, row, tradeoff, sources) for r in simulated[key]]
            continue
        folder = Path(workdir) / f"{row['tradeoff']}_{row['cell']}_{row['material']}"
        simulated[key] = _wheel_rows(row, tradeoff, settings, component_settings, targets, geometry, solver, folder)
        rows += simulated[key]
    if not rows:
        log.warning("verify: no feasible cell to verify")
    return pd.DataFrame(rows)
