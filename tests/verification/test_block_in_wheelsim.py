"""Blocks of N x N x N cells in wheelsim against the frame model and the homogenisation.

wheelsim's beams, loaded slowly with damping (dynamic relaxation) as the frame model of
:mod:`lunarwheel.cells.block` loads its block, give the same apparent moduli within 0.1 %
(measured: 1e-4 and below; the residual is the relaxation's). The frame block tends to the
periodic homogenisation like 1 / N (tests/cells/test_block_convergence.py, 2 % on the
extrapolation); tests/bench/bench_block_convergence.py runs the wheelsim blocks of every 3D
cell type for N = 2..5 and fits the rate. Here, exactly: a cubic block under uniaxial stress
has (N + 1)^2 x struts over a face of (N L)^2, so its apparent modulus is the homogenised
E t^2 / L^2 times (N + 1)^2 / N^2 - it converges to the homogenised modulus from above.
"""

import pytest

from lunarwheel.cells import lattice as lt
from lunarwheel.cells.block import apparent_modulus
from lunarwheel.cells.elastic import engineering_constants
from lunarwheel.cells.homogenise import homogenise
from lunarwheel.cells.materials import Material
from lunarwheel.verification.block import wheelsim_apparent_modulus

SOLVER = "solver/build/wheelsim"
AL = Material("Al", 70e9, 0.33, 200e6, 2700.0)
FCC = lt.fcc([0.010, 0.012, 0.009], {"x": 5e-4, "y": 6e-4, "z": 7e-4, "xy": 8e-4, "yz": 4e-4, "zx": 6e-4})


@pytest.mark.parametrize("mode", ["uniaxial", "shear"])
@pytest.mark.parametrize(
    "name, cell, n", [("cubic", lt.cubic(0.01, 1e-3), 2), ("cubic", lt.cubic(0.01, 1e-3), 3), ("fcc", FCC, 2)]
)
def test_wheelsim_block_is_the_frame_block(tmp_path, name, cell, n, mode):
    direct = wheelsim_apparent_modulus(SOLVER, tmp_path, cell, n, AL, mode, 2e-3, 2e4)
    assert direct == pytest.approx(apparent_modulus(cell, n, AL.E, AL.nu, mode), rel=1e-3)


def test_cubic_block_modulus_has_its_closed_form(tmp_path):
    cell = lt.cubic(0.01, 1e-3)
    E_hom = engineering_constants(homogenise(cell, AL.E, AL.nu).C)["E_xx"]
    assert E_hom == pytest.approx(AL.E * 1e-3**2 / 0.01**2, rel=1e-9)
    for n in (2, 3):
        direct = wheelsim_apparent_modulus(SOLVER, tmp_path / str(n), cell, n, AL, "uniaxial", 2e-3, 2e4)
        assert direct == pytest.approx(E_hom * (n + 1) ** 2 / n**2, rel=1e-3)
