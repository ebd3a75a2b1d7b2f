"""Terramechanics eqs 4.8-4.22 against hand calculations, integrals and limit cases."""

import numpy as np
import pytest
from scipy import integrate

from lunarwheel.system import terramechanics as tm

K_C, K_PHI, C, PHI = 1400.0, 820000.0, 170.0, np.radians(37.0)


def test_sinkage_linear_soil_hand_calculation():
    """n = 1: z0 = p/(k_c/L + k_phi); f_1 wheel: p = 81.5/0.05032 Pa, L = 0.1981 m."""
    L, A, W = 0.1981, 0.1981 * 0.254, 81.5
    expected = (W / A) / (K_C / L + K_PHI)
    assert tm.sinkage(W, A, L, K_C, K_PHI, 1.0) == pytest.approx(expected, rel=1e-14)
    assert expected == pytest.approx(1.96e-3, rel=5e-3)


def test_sinkage_pressure_balance_for_any_exponent():
    """Bekker: the pressure (k_c/L + k_phi) z0^n at the computed sinkage equals W/A."""
    for n in (0.5, 1.0, 1.3):
        z0 = tm.sinkage(100.0, 0.05, 0.2, K_C, K_PHI, n)
        assert (K_C / 0.2 + K_PHI) * z0**n == pytest.approx(100.0 / 0.05, rel=1e-12)


def test_compaction_resistance_is_the_work_of_the_rut():
    """R_c = b int_0^z0 p(z) dz with Bekker's p(z) = (k_c/L + k_phi) z^n."""
    b, L, z0, n = 0.254, 0.2, 0.003, 1.2
    work, _ = integrate.quad(lambda z: b * (K_C / L + K_PHI) * z**n, 0.0, z0)
    assert tm.compaction_resistance(b, K_C, L, K_PHI, z0, n) == pytest.approx(work, rel=1e-10)


def test_bulldozing_moduli_and_geometry_hand_values():
    assert tm.bulldozing_k_gamma(25.0, PHI) == pytest.approx((50 / np.tan(PHI) + 1) * np.cos(PHI) ** 2)
    assert tm.bulldozing_k_gamma(25.0, PHI) == pytest.approx(42.96, rel=1e-3)
    assert tm.bulldozing_k_c(1.5, PHI) == pytest.approx(0.4760, rel=1e-3)
    assert tm.rupture_distance(0.01, PHI) == pytest.approx(0.01 * np.tan(np.radians(26.5)) ** 2)
    assert tm.approach_angle(0.0, 0.6) == 0.0
    assert tm.approach_angle(0.3, 0.6) == pytest.approx(np.pi / 2)  # sunk to the axle


def test_bulldozing_vanishes_without_sinkage_and_grows_with_it():
    """For z0 -> 0, alpha ~ 2 sqrt(z0/D), so the cohesive wedge term ~ z0/alpha ~ sqrt(z0)."""
    args = (C, PHI, 1680 * 1.63, 0.476, 42.96)
    small = [tm.bulldozing_resistance(0.254, z, 0.61, *args) for z in (1e-12, 4e-12)]
    assert small[1] / small[0] == pytest.approx(2.0, rel=1e-4)
    assert small[0] < 1e-5
    values = [tm.bulldozing_resistance(0.254, z, 0.61, *args) for z in (1e-3, 2e-3, 4e-3)]
    assert values[0] < values[1] < values[2]


def test_printed_thrust_is_negative_and_the_corrected_forms_are_not():
    A, W, L, s, k = 0.05, 81.5, 0.2, 0.2, 0.02
    assert tm.thrust_janosi_printed(A, C, W, PHI, s, L, k) < 0
    simple = tm.thrust_janosi_simple(A, C, W, PHI, s, L, k)
    integrated = tm.thrust_janosi_integrated(A, C, W, PHI, s, L, k)
    assert A * C < integrated < simple < A * C + W * np.tan(PHI)


def test_integrated_thrust_is_the_patch_average_of_the_shear_curve():
    """Shear displacement s x at distance x behind the front: H = Ac + W tan(phi) mean(1 - e^{-sx/k})."""
    A, W, L, s, k = 0.05, 81.5, 0.2, 0.2, 0.02
    mean, _ = integrate.quad(lambda x: 1 - np.exp(-s * x / k), 0.0, L)
    expected = A * C + W * np.tan(PHI) * mean / L
    assert tm.thrust_janosi_integrated(A, C, W, PHI, s, L, k) == pytest.approx(expected, rel=1e-10)


def test_integrated_thrust_limits():
    A, W, L = 0.05, 81.5, 0.2
    assert tm.thrust_janosi_integrated(A, C, W, PHI, 1e-9, L, 0.02) == pytest.approx(A * C, rel=1e-6)
    big = tm.thrust_janosi_integrated(A, C, W, PHI, 0.9, L, 1e-6)
    assert big == pytest.approx(tm.thrust_janosi_simple(A, C, W, PHI, 0.9, L, 1e-6), rel=1e-4)


def test_slope_and_coefficients():
    assert tm.slope_resistance(326.0, np.radians(30)) == pytest.approx(163.0)
    assert tm.drawbar_pull_coefficient(50.0, 10.0, 80.0) == pytest.approx(0.5)
    assert tm.rolling_resistance_coefficient(4.0, 80.0) == pytest.approx(0.05)
    assert tm.drive_torque(10.0, 0.6) == pytest.approx(3.0)


def test_deflection_loss_and_efficiency_hand_calculation():
    """E_v = R delta omega (eq 4.21 with T_w = R D/2); eta_d = 1 - s - 2 delta/D without E_T."""
    R, D, delta, omega, s = 10.0, 0.6, 0.03, 2.0, 0.2
    T = tm.drive_torque(R, D)
    E_v = tm.vertical_energy_loss(T, R, D, delta, omega)
    assert E_v == pytest.approx(R * delta * omega)
    assert tm.tractive_efficiency_printed(T, s, omega, E_v, 0.0) == pytest.approx(1 - s - 2 * delta / D)
    assert tm.torsional_energy_loss(10.0, 0.6, 0.0, 1e4) == pytest.approx(9.0 / 2e4)


def test_rolling_radius_factor_is_output_over_input_power():
    """Wheel on its deflected radius with slip: omega = v/((1-s) r_e); P_in = R D/2 omega."""
    R, v, D, delta, s = 12.0, 0.6, 0.61, 0.04, 0.2
    omega = v / ((1 - s) * (D / 2 - delta))
    assert tm.rolling_radius_factor(s, D, delta) == pytest.approx(R * v / (R * D / 2 * omega), rel=1e-14)


def test_wheel_on_soil_reproduces_table_4_7_level_power_inputs(params):
    """f_1 wheel: 4 (R_c + R_b) 0.6 m/s = 2.75 W, Table 4-7 prints 2.8 W."""
    w = tm.wheel_on_soil(0.61, 0.254, 4930.0, 81.5, params["soil"], 0.2)
    assert w["R_c"] == pytest.approx(0.403, rel=5e-3)
    assert 4 * w["R_w"] * 0.6 == pytest.approx(2.8, rel=0.03)
