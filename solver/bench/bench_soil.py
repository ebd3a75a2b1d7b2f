"""Benchmark the terramechanics ground (*SOIL) against the rigid ground on a campaign evaluation.

The evaluation is the default campaign's (config/config.yaml's component section: its mesh,
settings and both Table 6-1 scenarios), written by the campaign's own deck writer
(``lunarwheel.component.deck.deck_text``) for a design in the middle of the design space,
once with every scenario on ``ground: rigid`` and once on ``ground: terramechanics`` (the
system level's soil, Table 4-5). Each deck runs N times on one core; printed per scenario and
ground: the median wall time, steps, the soil's share of the step (the profile's ``contact``
phase) and the figures the soil reports; then the ratio of the medians, terramechanics over
rigid, per scenario and for the evaluation (both scenarios). Target: at most 1.5.

Usage::

    .venv/bin/python solver/bench/bench_soil.py [--repeat 5] [--json out.json] [--design 0.5]

Run it on an otherwise idle machine (``chrt -f 10`` in front keeps other processes off its
core): the wall times are only comparable between runs without other load.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import yaml

REPO = Path(__file__).resolve().parents[2]
TARGET_RATIO = 1.5


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs per deck (median reported)")
    parser.add_argument("--binary", type=Path, default=REPO / "solver" / "build" / "wheelsim")
    parser.add_argument("--config", type=Path, default=REPO / "config" / "config.yaml")
    parser.add_argument("--design", type=float, default=0.5, help="every design variable at this fraction of its range")
    parser.add_argument("--json", type=Path, help="write the figures here")
    parser.add_argument("--keep", type=Path, help="keep the decks and outputs in this folder")
    return parser.parse_args(argv)


def campaign_decks(config_path, design, folder):
    """Mesh and decks of one evaluation of the campaign in ``config_path``, per ground."""
    from lunarwheel.component.deck import deck_text
    from lunarwheel.component.design_space import to_physical, variable_names
    from lunarwheel.component.mesh import write_wheel_mesh
    from lunarwheel.component.settings import component_settings, with_system_soil
    from lunarwheel.config import validate_config

    config = validate_config(yaml.safe_load(Path(config_path).read_text()))
    decks = {}
    for ground in ("rigid", "terramechanics"):
        section = json.loads(json.dumps(config["component"]))
        for scenario in section["scenarios"].values():
            scenario["ground"] = ground
        settings = component_settings(with_system_soil(section, config["system"]["environment"]))
        if settings["geometry"]["source"] != "explicit":
            settings["geometry"]["source"] = "explicit"  # the bench runs without the system stage
        info = write_wheel_mesh(settings, folder / "mesh.inp", folder / "mesh.json")
        n = len(variable_names(settings["layers"]))
        physical = to_physical(np.full(n, design), settings["design_space"], settings["layers"])
        for name in settings["scenarios"]:
            path = folder / ground / name / "deck.inp"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(deck_text(settings, physical, name, "../../mesh.inp", info))
            decks[(name, ground)] = path
    return decks


def run(binary, deck, repeat):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    walls, summary = [], None
    for k in range(repeat):
        out = deck.parent / f"out{k}"
        proc = subprocess.run([str(binary), str(deck), "-o", str(out)], capture_output=True, text=True, env=env)
        if proc.returncode != 0:
            raise SystemExit(f"{deck}: exit {proc.returncode}: {proc.stderr.strip()}")
        summary = json.loads((out / "summary.json").read_text())
        walls.append(summary["wall_time_s"])
    return walls, summary


def main(argv=None):
    args = parse_args(argv)
    subprocess.run(["make", "-C", str(REPO / "solver")], check=True, capture_output=True)
    folder = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="bench_soil_"))
    folder.mkdir(parents=True, exist_ok=True)
    decks = campaign_decks(args.config, args.design, folder)
    figures = {}
    for (name, ground), deck in decks.items():
        walls, summary = run(args.binary, deck, args.repeat)
        profile = summary["profile"]
        row = {
            "median_wall_s": statistics.median(walls),
            "walls_s": walls,
            "steps": summary["steps"],
            "contact_share": profile["contact"] / profile["total"] if profile["total"] > 0 else 0.0,
            "rms_contact_area": summary["rms_contact_area"],
            "max_lateral_deflection": summary["max_lateral_deflection"],
            "max_torsional_deflection": summary["max_torsional_deflection"],
            "energy_error_max": summary["energy_error_max"],
        }
        for key in ("sinkage", "motion_resistance", "thrust", "drawbar_pull", "slip", "soil_cells"):
            if key in summary:
                row[key] = summary[key]
        figures[f"{name}/{ground}"] = row
        print(
            f"{name:9s} {ground:15s} median {row['median_wall_s']:.3f} s over {args.repeat} "
            f"(min {min(walls):.3f}, max {max(walls):.3f}), {row['steps']} steps, contact phase "
            f"{100 * row['contact_share']:.1f} %, RMS area {row['rms_contact_area']:.4g} m^2"
            + (
                f", sinkage {row['sinkage'] * 1e3:.2f} mm, R {row['motion_resistance']:.1f} N, "
                f"DP {row['drawbar_pull']:.1f} N, {row['soil_cells']} cells"
                if "sinkage" in row
                else ""
            ),
            flush=True,
        )
    ratios = {}
    for name in {n for n, _ in decks}:
        ratios[name] = figures[f"{name}/terramechanics"]["median_wall_s"] / figures[f"{name}/rigid"]["median_wall_s"]
    total = {g: sum(figures[f"{n}/{g}"]["median_wall_s"] for n in ratios) for g in ("rigid", "terramechanics")}
    ratios["evaluation"] = total["terramechanics"] / total["rigid"]
    for name, ratio in sorted(ratios.items()):
        print(f"ratio terramechanics / rigid, {name}: {ratio:.3f} (target <= {TARGET_RATIO})")
    if args.json:
        args.json.write_text(json.dumps({"figures": figures, "ratios": ratios}, indent=2, sort_keys=True))
    return 0 if ratios["evaluation"] <= TARGET_RATIO else 1


if __name__ == "__main__":
    sys.exit(main())
