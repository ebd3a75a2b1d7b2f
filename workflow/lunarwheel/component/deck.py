"""wheelsim decks of the component campaign: design x scenario x settings -> deck text.

One deck per evaluation (solver/DECK.md). The deck includes the campaign's mesh by a path
relative to the evaluation folder (``results/<campaign>/component/evals/<key>/``) and
quotes the mesh's SHA-256 in a comment, so the deck text - and its hash, the evaluation's
identity - covers everything the run depends on.

Physics choices (all config values, defaults in ``component.schema.yaml``):

- material: the design's orthotropic constants per layer; density = rho_rel x base
  density. Material axes ``cylindrical`` (default) map the design's x, y, z at the contact
  patch onto the solver's radial, circumferential, axial axes as z -> 1 (radial),
  x -> 2 (circumferential), y -> 3 (axial): at the bottom of the wheel radial is vertical
  (z), circumferential is forward (x). The pairs (z, x), (x, y), (y, z) become (1, 2),
  (2, 3), (3, 1), so E1 = E_zz, E2 = E_xx, E3 = E_yy, G12 = G_zx, G23 = G_xy,
  G31 = G_yz, nu12 = nu_zx, nu23 = nu_xy, nu31 = nu_yz. ``cartesian`` maps x, y, z to 1,
  2, 3 in the reference configuration.
- time compression c: the drive's spin rate and velocities are multiplied by c and the
  drive time divided by c (same distance, same slip ratio); the settle time is as given.
- the ground: ``rigid`` (the plane z = 0) or ``terramechanics`` (``*SOIL`` on that plane,
  with the system level's soil from ``settings["soil"]``; Bekker's b is the wheel width
  unless ``soil.bekker_length`` gives one; the friction angle in radians as every deck angle).
- the step (obstacle scenario) has its front face ``obstacle_clearance`` ahead of the
  point where the undeformed tread crosses the step's height; its edge is rounded to
  ``obstacle_edge_radius`` (a sharp edge lets the penalty-penetrating tread hook under it).
"""

from __future__ import annotations

import math

from .design_space import layer_materials

__all__ = [
    "solver_material_constants",
    "scenario_motion",
    "obstacle_position",
    "contact_factor",
    "soil_card",
    "drive_cards",
    "deck_text",
]


def _num(value) -> str:
    """Shortest text that reads back as the same float64."""
    return repr(float(value))


def solver_material_constants(material: dict, base_density: float, axes: str) -> list[float]:
    """``E1, E2, E3, G12, G23, G31, nu12, nu23, nu31, density`` of one layer (Pa, -, kg/m^3)."""
    density = material["rho_rel"] * base_density
    if axes == "cartesian":
        order = ("E_xx", "E_yy", "E_zz", "G_xy", "G_yz", "G_zx", "nu_xy", "nu_yz", "nu_zx")
    else:  # cylindrical: 1 radial = z, 2 circumferential = x, 3 axial = y at the patch
        order = ("E_zz", "E_xx", "E_yy", "G_zx", "G_xy", "G_yz", "nu_zx", "nu_xy", "nu_yz")
    return [material[name] for name in order] + [density]


def scenario_motion(scenario: dict, simulation: dict) -> dict:
    """Compressed drive of one scenario: ``omega`` (rad/s), ``vx``, ``vy`` (m/s),
    ``drive_time`` and ``ramp`` (s)."""
    c = simulation["time_compression"]
    speed = math.hypot(scenario["vx"], scenario["vy"])
    if speed <= 0.0:
        raise ValueError("a drive scenario needs a non-zero hub velocity (vx or vy)")
    drive_time = scenario["drive_distance"] / speed / c
    return {
        "omega": scenario["omega"] * c,
        "vx": scenario["vx"] * c,
        "vy": scenario["vy"] * c,
        "drive_time": drive_time,
        "ramp": simulation["drive_ramp_fraction"] * drive_time,
    }


def obstacle_position(geometry: dict, height: float, clearance: float) -> float:
    """x of the step's front face (m): where the undeformed tread is at z = height, plus
    the clearance. The hub centre is at x = 0, z = D_w/2 + gap."""
    radius = geometry["D_w"] / 2.0
    drop = radius + geometry["ground_gap"] - height  # hub centre height above the step top
    reach = math.sqrt(max(radius**2 - drop**2, 0.0))
    return reach + clearance


def contact_factor(simulation: dict, scenario: dict) -> float:
    """CONTACT_FACTOR of a scenario's deck: the configured factor, doubled with an obstacle
    (a tread node can press on the ground and the step at once)."""
    return simulation["contact_factor"] * (2.0 if scenario["obstacle_height"] > 0.0 else 1.0)


def soil_card(soil: dict, geometry: dict) -> str:
    """The ``*SOIL`` card of the terramechanics ground (solver/DECK.md): ``soil`` is the
    component settings' ``soil`` block, ``geometry`` needs ``b_w`` (m)."""
    length = soil["bekker_length"] if soil["bekker_length"] > 0.0 else geometry["b_w"]
    return (
        f"*SOIL, KC={_num(soil['k_c'])}, KPHI={_num(soil['k_phi'])}, N={_num(soil['sinkage_exponent'])}, "
        f"B={_num(length)}, COHESION={_num(soil['cohesion'])}, PHI={_num(math.radians(soil['friction_angle_deg']))}, "
        f"K={_num(soil['shear_modulus_k'])}, UNLOAD_MODULUS={_num(soil['unload_modulus'])}"
    )


def drive_cards(
    scenario: dict,
    simulation: dict,
    geometry: dict,
    strain_interval: float | None = None,
    frames: int = 0,
    soil: dict | None = None,
) -> list[str]:
    """The cards after the wheel's materials: hub, ground, step, contact, control, output.

    Every deck of a scenario ends with these, the homogeneous evaluation's and the lattice
    wheel's alike (:mod:`lunarwheel.verification.deck`), so two wheels in one scenario differ
    only in what fills the annulus. ``geometry`` needs ``D_w``, ``b_w`` and ``ground_gap``;
    ``soil`` (the settings' ``soil`` block) is needed by a scenario on terramechanics ground.
    """
    ground = scenario.get("ground", "rigid")
    if ground not in ("rigid", "terramechanics"):
        raise ValueError(f"ground {ground!r} is not implemented yet: rigid or terramechanics")
    if ground == "terramechanics" and soil is None:
        raise ValueError("a scenario on terramechanics ground needs the settings' soil block")
    motion = scenario_motion(scenario, simulation)
    total = simulation["settle_time"] + motion["drive_time"]
    lines = [
        f"*HUB, NSET=HUB, MASS={_num(simulation['hub_mass'])}, LOAD={_num(scenario['load'])}, "
        f"OMEGA={_num(motion['omega'])}, VX={_num(motion['vx'])}, VY={_num(motion['vy'])}, "
        f"RAMP={_num(motion['ramp'])}",
        f"*GROUND, Z=0.0, MU={_num(scenario['mu'])}",
    ]
    if scenario["obstacle_height"] > 0.0:
        x0 = obstacle_position(geometry, scenario["obstacle_height"], scenario["obstacle_clearance"])
        lines.append(
            f"*OBSTACLE, X={_num(x0)}, HEIGHT={_num(scenario['obstacle_height'])}, "
            f"RADIUS={_num(scenario['obstacle_edge_radius'])}"
        )
    lines.append("*CONTACT, NSET=TREAD")
    if ground == "terramechanics":
        lines.append(soil_card(soil, geometry))
    control = (
        f"*CONTROL, SETTLE_TIME={_num(simulation['settle_time'])}, DRIVE_TIME={_num(motion['drive_time'])}, "
        f"DAMPING={_num(simulation['settle_damping'])}, DRIVE_DAMPING={_num(simulation['drive_damping'])}, "
        f"GRAVITY={_num(simulation['gravity'])}, ENERGY_TOL={_num(simulation['energy_tol'])}, "
        f"MAX_STEPS={int(simulation['max_steps'])}, "
        f"CONTACT_FACTOR={_num(contact_factor(simulation, scenario))}"
    )
    if simulation["dt"] > 0.0:
        control += f", DT={_num(simulation['dt'])}"
    lines.append(control)
    output = f"*OUTPUT, HISTORY_DT={_num(total / simulation['history_points'])}"
    if strain_interval is not None:
        output += f", STRAINS=YES, STRAIN_DT={_num(strain_interval)}"
    if frames > 0:
        output += f", FRAMES={int(frames)}"
    lines.append(output)
    return lines


def deck_text(
    settings: dict,
    physical: dict,
    scenario_name: str,
    mesh_include: str,
    mesh_info: dict,
    strain_interval: float | None = None,
    frames: int = 0,
) -> str:
    """The deck of one evaluation (solver/DECK.md syntax).

    Parameters
    ----------
    settings : dict
        Validated component settings.
    physical : dict
        The design in physical units (:func:`lunarwheel.component.design_space.to_physical`).
    scenario_name : str
        ``maneuver`` or ``obstacle`` (Table 6-1).
    mesh_include : str
        Path of ``mesh.inp`` relative to the deck's folder.
    mesh_info : dict
        ``mesh.json`` of that mesh (geometry and SHA-256).
    strain_interval : float, optional
        Write ``strains.bin`` with frames this far apart (s); None = no strains.
    frames : int, optional
        Number of ParaView frames (``frame_NNNN.vtu`` + ``frames.pvd``); 0 = none.
    """
    scenario = settings["scenarios"][scenario_name]
    simulation = settings["simulation"]
    geometry = mesh_info["geometry"]
    lines = [
        f"** lunarwheel component evaluation, scenario {scenario_name}",
        f"** mesh sha256 {mesh_info['sha256']}",
        f"*INCLUDE, INPUT={mesh_include}",
    ]
    axes = settings["material_axes"]
    for layer, material in enumerate(layer_materials(physical, settings["layers"]), start=1):
        constants = solver_material_constants(material, settings["base_density"], axes)
        lines += [
            f"*MATERIAL, NAME=CORE_L{layer}, TYPE=ORTHOTROPIC",
            ", ".join(_num(v) for v in constants),
            f"*SOLID SECTION, ELSET=CORE_L{layer}, MATERIAL=CORE_L{layer}, AXES={axes.upper()}",
        ]
    band = settings["tread_band"]
    if band["enabled"]:
        lines += [
            "*MATERIAL, NAME=BAND, TYPE=ISOTROPIC",
            f"{_num(band['E'])}, {_num(band['nu'])}, {_num(band['density'])}",
            f"*SHELL SECTION, ELSET=BAND, MATERIAL=BAND, THICKNESS={_num(band['thickness'])}",
        ]
    lines += drive_cards(scenario, simulation, geometry, strain_interval, frames, settings.get("soil"))
    return "\n".join(lines) + "\n"
