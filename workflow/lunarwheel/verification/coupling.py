"""Errors of a directly modelled wheel: component level (Table 6-10) and system level (Table 6-11).

Component level (section 6.3.1): ``e_k = (y_k,lattice - y_k*) / y_k*`` for each objective
against the homogeneous trade-off y_k* the cell was fitted to (negative: the lattice wheel
does better than its target).

System level (section 6.3.2): the system stage's targets y_k,sys are the coupling models
q_k of its optimum wheel, ``q_1 = R_L / K_L`` (eq 6.6), ``q_3 = T_w / K_T`` (eq 6.7) and
``q_2 = 2 sqrt(D_w delta - delta^2) b_w`` with ``delta = W_w / K_V`` (eq 6.8; the thesis
prints ``K_V / W_w``, a slip: that ratio is not a length), as ``targets.json`` writes them
(:mod:`lunarwheel.system.handoff`). The lattice wheel's objectives are set beside them, with
the relative error, and turned back through the same q_k into the stiffnesses the wheel
shows the system level: ``K_L = R_L / delta_lat``, ``K_T = T_w / theta_tors`` and, inverting
eq 6.8, ``delta = (D_w - sqrt(D_w^2 - (A / b_w)^2)) / 2``, ``K_V = W_w / delta``. The loads
``R_L`` and ``T_w`` are those of the system stage, recovered from its targets and
stiffnesses (``R_L = y_1 K_L``, ``T_w = y_3 K_T``).
"""

from __future__ import annotations

import math

__all__ = ["OBJECTIVES", "component_errors", "system_loads", "equivalent_stiffness", "system_errors"]

# objective column -> (targets.json y_targets key, thesis symbol)
OBJECTIVES = {
    "max_lateral_deflection": ("lateral_deflection", "y1"),
    "rms_contact_area": ("contact_area", "y2"),
    "max_torsional_deflection": ("torsional_deflection", "y3"),
}


def component_errors(lattice, homogeneous):
    """``{e_y1, e_y2, e_y3}`` relative errors of the lattice wheel's objectives (-).

    An objective missing from ``lattice`` (its scenario was not this row's) gives NaN.
    """
    out = {}
    for column, (_, symbol) in OBJECTIVES.items():
        value, reference = lattice.get(column, math.nan), homogeneous.get(column, math.nan)
        ok = value is not None and reference not in (None, 0.0) and math.isfinite(value) and math.isfinite(reference)
        out[f"e_{symbol}"] = (value - reference) / reference if ok else math.nan
    return out


def system_loads(targets):
    """``R_L`` (N) and ``T_w`` (N m) behind the system targets (eqs 6.6, 6.7 inverted)."""
    y = targets["y_targets"]
    return {"R_L": y["lateral_deflection"] * targets["K_L"], "T_w": y["torsional_deflection"] * targets["K_T"]}


def equivalent_stiffness(objectives, targets):
    """``K_L`` (N/m), ``K_V`` (N/m), ``K_T`` (N m/rad) a wheel with these objectives shows
    through q_1..q_3 (NaN where an objective is missing, not positive, or the area exceeds
    the wheel's widest chord)."""
    loads = system_loads(targets)
    D_w, b_w, W_w = targets["D_w"], targets["b_w"], targets["W_w"]

    def ratio(load, value):
        return load / value if value is not None and math.isfinite(value) and value > 0 else math.nan

    area = objectives.get("rms_contact_area", math.nan)
    K_V = math.nan
    if area is not None and math.isfinite(area) and 0 < area / b_w <= D_w:
        delta = 0.5 * (D_w - math.sqrt(D_w**2 - (area / b_w) ** 2))
        K_V = W_w / delta
    return {
        "K_L": ratio(loads["R_L"], objectives.get("max_lateral_deflection", math.nan)),
        "K_V": K_V,
        "K_T": ratio(loads["T_w"], objectives.get("max_torsional_deflection", math.nan)),
    }


def system_errors(objectives, targets):
    """Table 6-11 for one wheel: ``sys_y1..3`` (the targets), ``e_sys_y1..3`` (relative
    errors of the objectives against them) and ``K_L_eq``, ``K_V_eq``, ``K_T_eq``."""
    out = {}
    for column, (key, symbol) in OBJECTIVES.items():
        target = targets["y_targets"][key]
        value = objectives.get(column, math.nan)
        out[f"sys_{symbol}"] = target
        out[f"e_sys_{symbol}"] = (value - target) / target if value is not None and math.isfinite(value) else math.nan
    stiff = equivalent_stiffness(objectives, targets)
    out.update({f"{k}_eq": v for k, v in stiff.items()})
    return out
