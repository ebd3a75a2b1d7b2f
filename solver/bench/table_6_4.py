"""The six Table 6-4 wheels through the campaign's own decks, beside the thesis's Fig 6.4.

Each design of thesis Table 6-4 (ML, MA, MT, TO-1..3; relative density in percent, moduli
in MPa) runs both drive scenarios exactly as the campaign evaluates it:
``lunarwheel.wheel_evaluation.evaluate_wheel``, i.e. the campaign's mesh
(``component.mesh.write_wheel_mesh``), decks (``component.deck.deck_text``), solver and
objectives (eq 6.1), with the settings of ``config/thesis.yaml`` (or ``--config``). The
thesis's values are those its text reads off Fig 6.4 (section 6.1.3): ML 1.1 cm, 0.029 m^2,
0.63 deg; MA 6.5 cm, 0.053 m^2, 2.4 deg; MT 1.7 cm, 0.0285 m^2, 0.06 deg; the trade-offs
only as bounds (lateral within a 5 mm range, torsion at most 0.5 deg).

Besides the campaign's runs, the MT wheel runs in variants that each change one reading of
the thesis's set-up, to see which of them moves our objectives towards its numbers:

- ``earth_gravity``: gravity 9.81 m/s^2 on the wheel's own mass instead of the Moon's 1.62
  (Table 6-1's 490.5 N is 50 kg at 9.81 m/s^2; an 89 kg MT wheel then adds 873 N);
- ``startup_measured``: the whole drive measured, start-up ramp included
  (``OBJECTIVE_START=0``), instead of the steady part after it.

Usage::

    nice -n 10 .venv/bin/python solver/bench/table_6_4.py [--mesh 2 86 10] \
        [--record reference/table_6_4/objectives.json] [--out results/table_6_4]

Writes each run's outputs under ``--out`` and, with ``--record``, the compact record: per
design and variant the objectives, the wheel mass, the solver status and the settings used.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "workflow"))

from lunarwheel.cells.tradeoffs_thesis import thesis_tradeoffs  # noqa: E402
from lunarwheel.component.settings import component_settings  # noqa: E402
from lunarwheel.config import load_config  # noqa: E402
from lunarwheel.wheel_evaluation import evaluate_wheel  # noqa: E402

# Fig 6.4 as the thesis's text reads it (section 6.1.3): lateral (m), area (m^2), torsion (deg).
FIG_6_4 = {
    "ML": {"max_lateral_deflection": 0.011, "rms_contact_area": 0.029, "max_torsional_deflection_deg": 0.63},
    "MA": {"max_lateral_deflection": 0.065, "rms_contact_area": 0.053, "max_torsional_deflection_deg": 2.4},
    "MT": {"max_lateral_deflection": 0.017, "rms_contact_area": 0.0285, "max_torsional_deflection_deg": 0.06},
}
FIG_6_4_TRADEOFFS = "TO-1..3: lateral within a 5 mm range, torsion at most 0.5 deg, TO-1's area 33 % below TO-2's"

MATERIAL_KEYS = ("rho_rel", "E_xx", "E_yy", "E_zz", "G_xy", "G_yz", "G_zx", "nu_xy", "nu_yz", "nu_zx")


def wheel_mass(settings: dict, rho_rel: float) -> float:
    """Mass of the homogeneous core (kg): rho_rel x base density x annulus volume."""
    g = settings["geometry"]
    volume = math.pi / 4.0 * (g["D_w"] ** 2 - g["D_h"] ** 2) * g["b_w"]
    return rho_rel * settings["base_density"] * volume


def _objectives(result: dict) -> dict:
    lateral = result.get("max_lateral_deflection")
    torsion = result.get("max_torsional_deflection")
    return {
        "status": result["status"],
        "reason": result.get("reason"),
        "max_lateral_deflection": lateral,
        "rms_contact_area": result.get("rms_contact_area"),
        "max_torsional_deflection": torsion,
        "max_torsional_deflection_deg": None if torsion is None else math.degrees(torsion),
    }


def run_design(settings, physical, out, solver, startup_measured=False) -> dict:
    """Both scenarios of one wheel; ``startup_measured`` measures from the drive's start."""
    if not startup_measured:
        return _objectives(evaluate_wheel(settings, physical, ["maneuver", "obstacle"], out, solver, frames=0))
    # The campaign's deck with OBJECTIVE_START=0 added to its *OUTPUT card (solver/DECK.md):
    # evaluate_wheel writes the deck, so patch deck_text for this call only.
    from lunarwheel import wheel_evaluation
    from lunarwheel.component import deck as deck_module

    original = deck_module.deck_text

    def deck_from_start(*args, **kwargs):
        text = original(*args, **kwargs)
        lines = [line + ", OBJECTIVE_START=0.0" if line.startswith("*OUTPUT") else line for line in text.splitlines()]
        return "\n".join(lines) + "\n"

    deck_module.deck_text = deck_from_start
    try:
        return _objectives(wheel_evaluation.evaluate_wheel(settings, physical, ["maneuver"], out, solver, frames=0))
    finally:
        deck_module.deck_text = original


def peak_strains(settings, physical, out, solver) -> dict:
    """Largest strains of the core over each scenario's run (campaign deck with strains on).

    Per scenario: the largest compressive and tensile normal strain and the largest
    engineering shear strain of any element at any strain frame (material axes, element
    centre; ``strains.bin``, solver/DECK.md), and when each occurs.
    """
    import numpy as np

    from lunarwheel.component.deck import deck_text
    from lunarwheel.component.mesh import write_wheel_mesh
    from lunarwheel.wheelsim.run import run_deck
    from lunarwheel.wheelsim.strains import read_strain_history

    out = Path(out)
    info = write_wheel_mesh(settings, out / "mesh.inp", out / "mesh.json")
    peaks = {}
    for scenario in ("maneuver", "obstacle"):
        workdir = out / scenario
        workdir.mkdir(parents=True, exist_ok=True)
        deck = deck_text(settings, physical, scenario, "../mesh.inp", info, strain_interval=0.01)
        (workdir / "deck.inp").write_text(deck)
        result = run_deck(solver, workdir, settings["simulation"]["timeout"])
        history = read_strain_history(workdir / "strains.bin")
        times, strains = np.asarray(history[0]), np.asarray(history[2])
        normal, shear = strains[:, :, :3], strains[:, :, 3:]
        peaks[scenario] = {
            "status": result["status"],
            "min_normal": float(normal.min()),
            "max_normal": float(normal.max()),
            "max_abs_shear": float(np.abs(shear).max()),
            "time_of_min_normal": float(times[np.unravel_index(normal.argmin(), normal.shape)[0]]),
        }
    return peaks


def drive_loads(folder) -> dict:
    """The MT runs' loads over their measured parts: the manoeuvre's mean lateral hub force
    (N) and the obstacle's peak hub torque (N m), from ``history.csv`` and ``summary.json``."""
    import pandas as pd

    loads = {}
    for scenario, column, how in (("maneuver", "hub_fy", "mean"), ("obstacle", "hub_torque", "peak")):
        history = pd.read_csv(Path(folder) / scenario / "history.csv")
        start = json.loads((Path(folder) / scenario / "summary.json").read_text())["objective_start"]
        drive = history[history["phase"] == 1]
        settle_end = history.loc[history["phase"] == 0, "time"].max()
        measured = drive.loc[drive["time"] >= settle_end + start, column].abs()
        loads[scenario] = float(measured.mean() if how == "mean" else measured.max())
    return {"lateral_force": loads["maneuver"], "torque": loads["obstacle"]}


def independent_evidence(settings, folder) -> dict:
    """Static stiffness of the MT wheel in wheelsim, CalculiX and closed form
    (``static_stiffness.py``), and its banded patch under the MT runs' own loads."""
    sys.path.insert(0, str(Path(__file__).parent))
    import static_stiffness as st

    constants = st.mt_constants("MT")
    mesh = [settings["mesh"][k] for k in ("radial", "circumferential", "axial")]
    work = Path(folder) / "evidence"
    hand = st.hand_stiffness(constants)
    evidence = {"mesh": mesh, "hand_K_T_exact": hand["K_T"], "hand_K_L_upper_bound": hand["K_L"]}
    for kind, key in (("torsion", "K_T"), ("lateral", "K_L")):
        evidence[f"wheelsim_{key}"] = st.wheelsim_stiffness(kind, mesh, constants, work / f"ws_{kind}")
        if st.ccx_available():
            evidence[f"calculix_{key}"] = st.calculix_stiffness(kind, mesh, constants, work / f"ccx_{kind}")
    loads = drive_loads(Path(folder) / "MT")
    evidence["patch_loads"] = loads
    band = settings["tread_band"]["thickness"] if settings["tread_band"]["enabled"] else 0.0
    evidence["wheelsim_patch"] = st.wheelsim_patch_response(
        mesh, constants, work / "ws_patch", loads["lateral_force"], loads["torque"], band=band
    )
    if st.ccx_available():
        evidence["calculix_patch"] = st.calculix_patch_response(
            mesh, constants, work / "ccx_patch", loads["lateral_force"], loads["torque"], band=band
        )
    return evidence


def reading(record: dict) -> str | None:
    """The one-paragraph reading the report shows, from the record's own numbers."""
    try:
        mt, ev = record["designs"]["MT"], record["evidence"]
        earth = record["variants"]["earth_gravity"]
        cx_patch = ev["calculix_patch"]
    except KeyError:
        return None
    k_lat = ev["patch_loads"]["lateral_force"] / cx_patch["lateral_deflection"]
    needed = FIG_6_4["MT"]["max_lateral_deflection"] * k_lat
    return (
        "For the wheel that thesis Tables 6-1 and 6-4 define, the project's objectives are the right ones: the "
        f"MT core's static torsional stiffness is {ev['wheelsim_K_T']:.4g} N m/rad in wheelsim, "
        f"{ev['calculix_K_T']:.4g} in CalculiX and {ev['hand_K_T_exact']:.4g} by the exact closed form of the "
        f"orthotropic annulus; its lateral stiffness {ev['wheelsim_K_L']:.4g} N/m against CalculiX's "
        f"{ev['calculix_K_L']:.4g}; the banded wheel's patch under the MT runs' loads "
        f"({ev['patch_loads']['lateral_force']:.1f} N, {ev['patch_loads']['torque']:.1f} N m) deflects "
        f"{ev['wheelsim_patch']['lateral_deflection'] * 1e3:.3f} mm in wheelsim and "
        f"{cx_patch['lateral_deflection'] * 1e3:.3f} mm in CalculiX. With these moduli the thesis's 1.7 cm of "
        f"lateral deflection for MT would need {needed / 1e3:.1f} kN across the patch, where friction caps it near "
        f"0.3 times the load on the ground; ours is {mt['max_lateral_deflection'] * 1e3:.3f} mm. Gravity 9.81 "
        f"instead of 1.62 m/s^2 on the 89 kg core brings the MT torsion to {earth['max_torsional_deflection_deg']:.3f}"
        f" deg (thesis 0.06) but the lateral deflection only to {earth['max_lateral_deflection'] * 1e3:.2f} mm. The "
        "thesis's magnitudes rest on something its text does not state (another unit of the moduli, another load "
        "or another measure of the deflections); the soft trade-offs (TO-1..3) reach its centimetres, at strains "
        "beyond the solver's law (solver/DECK.md)."
    )


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--config", default=str(REPO / "config" / "thesis.yaml"))
    parser.add_argument("--mesh", type=int, nargs=3, metavar=("RADIAL", "CIRC", "AXIAL"), help="override the mesh")
    parser.add_argument("--solver", default=str(REPO / "solver" / "build" / "wheelsim"))
    parser.add_argument("--out", default=str(REPO / "results" / "table_6_4"))
    parser.add_argument("--designs", nargs="*", default=["ML", "MA", "MT", "TO-1", "TO-2", "TO-3"])
    parser.add_argument("--strains", nargs="*", default=[], help="designs whose peak strains to measure")
    parser.add_argument("--no-variants", action="store_true", help="skip the MT variants")
    parser.add_argument("--record", help="write the compact record (JSON) here")
    parser.add_argument(
        "--evidence", action="store_true", help="also the static stiffness evidence (needs the MT runs in --out)"
    )
    args = parser.parse_args(argv)

    section = load_config(args.config)["component"]
    if args.mesh:
        section = {**section, "mesh": dict(zip(("radial", "circumferential", "axial"), args.mesh, strict=True))}
    settings = component_settings(section)
    table = thesis_tradeoffs().set_index("tradeoff")
    unknown = [name for name in [*args.designs, *args.strains] if name not in table.index]
    if unknown:
        parser.error(f"unknown Table 6-4 design {unknown[0]!r} (known: {', '.join(table.index)})")
    out = Path(args.out)
    record = {
        "config": str(Path(args.config).resolve().relative_to(REPO)),
        "mesh": settings["mesh"],
        "tread_band": settings["tread_band"],
        "gravity": settings["simulation"]["gravity"],
        "simulation": settings["simulation"],
        "base_density": settings["base_density"],
        "loads": {name: settings["scenarios"][name]["load"] for name in ("maneuver", "obstacle")},
        "thesis_fig_6_4": FIG_6_4,
        "thesis_fig_6_4_tradeoffs": FIG_6_4_TRADEOFFS,
        "designs": {},
        "variants": {},
    }
    print(
        f"{'design':6} {'mass kg':>8} {'lateral mm':>11} {'thesis':>7} {'area m^2':>9} {'thesis':>7} "
        f"{'torsion deg':>11} {'thesis':>7}  status"
    )
    for name in args.designs:
        physical = {key: float(table.loc[name, key]) for key in MATERIAL_KEYS}
        start = time.perf_counter()
        objectives = run_design(settings, physical, out / name, args.solver)
        objectives["wall_s"] = round(time.perf_counter() - start, 1)
        objectives["wheel_mass_kg"] = wheel_mass(settings, physical["rho_rel"])
        record["designs"][name] = {"material": physical, **objectives}
        _print_row(name, objectives, FIG_6_4.get(name, {}))
    if not args.no_variants:
        physical = {key: float(table.loc["MT", key]) for key in MATERIAL_KEYS}
        earth = component_settings({**section, "simulation": {**section.get("simulation", {}), "gravity": 9.81}})
        variants = {
            "earth_gravity": lambda: run_design(earth, physical, out / "MT_earth_gravity", args.solver),
            "startup_measured": lambda: run_design(
                settings, physical, out / "MT_startup_measured", args.solver, startup_measured=True
            ),
        }
        for variant, run in variants.items():
            objectives = run()
            record["variants"][variant] = objectives
            _print_row(f"MT {variant}", objectives, FIG_6_4["MT"])
    record["peak_strains"] = {}
    for name in args.strains:
        physical = {key: float(table.loc[name, key]) for key in MATERIAL_KEYS}
        record["peak_strains"][name] = peaks = peak_strains(settings, physical, out / f"{name}_strains", args.solver)
        print(f"{name} peak strains: " + ", ".join(f"{s}: {v}" for s, v in peaks.items()), flush=True)
    if args.evidence:
        record["evidence"] = independent_evidence(settings, out)
        print("evidence: " + json.dumps(record["evidence"]), flush=True)
    if args.record:
        path = Path(args.record)
        path.parent.mkdir(parents=True, exist_ok=True)
        if path.exists():  # keep what this run did not redo (and the hand-written reading)
            old = json.loads(path.read_text())
            for key in ("designs", "variants", "peak_strains"):
                record[key] = {**old.get(key, {}), **record[key]}
            record = {**{k: v for k, v in old.items() if k not in record}, **record}
        record["reading"] = reading(record)
        path.write_text(json.dumps(record, indent=1, sort_keys=False) + "\n")
    return 0


def _fmt(value, factor=1.0, digits=4):
    return "-" if value is None else f"{value * factor:.{digits}g}"


def _print_row(name, ours, thesis):
    print(
        f"{name:6} {_fmt(ours.get('wheel_mass_kg')):>8} {_fmt(ours['max_lateral_deflection'], 1e3):>11} "
        f"{_fmt(thesis.get('max_lateral_deflection'), 1e3):>7} {_fmt(ours['rms_contact_area']):>9} "
        f"{_fmt(thesis.get('rms_contact_area')):>7} {_fmt(ours['max_torsional_deflection_deg']):>11} "
        f"{_fmt(thesis.get('max_torsional_deflection_deg')):>7}  {ours['status']}",
        flush=True,
    )


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (RuntimeError, ValueError, OSError, KeyError) as exc:  # bad input or a failed tool: one line
        print(f"table_6_4.py: {exc}", file=sys.stderr)
        sys.exit(2)
