"""A tiny campaign's hand-offs for the verification stage: small wheel, short drives.

The wheel is 0.2 m across with a 0.1 m hub and 0.04 m wide; one trade-off ``MT`` with a
cubic SS304 cell of 2 cm and 0.5 mm struts. The trade-off's objectives and the system
targets are given numbers (they are what the errors are measured against, not results).
"""

import json

import pandas as pd

GEOMETRY = {"D_w": 0.2, "b_w": 0.04, "D_h": 0.1, "ground_gap": 0.0001}
#: 1 cm of drive in each scenario (0.033 s at 0.3 m/s, 0.1 s at 0.1 m/s of real drive),
#: compressed 2 times, after 0.08 s of settling; the objectives from the end of the ramp.
COMPONENT = {
    "simulation": {"history_points": 50},
    "quasi_static": {
        name: {
            "dt": 0.0,
            "compression": 2.0,
            "settle_time": 0.08,
            "ramp": 0.2 * drive,
            "startup": 0.0,
            "drive_damping": 75.0,
            "drive_time": drive,
        }
        for name, drive in (("maneuver", 0.01 / 0.3), ("obstacle", 0.01 / 0.1))
    },
    "scenarios": {
        "maneuver": {"load": 10.0, "omega": 0.29, "vy": 0.3},
        "obstacle": {
            "load": 10.0,
            "omega": 0.29,
            "vx": 0.1,
            "obstacle_height": 0.005,
            "obstacle_edge_radius": 0.002,
            "obstacle_clearance": 0.01,
        },
    },
}
# dt 4e-5 s: the 4-element struts' stable step needs more added mass than the solver allows
# (about 340 times the wheel's): the stage cuts it (verification.stage.smaller_dt).
VERIFICATION = {"band": {"circumferential": 32, "axial": 2}, "dt": 4e-5, "frames": 3, "timeout": 600}
TRADEOFF = {"max_lateral_deflection": 2e-3, "rms_contact_area": 4e-4, "max_torsional_deflection": 1e-3}
TARGETS = {
    "D_w": 0.2,
    "b_w": 0.04,
    "D_h": 0.1,
    "W_w": 490.5,
    "K_V": 2090.0,
    "K_L": 98100.0,
    "K_T": 5000.0,
    "y_targets": {"lateral_deflection": 0.005, "contact_area": 0.02, "torsional_deflection": 1e-4},
}
CELL_PARAMS = {"t_cell": 5e-4, "L_cell": 0.02}


def write_tiny_campaign(folder):
    """Write tradeoffs.parquet, cells.parquet, targets.json, mesh.json; return their paths."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = {name: folder / name for name in ("tradeoffs.parquet", "cells.parquet", "targets.json", "mesh.json")}
    pd.DataFrame([{"tradeoff": "MT", **TRADEOFF}]).to_parquet(paths["tradeoffs.parquet"])
    cells = [
        {
            "tradeoff": "MT",
            "cell": "cubic",
            "material": "SS304",
            "fit": "all",
            "feasible": True,
            "e_s": 0.5,
            "params": json.dumps(CELL_PARAMS),
            "rho_rel": 3 * 5e-4**2 / 0.02**2,
            "yield_utilisation": 0.1,
            "buckling_utilisation": 0.2,
        },
        # not verified: infeasible, and a single-property fit
        {
            "tradeoff": "MT",
            "cell": "bcc",
            "material": "SS304",
            "fit": "all",
            "feasible": False,
            "e_s": 0.1,
            "params": json.dumps(CELL_PARAMS),
            "rho_rel": 0.01,
        },
        {
            "tradeoff": "MT",
            "cell": "cubic",
            "material": "PP",
            "fit": "G_zx",
            "feasible": True,
            "e_s": 0.01,
            "params": json.dumps(CELL_PARAMS),
            "rho_rel": 0.01,
        },
    ]
    pd.DataFrame(cells).to_parquet(paths["cells.parquet"])
    paths["targets.json"].write_text(json.dumps(TARGETS))
    paths["mesh.json"].write_text(json.dumps({"geometry": GEOMETRY}))
    return paths
