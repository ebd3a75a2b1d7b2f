"""Peak strut utilisation of a directly modelled lattice wheel, from its ParaView frames.

Each frame gives every node's position and displacement; a strut's axial force is
``N = E A (l - L) / L`` from its chord length ``l`` against the solver's reference ``L``. Utilisations, as the cell stage's
feasibility rule defines them (:mod:`lunarwheel.cells.feasibility`):

* yield: ``|N| / A / sigma_y`` - the axial stress only: the frames carry no rotations, so
  the bending stress of the strut ends is not seen here (a lower bound on the cell stage's
  combined stress);
* buckling: ``-N / P_E`` with the Euler load ``P_E = pi^2 E I_min / (K L)^2``.

The largest over struts and frames is reported with the strut's element set and the time.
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


def strut_utilisation(pvd_path, wheel, cells, material, buckling_length_factor=1.0):
    """Peak yield and buckling utilisation over the frames of one run.

    Returns
    -------
    dict
        ``yield_utilisation``, ``yield_strut``, ``yield_time``, ``buckling_utilisation``,
        ``buckling_strut``, ``buckling_time`` (NaN / None without frames).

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
    }
    series = frame_series(pvd_path) if Path(pvd_path).is_file() else []
    if not series:
        return out
    ends = wheel.struts
    A, I = _sections(wheel, cells)
    names = np.empty(len(ends), dtype=object)
    for name, members in wheel.mesh.cell_sets.items():
        if name != "BAND":
            names[members[0]] = name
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
        L = np.linalg.norm(X[ends[:, 1]] - X[ends[:, 0]], axis=1)
        euler = np.pi**2 * material.E * I / (buckling_length_factor * L) ** 2
        l = np.linalg.norm(x[ends[:, 1]] - x[ends[:, 0]], axis=1)
        N = material.E * A * (l - L) / L
        y = np.abs(N) / A / material.sigma_y
        b = np.maximum(-N, 0.0) / euler
        ky, kb = int(np.argmax(y)), int(np.argmax(b))
        if y[ky] > best_y:
            best_y = y[ky]
            out.update(yield_utilisation=float(y[ky]), yield_strut=f"{names[ky]}#{ky}", yield_time=time)
        if b[kb] > best_b:
            best_b = b[kb]
            out.update(buckling_utilisation=float(b[kb]), buckling_strut=f"{names[kb]}#{kb}", buckling_time=time)
    return out
