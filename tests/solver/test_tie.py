"""Tied interfaces (*TIE): nodes of a finer shell layer bound to the faces of hexahedra.

1. At coincident nodes a tie is the shared-node model: a band tied to its core's tread
   nodes settles to the same state as the band sharing them.
2. A finer shell layer tied to a hex bar carries its share of a stretch: the axial force is
   (E_h A_h + E_s t b) eps (both materials with nu = 0, a parallel connection), the tied
   nodes follow the bar's linear field, and without the tie the shell carries nothing.
3. A tied body dropped on the ground keeps its mass and momentum (the shell's mass moves to
   the faces) and balances its energy through the impact.
4. Bad ties fail with one line naming the deck line.
"""

import numpy as np
import pandas as pd
import pytest
from wheel_model import wheel_mesh
from wsharness import isotropic, run_wheelsim, tied_plate_bar, write_case


def _wheel_body(tied, control, motion="OMEGA=0.0, VX=0.0"):
    """Deck body of the coarse banded wheel (hub load 200 N, a 0.5 mm steel band)."""
    lines = [
        isotropic("CORE", 2.0e6, 0.3, 20.0).strip(),
        isotropic("STEEL", 1.93e11, 0.29, 7900.0).strip(),
        "*SOLID SECTION, ELSET=WHEEL, MATERIAL=CORE",
        "*SHELL SECTION, ELSET=BAND, MATERIAL=STEEL, THICKNESS=0.0005",
        f"*HUB, NSET=HUB, MASS=1.0, LOAD=200.0, {motion}, VY=0.0, RAMP=0.01",
        "*GROUND, Z=0.0, MU=0.3",
        "*CONTACT, NSET=TREAD",
        # a comparison of two bands in one state, not a settled press
        f"*CONTROL, {control}, EQUILIBRIUM_CHECK=NO",
        "*OUTPUT, HISTORY_DT=0.0005",
    ] + (["*TIE, NSET=BAND_NODES, ELSET=WHEEL"] if tied else [])
    return "\n".join(lines) + "\n"


def _rolling_body(tied, solver="AUTO"):
    """Settled and driven over the ground with the band's mass scaled selectively (DT far
    above the band's stable step)."""
    control = f"SETTLE_TIME=0.05, DRIVE_TIME=0.05, DAMPING=100.0, DRIVE_DAMPING=75, DT=5e-5, MASS_SOLVER={solver}"
    return _wheel_body(tied, control, motion="OMEGA=0.29, VX=0.1")


def test_tied_band_at_the_core_nodes_is_the_shared_band(case):
    """The coarse banded wheel settling under its hub load, at one fixed step: the tie
    reproduces the shared nodes (weights 1 at the corners) to rounding."""
    settle = "SETTLE_TIME=0.02, DRIVE_TIME=0.0, DAMPING=100.0"
    shared_mesh = wheel_mesh(n_radial=2, n_circ=48, n_axial=4).mesh
    tied_mesh = wheel_mesh(n_radial=2, n_circ=48, n_axial=4, band_axial=4).mesh
    probe = case(tied_mesh, _wheel_body(True, settle), name="probe")
    dt = 0.9 * probe.summary()["dt_stable"]
    shared = case(shared_mesh, _wheel_body(False, f"{settle}, DT={dt:.17g}"), name="shared")
    tied = case(tied_mesh, _wheel_body(True, f"{settle}, DT={dt:.17g}"), name="tied")
    hs, ht = shared.history(), tied.history()
    assert shared.summary()["steps"] == tied.summary()["steps"] > 1000
    for column in ("hub_z", "contact_area", "internal_energy", "hub_fz"):
        scale = np.abs(hs[column]).max()
        assert scale > 0, column
        assert np.abs(hs[column] - ht[column]).max() <= 1e-6 * scale, column
    assert hs["contact_area"].iloc[-1] > 0


def test_tied_band_is_scaled_selectively_like_the_shared_one(case):
    """Selective mass scaling through the tie (a tied node's point is its face's weighted
    nodes): at coincident nodes the same run as the shared band, rolling, to rounding."""
    shared = case(wheel_mesh(n_radial=2, n_circ=48, n_axial=4).mesh, _rolling_body(False), name="shared")
    tied = case(wheel_mesh(n_radial=2, n_circ=48, n_axial=4, band_axial=4).mesh, _rolling_body(True), name="tied")
    hs, ht = shared.history(), tied.history()
    for column in ("hub_z", "internal_energy", "hub_fz", "torsional_deflection", "hub_torque"):
        scale = np.abs(hs[column]).max()
        assert np.abs(hs[column] - ht[column]).max() <= 1e-6 * scale, column
    assert tied.summary()["added_mass"] == pytest.approx(shared.summary()["added_mass"], rel=1e-12)
    assert tied.summary()["added_mass"] > 50 * 0.0005 * 7900.0 * 0.61 * np.pi * 0.254  # the band is scaled


def test_refined_tied_band_mass_solves_agree(case):
    """A band twice as fine as the core across the width (slaves at mid-edges, weights 1/2):
    the Cholesky factor of the weighted selective mass and the conjugate gradient on its
    product agree on the objectives; the finer band adds its own scaled mass."""
    mesh = wheel_mesh(n_radial=2, n_circ=48, n_axial=4, band_axial=8).mesh
    exact = case(mesh, _rolling_body(True), name="cholesky").summary()
    iterative = case(mesh, _rolling_body(True, "CG"), name="cg").summary()
    assert exact["mass_solver"] == "cholesky" and iterative["mass_solver"] == "cg"
    for key in ("max_torsional_deflection", "rms_contact_area"):
        assert iterative[key] == pytest.approx(exact[key], rel=1e-3), key
    assert exact["energy_error"] < 1e-3


@pytest.mark.parametrize("tied", [True, False], ids=["tied", "loose"])
def test_tied_shell_layer_carries_its_share_of_a_stretch(case, tied):
    e_h, e_s, t = 1.0e6, 1.0e8, 0.001
    size = (0.1, 0.04, 0.02)
    strain = 1e-3
    mesh = tied_plate_bar(size=size)
    body = (
        "\n".join(
            [
                isotropic("SOFT", e_h, 0.0, 1000.0).strip(),
                isotropic("SKIN", e_s, 0.0, 1000.0).strip(),
                "*SOLID SECTION, ELSET=BAR, MATERIAL=SOFT",
                f"*SHELL SECTION, ELSET=PLATE, MATERIAL=SKIN, THICKNESS={t:.17g}",
                "*BOUNDARY, NSET=XMIN, DOFS=1",
                "*BOUNDARY, NSET=XMIN, DOFS=23",
                f"*BOUNDARY, NSET=XMAX, DOFS=1, VALUE={strain * size[0]:.17g}, RAMP=0.05",
                "*CONTROL, SETTLE_TIME=0.3, DRIVE_TIME=0.0, DAMPING=300.0",
                "*OUTPUT, HISTORY_DT=0.003, WATCH=XMAX, NODES=YES",
            ]
            + (["*TIE, NSET=PLATE_NODES, ELSET=BAR"] if tied else [])
        )
        + "\n"
    )
    run = case(mesh, body)
    watch = pd.read_csv(run.outdir / "watch.csv")
    force = watch["rfx"].iloc[-1]
    bar_only = e_h * size[1] * size[2] * strain
    with_skin = bar_only + e_s * t * size[1] * strain
    nodes = run.nodes()
    plate = nodes.iloc[mesh.point_sets["PLATE_NODES"]]
    if tied:
        assert force == pytest.approx(with_skin, rel=0.01), f"{force:.5g} N, parallel springs {with_skin:.5g} N"
        # the tied nodes follow the bar's uniform stretch: u_x = eps x
        np.testing.assert_allclose(plate["ux"], strain * plate["x0"], atol=1e-3 * strain * size[0])
    else:
        assert force == pytest.approx(bar_only, rel=0.01)
        assert np.abs(plate["ux"]).max() < 1e-3 * strain * size[0]


def test_tied_block_keeps_mass_and_energy_through_an_impact(case):
    rho, e, vz = 500.0, 1.0e6, -1.0
    size = (0.1, 0.04, 0.02)
    mesh = tied_plate_bar(size=size, bottom=True)
    mesh.points[:, 2] += 0.002  # 2 mm above the ground
    t = 0.001
    body = (
        "\n".join(
            [
                isotropic("SOFT", e, 0.3, rho).strip(),
                isotropic("SKIN", 100 * e, 0.3, rho).strip(),
                "*SOLID SECTION, ELSET=BAR, MATERIAL=SOFT",
                f"*SHELL SECTION, ELSET=PLATE, MATERIAL=SKIN, THICKNESS={t:.17g}",
                "*TIE, NSET=PLATE_NODES, ELSET=BAR",
                "*GROUND, Z=0.0, MU=0.0",
                "*CONTACT, NSET=PLATE_NODES",
                f"*INITIAL VELOCITY, NSET=ALL, VZ={vz:.17g}",
                "*CONTROL, SETTLE_TIME=0.0, DRIVE_TIME=0.012",
                "*OUTPUT, HISTORY_DT=2e-5",
            ]
        )
        + "\n"
    )
    run = case(mesh, body)
    h = run.history()
    mass = rho * (np.prod(size) + t * size[0] * size[1])
    ke0 = 0.5 * mass * vz**2
    assert h["kinetic_energy"].iloc[0] == pytest.approx(ke0, rel=1e-9)
    total = (
        h["kinetic_energy"] + h["internal_energy"] + h["contact_energy"] + run.damping_energy(h) - h["external_work"]
    )
    assert np.abs(total - ke0).max() < 0.01 * ke0
    assert h["contact_area"].max() > 0 and h["contact_area"].iloc[-1] == 0, "it hit the ground and left it"


@pytest.mark.parametrize(
    "change, message",
    [
        ("far", "is on no boundary face of ELSET BAR"),
        ("shell-master", "is a node of ELSET PLATE itself"),
        ("own-node", "is a node of ELSET BAR itself"),
        ("boundary", "has a *BOUNDARY and cannot also be tied"),
    ],
)
def test_bad_ties_fail_with_the_deck_line(tmp_path, wheelsim, change, message):
    mesh = tied_plate_bar()
    if change == "far":
        mesh.points[mesh.point_sets["PLATE_NODES"][0], 2] += 0.01
    elset = "PLATE" if change == "shell-master" else "BAR"
    nset = "XMIN" if change == "own-node" else "PLATE_NODES"
    body = (
        "\n".join(
            [
                isotropic("M", 1e6, 0.3, 1000.0).strip(),
                "*SOLID SECTION, ELSET=BAR, MATERIAL=M",
                "*SHELL SECTION, ELSET=PLATE, MATERIAL=M, THICKNESS=0.001",
                "*CONTROL, SETTLE_TIME=0.0, DRIVE_TIME=0.001",
            ]
            + (["*BOUNDARY, NSET=PLATE_NODES, DOFS=3"] if change == "boundary" else [])
            + [f"*TIE, NSET={nset}, ELSET={elset}"]
        )
        + "\n"
    )
    deck = write_case(tmp_path, mesh, body)
    run = run_wheelsim(wheelsim, deck, outdir=tmp_path / "out")
    assert run.returncode == 2, run.describe()
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("wheelsim: ") and "deck.inp:" in lines[0], lines
    assert message in lines[0], lines[0]
