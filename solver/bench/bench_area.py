"""The obstacle run's RMS contact area across an E_zz sweep, and under mesh refinement.

Decks and mesh are the campaign's own (``lunarwheel.component.deck`` and ``.mesh``) for
``config/config.yaml``, the embedded default campaign (3 x 32 x 3 core, no band, the stable
step), on the Table 6-4 MT design with E_zz replaced by each of ``--points`` values spaced
evenly in log between ``--ezz`` bounds (Pa). Printed: E_zz, ``rms_contact_area`` and the
change from the previous point. The criterion for an area that follows the design rather
than the mesh: strictly monotone over the sweep, every step at least ``--min-step``
(relative, default 0.5 %) so that no run of equal or nearly equal values (a plateau) is
left. ``--circ`` instead refines the mesh round the tread (the campaign's
``mesh.circumferential``) for the MT design itself and prints the area at each.

Usage::

    .venv/bin/python solver/bench/bench_area.py [--points 8] [--ezz 3e5 3e6] [--jobs 2]
    .venv/bin/python solver/bench/bench_area.py --circ 32 64 96 128
"""

from __future__ import annotations

import argparse
import copy
import json
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import yaml

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "workflow"))

from lunarwheel.component.deck import deck_text  # noqa: E402
from lunarwheel.component.mesh import write_wheel_mesh  # noqa: E402
from lunarwheel.component.settings import component_settings  # noqa: E402

#: Table 6-4 solution MT (Pa, -); density 20.3 kg/m^3.
MT = dict(
    E_xx=1.13e6, E_yy=1.67e6, E_zz=0.61e6, G_xy=2.08e6, G_yz=1.14e6, G_zx=2.01e6, nu_xy=0.13, nu_yz=0.24, nu_zx=0.08
)
MT_DENSITY = 20.3


def settings_for(circumferential=None):
    """Component settings of config/config.yaml, optionally with another mesh round the tread."""
    component = copy.deepcopy(yaml.safe_load((REPO / "config" / "config.yaml").read_text()).get("component", {}))
    if circumferential is not None:
        component["mesh"] = {**component.get("mesh", {}), "circumferential": circumferential}
    return component_settings(component)


def obstacle_area(binary, folder, settings, design):
    """``rms_contact_area`` (m^2) of the obstacle scenario for one design."""
    folder.mkdir(parents=True, exist_ok=True)
    info = write_wheel_mesh(settings, folder / "mesh.inp", folder / "mesh.json")
    physical = {**design, "rho_rel": MT_DENSITY / settings["base_density"]}
    (folder / "deck.inp").write_text(deck_text(settings, physical, "obstacle", "mesh.inp", info))
    proc = subprocess.run([str(binary), "deck.inp"], cwd=folder, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"{folder}: wheelsim exit {proc.returncode}: {proc.stderr.strip()[-500:]}")
    summary = json.loads((folder / "summary.json").read_text())
    if summary["status"] != "ok":
        raise SystemExit(f"{folder}: status {summary['status']}")
    return summary["rms_contact_area"]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=8)
    parser.add_argument("--ezz", type=float, nargs=2, default=[3e5, 3e6], help="E_zz bounds (Pa)")
    parser.add_argument("--min-step", type=float, default=0.005, help="smallest relative step between points")
    parser.add_argument("--circ", type=int, nargs="+", help="refine round the tread instead of sweeping E_zz")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--binary", type=Path, default=REPO / "solver" / "build" / "wheelsim")
    parser.add_argument("--keep", type=Path, help="keep decks and outputs here")
    args = parser.parse_args(argv)
    root = args.keep or Path(tempfile.mkdtemp(prefix="bench_area_"))
    if args.circ:
        with ThreadPoolExecutor(args.jobs) as pool:
            areas = list(pool.map(lambda n: obstacle_area(args.binary, root / f"c{n}", settings_for(n), MT), args.circ))
        for k, (n, area) in enumerate(zip(args.circ, areas)):
            change = "" if k == 0 else f", {area / areas[k - 1] - 1:+.1%} from {args.circ[k - 1]}"
            print(f"circumferential {n:4d}: RMS contact area {area:.4e} m^2{change}")
        return 0
    settings = settings_for()
    values = np.geomspace(args.ezz[0], args.ezz[1], args.points)
    with ThreadPoolExecutor(args.jobs) as pool:
        areas = list(
            pool.map(lambda e: obstacle_area(args.binary, root / f"e{e:.0f}", settings, {**MT, "E_zz": e}), values)
        )
    steps = np.diff(areas) / np.asarray(areas[:-1])
    for k, (e, area) in enumerate(zip(values, areas)):
        print(f"E_zz {e:10.4g} Pa: RMS contact area {area:.6e} m^2" + (f", {steps[k - 1]:+.2%}" if k else ""))
    monotone = bool(np.all(steps > 0) or np.all(steps < 0))
    smooth = bool(np.all(np.abs(steps) >= args.min_step))
    print(f"strictly monotone: {monotone}; every step at least {args.min_step:.1%}: {smooth}")
    return 0 if monotone and smooth else 1


if __name__ == "__main__":
    raise SystemExit(main())
