"""Face-centred cubic cell, thesis Appendix B.4 (Vigliotti and Pasini 2012).

Cube edges plus the half face diagonals from each face centre to its four corners. B.4 reads
cleanly in the OCR text. Its shear term carries the base Poisson's ratio through the strut
torsion, taken with the polar moment ``J = 2 I`` (``G J = E I / (1 + nu)``); with the
Saint-Venant constant of a square strut (``J = 0.141 t^4``) the frame model gives ``K44``
lower by a fraction of order ``1e-4`` at ``t / L = 0.05``.
"""

from __future__ import annotations

import numpy as np

__all__ = ["stiffness", "relative_density"]

_S2 = np.sqrt(2.0)


def stiffness(t, L, E, nu):
    """Effective stiffness of the FCC cell with edges (Pa), Appendix B.4.

    ``K11 = E ((1 + sqrt2) A L^2 + 24 sqrt2 I) / L^4``,
    ``K12 = E (A L^2 - 24 I) / (sqrt2 L^4)``,
    ``K44 = E (sqrt2 A (4 nu + 5) L^2 + 12 I (2 (2 + sqrt2) nu + 4 sqrt2 + 5)) / (2 L^4 (4 nu + 5))``.

    Parameters
    ----------
    t, L : float
        Strut side and cell edge (m).
    E, nu : float
        Base modulus (Pa) and Poisson's ratio (-).
    """
    A, I = t**2, t**4 / 12.0
    k11 = E * ((1 + _S2) * A * L**2 + 24 * _S2 * I) / L**4
    k12 = E * (A * L**2 - 24 * I) / (_S2 * L**4)
    k44 = E * (_S2 * A * (4 * nu + 5) * L**2 + 12 * I * (2 * (2 + _S2) * nu + 4 * _S2 + 5)) / (2 * L**4 * (4 * nu + 5))
    C = np.full((3, 3), k12) + np.eye(3) * (k11 - k12)
    return np.block([[C, np.zeros((3, 3))], [np.zeros((3, 3)), np.eye(3) * k44]])


def relative_density(t, L):
    """Relative density (-): three edges of length L and twelve half face diagonals L / sqrt2."""
    return t**2 * (3 * L + 12 * L / _S2) / L**3
