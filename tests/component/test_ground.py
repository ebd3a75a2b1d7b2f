"""The ground under each drive scenario: rigid plane or the terramechanics ground (*SOIL).

- By default every scenario is on the rigid ground and its deck has no ``*SOIL`` card.
- ``ground: terramechanics`` adds ``*SOIL`` with the system level's soil (Table 4-5) of the
  same config: a system.environment value changed in the config reaches the card; the
  friction angle is written in radians, Bekker's b is the wheel width by default.
- A component.soil value that contradicts system.environment is refused, naming the key;
  ``ground: continuum`` is refused as not implemented yet.
- The deck runs: wheelsim reads the card and reports the soil's figures.
"""

import json
import math
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from lunarwheel.component.deck import deck_text
from lunarwheel.component.design_space import to_physical, variable_names
from lunarwheel.component.mesh import write_wheel_mesh
from lunarwheel.component.settings import ComponentConfigError, component_settings, with_system_soil
from lunarwheel.config import ConfigError, validate_section

REPO = Path(__file__).resolve().parents[2]


def _environment(**changes):
    return {**validate_section({}, "system")["environment"], **changes}


def _decks(section, environment, tmp_path):
    settings = component_settings(with_system_soil(section, environment))
    info = write_wheel_mesh(settings, tmp_path / "mesh.inp", tmp_path / "mesh.json")
    physical = to_physical(
        np.full(len(variable_names(settings["layers"])), 0.5), settings["design_space"], settings["layers"]
    )
    return {name: deck_text(settings, physical, name, "mesh.inp", info) for name in settings["scenarios"]}, info


def _soil_card(deck):
    cards = [line for line in deck.splitlines() if line.startswith("*SOIL")]
    assert len(cards) <= 1
    if not cards:
        return None
    return {k: float(v) for k, v in re.findall(r"(\w+)=([^,\s]+)", cards[0])}


def test_rigid_ground_is_the_default_and_writes_no_soil(tmp_path):
    settings = component_settings({})
    assert {s["ground"] for s in settings["scenarios"].values()} == {"rigid"}
    decks, _ = _decks({}, _environment(), tmp_path)
    assert all(_soil_card(deck) is None for deck in decks.values())


def test_terramechanics_ground_takes_the_system_soil(tmp_path):
    environment = _environment(k_phi=500000.0, friction_angle_deg=30.0, sinkage_exponent=1.1)
    section = {"scenarios": {"maneuver": {"ground": "terramechanics"}}}
    decks, info = _decks(section, environment, tmp_path)
    assert _soil_card(decks["obstacle"]) is None
    card = _soil_card(decks["maneuver"])
    assert card["KPHI"] == 500000.0
    assert card["KC"] == environment["k_c"]
    assert card["N"] == 1.1
    assert card["PHI"] == pytest.approx(math.radians(30.0), rel=1e-15)
    assert card["COHESION"] == environment["cohesion"]
    assert card["K"] == environment["shear_modulus_k"]
    assert card["B"] == info["geometry"]["b_w"]
    assert card["UNLOAD_MODULUS"] == component_settings({})["soil"]["unload_modulus"]
    # the ground is part of the deck, hence of the evaluation's identity
    rigid, _ = _decks({}, environment, tmp_path / "rigid")
    assert decks["maneuver"] != rigid["maneuver"] and decks["obstacle"] == rigid["obstacle"]


def test_contradicting_soil_and_continuum_ground_are_refused():
    with pytest.raises(ComponentConfigError, match=r"component\.soil\.k_phi.*system\.environment\.k_phi"):
        with_system_soil({"soil": {"k_phi": 1.0e6}}, _environment(k_phi=900000.0))
    # the component section's own default is the system level's value, not a contradiction
    assert with_system_soil(validate_section({}, "component"), _environment(k_phi=9e5))["soil"]["k_phi"] == 9e5
    with pytest.raises(ConfigError, match=r"component\.scenarios\.obstacle\.ground.*not implemented yet"):
        component_settings({"scenarios": {"obstacle": {"ground": "continuum"}}})


def test_terramechanics_deck_runs_and_reports_the_soil(tmp_path):
    solver = REPO / "solver" / "build" / "wheelsim"
    subprocess.run(["make", "-C", str(REPO / "solver")], check=True, capture_output=True)
    section = {"scenarios": {"maneuver": {"ground": "terramechanics"}}}
    decks, _ = _decks(section, _environment(), tmp_path)
    deck = tmp_path / "maneuver.inp"
    deck.write_text(decks["maneuver"])
    proc = subprocess.run([str(solver), str(deck), "-o", str(tmp_path / "out")], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["status"] == "ok"
    assert summary["sinkage"] > 0.0 and summary["soil_cells"] > 0
    # sliding sideways, the soil's shear holds the wheel back: a negative drawbar pull
    assert summary["drawbar_pull"] < 0.0
    assert summary["energy_error_max"] < 1e-2
