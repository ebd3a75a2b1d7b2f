"""Quasi-static validity of the drive simulations on the thesis wheel.

The campaign runs each drive scenario with mass scaling, a compressed drive time and a
penalty contact. Those are numerical devices: the objectives they feed (max lateral
deflection, RMS contact area, max torsional deflection; thesis eq 6.1) describe a slow
(quasi-static) maneuver and must not depend on them. Each device is perturbed on its own:
halving the added mass (the target step DT divided by sqrt 2, mass scaling adding
rho (DT / dt_e)^2 per element), halving the drive-time compression (half the speeds, twice
the time, same path), doubling the contact penalty. Each objective must change by less
than 5 %.

Geometry D_w 0.61, b_w 0.254, D_h 0.3 m (Table 6-1); core: Table 6-4 solution MT;
1 mm 304 steel tread band (Table 6-5). The normal suite runs a coarse mesh through the
maneuver; the thesis-size mesh and both scenarios are ``slow`` (covered by
solver/bench/bench_wheel.py).
"""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from wsharness import cpu_count, run_ok
from wheel_model import scenario_deck, wheel_mesh

OBJECTIVES = {"maneuver": ["max_lateral_deflection", "rms_contact_area", "max_torsional_deflection"],
              "obstacle": ["max_torsional_deflection", "rms_contact_area"]}


def _variants(base_dt, base_compression):
    return {
        "baseline": dict(dt=base_dt, compression=base_compression),
        "half-added-mass": dict(dt=base_dt / np.sqrt(2), compression=base_compression),
        "half-compression": dict(dt=base_dt, compression=base_compression / 2),
        "double-penalty": dict(dt=base_dt, compression=base_compression, penalty="double"),
    }


def _sensitivity(wheelsim, tmp_path, scenario, wheel, base_dt, base_compression, settle_time, timeout,
                 real_drive_time, real_ramp):
    mesh_file = tmp_path / "wheel.inp"
    wheel.mesh.write(mesh_file, file_format="abaqus")
    variants = _variants(base_dt, base_compression)

    def run(name, penalty=None):
        options = dict(variants[name])
        options.pop("penalty", None)
        deck = tmp_path / f"{name}.deck"
        deck.write_text(scenario_deck(scenario, settle_time=settle_time, penalty=penalty,
                                      real_drive_time=real_drive_time, real_ramp=real_ramp, **options))
        return run_ok(wheelsim, deck, outdir=tmp_path / name, timeout=timeout)

    baseline = run("baseline")
    penalty = 2 * baseline.summary()["penalty"]
    jobs = [("half-added-mass", None), ("half-compression", None), ("double-penalty", penalty)]
    with ThreadPoolExecutor(max_workers=cpu_count()) as pool:
        runs = dict(zip([j[0] for j in jobs], pool.map(lambda j: run(*j), jobs)))
    base = baseline.summary()
    versions = {name: r.summary()["version"] for name, r in runs.items()}
    assert set(versions.values()) == {base["version"]}, f"solver rebuilt during the comparison: {versions}"
    # The perturbations did what they say.
    half_mass = runs["half-added-mass"].summary()
    assert half_mass["added_mass"] < 0.6 * base["added_mass"], (half_mass["added_mass"], base["added_mass"])
    assert runs["double-penalty"].summary()["penalty"] == pytest.approx(penalty)
    changes = {}
    for name, variant in runs.items():
        summary = variant.summary()
        for key in OBJECTIVES[scenario]:
            assert base[key] > 0, f"baseline {key} is zero: nothing to compare"
            changes[(name, key)] = summary[key] / base[key] - 1
    report = {f"{n}/{k}": f"{v:+.2%}" for (n, k), v in changes.items()}
    bad = {k: v for k, v in report.items() if abs(changes[tuple(k.split("/"))]) >= 0.05}
    assert not bad, f"{scenario}: objectives moved by 5 % or more: {bad} (all: {report}, baseline {base})"


# Baseline devices: the solver's (selective) mass scaling to DT = 5e-5 s (stable step 8.4e-6 s;
# added mass about 29 times the wheel's, on deformation modes only), the drive at half the
# Table 6-1 rates over twice the time (compression 0.5) with a 0.3 s real ramp (0.6 s
# run) and 0.5 s of real drive, 0.2 s of settling, the default penalty. Measured on this
# wheel: with a 0.1 s real ramp, or at full rate (compression 1), max lateral deflection
# moves by 7-17 % and max torsional deflection by 11-23 % when the rates are halved again:
# the ramp transient sets the maxima.
def test_coarse_wheel_maneuver_is_quasi_static(wheelsim, tmp_path):
    wheel = wheel_mesh(n_radial=2, n_circ=36, n_axial=3)
    _sensitivity(wheelsim, tmp_path, "maneuver", wheel, base_dt=5e-5, base_compression=0.5, settle_time=0.2,
                 timeout=900, real_drive_time=0.5, real_ramp=0.3)


@pytest.mark.slow
@pytest.mark.parametrize("scenario", ["maneuver", "obstacle"])
def test_thesis_wheel_is_quasi_static(wheelsim, tmp_path, scenario):
    wheel = wheel_mesh(n_radial=2, n_circ=86, n_axial=10)
    _sensitivity(wheelsim, tmp_path, scenario, wheel, base_dt=2e-5, base_compression=0.5, settle_time=0.2,
                 timeout=7200, real_drive_time=0.5 if scenario == "maneuver" else 1.6, real_ramp=0.3)
