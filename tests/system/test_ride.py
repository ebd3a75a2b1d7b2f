"""Quarter-car closed forms eqs 4.38-4.41 against numerical integration of eq 4.37."""

import numpy as np
import pytest
from scipy import integrate

from lunarwheel.system import ride

M, C_D, K_D, G0, V = 50.0, 1000.0, 5000.0, 7e-5, 5 / 3.6


def test_second_order_integral_eq_4_39_against_quadrature():
    """Eq 4.39 is correct: compare with quad for arbitrary stable coefficients."""
    rng = np.random.default_rng(3)
    for _ in range(5):
        B1, B0, A2, A1, A0 = rng.uniform(0.2, 3.0, 5)

        def f(w):
            return abs((1j * w * B1 + B0) / (-(w**2) * A2 + 1j * w * A1 + A0)) ** 2

        value, _ = integrate.quad(f, -np.inf, np.inf, limit=400, epsrel=1e-11)
        assert ride.second_order_integral(B1, B0, A2, A1, A0) == pytest.approx(value, rel=1e-7)


def test_transfer_functions_solve_eq_4_32():
    """Z = K zeta/(-m w^2 + j w C + K) solves eq 4.32; H_1 = -w^2 Z/zeta, H_2 = K (Z/zeta - 1)."""
    w = np.array([0.3, 2.0, 10.0, 40.0])
    Z = K_D / (-M * w**2 + 1j * w * C_D + K_D)
    residual = M * (1j * w) ** 2 * Z + C_D * 1j * w * Z + K_D * (Z - 1.0)
    assert np.allclose(residual, 0.0, atol=1e-9)
    assert np.allclose(ride.transfer_acceleration(w, M, C_D, K_D), -(w**2) * Z)
    assert np.allclose(ride.transfer_tyre_force(w, M, C_D, K_D), K_D * (Z - 1.0))


@pytest.mark.parametrize("m, c, k", [(50.0, 1000.0, 5000.0), (50.0, 500.0, 20000.0), (30.0, 2000.0, 1000.0)])
def test_derived_closed_forms_match_numerical_psd_integration(m, c, k):
    num1 = ride.variance_numerical(ride.transfer_acceleration, G0, V, m, c, k)
    num2 = ride.variance_numerical(ride.transfer_tyre_force, G0, V, m, c, k)
    assert ride.ride_comfort_variance(G0, V, m, c, k) == pytest.approx(num1, rel=1e-6)
    assert ride.road_holding_variance(G0, V, m, c, k) == pytest.approx(num2, rel=1e-6)
    assert ride.ride_comfort_variance(G0, V, m, c, k) == pytest.approx(G0 * V * k**2 / (2 * m * c))
    assert ride.road_holding_variance(G0, V, m, c, k) == pytest.approx(G0 * V * k * (c**2 + m * k) / (2 * c))


def test_printed_closed_forms_are_not_the_variance():
    """Eqs 4.40/4.41 as printed differ from the integral (not just by a constant factor)."""
    ratios1, ratios2 = [], []
    for k in (1000.0, 5000.0, 20000.0):
        num1 = ride.variance_numerical(ride.transfer_acceleration, G0, V, M, C_D, k)
        num2 = ride.variance_numerical(ride.transfer_tyre_force, G0, V, M, C_D, k)
        ratios1.append(ride.ride_comfort_variance_printed(G0, M, C_D, k) / num1)
        ratios2.append(ride.road_holding_variance_printed(G0, M, C_D, k) / num2)
    assert np.ptp(np.log(ratios1)) > 1.0  # printed z6 misses a power of K_D
    assert np.ptp(np.log(ratios2)) > 1.0  # printed z7 has K_D in the denominator


def test_printed_psd_puts_speed_in_the_denominator():
    assert ride.road_psd_temporal(2.0, G0, 2.0) / ride.road_psd_printed(2.0, G0, 2.0) == pytest.approx(4.0)
