"""One wheel on demand: ``lunarwheel evaluate DESIGN.yaml [--scenario ...]``.

Runs one wheel through the campaign's own pieces - the mesh (:mod:`lunarwheel.component.mesh`),
the decks (:mod:`lunarwheel.component.deck`), the solver (:mod:`lunarwheel.wheelsim.run`) and
the objectives (the evaluator's ``design_columns``, eq 6.1) - so that a design evaluated
here gives the objectives the campaign gives it, bit for bit, and writes its ParaView frames.

DESIGN.yaml (SI units)::

    geometry: {D_w: 0.61, b_w: 0.254, D_h: 0.3}   # optional: else the settings' geometry
    material:                                      # the homogeneous wheel material, or ...
      rho_rel: 0.203
      E_xx: 1.13e6
      E_yy: 1.67e6
      E_zz: 0.61e6
      G_xy: 2.08e6
      G_yz: 1.14e6
      G_zx: 2.01e6
      nu_xy: 0.13
      nu_yz: 0.24
      nu_zx: 0.08
    cell: {type: cubic, material: SS304, t_cell: 0.00035, L_cell: 0.03}   # ... its cell

With ``cell`` instead of ``material`` the wheel material is the cell's homogenised one (the
cell stage's models; a 3-D cell type, since the wheel needs all nine constants). The
campaign settings (mesh, scenarios, simulation) come from ``--config`` (a campaign YAML,
default ``config/config.yaml``) or ``--campaign`` (a campaign's ``campaign.json``).

Writes, in ``--out`` (default ``results/evaluate/<DESIGN>``): ``mesh.inp``, ``mesh.json``,
one folder per scenario with the deck and the solver's outputs (``history.csv``,
``summary.json``, ``frames.pvd`` and ``frame_NNNN.vtu``), and ``objectives.json``.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
import yaml

__all__ = ["load_design", "wheel_material", "evaluate_wheel", "main"]

_DESIGN_KEYS = {"geometry", "material", "cell"}


def load_design(path) -> dict:
    """The design file as a dict, checked for its keys.

    Raises
    ------
    ValueError
        Naming the file and the key that is wrong.
    """
    with open(path, encoding="utf-8") as stream:
        design = yaml.safe_load(stream)
    if not isinstance(design, dict):
        raise ValueError(f"{path}: a design file is a mapping with keys geometry, material or cell")
    unknown = sorted(set(design) - _DESIGN_KEYS)
    if unknown:
        raise ValueError(f"{path}: unknown key {unknown[0]!r} (keys: geometry, material, cell)")
    if ("material" in design) == ("cell" in design):
        raise ValueError(f"{path}: give exactly one of 'material' (homogeneous wheel) and 'cell'")
    return design


def wheel_material(design: dict, path="design") -> dict:
    """The ten physical design variables of eq 6.1 (Pa, -) from ``material`` or ``cell``."""
    from .component.design_space import BASE_NAMES

    if "material" in design:
        material = design["material"]
        missing = [name for name in BASE_NAMES if name not in (material or {})]
        if missing:
            raise ValueError(f"{path}: material: missing {missing[0]!r} (needs {', '.join(BASE_NAMES)})")
        extra = sorted(set(material) - set(BASE_NAMES))
        if extra:
            raise ValueError(f"{path}: material: unknown key {extra[0]!r}")
        return {name: float(material[name]) for name in BASE_NAMES}
    from .cells.cell_types import get_cell_type
    from .cells.materials import get_material

    cell = dict(design["cell"] or {})
    ct = get_cell_type(cell.pop("type", None))
    base = get_material(cell.pop("material", None))
    names = [name for name, _ in ct.params]
    missing = [name for name in names if name not in cell]
    if missing:
        raise ValueError(f"{path}: cell: {ct.name} needs {', '.join(names)}; missing {missing[0]!r}")
    if len(ct.properties) < len(BASE_NAMES) - 1:
        raise ValueError(f"{path}: cell: {ct.name} gives in-plane properties only; a wheel needs a 3-D cell")
    _, _, props, rho = ct.evaluate(np.array([float(cell[name]) for name in names]), base)
    return {"rho_rel": float(rho), **{name: float(props[name]) for name in BASE_NAMES[1:]}}


def _settings(args, design) -> dict:
    from .component.settings import component_settings, load_campaign
    from .config import load_config

    if args.campaign:
        settings = load_campaign(args.campaign)
    else:
        settings = component_settings(load_config(args.config).get("component"))
    if settings["layers"] != 1:
        raise ValueError("evaluate: one homogeneous wheel (component.layers = 1) only")
    if "geometry" in design:
        geometry = dict(settings["geometry"], source="explicit")
        for key, value in (design["geometry"] or {}).items():
            if key not in ("D_w", "b_w", "D_h", "ground_gap"):
                raise ValueError(f"{args.design}: geometry: unknown key {key!r} (D_w, b_w, D_h, ground_gap)")
            geometry[key] = float(value)
        settings = component_settings({**settings, "geometry": geometry})
    elif settings["geometry"]["source"] == "system" and not args.targets:
        raise ValueError(
            f"{args.design}: the settings take the geometry from the system stage: give --targets or geometry"
        )
    return settings


def evaluate_wheel(settings: dict, physical: dict, scenarios, out, solver, targets=None, frames=None) -> dict:
    """Run the wheel ``physical`` on ``scenarios``; write its outputs into ``out``.

    Returns the objectives as the campaign's ``objectives.parquet`` has them (``status``,
    ``reason``, the named objectives and pymoo's ``F_k``), plus each scenario's summary.
    """
    from .component.deck import deck_text
    from .component.design_space import compliance_violation, layer_materials
    from .component.evaluators import evaluator_for
    from .component.mesh import write_wheel_mesh
    from .wheelsim.run import run_deck, solver_version

    out = Path(out)
    evaluator = evaluator_for(settings)
    info = write_wheel_mesh(settings, out / "mesh.inp", out / "mesh.json", targets)
    g = compliance_violation(layer_materials(physical, settings["layers"]))
    frames = settings["tradeoffs"]["frames"] if frames is None else frames
    records, summaries = {}, {}
    for scenario in evaluator.scenarios:
        if g >= 0.0:
            records[scenario] = {"status": "infeasible", "reason": "compliance matrix not positive definite (eq 6.1)"}
        elif scenario not in scenarios:
            records[scenario] = {"status": "skipped", "reason": "not asked"}
        else:
            workdir = out / scenario
            workdir.mkdir(parents=True, exist_ok=True)
            (workdir / "deck.inp").write_text(
                deck_text(settings, physical, scenario, "../mesh.inp", info, frames=frames)
            )
            records[scenario] = run_deck(solver, workdir, settings["simulation"]["timeout"])
            summaries[scenario] = str(workdir / "summary.json")
        records[scenario] = {**records[scenario], "scenario": scenario, "g_compliance": g}
    statuses = [r["status"] for r in records.values()]
    status = next((s for s in ("infeasible", "timeout", "failed") if s in statuses), "ok")
    reason = "; ".join(f"{r['scenario']}: {r['reason']}" for r in records.values() if r.get("reason"))
    result = {"version": solver_version(solver), "design": physical, "scenarios": summaries}
    if "skipped" in statuses and status == "ok":
        # One scenario only: its own figures, no objective vector.
        for name, (scenario, field) in evaluator.sources.items():
            if records[scenario]["status"] == "ok":
                result[name] = records[scenario].get(field)
        result.update(status="partial", reason="only " + ", ".join(scenarios) + " run")
        return result
    result.update(evaluator.design_columns(records, status, reason or None))
    return result


def _print(result, out):
    rows = [
        ("max lateral deflection", "max_lateral_deflection", "mm", 1e3),
        ("RMS contact area", "rms_contact_area", "m^2", 1.0),
        ("max torsional deflection", "max_torsional_deflection", "deg", 180.0 / math.pi),
    ]
    print(f"status: {result['status']}{' (' + result['reason'] + ')' if result.get('reason') else ''}")
    for label, key, unit, factor in rows:
        value = result.get(key)
        if value is not None and not (isinstance(value, float) and math.isnan(value)):
            print(f"{label}: {value * factor:.6g} {unit} ({value!r} SI)")
    print(f"outputs: {out}")


def main(argv=None, prog: str = "lunarwheel evaluate") -> int:
    parser = argparse.ArgumentParser(
        prog=prog, description="evaluate one wheel through the campaign's decks and solver"
    )
    parser.add_argument("design", help="DESIGN.yaml: geometry, and material or cell (SI)")
    parser.add_argument(
        "--scenario", action="append", choices=["maneuver", "obstacle"], help="run only this scenario (repeatable)"
    )
    parser.add_argument(
        "--config", default="config/config.yaml", help="campaign YAML of the settings (default %(default)s)"
    )
    parser.add_argument("--campaign", help="a campaign's campaign.json instead of --config")
    parser.add_argument("--targets", help="system targets.json (settings with geometry source 'system')")
    parser.add_argument("--solver", help="wheelsim executable (default: the settings' solver)")
    parser.add_argument("--frames", type=int, help="ParaView frames per run (default: the settings' tradeoffs.frames)")
    parser.add_argument("--out", help="output folder (default results/evaluate/<DESIGN>)")
    args = parser.parse_args(argv)
    try:
        design = load_design(args.design)
        settings = _settings(args, design)
        physical = wheel_material(design, args.design)
        out = Path(args.out or Path("results") / "evaluate" / Path(args.design).stem)
        scenarios = args.scenario or ["maneuver", "obstacle"]
        result = evaluate_wheel(
            settings, physical, scenarios, out, args.solver or settings["solver"], args.targets, args.frames
        )
    except RuntimeError as exc:
        print(f"{prog}: {exc}", file=sys.stderr)
        return 1
    except (OSError, ValueError, KeyError) as exc:
        print(f"{prog}: {exc}", file=sys.stderr)
        return 2
    from .atomic_io import write_json_atomic

    write_json_atomic(out / "objectives.json", result)
    _print(result, out)
    return 0 if result["status"] in ("ok", "partial") else 3


if __name__ == "__main__":
    sys.exit(main())
