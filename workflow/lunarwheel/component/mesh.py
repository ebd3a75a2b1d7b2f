"""Structured mesh of the homogeneous wheel: hexahedral annulus plus optional tread band.

The wheel core is the annulus between the hub diameter D_h and the wheel diameter D_w,
width b_w along the axle (y), meshed with ``radial x circumferential x axial`` 8-node
hexahedra. The optional tread band is a layer of 4-node shells on the outer surface,
either sharing its nodes or, *tied*, on nodes of its own (``band_axial`` shells across the
width at the core's angles), which the deck ties to the core's outer faces: the thesis
wheel's band of 86 x 18 shells covers a core of 86 x 10 (section 6.1). Sets (names as the
deck uses them):

- ``CORE_L1`` .. ``CORE_Ln``: hexahedra of each radial material layer (L1 innermost),
  equal radial thickness; ``BAND``: the tread shells;
- ``HUB``: nodes on the inner surface (r = D_h/2), driven as one rigid body;
- ``TREAD``: nodes on the outer surface (r = D_w/2), the contact nodes: the band's own
  nodes when it is tied;
- tied band only: ``BAND_NODES`` (the band's nodes, the tie's slaves) and ``CORE`` (every
  hexahedron, the faces they are tied to).

Axes (Table 6-1): x forward, y along the axle, z up; the hub centre sits at
(0, 0, D_w/2 + gap) so the lowest tread node is ``gap`` above the ground z = 0. The outer
surface is the polygon through the tread nodes; every hexahedron has a positive Jacobian
(node order: circumferential, radial, axial as the local xi, eta, zeta).

Written with meshio 5.3.5 as Abaqus ``.inp`` (``C3D8R`` hexahedra, ``CAX4P`` quads),
the format wheelsim reads (solver/DECK.md).
"""

from __future__ import annotations

import hashlib
import io
import json

import meshio
import numpy as np

from ..atomic_io import write_bytes_atomic, write_json_atomic

__all__ = ["WheelGeometry", "wheel_geometry", "build_wheel_mesh", "mesh_text", "write_wheel_mesh"]


class WheelGeometry(dict):
    """Geometry in metres: ``D_w``, ``b_w``, ``D_h``, ``ground_gap``."""


def wheel_geometry(settings: dict, targets_path=None) -> WheelGeometry:
    """The wheel geometry from the config, or from the system stage's ``targets.json``.

    Raises
    ------
    ValueError
        If the targets file lacks a key or gives a non-positive size, or D_h >= D_w.
    """
    source = settings["geometry"]
    geometry = WheelGeometry(D_w=source["D_w"], b_w=source["b_w"], D_h=source["D_h"], ground_gap=source["ground_gap"])
    if source["source"] == "system":
        if targets_path is None:
            raise ValueError("geometry source 'system' needs the system stage's targets.json")
        with open(targets_path, encoding="utf-8") as stream:
            targets = json.load(stream)
        for key in ("D_w", "b_w", "D_h"):
            value = targets.get(key)
            if not isinstance(value, (int, float)) or not value > 0:
                raise ValueError(f"{targets_path}: key '{key}' must be a positive length (m), got {value!r}")
            geometry[key] = float(value)
    if not geometry["D_h"] < geometry["D_w"]:
        raise ValueError(f"hub diameter D_h = {geometry['D_h']} m must be below D_w = {geometry['D_w']} m")
    return geometry


def build_wheel_mesh(
    geometry: dict,
    radial: int,
    circumferential: int,
    axial: int,
    layers: int = 1,
    band: bool = False,
    band_axial: int | None = None,
) -> meshio.Mesh:
    """Build the wheel mesh (see the module docstring for layout and sets).

    Parameters
    ----------
    geometry : dict
        ``D_w``, ``b_w``, ``D_h`` (m) and ``ground_gap`` (m).
    radial, circumferential, axial : int
        Element divisions; ``radial`` must be a multiple of ``layers``.
    layers : int
        Radial material layers (element sets ``CORE_L1``..).
    band : bool
        Add the tread band shells (element set ``BAND``).
    band_axial : int, optional
        None: the band's shells share the core's outer nodes. Otherwise the band has nodes
        of its own, ``band_axial`` shells across the width (a tied band; needs ``band``).
    """
    if band_axial is not None and (not band or band_axial < 1):
        raise ValueError(f"a tied band needs band=True and band_axial >= 1, got band={band}, band_axial={band_axial}")
    if radial % layers:
        raise ValueError(f"radial divisions {radial} are not a multiple of layers {layers}")
    r_hub, r_out = geometry["D_h"] / 2.0, geometry["D_w"] / 2.0
    z_centre = r_out + geometry["ground_gap"]
    radii = np.linspace(r_hub, r_out, radial + 1)
    angles = 2.0 * np.pi * np.arange(circumferential) / circumferential  # 0 at the bottom
    ys = np.linspace(-geometry["b_w"] / 2.0, geometry["b_w"] / 2.0, axial + 1)

    # Node (i radial, j circumferential, k axial) -> index; theta measured from -z towards +x.
    rr, tt, yy = np.meshgrid(radii, angles, ys, indexing="ij")
    points = np.column_stack([(rr * np.sin(tt)).ravel(), yy.ravel(), (z_centre - rr * np.cos(tt)).ravel()])
    # Exact zeros at the bottom line so the ground gap is exactly the configured one.
    points[np.abs(points[:, 0]) < 1e-15, 0] = 0.0

    def node(i, j, k):
        return (i * circumferential + (j % circumferential)) * (axial + 1) + k

    i, j, k = np.meshgrid(np.arange(radial), np.arange(circumferential), np.arange(axial), indexing="ij")
    i, j, k = i.ravel(), j.ravel(), k.ravel()
    # xi = circumferential, eta = radial, zeta = axial: right-handed in (x, y, z).
    hexes = np.column_stack(
        [
            node(i, j, k),
            node(i, j + 1, k),
            node(i + 1, j + 1, k),
            node(i + 1, j, k),
            node(i, j, k + 1),
            node(i, j + 1, k + 1),
            node(i + 1, j + 1, k + 1),
            node(i + 1, j, k + 1),
        ]
    )
    per_layer = radial // layers
    layer_of = i // per_layer
    cells = [meshio.CellBlock("hexahedron", hexes)]
    cell_sets = {}
    n_blocks = 2 if band else 1
    for layer in range(layers):
        members = np.flatnonzero(layer_of == layer)
        cell_sets[f"CORE_L{layer + 1}"] = [members] + [np.array([], dtype=int)] * (n_blocks - 1)
    point_sets = {}
    if band and band_axial is not None:
        # The band's own nodes at the core's angles on the outer radius, band_axial + 1
        # across the width; the same corner order as the shared band's.
        first = len(points)
        band_ys = np.linspace(-geometry["b_w"] / 2.0, geometry["b_w"] / 2.0, band_axial + 1)
        tb, yb = np.meshgrid(angles, band_ys, indexing="ij")
        band_points = np.column_stack(
            [(r_out * np.sin(tb)).ravel(), yb.ravel(), (z_centre - r_out * np.cos(tb)).ravel()]
        )
        band_points[np.abs(band_points[:, 0]) < 1e-15, 0] = 0.0
        points = np.vstack([points, band_points])

        def band_node(j, k):
            return first + (j % circumferential) * (band_axial + 1) + k

        jb, kb = np.meshgrid(np.arange(circumferential), np.arange(band_axial), indexing="ij")
        jb, kb = jb.ravel(), kb.ravel()
        quads = np.column_stack(
            [band_node(jb, kb), band_node(jb, kb + 1), band_node(jb + 1, kb + 1), band_node(jb + 1, kb)]
        )
        point_sets["BAND_NODES"] = np.arange(first, len(points))
    elif band:
        jb, kb = np.meshgrid(np.arange(circumferential), np.arange(axial), indexing="ij")
        jb, kb = jb.ravel(), kb.ravel()
        # Outward normal: (axial) x (circumferential) order of the corners.
        quads = np.column_stack(
            [node(radial, jb, kb), node(radial, jb, kb + 1), node(radial, jb + 1, kb + 1), node(radial, jb + 1, kb)]
        )
    if band:
        cells.append(meshio.CellBlock("quad", quads))
        for name in list(cell_sets):
            cell_sets[name] = [cell_sets[name][0], np.array([], dtype=int)]
        cell_sets["BAND"] = [np.array([], dtype=int), np.arange(len(quads))]
    hub = np.array([node(0, jj, kk) for jj in range(circumferential) for kk in range(axial + 1)])
    if "BAND_NODES" in point_sets:
        # the band's nodes touch the ground; the core's outer faces carry them
        tread = point_sets["BAND_NODES"]
        cell_sets["CORE"] = [np.arange(len(hexes)), np.array([], dtype=int)]
    else:
        tread = np.array([node(radial, jj, kk) for jj in range(circumferential) for kk in range(axial + 1)])
    return meshio.Mesh(points, cells, point_sets={"HUB": hub, "TREAD": tread, **point_sets}, cell_sets=cell_sets)


def mesh_text(mesh: meshio.Mesh) -> str:
    """The Abaqus ``.inp`` text meshio writes for ``mesh``."""
    with io.BytesIO() as buffer:
        # meshio's abaqus writer takes a path or an open text stream.
        wrapper = io.TextIOWrapper(buffer, encoding="utf-8", newline="\n")
        meshio.abaqus.write(wrapper, mesh)
        wrapper.flush()
        text = buffer.getvalue().decode("utf-8")
        wrapper.detach()
    return text


def write_wheel_mesh(settings: dict, mesh_path, info_path, targets_path=None) -> dict:
    """Build the campaign's mesh, write ``mesh.inp`` and its description ``mesh.json``.

    ``mesh.json`` holds the geometry, the counts and the SHA-256 of the mesh text (the
    decks quote it, so an evaluation's deck hash covers the mesh it includes).
    """
    geometry = wheel_geometry(settings, targets_path)
    divisions = settings["mesh"]
    mesh = build_wheel_mesh(
        geometry,
        divisions["radial"],
        divisions["circumferential"],
        divisions["axial"],
        settings["layers"],
        settings["tread_band"]["enabled"],
        settings["tread_band"]["tied_axial"],
    )
    text = mesh_text(mesh)
    write_bytes_atomic(mesh_path, text.encode("utf-8"))
    info = {
        "geometry": dict(geometry),
        "hub_centre": [0.0, 0.0, geometry["D_w"] / 2.0 + geometry["ground_gap"]],
        "n_nodes": int(len(mesh.points)),
        "n_hexahedra": int(len(mesh.cells[0].data)),
        "n_shells": int(len(mesh.cells[1].data)) if len(mesh.cells) > 1 else 0,
        "layers": settings["layers"],
        "sha256": hashlib.sha256(text.encode("utf-8")).hexdigest(),
    }
    write_json_atomic(info_path, info)
    return info
