"""A strut of the lattice wheel buckles in wheelsim at Euler's load (issue: struts modelled by
one beam element each cannot buckle).

One pin-ended strut of the thesis's cubic cell (square 0.35 mm section, 3 cm, SS304), built
by the lattice wheel's own subdivision (``subdivide_struts``: inner nodes on a half-sine bow
of amplitude ``a0 = 1e-3 L``), is shortened slowly to twice Euler's end shortening
``delta_E = P_E L / (E A)`` and relaxed (mass-proportional damping). Closed form of the
crooked pin-ended column (Timoshenko and Gere, section 1.12): the bow grows as
``a = a0 / (1 - P / P_cr)``, so the model's critical load is ``P_cr = P a / (a - a0)`` from the
end force and the bow it reaches; its end shortening is
``delta = P L / (E A) + pi^2 (a^2 - a0^2) / (4 L)``, which at ``delta = 2 delta_E`` gives
``P = 0.862 P_E``.

Measured: one element carries ``2 P_E`` and stays straight (it cannot buckle); 4 elements
give ``P_cr = 1.052 P_E``, 8 elements ``1.013 P_E``.
"""

import csv
import subprocess
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from lunarwheel.verification.lattice_wheel import subdivide_struts

SOLVER = Path(__file__).resolve().parents[2] / "solver" / "build" / "wheelsim"
E, NU, RHO = 2.1e11, 0.33, 7804.0  # SS304 (lunarwheel.cells.materials)
T, L = 0.35e-3, 0.03  # the thesis's cubic e_s cell, Table 6-10
IMPERFECTION = 1e-3
A, I = T * T, T**4 / 12.0
P_E = np.pi**2 * E * I / L**2
DELTA_E = P_E * L / (E * A)


def _num(value):
    return repr(float(value))


def _compress(folder, segments, shortening, run_time=0.05, damping=3000.0):
    """End force (N) and largest bow (m) of the strut shortened by ``shortening`` (m)."""
    points, elements, _ = subdivide_struts(
        np.array([[0.0, 0.0, 0.0], [L, 0.0, 0.0]]), np.array([[0, 1]]), segments, IMPERFECTION
    )
    lines = ["*NODE", *(f"{i + 1}, {_num(x)}, {_num(y)}, {_num(z)}" for i, (x, y, z) in enumerate(points))]
    lines += ["*ELEMENT, TYPE=B31, ELSET=STRUT", *(f"{k + 1}, {a + 1}, {b + 1}" for k, (a, b) in enumerate(elements))]
    lines += [
        "*MATERIAL, NAME=SS304, TYPE=ISOTROPIC",
        f"{_num(E)}, {_num(NU)}, {_num(RHO)}",
        f"*BEAM SECTION, ELSET=STRUT, MATERIAL=SS304, SECTION=RECT, WIDTH={_num(T)}, HEIGHT={_num(T)}",
        "*NSET, NSET=ALL",
        ", ".join(str(i + 1) for i in range(len(points))),
        "*NSET, NSET=PINNED",
        "1",
        "*NSET, NSET=PUSHED",
        "2",
        # bending in the x-z plane only (the bow's plane); pins: rotation about y free
        "*BOUNDARY, NSET=ALL, DOFS=246",
        "*BOUNDARY, NSET=PINNED, DOFS=123",
        "*BOUNDARY, NSET=PUSHED, DOFS=3",
        f"*BOUNDARY, NSET=PUSHED, DOFS=1, VALUE={_num(-shortening)}, RAMP={_num(run_time / 2)}",
        f"*CONTROL, SETTLE_TIME={_num(run_time)}, DRIVE_TIME=0.0, DAMPING={_num(damping)}",
        f"*OUTPUT, HISTORY_DT={_num(run_time / 10)}, NODES=YES",
    ]
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "deck.inp").write_text("\n".join(lines) + "\n")
    done = subprocess.run([str(SOLVER), "deck.inp", "-o", "."], cwd=folder, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with open(folder / "nodes.csv") as stream:
        rows = {int(r["label"]): r for r in csv.DictReader(stream)}
    force = abs(float(rows[2]["rfx"]))
    bow = max(abs(float(r["z0"]) + float(r["uz"])) for r in rows.values())
    return force, bow


def _crooked_column_force(shortening):
    """End force of the crooked pin-ended column at an end shortening (closed form above)."""
    a0 = IMPERFECTION * L

    def residual(p):
        a = a0 / (1.0 - p)
        return p * DELTA_E + np.pi**2 * (a * a - a0 * a0) / (4.0 * L) - shortening

    return brentq(residual, 0.0, 1.0 - 1e-12) * P_E


def test_one_element_cannot_buckle(tmp_path):
    force, bow = _compress(tmp_path, 1, 2.0 * DELTA_E)
    assert force == pytest.approx(2.0 * P_E, rel=1e-3) and bow == 0.0


@pytest.mark.parametrize(("segments", "tolerance"), [(4, 0.10), (8, 0.03)])
def test_a_subdivided_strut_buckles_at_eulers_load(tmp_path, segments, tolerance):
    force, bow = _compress(tmp_path, segments, 2.0 * DELTA_E)
    a0 = IMPERFECTION * L
    assert bow > 5.0 * a0  # it bent away: P within 20 % of its critical load
    critical = force * bow / (bow - a0)
    assert critical == pytest.approx(P_E, rel=tolerance)
    assert force == pytest.approx(_crooked_column_force(2.0 * DELTA_E), rel=tolerance)
    assert force < P_E * (1.0 + tolerance)  # past its load it carries no more than Euler's


def test_below_its_load_the_strut_stays_nearly_straight(tmp_path):
    force, bow = _compress(tmp_path, 4, 0.5 * DELTA_E)
    assert force == pytest.approx(_crooked_column_force(0.5 * DELTA_E), rel=0.03)
    assert bow == pytest.approx(IMPERFECTION * L / (1.0 - force / P_E), rel=0.1)
