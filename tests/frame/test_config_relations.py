"""The shipped schemas' extra rules: finite numbers, named defaults, relations between keys.

Each refusal names the key (``config key '<path>': ...``, one line); the named-default rule
is checked on the decks it feeds, and the mass-scaling bound against the solver itself.
"""

import copy
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

from lunarwheel.component.deck import deck_text
from lunarwheel.component.design_space import to_physical, variable_names
from lunarwheel.component.evaluators import evaluator_for
from lunarwheel.component.mesh import write_wheel_mesh
from lunarwheel.component.settings import component_settings
from lunarwheel.config import SCHEMA_DIR, ConfigError, validate_config
from lunarwheel.config_relations import EVALUATOR_OBJECTIVES, hub_ring_added_mass_ratio

ROOT = Path(__file__).resolve().parents[2]
SOLVER = ROOT / "solver" / "build" / "wheelsim"


def _refusal(config) -> str:
    with pytest.raises(ConfigError) as error:
        validate_config(config)
    message = str(error.value)
    assert "\n" not in message
    return message


@pytest.mark.parametrize(
    ("config", "named"),
    [
        ({"component": {"simulation": {"settle_damping": float("nan")}}}, "component.simulation.settle_damping"),
        ({"component": {"simulation": {"timeout": float("nan")}}}, "component.simulation.timeout"),
        ({"component": {"simulation": {"timeout": float("inf")}}}, "component.simulation.timeout"),
        ({"component": {"design_space": {"modulus": [1.0e4, float("inf")]}}}, "component.design_space.modulus.1"),
        ({"system": {"rover": {"mass": float("-inf")}}}, "system.rover.mass"),
        ({"cells": {"t_min": float("nan")}}, "cells.t_min"),
        ({"component": {"mesh": {"radial": 3.0}}}, "component.mesh.radial"),
        ({"component": {"algorithm": {"population": True}}}, "component.algorithm.population"),
    ],
)
def test_non_finite_numbers_and_non_integers_are_refused_by_key(config, named):
    message = _refusal(config)
    assert message.startswith(f"config key '{named}': ")


def test_partial_scenario_blocks_keep_their_own_defaults():
    """The obstacle keeps its step and the manoeuvre its lateral speed (and the decks show it)."""
    settings = component_settings(
        {"scenarios": {"obstacle": {"load": 300.0, "vx": 0.1}, "maneuver": {"load": 300.0, "omega": 0.2}}}
    )
    obstacle, maneuver = settings["scenarios"]["obstacle"], settings["scenarios"]["maneuver"]
    assert (
        obstacle["load"] == 300.0 and obstacle["obstacle_height"] == 0.03 and obstacle["obstacle_clearance"] == 0.0291
    )
    assert maneuver["vy"] == 0.3 and maneuver["omega"] == 0.2 and maneuver["obstacle_height"] == 0.0
    physical = to_physical(np.full(10, 0.5), settings["design_space"], 1)
    info = {"geometry": dict(settings["geometry"]), "sha256": "0" * 64}
    assert "*OBSTACLE, X=" in deck_text(settings, physical, "obstacle", "mesh.inp", info)
    k = settings["quasi_static"]["maneuver"]["compression"]
    assert f"VY={0.3 * k!r}" in deck_text(settings, physical, "maneuver", "mesh.inp", info)


def _object_defaults(schema, path=()):
    """Every property of a schema whose default is a non-empty mapping, with that default."""
    for name, sub in schema.get("properties", {}).items():
        if isinstance(sub.get("default"), dict) and sub["default"]:
            yield (*path, name), sub["default"]
        yield from _object_defaults(sub, (*path, name))


STAGE_SCHEMAS = {
    stage: yaml.safe_load((SCHEMA_DIR / f"{stage}.schema.yaml").read_text())
    for stage in ("system", "component", "cells")
}
NAMED_DEFAULTS = [
    (stage, path, default) for stage, schema in STAGE_SCHEMAS.items() for path, default in _object_defaults(schema)
]


def test_the_schemas_have_named_defaults_to_check():
    assert {path for _, path, _ in NAMED_DEFAULTS} >= {
        ("scenarios", "maneuver"),
        ("scenarios", "obstacle"),
        ("quasi_static", "maneuver"),
        ("quasi_static", "obstacle"),
    }


@pytest.mark.parametrize(("stage", "path", "default"), NAMED_DEFAULTS, ids=[".".join(p) for _, p, _ in NAMED_DEFAULTS])
def test_every_object_default_is_inherited_by_a_partial_block(stage, path, default):
    """Give one key of the block; every other key of its own default is kept."""
    key = sorted(default)[0]
    block = {key: copy.deepcopy(default[key])}
    config = node = {stage: {}}
    node = config[stage]
    for part in path[:-1]:
        node = node.setdefault(part, {})
    node[path[-1]] = block
    filled = validate_config(config)[stage]
    for part in path:
        filled = filled[part]
    assert {name: filled[name] for name in default} == default


@pytest.mark.parametrize(
    ("config", "named", "also"),
    [
        ({"component": {"geometry": {"D_h": 0.7}}}, "component.geometry.D_h", "component.geometry.D_w"),
        ({"component": {"mesh": {"radial": 4}, "layers": 6}}, "component.mesh.radial", "component.layers"),
        ({"component": {"design_space": {"poisson": [0.2, -0.2]}}}, "component.design_space.poisson", ""),
        ({"component": {"tradeoffs": {"TO-1": [0.5, 0.5, 0.5]}}}, "component.tradeoffs.TO-1", ""),
        (
            {"component": {"algorithm": {"population": 50, "evaluations": 40}}},
            "component.algorithm.evaluations",
            "component.algorithm.population",
        ),
        (
            {"component": {"hypervolume_reference": [1.0, 1.0]}},
            "component.hypervolume_reference",
            "component.evaluator",
        ),
        ({"component": {"scenarios": {"maneuver": {"vy": 0.0}}}}, "component.scenarios.maneuver.vx", ".vy"),
        (
            {"component": {"quasi_static": {"maneuver": {"startup": 0.4}}}},
            "component.quasi_static.maneuver.startup",
            "component.quasi_static.maneuver.drive_time",
        ),
        (
            {"component": {"tread_band": {"tied_axial": 18}}},
            "component.tread_band.tied_axial",
            "component.tread_band.enabled",
        ),
        (
            {"component": {"scenarios": {"obstacle": {"obstacle_height": 0.004}}}},
            "component.scenarios.obstacle.obstacle_edge_radius",
            "obstacle_height",
        ),
        (
            {"component": {"scenarios": {"obstacle": {"obstacle_height": 0.4}}}},
            "component.scenarios.obstacle.obstacle_height",
            "component.geometry.D_w",
        ),
        (
            {"component": {"quasi_static": {"obstacle": {"dt": 1.0e-8}}}},
            "component.quasi_static.obstacle.dt",
            "component.simulation.max_steps",
        ),
        (
            {"component": {"quasi_static": {"maneuver": {"dt": 1.0}}}},
            "component.quasi_static.maneuver.dt",
            "MAX_ADDED_MASS",
        ),
        (
            {"system": {"prospecting": {"slopes_deg": [5.0]}}},
            "system.prospecting.slope_fractions",
            "system.prospecting.slopes_deg",
        ),
        ({"system": {"prospecting": {"level_fraction": 0.6}}}, "system.prospecting", "level_fraction"),
        ({"system": {"bounds": {"K_V": [2.0e5, 1.0e5]}}}, "system.bounds.K_V", ""),
        ({"system": {"bounds": {"D_h": [0.7, 0.7]}}}, "system.bounds.D_h", "system.bounds.D_w"),
        ({"system": {"ride": {"K_D": [50000.0, 1000.0, 20000.0]}}}, "system.ride.K_D", "nominal"),
        ({"system": {"sweeps": {"C_t": [0.5, 0.95, 0.25]}}}, "system.sweeps.C_t", "min"),
        ({"cells": {"t_min": 0.01}}, "cells.t_min", "cells.t_max"),
        ({"cells": {"D_h": 0.7}}, "cells.D_h", "cells.D_w"),
        ({"cells": {"cell_length_min": 0.05}}, "cells.cell_length_min", "(cells.D_w - cells.D_h) / 10"),
        ({"cells": {"cell_length_max": 0.001}}, "cells.cell_length_min", "cells.cell_length_max"),
    ],
)
def test_relations_are_refused_naming_the_keys(config, named, also):
    message = _refusal(config)
    assert message.startswith(f"config key '{named}': "), message
    assert also in message


def test_shipped_mass_scaling_passes_the_bound():
    for name in ("config.yaml", "thesis.yaml", "graded.yaml"):
        settings = component_settings(yaml.safe_load((ROOT / "config" / name).read_text())["component"])
        for policy in settings["quasi_static"].values():
            # the banded wheels scale their band's mass; the default, without a band, runs at its stable step
            assert (policy["dt"] > 0.0) == settings["tread_band"]["enabled"]
            assert hub_ring_added_mass_ratio(settings, policy["dt"]) == 0.0  # far below the ring's own step


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ({"simulation": {"dt": 7.0e-5}}, "component.quasi_static.maneuver.dt and component.quasi_static.obstacle.dt"),
        ({"simulation": {"time_compression": 2.0}}, "component.quasi_static.maneuver.compression"),
        ({"simulation": {"settle_time": 0.3}}, "component.quasi_static.obstacle.settle_time"),
        ({"simulation": {"drive_damping": 75.0}}, "component.quasi_static.maneuver.drive_damping"),
        ({"simulation": {"drive_ramp_fraction": 0.2}}, "component.quasi_static.<scenario>.ramp"),
        ({"scenarios": {"obstacle": {"drive_distance": 0.2}}}, "component.quasi_static.obstacle.drive_time"),
    ],
)
def test_former_keys_name_the_policy_key_that_replaced_them(old, new):
    """Each device has one key now, per scenario (component.quasi_static); a config that
    still sets a former one is told where it went, not only that the key is unknown."""
    message = _refusal({"component": old})
    path = ".".join(["component", *next(_paths(old))])
    assert message.startswith(f"config key '{path}': no longer read; set "), message
    assert new in message


def _paths(tree, prefix=()):
    for key, value in tree.items():
        if isinstance(value, dict):
            yield from _paths(value, (*prefix, key))
        else:
            yield (*prefix, key)


def test_evaluator_objective_counts_match_the_evaluators():
    for name, count in EVALUATOR_OBJECTIVES.items():
        assert len(evaluator_for(component_settings({"evaluator": name})).objectives) == count


def _solver_added_mass(tmp_path, settings, x, scenario="maneuver"):
    """The solver's conventionally added mass ratio for one design (it stops before step 1)."""
    write_wheel_mesh(settings, tmp_path / "mesh.inp", tmp_path / "mesh.json")
    info = json.loads((tmp_path / "mesh.json").read_text())
    physical = to_physical(np.asarray(x), settings["design_space"], settings["layers"])
    deck = deck_text(settings, physical, scenario, "mesh.inp", info).replace(
        f"MAX_STEPS={settings['simulation']['max_steps']}", "MAX_STEPS=1"
    )
    (tmp_path / "deck.inp").write_text(deck)
    out = tmp_path / "out"
    out.mkdir()
    subprocess.run([str(SOLVER), str(tmp_path / "deck.inp"), "-o", str(out)], capture_output=True, timeout=120)
    return json.loads((out / "summary.json").read_text())["added_mass_conventional_ratio"]


@pytest.mark.skipif(not SOLVER.exists(), reason="needs solver/build/wheelsim (make solver)")
@pytest.mark.parametrize("band", [False, True], ids=["core", "band"])
def test_added_mass_bound_is_below_the_solvers_figure(tmp_path, band):
    """The load-time bound never exceeds what the solver adds, on its most favourable design
    (softest, densest, Poisson's ratios 0) and on the middle of the design space."""
    names = variable_names(1)
    softest = [1.0 if name == "rho_rel" else (0.5 if name.startswith("nu") else 0.0) for name in names]
    for dt, x in ((0.5, softest), (0.05, softest), (0.5, [0.5] * len(names))):
        settings = component_settings(
            {
                "mesh": {"radial": 3, "circumferential": 32, "axial": 3},
                "tread_band": {"enabled": band},
                "quasi_static": {"maneuver": {"dt": dt}},
            }
        )
        bound = hub_ring_added_mass_ratio(settings, dt)
        folder = tmp_path / f"dt{dt}_{x[0]}"
        folder.mkdir()
        solver = _solver_added_mass(folder, settings, x)
        assert 0.0 < bound <= solver, (dt, x, bound, solver)
