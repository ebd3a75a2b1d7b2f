"""Wheel-soil terramechanics of the pseudo-model, thesis eqs 4.8-4.22 (after Wong, Bekker).

All functions are pure and vectorised over numpy arrays. Units: N, m, Pa, rad. The soil
is described by Table 4-5: cohesion ``c`` (Pa), friction angle ``phi`` (rad), sinkage
exponent ``n``, Bekker moduli ``k_c`` (Pa/m^(n-1)) and ``k_phi`` (Pa/m^n), the bearing
capacity factors ``N_c`` and ``N_gamma`` and the soil density ``rho`` (kg/m^3); the shear
deformation modulus ``k`` (m) of eq 4.9 is not in the table and is a config value.
"""

from __future__ import annotations

import numpy as np

from .pseudo_model import contact_area_rectangle, contact_length, vertical_deflection

__all__ = [
    "sinkage",
    "thrust_janosi_printed",
    "thrust_janosi_simple",
    "thrust_janosi_integrated",
    "compaction_resistance",
    "bulldozing_k_c",
    "bulldozing_k_gamma",
    "rupture_distance",
    "approach_angle",
    "bulldozing_resistance",
    "slope_resistance",
    "drawbar_pull_coefficient",
    "rolling_resistance_coefficient",
    "drive_torque",
    "vertical_energy_loss",
    "torsional_energy_loss",
    "tractive_efficiency_printed",
    "rolling_radius_factor",
    "wheel_on_soil",
]


def sinkage(W_w, A, L_w, k_c, k_phi, n):
    """Static sinkage z_0 (m) under a mean ground pressure ``W_w/A``, Bekker, eq 4.8.

    ``z_0 = [(W_w/A) / (k_c/L_w + k_phi)]^(1/n)``. Bekker's pressure-sinkage law uses the
    smaller patch dimension in ``k_c/b``; the thesis writes ``L_w`` and that is kept.
    """
    return ((W_w / A) / (k_c / L_w + k_phi)) ** (1.0 / n)


def thrust_janosi_printed(A, c, W_w, phi, s, L_w, k):
    """Thrust (N) exactly as eq 4.9 is printed: ``A c + W tan(phi) (1 - exp(+s L/k))``.

    The positive exponent makes ``1 - exp(sL/k) < 0`` for any slip s > 0, so the thrust
    falls below ``A c`` and becomes negative: the printed sign is a typesetting error and
    this function exists only to show it (the ``printed`` reading uses
    :func:`thrust_janosi_simple`, the one edit needed to obtain traction at all).
    """
    return A * c + W_w * np.tan(phi) * (1.0 - np.exp(s * L_w / k))


def thrust_janosi_simple(A, c, W_w, phi, s, L_w, k):
    """Thrust (N), eq 4.9 with the exponent's sign corrected: ``A c + W tan(phi) (1 - exp(-sL/k))``.

    This is the Janosi-Hanamoto shear curve evaluated at the rear of the patch, where the
    shear displacement is ``j = s L_w``; it overestimates the thrust because the front of
    the patch is less sheared.
    """
    return A * c + W_w * np.tan(phi) * (1.0 - np.exp(-s * L_w / k))


def thrust_janosi_integrated(A, c, W_w, phi, s, L_w, k):
    """Thrust (N) of a uniform-pressure patch, Janosi-Hanamoto integrated over the patch.

    ``H = A c + W tan(phi) [1 - k/(s L_w) (1 - exp(-s L_w/k))]`` (Wong, *Theory of Ground
    Vehicles*, eq 2.56): the shear displacement grows linearly from 0 at the front to
    ``s L_w`` at the rear. This is the ``reconstructed`` reading of eq 4.9; it tends to
    ``A c`` as s -> 0 and to eq 4.9 with the corrected sign as ``sL/k -> inf``.
    """
    x = s * L_w / k
    return A * c + W_w * np.tan(phi) * (1.0 - (1.0 - np.exp(-x)) / x)


def compaction_resistance(b_w, k_c, L_w, k_phi, z0, n):
    """Compaction resistance R_c (N), eq 4.12: ``b (k_c/L + k_phi) z0^(n+1)/(n+1)``.

    The work of pressing a rut of depth ``z0`` per unit travelled length.
    """
    return b_w * (k_c / L_w + k_phi) * z0 ** (n + 1.0) / (n + 1.0)


def bulldozing_k_c(N_c, phi):
    """Cohesive bulldozing modulus ``K_c = (N_c - tan(phi)) cos^2(phi)`` (dimensionless).

    Eq 4.13 writes ``k_c``; with Bekker's ``k_c = 1400 Pa`` there it would give several
    hundred newtons of bulldozing per wheel. Table 4-5 lists ``N_c`` without any equation
    that uses it; in Wong's bulldozing formula (from which eq 4.13 is copied) the symbol is
    ``K_c = (N_c - tan phi) cos^2 phi``, the cohesive twin of eq 4.14, and with it the
    level-driving power of Table 4-7 is reproduced (2.75 W against 2.8 W for f_1).
    """
    return (N_c - np.tan(phi)) * np.cos(phi) ** 2


def bulldozing_k_gamma(N_gamma, phi):
    """Frictional bulldozing modulus ``K_gamma = (2 N_gamma/tan(phi) + 1) cos^2(phi)``, eq 4.14."""
    return (2.0 * N_gamma / np.tan(phi) + 1.0) * np.cos(phi) ** 2


def rupture_distance(z0, phi):
    """Distance of rupture l_0 (m) ahead of the wheel, eq 4.15: ``z0 tan^2(45 deg - phi/2)``."""
    return z0 * np.tan(np.pi / 4.0 - phi / 2.0) ** 2


def approach_angle(z0, D_w):
    """Angle alpha (rad) between the soil-front chord and the horizontal, eq 4.16.

    ``alpha = arccos(1 - 2 z0/D_w)``.
    """
    return np.arccos(1.0 - 2.0 * z0 / D_w)


def bulldozing_resistance(b_w, z0, D_w, c, phi, gamma, K_c, K_gamma):
    """Bulldozing resistance R_b (N) of the soil pushed ahead of the wheel, eq 4.13.

    ``R_b = b sin(alpha+phi)/(2 sin(alpha) cos(phi)) (2 z0 c K_c + gamma z0^2 K_gamma)
    + pi gamma l0^2 (90 - phi)/540 + pi c l0^2/180 + c l0^2 tan(45 + phi/2)``, with the
    angles of the last three (empirical, Bekker) terms in degrees as printed.

    Parameters
    ----------
    b_w, z0, D_w : float or ndarray
        Width, sinkage and diameter (m).
    c : float
        Soil cohesion (Pa).
    phi : float
        Internal friction angle (rad).
    gamma : float
        Soil *weight* density (N/m^3): Table 4-5 gives a specific mass (kg/m^3), which is
        multiplied by g before it is used here.
    K_c, K_gamma : float
        Bulldozing moduli (:func:`bulldozing_k_c`, :func:`bulldozing_k_gamma`).
    """
    alpha = approach_angle(z0, D_w)
    l0 = rupture_distance(z0, phi)
    phi_deg = np.degrees(phi)
    front = b_w * np.sin(alpha + phi) / (2.0 * np.sin(alpha) * np.cos(phi))
    wedge = 2.0 * z0 * c * K_c + gamma * z0**2 * K_gamma
    tail = (
        np.pi * gamma * l0**2 * (90.0 - phi_deg) / 540.0
        + np.pi * c * l0**2 / 180.0
        + c * l0**2 * np.tan(np.radians(45.0 + phi_deg / 2.0))
    )
    return front * wedge + tail


def slope_resistance(W, theta):
    """Grade resistance (N) of a weight ``W`` (N) on a slope ``theta`` (rad), eq 4.11.

    The thesis writes ``W_rover g sin(theta)`` with ``W_rover`` a mass; here ``W`` is the
    weight already (m g).
    """
    return W * np.sin(theta)


def drawbar_pull_coefficient(H, R_w, W_w):
    """Drawbar pull coefficient C_DP = (H - R_w)/W_w (-), eq 4.17 (z_1)."""
    return (H - R_w) / W_w


def rolling_resistance_coefficient(R_w, W_w):
    """Rolling resistance coefficient C_r = R_w/W_w (-), eq 4.18 (z_2)."""
    return R_w / W_w


def drive_torque(R, D_w):
    """Wheel drive torque T_w (N m) that overcomes a resistance R (N), eq 4.20: ``R D_w/2``."""
    return R * D_w / 2.0


def vertical_energy_loss(T_w, R, D_w, delta_w, omega):
    """Power lost to the vertical deflection E_v (W), eq 4.21.

    ``E_v = (T_w - R (D_w/2 - delta_w)) omega``: the torque needed at the undeformed
    radius minus the torque the resistance exerts at the deflected (rolling) radius.
    """
    return (T_w - R * (D_w / 2.0 - delta_w)) * omega


def torsional_energy_loss(R_w, D_w, delta_w, K_T):
    """Elastic energy of the torsional wind-up E_T (J), eq 4.22.

    ``E_T = (R_w (D_w/2 - delta_w))^2 / (2 K_T)``; the thesis subtracts it from powers in
    eqs 4.19 and 4.30, i.e. it is counted once per second (W).
    """
    return (R_w * (0.5 * D_w - delta_w)) ** 2 / (2.0 * K_T)


def tractive_efficiency_printed(T_w, s, omega, E_v, E_T):
    """Tractive efficiency eta_d (-) as printed, eq 4.19 (z_3).

    ``eta_d = (T_w (1-s) omega - E_v - E_T) / (T_w omega)``.
    """
    return (T_w * (1.0 - s) * omega - E_v - E_T) / (T_w * omega)


def rolling_radius_factor(s, D_w, delta_w):
    """Ratio of output to input power of a deflected, slipping wheel (-).

    A wheel of radius ``D_w/2`` that rolls on its deflected radius ``r_e = D_w/2 - delta_w``
    with slip ``s`` turns at ``omega = v / ((1-s) r_e)`` while the torque is ``T_w = R D_w/2``
    (eq 4.20); the output power is ``R v``, hence ``R v/(T_w omega) = (1-s)(1 - 2 delta_w/D_w)``.
    This is eq 4.19 with the slip and the deflection losses combined multiplicatively (the
    ``reconstructed`` reading); to first order it equals eq 4.19's ``1 - s - 2 delta_w/D_w``.
    """
    return (1.0 - s) * (1.0 - 2.0 * delta_w / D_w)


def wheel_on_soil(D_w, b_w, K_V, W_w, soil, s, thrust="integrated"):
    """Everything the pseudo-model gives for one wheel load on level soil.

    Parameters
    ----------
    D_w, b_w : float or ndarray
        Wheel diameter and width (m).
    K_V : float or ndarray
        Vertical stiffness (N/m).
    W_w : float or ndarray
        Wheel load (N).
    soil : dict
        ``c`` (Pa), ``phi`` (rad), ``n``, ``k_c``, ``k_phi``, ``N_c``, ``N_gamma``,
        ``gamma`` (weight density, N/m^3), ``k`` (shear deformation modulus, m).
    s : float
        Wheel slip (-).
    thrust : {"integrated", "simple", "printed"}
        Which form of eq 4.9.

    Returns
    -------
    dict
        ``delta`` (m), ``L`` (m), ``A`` (m^2), ``z0`` (m), ``R_c``, ``R_b``, ``R_w`` (N,
        compaction + bulldozing), ``H`` (N), ``C_DP``, ``C_r``, ``C_t`` (= H/W_w).
    """
    thrust_fn = {
        "integrated": thrust_janosi_integrated,
        "simple": thrust_janosi_simple,
        "printed": thrust_janosi_printed,
    }[thrust]
    delta = vertical_deflection(W_w, K_V)
    # Beyond half the diameter eq 4.7 would shorten the patch again; such designs violate
    # the hub limit anyway, so the deflection is capped there to keep the models finite.
    delta = np.minimum(delta, D_w / 2.0)
    L = contact_length(D_w, delta)
    A = contact_area_rectangle(L, b_w)
    z0 = sinkage(W_w, A, L, soil["k_c"], soil["k_phi"], soil["n"])
    R_c = compaction_resistance(b_w, soil["k_c"], L, soil["k_phi"], z0, soil["n"])
    K_c = bulldozing_k_c(soil["N_c"], soil["phi"])
    K_g = bulldozing_k_gamma(soil["N_gamma"], soil["phi"])
    R_b = bulldozing_resistance(b_w, z0, D_w, soil["c"], soil["phi"], soil["gamma"], K_c, K_g)
    R_w = R_c + R_b
    H = thrust_fn(A, soil["c"], W_w, soil["phi"], s, L, soil["k"])
    return {
        "delta": delta,
        "L": L,
        "A": A,
        "z0": z0,
        "R_c": R_c,
        "R_b": R_b,
        "R_w": R_w,
        "H": H,
        "C_DP": drawbar_pull_coefficient(H, R_w, W_w),
        "C_r": rolling_resistance_coefficient(R_w, W_w),
        "C_t": H / W_w,
    }
