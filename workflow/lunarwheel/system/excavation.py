"""McKyes two-dimensional excavation model of a scoop, thesis eqs 4.48-4.50.

The blade of width ``w`` (m) cuts at depth ``d`` (m) with rake angle ``beta`` from the
horizontal; the soil fails on a plane at ``rho`` from the horizontal; ``delta`` is the
soil-tool friction angle (all angles in rad). ``gamma`` is the soil density (kg/m^3), ``g``
gravity (m/s^2), ``c`` cohesion (Pa), ``C_a`` soil-tool adhesion (Pa), ``q`` surcharge
(kg/m^2, its weight ``g q`` is a pressure) and ``v`` the tool speed (m/s).
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "mckyes_force",
    "mckyes_force_printed",
    "horizontal_excavation_force",
    "vertical_excavation_force",
]


def _cot(x):
    return 1.0 / np.tan(x)


def mckyes_force(gamma, g, d, w, c, C_a, q, v, beta, rho, delta, phi):
    """Total excavation force T (N) on the blade, McKyes (*Soil Cutting and Tillage*, 1985).

    ``T = w [gamma g d^2 N_gamma + c d N_c + C_a d N_a + g q d N_q + gamma v^2 d N_i]`` with
    the common denominator ``D = cos(beta+delta) + sin(beta+delta) cot(rho+phi)`` and
    ``N_gamma = (cot beta + cot rho)/(2D)``, ``N_c = (1 + cot rho cot(rho+phi))/D``,
    ``N_a = (1 - cot beta cot(rho+phi))/D``, ``N_q = (cot beta + cot rho)/D``,
    ``N_i = (tan rho + cot(rho+phi))/((1 + tan rho cot beta) D)``.

    This is the ``reconstructed`` reading of eq 4.48, which as printed has four typesetting
    errors: ``cot beta cot rho`` for ``cot beta + cot rho`` in the weight term, ``rho+beta``
    for ``rho+phi`` in the cohesion and adhesion terms, and a ``+`` for the product
    ``sin(beta+delta) cot(rho+phi)`` in the denominator (see :func:`mckyes_force_printed`).
    """
    den = np.cos(beta + delta) + np.sin(beta + delta) * _cot(rho + phi)
    weight = gamma * g * d * (_cot(beta) + _cot(rho)) / 2.0
    surcharge = g * q * (_cot(beta) + _cot(rho))
    cohesion = c * (1.0 + _cot(rho) * _cot(rho + phi))
    adhesion = C_a * (1.0 - _cot(beta) * _cot(rho + phi))
    inertia = gamma * v**2 * (np.tan(rho) + _cot(rho + phi)) / (1.0 + np.tan(rho) * _cot(beta))
    return (weight + surcharge + cohesion + adhesion + inertia) * w * d / den


def mckyes_force_printed(gamma, g, d, w, c, C_a, q, v, beta, rho, delta, phi):
    """Total excavation force T (N) exactly as eq 4.48 is printed (see :func:`mckyes_force`)."""
    den = np.cos(beta + delta) + np.sin(beta + delta) + _cot(rho + phi)
    weight = gamma * g * d * _cot(beta) * _cot(rho) / 2.0
    surcharge = g * q * (_cot(beta) + _cot(rho))
    cohesion = c * (1.0 + _cot(rho) * _cot(rho + beta))
    adhesion = C_a * (1.0 - _cot(beta) * _cot(rho + beta))
    inertia = gamma * v**2 * (np.tan(rho) + _cot(rho + phi)) / (1.0 + np.tan(rho) * _cot(beta))
    return (weight + surcharge + cohesion + adhesion + inertia) * w * d / den


def horizontal_excavation_force(T, beta, delta):
    """Horizontal force on the rover R_ex (N), eq 4.49: ``T sin(beta + delta)``."""
    return T * np.sin(beta + delta)


def vertical_excavation_force(T, beta, delta):
    """Vertical (downward) force on the rover w_ex (N), eq 4.50: ``T cos(beta + delta)``."""
    return T * np.cos(beta + delta)
