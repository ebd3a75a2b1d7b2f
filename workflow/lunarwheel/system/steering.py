"""Skid-steer turning of an N-wheel rover, thesis eqs 4.23-4.31.

Units: N, m, rad; ``W_rover`` is the rover *weight* (N), ``c_i`` the share of it on wheel i.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "forward_resistance",
    "lateral_resistance",
    "steering_moment",
    "track_force_difference",
    "steering_resistance",
    "steering_resistance_coefficient",
    "lateral_energy_loss",
    "steering_efficiency_printed",
]


def forward_resistance(C_r, c_i, W_rover):
    """Compaction plus bulldozing resistance of wheel i (N), eq 4.24: ``C_r c_i W_rover``."""
    return C_r * c_i * W_rover


def lateral_resistance(mu_s, c_i, W_rover):
    """Lateral sliding resistance of wheel i (N), eq 4.27: ``mu_s c_i W_rover``."""
    return mu_s * c_i * W_rover


def steering_moment(mu_s, W_rover, L_rover, c=None):
    """Moment of steering resistance M_st (N m) about the centre of gravity, eq 4.26.

    ``M_st = sum_i R_L,i L_rover/2``; with the shares ``c`` summing to 1 (eq 4.25) this is
    ``mu_s W_rover L_rover/2``.

    Parameters
    ----------
    c : sequence of float, optional
        Load shares c_i of the wheels (eq 4.25); default: all of the weight counted once.
    """
    if c is None:
        return mu_s * W_rover * L_rover / 2.0
    c = np.asarray(c, dtype=float)
    if not np.isclose(c.sum(), 1.0):
        raise ValueError(f"steering_moment: load shares must sum to 1 (eq 4.25); got {c.sum()}")
    return float(np.sum(lateral_resistance(mu_s, c, W_rover) * L_rover / 2.0))


def track_force_difference(M_st, B_rover):
    """Difference of the outer and inner track thrusts F_R - F_L (N), eq 4.26: ``2 M_st/B``."""
    return 2.0 * M_st / B_rover


def steering_resistance(mu_s, c_i, W_rover, L_rover, B_rover, N):
    """Additional forward resistance of wheel i caused by the steering moment (N), eq 4.28.

    ``R_st,i = mu_s c_i W_rover (L_rover/2) / (N B_rover/2)``.
    """
    return mu_s * c_i * W_rover * (L_rover / 2.0) / (N * B_rover / 2.0)


def steering_resistance_coefficient(C_r, R_st_i, W_w):
    """Coefficient of steering resistance C_st (-), eq 4.29 (z_4): ``C_r + R_st,i/W_w``."""
    return C_r + R_st_i / W_w


def lateral_energy_loss(R_L, K_L):
    """Elastic energy of the lateral deflection E_L (J), eq 4.31: ``R_L^2/(2 K_L)``."""
    return R_L**2 / (2.0 * K_L)


def steering_efficiency_printed(T_w, s, omega, E_v, E_T, E_L):
    """Turning efficiency eta_st (-) as printed, eq 4.30 (z_5).

    ``eta_st = (T_w (1-s) omega - E_v - E_T - E_L) / (T_w omega)``.
    """
    return (T_w * (1.0 - s) * omega - E_v - E_T - E_L) / (T_w * omega)
