"""The contact patch's area below the element size (solver/DECK.md, contact area).

The solver's ``contact_area`` is the part of each tread face where the deformed tread meets
the ground: the nodes' gaps (0 for a node that penetrates) interpolated bilinearly over the
face, less the reference tread's bulge beyond the face's chord (the sag of the Catmull-Rom
curve through the midpoints of the faces' sides across the tread, a parabola 4 sag t (1 - t)
round the circumference), counted where not positive and times the face's reference area.

Checks, on an elastic ring pressed on the frictionless ground (solver/bench/ring.py's
case: R 0.1 m, b 0.01 m, E 1 MPa, nu 0):
- the area the solver reports is that definition evaluated independently from the final node
  positions (brute-force sampling of each face, numpy), at three offsets of the node rows;
- the area grows with the load at every step of a load sweep on a mesh whose element (13.1
  mm) is wider than the patch, where the whole tributary areas of the touching nodes stay on
  one node row (their half-width is the same for every load).
"""

import math

import hertz_ring as ring
import numpy as np
import pandas as pd
import pytest
from wheel_model import wheel_mesh
from wsharness import run_ok


def _ring_faces(n_circ):
    """Tread stations of the ring: the node labels at y = -b/2 and +b/2, in angle order."""
    wheel = wheel_mesh(
        d_wheel=2 * ring.R,
        width=ring.WIDTH,
        d_hub=2 * ring.R_HUB,
        n_radial=8,
        n_circ=n_circ,
        n_axial=1,
        radial_ratio=1.3,
    )
    tread = np.asarray(wheel.mesh.point_sets["TREAD"])
    points = wheel.mesh.points[tread]
    angle = np.arctan2(points[:, 0], -(points[:, 2] - ring.R))
    order = np.lexsort((points[:, 1], angle))
    stations = tread[order].reshape(n_circ, 2)  # (station, y side), 0-based
    return stations


def _patch_area(nodes, n_circ, samples=4000):
    """The definition, by sampling: sum over tread faces of area * fraction(gap < 0)."""
    stations = _ring_faces(n_circ)
    table = nodes.set_index("label")
    ref = table.loc[stations.ravel() + 1, ["x0", "y0", "z0"]].to_numpy().reshape(n_circ, 2, 3)
    gap = (table.loc[stations.ravel() + 1, "z0"] + table.loc[stations.ravel() + 1, "uz"]).to_numpy()
    gap = np.maximum(gap.reshape(n_circ, 2), 0.0)  # a node that penetrates lies on the ground
    mid = ref.mean(axis=1)  # side midpoints (the ring's stations are the sides across the tread)
    t = (np.arange(samples) + 0.5) / samples
    area = 0.0
    for i in range(n_circ):
        j, jm, jp = (i + 1) % n_circ, (i - 1) % n_circ, (i + 2) % n_circ
        chord = mid[j] - mid[i]
        across = 0.5 * (ref[i, 1] - ref[i, 0] + ref[j, 1] - ref[j, 0])
        normal = np.cross(chord, across)
        normal /= np.linalg.norm(normal)
        centre = 0.5 * (mid[i] + mid[j]) - np.array([0.0, 0.0, ring.R])
        normal *= np.sign(normal @ centre)  # outward: away from the axle
        sag = ((mid[j] - mid[jm]) - (mid[jp] - mid[i])) @ normal / 16.0
        face = np.linalg.norm(chord) * np.linalg.norm(across)
        # the gap is the same along both y sides here (symmetric ring), so s drops out
        g = (1 - t) * gap[i].mean() + t * gap[j].mean() - 4.0 * sag * t * (1 - t)
        area += face * np.mean(g <= 0.0)
    return area


@pytest.mark.parametrize("offset", [0.0, 0.25, 0.5])
def test_patch_area_is_its_definition(tmp_path, wheelsim, offset):
    """At three offsets of the node rows on a mesh whose element (9.8 mm) is wider than Hertz's
    6 mm half-width, the reported area is the definition evaluated from the node positions."""
    n_circ = 64
    run = run_ok(wheelsim, ring.press_deck(n_circ, 0.006, tmp_path, offset), timeout=600)
    area = pd.read_csv(run.outdir / "history.csv").contact_area.iloc[-1]
    assert run.summary()["settle_force_balance"] == pytest.approx(1.0, abs=0.01), "not at rest"
    expected = _patch_area(run.nodes(), n_circ)
    assert area == pytest.approx(expected, rel=2e-3), f"offset {offset}: solver {area:.6g}, definition {expected:.6g}"


def test_patch_area_grows_with_the_load_below_the_element_size(tmp_path, wheelsim):
    """Four loads (Hertz half-widths 4.5 to 7.5 mm) on 13.1 mm elements: the patch area rises
    at every step, while the touching nodes' whole tributary areas do not move."""
    n_circ, halves = 48, [0.0045, 0.0055, 0.0065, 0.0075]
    chord = 2 * ring.R * math.sin(math.pi / n_circ)
    patch, nodal = [], []
    for a in halves:
        run = run_ok(wheelsim, ring.press_deck(n_circ, a, tmp_path / f"a{a * 1e4:.0f}"), timeout=600)
        assert run.summary()["settle_force_balance"] == pytest.approx(1.0, abs=0.01), "not at rest"
        patch.append(pd.read_csv(run.outdir / "history.csv").contact_area.iloc[-1])
        nodes = run.nodes()
        nodal.append(int((nodes.z0 + nodes.uz < 0.0).sum()) * chord * ring.WIDTH / 2)
    assert len(set(nodal)) == 1, f"tributary areas moved with the load: {nodal}"
    steps = np.diff(patch)
    assert np.all(steps > 0.0), f"patch areas {patch} (m^2) do not rise with the load"
