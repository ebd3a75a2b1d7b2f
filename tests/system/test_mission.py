"""Mission models eqs 4.42-4.51 against hand calculations and the tables' own sums."""

import numpy as np
import pytest

from lunarwheel.system import mission, terramechanics
from lunarwheel.system.readings import EDITS, get_reading

F1 = dict(D_w=0.61, b_w=0.254, D_h=0.3, K_V=4930.0, K_T=1e5, K_L=1e5)
REC, PRI = get_reading("reconstructed"), get_reading("printed")


def test_level_power_is_eq_4_43(params):
    w = terramechanics.wheel_on_soil(0.61, 0.254, 4930.0, 81.5, params["soil"], 0.2)
    for reading in (REC, PRI):
        m = mission.prospecting(F1, params, reading)
        assert m["P_level"] == pytest.approx(4 * w["R_w"] * 0.6, rel=1e-12)


def test_slope_power_hand_calculation(params):
    """Printed: (4 R_w + W sin theta) v; reconstructed: divided by (1-s)(1 - 2 delta/D) - loss."""
    w = terramechanics.wheel_on_soil(0.61, 0.254, 4930.0, 81.5, params["soil"], 0.2)
    force = 4 * w["R_w"] + 326.0 * np.sin(np.radians(20))
    printed = mission.prospecting(F1, params, PRI)["P_slopes"][-1]
    assert printed == pytest.approx(force * 0.6, rel=1e-12)
    eta = (1 - 0.2) * (1 - 2 * w["delta"] / 0.61)
    rec = mission.prospecting(F1, params, REC)["P_slopes"][-1]
    assert rec == pytest.approx(force * 0.6 / eta, rel=1e-4)  # E_T/(T_w omega) ~ 2e-5 here
    assert rec > force * 0.6 / eta  # the torsional loss only adds


def test_prospecting_sums(params):
    rec = mission.prospecting(F1, params, REC)
    assert rec["P_total"] == pytest.approx(rec["P_level"] + rec["P_turn"] + rec["P_slopes"].sum())
    assert rec["P_climb"] == pytest.approx(rec["P_slopes"].mean())
    pr = mission.prospecting(F1, params, PRI)
    L = params["prospecting"]["L_slopes"]
    assert pr["P_climb"] == pytest.approx(np.sum(L * pr["P_slopes"]) / L.sum())
    assert pr["P_total"] == pytest.approx(pr["P_level"] + pr["P_turn"] + pr["P_climb"])
    E = (2700 * pr["P_level"] + 750 * pr["P_turn"] + np.sum(L * pr["P_slopes"])) / 0.6
    assert pr["E_total"] == pytest.approx(E)


def test_turning_power_printed_is_moment_times_yaw_rate(params):
    m = mission.prospecting(F1, params, PRI)
    assert m["P_turn"] == pytest.approx(0.55 * 326.0 * 1.0 * 0.0339)


def test_hub_limits(params):
    """Reconstructed binds at W_rover/((D_w - D_h)/2): 2.103 kN/m for D_w = 0.61 m."""
    at = dict(F1, K_V=326.0 / 0.155)
    assert mission.hub_constraint(at, params, REC) == pytest.approx(0.0, abs=1e-12)
    assert mission.hub_constraint(dict(at, K_V=1000.0), params, PRI) < 0  # printed: never binds


def test_climb_limit_binds_near_the_thesis_stiffness(params):
    """Reconstructed: H/W_w = 0.53 at K_V ~ 4.95 kN/m for the 0.61 x 0.254 m wheel."""
    assert mission.climb_constraint(dict(F1, K_V=4900.0), params, REC) < 0
    assert mission.climb_constraint(dict(F1, K_V=5000.0), params, REC) > 0


def test_berm_trip_bookkeeping(params):
    d = dict(F1, K_V=2106.0)
    m = mission.berm(d, params, REC)
    assert m["payload"] * m["trips"] == pytest.approx(params["berm"]["mass"])
    assert m["L_ex"] == pytest.approx(m["payload"] / (1680 * 1.5 * 0.08))
    assert m["L_total"] == pytest.approx(m["trips"] * (100.0 + m["L_ex"]))
    assert m["t_total"] == pytest.approx(m["trips"] * (100 / 0.6 + m["L_ex"] / 0.1))
    assert m["P_total"] == pytest.approx(m["P_empty"] + m["P_full"] + m["P_ex"])
    R_ex, w_ex = mission.excavation_forces(params, REC)
    w = terramechanics.wheel_on_soil(0.61, 0.254, 2106.0, (326 + w_ex) / 4, params["soil"], 0.2)
    assert m["payload"] * 1.63 == pytest.approx(4 * (w["H"] - w["R_w"]) - R_ex, rel=1e-10)
    assert R_ex == pytest.approx(183.53, rel=1e-3)


def test_every_reading_lists_its_edits():
    assert set(EDITS) == {"printed", "reconstructed"}
    assert all(len(v) >= 4 for v in EDITS.values())
    with pytest.raises(ValueError, match="system.reading"):
        get_reading("literal")
