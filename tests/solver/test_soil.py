"""Terramechanics ground (``*SOIL``) against the closed forms of terramechanics.

The soil's parameters are the system level's (Table 4-5, ``model_parameters()["soil"]``):
Bekker's k_c, k_phi and n, cohesion c, friction angle phi and the shear deformation
modulus K of eq 4.9. With k = k_c / B + k_phi:

1. Plate sinkage (a rigid plate, a hub of all its nodes, pressed by loads held in steps):
   the sinkage at pressure p is Bekker's z = (p / k)^(1/n), for n = 0.6, 1 and 1.3, within
   0.5 %. Unloaded from p_max to p it rises by (p_max - p) / k_u, the stated UNLOAD_MODULUS,
   keeping the plastic sinkage; the energy the soil took (summary ``soil_energy``) is the
   area under the loading curve minus the elastic rebound, A [k z^(n+1) / (n+1) - (p_max^2 -
   p^2) / (2 k_u)], within 0.5 %, and the solver's energy balance closes with it booked.
2. A rigid wheel (a hub of all the nodes of a ring) rolling without slip on a frictionless
   soil (c = 0, phi = 0, so only the pressure acts, as in the closed forms): the steady
   sinkage is Bekker's rigid-wheel sinkage, eq 4.8's pressure law integrated over the front
   of the rim, W = b k sqrt(D) z0^(n + 1/2) (3 - n) / 3 (n = 1), and the motion resistance is
   the compaction resistance of eq 4.12 at that sinkage, within 5 %, over three loads and two
   widths; with the simulated sinkage, eq 4.12 holds within 2 %. In steady rolling the soil
   takes the compaction work R v per unit time (within 3 %).
3. Drawbar pull against slip (the same wheel, soil with friction): the thrust is
   Janosi-Hanamoto integrated over the rim's contact, H = b R int tau(theta) cos(theta)
   dtheta with Wong's shear displacement j(theta) = R [(theta0 - theta) - (1 - s)
   (sin theta0 - sin theta)] and the Bekker pressure at the simulated sinkage, within 5 %;
   the drawbar pull H - R is what the drive holds (-hub_fx) within 1 %, and rises with slip.
   (The system level's ``thrust_janosi_integrated`` is the same integral over a flat patch
   of uniform pressure, the deflected wheel of the pseudo-model.)
4. A flat rigid sled of L x b dragged over the soil: it sinks by eq 4.8 exactly as the
   system level writes it (``sinkage(W, b L, L, ...)`` with B = L) within 0.5 %, and the soil
   resists it along the Janosi-Hanamoto curve (A c + W tan phi)(1 - exp(-j / K)) of the
   dragged distance j within 1 %.
5. Bad soil parameters are refused with the deck line; a run is byte-identical when
   repeated.
"""

import json
import math

import numpy as np
import pandas as pd
import pytest
from scipy.integrate import quad
from wheel_model import wheel_mesh
from wsharness import Mesh, box_mesh, isotropic, run_wheelsim, write_case

from lunarwheel.system.parameters import model_parameters
from lunarwheel.system.terramechanics import compaction_resistance, sinkage

SOIL = model_parameters()["soil"]  # Table 4-5, SI, phi in rad
UNLOAD = 4e8  # Pa/m: stiff unloading, so the rim's rear rebounds by 0.06 mm only
PENALTY = 4e8  # Pa/m: the stable step's contact springs, at least UNLOAD
RADIUS = 0.305  # m, D_w / 2


def soil_card(b, n=None, cohesion=None, phi=None, unload=UNLOAD):
    n = SOIL["n"] if n is None else n
    c = SOIL["c"] if cohesion is None else cohesion
    phi = SOIL["phi"] if phi is None else phi
    return (
        f"*SOIL, KC={SOIL['k_c']:.17g}, KPHI={SOIL['k_phi']:.17g}, N={n:.17g}, B={b:.17g}, COHESION={c:.17g}, "
        f"PHI={phi:.17g}, K={SOIL['k']:.17g}, UNLOAD_MODULUS={unload:.17g}\n"
    )


def modulus(b):
    """k = k_c / B + k_phi (Pa/m^n)."""
    return SOIL["k_c"] / b + SOIL["k_phi"]


# --------------------------------------------------------------------------- plate


@pytest.mark.parametrize("n", [0.6, 1.0, 1.3])
def test_plate_sinkage_follows_bekker_and_unloads_elastically(case, n):
    side, b = 0.1, 0.1
    area = side * side
    mesh = box_mesh(n=(1, 1, 1), size=(side, side, 0.01))
    per_node = area / len(mesh.point_sets["ZMAX"])
    # pressures (Pa) held from each step's end to the next step's start
    steps = [(3000.0, 0.0), (6000.0, 0.4), (9000.0, 0.8), (5000.0, 1.2), (500.0, 1.6)]
    body = isotropic("M", 1e8, 0.3, 1000.0) + "*SOLID SECTION, ELSET=SOLID, MATERIAL=M\n"
    previous = 0.0
    for p, start in steps:
        body += f"*CLOAD, NSET=ZMAX, DOF=3, FORCE={-(p - previous) * per_node:.17g}, RAMP=0.2, START={start}\n"
        previous = p
    body += (
        "*HUB, NSET=ALL, MASS=0.0, LOAD=0.0, OMEGA=0.0, VX=0.0, VY=0.0\n"
        f"*GROUND, Z=0.0, MU=0.3, PENALTY={PENALTY:.17g}\n*CONTACT, NSET=ZMIN\n"
        + soil_card(b, n=n)
        + "*CONTROL, SETTLE_TIME=2.0, DAMPING=600.0, CONTACT_FACTOR=2, EQUILIBRIUM_CHECK=NO\n"
        "*OUTPUT, HISTORY_DT=0.01, WATCH=ZMIN\n"
    )
    run = case(mesh, body)
    watch = pd.read_csv(run.outdir / "watch.csv")
    k = modulus(b)

    def sunk(t):
        return -watch.iloc[(watch["time"] - t).abs().argmin()]["uz"]

    # loading: the virgin Bekker curve
    for p, t in [(3000.0, 0.39), (6000.0, 0.79), (9000.0, 1.19)]:
        z = (p / k) ** (1.0 / n)
        assert sunk(t) == pytest.approx(z, rel=5e-3), f"p = {p} Pa: sinkage {sunk(t):.6g} m, Bekker {z:.6g} m"
    # unloading: the plastic sinkage stays, the rise is (p_max - p) / k_u
    z_max = sunk(1.19)
    for p, t in [(5000.0, 1.59), (500.0, 1.99)]:
        rise = (9000.0 - p) / UNLOAD
        assert z_max - sunk(t) == pytest.approx(rise, rel=1e-2), f"p = {p} Pa"
    summary = run.summary()
    plastic = area * (k * z_max ** (n + 1) / (n + 1) - (9000.0**2 - 500.0**2) / (2 * UNLOAD))
    assert summary["soil_energy"] == pytest.approx(plastic, rel=5e-3)
    assert summary["energy_error_max"] < 1e-4


# --------------------------------------------------------------------------- wheel


def rigid_ring(width, n_circ=144):
    """A ring of hexahedra, every node in the hub (a rigid wheel), TREAD its outer nodes; the
    bottom touches z = 0."""
    mesh = wheel_mesh(d_wheel=2 * RADIUS, width=width, d_hub=2 * RADIUS - 0.04, n_radial=1, n_circ=n_circ, n_axial=1)
    m = mesh.mesh
    hexes = m.cells_dict["hexahedron"]
    return Mesh(
        m.points,
        [("hexahedron", hexes)],
        {"RING": [np.arange(len(hexes))]},
        {"ALL": np.arange(len(m.points)), "TREAD": m.point_sets["TREAD"]},
    )


def roll(case, load, width, slip, cohesion=None, phi=None, omega=2.0, name="case"):
    """Settle the rigid wheel under ``load`` (N) on the soil, then roll it at ``omega`` with
    the given slip for 2 rad of turning; the figures are the means over the last 40 %."""
    drive = 2.0 / omega
    vx = (1.0 - slip) * omega * RADIUS
    body = (
        isotropic("M", 1e7, 0.3, 1000.0)
        + "*SOLID SECTION, ELSET=RING, MATERIAL=M\n"
        + f"*HUB, NSET=ALL, MASS=0.0, LOAD={load:.17g}, OMEGA={omega:.17g}, VX={vx:.17g}, VY=0.0, RAMP=0.2\n"
        + f"*GROUND, Z=0.0, MU=0.3, PENALTY={PENALTY:.17g}\n*CONTACT, NSET=TREAD\n"
        + soil_card(width, cohesion=cohesion, phi=phi)
        + f"*CONTROL, SETTLE_TIME=0.5, DRIVE_TIME={drive:.17g}, DAMPING=100.0, CONTACT_FACTOR=2, "
        "EQUILIBRIUM_CHECK=NO\n" + f"*OUTPUT, HISTORY_DT=0.005, OBJECTIVE_START={0.6 * drive:.17g}\n"
    )
    return case(rigid_ring(width), body, name=name)


def rigid_wheel_sinkage(load, width, n):
    """Bekker's rigid-wheel sinkage (m): eq 4.8's pressure k z^n on the front of the rim,
    z = z0 - x^2 / D (the parabola of the rim), integrated over 0 <= x <= sqrt(D z0):
    W = b k sqrt(D) z0^(n + 1/2) int_0^1 (1 - u^2)^n du, the integral (3 - n) / 3 for n = 1."""
    integral = math.sqrt(math.pi) * math.gamma(n + 1) / (2 * math.gamma(n + 1.5))
    return (load / (width * modulus(width) * math.sqrt(2 * RADIUS) * integral)) ** (1 / (n + 0.5))


@pytest.mark.parametrize("width", [0.15, 0.254])
@pytest.mark.parametrize("load", [150.0, 300.0, 490.5])
def test_rigid_wheel_sinkage_and_compaction_resistance(case, load, width):
    run = roll(case, load, width, slip=0.0, cohesion=0.0, phi=0.0)
    summary = run.summary()
    n = SOIL["n"]
    z0 = rigid_wheel_sinkage(load, width, n)
    assert summary["sinkage"] == pytest.approx(z0, rel=0.05)
    r_closed = compaction_resistance(width, SOIL["k_c"], width, SOIL["k_phi"], z0, n)
    r_sim = compaction_resistance(width, SOIL["k_c"], width, SOIL["k_phi"], summary["sinkage"], n)
    assert summary["motion_resistance"] == pytest.approx(r_closed, rel=0.05)
    assert summary["motion_resistance"] == pytest.approx(r_sim, rel=0.02)
    # frictionless: no thrust; the drive tows the wheel against the resistance
    assert abs(summary["thrust"]) < 1e-9 * load
    assert summary["mean_hub_fx"] == pytest.approx(summary["motion_resistance"], rel=0.01)
    # the soil takes the compaction work: R v per unit time once rolling is steady
    soil = pd.read_csv(run.outdir / "soil.csv")
    late = soil[soil["time"] >= soil["time"].iloc[-1] - 0.35]
    rate = np.polyfit(late["time"], late["soil_energy"], 1)[0]
    assert rate == pytest.approx(summary["motion_resistance"] * 2.0 * RADIUS, rel=0.03)
    assert summary["energy_error_max"] < 1e-3


def janosi_thrust_on_rim(z0, slip, width):
    """Thrust (N) of a rigid wheel: Janosi-Hanamoto integrated over the rim's contact (Wong,
    *Theory of Ground Vehicles*), with Bekker's pressure at sinkage z0."""
    k, n, c, phi, K = modulus(width), SOIL["n"], SOIL["c"], SOIL["phi"], SOIL["k"]
    theta0 = math.acos(1 - z0 / RADIUS)

    def tau(t):
        sigma = k * max(RADIUS * math.cos(t) - (RADIUS - z0), 0.0) ** n
        j = RADIUS * ((theta0 - t) - (1 - slip) * (math.sin(theta0) - math.sin(t)))
        return (c + sigma * math.tan(phi)) * (1 - math.exp(-j / K))

    return width * RADIUS * quad(lambda t: tau(t) * math.cos(t), 0.0, theta0)[0]


def test_drawbar_pull_follows_janosi_hanamoto_over_the_patch(case):
    width, load = 0.254, 490.5
    pulls = []
    for slip in (0.1, 0.3, 0.6):
        summary = roll(case, load, width, slip, name=f"s{slip}").summary()
        assert summary["slip"] == pytest.approx(slip, abs=1e-12)
        z0 = summary["sinkage"]
        assert summary["thrust"] == pytest.approx(janosi_thrust_on_rim(z0, slip, width), rel=0.05), f"slip {slip}"
        r_sim = compaction_resistance(width, SOIL["k_c"], width, SOIL["k_phi"], z0, SOIL["n"])
        assert summary["motion_resistance"] == pytest.approx(r_sim, rel=0.02)
        pull = summary["drawbar_pull"]
        assert pull == pytest.approx(summary["thrust"] - summary["motion_resistance"], rel=1e-9)
        assert pull == pytest.approx(-summary["mean_hub_fx"], rel=0.01)
        pulls.append(pull)
    assert pulls[0] < pulls[1] < pulls[2]


# --------------------------------------------------------------------------- sled


def test_sled_sinks_by_eq_4_8_and_shears_along_janosi_hanamoto(case):
    length, width, load, speed = 0.2, 0.1, 200.0, 0.05
    mesh = box_mesh(n=(4, 2, 1), size=(length, width, 0.01))
    body = (
        isotropic("M", 1e7, 0.3, 1000.0)
        + "*SOLID SECTION, ELSET=SOLID, MATERIAL=M\n"
        + f"*HUB, NSET=ALL, MASS=0.0, LOAD={load}, OMEGA=0.0, VX={speed}, VY=0.0, RAMP=0.1\n"
        + f"*GROUND, Z=0.0, MU=0.3, PENALTY={PENALTY:.17g}\n*CONTACT, NSET=ZMIN\n"
        + soil_card(length)
        + "*CONTROL, SETTLE_TIME=0.5, DRIVE_TIME=1.5, DAMPING=800.0, CONTACT_FACTOR=2, EQUILIBRIUM_CHECK=NO\n"
        "*OUTPUT, HISTORY_DT=0.01\n"
    )
    run = case(mesh, body)
    area = length * width
    z0 = sinkage(load, area, length, SOIL["k_c"], SOIL["k_phi"], SOIL["n"])
    history, soil = run.history(), pd.read_csv(run.outdir / "soil.csv")
    drive = history["phase"] == 1
    assert soil.loc[drive, "sinkage"].to_numpy() == pytest.approx(z0, rel=5e-3)
    dragged = history.loc[drive, "hub_x"].to_numpy() - history["hub_x"].iloc[0]
    shear = SOIL["c"] * area + load * math.tan(SOIL["phi"])
    expected = -shear * (1 - np.exp(-dragged / SOIL["k"]))
    measured = soil.loc[drive, "thrust"].to_numpy()
    sheared = dragged > 0.1 * SOIL["k"]
    assert measured[sheared] == pytest.approx(expected[sheared], rel=1e-2)


# --------------------------------------------------------------------------- input


BASE = {
    "KC": "1400",
    "KPHI": "820000",
    "N": "1",
    "B": "0.1",
    "COHESION": "170",
    "PHI": "0.6458",
    "K": "0.02",
    "UNLOAD_MODULUS": "4e7",
}


@pytest.mark.parametrize(
    "edit, says",
    [
        ({"KPHI": "-1"}, "KPHI of *SOIL must be in [0"),
        ({"KC": "-5"}, "KC of *SOIL must be in [0"),
        ({"N": "0"}, "N of *SOIL must be in (0"),
        ({"N": "-0.5"}, "N of *SOIL must be in (0"),
        ({"PHI": "1.5707963267948966"}, "PHI of *SOIL must be below pi/2"),
        ({"PHI": "37"}, "PHI of *SOIL must be in [0"),
        ({"K": "0"}, "K of *SOIL must be in (0"),
        ({"B": None}, "*SOIL needs B="),
        ({"UNLOAD_MODULUS": "-4e7"}, "UNLOAD_MODULUS of *SOIL must be in (0"),
        ({"UNLOAD_MODULUS": "2e9"}, "exceeds the PENALTY of *GROUND"),
        ({"KC": "0", "KPHI": "0"}, "carries no pressure"),
        ({"CELL": "1e-6"}, "CELL of *SOIL (1e-06 m) is below a hundredth"),
        ({"FOO": "1"}, "FOO"),
    ],
)
def test_bad_soil_parameters_are_refused_with_the_line(wheelsim, tmp_path, edit, says):
    params = {**BASE, **edit}
    card = "*SOIL, " + ", ".join(f"{k}={v}" for k, v in params.items() if v is not None)
    mesh = box_mesh(n=(1, 1, 1), size=(0.1, 0.1, 0.01))
    body = (
        isotropic("M", 1e8, 0.3, 1000.0)
        + "*SOLID SECTION, ELSET=SOLID, MATERIAL=M\n*GROUND, Z=0.0, MU=0.3, PENALTY=1e9\n*CONTACT, NSET=ZMIN\n"
        + card
        + "\n*CONTROL, SETTLE_TIME=0.01\n"
    )
    deck = write_case(tmp_path, mesh, body)
    run = run_wheelsim(wheelsim, deck)
    assert run.returncode == 2, run.describe()
    line = deck.read_text().splitlines().index(card) + 1
    assert run.stderr.strip().startswith(f"wheelsim: {deck}:{line}: "), run.stderr
    assert says in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1


def test_soil_needs_the_ground(wheelsim, tmp_path):
    mesh = box_mesh(n=(1, 1, 1), size=(0.1, 0.1, 0.01))
    card = "*SOIL, " + ", ".join(f"{k}={v}" for k, v in BASE.items())
    body = isotropic("M", 1e8, 0.3, 1000.0) + "*SOLID SECTION, ELSET=SOLID, MATERIAL=M\n" + card
    body += "\n*CONTROL, SETTLE_TIME=0.01\n"
    run = run_wheelsim(wheelsim, write_case(tmp_path, mesh, body))
    assert run.returncode == 2 and "*SOIL needs *GROUND" in run.stderr, run.describe()


def test_soil_run_is_byte_identical_when_repeated(case):
    body = (
        isotropic("M", 1e7, 0.3, 1000.0)
        + "*SOLID SECTION, ELSET=RING, MATERIAL=M\n"
        + "*HUB, NSET=ALL, MASS=0.0, LOAD=300.0, OMEGA=2.0, VX=0.4, VY=0.0, RAMP=0.05\n"
        + f"*GROUND, Z=0.0, MU=0.3, PENALTY={PENALTY:.17g}\n*CONTACT, NSET=TREAD\n"
        + soil_card(0.15)
        + "*CONTROL, SETTLE_TIME=0.1, DRIVE_TIME=0.2, DAMPING=100.0, CONTACT_FACTOR=2, EQUILIBRIUM_CHECK=NO\n"
        + "*OUTPUT, HISTORY_DT=0.01\n"
    )
    runs = [case(rigid_ring(0.15), body, name=f"r{k}") for k in range(2)]
    for name in ("history.csv", "history_extra.csv", "soil.csv"):
        assert (runs[0].outdir / name).read_bytes() == (runs[1].outdir / name).read_bytes(), name
    a, b = (json.loads((r.outdir / "summary.json").read_text()) for r in runs)
    for s in (a, b):
        s.pop("wall_time_s")
        s.pop("profile")
    assert a == b
