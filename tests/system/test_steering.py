"""Skid-steer model eqs 4.23-4.31 against hand calculations."""

import pytest

from lunarwheel.system import steering as st


def test_moment_equal_shares_hand_value():
    """mu W L/2 = 0.55 * 326 * 1 = 179.3 N m, and per-wheel sum gives the same."""
    assert st.steering_moment(0.55, 326.0, 2.0) == pytest.approx(179.3)
    assert st.steering_moment(0.55, 326.0, 2.0, c=[0.25] * 4) == pytest.approx(179.3)
    assert st.steering_moment(0.55, 326.0, 2.0, c=[0.4, 0.1, 0.4, 0.1]) == pytest.approx(179.3)


def test_moment_rejects_shares_that_do_not_sum_to_one():
    with pytest.raises(ValueError, match="eq 4.25"):
        st.steering_moment(0.55, 326.0, 2.0, c=[0.3, 0.3, 0.3, 0.3])


def test_resistances_and_coefficient():
    assert st.lateral_resistance(0.55, 0.25, 326.0) == pytest.approx(44.825)
    assert st.forward_resistance(0.02, 0.25, 326.0) == pytest.approx(1.63)
    R_st = st.steering_resistance(0.55, 0.25, 326.0, 2.0, 1.0, 4)
    assert R_st == pytest.approx(0.55 * 81.5 * 1.0 / 2.0)
    assert st.steering_resistance_coefficient(0.01, R_st, 81.5) == pytest.approx(0.01 + 0.275)
    assert st.track_force_difference(179.3, 1.0) == pytest.approx(358.6)


def test_lateral_loss_and_efficiency_limits():
    assert st.lateral_energy_loss(100.0, 1e4) == pytest.approx(0.5)
    # Without losses the turning efficiency is 1 - s (eq 4.30)
    assert st.steering_efficiency_printed(5.0, 0.2, 2.0, 0.0, 0.0, 0.0) == pytest.approx(0.8)
