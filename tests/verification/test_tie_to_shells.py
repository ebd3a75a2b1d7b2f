"""A strut end tied to a shell (``*TIE`` onto shells, the lattice wheel's tread joint).

A steel bar (one beam, 1 mm square, L = 20 mm) stands on a clamped base; its top is a
point inside one shell of a 2 x 2 plate, tied to it. The plate is lifted by delta = 1 um,
slowly, with damping: the bar is stretched by delta, so its axial force is
``F = E A delta / L = 10 N``. The tie hands the tip's force to the four corners of its shell
by the bilinear weights of the tip's point, so the reactions of the (prescribed) plate nodes
are ``N_a F`` there and zero elsewhere, and the base carries ``-F``.
"""

import csv
import subprocess
from pathlib import Path

import numpy as np
import pytest

SOLVER = Path("solver/build/wheelsim").resolve()
E, A, L, DELTA, H = 2.0e11, 1.0e-6, 0.02, 1.0e-6, 0.01
TIP = (0.006, 0.013)


def _deck(folder):
    lines = ["*NODE"]
    label = {}
    for j in range(3):
        for i in range(3):
            label[i, j] = len(label) + 1
            lines.append(f"{label[i, j]}, {i * H}, {j * H}, {L}")
    lines += [f"10, {TIP[0]}, {TIP[1]}, 0.0", f"11, {TIP[0]}, {TIP[1]}, {L}", "*ELEMENT, TYPE=S4, ELSET=PLATE"]
    for j in range(2):
        for i in range(2):
            quad = (label[i, j], label[i + 1, j], label[i + 1, j + 1], label[i, j + 1])
            lines.append(f"{1 + i + 2 * j}, " + ", ".join(map(str, quad)))
    lines += [
        "*ELEMENT, TYPE=B31, ELSET=BAR",
        "5, 10, 11",
        "*NSET, NSET=PLATE_NODES",
        ", ".join(str(n) for n in label.values()),
        "*NSET, NSET=BASE",
        "10",
        "*NSET, NSET=TOP",
        "11",
        "*MATERIAL, NAME=STEEL, TYPE=ISOTROPIC",
        f"{E}, 0.3, 7800.0",
        "*SHELL SECTION, ELSET=PLATE, MATERIAL=STEEL, THICKNESS=0.002",
        "*BEAM SECTION, ELSET=BAR, MATERIAL=STEEL, SECTION=RECT, WIDTH=0.001, HEIGHT=0.001",
        "*TIE, NSET=TOP, ELSET=PLATE",
        "*BOUNDARY, NSET=BASE, DOFS=123456",
        "*BOUNDARY, NSET=PLATE_NODES, DOFS=12",
        f"*BOUNDARY, NSET=PLATE_NODES, DOFS=3, VALUE={DELTA}, RAMP=0.002",
        "*CONTROL, SETTLE_TIME=0.004, DRIVE_TIME=0.0, DAMPING=20000.0",
        "*OUTPUT, NODES=YES",
    ]
    (folder / "deck.inp").write_text("\n".join(lines) + "\n")
    return label


def test_tied_strut_end_hands_its_force_to_the_shell_corners(tmp_path):
    label = _deck(tmp_path)
    done = subprocess.run([str(SOLVER), "deck.inp", "-o", "out"], cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    rows = {int(r["label"]): r for r in csv.DictReader(open(tmp_path / "out" / "nodes.csv"))}
    force = E * A * DELTA / L
    assert float(rows[10]["rfz"]) == pytest.approx(-force, rel=0.01)
    expected = {}
    for (i, j), n in label.items():
        weight = max(0.0, 1 - abs(TIP[0] - i * H) / H) * max(0.0, 1 - abs(TIP[1] - j * H) / H)
        expected[n] = weight * force
    got = {n: float(rows[n]["rfz"]) for n in label.values()}
    np.testing.assert_allclose(
        [got[n] for n in label.values()], [expected[n] for n in label.values()], atol=0.01 * force
    )
    assert sum(w > 0 for w in expected.values()) == 4
    # the tip follows the plate: stretched by delta
    assert float(rows[11]["uz"]) == pytest.approx(DELTA, rel=1e-6)
