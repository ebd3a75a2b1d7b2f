"""Quarter-car ride comfort and road holding of the compliant wheel, thesis eqs 4.32-4.41.

The wheel of mass ``m_w`` (kg) carries its quarter of the rover on a spring ``K_D`` (N/m)
and a damper ``C_D`` (N s/m); eq 4.32, ``m Z'' + C Z' + K (Z - zeta) = 0``, puts the damper
between the mass and the inertial frame (the printed model, kept: with the damper acting on
the relative velocity instead, the acceleration variance is infinite for an N_S = 2 road).

Road: a stationary random profile with spatial PSD ``G_0 Omega^-N_S`` (Omega in rad/m),
crossed at speed v. Closed forms:

* ride comfort ``sigma_1^2 = G_0 v K^2 / (2 m C)`` (derived here; eq 4.40 prints
  ``G_0 K/(2 m C)``, which drops v and a power of K);
* road holding ``sigma_2^2 = G_0 v K (C^2 + m K) / (2 C)`` for the tyre force
  ``F_z = K (Z - zeta)`` (eq 4.41 prints ``G_0 (C^2 + 3mK - 2mK)/(C K)``, whose K sits in
  the denominator: it would make a stiffer wheel hold the road better, against the
  thesis's own Appendix A finding (i)).

Both follow from eq 4.39, which is correct, and are checked against numerical integration
of eq 4.37 in the tests. For N_S = 2 the temporal PSD is ``G_0 v / omega^2``; eq 4.35 prints
``G_0 / (v^(N_S-1) omega^N_S)``, which puts the speed in the denominator (converting a
spatial PSD to a temporal one multiplies by ``v^(N_S-1)``).
"""

from __future__ import annotations

import numpy as np
from scipy import integrate

__all__ = [
    "transfer_acceleration",
    "transfer_tyre_force",
    "road_psd_temporal",
    "road_psd_printed",
    "second_order_integral",
    "ride_comfort_variance",
    "road_holding_variance",
    "ride_comfort_variance_printed",
    "road_holding_variance_printed",
    "variance_numerical",
]


def transfer_acceleration(omega, m_w, C_D, K_D):
    """H_1 = Z''/zeta (1/s^2) of eq 4.32, eq 4.33: ``-omega^2 K / (-m omega^2 + j omega C + K)``."""
    jw = 1j * omega
    return -(omega**2) * K_D / (m_w * jw**2 + C_D * jw + K_D)


def transfer_tyre_force(omega, m_w, C_D, K_D):
    """H_2 = F_z/zeta (N/m) of eq 4.32 with ``F_z = K (Z - zeta)``, cf. eq 4.34.

    ``H_2 = K (m omega^2 - j omega C)/(-m omega^2 + j omega C + K)``; eq 4.34 as printed has
    lost the damping coefficient in the numerator (``j omega K`` for ``j omega C K``).
    """
    jw = 1j * omega
    return K_D * (m_w * omega**2 - jw * C_D) / (m_w * jw**2 + C_D * jw + K_D)


def road_psd_temporal(omega, G_0, v, N_S=2.0):
    """Temporal PSD of the road elevation (m^2 s/rad): ``G_0 v^(N_S-1) / omega^N_S``."""
    return G_0 * v ** (N_S - 1.0) / np.abs(omega) ** N_S


def road_psd_printed(omega, G_0, v, N_S=2.0):
    """Road PSD as printed, eq 4.35: ``G_0 / (v^(N_S-1) omega^N_S)``."""
    return G_0 / (v ** (N_S - 1.0) * np.abs(omega) ** N_S)


def second_order_integral(B_1, B_0, A_2, A_1, A_0):
    """Closed form of ``int_-inf^inf |(j w B_1 + B_0)/(-w^2 A_2 + j w A_1 + A_0)|^2 dw``, eq 4.39.

    ``pi (B_0^2 A_2/A_0 + B_1^2) / (A_1 A_2)``, for a stable denominator (all A > 0).
    """
    return np.pi * (B_0**2 * A_2 / A_0 + B_1**2) / (A_1 * A_2)


def ride_comfort_variance(G_0, v, m_w, C_D, K_D):
    """Variance of the vertical acceleration sigma_1^2 (m^2/s^4) for an N_S = 2 road, z_6.

    From eq 4.37 with eq 4.33 and the temporal PSD ``G_0 v/omega^2``:
    ``|H_1|^2 S = G_0 v |j omega K/(...)|^2``, i.e. eq 4.39 with ``B_1 = K, B_0 = 0``, so
    ``sigma_1^2 = (1/2 pi) G_0 v pi K^2/(C m) = G_0 v K^2/(2 m C)``.
    """
    return G_0 * v * second_order_integral(K_D, 0.0, m_w, C_D, K_D) / (2.0 * np.pi)


def road_holding_variance(G_0, v, m_w, C_D, K_D):
    """Variance of the dynamic tyre force sigma_2^2 (N^2) for an N_S = 2 road, z_7.

    ``|H_2|^2 S = G_0 v K^2 |j omega m + C|^2/|...|^2`` (the ``omega^2`` of the PSD cancels
    one of the numerator), eq 4.39 with ``B_1 = m, B_0 = C``:
    ``sigma_2^2 = G_0 v K^2 (C^2 m/K + m^2)/(2 C m) = G_0 v K (C^2 + m K)/(2 C)``.
    """
    return G_0 * v * K_D**2 * second_order_integral(m_w, C_D, m_w, C_D, K_D) / (2.0 * np.pi)


def ride_comfort_variance_printed(G_0, m_w, C_D, K_D):
    """Ride comfort as printed, eq 4.40: ``G_0 K_D/(2 m_w C_D)``."""
    return G_0 * K_D / (2.0 * m_w * C_D)


def road_holding_variance_printed(G_0, m_w, C_D, K_D):
    """Road holding as printed, eq 4.41: ``G_0 (C^2 + 3 m K - 2 m K)/(C K)``."""
    return G_0 * (C_D**2 + 3.0 * m_w * K_D - 2.0 * m_w * K_D) / (C_D * K_D)


def variance_numerical(transfer, G_0, v, m_w, C_D, K_D, N_S=2.0):
    """sigma^2 by quadrature of eq 4.37 with the temporal road PSD (independent check).

    ``(1/2 pi) int |H|^2 S d omega`` over (-inf, inf), integrated as twice the half line,
    split at the natural frequency so that the resonance peak is resolved.
    """
    omega_n = np.sqrt(K_D / m_w)

    def integrand(w):
        return np.abs(transfer(w, m_w, C_D, K_D)) ** 2 * road_psd_temporal(w, G_0, v, N_S)

    total = 0.0
    for a, b in [(0.0, omega_n), (omega_n, 10 * omega_n), (10 * omega_n, np.inf)]:
        value, _ = integrate.quad(integrand, a, b, limit=400, epsabs=0.0, epsrel=1e-10)
        total += value
    return 2.0 * total / (2.0 * np.pi)
