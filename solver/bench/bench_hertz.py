"""Hertz line contact of an elastic cylinder: the contact patch's half-width against the mesh.

The ring of tests/solver/hertz_ring.py (outer radius R 0.1 m, rigid hub at 0.025 m, width
b 0.01 m; E 1 MPa, nu 0; 8 radial elements, thinner at the tread) pressed statically on the
frictionless rigid ground by a hub load chosen so that Hertz's half-width is ``--a``
(default 6 mm): a = sqrt(4 F' R / (pi E)), F' = load / b. For each circumferential division and each
offset of the node rows (the mesh turned about the axle by that fraction of an element, so
that the centre of the patch falls on a node row at 0 and midway between two rows at 0.5)
the script prints the element's arc length, the half-width the solver's ``contact_area``
gives (area / b / 2: the patch measure of solver/DECK.md, the part of each tread face where
the interpolated tread meets the ground), the half-width of the whole tributary areas of the
nodes that touch (the former measure, from the final node positions), both as ratios to
Hertz's, and the settled checks' force balance.

Usage::

    .venv/bin/python solver/bench/bench_hertz.py [--n-circ 48 64 96 128] [--offset 0 0.25 0.5] [--a 0.006] [--keep DIR]
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tests" / "solver"))

from hertz_ring import WIDTH, R, hertz_load, press_deck  # noqa: E402  (test-side ring)
from wsharness import run_wheelsim  # noqa: E402


def press(binary, n_circ, a, folder, offset=0.0):
    """Run one press: (patch half-width, node-count half-width, summary), in m."""
    run = run_wheelsim(binary, press_deck(n_circ, a, folder, offset), timeout=3600)
    if run.returncode != 0:
        raise SystemExit(f"n_circ {n_circ}, offset {offset}: {run.describe()}")
    area = pd.read_csv(run.outdir / "history.csv").contact_area.iloc[-1]
    # the former measure: every touching tread node's whole tributary area, a chord
    # times half the width for each of the two nodes at a station
    nodes = run.nodes()
    touching = int(((nodes.z0 + nodes.uz) < 0.0).sum())
    chord = 2.0 * R * math.sin(math.pi / n_circ)
    return area / WIDTH / 2.0, touching * chord / 4.0, run.summary()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-circ", type=int, nargs="+", default=[48, 64, 96, 128])
    parser.add_argument("--offset", type=float, nargs="+", default=[0.0], help="node rows turned by (elements)")
    parser.add_argument("--a", type=float, default=0.006, help="Hertz half-width (m)")
    parser.add_argument("--binary", type=Path, default=REPO / "solver" / "build" / "wheelsim")
    parser.add_argument("--keep", type=Path, help="keep decks and outputs here")
    args = parser.parse_args(argv)
    subprocess.run(["make", "-C", str(REPO / "solver")], check=True, capture_output=True)
    root = args.keep or Path(tempfile.mkdtemp(prefix="bench_hertz_"))
    print(f"Hertz half-width {args.a * 1e3:.3f} mm (load {hertz_load(args.a):.4g} N on {WIDTH * 1e3:g} mm)")
    for n in args.n_circ:
        for offset in args.offset:
            half, nodal, summary = press(args.binary, n, args.a, root / f"c{n}_o{offset:g}", offset)
            print(
                f"n_circ {n:4d}, offset {offset:4.2f}: element {2e3 * math.pi * R / n:6.2f} mm, "
                f"half-width {half * 1e3:6.3f} mm, ratio to Hertz {half / args.a:.4f} "
                f"(whole tributary areas: {nodal / args.a:.4f}); "
                f"force balance {summary['settle_force_balance']:.6f}, {summary['steps']} steps"
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
