"""The coupling equations q_k (eqs 6.6-6.8) and the errors of Tables 6-10 and 6-11, by hand.

Thesis inputs (section 6.3.2): W_w = 490.5 N, K_V = 2.09 kN/m, D_w = 0.61 m, b_w = 0.254 m.
The deflection is delta = W_w / K_V = 0.23469 m, so eq 6.8 gives
2 sqrt(0.61 x 0.23469 - 0.23469^2) x 0.254 = 2 x 0.29680 x 0.254 = 0.15078 m^2, the
thesis's 0.151 m^2 (its printed K_V / W_w is a slip: 4.26 1/m is not a length).
"""

import math

import pytest

from lunarwheel.system.pseudo_model import contact_patch_area
from lunarwheel.verification.coupling import component_errors, equivalent_stiffness, system_errors, system_loads

THESIS = {"W_w": 490.5, "K_V": 2090.0, "D_w": 0.61, "b_w": 0.254}


def _targets(K_L=1.0e5, K_T=2.0e4, R_L=500.0, T_w=2.0):
    area = contact_patch_area(THESIS["D_w"], THESIS["b_w"], THESIS["W_w"], THESIS["K_V"])
    return {
        **THESIS,
        "K_L": K_L,
        "K_T": K_T,
        "y_targets": {"lateral_deflection": R_L / K_L, "contact_area": area, "torsional_deflection": T_w / K_T},
    }


def test_eq_6_8_gives_the_thesis_area_by_hand():
    delta = 490.5 / 2090.0
    hand = 2 * math.sqrt(0.61 * delta - delta**2) * 0.254
    assert hand == pytest.approx(0.15078, abs=5e-5)
    assert round(hand, 3) == 0.151
    assert contact_patch_area(0.61, 0.254, 490.5, 2090.0) == pytest.approx(hand, rel=1e-12)


def test_equivalent_stiffness_inverts_q1_to_q3():
    targets = _targets()
    loads = system_loads(targets)
    assert loads == pytest.approx({"R_L": 500.0, "T_w": 2.0})
    # a wheel that meets every target shows the system's own stiffnesses
    meets = {
        "max_lateral_deflection": targets["y_targets"]["lateral_deflection"],
        "rms_contact_area": targets["y_targets"]["contact_area"],
        "max_torsional_deflection": targets["y_targets"]["torsional_deflection"],
    }
    stiff = equivalent_stiffness(meets, targets)
    assert stiff == pytest.approx({"K_L": 1.0e5, "K_V": 2090.0, "K_T": 2.0e4}, rel=1e-9)
    # twice the deflection: half the stiffness; an area of 0.05 m^2 by hand
    half = equivalent_stiffness(
        {"max_lateral_deflection": 0.01, "rms_contact_area": 0.05, "max_torsional_deflection": 2e-4}, targets
    )
    chord = 0.05 / 0.254
    delta = (0.61 - math.sqrt(0.61**2 - chord**2)) / 2
    assert half == pytest.approx({"K_L": 5.0e4, "K_V": 490.5 / delta, "K_T": 1.0e4}, rel=1e-12)


def test_equivalent_stiffness_of_an_impossible_area_is_nan():
    stiff = equivalent_stiffness({"rms_contact_area": 0.61 * 0.254 * 1.01}, _targets())
    assert math.isnan(stiff["K_V"]) and math.isnan(stiff["K_L"]) and math.isnan(stiff["K_T"])


def test_component_and_system_errors_by_hand():
    targets = _targets()
    lattice = {"max_lateral_deflection": 0.006, "rms_contact_area": 0.03, "max_torsional_deflection": 0.2}
    homogeneous = {"max_lateral_deflection": 0.004, "rms_contact_area": 0.04, "max_torsional_deflection": 0.1}
    e = component_errors(lattice, homogeneous)
    assert e == pytest.approx({"e_y1": 0.5, "e_y2": -0.25, "e_y3": 1.0})
    s = system_errors(lattice, targets)
    assert s["sys_y1"] == pytest.approx(0.005) and s["e_sys_y1"] == pytest.approx(0.2)
    assert s["e_sys_y2"] == pytest.approx(0.03 / targets["y_targets"]["contact_area"] - 1)
    assert s["sys_y3"] == pytest.approx(1e-4) and s["e_sys_y3"] == pytest.approx(1999.0)
    # a scenario's row holds only its own objectives: the others' errors are NaN
    only = component_errors({"max_lateral_deflection": 0.006}, homogeneous)
    assert only["e_y1"] == pytest.approx(0.5) and math.isnan(only["e_y2"]) and math.isnan(only["e_y3"])
