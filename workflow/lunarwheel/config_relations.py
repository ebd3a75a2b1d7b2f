"""Relations between the keys of a filled config section, checked when the workflow loads.

JSON Schema bounds each key on its own; what every job would fail on (or, worse, run and
record) because two keys disagree is found here, before any job starts. Each stage's
function takes its section with every default filled and returns the violations as
``(key path within the stage, message)`` pairs; :mod:`lunarwheel.config` raises the first
one as ``config key '<stage>.<key>': <message>``. Each message names every other key the
relation compares, by its full path.

The relations (the schema descriptions say the same beside each key):

component
    ``geometry.D_h < geometry.D_w``; ``mesh.radial`` a multiple of ``layers``; every
    ``design_space`` bound pair lower < upper; every ``tradeoffs`` weight triple sums to 1
    (eq 6.4); ``algorithm.evaluations >= algorithm.population``; ``hypervolume_reference``
    has one value per objective of the ``evaluator``; per scenario: a ``ground`` that is
    implemented (not yet ``continuum``), a non-zero hub
    velocity (``vx``, ``vy``) whose drive (``drive_distance``, ``time_compression``) lasts
    at most the solver's longest DRIVE_TIME, ``obstacle_edge_radius <= obstacle_height`` and, with an
    explicit geometry, ``obstacle_height`` below the axle (``D_w / 2``); with mass scaling
    (``simulation.dt > 0``): the run of each scenario (``settle_time`` + the compressed
    drive time) within ``simulation.max_steps`` steps of ``dt``, and ``dt`` small enough
    that the solver's MAX_ADDED_MASS (100 times the physical mass, solver/DECK.md) would
    not refuse the most favourable design of the design space (see
    :func:`hub_ring_added_mass_ratio`).
system
    ``prospecting.slope_fractions`` one share per ``prospecting.slopes_deg``; the level,
    turn and slope shares sum to 1; every ``bounds`` pair lower <= upper; the smallest hub
    (``bounds.D_h``) below the largest wheel (``bounds.D_w``); every nominal, min, max
    triple of ``ride`` and ``sweeps`` with min < max and the nominal inside.
cells
    ``t_min < t_max``; ``D_h < D_w``; ``cell_length_min < cell_length_max`` (or, when
    that is null, below ``(D_w - D_h) / 10`` of eq 6.5).
"""

from __future__ import annotations

import math

__all__ = [
    "relation_violations",
    "component_violations",
    "system_violations",
    "cells_violations",
    "drive_time",
    "run_steps",
    "hub_ring_added_mass_ratio",
    "EVALUATOR_OBJECTIVES",
    "SOLVER_MAX_ADDED_MASS",
    "SOLVER_SAFETY",
    "SOLVER_MAX_TIME",
]

#: Objectives of each component evaluator (``objectives`` of lunarwheel.component.evaluators).
EVALUATOR_OBJECTIVES = {"wheelsim": 3, "zdt1": 2}
#: The solver's defaults the decks leave alone (solver/DECK.md, *CONTROL): MAX_ADDED_MASS,
#: the bound of the conventionally added mass over the physical mass, and SAFETY, the
#: fraction of the stable step taken.
SOLVER_MAX_ADDED_MASS = 100.0
SOLVER_SAFETY = 0.9
#: How far the prospecting shares may miss 1 (-): shares written to five decimals pass.
SHARE_TOLERANCE = 1.0e-5
#: The longest DRIVE_TIME (and RAMP) of a deck the solver reads (s, *CONTROL and *HUB).
SOLVER_MAX_TIME = 1.0e6


def drive_time(scenario: dict, simulation: dict) -> float:
    """Compressed drive time of a scenario (s): distance / hub speed / time compression."""
    speed = math.hypot(scenario["vx"], scenario["vy"])
    return scenario["drive_distance"] / speed / simulation["time_compression"]


def run_steps(scenario: dict, simulation: dict) -> float:
    """Steps of ``simulation.dt`` a scenario's run needs (the solver's count, solver/src/run.c)."""
    total = simulation["settle_time"] + drive_time(scenario, simulation)
    return math.ceil(total / simulation["dt"] * (1.0 - 1e-12))


def hub_ring_added_mass_ratio(settings: dict) -> float:
    """A lower bound of the mass that scaling to ``simulation.dt`` adds conventionally,
    over the physical mass (-), for the most favourable design of the design space.

    The solver scales every element whose step is below the target; an element with a
    node on the hub cannot be scaled selectively (solver/DECK.md), so the innermost ring of
    elements gains ``m_e (lambda_e / lambda_T - 1)``, with ``lambda_T = (2 SAFETY / dt)^2``.
    The element's largest eigenvalue ``lambda_e`` of ``M^-1 K`` (which the solver's power
    iteration converges to) is at least the Rayleigh quotient of a uniform stretch along
    one of its axes, of size ``h`` there (lumped masses ``m_e / 8`` at ``+-h/2``; the
    trilinear brick holds a linear field exactly): ``4 C_ii / (rho h^2) >= 4 E / (rho h^2)``.
    The bound takes the softest modulus (the lower modulus bound), the densest material
    (upper rho_rel bound), the ring's sizes at their largest (radial, the outer chord,
    axial) and counts the tread band's mass at the lightest core. Every other element
    the solver scales conventionally (the tread's contact rows) only adds to the true
    figure. Returns 0 without mass scaling.
    """
    simulation, geometry, mesh = settings["simulation"], settings["geometry"], settings["mesh"]
    if simulation["dt"] <= 0.0:
        return 0.0
    r_hub, r_out, width = geometry["D_h"] / 2.0, geometry["D_w"] / 2.0, geometry["b_w"]
    ring = (r_out - r_hub) / mesh["radial"]
    size = min(ring, 2.0 * math.pi * (r_hub + ring) / mesh["circumferential"], width / mesh["axial"])
    space = settings["design_space"]
    rho_high = space["rho_rel"][1] * settings["base_density"]
    rho_low = space["rho_rel"][0] * settings["base_density"]
    eigenvalue = 4.0 * space["modulus"][0] / (rho_high * size**2)
    allowed = (2.0 * SOLVER_SAFETY / simulation["dt"]) ** 2
    ring_share = ((r_hub + ring) ** 2 - r_hub**2) / (r_out**2 - r_hub**2)
    band = settings["tread_band"]
    band_over_core = 0.0
    if band["enabled"]:
        core = rho_low * math.pi * (r_out**2 - r_hub**2) * width
        band_over_core = band["density"] * 2.0 * math.pi * r_out * width * band["thickness"] / core
    return max(0.0, ring_share * (eigenvalue / allowed - 1.0) / (1.0 + band_over_core))


def _ordered_pair(values, key: str, strict: bool) -> list[tuple[str, str]]:
    low, high = values[0], values[1]
    if low < high or (not strict and low == high):
        return []
    relation = "below" if strict else "at most"
    return [(key, f"lower bound {low} is not {relation} upper bound {high}")]


def _triple(values, key: str) -> list[tuple[str, str]]:
    """A nominal, min, max triple: min < max and the nominal inside."""
    nominal, low, high = values
    if not low < high:
        return [(key, f"min {low} is not below max {high} (nominal, min, max)")]
    if not low <= nominal <= high:
        return [(key, f"nominal {nominal} is outside [min {low}, max {high}]")]
    return []


def component_violations(section: dict) -> list[tuple[str, str]]:
    """Relations of the ``component`` section (module docstring)."""
    found = []
    geometry = section["geometry"]
    if geometry["D_h"] >= geometry["D_w"]:
        found.append(
            ("geometry.D_h", f"{geometry['D_h']} m must be below component.geometry.D_w = {geometry['D_w']} m")
        )
    if section["mesh"]["radial"] % section["layers"]:
        found.append(
            (
                "mesh.radial",
                f"{section['mesh']['radial']} is not a multiple of component.layers = {section['layers']}",
            )
        )
    for name, bounds in section["design_space"].items():
        found += _ordered_pair(bounds, f"design_space.{name}", strict=True)
    for name in ("TO-1", "TO-2", "TO-3"):
        total = sum(section["tradeoffs"][name])
        if abs(total - 1.0) > 1e-9:
            found.append((f"tradeoffs.{name}", f"weights sum to {total}, not 1 (eq 6.4)"))
    algorithm = section["algorithm"]
    if algorithm["evaluations"] < algorithm["population"]:
        found.append(
            (
                "algorithm.evaluations",
                f"{algorithm['evaluations']} is below component.algorithm.population = "
                f"{algorithm['population']} (not one whole generation)",
            )
        )
    reference = section["hypervolume_reference"]
    objectives = EVALUATOR_OBJECTIVES[section["evaluator"]]
    if reference is not None and len(reference) != objectives:
        found.append(
            (
                "hypervolume_reference",
                f"has {len(reference)} values; component.evaluator = {section['evaluator']} has {objectives} objectives",
            )
        )
    simulation = section["simulation"]
    for name, scenario in section["scenarios"].items():
        key = f"scenarios.{name}"
        if scenario["ground"] == "continuum":
            found.append(
                (f"{key}.ground", "continuum (Drucker-Prager regolith) is not implemented yet: rigid or terramechanics")
            )
        if scenario["vx"] == 0.0 and scenario["vy"] == 0.0:
            found.append((f"{key}.vx", f"the drive needs a hub velocity: component.{key}.vx and .vy are both 0"))
            continue
        drive = drive_time(scenario, simulation)
        if drive > SOLVER_MAX_TIME:
            found.append(
                (
                    f"{key}.vx",
                    f"the drive of component.{key}.drive_distance at this hub speed (vx, vy) and "
                    f"component.simulation.time_compression takes {drive:.3g} s > {SOLVER_MAX_TIME:g} s, "
                    "the longest DRIVE_TIME the solver reads",
                )
            )
            continue
        height = scenario["obstacle_height"]
        if height > 0.0 and scenario["obstacle_edge_radius"] > height:
            found.append(
                (
                    f"{key}.obstacle_edge_radius",
                    f"{scenario['obstacle_edge_radius']} m is above component.{key}.obstacle_height = {height} m",
                )
            )
        if height > 0.0 and geometry["source"] == "explicit" and height >= geometry["D_w"] / 2.0:
            found.append(
                (
                    f"{key}.obstacle_height",
                    f"{height} m is not below the axle (component.geometry.D_w / 2 = {geometry['D_w'] / 2.0} m)",
                )
            )
        if simulation["dt"] > 0.0:
            steps = run_steps(scenario, simulation)
            if steps > simulation["max_steps"]:
                found.append(
                    (
                        "simulation.dt",
                        f"{simulation['dt']} s needs {steps:.0f} steps for the {name} run "
                        f"(component.simulation.settle_time + the drive of component.{key}) > "
                        f"component.simulation.max_steps = {simulation['max_steps']}",
                    )
                )
    ratio = hub_ring_added_mass_ratio(section)
    if ratio > SOLVER_MAX_ADDED_MASS:
        found.append(
            (
                "simulation.dt",
                f"{simulation['dt']} s would add at least {ratio:.3g} times the wheel's mass to its hub ring "
                f"for every design (the solver refuses above {SOLVER_MAX_ADDED_MASS:g}, MAX_ADDED_MASS); "
                "use a smaller dt, or 0 for the stable step (with component.mesh, component.geometry, "
                "component.design_space)",
            )
        )
    return found


def system_violations(section: dict) -> list[tuple[str, str]]:
    """Relations of the ``system`` section (module docstring)."""
    found = []
    prospecting = section["prospecting"]
    slopes, shares = prospecting["slopes_deg"], prospecting["slope_fractions"]
    if len(slopes) != len(shares):
        found.append(
            (
                "prospecting.slope_fractions",
                f"needs one share per slope in system.prospecting.slopes_deg ({len(slopes)}), got {len(shares)}",
            )
        )
    share = prospecting["level_fraction"] + prospecting["turn_fraction"] + sum(shares)
    if abs(share - 1.0) > SHARE_TOLERANCE:
        found.append(
            (
                "prospecting",
                f"level_fraction, turn_fraction and slope_fractions must sum to 1, got {share:.6g}",
            )
        )
    bounds = section["bounds"]
    for name, pair in bounds.items():
        found += _ordered_pair(pair, f"bounds.{name}", strict=False)
    if bounds["D_h"][0] >= bounds["D_w"][1]:
        found.append(
            (
                "bounds.D_h",
                f"the smallest hub {bounds['D_h'][0]} m is not below the largest wheel "
                f"system.bounds.D_w = {bounds['D_w'][1]} m",
            )
        )
    for block in ("ride", "sweeps"):
        for name, values in section[block].items():
            if isinstance(values, list) and len(values) == 3:
                found += _triple(values, f"{block}.{name}")
    return found


def cells_violations(section: dict) -> list[tuple[str, str]]:
    """Relations of the ``cells`` section (module docstring)."""
    found = []
    if not section["t_min"] < section["t_max"]:
        found.append(("t_min", f"{section['t_min']} m is not below cells.t_max = {section['t_max']} m"))
    if not section["D_h"] < section["D_w"]:
        found.append(("D_h", f"{section['D_h']} m is not below cells.D_w = {section['D_w']} m"))
    largest = section["cell_length_max"]
    if largest is not None and not section["cell_length_min"] < largest:
        found.append(
            (
                "cell_length_min",
                f"{section['cell_length_min']} m is not below cells.cell_length_max = {largest} m",
            )
        )
    elif largest is None and section["D_h"] < section["D_w"]:
        implied = (section["D_w"] - section["D_h"]) / 10.0
        if not section["cell_length_min"] < implied:
            found.append(
                (
                    "cell_length_min",
                    f"{section['cell_length_min']} m is not below (cells.D_w - cells.D_h) / 10 = {implied:.6g} m "
                    "(eq 6.5, cells.cell_length_max null)",
                )
            )
    return found


_STAGES = {"component": component_violations, "system": system_violations, "cells": cells_violations}


def relation_violations(stage: str, section: dict) -> list[tuple[str, str]]:
    """Violated relations of one stage's filled section (none for a stage without any)."""
    check = _STAGES.get(stage)
    return check(section) if check else []
