"""An elastic ring pressed on the rigid ground: Hertz line contact against the mesh.

Ring: outer radius R 0.1 m on a rigid hub of radius 0.025 m, width b 0.01 m; E 1 MPa, nu 0,
1000 kg/m^3; 8 elements through the radius, thinner at the tread (ratio 1.3), one across
the width. Pressed statically by a hub load on the frictionless ground, its patch has
Hertz's half-width

    a = sqrt(4 F' R / (pi E*)),  F' = load / b,  E* = E / (1 - nu^2) = E

(line contact of a cylinder on a rigid flat). Used by tests/solver/test_contact_patch.py and
solver/bench/bench_hertz.py.
"""

from __future__ import annotations

import math

import numpy as np
from wheel_model import wheel_mesh
from wsharness import Mesh, isotropic, write_case

__all__ = ["E", "R", "R_HUB", "RHO", "WIDTH", "hertz_load", "press_deck", "ring_mesh"]

R, R_HUB, WIDTH, E, RHO = 0.1, 0.025, 0.01, 1.0e6, 1000.0


def hertz_load(a):
    """Hub load (N) that gives Hertz half-width a (m) on the ring."""
    return a * a * math.pi * E / (4.0 * R) * WIDTH


def ring_mesh(n_circ, offset=0.0):
    """The ring's hexahedra with ``n_circ`` divisions round it, turned about the axle by
    ``offset`` elements (0: a node row at the bottom; 0.5: the bottom midway between two)."""
    wheel = wheel_mesh(
        d_wheel=2 * R, width=WIDTH, d_hub=2 * R_HUB, n_radial=8, n_circ=n_circ, n_axial=1, radial_ratio=1.3
    )
    hexes = next(c.data for c in wheel.mesh.cells if c.type == "hexahedron")
    angle = offset * 2.0 * math.pi / n_circ
    x, z = wheel.mesh.points[:, 0], wheel.mesh.points[:, 2] - R
    c, s = math.cos(angle), math.sin(angle)
    points = np.column_stack([c * x - s * z, wheel.mesh.points[:, 1], s * x + c * z + R])
    return Mesh(points, [("hexahedron", hexes)], {"WHEEL": [np.arange(len(hexes))]}, dict(wheel.mesh.point_sets))


def press_deck(n_circ, a, folder, offset=0.0):
    """Deck (path) of the ring pressed to Hertz half-width ``a`` (m), written in ``folder``."""
    body = (
        "\n".join(
            [
                isotropic("M", E, 0.0, RHO).strip(),
                "*SOLID SECTION, ELSET=WHEEL, MATERIAL=M",
                f"*HUB, NSET=HUB, MASS=0.01, LOAD={hertz_load(a):.17g}, RAMP=0.01",
                "*GROUND, Z=0.0, MU=0.0",
                "*CONTACT, NSET=TREAD",
                "*CONTROL, SETTLE_TIME=0.3, DAMPING=300.0",
                "*OUTPUT, HISTORY_DT=0.01, NODES=YES",
            ]
        )
        + "\n"
    )
    return write_case(folder, ring_mesh(n_circ, offset), body)
