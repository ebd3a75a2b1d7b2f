"""Benchmark wheelsim on the thesis-size homogeneous wheel through both drive scenarios.

The decks are the thesis campaign's own (config/thesis.yaml through
``lunarwheel.component.mesh.write_wheel_mesh`` and ``lunarwheel.component.deck.deck_text``,
as ``wheel_model.campaign_decks`` writes them): D_w 0.61, b_w 0.254, D_h 0.3 m (thesis
Table 6-1), a structured hexahedral core (Table 6-4 solution MT on the campaign's
cylindrical axes; 2 x 86 x 10 = 1,720 hexahedra) with a 1 mm 304-steel tread band of
86 x 18 = 1,548 shells tied to its outer surface (as in thesis section 6.1); scenarios of
Table 6-1 (maneuver: W 490.5 N, omega 0.29 rad/s, v 0.3 m/s along y, mu 0.3; obstacle: v
0.1 m/s along x over a 30 mm step) under each scenario's quasi-static policy
(``component.quasi_static``). Each scenario runs N times on one core; printed per
scenario: median wall time, steps, element updates per second and microseconds per
element per step (from summary.json's steps, n_elements and wall_time_s), the solver's
per-phase profile, and the figures the quasi-static check compares.

Usage::

    .venv/bin/python solver/bench/bench_wheel.py [--repeat 3] [--json out.json]

Targets: each scenario < 10 s wall on one core; < 1 us per element-step; the element kernels
(the profile's kernel phase) <= 0.25 us per element-step.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tests" / "solver"))
sys.path.insert(0, str(REPO / "workflow"))

from wheel_model import THESIS_MESH, campaign_decks, thesis_settings  # noqa: E402  (the campaign's decks)

TARGET_WALL_S = 10.0
TARGET_US_PER_ELEMENT_STEP = 1.0
TARGET_US_PER_ELEMENT_STEP_KERNELS = 0.25  # the element kernels alone: the profile's kernel phase


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per scenario (median reported)")
    parser.add_argument("--binary", type=Path, default=REPO / "solver" / "build" / "wheelsim")
    parser.add_argument("--no-build", action="store_true", help="do not run make -C solver first")
    parser.add_argument("--n-radial", type=int, default=THESIS_MESH["n_radial"])
    parser.add_argument("--n-circ", type=int, default=THESIS_MESH["n_circ"])
    parser.add_argument("--n-axial", type=int, default=THESIS_MESH["n_axial"])
    parser.add_argument(
        "--band-axial",
        type=int,
        default=THESIS_MESH["band_axial"],
        help="band divisions across the width, tied to the core; 0: the band shares the core's nodes",
    )
    # unset: each scenario's policy (component.quasi_static of config/thesis.yaml), whose
    # quasi-static validity tests/solver/test_quasi_static.py checks; set: the same value for both
    parser.add_argument("--dt", type=float, help="mass-scaling target step (s)")
    parser.add_argument("--compression", type=float, help="drive-time compression factor")
    parser.add_argument("--settle-time", type=float, help="settling time (s)")
    parser.add_argument("--ramp", type=float, help="uncompressed hub ramp (s)")
    parser.add_argument("--drive-damping", type=float, help="damping relative to the hub while driving (1/s)")
    parser.add_argument("--maneuver-time", type=float, help="uncompressed maneuver drive time (s)")
    parser.add_argument("--obstacle-time", type=float, help="uncompressed obstacle drive time (s)")
    parser.add_argument(
        "--mass-scaling",
        choices=["SELECTIVE", "CONVENTIONAL"],
        default=None,
        help="MASS_SCALING of *CONTROL (default: the solver's)",
    )
    parser.add_argument("--json", type=Path, help="also write the results here")
    parser.add_argument("--keep", type=Path, help="keep decks and outputs in this folder")
    return parser.parse_args(argv)


def bench_settings(args):
    """config/thesis.yaml's component settings with the options given on the command line."""
    changes = {}
    for scenario in ("maneuver", "obstacle"):
        given = {
            "dt": args.dt,
            "compression": args.compression,
            "settle_time": args.settle_time,
            "ramp": args.ramp,
            "drive_damping": args.drive_damping,
            "drive_time": getattr(args, f"{scenario}_time"),
        }
        changes[scenario] = {k: v for k, v in given.items() if v is not None}
    mesh = {"radial": args.n_radial, "circumferential": args.n_circ, "axial": args.n_axial}
    settings = thesis_settings(changes, mesh=mesh)
    settings["tread_band"]["tied_axial"] = args.band_axial if args.band_axial > 0 else None
    return thesis_settings(changes, mesh=mesh, tread_band=settings["tread_band"])


def run_once(binary, deck, outdir):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    proc = subprocess.run(
        [str(binary), str(deck), "-o", str(outdir), "-v"], capture_output=True, text=True, env=env, timeout=3600
    )
    summary_path = outdir / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.is_file() else {}
    if proc.returncode != 0:
        raise SystemExit(f"{deck}: wheelsim exit {proc.returncode}: {proc.stderr.strip()[-500:]}")
    return summary, proc.stderr


def main(argv=None):
    args = parse_args(argv)
    if not args.no_build:
        subprocess.run(["make", "-C", str(REPO / "solver")], check=True, capture_output=True)
    workdir = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="bench_wheel_"))
    workdir.mkdir(parents=True, exist_ok=True)
    # Run a private copy: a rebuild during the benchmark must not mix two solvers.
    binary = workdir / "wheelsim"
    shutil.copy2(args.binary, binary)
    version = subprocess.run([str(binary), "--version"], capture_output=True, text=True).stdout.strip()
    settings = bench_settings(args)
    decks = campaign_decks(workdir, settings)
    with open(workdir / "mesh.json", encoding="utf-8") as stream:
        info = json.load(stream)
    print(
        f"{version}; wheel {info['n_hexahedra']} hexahedra + {info['n_shells']} shells (config/thesis.yaml); "
        f"{args.repeat} runs per scenario"
    )
    results = {}
    for scenario in ("maneuver", "obstacle"):
        policy = settings["quasi_static"][scenario]
        print(
            f"{scenario:9s} DT {policy['dt']:g} s, compression {policy['compression']:g}, settle "
            f"{policy['settle_time']:g} s, ramp {policy['ramp']:g} s, drive {policy['drive_time']:g} s "
            f"(real, measured from {policy['ramp'] + policy['startup']:g} s), "
            f"drive damping {policy['drive_damping']:g} 1/s"
        )
        deck = decks[scenario]
        if args.mass_scaling:
            text = deck.read_text().replace("*CONTROL, ", f"*CONTROL, MASS_SCALING={args.mass_scaling}, ", 1)
            deck.write_text(text)
        walls, summaries = [], []
        for k in range(args.repeat):
            summary, log = run_once(binary, deck, workdir / f"{scenario}_{k}")
            walls.append(summary["wall_time_s"])
            summaries.append(summary)
        wall = statistics.median(walls)
        last = summaries[-1]
        element_steps = last["steps"] * last["n_elements"]
        per_second = element_steps / wall
        us = 1e6 * wall / element_steps
        profile = last.get("profile", {})
        # Element work = gather + element kernels + scatter (the solver's profile phases).
        element_phases = [profile[k] for k in ("gather", "kernel", "scatter") if k in profile]
        kernel = sum(element_phases) if element_phases else None
        # the element kernels alone, median over the runs like the wall time
        kernel_phases = [s["profile"]["kernel"] for s in summaries if "kernel" in s.get("profile", {})]
        us_kernels = 1e6 * statistics.median(kernel_phases) / element_steps if kernel_phases else None
        results[scenario] = dict(
            wall_time_s=walls,
            median_wall_time_s=wall,
            steps=last["steps"],
            n_elements=last["n_elements"],
            element_updates_per_s=per_second,
            us_per_element_step=us,
            profile=profile,
            us_per_element_step_elements_only=(1e6 * kernel / element_steps) if kernel else None,
            us_per_element_step_kernel_phase=us_kernels,
            policy=policy,
            dt_stable=last["dt_stable"],
            dt_used=last["dt_used"],
            added_mass_ratio=last["added_mass_ratio"],
            max_lateral_deflection=last["max_lateral_deflection"],
            rms_contact_area=last["rms_contact_area"],
            max_torsional_deflection=last["max_torsional_deflection"],
            energy_error=last["energy_error"],
        )
        verdict_wall = "ok" if wall < TARGET_WALL_S else "over target"
        verdict_us = "ok" if us < TARGET_US_PER_ELEMENT_STEP else "over target"
        print(
            f"{scenario:9s} median wall {wall:8.3f} s ({verdict_wall}, target < {TARGET_WALL_S:g} s); "
            f"steps {last['steps']}; {per_second:.3e} element updates/s; {us:.3f} us/element-step "
            f"({verdict_us}, target < {TARGET_US_PER_ELEMENT_STEP:g})"
        )
        if kernel is not None:
            print(
                f"{'':9s} element phases (gather+kernel+scatter) {kernel:.3f} s = "
                f"{1e6 * kernel / element_steps:.3f} us/element-step"
            )
        if us_kernels is not None:
            verdict_kernels = "ok" if us_kernels <= TARGET_US_PER_ELEMENT_STEP_KERNELS else "over target"
            print(
                f"{'':9s} element kernels (the kernel phase, median) {us_kernels:.3f} us/element-step "
                f"({verdict_kernels}, target <= {TARGET_US_PER_ELEMENT_STEP_KERNELS:g})"
            )
        if profile:
            print(f"{'':9s} profile (s): " + ", ".join(f"{k} {v:.3f}" for k, v in profile.items()))
        print(
            f"{'':9s} dt_stable {last['dt_stable']:.3e} s, dt_used {last['dt_used']:.3e} s, added mass ratio "
            f"{last['added_mass_ratio']:.3g}; max lateral {last['max_lateral_deflection']:.4e} m, RMS area "
            f"{last['rms_contact_area']:.4e} m^2, max torsional {last['max_torsional_deflection']:.4e} rad, "
            f"energy error {last['energy_error']:.2e}"
        )
    if args.json:
        tmp = args.json.with_name(args.json.name + ".tmp")
        tmp.write_text(
            json.dumps(
                dict(
                    version=version,
                    n_hex=info["n_hexahedra"],
                    n_shell=info["n_shells"],
                    args={k: str(v) for k, v in vars(args).items()},
                    results=results,
                ),
                indent=2,
            )
        )
        tmp.replace(args.json)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
