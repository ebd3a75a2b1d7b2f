"""Homogenised moduli against direct beam models of finite blocks of N x N x N cells.

A block with free sides under uniaxial stress, and a block under the pure-shear displacement
of its whole boundary, differ from the infinite lattice by a boundary layer one cell thick,
so their apparent moduli approach the homogenised ones like 1 / N. Asserted on N = 2..5:
the log-log slope of the error is -1 (within 0.3), the error shrinks monotonically, and the
extrapolation ``M(N) = M_inf + a / N + b / N^2`` lands within 2 % of the homogenised value.
Cells: the unequal-strut FCC and the stretched diamond cell the optimiser uses.
"""

import numpy as np
import pytest

from lunarwheel.cells import lattice as lt
from lunarwheel.cells.block import apparent_modulus, block_frame
from lunarwheel.cells.elastic import engineering_constants
from lunarwheel.cells.homogenise import homogenise

E, NU = 70e9, 0.33
SIZES = np.array([2, 3, 4, 5])

CELLS = {
    "fcc": lt.fcc([0.010, 0.012, 0.009], {"x": 5e-4, "y": 6e-4, "z": 7e-4, "xy": 8e-4, "yz": 4e-4, "zx": 6e-4}),
    "diamond": lt.diamond([0.010, 0.012, 0.009], 8e-4),
}


@pytest.mark.parametrize("name", sorted(CELLS))
@pytest.mark.parametrize("mode, prop", [("uniaxial", "E_xx"), ("shear", "G_zx")])
def test_block_converges_to_homogenised_modulus(name, mode, prop):
    lat = CELLS[name]
    reference = engineering_constants(homogenise(lat, E, NU).C)[prop]
    values = np.array([apparent_modulus(lat, n, E, NU, mode) for n in SIZES])
    errors = np.abs(values / reference - 1)
    assert np.all(np.diff(errors) < 0)
    slope = np.polyfit(np.log(SIZES), np.log(errors), 1)[0]
    assert -1.3 < slope < -0.7
    design = np.stack([np.ones(SIZES.size), 1 / SIZES, 1 / SIZES**2], axis=1)
    extrapolated = np.linalg.lstsq(design, values, rcond=None)[0][0]
    assert extrapolated == pytest.approx(reference, rel=0.02)


def test_block_holds_whole_cells():
    """An n-block of cubic cells has (n + 1)^3 nodes and 3 n (n + 1)^2 struts."""
    for n in (1, 2, 3):
        nodes, ends, _ = block_frame(lt.cubic(0.01, 1e-3), n)
        assert len(nodes) == (n + 1) ** 3
        assert len(ends) == 3 * n * (n + 1) ** 2
