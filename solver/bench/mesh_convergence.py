"""Mesh convergence of the three objectives on the Table 6-4 MT wheel.

The MT design runs both drive scenarios through the campaign's own mesh, decks, solver and
objectives (``lunarwheel.wheel_evaluation.evaluate_wheel``) with the settings of
``config/thesis.yaml`` on three meshes: every division of the thesis-size mesh (``--base``,
default the config's own) times ``--factors`` (default 0.5, 1 and 1.5: coarse, thesis-size,
finer). Printed: each mesh's objectives, the change from each mesh to the next and its
wall time. The campaign's objectives should change by less than 5 % from thesis-size to
finer.

Usage::

    nice -n 10 .venv/bin/python solver/bench/mesh_convergence.py [--base 2 86 10] \
        [--factors 0.5 1 1.5] [--json out.json] [--out results/mesh_convergence]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "workflow"))

from lunarwheel.cells.tradeoffs_thesis import thesis_tradeoffs  # noqa: E402
from lunarwheel.component.settings import component_settings  # noqa: E402
from lunarwheel.config import load_config  # noqa: E402
from lunarwheel.wheel_evaluation import evaluate_wheel  # noqa: E402

OBJECTIVES = ("max_lateral_deflection", "rms_contact_area", "max_torsional_deflection")
MATERIAL_KEYS = ("rho_rel", "E_xx", "E_yy", "E_zz", "G_xy", "G_yz", "G_zx", "nu_xy", "nu_yz", "nu_zx")


def scaled_mesh(mesh: dict, factor: float) -> dict:
    """Every division of the mesh settings times ``factor`` (rounded, at least 1)."""
    return {key: max(1, round(value * factor)) if isinstance(value, int) else value for key, value in mesh.items()}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--config", default=str(REPO / "config" / "thesis.yaml"))
    parser.add_argument("--base", type=int, nargs=3, metavar=("RADIAL", "CIRC", "AXIAL"), help="thesis-size mesh")
    parser.add_argument("--factors", type=float, nargs="+", default=[0.5, 1.0, 1.5])
    parser.add_argument("--design", default="MT")
    parser.add_argument("--solver", default=str(REPO / "solver" / "build" / "wheelsim"))
    parser.add_argument("--out", default=str(REPO / "results" / "mesh_convergence"))
    parser.add_argument("--json", help="write the rows here")
    args = parser.parse_args(argv)

    section = load_config(args.config)["component"]
    base = component_settings(section)["mesh"]
    if args.base:
        base = {**base, **dict(zip(("radial", "circumferential", "axial"), args.base, strict=True))}
    row = thesis_tradeoffs().set_index("tradeoff").loc[args.design]
    physical = {key: float(row[key]) for key in MATERIAL_KEYS}
    rows = []
    for factor in args.factors:
        mesh = scaled_mesh(base, factor)
        settings = component_settings({**section, "mesh": mesh})
        start = time.perf_counter()
        label = "x".join(str(mesh[k]) for k in ("radial", "circumferential", "axial"))
        result = evaluate_wheel(
            settings, physical, ["maneuver", "obstacle"], Path(args.out) / label, args.solver, frames=0
        )
        rows.append(
            {
                "factor": factor,
                "mesh": mesh,
                "status": result["status"],
                "reason": result.get("reason"),
                "wall_s": round(time.perf_counter() - start, 1),
                **{name: result.get(name) for name in OBJECTIVES},
            }
        )
        r = rows[-1]
        print(
            f"{label:>10} x{factor:<4g} lateral {_fmt(r['max_lateral_deflection'], 1e3)} mm, area "
            f"{_fmt(r['rms_contact_area'])} m^2, torsion {_fmt(r['max_torsional_deflection'], 180 / math.pi)} deg, "
            f"{r['status']}, {r['wall_s']} s",
            flush=True,
        )
    print("change from each mesh to the next:")
    for before, after in zip(rows, rows[1:], strict=False):
        changes = []
        for name in OBJECTIVES:
            a, b = before[name], after[name]
            changes.append("-" if a is None or b is None else f"{b / a - 1:+.2%}")
        print(
            f"  x{before['factor']:g} -> x{after['factor']:g}: lateral {changes[0]}, area {changes[1]}, torsion {changes[2]}"
        )
    if args.json:
        Path(args.json).write_text(
            json.dumps({"design": args.design, "config": args.config, "rows": rows}, indent=1) + "\n"
        )
    return 0


def _fmt(value, factor=1.0):
    return "-" if value is None else f"{value * factor:.4g}"


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (RuntimeError, ValueError, OSError, KeyError) as exc:  # bad input or a failed tool: one line
        print(f"mesh_convergence.py: {exc}", file=sys.stderr)
        sys.exit(2)
