"""Quasi-static validity of the drive simulations on the thesis wheel (check 11).

The campaign runs each drive scenario with mass scaling, a compressed drive time and a
penalty contact. Those are numerical devices: the objectives they feed (thesis eq 6.1: the
maneuver's max lateral deflection, the obstacle run's RMS contact area and max torsional
deflection) describe a slow (quasi-static) drive and must not depend on them. Each device
is perturbed on its own from the scenario's policy (``component.quasi_static`` of
config/thesis.yaml, the one the benchmark times): halving the added mass (the target step
dt divided by sqrt 2, mass scaling adding rho (dt / dt_e)^2 per element), halving the
drive-time compression (half the speeds, twice the time, same path), doubling the contact
penalty, and halving the drive damping (the damping of the motion relative to the hub: it
resists the wheel's deformation rates, so it drags a wheel that dents on the step). Each
objective must change by less than 5 %.

The decks are the campaign's own: config/thesis.yaml's settings through
``write_wheel_mesh`` and ``deck_text`` (``wheel_model.campaign_decks``), for the Table 6-4
MT design on the campaign's cylindrical axes: D_w 0.61, b_w 0.254, D_h 0.3 m (Table 6-1),
a 1 mm 304 steel tread band (Table 6-5), the 30 mm step's edge rounded to 5 mm, 0.16 m
ahead of the hub. The objectives are measured from 0.25 s of real drive on (the policy's
ramp + startup): after the start-up swing of the tread's twist, which depends on the ramp
and on the damping. A slow case also runs each scenario with no device at all but the
penalty (no mass scaling, no compression; the drive damping has nothing to calm there but
the start) and requires the policy's objectives within 5 % of it.

The normal suite runs a coarse wheel (2 x 48 x 4 with a band on the core's nodes); the
thesis-size wheel (1,720 hexahedra and a band of 1,548 shells tied to them,
``wheel_model.THESIS_MESH``) is ``slow`` (a few minutes per scenario on 2 cores; the
benchmark runs its baseline).
"""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from wheel_model import THESIS_MESH, campaign_decks, thesis_settings
from wsharness import cpu_count, run_ok

#: The objectives each scenario feeds (lunarwheel.objectives).
OBJECTIVES = {"maneuver": ["max_lateral_deflection"], "obstacle": ["rms_contact_area", "max_torsional_deflection"]}
MESHES = {
    "coarse": dict(mesh={"radial": 2, "circumferential": 48, "axial": 4}, tied_axial=None),
    "thesis": dict(
        mesh={
            "radial": THESIS_MESH["n_radial"],
            "circumferential": THESIS_MESH["n_circ"],
            "axial": THESIS_MESH["n_axial"],
        },
        tied_axial=THESIS_MESH["band_axial"],
    ),
}
VARIANTS = ("half-added-mass", "half-compression", "double-penalty", "half-drive-damping")

_cache = {}


def _settings(size, scenario, **policy_changes):
    """config/thesis.yaml on the ``size`` wheel, the scenario's policy changed."""
    base = thesis_settings()
    band = {**base["tread_band"], "tied_axial": MESHES[size]["tied_axial"]}
    return thesis_settings({scenario: policy_changes}, mesh=MESHES[size]["mesh"], tread_band=band)


def _run(wheelsim, folder, settings, scenario, extra_ground="", timeout=1800):
    deck = campaign_decks(folder, settings, scenarios=(scenario,), extra_ground=extra_ground)[scenario]
    return run_ok(wheelsim, deck, outdir=folder / "out", timeout=timeout).summary()


def _sensitivity(wheelsim, folder, size, scenario):
    """Relative change of every objective of ``scenario`` under each perturbation."""
    key = (size, scenario)
    if key in _cache:
        return _cache[key]
    folder.mkdir(parents=True, exist_ok=True)
    policy = _settings(size, scenario)["quasi_static"][scenario]
    dt, k, damping = policy["dt"], policy["compression"], policy["drive_damping"]
    base = _run(wheelsim, folder / "baseline", _settings(size, scenario), scenario)
    jobs = {
        "half-added-mass": (dict(dt=dt / np.sqrt(2)), ""),
        "half-compression": (dict(compression=k / 2), ""),
        "double-penalty": ({}, f", PENALTY={2 * base['penalty']:.17g}"),
        "half-drive-damping": (dict(drive_damping=damping / 2), ""),
    }
    # A device the policy does not use has nothing to perturb: the real rates (compression
    # 1) are the scenario itself, and a run at half of them another scenario.
    if k == 1.0:
        del jobs["half-compression"]

    def run(name):
        changes, ground = jobs[name]
        return _run(wheelsim, folder / name, _settings(size, scenario, **changes), scenario, ground)

    with ThreadPoolExecutor(max_workers=cpu_count()) as pool:
        runs = dict(zip(jobs, pool.map(run, jobs)))
    versions = {name: s["version"] for name, s in runs.items()}
    assert set(versions.values()) == {base["version"]}, f"solver rebuilt during the comparison: {versions}"
    # The perturbations did what they say.
    assert runs["half-added-mass"]["added_mass"] < 0.6 * base["added_mass"]
    assert runs["double-penalty"]["penalty"] == pytest.approx(2 * base["penalty"])
    changes = {}
    for name, summary in runs.items():
        for objective in OBJECTIVES[scenario]:
            assert base[objective] > 0, f"baseline {objective} is zero: nothing to compare"
            changes[(name, objective)] = summary[objective] / base[objective] - 1
    _cache[key] = (base, changes)
    return _cache[key]


def _cases():
    for size in MESHES:
        for scenario, objectives in OBJECTIVES.items():
            for objective in objectives:
                marks = [pytest.mark.slow] if size == "thesis" else []
                yield pytest.param(size, scenario, objective, marks=marks, id=f"{size}-{scenario}-{objective}")


@pytest.mark.parametrize("size, scenario, objective", list(_cases()))
def test_objective_is_quasi_static(wheelsim, tmp_path_factory, size, scenario, objective):
    folder = tmp_path_factory.getbasetemp() / f"quasi_static_{size}_{scenario}"
    base, changes = _sensitivity(wheelsim, folder, size, scenario)
    moved = {name: changes[(name, objective)] for name in VARIANTS if (name, objective) in changes}
    report = ", ".join(f"{name} {value:+.2%}" for name, value in moved.items())
    assert all(abs(v) < 0.05 for v in moved.values()), (
        f"{size} wheel, {scenario}: {objective} (baseline {base[objective]:.4e}) moved by 5 % or more: {report}"
    )


@pytest.mark.slow
@pytest.mark.parametrize("scenario", list(OBJECTIVES))
def test_policy_matches_the_run_without_devices(wheelsim, tmp_path_factory, scenario):
    """The thesis wheel at the real rates on the stable step (about 3 min per scenario)."""
    folder = tmp_path_factory.getbasetemp() / f"quasi_static_thesis_{scenario}"
    base, _ = _sensitivity(wheelsim, folder, "thesis", scenario)
    settings = _settings("thesis", scenario, dt=0.0, compression=1.0)
    reference = _run(wheelsim, folder / "no-devices", settings, scenario, timeout=3600)
    assert reference["added_mass"] == 0
    moved = {objective: base[objective] / reference[objective] - 1 for objective in OBJECTIVES[scenario]}
    report = ", ".join(f"{name} {value:+.2%}" for name, value in moved.items())
    assert all(abs(v) < 0.05 for v in moved.values()), f"{scenario}: policy against the run without devices: {report}"
