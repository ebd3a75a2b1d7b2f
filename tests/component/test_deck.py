"""Decks: material axes mapping, time compression, step placement, deck text."""

import math

import numpy as np
import pytest

from lunarwheel.component.deck import deck_text, obstacle_position, scenario_motion, solver_material_constants
from lunarwheel.component.design_space import compliance_matrix, to_physical
from lunarwheel.component.settings import component_settings


def _solver_compliance(constants):
    """Compliance from the solver's 1,2,3 constants (solver/DECK.md convention)."""
    e1, e2, e3, g12, g23, g31, n12, n23, n31, _ = constants
    return compliance_matrix(
        {
            "E_xx": e1,
            "E_yy": e2,
            "E_zz": e3,
            "G_xy": g12,
            "G_yz": g23,
            "G_zx": g31,
            "nu_xy": n12,
            "nu_yz": n23,
            "nu_zx": n31,
        }
    )


def test_cylindrical_axes_are_the_design_axes_at_the_contact_patch():
    settings = component_settings({})
    material = to_physical(np.array([0.3, 0.1, 0.7, 0.4, 0.5, 0.6, 0.2, 0.55, 0.45, 0.6]), settings["design_space"], 1)
    constants = solver_material_constants(material, 7804.0, "cylindrical")
    assert constants[-1] == pytest.approx(material["rho_rel"] * 7804.0)
    # At the bottom of the wheel: radial (1) = z, circumferential (2) = x, axial (3) = y.
    # The solver's compliance must be the design's compliance in the order (z, x, y).
    design = compliance_matrix(material)
    normal = [2, 0, 1]  # zz, xx, yy
    shear = [5, 3, 4]  # (zx), (xy), (yz) as the pairs (1,2), (2,3), (3,1)
    order = normal + shear
    np.testing.assert_allclose(_solver_compliance(constants), design[np.ix_(order, order)], rtol=1e-14)
    cartesian = solver_material_constants(material, 7804.0, "cartesian")
    np.testing.assert_allclose(_solver_compliance(cartesian), design, rtol=1e-14)


def test_time_compression_keeps_path_and_slip():
    """Compression K: K times the speeds over 1/K of the real drive and ramp times, so the
    hub covers the same path (real speed x real drive time) at the same slip (omega / v),
    and the objectives start at the same point of it ((ramp + startup) / K)."""
    scenario = {"vx": 0.1, "vy": 0.0, "omega": 0.29}
    for k in (1.0, 2.0, 10.0):
        policy = {"compression": k, "drive_time": 0.5, "ramp": 0.1, "startup": 0.15}
        motion = scenario_motion(scenario, policy)
        assert motion["vx"] * motion["drive_time"] == pytest.approx(0.1 * 0.5)
        assert motion["omega"] / motion["vx"] == pytest.approx(2.9)
        assert motion["vx"] * motion["ramp"] == pytest.approx(0.1 * 0.1)
        assert motion["objective_start"] * k == pytest.approx(0.25)


def test_each_scenario_deck_follows_its_own_policy():
    """The quasi-static policy is per scenario: a change of the manoeuvre's leaves the
    obstacle deck byte for byte, and each deck carries its own settling, drive, damping,
    mass-scaling step and start of the measured part."""
    base = component_settings({})
    changed = component_settings({"quasi_static": {"maneuver": {"dt": 0.0, "settle_time": 0.1, "drive_damping": 75.0}}})
    physical = to_physical(np.full(10, 0.5), base["design_space"], 1)
    info = {"geometry": {"D_w": 0.61, "ground_gap": 0.0005}, "sha256": "ab" * 32}
    assert deck_text(base, physical, "obstacle", "m.inp", info) == deck_text(
        changed, physical, "obstacle", "m.inp", info
    )
    for settings in (base, changed):
        for name in ("maneuver", "obstacle"):
            policy = settings["quasi_static"][name]
            deck = deck_text(settings, physical, name, "m.inp", info)
            control = next(line for line in deck.splitlines() if line.startswith("*CONTROL"))
            output = next(line for line in deck.splitlines() if line.startswith("*OUTPUT"))
            k = policy["compression"]
            assert f"SETTLE_TIME={policy['settle_time']!r}" in control
            assert f"DRIVE_TIME={policy['drive_time'] / k!r}" in control
            assert f"DRIVE_DAMPING={policy['drive_damping']!r}" in control
            assert ("DT=" in control.replace("SETTLE_TIME", "").replace("DRIVE_TIME", "")) == (policy["dt"] > 0)
            assert f"OBJECTIVE_START={(policy['ramp'] + policy['startup']) / k!r}" in output


def test_step_front_face_clears_the_tread():
    geometry = {"D_w": 0.61, "ground_gap": 0.0}
    x0 = obstacle_position(geometry, 0.03, 0.01)
    # The undeformed tread crosses z = h at x = sqrt(R^2 - (R - h)^2).
    assert x0 == pytest.approx(math.sqrt(0.305**2 - 0.275**2) + 0.01)


def test_deck_text_has_every_block():
    settings = component_settings({"tread_band": {"enabled": True}})
    physical = to_physical(np.full(10, 0.5), settings["design_space"], 1)
    info = {"geometry": {"D_w": 0.61, "ground_gap": 0.0005}, "sha256": "ab" * 32}
    deck = deck_text(settings, physical, "obstacle", "../../mesh/mesh.inp", info, strain_interval=0.01)
    keywords = [line.split(",")[0] for line in deck.splitlines() if line.startswith("*") and not line.startswith("**")]
    assert keywords == [
        "*INCLUDE",
        "*MATERIAL",
        "*SOLID SECTION",
        "*MATERIAL",
        "*SHELL SECTION",
        "*HUB",
        "*GROUND",
        "*OBSTACLE",
        "*CONTACT",
        "*CONTROL",
        "*OUTPUT",
    ]
    assert "STRAINS=YES" in deck and "AXES=CYLINDRICAL" in deck and info["sha256"] in deck
    assert "HEIGHT=0.03, RADIUS=0.005" in deck  # the Table 6-1 step, its edge rounded
    maneuver = deck_text(settings, physical, "maneuver", "../../mesh/mesh.inp", info)
    k = settings["quasi_static"]["maneuver"]["compression"]
    assert "*OBSTACLE" not in maneuver and f"VY={0.3 * k!r}" in maneuver and "STRAINS" not in maneuver
    # the contact springs' count in the stable step: doubled where a node can touch two surfaces
    assert "CONTACT_FACTOR=8.0" in deck and "CONTACT_FACTOR=4.0" in maneuver
    wider = component_settings({"simulation": {"contact_factor": 24.0}})
    assert "CONTACT_FACTOR=24.0" in deck_text(wider, physical, "maneuver", "../../mesh/mesh.inp", info)
    # a band on nodes of its own is tied to the core's outer faces
    tied = component_settings({"tread_band": {"enabled": True, "tied_axial": 8}})
    assert "*TIE, NSET=BAND_NODES, ELSET=CORE" in deck_text(tied, physical, "maneuver", "m.inp", info)
    assert "*TIE" not in deck


def test_graded_deck_has_one_material_per_layer():
    settings = component_settings({"layers": 6, "mesh": {"radial": 6}})
    x = np.linspace(0.05, 0.95, 60)
    physical = to_physical(x, settings["design_space"], 6)
    info = {"geometry": {"D_w": 0.61, "ground_gap": 0.0005}, "sha256": "cd" * 32}
    deck = deck_text(settings, physical, "maneuver", "../../mesh/mesh.inp", info)
    for layer in range(1, 7):
        assert f"*MATERIAL, NAME=CORE_L{layer}, TYPE=ORTHOTROPIC" in deck
        assert f"*SOLID SECTION, ELSET=CORE_L{layer}, MATERIAL=CORE_L{layer}" in deck
    lines = deck.splitlines()
    density_l6 = float(lines[lines.index("*MATERIAL, NAME=CORE_L6, TYPE=ORTHOTROPIC") + 1].split(",")[-1])
    assert density_l6 == pytest.approx(physical["rho_rel_L6"] * settings["base_density"])
