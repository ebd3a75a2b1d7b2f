"""The system section of the config: defaults, validation and conversion to SI model inputs.

The schema ``workflow/schemas/system.schema.yaml`` holds every default (the thesis's
Tables 4-4 to 4-6, A-3, A-4 and bounds). :func:`system_section` fills and validates a
section on its own (the campaign-wide :func:`lunarwheel.config.validate_config` does the
same for a whole config); :func:`model_parameters` converts it to the SI dictionaries the
models take (degrees to radians, soil weight density, wheel load).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lunarwheel.config import validate_section

__all__ = ["SCHEMA_PATH", "system_section", "model_parameters"]

SCHEMA_PATH = Path(__file__).resolve().parents[2] / "schemas" / "system.schema.yaml"


def system_section(section=None):
    """The ``system`` config section with every default filled, validated.

    Parameters
    ----------
    section : dict, optional
        A partial section (nested keys as in the schema); not modified.

    Raises
    ------
    ValueError
        One line naming the key, e.g. ``config key 'system.rover.mass': -1 is less than ...``.
    """
    # the schema, finite numbers and the relations between keys (lunarwheel.config_relations)
    return validate_section(section, "system")


def model_parameters(section=None):
    """SI inputs of the models, from a (partial) system section.

    Returns
    -------
    dict
        ``soil`` (for :func:`terramechanics.wheel_on_soil`: c, phi rad, n, k_c, k_phi, N_c,
        N_gamma, gamma N/m^3, rho kg/m^3, k m), ``g`` (m/s^2), ``rover`` (mass kg, weight N,
        W_w N, L, B m, v, v_ex m/s, N, s, mu_s, yaw_rate rad/s), ``tool`` (angles in rad),
        ``prospecting`` (slopes rad, segment lengths m), ``berm`` (angles rad, mass kg),
        ``bounds``, ``ride``, ``sweeps``, ``handoff``, ``budget`` and ``section`` (the
        filled section itself).
    """
    sec = system_section(section)
    env, rov, tool = sec["environment"], sec["rover"], sec["tool"]
    g = env["gravity"]
    soil = {
        "c": env["cohesion"],
        "phi": np.radians(env["friction_angle_deg"]),
        "n": env["sinkage_exponent"],
        "k_c": env["k_c"],
        "k_phi": env["k_phi"],
        "N_c": env["N_c"],
        "N_gamma": env["N_gamma"],
        "rho": env["density"],
        "gamma": env["density"] * g,
        "k": env["shear_modulus_k"],
    }
    weight = rov["mass"] * g
    rover = {
        "mass": rov["mass"],
        "weight": weight,
        "W_w": weight / rov["wheels"],
        "L": rov["wheelbase"],
        "B": rov["track"],
        "v": rov["speed"],
        "v_ex": rov["excavation_speed"],
        "N": rov["wheels"],
        "s": rov["slip"],
        "mu_s": rov["lateral_friction"],
        "yaw_rate": rov["yaw_rate"],
    }
    tool_si = {
        "w": tool["width"],
        "d": tool["depth"],
        "C_a": tool["adhesion"],
        "q": tool["surcharge"],
        "beta": np.radians(tool["rake_angle_deg"]),
        "delta": np.radians(tool["friction_angle_deg"]),
        "rho": np.radians(tool["failure_angle_deg"]),
    }
    p = sec["prospecting"]
    prospecting = {
        "distance": p["distance"],
        "L_level": p["level_fraction"] * p["distance"],
        "L_turn": p["turn_fraction"] * p["distance"],
        "slopes": np.radians(np.asarray(p["slopes_deg"], dtype=float)),
        "L_slopes": np.asarray(p["slope_fractions"], dtype=float) * p["distance"],
        "climb_slope": np.radians(p["climb_slope_deg"]),
        "C_t_min": p["thrust_coefficient_min"],
    }
    b = sec["berm"]
    side = np.radians(b["side_slope_deg"])
    cross_section = b["height"] ** 2 / np.tan(side)  # triangle of height h, base 2h/tan
    length = np.radians(b["arc_deg"]) * b["radius"]
    berm = {
        "height": b["height"],
        "radius": b["radius"],
        "volume": cross_section * length,
        "mass": cross_section * length * env["density"],
        "haul": b["haul_distance"],
        "turn_fraction": b["turn_fraction"],
    }
    return {
        "section": sec,
        "g": g,
        "soil": soil,
        "rover": rover,
        "tool": tool_si,
        "prospecting": prospecting,
        "berm": berm,
        "bounds": {k: tuple(v) for k, v in sec["bounds"].items()},
        "ride": sec["ride"],
        "sweeps": sec["sweeps"],
        "handoff": sec["handoff"],
        "budget": sec["budget"],
    }
