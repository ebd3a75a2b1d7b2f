"""Structured homogeneous wheel mesh for the solver's wheel tests and benchmark.

A hexahedral annulus between the hub diameter D_h and the wheel diameter D_w, of width b_w
along the axle, with 4-node shells on its outer surface for the steel tread band (sharing
the tread nodes, or on nodes of their own to be tied to the core). The axle is along y, the hub centre is at (0, y_c, D_w / 2) so that the
lowest tread node touches the ground plane z = 0. Node sets: ``HUB`` (inner surface),
``TREAD`` (outer surface); element sets: ``WHEEL`` (hexahedra), ``BAND`` (shells).

Kept small and self-contained on purpose: the production mesh (``lunarwheel.component.mesh``)
is built by the campaign; this one only has to be a correct, well-shaped wheel for tests.
The thesis wheel's quasi-static check and benchmark run the campaign's own mesh and decks
instead (``campaign_decks``), and ``POLICY`` and ``THESIS_MESH`` are the campaign's.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path

import meshio
import numpy as np
import yaml

from lunarwheel.component.deck import deck_text, solver_material_constants
from lunarwheel.component.mesh import write_wheel_mesh
from lunarwheel.component.settings import component_settings

__all__ = [
    "POLICY",
    "THESIS_CONFIG",
    "THESIS_MESH",
    "WheelMesh",
    "campaign_decks",
    "scenario_deck",
    "thesis_settings",
    "wheel_mesh",
]


@dataclass(frozen=True)
class WheelMesh:
    """A wheel mesh and the figures the tests need about it.

    Attributes
    ----------
    mesh : meshio.Mesh
        Hexahedra (cell block 0) and quads (cell block 1) with the sets described above.
    hub_centre : numpy.ndarray
        Hub centre (m): centroid of the HUB node reference positions.
    tread_area : float
        Total area of the tread band shells (m^2).
    n_hex, n_shell : int
        Element counts.
    """

    mesh: meshio.Mesh
    hub_centre: np.ndarray
    tread_area: float
    n_hex: int
    n_shell: int


def wheel_mesh(
    d_wheel=0.61,
    width=0.254,
    d_hub=0.3,
    n_radial=2,
    n_circ=72,
    n_axial=6,
    radial_ratio=1.0,
    circ_bias=0.0,
    band_axial=None,
):
    """Build the structured wheel annulus.

    Parameters
    ----------
    d_wheel, width, d_hub : float
        Wheel diameter D_w, width b_w and hub diameter D_h (m); thesis Table 6-1 values by
        default.
    n_radial, n_circ, n_axial : int
        Divisions through the radius, around the circumference and across the width.
    radial_ratio : float
        Ratio of successive radial element thicknesses going inward (1: uniform; > 1: thin
        layers at the tread, for contact stress gradients).
    circ_bias : float
        0 <= a < 1: node angles theta = 2 pi s - a sin(2 pi s) for uniform s, so the spacing
        at the bottom (theta = 0, the contact) is (1 - a) times the uniform one.
    band_axial : int, optional
        None: the band shells share the core's tread nodes. Otherwise the band has nodes of
        its own, ``band_axial`` divisions across the width at the core's angles and radius,
        in the node set ``BAND_NODES``, to be tied to the core (``*TIE, NSET=BAND_NODES,
        ELSET=WHEEL``); ``TREAD`` is then the band's nodes.

    Returns
    -------
    WheelMesh
    """
    if not (0 < d_hub < d_wheel and width > 0):
        raise ValueError(f"wheel_mesh: need 0 < d_hub < d_wheel and width > 0, got {d_hub}, {d_wheel}, {width}")
    if min(n_radial, n_axial) < 1 or n_circ < 8:
        raise ValueError("wheel_mesh: need n_radial, n_axial >= 1 and n_circ >= 8")
    r_hub, r_wheel = d_hub / 2, d_wheel / 2
    if not (radial_ratio > 0 and 0 <= circ_bias < 1):
        raise ValueError("wheel_mesh: need radial_ratio > 0 and 0 <= circ_bias < 1")
    thickness = radial_ratio ** np.arange(n_radial)  # outermost layer first
    radii = r_wheel - (r_wheel - r_hub) * np.concatenate([[0.0], np.cumsum(thickness)]) / thickness.sum()
    radii = radii[::-1]
    radii[0] = r_hub
    # theta = 0 at the bottom of the wheel, increasing from -z towards +x.
    s = np.arange(n_circ) / n_circ
    thetas = 2 * np.pi * s - circ_bias * np.sin(2 * np.pi * s)
    ys = np.linspace(-width / 2, width / 2, n_axial + 1)
    centre = np.array([0.0, 0.0, r_wheel])

    def node(i_t, i_r, i_y):
        return ((i_r * n_circ) + (i_t % n_circ)) * (n_axial + 1) + i_y

    points = np.empty(((n_radial + 1) * n_circ * (n_axial + 1), 3))
    for i_r, r in enumerate(radii):
        for i_t, t in enumerate(thetas):
            for i_y, y in enumerate(ys):
                points[node(i_t, i_r, i_y)] = centre + [r * np.sin(t), y, -r * np.cos(t)]
    # Local axes (xi, eta, zeta) = (theta, r, y) form a right-handed triad, so the Abaqus
    # C3D8 order (bottom face counter-clockwise about zeta, then top face) has J > 0.
    hexes = []
    for i_r in range(n_radial):
        for i_t in range(n_circ):
            for i_y in range(n_axial):
                bottom = [
                    node(i_t, i_r, i_y),
                    node(i_t + 1, i_r, i_y),
                    node(i_t + 1, i_r + 1, i_y),
                    node(i_t, i_r + 1, i_y),
                ]
                top = [
                    node(i_t, i_r, i_y + 1),
                    node(i_t + 1, i_r, i_y + 1),
                    node(i_t + 1, i_r + 1, i_y + 1),
                    node(i_t, i_r + 1, i_y + 1),
                ]
                hexes.append(bottom + top)
    hexes = np.array(hexes, dtype=np.int64)
    # Shell order (t, y), (t, y+1), (t+1, y+1), (t+1, y): normal y x theta points outward.
    quads = np.array(
        [
            [
                node(i_t, n_radial, i_y),
                node(i_t, n_radial, i_y + 1),
                node(i_t + 1, n_radial, i_y + 1),
                node(i_t + 1, n_radial, i_y),
            ]
            for i_t in range(n_circ)
            for i_y in range(n_axial)
        ],
        dtype=np.int64,
    )
    _check_positive_jacobian(points, hexes)
    hub = np.array(sorted(node(i_t, 0, i_y) for i_t in range(n_circ) for i_y in range(n_axial + 1)))
    tread = np.array(sorted(node(i_t, n_radial, i_y) for i_t in range(n_circ) for i_y in range(n_axial + 1)))
    point_sets = {"HUB": hub}
    if band_axial is None:
        point_sets["TREAD"] = tread
    else:
        if band_axial < 1:
            raise ValueError("wheel_mesh: need band_axial >= 1")
        first = len(points)
        band_ys = np.linspace(-width / 2, width / 2, band_axial + 1)

        def band_node(i_t, i_y):
            return first + (i_t % n_circ) * (band_axial + 1) + i_y

        band_points = [centre + [r_wheel * np.sin(t), y, -r_wheel * np.cos(t)] for t in thetas for y in band_ys]
        points = np.vstack([points, band_points])
        quads = np.array(
            [
                [band_node(i_t, i_y), band_node(i_t, i_y + 1), band_node(i_t + 1, i_y + 1), band_node(i_t + 1, i_y)]
                for i_t in range(n_circ)
                for i_y in range(band_axial)
            ],
            dtype=np.int64,
        )
        point_sets["BAND_NODES"] = point_sets["TREAD"] = np.arange(first, len(points))
    mesh = meshio.Mesh(
        points,
        [("hexahedron", hexes), ("quad", quads)],
        cell_sets={
            "WHEEL": [np.arange(len(hexes)), np.array([], dtype=np.int64)],
            "BAND": [np.array([], dtype=np.int64), np.arange(len(quads))],
        },
        point_sets=point_sets,
    )
    quad_pts = points[quads]
    tread_area = (
        0.5 * np.linalg.norm(np.cross(quad_pts[:, 2] - quad_pts[:, 0], quad_pts[:, 3] - quad_pts[:, 1]), axis=1).sum()
    )
    return WheelMesh(mesh, points[hub].mean(axis=0), float(tread_area), len(hexes), len(quads))


def _check_positive_jacobian(points, hexes):
    """Raise if any hexahedron has a non-positive Jacobian at its centre."""
    p = points[hexes]
    d_xi = (p[:, [1, 2, 6, 5]] - p[:, [0, 3, 7, 4]]).sum(axis=1)
    d_eta = (p[:, [3, 2, 6, 7]] - p[:, [0, 1, 5, 4]]).sum(axis=1)
    d_zeta = (p[:, 4:] - p[:, :4]).sum(axis=1)
    det = np.einsum("ij,ij->i", np.cross(d_xi, d_eta), d_zeta)
    if np.any(det <= 0):
        raise AssertionError(f"wheel_mesh: {np.sum(det <= 0)} hexahedra with non-positive Jacobian")


# --------------------------------------------------------------------------- drive scenarios

#: Table 6-1 of the thesis: hub load W (N), spin rate (rad/s), hub velocity (m/s), friction.
SCENARIOS = {
    "maneuver": dict(load=490.5, omega=0.29, vx=0.0, vy=0.3, mu=0.3),
    "obstacle": dict(load=490.5, omega=0.29, vx=0.1, vy=0.0, mu=0.3),
}

#: The campaign's thesis config: the wheel and the quasi-static policy that check 11
#: (test_quasi_static.py) and solver/bench/bench_wheel.py run, through the campaign's own
#: mesh and deck code (``campaign_decks``).
THESIS_CONFIG = Path(__file__).resolve().parents[2] / "config" / "thesis.yaml"


def _thesis_component() -> dict:
    with open(THESIS_CONFIG, encoding="utf-8") as stream:
        return component_settings(yaml.safe_load(stream)["component"])


def _thesis_mesh() -> dict:
    """``wheel_mesh`` divisions of config/thesis.yaml's wheel."""
    settings = _thesis_component()
    mesh, band = settings["mesh"], settings["tread_band"]
    return dict(
        n_radial=mesh["radial"], n_circ=mesh["circumferential"], n_axial=mesh["axial"], band_axial=band["tied_axial"]
    )


def _scenario_deck_policy(policy: dict) -> dict:
    """A campaign policy (``component.quasi_static.<scenario>``) as ``scenario_deck`` keys."""
    return dict(
        dt=policy["dt"],
        compression=policy["compression"],
        settle_time=policy["settle_time"],
        real_ramp=policy["ramp"],
        real_startup=policy["startup"],
        drive_damping=policy["drive_damping"],
        real_drive_time=policy["drive_time"],
    )


#: The thesis wheel's mesh (section 6.1), as config/thesis.yaml has it: 1,720 hexahedra,
#: 2 through the radius, 86 around and 10 across; a band of 1,548 shells, 18 across, tied
#: to the core (the thesis bound its shell band to the solid by a contact interface).
THESIS_MESH = _thesis_mesh()

#: The quasi-static policy of each drive scenario, the campaign's own
#: (``component.quasi_static`` of workflow/schemas/component.schema.yaml, README and
#: solver/DECK.md say why), in ``scenario_deck``'s keys.
POLICY = {name: _scenario_deck_policy(p) for name, p in component_settings({})["quasi_static"].items()}


#: Table 6-4 of the thesis, solution MT (the stiffest in torsion): E_xx, E_yy, E_zz, G_xy,
#: G_yz, G_zx (Pa), nu_xy, nu_yz, nu_zx, density (kg/m^3).
CORE_MT = (1.13e6, 1.67e6, 0.61e6, 2.08e6, 1.14e6, 2.01e6, 0.13, 0.24, 0.08, 20.3)

#: Table 6-5 of the thesis: 304 stainless steel E (Pa), nu, density (kg/m^3).
STEEL_304 = (210e9, 0.33, 7804.0)


def core_constants(core, axes):
    """The solver's ``E1 .. nu31, density`` of a design given as ``CORE_MT`` is (x, y, z
    constants), on the campaign's axes (lunarwheel.deck): cylindrical = x circumferential,
    y axial, z radial at the patch and carried round the wheel; cartesian = global x, y, z."""
    names = ("E_xx", "E_yy", "E_zz", "G_xy", "G_yz", "G_zx", "nu_xy", "nu_yz", "nu_zx")
    material = dict(zip(names, core[:9]), rho_rel=1.0)
    return solver_material_constants(material, core[9], axes)


def scenario_deck(
    scenario,
    mesh_file="wheel.inp",
    core=CORE_MT,
    axes="cartesian",
    band_thickness=0.001,
    hub_mass=10.0,
    settle_time=0.2,
    real_drive_time=0.5,
    real_ramp=0.1,
    real_startup=0.0,
    compression=1.0,
    dt=None,
    penalty=None,
    damping=60.0,
    drive_damping=300.0,
    step_x=0.16,
    step_height=0.03,
    step_radius=0.005,
    history_dt=None,
    motion=None,
    tied_band=False,
    extra_output="",
    extra_control="",
):
    """Deck text of one drive scenario on the wheel mesh in ``mesh_file``.

    Parameters
    ----------
    scenario : {"maneuver", "obstacle"}
        Table 6-1 case. The obstacle case adds a step of ``step_height`` (m) with its front
        face at x = ``step_x`` (m) ahead of the hub (the wheel's front touches it after
        step_x - sqrt(R^2 - (R - h)^2) of travel), its edge rounded to ``step_radius``
        (m; 0: sharp, which lets penalty-penetrating tread nodes hook under the edge,
        solver/DECK.md).
    real_startup : float
        Uncompressed time after the ramp before the objectives are measured (s; the deck's
        OBJECTIVE_START is (real_ramp + real_startup) / K): the start from rest leaves a
        torsional swing that belongs to the way the run starts, not to the scenario.
    compression : float
        Drive-time compression K: the drive runs K times faster (spin rate and hub velocity
        times K) for 1/K of ``real_drive_time`` and ``real_ramp`` (s), covering the same path.
    dt : float or None
        Target step for mass scaling (s); None: no mass scaling.
    core, axes : tuple, {"cylindrical", "cartesian"}
        The core's design constants (as ``CORE_MT``) and their axes (``core_constants``;
        default: Table 6-4's x, y, z as global axes). Cartesian axes turn with the wheel,
        so a Cartesian core's stiffness under the patch changes as it rolls (its twist on
        flat ground fell from 5.7e-4 to 3e-5 rad over 25 degrees of roll at a steady
        45 N m; an isotropic core's stayed at 9.4e-4 rad within 4 %); the campaign's
        default is cylindrical.
    penalty : float or None
        Ground/obstacle contact penalty (Pa/m); None: the solver's default.
    damping : float
        Mass-proportional damping during settling (1/s).
    drive_damping : float
        Damping of the motion relative to the hub during the drive (1/s): it calms the
        vibrations the start-up leaves without dragging the rolling, sliding wheel.
    motion : dict or None
        Replacements for the Table 6-1 values of the scenario (keys of ``SCENARIOS``: load,
        omega, vx, vy, mu; real, uncompressed rates).
    tied_band : bool
        The mesh's band has nodes of its own (``wheel_mesh(band_axial=...)``): tie them to
        the core.
    extra_output, extra_control : str
        Text appended to the ``*OUTPUT`` and ``*CONTROL`` lines (", NAME=value" pairs).
    """
    case = {**SCENARIOS[scenario], **(motion or {})}
    k = float(compression)
    ground = f"*GROUND, Z=0.0, MU={case['mu']:.17g}" + (f", PENALTY={penalty:.17g}" if penalty else "")
    control = (
        f"*CONTROL, SETTLE_TIME={settle_time:.17g}, DRIVE_TIME={real_drive_time / k:.17g}, DAMPING={damping:.17g}"
        f", DRIVE_DAMPING={drive_damping:.17g}" + (f", DT={dt:.17g}" if dt else "") + extra_control
    )
    total = settle_time + real_drive_time / k
    lines = [
        f"** {scenario} scenario (thesis Table 6-1), drive compressed {k:g} times",
        f"*INCLUDE, INPUT={mesh_file}",
        "*MATERIAL, NAME=CORE, TYPE=ORTHOTROPIC",
        ", ".join(repr(float(v)) for v in core_constants(core, axes)),
        "*MATERIAL, NAME=STEEL, TYPE=ISOTROPIC",
        ", ".join(repr(float(v)) for v in STEEL_304),
        f"*SOLID SECTION, ELSET=WHEEL, MATERIAL=CORE, AXES={axes.upper()}",
        f"*SHELL SECTION, ELSET=BAND, MATERIAL=STEEL, THICKNESS={band_thickness:.17g}",
        f"*HUB, NSET=HUB, MASS={hub_mass:.17g}, LOAD={case['load']:.17g}, OMEGA={case['omega'] * k:.17g}, "
        f"VX={case['vx'] * k:.17g}, VY={case['vy'] * k:.17g}, RAMP={real_ramp / k:.17g}",
        ground,
    ]
    if scenario == "obstacle":
        lines.append(
            f"*OBSTACLE, X={step_x:.17g}, HEIGHT={step_height:.17g}"
            + (f", RADIUS={step_radius:.17g}" if step_radius else "")
        )
    if tied_band:
        lines.append("*TIE, NSET=BAND_NODES, ELSET=WHEEL")
    lines += [
        "*CONTACT, NSET=TREAD",
        control,
        f"*OUTPUT, HISTORY_DT={history_dt or total / 500:.17g}"
        + (f", OBJECTIVE_START={(real_ramp + real_startup) / k:.17g}" if real_startup else "")
        + extra_output,
    ]
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------- the campaign's decks


def thesis_settings(quasi_static_changes=None, **component_changes):
    """Validated component settings of config/thesis.yaml, with per-scenario policy changes
    (``{scenario: {key: value}}``) and top-level component keys replaced."""
    component = copy.deepcopy(_thesis_component())
    for scenario, changes in (quasi_static_changes or {}).items():
        component["quasi_static"][scenario].update(changes)
    component.update(component_changes)
    return component_settings(component)


def campaign_decks(folder, settings, core=CORE_MT, scenarios=("maneuver", "obstacle"), extra_ground=""):
    """Write the campaign's mesh (``mesh.inp``) and one deck per scenario into ``folder``.

    The decks are ``lunarwheel.component.deck.deck_text`` of ``core`` (as ``CORE_MT``: the
    design's x, y, z constants and its density) on the campaign's mesh code
    (``write_wheel_mesh``), exactly what an evaluation of that design runs.
    ``extra_ground`` is appended to the ``*GROUND`` card (", PENALTY=..."; the campaign
    leaves the penalty to the solver). Returns ``{scenario: deck path}``.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    info = write_wheel_mesh(settings, folder / "mesh.inp", folder / "mesh.json")
    names = ("E_xx", "E_yy", "E_zz", "G_xy", "G_yz", "G_zx", "nu_xy", "nu_yz", "nu_zx")
    physical = {**dict(zip(names, core[:9])), "rho_rel": core[9] / settings["base_density"]}
    decks = {}
    for scenario in scenarios:
        text = deck_text(settings, physical, scenario, "mesh.inp", info)
        if extra_ground:
            lines = text.splitlines(keepends=True)
            index = next(i for i, line in enumerate(lines) if line.startswith("*GROUND"))
            lines[index] = lines[index].rstrip("\n") + extra_ground + "\n"
            text = "".join(lines)
        decks[scenario] = folder / f"{scenario}.deck"
        decks[scenario].write_text(text)
    return decks
