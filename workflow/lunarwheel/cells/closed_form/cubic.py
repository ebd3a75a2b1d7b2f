"""Open cubic cell, thesis Appendix B.2 (Vigliotti and Pasini 2012).

A cube of edge ``L`` with one strut along each edge direction (three per cell). Stretching
a strut gives ``C11 = E A / L^2``; a shear ``gamma_12`` bends the x and y struts in
antisymmetric double curvature with the joints unrotated (by symmetry), each carrying end
moments ``M = 3 E I gamma / L``, so ``C44 = 6 E I / L^4``. No strut couples two normal
strains, hence zero Poisson's ratios: the -100 % errors of thesis Table 6-6.

The thesis's strut-force matrix (B.2) is unreadable in the OCR text; the forces below are
re-derived from the same frame model and checked against the numerical homogenisation.
"""

from __future__ import annotations

import numpy as np

__all__ = ["stiffness", "relative_density", "strut_forces"]


def stiffness(t, L, E):
    """Effective stiffness of the open cubic cell (Pa), Appendix B.2.

    Parameters
    ----------
    t : float
        Strut side (m).
    L : float
        Cell edge (m).
    E : float
        Base material Young's modulus (Pa).
    """
    A, I = t**2, t**4 / 12.0
    return np.diag([E * A / L**2] * 3 + [6.0 * E * I / L**4] * 3)


def relative_density(t, L):
    """Relative density ``3 t^2 / L^2`` (-), joint overlap counted thrice."""
    return 3.0 * t**2 / L**2


def strut_forces(strain, t, L, E):
    """Axial forces and end moments of the three struts under a macroscopic strain.

    Parameters
    ----------
    strain : array_like, shape (..., 6)
        Macroscopic strain, order 11, 22, 33, 12, 23, 31 (engineering shears).
    t, L, E : float
        Strut side (m), cell edge (m), base modulus (Pa).

    Returns
    -------
    N : ndarray, shape (..., 3)
        Axial force (N, tension positive) of the x, y and z struts: ``E A eps_ii``.
    M : ndarray, shape (..., 3, 2)
        End moments (N m) of each strut in its two bending planes, ``3 E I gamma / L`` for
        the two shears that involve the strut's axis (x strut: gamma_12 and gamma_31).
    """
    e = np.asarray(strain, dtype=float)
    A, I = t**2, t**4 / 12.0
    N = E * A * e[..., :3]
    m = 3.0 * E * I / L
    g12, g23, g31 = e[..., 3], e[..., 4], e[..., 5]
    M = m * np.stack([np.stack([g12, g31], -1), np.stack([g12, g23], -1), np.stack([g23, g31], -1)], -2)
    return N, M
