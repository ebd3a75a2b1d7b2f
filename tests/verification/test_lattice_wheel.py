"""The lattice wheel's mesh against the cell it tessellates.

* Cylindrical cubic wheel: the strut counts and the total strut length have closed forms:
  ``n_theta (n_y + 1) n_r`` radial struts of ``L_r``, ``n_theta n_y (n_r + 1)`` axial ones
  of ``L_y`` and ``n_theta (n_y + 1) (n_r + 1)`` chords ``2 r_k sin(pi / n_theta)``.
* Cartesian wheels: the strut volume over the annulus volume is the cell's relative
  density ``sum A L / V``; the wheel holds both faces' struts (``n_y + 1`` planes of x and
  z struts for ``n_y`` cells across), so the cubic cell's ratio is
  ``(2 (n_y + 1) / n_y + 1) / 3``, and every other cell's lies within that boundary layer.
* Connectivity: every strut reaches the hub or the tread through other struts, no strut
  node but the boundary ones has a single strut, strut ends on the tread lie on it.
"""

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from lunarwheel.cells import lattice as lt
from lunarwheel.verification.lattice_wheel import build_lattice_wheel

GEOMETRY = {"D_w": 0.61, "b_w": 0.24, "D_h": 0.3, "ground_gap": 0.001}
NARROW = {**GEOMETRY, "b_w": 0.06}  # the thesis's diameters, two 3 cm cells across
R_IN, R_OUT = 0.15, 0.305


def _annulus_volume(g=GEOMETRY):
    return np.pi * ((g["D_w"] / 2) ** 2 - (g["D_h"] / 2) ** 2) * g["b_w"]


def _strut_volume(wheel, cell):
    return float(np.sum(cell.sections()["A"][wheel.strut_index] * wheel.strut_lengths()))


def test_cylindrical_cubic_wheel_counts_and_lengths():
    cell = lt.cubic(0.03, 3.5e-4)
    wheel = build_lattice_wheel(GEOMETRY, [cell], "cylindrical", (64, 8))
    c = wheel.counts[0]
    n_t, n_y, n_r = c["n_theta"], c["n_y"], c["n_r"]
    L_r, L_y = (R_OUT - R_IN) / n_r, GEOMETRY["b_w"] / n_y
    assert (n_t, n_y, n_r) == (48, 8, 5)
    radial, axial, hoop = n_t * (n_y + 1) * n_r, n_t * n_y * (n_r + 1), n_t * (n_y + 1) * (n_r + 1)
    assert len(wheel.struts) == radial + axial + hoop
    radii = R_IN + L_r * np.arange(n_r + 1)
    total = radial * L_r + axial * L_y + (n_y + 1) * n_t * np.sum(2 * radii * np.sin(np.pi / n_t))
    assert wheel.strut_lengths().sum() == pytest.approx(total, rel=1e-9)
    # hub ring and tread ring: every node of the inner and outer cylinders
    assert len(wheel.mesh.point_sets["HUB"]) == n_t * (n_y + 1)
    assert len(wheel.mesh.point_sets["STRUT_TREAD"]) + _shared_tread(wheel) == n_t * (n_y + 1)


def _shared_tread(wheel):
    """Strut ends that coincide with band nodes (shared, not tied)."""
    ends = np.unique(wheel.struts)
    return len(np.intersect1d(ends, wheel.mesh.point_sets["TREAD"]))


def test_cartesian_cubic_wheel_volume_is_the_cells_density_with_both_faces():
    cell = lt.cubic(0.03, 3.5e-4)
    wheel = build_lattice_wheel(GEOMETRY, [cell], "cartesian")
    n_y = wheel.counts[0]["n_y"]
    assert n_y == 8 and wheel.counts[0]["cell"][1] == pytest.approx(0.03)
    ratio = _strut_volume(wheel, cell) / _annulus_volume() / cell.relative_density()
    assert ratio == pytest.approx((2 * (n_y + 1) / n_y + 1) / 3, rel=0.01)


CELLS = {
    "bcc": lt.bcc(0.03, 5e-4),
    "fcc": lt.fcc(0.03, 5e-4),
    "octet": lt.octet(0.03, 5e-4),
    "cuboctahedron": lt.cuboctahedron(0.03, 5e-4),
    "diamond": lt.diamond([0.03, 0.03, 0.03], 5e-4),
    "hexagonal": lt.hexagonal(0.02, 0.02, np.radians(30.0), 1e-3, 0.03),
}


@pytest.mark.parametrize("name", sorted(CELLS))
def test_cartesian_wheel_density_within_the_boundary_layer(name):
    cell = CELLS[name]
    wheel = build_lattice_wheel(GEOMETRY, [cell], "cartesian")
    ratio = _strut_volume(wheel, cell) / _annulus_volume() / cell.relative_density()
    # one extra face layer across (1 / n_y = 12.5 %) at most; diamond loses its struts that
    # cross the side faces instead
    assert abs(ratio - 1) < 1 / wheel.counts[0]["n_y"], ratio


def _check_connected(wheel):
    """Every strut node reaches the hub or the band; only boundary nodes end one strut."""
    mesh = wheel.mesh
    n = len(mesh.points)
    hub, tied, band = mesh.point_sets["HUB"], mesh.point_sets["STRUT_TREAD"], mesh.point_sets["TREAD"]
    # two virtual nodes: the rigid hub and the band (tied nodes follow its shells)
    a = list(wheel.struts[:, 0]) + [n] * len(hub) + [n + 1] * (len(tied) + len(band))
    b = list(wheel.struts[:, 1]) + list(hub) + list(tied) + list(band)
    graph = sp.coo_matrix((np.ones(len(a)), (a, b)), shape=(n + 2, n + 2))
    used = np.unique(wheel.struts)
    _, label = connected_components(graph, directed=False)
    assert len(np.unique(label[used])) == 1
    assert label[n] == label[n + 1]
    degree = np.bincount(wheel.struts.ravel(), minlength=n)
    boundary = np.zeros(n, bool)
    boundary[hub[hub < n]] = boundary[tied] = boundary[band] = True
    assert not np.any((degree[used] == 1) & ~boundary[used]), "a strut dangles"
    centre = np.array([0.0, 0.0, R_OUT + GEOMETRY["ground_gap"]])
    r = np.hypot(*(mesh.points[tied] - centre)[:, [0, 2]].T)
    np.testing.assert_allclose(r, R_OUT, rtol=1e-9)
    # the tied ends lie on the band's facets within the tie's tolerance (5 % of an edge)
    edge = 2 * np.pi * R_OUT / len(np.unique(np.round(np.arctan2(*(mesh.points[band] - centre)[:, [0, 2]].T), 9)))
    sagitta = R_OUT * (1 - np.cos(edge / (2 * R_OUT)))
    assert sagitta < 0.05 * edge


@pytest.mark.parametrize("arrangement", ["cylindrical", "cartesian"])
@pytest.mark.parametrize("name", ["fcc", "hexagonal"])
def test_wheel_is_connected_and_tied(arrangement, name):
    _check_connected(build_lattice_wheel(NARROW, [CELLS[name]], arrangement))


def test_cartesian_hub_centroid_is_the_axis():
    """Clipping leaves the hub ring unsymmetric; the centring node restores the spin axis."""
    wheel = build_lattice_wheel(NARROW, [CELLS["hexagonal"]], "cartesian")
    hub = wheel.mesh.points[wheel.mesh.point_sets["HUB"]]
    np.testing.assert_allclose(hub.mean(axis=0), [0.0, 0.0, R_OUT + GEOMETRY["ground_gap"]], atol=1e-12)
    assert wheel.centring_node is not None and wheel.centring_node not in wheel.struts


def test_cartesian_clipping_leaves_no_short_strut():
    cell = lt.cubic(0.03, 3.5e-4)
    wheel = build_lattice_wheel(GEOMETRY, [cell], "cartesian")
    assert wheel.strut_lengths().min() >= 0.25 * 0.03 * (1 - 1e-9)


def test_graded_wheel_one_cell_per_layer_shares_its_interface():
    cells = [lt.cubic(0.025, 4e-4), CELLS["fcc"]]
    wheel = build_lattice_wheel(NARROW, cells, "cylindrical")
    assert set(np.unique(wheel.strut_layer)) == {0, 1}
    assert wheel.counts[0]["n_theta"] == wheel.counts[1]["n_theta"]
    _check_connected(wheel)
    names = {name.split("_")[0] for name in wheel.strut_names}
    assert names == {"S1", "S2"}


def test_bad_wheels_are_refused():
    with pytest.raises(ValueError, match="arrangement 'polar'"):
        build_lattice_wheel(GEOMETRY, [CELLS["fcc"]], "polar")
    with pytest.raises(ValueError, match="graded .* cylindrical"):
        build_lattice_wheel(GEOMETRY, [CELLS["fcc"]] * 2, "cartesian")
    with pytest.raises(ValueError, match="layer 1 is .* larger"):
        build_lattice_wheel(GEOMETRY, [lt.cubic(0.2, 1e-3)], "cylindrical")


def test_struts_split_into_elements_on_a_half_sine_bow():
    """Four elements per strut: the same struts and end sets, inner nodes off the chord by
    ``a0 sin(pi s)`` normal to it, element sets holding every element of their struts."""
    cell = lt.cubic(0.03, 3.5e-4)
    one = build_lattice_wheel(GEOMETRY, [cell], "cylindrical", (64, 8))
    four = build_lattice_wheel(GEOMETRY, [cell], "cylindrical", (64, 8), segments=4, imperfection=1e-3)
    assert len(four.strut_ends) == len(one.struts) and len(four.struts) == 4 * len(one.struts)
    assert np.array_equal(four.strut_ends, one.struts)
    for name in ("HUB", "TREAD", "STRUT_TREAD"):
        assert np.array_equal(four.mesh.point_sets[name], one.mesh.point_sets[name])
    assert four.whole_strut_lengths() == pytest.approx(one.strut_lengths(), rel=1e-12)
    p = four.mesh.points
    a, b = p[four.strut_ends[:, 0]], p[four.strut_ends[:, 1]]
    chain = four.struts.reshape(-1, 4, 2)
    assert np.array_equal(chain[:, 0, 0], four.strut_ends[:, 0]) and np.array_equal(
        chain[:, -1, 1], four.strut_ends[:, 1]
    )
    assert np.array_equal(chain[:, 1:, 0], chain[:, :-1, 1])  # consecutive elements share their node
    length = np.linalg.norm(b - a, axis=1)
    for j, s in enumerate((0.25, 0.5, 0.75)):
        offset = p[chain[:, j, 1]] - (a + s * (b - a))
        assert np.linalg.norm(offset, axis=1) == pytest.approx(1e-3 * length * np.sin(np.pi * s), rel=1e-9)
        assert np.abs(np.einsum("ij,ij->i", offset, b - a)) == pytest.approx(0.0, abs=1e-15)
    members = np.sort(np.concatenate([m[0] for n, m in four.mesh.cell_sets.items() if n != "BAND"]))
    assert np.array_equal(members, np.arange(len(four.struts)))
    assert np.array_equal(four.strut_index, one.strut_index[four.element_strut])
    _check_connected(four)
    with pytest.raises(ValueError, match="segments must be a whole number >= 1"):
        build_lattice_wheel(GEOMETRY, [cell], "cylindrical", (64, 8), segments=0)
