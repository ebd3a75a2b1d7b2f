"""The embedded default campaign's quasi-static policy does not set its objectives.

``config/config.yaml`` runs the schema's quasi-static policy (``component.quasi_static``:
the manoeuvre compressed 4 times, the step run at the real rates, the objectives measured
from 0.25 s of real drive on, drive damping 300 1/s) on a wheel without a band, at its
stable step and with 0.2 s of settling. The compression and the drive damping are
numerical devices: on the Table 6-4 MT design, with the campaign's own decks
(``lunarwheel.component.deck``) and mesh, halving either must move each objective by less
than 5 %. The thesis wheel (config/thesis.yaml, with mass scaling of its tied band) is
check 11, tests/solver/test_quasi_static.py, on the same deck code.
"""

import copy
import json
import subprocess
from concurrent.futures import ThreadPoolExecutor

import pytest
import yaml
from campaign_helpers import ROOT

from lunarwheel.component.deck import deck_text
from lunarwheel.component.mesh import write_wheel_mesh
from lunarwheel.component.settings import component_settings

SOLVER = ROOT / "solver" / "build" / "wheelsim"
pytestmark = pytest.mark.skipif(not SOLVER.exists(), reason="wheelsim not built (make -C solver)")

OBJECTIVES = {"maneuver": ["max_lateral_deflection"], "obstacle": ["rms_contact_area", "max_torsional_deflection"]}
#: Table 6-4 solution MT, the campaign's design names (Pa, -, density 20.3 kg/m^3).
MT = dict(
    E_xx=1.13e6, E_yy=1.67e6, E_zz=0.61e6, G_xy=2.08e6, G_yz=1.14e6, G_zx=2.01e6, nu_xy=0.13, nu_yz=0.24, nu_zx=0.08
)
MT_DENSITY = 20.3


def _campaign_settings(config_name, factors=None):
    """Validated component settings of ``config/<config_name>``, each scenario's policy key
    in ``factors`` multiplied by its factor. A scenario run at the real rates has no
    compression to halve (a run at half of them is another scenario): it is left alone."""
    config = yaml.safe_load((ROOT / "config" / config_name).read_text())
    settings = component_settings(copy.deepcopy(config.get("component", {})))
    for policy in settings["quasi_static"].values():
        for key, factor in (factors or {}).items():
            if not (key == "compression" and policy[key] == 1.0):
                policy[key] *= factor
    return component_settings(settings)


def _objectives(folder, factors, config_name="config.yaml"):
    """Both scenarios of a campaign config for the MT design: {objective: value}."""
    settings = _campaign_settings(config_name, factors)
    folder.mkdir(parents=True)
    info = write_wheel_mesh(settings, folder / "mesh.inp", folder / "mesh.json")
    physical = {**MT, "rho_rel": MT_DENSITY / settings["base_density"]}

    def run(scenario):
        run_dir = folder / scenario
        run_dir.mkdir()
        (run_dir / "deck.inp").write_text(deck_text(settings, physical, scenario, "../mesh.inp", info))
        proc = subprocess.run([str(SOLVER), "deck.inp"], cwd=run_dir, capture_output=True, text=True, timeout=1800)
        assert proc.returncode == 0, f"{run_dir}: {proc.stderr[-2000:]}"
        summary = json.loads((run_dir / "summary.json").read_text())
        return {name: summary[name] for name in OBJECTIVES[scenario]}

    with ThreadPoolExecutor(max_workers=2) as pool:
        found = {}
        for part in pool.map(run, OBJECTIVES):
            found.update(part)
    return found


@pytest.fixture(scope="module")
def baseline(tmp_path_factory):
    return _objectives(tmp_path_factory.mktemp("campaign_qs") / "baseline", {})


def test_default_campaign_runs_at_its_stable_step():
    """No band, so no mass scaling: the device the thesis wheel needs is absent here."""
    settings = _campaign_settings("config.yaml")
    assert not settings["tread_band"]["enabled"]
    assert all(policy["dt"] == 0.0 for policy in settings["quasi_static"].values())


@pytest.mark.parametrize(
    ("variant", "factors"),
    [("half-compression", {"compression": 0.5}), ("half-drive-damping", {"drive_damping": 0.5})],
    ids=["half-compression", "half-drive-damping"],
)
def test_default_campaign_objectives_do_not_follow_the_devices(tmp_path, baseline, variant, factors):
    moved = {name: value / baseline[name] - 1 for name, value in _objectives(tmp_path / variant, factors).items()}
    report = ", ".join(f"{name} {value:+.2%}" for name, value in moved.items())
    assert all(abs(v) < 0.05 for v in moved.values()), f"{variant}: {report} (baseline {baseline})"
