"""Benchmark: N x N x N blocks of every 3D cell type in wheelsim, N = 2..5, against the
periodic homogenisation (the cells stage's homogenise.py), uniaxial E_xx and shear G_zx.

Prints, per cell and mode, the apparent modulus over the homogenised one for each N, the
log-log slope of the error (expected -1: a boundary layer one cell thick) and the
extrapolation M(N) = M_inf + a / N + b / N^2 over the homogenised value.

    .venv/bin/python tests/bench/bench_block_convergence.py [N_MAX]
"""

import sys
import tempfile
import time

import numpy as np

from lunarwheel.cells import lattice as lt
from lunarwheel.cells.elastic import engineering_constants
from lunarwheel.cells.homogenise import homogenise
from lunarwheel.cells.materials import Material
from lunarwheel.verification.block import wheelsim_apparent_modulus

AL = Material("Al", 70e9, 0.33, 200e6, 2700.0)
BOX = [0.010, 0.012, 0.009]
CELLS = {
    "cubic": lt.cubic(BOX, 8e-4),
    "bcc": lt.bcc(BOX, 8e-4),
    "fcc": lt.fcc(BOX, {"x": 5e-4, "y": 6e-4, "z": 7e-4, "xy": 8e-4, "yz": 4e-4, "zx": 6e-4}),
    "octet": lt.octet(BOX, 6e-4),
    "cuboctahedron": lt.cuboctahedron(BOX, 8e-4),
    "diamond": lt.diamond(BOX, 8e-4),
}


def main(n_max=5):
    sizes = np.arange(2, n_max + 1)
    with tempfile.TemporaryDirectory() as tmp:
        for name, cell in CELLS.items():
            props = engineering_constants(homogenise(cell, AL.E, AL.nu).C)
            for mode, prop in (("uniaxial", "E_xx"), ("shear", "G_zx")):
                start = time.perf_counter()
                values = np.array(
                    [
                        wheelsim_apparent_modulus(
                            "solver/build/wheelsim", f"{tmp}/{name}{mode}{n}", cell, n, AL, mode, 2e-3, 2e4
                        )
                        for n in sizes
                    ]
                )
                ratio = values / props[prop]
                slope = np.polyfit(np.log(sizes), np.log(np.abs(ratio - 1)), 1)[0]
                design = np.stack([np.ones(sizes.size), 1 / sizes, 1 / sizes**2], axis=1)
                extrapolated = np.linalg.lstsq(design, values, rcond=None)[0][0] / props[prop]
                print(
                    f"{name:14s} {prop}: M(N)/M_hom "
                    + " ".join(f"{r:.4f}" for r in ratio)
                    + f"  slope {slope:+.2f}  extrapolated {extrapolated:.4f}  ({time.perf_counter() - start:.0f} s)",
                    flush=True,
                )


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
