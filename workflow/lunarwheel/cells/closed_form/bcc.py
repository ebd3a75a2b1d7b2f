"""Body-centred cubic cell, thesis Appendix B.3 (Vigliotti and Pasini 2012).

Cube edges plus the eight half body diagonals (the ``A E / L^2`` part of ``K11``, the cube
edges' share, shows the edges are included). The expressions are those of B.3, which read
cleanly in the OCR text and agree with the frame homogenisation to round-off.
"""

from __future__ import annotations

import numpy as np

__all__ = ["stiffness", "relative_density"]

_S3 = np.sqrt(3.0)


def stiffness(t, L, E):
    """Effective stiffness of the BCC cell with edges (Pa), Appendix B.3.

    ``K11 = E ((9 + 4 sqrt3) A L^2 + 128 sqrt3 I) / (9 L^4)``,
    ``K12 = 4 E (A L^2 - 16 I) / (3 sqrt3 L^4)``,
    ``K44 = 2 E (2 sqrt3 A L^2 + (27 + 16 sqrt3) I) / (9 L^4)``.

    Parameters
    ----------
    t : float
        Strut side (m), all struts.
    L : float
        Cell edge (m).
    E : float
        Base modulus (Pa).
    """
    A, I = t**2, t**4 / 12.0
    k11 = E * ((9 + 4 * _S3) * A * L**2 + 128 * _S3 * I) / (9 * L**4)
    k12 = 4 * E * (A * L**2 - 16 * I) / (3 * _S3 * L**4)
    k44 = 2 * E * (2 * _S3 * A * L**2 + (27 + 16 * _S3) * I) / (9 * L**4)
    C = np.full((3, 3), k12) + np.eye(3) * (k11 - k12)
    return np.block([[C, np.zeros((3, 3))], [np.zeros((3, 3)), np.eye(3) * k44]])


def relative_density(t, L):
    """Relative density (-): three edges of length L and eight half diagonals sqrt3 L / 2."""
    return t**2 * (3 * L + 8 * _S3 * L / 2) / L**3
