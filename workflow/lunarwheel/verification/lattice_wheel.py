"""Lattice wheel: a fitted unit cell tessellated through the annulus between hub and tread.

The homogeneous wheel of the component stage stands for a lattice; this module builds that
lattice strut by strut, as wheelsim beams (solver/DECK.md, ``B31``), so the wheel can be
simulated directly (thesis section 6.3.1, Figure 6.7).

Arrangements, as the cell stage and the deck's material axes assume them:

* ``cylindrical``: the cell's z is radial, x circumferential, y axial (the deck's mapping of
  the design's axes onto CYLINDRICAL material axes, :mod:`lunarwheel.component.deck`). The
  annulus holds a whole number of cells in each direction: ``n_r`` per layer radially,
  ``n_theta`` around, ``n_y`` across, each the nearest count to the fitted cell size, so no
  strut is clipped; struts are chords between mapped nodes. The circumferential cell length
  grows with the radius (by D_w / D_h from hub to tread): a cylindrical lattice with a
  constant count around cannot keep its cell shape; the counts are set at the mid radius.
* ``cartesian``: cells of the fitted size aligned with x, y, z, centred on the hub axis;
  struts are clipped at the hub and tread circles. A node closer to a circle than a quarter
  of the cell's shortest strut is first moved radially onto it, so no clipped piece is
  shorter than that (a short beam would set the stable step).

Ends: nodes on the hub circle join the rigid hub (set ``HUB``; the hub holds their
rotations too, a clamped end); nodes on the tread circle (set ``STRUT_TREAD``) are tied to
the tread band's shells (``*TIE``: pinned, they follow the shell's translation), unless
they fall on a band node, which they then share. The band
is a layer of 4-node shells on the tread circle, its nodes the contact nodes (``TREAD``).
Graded wheels take one cell per equal-thickness radial layer (cylindrical only: the layers
share the counts around and across, so the nodes of their common face coincide and merge).

Each strut keeps its cell strut's section: element set ``S<layer>_<k>`` holds the copies of
strut ``k`` of layer ``layer``'s cell (its name in ``strut_names``).

Buckling: a strut modelled by one beam element cannot buckle (the corotational element's
axial force never turns it sideways, its bending is linear). With ``segments`` elements per
strut and its inner nodes set off its chord by a half sine of amplitude ``imperfection``
times its length (an initial crookedness, as Euler's column needs to start bending), the
strut bends away as its compression nears its critical load: the direct model buckles
(tests/verification/test_strut_buckling.py: a pin-ended strut of 4 elements at 1e-3 of its
length carries Euler's load within a few per cent). The offset is along the section's
second axis ``n2 = e1 x n1`` (n1 the global y projected, as the solver's default section
axes), the direction of the weaker bending of a honeycomb wall.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import product

import meshio
import numpy as np

__all__ = ["LatticeWheel", "build_lattice_wheel", "cell_counts", "subdivide_struts", "ARRANGEMENTS"]

ARRANGEMENTS = ("cylindrical", "cartesian")
_SNAP = 0.25  # nodes within this fraction of the shortest cell strut of a circle move onto it


@dataclass
class LatticeWheel:
    """A lattice wheel and what it is made of.

    Attributes
    ----------
    mesh : meshio.Mesh
        Points (m), ``line`` cells (struts) then ``quad`` cells (band), point sets ``HUB``,
        ``TREAD``, ``STRUT_TREAD``, cell sets ``S<layer>_<k>`` and ``BAND``.
    strut_layer, strut_index : ndarray of int
        For every strut element: its layer (0 innermost) and cell strut.
    strut_names : dict
        ``"S<layer>_<k>"`` -> the cell strut's name.
    counts : list of dict
        Per layer: ``n_r``, ``n_theta``, ``n_y`` (cylindrical) or ``n_x``, ``n_y``, ``n_z``
        (cartesian), and ``cell`` (the cell edges used, m).
    centring_node : int or None
        A hub node used by no element that puts the hub set's centroid on the wheel axis
        (the hub centre is the centroid of ``HUB``, solver/DECK.md).
    element_strut : ndarray of int
        For every strut element: the strut it belongs to (row of ``strut_ends``).
    strut_ends : ndarray of int, shape (s, 2)
        End nodes of each whole strut (its first and last element's outer nodes).
    segments : int
        Beam elements per strut.
    imperfection : float
        Amplitude of the struts' initial half-sine bow over their length (-).
    """

    mesh: meshio.Mesh
    strut_layer: np.ndarray
    strut_index: np.ndarray
    strut_names: dict
    arrangement: str
    geometry: dict = field(default_factory=dict)
    counts: list = field(default_factory=list)
    centring_node: int | None = None
    element_strut: np.ndarray | None = None
    strut_ends: np.ndarray | None = None
    segments: int = 1
    imperfection: float = 0.0

    @property
    def struts(self):
        """Node pairs of the strut elements, shape (n, 2)."""
        return self.mesh.cells[0].data

    @property
    def band(self):
        """Node quadruples of the band shells, shape (m, 4)."""
        return self.mesh.cells[1].data

    def strut_lengths(self):
        """Strut element lengths (m)."""
        p = self.mesh.points
        return np.linalg.norm(p[self.struts[:, 1]] - p[self.struts[:, 0]], axis=1)

    def whole_strut_lengths(self):
        """Lengths of the whole struts, end node to end node (m)."""
        p = self.mesh.points
        return np.linalg.norm(p[self.strut_ends[:, 1]] - p[self.strut_ends[:, 0]], axis=1)


def subdivide_struts(points, struts, segments, imperfection):
    """Split every strut into ``segments`` elements, inner nodes on a half-sine bow.

    Returns the points with the inner nodes appended, the element node pairs (each strut's
    elements consecutive, from its first node to its second) and each element's strut.
    """
    n = len(struts)
    if segments == 1:
        return points, struts, np.arange(n)
    a, b = points[struts[:, 0]], points[struts[:, 1]]
    axis = b - a
    length = np.linalg.norm(axis, axis=1)
    e1 = axis / length[:, None]
    # n1: the global y projected normal to the strut, or x within 10 degrees of y (DECK.md)
    ref = np.where((np.abs(e1[:, 1]) > np.cos(np.radians(10.0)))[:, None], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    n1 = ref - np.einsum("ij,ij->i", ref, e1)[:, None] * e1
    n1 /= np.linalg.norm(n1, axis=1)[:, None]
    n2 = np.cross(e1, n1)
    s = np.arange(1, segments) / segments  # inner stations along the strut
    inner = (
        a[:, None, :]
        + s[None, :, None] * axis[:, None, :]
        + (imperfection * length)[:, None, None] * np.sin(np.pi * s)[None, :, None] * n2[:, None, :]
    )
    first = len(points)
    labels = first + np.arange(n * (segments - 1)).reshape(n, segments - 1)
    chain = np.column_stack([struts[:, 0], labels, struts[:, 1]])  # (n, segments + 1)
    elements = np.stack([chain[:, :-1], chain[:, 1:]], axis=2).reshape(-1, 2)
    return np.vstack([points, inner.reshape(-1, 3)]), elements, np.repeat(np.arange(n), segments)


def cell_counts(box, r_in, r_out, width, arrangement, n_theta_y=None):
    """Whole cell counts that fill a layer, and the cell edges they imply (m).

    Cylindrical: ``n_r`` radially over ``r_out - r_in``, ``n_theta`` around at the mid
    radius, ``n_y`` across ``width``; ``n_theta_y`` imposes the last two (graded wheels).
    Cartesian: ``n_y`` across the width; x and z keep the fitted edges.
    """
    box = np.asarray(box, dtype=float)
    n_y = max(1, int(round(width / box[1])))
    if arrangement == "cartesian":
        return {"n_y": n_y, "cell": [float(box[0]), width / n_y, float(box[2])]}
    n_r = max(1, int(round((r_out - r_in) / box[2])))
    r_mid = 0.5 * (r_in + r_out)
    n_theta = max(3, int(round(2.0 * np.pi * r_mid / box[0])))
    if n_theta_y is not None:
        n_theta, n_y = n_theta_y
    return {
        "n_r": n_r,
        "n_theta": n_theta,
        "n_y": n_y,
        "cell": [2.0 * np.pi * r_mid / n_theta, width / n_y, (r_out - r_in) / n_r],
    }


def _cell_struts(lattice, box):
    """Start and end of every cell strut in a cell of edges ``box`` (m), nodes scaled from
    the fitted cell, the start node wrapped into the cell."""
    frac = lattice.nodes / lattice.box
    base = np.mod(frac, 1.0)
    wrap = np.round(frac - base).astype(int)
    a = base[lattice.ends[:, 0]]
    b = base[lattice.ends[:, 1]] + lattice.shifts + wrap[lattice.ends[:, 1]] - wrap[lattice.ends[:, 0]]
    return a * box, b * box


def _copies(lattice, box, cells):
    """Every cell strut copied into every cell of ``cells`` (integer indices, shape (C, 3)):
    start and end points (m) relative to the tessellation's origin, and the cell strut."""
    a_cell, b_cell = _cell_struts(lattice, box)
    origins = np.asarray(cells, dtype=float) * box
    a = (origins[:, None, :] + a_cell[None]).reshape(-1, 3)
    b = (origins[:, None, :] + b_cell[None]).reshape(-1, 3)
    return a, b, np.tile(np.arange(lattice.n_struts), len(origins))


def _cylindrical_layer(lattice, counts, r0, width, centre, planar):
    """Struts of one cylindrical layer starting at radius ``r0``: ends (m) and cell strut."""
    box = np.array(counts["cell"])
    n_t, n_y, n_r = counts["n_theta"], counts["n_y"], counts["n_r"]
    period = n_t * box[0]
    tol = 1e-9 * float(np.max(box))
    y_range = range(n_y) if planar else range(-1, n_y + 1)
    a, b, index = _copies(lattice, box, list(product(range(n_t), y_range, range(-1, n_r + 1))))
    if planar:  # one honeycomb sheet in the middle of each cell's depth
        a[:, 1] += 0.5 * box[1]
        b[:, 1] += 0.5 * box[1]
    # Whole struts inside the layer's closed block (radially and across; periodic around).
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    keep = (lo[:, 1] >= -tol) & (lo[:, 2] >= -tol) & (hi[:, 1] <= n_y * box[1] + tol) & (hi[:, 2] <= n_r * box[2] + tol)

    def place(u):
        theta = 2.0 * np.pi * np.mod(u[:, 0], period) / period
        r = r0 + u[:, 2]
        return np.column_stack([r * np.sin(theta), u[:, 1] - 0.5 * width, centre[2] - r * np.cos(theta)])

    return place(a[keep]), place(b[keep]), index[keep]


def _circle_crossings(qa, qd, radius):
    """Parameters s in (0, 1) where |qa + s qd| = radius (x-z plane), NaN where none;
    shape (n, 2)."""
    A = np.einsum("ij,ij->i", qd, qd)
    B = 2.0 * np.einsum("ij,ij->i", qa, qd)
    C = np.einsum("ij,ij->i", qa, qa) - radius**2
    disc = B * B - 4.0 * A * C
    ok = (A > 0.0) & (disc > 0.0)
    root = np.sqrt(np.where(ok, disc, 0.0))
    s = np.column_stack([(-B - root), (-B + root)]) / (2.0 * np.where(ok, A, 1.0))[:, None]
    s[~ok] = np.nan
    s[(s <= 1e-12) | (s >= 1.0 - 1e-12)] = np.nan
    return s


def _cartesian_layer(lattice, counts, r_in, r_out, width, centre, planar):
    """Struts of a Cartesian tessellation clipped to the annulus: ends (m) and cell strut."""
    box = np.array(counts["cell"])
    n_y = counts["n_y"]
    a_cell, b_cell = _cell_struts(lattice, box)
    snap = _SNAP * float(np.min(np.linalg.norm(b_cell - a_cell, axis=1)))
    tol = 1e-9 * float(np.max(box))
    # Cells centred on the axis: the wheel's lattice is symmetric about x = 0 and the hub's
    # horizontal plane (up to the cell's own symmetry).
    nx = int(np.ceil(r_out / box[0])) + 1
    nz = int(np.ceil(r_out / box[2])) + 1
    y_range = range(n_y) if planar else range(-1, n_y + 1)
    a, b, index = _copies(lattice, box, list(product(range(-nx, nx), y_range, range(-nz, nz))))
    shift = np.array(
        [centre[0] - 0.5 * box[0], (0.5 * box[1] if planar else 0.0) - 0.5 * width, centre[2] - 0.5 * box[2]]
    )
    a, b = a + shift, b + shift
    keep = (np.minimum(a[:, 1], b[:, 1]) >= -0.5 * width - tol) & (np.maximum(a[:, 1], b[:, 1]) <= 0.5 * width + tol)
    a, b, index = a[keep], b[keep], index[keep]

    def snapped(p):
        """Move lattice nodes within ``snap`` of a circle onto it (x-z plane)."""
        # Rounded first: one node reached from two cells differs in its last bits, and at
        # the snap distance those bits would decide differently (a dangling strut).
        p = np.round(p, 12)
        q = p[:, [0, 2]] - centre[[0, 2]]
        r = np.hypot(q[:, 0], q[:, 1])
        for target in (r_in, r_out):
            near = (np.abs(r - target) < snap) & (r > 0.0)
            q[near] *= (target / r[near])[:, None]
            r = np.where(near, target, r)
        out = p.copy()
        out[:, [0, 2]] = q + centre[[0, 2]]
        return out

    a, b = snapped(a), snapped(b)
    qa = a[:, [0, 2]] - centre[[0, 2]]
    qd = (b - a)[:, [0, 2]]
    cuts = np.column_stack(
        [np.zeros(len(a)), np.ones(len(a)), _circle_crossings(qa, qd, r_in), _circle_crossings(qa, qd, r_out)]
    )
    cuts = np.sort(cuts, axis=1)  # NaN last
    starts, ends, which = [], [], []
    for k in range(cuts.shape[1] - 1):
        s0, s1 = cuts[:, k], cuts[:, k + 1]
        valid = np.isfinite(s0) & np.isfinite(s1) & (s1 > s0 + 1e-12)
        mid = np.hypot(*(qa + (0.5 * (s0 + s1))[:, None] * qd).T)
        valid &= (mid >= r_in - tol) & (mid <= r_out + tol)
        starts.append(a[valid] + s0[valid, None] * (b - a)[valid])
        ends.append(a[valid] + s1[valid, None] * (b - a)[valid])
        which.append(index[valid])
    return np.concatenate(starts), np.concatenate(ends), np.concatenate(which)


def _band_points(r_out, width, centre, circumferential, axial):
    """Tread band nodes on the tread circle and its shells (outward normals, as the
    homogeneous mesh), node indices local to the band."""
    angles = 2.0 * np.pi * np.arange(circumferential) / circumferential
    ys = np.linspace(-0.5 * width, 0.5 * width, axial + 1)
    tt, yy = np.meshgrid(angles, ys, indexing="ij")
    points = np.column_stack([(r_out * np.sin(tt)).ravel(), yy.ravel(), (centre[2] - r_out * np.cos(tt)).ravel()])
    grid = np.arange(circumferential * (axial + 1)).reshape(circumferential, axial + 1)
    jj, kk = np.meshgrid(np.arange(circumferential), np.arange(axial), indexing="ij")
    jj, kk = jj.ravel(), kk.ravel()
    j1 = (jj + 1) % circumferential
    quads = np.column_stack([grid[jj, kk], grid[jj, kk + 1], grid[j1, kk + 1], grid[j1, kk]])
    return points, quads


def build_lattice_wheel(
    geometry, cells, arrangement="cylindrical", band_divisions=(64, 8), segments=1, imperfection=0.0
):
    """Tessellate the cells through the wheel's annulus (see the module docstring).

    Parameters
    ----------
    geometry : dict
        ``D_w``, ``b_w``, ``D_h``, ``ground_gap`` (m), as the homogeneous mesh.
    cells : sequence of Lattice
        One cell per radial layer, innermost first (planar honeycombs lie in the x-z plane).
    arrangement : {"cylindrical", "cartesian"}
    band_divisions : (int, int)
        Tread band shells around and across.
    segments : int
        Beam elements per strut (1: a strut cannot buckle, see the module docstring).
    imperfection : float
        Initial bow of each strut, amplitude over length (-), when ``segments`` > 1.

    Raises
    ------
    ValueError
        On an unknown arrangement, a graded Cartesian wheel, a cell larger than a layer, or
        fewer than one element per strut.
    """
    if arrangement not in ARRANGEMENTS:
        raise ValueError(f"lattice wheel: arrangement {arrangement!r} is not one of {ARRANGEMENTS}")
    cells = list(cells)
    if int(segments) != segments or segments < 1:
        raise ValueError(f"lattice wheel: segments must be a whole number >= 1, got {segments!r}")
    segments = int(segments)
    if not cells:
        raise ValueError("lattice wheel: no cell given")
    if arrangement == "cartesian" and len(cells) > 1:
        raise ValueError("lattice wheel: graded (multi-layer) wheels need the cylindrical arrangement")
    r_hub, r_out, width = geometry["D_h"] / 2.0, geometry["D_w"] / 2.0, geometry["b_w"]
    centre = np.array([0.0, 0.0, r_out + geometry["ground_gap"]])
    layer_t = (r_out - r_hub) / len(cells)
    starts, ends, index, layer, counts = [], [], [], [], []
    shared = None
    for l, lattice in enumerate(cells):
        r0, r1 = r_hub + l * layer_t, r_hub + (l + 1) * layer_t
        if np.max(lattice.box) > layer_t and arrangement == "cylindrical":
            raise ValueError(
                f"lattice wheel: layer {l + 1} is {layer_t:.4g} m thick, its cell {lattice.box} m is larger"
            )
        c = cell_counts(lattice.box, r0, r1, width, arrangement, shared)
        if arrangement == "cylindrical":
            shared = (c["n_theta"], c["n_y"])
            a, b, s = _cylindrical_layer(lattice, c, r0, width, centre, lattice.planar)
        else:
            a, b, s = _cartesian_layer(lattice, c, r0, r1, width, centre, lattice.planar)
        counts.append(c)
        starts.append(a)
        ends.append(b)
        index.append(s)
        layer.append(np.full(len(s), l))
    band_points, quads = _band_points(r_out, width, centre, *band_divisions)
    # Nodes merged by position (keys rounded to 1e-9 of the wheel size), band nodes first
    # in the key list so a strut end that falls on one shares it.
    n_struts = sum(len(s) for s in index)
    everything = np.vstack([band_points, *starts, *ends])
    everything[np.abs(everything) < 1e-15] = 0.0
    keys = np.round(everything / geometry["D_w"], 9)
    _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.ravel()
    # Renumber in order of first appearance: band nodes keep 0..n_band-1.
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    node_of = rank[inverse]
    points = everything[first[order]]
    n_band = len(band_points)
    tread = node_of[:n_band]
    pairs = np.column_stack([node_of[n_band : n_band + n_struts], node_of[n_band + n_struts :]])
    strut_index = np.concatenate(index)
    strut_layer = np.concatenate(layer)
    # One element per node pair: the face struts two layers share appear once.
    sorted_pairs = np.sort(pairs, axis=1)
    distinct = sorted_pairs[:, 0] != sorted_pairs[:, 1]
    _, keep = np.unique(sorted_pairs[distinct], axis=0, return_index=True)
    keep = np.flatnonzero(distinct)[np.sort(keep)]
    struts, strut_index, strut_layer = pairs[keep], strut_index[keep], strut_layer[keep]
    used = np.unique(struts)
    radius = np.hypot(points[:, 0] - centre[0], points[:, 2] - centre[2])
    tol = 1e-7 * geometry["D_w"]
    hub = used[np.abs(radius[used] - r_hub) < tol]
    tied = used[np.abs(radius[used] - r_out) < tol]
    # A strut end that falls on a band node shares it (rotations too); the others are tied.
    tied = np.setdiff1d(tied, tread)
    # Centring node: the hub set's centroid must be the wheel axis (the spin axis).
    centring = None
    offset = points[hub].sum(axis=0) - len(hub) * centre
    if np.linalg.norm(offset) > 1e-12 * geometry["D_w"]:
        centring = len(points)
        points = np.vstack([points, centre - offset])
        hub = np.append(hub, centring)
    strut_ends = struts
    points, struts, element_strut = subdivide_struts(points, strut_ends, segments, imperfection)
    strut_index, strut_layer = strut_index[element_strut], strut_layer[element_strut]
    names = {}
    cell_sets = {}
    empty = np.array([], dtype=int)
    for l, lattice in enumerate(cells):
        for k in range(lattice.n_struts):
            members = np.flatnonzero((strut_layer == l) & (strut_index == k))
            if len(members):
                names[f"S{l + 1}_{k}"] = lattice.names[k]
                cell_sets[f"S{l + 1}_{k}"] = [members, empty]
    cell_sets["BAND"] = [empty, np.arange(len(quads))]
    mesh = meshio.Mesh(
        points,
        [meshio.CellBlock("line", struts), meshio.CellBlock("quad", quads)],
        point_sets={"HUB": hub, "TREAD": tread, "STRUT_TREAD": tied},
        cell_sets=cell_sets,
    )
    return LatticeWheel(
        mesh,
        strut_layer,
        strut_index,
        names,
        arrangement,
        dict(geometry),
        counts,
        centring,
        element_strut,
        strut_ends,
        segments,
        float(imperfection),
    )
