"""Static stiffness of the wheel core by wheelsim, by CalculiX and by hand; a block's finite strain.

Independent evidence for the size of the campaign's objectives: the same annulus (the
campaign's structured core, ``lunarwheel.component.mesh.build_wheel_mesh``, hub nodes
clamped, tread nodes moved rigidly) in

- wheelsim: explicit, run to rest with mass-proportional damping (dynamic relaxation),
  reactions from ``nodes.csv``;
- CalculiX (``ccx``, Debian ``calculix-ccx``): linear static, C3D8I (incompatible-mode
  hexahedra, the element wheelsim's hexahedron follows), the same orthotropic constants on
  a cylindrical orientation;
- closed forms of the orthotropic annulus between a rigid hub (r_i) and a rigid tread (r_o),
  width b:

  torsion (tread turned by theta about the axle; the plane field u_theta = r phi(r) is exact,
  the free side faces carry no stress): tau = T / (2 pi r^2 b) = G_rt r phi',
  K_T = 4 pi b G_rt / (r_i^-2 - r_o^-2);

  lateral (tread moved by delta along the axle): the antiplane field u_y(r) gives
  K_L = 2 pi b G_ry / ln(r_o / r_i). It is kinematically admissible but leaves shear on the
  free side faces, so it is an upper bound of the true stiffness (minimum potential energy).

The campaign's cylindrical axes map the design's z, x, y onto radial, circumferential,
axial, so G_rt = G_zx and G_ry = G_yz (``lunarwheel.component.deck``).

``--block`` compresses one hexahedron uniaxially by 5 % in wheelsim and in CalculiX with
NLGEOM (St Venant-Kirchhoff: S = C : E, Green-Lagrange E), beside the closed forms of the
two laws: corotational linear in the stretch, P = E (lambda - 1); St Venant-Kirchhoff,
P = E lambda (lambda^2 - 1) / 2 (uniaxial stress, nominal stress P on the reference area).

Usage::

    nice -n 10 .venv/bin/python solver/bench/static_stiffness.py [--mesh 2 86 10] [--fine 6 172 20] \
        [--block] [--press] [--patch 185.6 90.7]

``--patch F T`` loads the banded wheel's contact patch (hub clamped) by F along the axle
and T / r_o forward, in both solvers; ``--press`` pushes the bare core's hub onto a
frictionless rigid ground by 1, 2 and 3 mm, in wheelsim and in CalculiX with and without
NLGEOM.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "workflow"))

from lunarwheel.cells.tradeoffs_thesis import thesis_tradeoffs  # noqa: E402
from lunarwheel.component.mesh import build_wheel_mesh  # noqa: E402

__all__ = [
    "GEOMETRY",
    "mt_constants",
    "hand_stiffness",
    "wheelsim_stiffness",
    "calculix_stiffness",
    "block_compression",
    "ccx_available",
]

GEOMETRY = {"D_w": 0.61, "b_w": 0.254, "D_h": 0.3, "ground_gap": 0.0005}
WHEELSIM = REPO / "solver" / "build" / "wheelsim"
# Imposed motions: small enough that both solvers stay linear (strains about 1e-4).
LATERAL_DELTA = 1.0e-5  # m
TORSION_THETA = 1.0e-4  # rad


def mt_constants(name: str = "MT") -> dict:
    """Solver constants (axes 1 radial, 2 circumferential, 3 axial) of a Table 6-4 design."""
    row = thesis_tradeoffs().set_index("tradeoff").loc[name]
    return {
        "E1": row["E_zz"], "E2": row["E_xx"], "E3": row["E_yy"],
        "G12": row["G_zx"], "G23": row["G_xy"], "G31": row["G_yz"],
        "nu12": row["nu_zx"], "nu23": row["nu_xy"], "nu31": row["nu_yz"],
    }  # fmt: skip


def hand_stiffness(constants: dict, geometry: dict = GEOMETRY) -> dict:
    """Closed forms of the clamped annulus: ``K_T`` (N m/rad, exact), ``K_L`` (N/m, upper bound)."""
    ri, ro, b = geometry["D_h"] / 2, geometry["D_w"] / 2, geometry["b_w"]
    return {
        "K_T": 4 * math.pi * b * constants["G12"] / (ri**-2 - ro**-2),
        "K_L": 2 * math.pi * b * constants["G31"] / math.log(ro / ri),
    }


def _num(value) -> str:
    """Shortest text that reads back as the same float64 (both solvers parse it)."""
    return repr(float(value))


def _mesh(divisions):
    mesh = build_wheel_mesh(GEOMETRY, *divisions, layers=1, band=False)
    centre = np.array([0.0, 0.0, GEOMETRY["D_w"] / 2 + GEOMETRY["ground_gap"]])
    return mesh.points, mesh.cells[0].data, mesh.point_sets["HUB"], mesh.point_sets["TREAD"], centre


def _mesh_text(points, hexes, sets, per_node=()) -> str:
    """Abaqus text both solvers read: nodes, C3D8I elements, node sets (labels from 1)."""
    lines = ["*NODE"] + [f"{i + 1}, {_num(x)}, {_num(y)}, {_num(z)}" for i, (x, y, z) in enumerate(points)]
    lines.append("*ELEMENT, TYPE=C3D8I, ELSET=CORE")
    lines += [f"{e + 1}, " + ", ".join(str(n + 1) for n in h) for e, h in enumerate(hexes)]
    for name, members in sets.items():
        lines.append(f"*NSET, NSET={name}")
        labels = [str(n + 1) for n in members]
        lines += [", ".join(labels[i : i + 16]) for i in range(0, len(labels), 16)]
    for n in per_node:  # one-node sets for wheelsim's per-node boundary conditions
        lines += [f"*NSET, NSET=N{n + 1}", str(n + 1)]
    return "\n".join(lines) + "\n"


def _tread_motion(kind, points, tread, centre):
    """Imposed displacement of each tread node: rigid lateral shift or rigid turn about y."""
    if kind == "lateral":
        u = np.zeros((len(tread), 3))
        u[:, 1] = LATERAL_DELTA
        return u
    rel = points[tread] - centre
    c, s = math.cos(TORSION_THETA), math.sin(TORSION_THETA)
    # rotation by +theta about +y: x' = c x + s z, z' = -s x + c z
    turned = np.column_stack([c * rel[:, 0] + s * rel[:, 2], rel[:, 1], -s * rel[:, 0] + c * rel[:, 2]])
    return turned - rel


def _reaction(kind, points, tread, rf, centre) -> float:
    """Lateral force (N) or torque about +y (N m) of the tread reactions."""
    if kind == "lateral":
        return float(rf[:, 1].sum())
    rel = points[tread] - centre
    return float((rel[:, 2] * rf[:, 0] - rel[:, 0] * rf[:, 2]).sum())


def _relaxation(constants, density, divisions):
    """Ramp, total time and damping (s, s, 1/s) that bring the annulus to rest."""
    thickness = (GEOMETRY["D_w"] - GEOMETRY["D_h"]) / 2
    crossing = thickness / math.sqrt(min(constants["G12"], constants["G31"]) / density)
    return 20 * crossing, 120 * crossing, math.pi / crossing


def wheelsim_stiffness(kind, divisions, constants, workdir, solver=WHEELSIM, density=1000.0) -> float:
    """Static stiffness of the clamped annulus in wheelsim: N/m (lateral) or N m/rad (torsion)."""
    points, hexes, hub, tread, centre = _mesh(divisions)
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    per_node = tread if kind == "torsion" else ()
    (workdir / "mesh.inp").write_text(_mesh_text(points, hexes, {"HUB": hub, "TREAD": tread}, per_node))
    c = constants
    ramp, total, damping = _relaxation(constants, density, divisions)
    lines = [
        "*INCLUDE, INPUT=mesh.inp",
        "*MATERIAL, NAME=CORE, TYPE=ORTHOTROPIC",
        _ws_material(c, density),
        f"*SOLID SECTION, ELSET=CORE, MATERIAL=CORE, AXES=CYLINDRICAL, AXIS_X=0.0, AXIS_Z={_num(centre[2])}",
        "*BOUNDARY, NSET=HUB, DOFS=123",
    ]
    u = _tread_motion(kind, points, tread, centre)
    if kind == "lateral":
        lines += [
            "*BOUNDARY, NSET=TREAD, DOFS=13",
            f"*BOUNDARY, NSET=TREAD, DOFS=2, VALUE={_num(LATERAL_DELTA)}, RAMP={_num(ramp)}",
        ]
    else:
        for n, un in zip(tread, u, strict=True):
            lines += [
                f"*BOUNDARY, NSET=N{n + 1}, DOFS={a + 1}, VALUE={_num(un[a])}, RAMP={_num(ramp)}" for a in range(3)
            ]
    lines += [
        f"*CONTROL, SETTLE_TIME={_num(total)}, DRIVE_TIME=0.0, DAMPING={_num(damping)}",
        f"*OUTPUT, HISTORY_DT={_num(total / 10)}, NODES=YES",
    ]
    nodes = _run_wheelsim(solver, workdir, lines)
    rf = nodes.loc[tread + 1, ["rfx", "rfy", "rfz"]].to_numpy()
    # nodes.csv's rf, like CalculiX's RF, is the force the support applies to the node: it
    # points along the imposed motion
    motion = LATERAL_DELTA if kind == "lateral" else TORSION_THETA
    return _reaction(kind, points, tread, rf, centre) / motion


def ccx_available() -> bool:
    """Whether CalculiX's ``ccx`` is on the PATH."""
    return shutil.which("ccx") is not None


def _ws_material(constants, density) -> str:
    """The data line of wheelsim's orthotropic ``*MATERIAL`` (solver/DECK.md order)."""
    names = ("E1", "E2", "E3", "G12", "G23", "G31", "nu12", "nu23", "nu31")
    return ", ".join(_num(v) for v in [*(constants[k] for k in names), density])


def _ccx_material(constants) -> list[str]:
    c = constants
    nu13 = c["nu31"] * c["E1"] / c["E3"]  # Abaqus/CalculiX give nu_13; the deck gives nu_31
    return [
        "*MATERIAL, NAME=CORE",
        "*ELASTIC, TYPE=ENGINEERING CONSTANTS",
        ", ".join(_num(c[k]) if k else _num(nu13) for k in ("E1", "E2", "E3", "nu12", None, "nu23", "G12", "G31")),
        _num(c["G23"]),
    ]


def _run_wheelsim(solver, workdir: Path, lines: list[str]) -> pd.DataFrame:
    """Write ``lines`` as ``workdir/deck.inp``, run wheelsim there and return its nodes.csv
    (by label); a failed run raises with the solver's message."""
    (workdir / "deck.inp").write_text("\n".join(lines) + "\n")
    done = subprocess.run([str(solver), "deck.inp", "-o", "."], cwd=workdir, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"wheelsim on {workdir / 'deck.inp'}: exit {done.returncode}: {done.stderr.strip()}")
    return pd.read_csv(workdir / "nodes.csv").set_index("label").sort_index()


def _run_ccx(workdir: Path, job: str) -> str:
    done = subprocess.run(
        ["ccx", "-i", job], cwd=workdir, capture_output=True, text=True, env={**os.environ, "OMP_NUM_THREADS": "1"}
    )
    if done.returncode != 0 or "Job finished" not in done.stdout:
        raise RuntimeError(f"ccx on {workdir / job}.inp: exit {done.returncode}: {done.stdout[-500:]}")
    return (workdir / f"{job}.dat").read_text()


def _dat_block(text: str, title: str) -> np.ndarray:
    """Numeric rows of the last block of a ``.dat`` file whose header starts with ``title``."""
    rows, current = [], None
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith(title):
            current = []
            rows = current
            continue
        if current is None or not stripped:
            continue
        try:
            current.append([float(p) for p in stripped.split()])
        except ValueError:  # the next header
            current = None
    return np.array(rows)


def calculix_stiffness(kind, divisions, constants, workdir) -> float:
    """Static stiffness of the clamped annulus in CalculiX (C3D8I, linear)."""
    points, hexes, hub, tread, centre = _mesh(divisions)
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "mesh.inp").write_text(_mesh_text(points, hexes, {"HUB": hub, "TREAD": tread}))
    # cylindrical orientation: axis from a to b (+y through the hub centre); local 1 radial,
    # 2 tangential, 3 axial, as wheelsim's CYLINDRICAL axes
    a, b = centre, centre + np.array([0.0, 1.0, 0.0])
    lines = ["*INCLUDE, INPUT=mesh.inp", "*ORIENTATION, NAME=CYL, SYSTEM=CYLINDRICAL"]
    lines.append(", ".join(_num(v) for v in (*a, *b)))
    lines += _ccx_material(constants)
    lines += [
        "*SOLID SECTION, ELSET=CORE, MATERIAL=CORE, ORIENTATION=CYL",
        "*STEP",
        "*STATIC",
        "*BOUNDARY",
        "HUB, 1, 3",
    ]
    u = _tread_motion(kind, points, tread, centre)
    for n, un in zip(tread, u, strict=True):
        # CalculiX reads at most 20 characters per number: 13 significant digits
        lines += [f"{n + 1}, {d + 1}, {d + 1}, {un[d]:.12e}" for d in range(3)]
    lines += ["*NODE PRINT, NSET=TREAD", "RF", "*END STEP"]
    (workdir / "annulus.inp").write_text("\n".join(lines) + "\n")
    table = _dat_block(_run_ccx(workdir, "annulus"), "forces (fx,fy,fz)")
    order = {int(label) - 1: i for i, label in enumerate(table[:, 0])}
    rf = table[[order[n] for n in tread], 1:4]
    motion = LATERAL_DELTA if kind == "lateral" else TORSION_THETA
    return _reaction(kind, points, tread, rf, centre) / motion


def block_compression(workdir, strain=0.05, young=1.0e6, poisson=0.3, density=1000.0, solver=WHEELSIM) -> dict:
    """One cube (edge 0.1 m) on rollers compressed uniaxially by ``strain``: the compressive
    nominal stress over E in wheelsim, in CalculiX NLGEOM (if present) and by the two
    closed forms."""
    edge = 0.1
    corners = np.array([[x, y, z] for z in (0, edge) for y in (0, edge) for x in (0, edge)])
    order = [0, 1, 3, 2, 4, 5, 7, 6]  # Abaqus C3D8 order of the (x fastest) grid corners
    points = corners[order]
    sets = {
        "XMIN": np.flatnonzero(points[:, 0] == 0),
        "YMIN": np.flatnonzero(points[:, 1] == 0),
        "ZMIN": np.flatnonzero(points[:, 2] == 0),
        "ZMAX": np.flatnonzero(points[:, 2] == edge),
    }
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "mesh.inp").write_text(_mesh_text(points, np.arange(8)[None, :], sets))
    delta = -strain * edge
    stretch = 1.0 - strain
    crossing = edge / math.sqrt(young / density)
    ramp, total, damping = 40 * crossing, 160 * crossing, math.pi / crossing
    deck = [
        "*INCLUDE, INPUT=mesh.inp",
        "*MATERIAL, NAME=CORE, TYPE=ISOTROPIC",
        f"{_num(young)}, {_num(poisson)}, {_num(density)}",
        "*SOLID SECTION, ELSET=CORE, MATERIAL=CORE",
        "*BOUNDARY, NSET=XMIN, DOFS=1",
        "*BOUNDARY, NSET=YMIN, DOFS=2",
        "*BOUNDARY, NSET=ZMIN, DOFS=3",
        f"*BOUNDARY, NSET=ZMAX, DOFS=3, VALUE={_num(delta)}, RAMP={_num(ramp)}",
        f"*CONTROL, SETTLE_TIME={_num(total)}, DRIVE_TIME=0.0, DAMPING={_num(damping)}",
        f"*OUTPUT, HISTORY_DT={_num(total / 10)}, NODES=YES",
    ]
    nodes = _run_wheelsim(solver, workdir, deck)
    area = edge * edge
    result = {
        "strain": strain,
        "wheelsim": float(-nodes.loc[sets["ZMAX"] + 1, "rfz"].sum()) / area / young,
        "corotational_closed_form": 1.0 - stretch,
        "st_venant_kirchhoff_closed_form": stretch * (1.0 - stretch**2) / 2.0,
    }
    if ccx_available():
        lines = [
            "*INCLUDE, INPUT=mesh.inp",
            "*MATERIAL, NAME=CORE",
            "*ELASTIC",
            f"{_num(young)}, {_num(poisson)}",
            "*SOLID SECTION, ELSET=CORE, MATERIAL=CORE",
            "*STEP, NLGEOM, INC=100",
            "*STATIC",
            "0.05, 1.0",
            "*BOUNDARY",
            "XMIN, 1, 1",
            "YMIN, 2, 2",
            "ZMIN, 3, 3",
            f"ZMAX, 3, 3, {_num(delta)}",
            "*NODE PRINT, NSET=ZMAX, TOTALS=ONLY",
            "RF",
            "*END STEP",
        ]
        (workdir / "block.inp").write_text("\n".join(lines) + "\n")
        text = _run_ccx(workdir, "block")
        total_rf = _dat_block(text, "total force (fx,fy,fz)")
        result["calculix_nlgeom"] = -float(total_rf[-1][-1]) / area / young
    return result


def press_on_ground(
    divisions,
    constants,
    workdir,
    sink=(0.001, 0.002, 0.003),
    solver=WHEELSIM,
    density=1000.0,
    wheelsim=True,
    band=0.0,
):
    """The core's hub pushed down onto a frictionless rigid ground by each ``sink`` (m, beyond
    the ground gap): the hub's vertical force (N) in wheelsim (its corotational hexahedron,
    run to rest) and in CalculiX with NLGEOM (C3D8I, St Venant-Kirchhoff) and without it
    (linear), both on a stiff penalty (1e10 Pa/m). ``band`` > 0: with the steel tread band
    of that thickness on the core's outer nodes (wheelsim's band mass-scaled as in
    :func:`wheelsim_patch_response`)."""
    points, hexes, hub, tread, centre = _mesh(divisions)
    band_text, band_ws, band_ccx = "", [], []
    if band > 0:
        quads = build_wheel_mesh(GEOMETRY, *divisions, layers=1, band=True).cells[1].data
        band_text = "*ELEMENT, TYPE=S4, ELSET=BAND\n" + "".join(
            f"{len(hexes) + q + 1}, " + ", ".join(str(n + 1) for n in quad) + "\n" for q, quad in enumerate(quads)
        )
        band_ws = [
            "*MATERIAL, NAME=STEEL, TYPE=ISOTROPIC",
            "2e11, 0.3, 7850.0",
            f"*SHELL SECTION, ELSET=BAND, MATERIAL=STEEL, THICKNESS={_num(band)}",
        ]
        band_ccx = ["*MATERIAL, NAME=STEEL", "*ELASTIC", "2e11, 0.3", "*SHELL SECTION, ELSET=BAND, MATERIAL=STEEL"]
        band_ccx.append(_num(band))
    low = tread[points[tread, 2] < 0.05]  # the tread nodes that can reach the ground
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    gap = GEOMETRY["ground_gap"]
    penalty = 1.0e10
    out = {"sink": list(sink), "wheelsim": [], "calculix_nlgeom": [], "calculix_linear": []}
    # wheelsim: hub nodes prescribed, tread nodes in contact with the plane z = 0
    (workdir / "mesh.inp").write_text(_mesh_text(points, hexes, {"HUB": hub, "TREAD": tread}) + band_text)
    ramp, total, damping = _relaxation(constants, density, divisions)
    scaling = ""
    if band > 0:
        ramp, total = 4 * ramp, 4 * total
        scaling = ", DT=5e-5, MASS_SCALING=CONVENTIONAL, MAX_ADDED_MASS=1e6"
    c = constants
    for d in sink if wheelsim else ():
        run = workdir / f"ws_{d * 1e3:g}mm"
        run.mkdir(exist_ok=True)
        (run / "mesh.inp").write_text((workdir / "mesh.inp").read_text())
        lines = [
            "*INCLUDE, INPUT=mesh.inp",
            "*MATERIAL, NAME=CORE, TYPE=ORTHOTROPIC",
            _ws_material(c, density),
            f"*SOLID SECTION, ELSET=CORE, MATERIAL=CORE, AXES=CYLINDRICAL, AXIS_X=0.0, AXIS_Z={_num(centre[2])}",
            *band_ws,
            "*BOUNDARY, NSET=HUB, DOFS=12",
            f"*BOUNDARY, NSET=HUB, DOFS=3, VALUE={_num(-(gap + d))}, RAMP={_num(ramp)}",
            f"*GROUND, Z=0.0, MU=0.0, PENALTY={_num(penalty)}",
            "*CONTACT, NSET=TREAD",
            f"*CONTROL, SETTLE_TIME={_num(total)}, DRIVE_TIME=0.0, DAMPING={_num(damping)}, EQUILIBRIUM_CHECK=NO"
            + scaling,
            f"*OUTPUT, HISTORY_DT={_num(total / 10)}, NODES=YES",
        ]
        nodes = _run_wheelsim(solver, run, lines)
        out["wheelsim"].append(-float(nodes.loc[hub + 1, "rfz"].sum()))
    if not ccx_available():
        return out
    # CalculiX: a stiff ground block under the patch, its top face the master surface
    ground = np.array([[x, y, z] for z in (-0.05, 0.0) for y in (-0.2, 0.2) for x in (-0.15, 0.15)])[
        [0, 1, 3, 2, 4, 5, 7, 6]
    ]
    first = len(points)
    text = _mesh_text(np.vstack([points, ground]), hexes, {"HUB": hub, "LOW": low, "GBOT": first + np.arange(4)})
    text += band_text
    ground_label = len(hexes) + (band_text.count("\n") - 1 if band_text else 0) + 1
    text += (
        f"*ELEMENT, TYPE=C3D8, ELSET=GROUND\n{ground_label}, " + ", ".join(str(first + i + 1) for i in range(8)) + "\n"
    )
    (workdir / "ground_mesh.inp").write_text(text)
    a, b = centre, centre + np.array([0.0, 1.0, 0.0])
    # slave surface: the outer faces (S5: nodes 3, 7, 8, 4) of the outermost hexahedra near
    # the bottom, so that CalculiX's linear pressure-overclosure slope is a pressure per
    # penetration like wheelsim's PENALTY
    outer = [e for e, h in enumerate(hexes) if set(h[[2, 3, 6, 7]]) <= set(low)]
    for nlgeom in (True, False):
        job = "press_nlgeom" if nlgeom else "press_linear"
        lines = [
            "*INCLUDE, INPUT=ground_mesh.inp",
            "*ORIENTATION, NAME=CYL, SYSTEM=CYLINDRICAL",
            ", ".join(_num(v) for v in (*a, *b)),
            *_ccx_material(constants),
            "*MATERIAL, NAME=RIGID",
            "*ELASTIC",
            "2e14, 0.0",
            "*SOLID SECTION, ELSET=CORE, MATERIAL=CORE, ORIENTATION=CYL",
            "*SOLID SECTION, ELSET=GROUND, MATERIAL=RIGID",
            *band_ccx,
            "*SURFACE, NAME=SGROUND, TYPE=ELEMENT",
            f"{ground_label}, S2",
            "*SURFACE, NAME=STREAD, TYPE=ELEMENT",
            *(f"{e + 1}, S5" for e in outer),
            "*CONTACT PAIR, INTERACTION=SI, TYPE=NODE TO SURFACE",
            "STREAD, SGROUND",
            "*SURFACE INTERACTION, NAME=SI",
            "*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR",
            f"{penalty:.12e}",
            "*BOUNDARY",
            "GBOT, 1, 3",
            "HUB, 1, 2",
        ]
        for d in sink:
            lines += [
                "*STEP" + (", NLGEOM" if nlgeom else "") + ", INC=1000",
                "*STATIC",
                "0.1, 1.0",
                "*BOUNDARY",
                f"HUB, 3, 3, {-(gap + d):.12e}",
                "*NODE PRINT, NSET=HUB, TOTALS=ONLY",
                "RF",
                "*END STEP",
            ]
        (workdir / f"{job}.inp").write_text("\n".join(lines) + "\n")
        dat = _run_ccx(workdir, job)
        # one total per increment; each step (one sink) lasts 1.0, so a step ends at time k
        ends = {}
        for block in dat.split("total force (fx,fy,fz)")[1:]:
            lines_ = block.splitlines()
            time_ = float(lines_[0].split("time")[-1])
            numbers = next(line.split() for line in lines_[1:] if line.strip())
            ends[round(time_, 9)] = -float(numbers[2])
        totals = [ends[float(k)] for k in range(1, len(sink) + 1)]
        out["calculix_nlgeom" if nlgeom else "calculix_linear"] = totals
    return out


def _patch_case(divisions, band, patch):
    mesh = build_wheel_mesh(GEOMETRY, *divisions, layers=1, band=band > 0)
    points, hexes = mesh.points, mesh.cells[0].data
    hub, tread = mesh.point_sets["HUB"], mesh.point_sets["TREAD"]
    centre = np.array([0.0, 0.0, GEOMETRY["D_w"] / 2 + GEOMETRY["ground_gap"]])
    bottom = tread[(np.abs(points[tread, 0]) <= patch) & (points[tread, 2] < centre[2])]
    text = _mesh_text(points, hexes, {"HUB": hub, "PATCH": bottom})
    if band > 0:
        quads = mesh.cells[1].data
        text += "*ELEMENT, TYPE=S4, ELSET=BAND\n" + "".join(
            f"{len(hexes) + q + 1}, " + ", ".join(str(n + 1) for n in quad) + "\n" for q, quad in enumerate(quads)
        )
    return points, hub, bottom, centre, text


def _patch_deflections(points, bottom, centre, u) -> dict:
    rel = points[bottom] - centre
    # turn about +y of each node: (rel x u)_y / |rel|^2 in the x-z plane
    turn = (rel[:, 2] * u[:, 0] - rel[:, 0] * u[:, 2]) / (rel[:, 0] ** 2 + rel[:, 2] ** 2)
    return {
        "patch_nodes": len(bottom),
        "vertical_deflection": float(u[:, 2].mean()),
        "lateral_deflection": float(u[:, 1].mean()),
        "torsional_deflection": float(turn.mean()),
    }


def calculix_patch_response(
    divisions, constants, workdir, lateral_force, torque, band=0.0005, patch=0.023, vertical_force=0.0
) -> dict:
    """The wheel's hub clamped and its contact patch loaded, in CalculiX (linear static):
    ``lateral_force`` (N, along the axle) and the force ``torque`` / r_o (N, forward) spread
    evenly over the tread nodes within ``patch`` (m) of the bottom line; the core as above
    and, when ``band`` > 0, the steel tread band (S4 shells of that thickness, E 200 GPa,
    nu 0.3, on the core's outer nodes, as the campaign's shared-node band). Returns the
    patch nodes' mean lateral displacement (m) and mean turn about the axle (rad): what the
    campaign's ``lateral_deflection`` and ``torsional_deflection`` measure (solver/DECK.md)."""
    points, hub, bottom, centre, text = _patch_case(divisions, band, patch)
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "mesh.inp").write_text(text)
    a, b = centre, centre + np.array([0.0, 1.0, 0.0])
    lines = [
        "*INCLUDE, INPUT=mesh.inp",
        "*ORIENTATION, NAME=CYL, SYSTEM=CYLINDRICAL",
        ", ".join(_num(v) for v in (*a, *b)),
        *_ccx_material(constants),
        "*SOLID SECTION, ELSET=CORE, MATERIAL=CORE, ORIENTATION=CYL",
    ]
    if band > 0:
        lines += [
            "*MATERIAL, NAME=STEEL",
            "*ELASTIC",
            "2e11, 0.3",
            "*SHELL SECTION, ELSET=BAND, MATERIAL=STEEL",
            _num(band),
        ]
    n = len(bottom)
    ro = GEOMETRY["D_w"] / 2
    lines += ["*STEP", "*STATIC", "*BOUNDARY", "HUB, 1, 3", "*CLOAD"]
    lines += [f"PATCH, 2, {lateral_force / n:.12e}", f"PATCH, 1, {torque / ro / n:.12e}"]
    lines += [f"PATCH, 3, {vertical_force / n:.12e}"]
    lines += ["*NODE PRINT, NSET=PATCH", "U", "*END STEP"]
    (workdir / "patch.inp").write_text("\n".join(lines) + "\n")
    table = _dat_block(_run_ccx(workdir, "patch"), "displacements (vx,vy,vz)")
    order = {int(label) - 1: i for i, label in enumerate(table[:, 0])}
    u = table[[order[n] for n in bottom], 1:4]
    return _patch_deflections(points, bottom, centre, u)


def wheelsim_patch_response(
    divisions,
    constants,
    workdir,
    lateral_force,
    torque,
    band=0.0005,
    patch=0.023,
    solver=WHEELSIM,
    density=1000.0,
    vertical_force=0.0,
) -> dict:
    """:func:`calculix_patch_response` in wheelsim, run to rest. The band is mass-scaled
    conventionally to a step of 5e-5 s (a static answer does not see the mass), which slows
    its modes: the banded wheel relaxes four times longer than the bare core."""
    points, hub, bottom, centre, text = _patch_case(divisions, band, patch)
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "mesh.inp").write_text(text)
    c = constants
    ramp, total, damping = _relaxation(constants, density, divisions)
    if band > 0:
        ramp, total = 4 * ramp, 4 * total
    n = len(bottom)
    ro = GEOMETRY["D_w"] / 2
    lines = [
        "*INCLUDE, INPUT=mesh.inp",
        "*MATERIAL, NAME=CORE, TYPE=ORTHOTROPIC",
        _ws_material(c, density),
        f"*SOLID SECTION, ELSET=CORE, MATERIAL=CORE, AXES=CYLINDRICAL, AXIS_X=0.0, AXIS_Z={_num(centre[2])}",
    ]
    if band > 0:
        lines += [
            "*MATERIAL, NAME=STEEL, TYPE=ISOTROPIC",
            "2e11, 0.3, 7850.0",
            f"*SHELL SECTION, ELSET=BAND, MATERIAL=STEEL, THICKNESS={_num(band)}",
        ]
    lines += [
        "*BOUNDARY, NSET=HUB, DOFS=123",
        f"*CLOAD, NSET=PATCH, DOF=2, FORCE={_num(lateral_force / n)}, RAMP={_num(ramp)}",
        f"*CLOAD, NSET=PATCH, DOF=1, FORCE={_num(torque / ro / n)}, RAMP={_num(ramp)}",
        f"*CLOAD, NSET=PATCH, DOF=3, FORCE={_num(vertical_force / n)}, RAMP={_num(ramp)}",
        f"*CONTROL, SETTLE_TIME={_num(total)}, DRIVE_TIME=0.0, DAMPING={_num(damping)}, DT=5e-5, "
        "MASS_SCALING=CONVENTIONAL, MAX_ADDED_MASS=1e6",
        f"*OUTPUT, HISTORY_DT={_num(total / 10)}, NODES=YES",
    ]
    nodes = _run_wheelsim(solver, workdir, lines)
    u = nodes.loc[bottom + 1, ["ux", "uy", "uz"]].to_numpy()
    return _patch_deflections(points, bottom, centre, u)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--mesh", type=int, nargs=3, default=[2, 86, 10], metavar=("RADIAL", "CIRC", "AXIAL"))
    parser.add_argument("--fine", type=int, nargs=3, metavar=("RADIAL", "CIRC", "AXIAL"), help="also CalculiX here")
    parser.add_argument("--design", default="MT", help="Table 6-4 design (default MT)")
    parser.add_argument("--block", action="store_true", help="also the block at 5 %% compression")
    parser.add_argument("--press", action="store_true", help="also the hub pressed onto the ground")
    parser.add_argument("--press-band", type=float, default=0.0, help="band thickness (m) of the pressed wheel")
    parser.add_argument(
        "--patch", type=float, nargs=2, metavar=("FORCE", "TORQUE"), help="also the banded wheel's loaded patch"
    )
    parser.add_argument("--keep", help="keep the run folders here")
    args = parser.parse_args(argv)
    constants = mt_constants(args.design)
    hand = hand_stiffness(constants)
    folder = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="static_stiffness_"))
    print(f"{args.design} core, clamped annulus, mesh {args.mesh} (radial, circumferential, axial)")
    for kind, key, unit in (("lateral", "K_L", "N/m"), ("torsion", "K_T", "N m/rad")):
        ws = wheelsim_stiffness(kind, args.mesh, constants, folder / f"ws_{kind}")
        line = f"{kind:8} wheelsim {ws:.5g} {unit}"
        if ccx_available():
            cx = calculix_stiffness(kind, args.mesh, constants, folder / f"ccx_{kind}")
            line += f" | CalculiX C3D8I {cx:.5g} (wheelsim {ws / cx - 1:+.2%})"
            if args.fine:
                fine = calculix_stiffness(kind, args.fine, constants, folder / f"ccx_{kind}_fine")
                line += f" | CalculiX {args.fine} {fine:.5g}"
        bound = "exact" if kind == "torsion" else "upper bound"
        line += f" | hand ({bound}) {hand[key]:.5g} (wheelsim {ws / hand[key] - 1:+.2%})"
        print(line, flush=True)
    if args.block:
        block = block_compression(folder / "block")
        print(
            f"block at {block['strain']:.0%} compression, nominal stress / E: wheelsim {block['wheelsim']:.5f}, "
            f"corotational closed form {block['corotational_closed_form']:.5f}, St Venant-Kirchhoff closed form "
            f"{block['st_venant_kirchhoff_closed_form']:.5f}"
            + (f", CalculiX NLGEOM {block['calculix_nlgeom']:.5f}" if "calculix_nlgeom" in block else "")
        )
    if args.patch:
        ws = wheelsim_patch_response(args.mesh, constants, folder / "ws_patch", *args.patch)
        line = f"patch loaded by {args.patch[0]:g} N lateral, {args.patch[1]:g} N m: wheelsim lateral " + (
            f"{ws['lateral_deflection']:.5g} m, turn {ws['torsional_deflection']:.5g} rad"
        )
        if ccx_available():
            cx = calculix_patch_response(args.mesh, constants, folder / "ccx_patch", *args.patch)
            line += f" | CalculiX lateral {cx['lateral_deflection']:.5g} m, turn {cx['torsional_deflection']:.5g} rad"
        print(line, flush=True)
    if args.press:
        press = press_on_ground(args.mesh, constants, folder / "press", band=args.press_band)
        for i, d in enumerate(press["sink"]):
            line = f"pressed {d * 1e3:g} mm beyond the gap: hub force wheelsim {press['wheelsim'][i]:.5g} N"
            if press["calculix_nlgeom"]:
                nl, lin = press["calculix_nlgeom"][i], press["calculix_linear"][i]
                line += (
                    f", CalculiX NLGEOM {nl:.5g} N (wheelsim {press['wheelsim'][i] / nl - 1:+.2%}), "
                    f"CalculiX linear {lin:.5g} N (wheelsim {press['wheelsim'][i] / lin - 1:+.2%})"
                )
            print(line, flush=True)
    if not args.keep:
        shutil.rmtree(folder)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (RuntimeError, ValueError, OSError, KeyError) as exc:  # bad input or a failed tool: one line
        print(f"static_stiffness.py: {exc}", file=sys.stderr)
        sys.exit(2)
