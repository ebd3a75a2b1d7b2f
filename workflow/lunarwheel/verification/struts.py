"""Peak strut utilisation of a directly modelled lattice wheel, from its ParaView frames.

Each frame gives every node's position and displacement; a strut's axial force is
``N = E A (l - L) / L`` from its chord length ``l`` against the solver's reference ``L``. Utilisations, as the cell stage's
feasibility rule defines them (:mod:`lunarwheel.cells.feasibility`):

* yield: ``|N| / A / sigma_y`` - the axial stress only: the frames carry no rotations, so
  the bending stress of the strut ends is not seen here (a lower bound on the cell stage's
  combined stress);
* buckling: ``-N / P_E`` with the Euler load ``P_E = pi^2 E I_min / (K L)^2`` of the whole
  strut.

The largest over struts and frames is reported with the strut's element set and the time
(``S<layer>_<k>#<element>`` for yield, ``#<strut>`` for buckling: a strut may be several
elements, :mod:`lunarwheel.verification.lattice_wheel`).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import meshio
import numpy as np

__all__ = ["frame_series", "strut_utilisation"]


def frame_series(pvd_path):
    """``[(time, vtu path), ...]`` of a ``frames.pvd``."""
    pvd_path = Path(pvd_path)
    root = ET.parse(pvd_path).getroot()
    return [(float(d.get("timestep")), pvd_path.parent / d.get("file")) for d in root.iter("DataSet")]


def _sections(wheel, cells):
    """Area and smallest second moment of every strut element (m^2, m^4)."""
    A = np.empty(len(wheel.struts))
    I = np.empty(len(wheel.struts))
    for layer, lattice in enumerate(cells):
        sec = lattice.sections()
        pick = wheel.strut_layer == layer
        k = wheel.strut_index[pick]
        A[pick] = sec["A"][k]
        I[pick] = np.minimum(sec["I2"], sec["I3"])[k]
    return A, I


def _strut_layout(wheel):
    """Element -> strut map, whole-strut end nodes and inner nodes (n_struts, segments - 1)."""
    elements = wheel.struts
    if wheel.element_strut is None:  # a wheel built before struts had several elements
        return np.arange(len(elements)), elements, np.empty((len(elements), 0), dtype=int)
    n_struts, segments = len(wheel.strut_ends), wheel.segments
    inner = elements.reshape(n_struts, segments, 2)[:, :-1, 1]
    return wheel.element_strut, wheel.strut_ends, inner


def _bow(x, whole, inner):
    """Largest distance of each strut's inner nodes from its chord (m); 0 without inner nodes."""
    if inner.shape[1] == 0:
        return np.zeros(len(whole))
    a, b = x[whole[:, 0]], x[whole[:, 1]]
    e = (b - a) / np.linalg.norm(b - a, axis=1)[:, None]
    r = x[inner] - a[:, None, :]
    along = np.einsum("sjk,sk->sj", r, e)
    off = r - along[:, :, None] * e[:, None, :]
    return np.linalg.norm(off, axis=2).max(axis=1)


def strut_utilisation(pvd_path, wheel, cells, material, buckling_length_factor=1.0):
    """Peak yield and buckling utilisation over the frames of one run.

    Yield is per element (its axial stress); buckling per whole strut: its mean element
    axial force against the Euler load of its whole length (the cell stage's rule,
    pinned-pinned with ``buckling_length_factor`` 1). With several elements per strut the
    direct model buckles by itself, so a strut cannot carry much beyond its real critical
    load (set by its joints: between the pinned and the clamped Euler load); its bow, the
    inner nodes' largest distance from its chord over the initial bow, tells whether it
    did (``buckling_bow``; ``1 / (1 - P / P_cr)`` for a pin-ended strut below its load,
    growing without bound past it).

    Returns
    -------
    dict
        ``yield_utilisation``, ``yield_strut``, ``yield_time``, ``buckling_utilisation``,
        ``buckling_strut``, ``buckling_time``, ``buckling_bow`` and ``buckled_struts`` (the
        struts whose compression reached their Euler load in some frame); NaN / None
        without frames.

    Raises
    ------
    ValueError
        If a frame's node count is not the mesh's.
    """
    out = {
        "yield_utilisation": np.nan,
        "yield_strut": None,
        "yield_time": np.nan,
        "buckling_utilisation": np.nan,
        "buckling_strut": None,
        "buckling_time": np.nan,
        "buckling_bow": np.nan,
        "buckled_struts": np.nan,
    }
    series = frame_series(pvd_path) if Path(pvd_path).is_file() else []
    if not series:
        return out
    ends = wheel.struts
    A, I = _sections(wheel, cells)
    strut, whole, inner = _strut_layout(wheel)
    n_struts = len(whole)
    per_strut = np.bincount(strut, minlength=n_struts)
    I_strut = np.zeros(n_struts)
    I_strut[strut] = I
    names = np.empty(len(ends), dtype=object)
    for name, members in wheel.mesh.cell_sets.items():
        if name != "BAND":
            names[members[0]] = name
    first_element = np.zeros(n_struts, dtype=int)
    first_element[strut[::-1]] = np.arange(len(strut))[::-1]
    initial_bow = None
    buckled = np.zeros(n_struts, dtype=bool)
    best_y = best_b = -1.0
    for time, path in series:
        frame = meshio.read(path)
        u = frame.point_data["displacement"]
        if len(u) != len(wheel.mesh.points):
            raise ValueError(f"{path}: {len(u)} nodes, the lattice mesh has {len(wheel.mesh.points)}")
        # The solver's own reference: a tied strut end starts on its shell's facet, up to
        # the facet's sagitta (0.3 mm on the thesis's tread) inside the circle; measured
        # from the mesh, that shift alone would read as a 1 % strain.
        x = frame.points
        X = x - u
        if initial_bow is None:
            initial_bow = _bow(X, whole, inner)
        L = np.linalg.norm(X[ends[:, 1]] - X[ends[:, 0]], axis=1)
        l = np.linalg.norm(x[ends[:, 1]] - x[ends[:, 0]], axis=1)
        N = material.E * A * (l - L) / L
        L_strut = np.linalg.norm(X[whole[:, 1]] - X[whole[:, 0]], axis=1)
        euler = np.pi**2 * material.E * I_strut / (buckling_length_factor * L_strut) ** 2
        N_strut = np.bincount(strut, weights=N, minlength=n_struts) / per_strut
        y = np.abs(N) / A / material.sigma_y
        b = np.maximum(-N_strut, 0.0) / euler
        buckled |= b >= 1.0
        ky, kb = int(np.argmax(y)), int(np.argmax(b))
        if y[ky] > best_y:
            best_y = y[ky]
            out.update(yield_utilisation=float(y[ky]), yield_strut=f"{names[ky]}#{ky}", yield_time=time)
        if b[kb] > best_b:
            best_b = b[kb]
            element = int(first_element[kb])
            bow = _bow(x, whole[kb : kb + 1], inner[kb : kb + 1])[0]
            ratio = bow / initial_bow[kb] if inner.shape[1] and initial_bow[kb] > 0 else np.nan
            out.update(
                buckling_utilisation=float(b[kb]),
                buckling_strut=f"{names[element]}#{kb}",
                buckling_time=time,
                buckling_bow=float(ratio),
            )
    out["buckled_struts"] = int(buckled.sum())
    return out
