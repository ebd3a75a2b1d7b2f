"""Wheel mesh: closed-form volume, positive Jacobians, sets, placement, meshio round trip."""

import io

import meshio
import numpy as np
import pytest

from lunarwheel.component.mesh import build_wheel_mesh, mesh_text

GEOMETRY = {"D_w": 0.61, "b_w": 0.254, "D_h": 0.3, "ground_gap": 0.0005}


def _hex_volumes_and_jacobians(points, hexes):
    """Volume by 2x2x2 Gauss integration and the Jacobian determinant at each Gauss point."""
    g = 1.0 / np.sqrt(3.0)
    signs = np.array(
        [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1], [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]],
        dtype=float,
    )
    volumes = np.zeros(len(hexes))
    jacobians = []
    for xi in signs * g:
        dn = np.empty((8, 3))
        for a in range(3):
            others = [b for b in range(3) if b != a]
            dn[:, a] = signs[:, a] * np.prod(1 + signs[:, others] * xi[others], axis=1) / 8.0
        jac = np.einsum("eni,nj->eij", points[hexes], dn)
        det = np.linalg.det(jac)
        jacobians.append(det)
        volumes += det
    return volumes, np.array(jacobians)


@pytest.mark.parametrize("layers", [1, 6])
def test_volume_sets_and_jacobians(layers):
    radial, circ, axial = 6, 24, 3
    mesh = build_wheel_mesh(GEOMETRY, radial, circ, axial, layers, band=True)
    hexes = mesh.cells[0].data
    volumes, jacobians = _hex_volumes_and_jacobians(mesh.points, hexes)
    assert (jacobians > 0).all()
    # Exact volume of the polygonal annulus: b (n/2) sin(2 pi/n) (R^2 - r^2).
    exact = GEOMETRY["b_w"] * circ / 2 * np.sin(2 * np.pi / circ) * ((0.305) ** 2 - (0.15) ** 2)
    assert volumes.sum() == pytest.approx(exact, rel=1e-12)
    assert len(hexes) == radial * circ * axial
    assert sum(len(mesh.cell_sets[f"CORE_L{k}"][0]) for k in range(1, layers + 1)) == len(hexes)
    radius = np.hypot(mesh.points[:, 0], mesh.points[:, 2] - (0.305 + 0.0005))
    np.testing.assert_allclose(radius[mesh.point_sets["HUB"]], 0.15)
    np.testing.assert_allclose(radius[mesh.point_sets["TREAD"]], 0.305)
    assert len(mesh.point_sets["TREAD"]) == circ * (axial + 1)
    # The lowest tread node sits the configured gap above the ground z = 0.
    assert mesh.points[:, 2].min() == pytest.approx(0.0005, abs=1e-15)
    # Layers go outwards: every element of layer k+1 is further out than layer k's.
    centres = np.hypot(mesh.points[hexes].mean(axis=1)[:, 0], mesh.points[hexes].mean(axis=1)[:, 2] - 0.3055)
    for k in range(1, layers):
        inner = centres[mesh.cell_sets[f"CORE_L{k}"][0]].max()
        outer = centres[mesh.cell_sets[f"CORE_L{k + 1}"][0]].min()
        assert inner < outer


def test_band_normals_point_outwards():
    mesh = build_wheel_mesh(GEOMETRY, 2, 16, 2, 1, band=True)
    quads = mesh.cells[1].data
    p = mesh.points[quads]
    normal = np.cross(p[:, 1] - p[:, 0], p[:, 3] - p[:, 0])
    outward = p.mean(axis=1) - np.array([0.0, 0.0, 0.3055])
    outward[:, 1] = 0.0
    assert (np.einsum("ij,ij->i", normal, outward) > 0).all()


def test_inp_round_trip_through_meshio():
    mesh = build_wheel_mesh(GEOMETRY, 2, 12, 2, 1, band=True)
    text = mesh_text(mesh)
    assert "*ELEMENT, TYPE=C3D8" in text and "*ELEMENT, TYPE=CAX4P" in text and "*NSET, NSET=TREAD" in text
    back = meshio.read(io.StringIO(text), file_format="abaqus")
    np.testing.assert_allclose(back.points, mesh.points, rtol=0, atol=1e-15)
    assert back.cells[0].data.tolist() == mesh.cells[0].data.tolist()
    assert sorted(back.point_sets["HUB"].tolist()) == sorted(mesh.point_sets["HUB"].tolist())


def test_tied_band_has_its_own_nodes_on_the_core_surface():
    """The thesis wheel: a 2 x 86 x 10 core and a band of 86 x 18 shells on nodes of its
    own, all on the core's outer radius at the core's angles (so each lies on one of the
    core's outer faces, which the deck's *TIE binds it to), outward normals, and the band's
    nodes as the contact set TREAD."""
    mesh = build_wheel_mesh(GEOMETRY, 2, 86, 10, 1, band=True, band_axial=18)
    hexes, quads = mesh.cells[0].data, mesh.cells[1].data
    assert (len(hexes), len(quads)) == (1720, 1548)
    band = mesh.point_sets["BAND_NODES"]
    assert len(band) == 86 * 19 and np.array_equal(mesh.point_sets["TREAD"], band)
    assert not np.isin(band, hexes).any() and np.isin(quads, band).all()
    radius = np.hypot(mesh.points[band, 0], mesh.points[band, 2] - 0.3055)
    np.testing.assert_allclose(radius, 0.305, rtol=1e-14)
    # the band's angles are the core's outer nodes' angles: every band node lies on a
    # straight edge between two core nodes of the same angle, i.e. on a core face
    core_outer = np.setdiff1d(np.unique(hexes), mesh.point_sets["HUB"])
    core_outer = core_outer[
        np.isclose(np.hypot(mesh.points[core_outer, 0], mesh.points[core_outer, 2] - 0.3055), 0.305)
    ]

    def angle(nodes):
        return np.round(np.arctan2(mesh.points[nodes, 0], 0.3055 - mesh.points[nodes, 2]), 12)

    assert set(angle(band)) == set(angle(core_outer))
    assert set(np.round(mesh.points[band, 1], 12)) == set(np.round(np.linspace(-0.127, 0.127, 19), 12))
    assert len(mesh.cell_sets["CORE"][0]) == len(hexes) and len(mesh.cell_sets["BAND"][1]) == len(quads)
    p = mesh.points[quads]
    normal = np.cross(p[:, 1] - p[:, 0], p[:, 3] - p[:, 0])
    outward = p.mean(axis=1) - np.array([0.0, 0.0, 0.3055])
    outward[:, 1] = 0.0
    assert (np.einsum("ij,ij->i", normal, outward) > 0).all()
    # the band's area is the polygonal cylinder's: b_w x n x chord
    area = 0.5 * np.linalg.norm(np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 1]), axis=1).sum()
    assert area == pytest.approx(0.254 * 86 * 2 * 0.305 * np.sin(np.pi / 86), rel=1e-12)
    with pytest.raises(ValueError, match="tied band"):
        build_wheel_mesh(GEOMETRY, 2, 86, 10, 1, band=False, band_axial=18)
