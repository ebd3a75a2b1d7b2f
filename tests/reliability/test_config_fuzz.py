"""A seeded fuzz of the campaign config against the real loader: refused by key, or trusted.

Each case mutates one of the shipped campaigns (or the empty one) one to three times:
NaN and infinities, wrong types, huge and tiny numbers, scaled values, unknown keys,
partial blocks, deleted keys, lists of another length. Every case must end one of two ways:

- refused with a one-line :class:`ConfigError` naming ``config key '<path>'``, where the
  path is a key of the mutated config (with its defaults filled; for an unknown key, the
  key as written);
- accepted, and then every number of the filled config is finite, every value the config
  gave is kept, every key a partial scenario block leaves out is that scenario's own
  default, and the decks of a design are what the solver accepts: every card value inside
  the range solver/src/cards.c allows, ``*OBSTACLE`` exactly where a step is configured,
  the run within MAX_STEPS when the step is fixed. The system stage's model inputs and the
  cell stage's size bound are finite. A few accepted configs are also run through the real
  solver up to its first step (MAX_STEPS=1): the deck parses and the model sets up.
"""

import copy
import json
import math
import random
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

from lunarwheel.cells.campaign import cell_size_max
from lunarwheel.component.deck import deck_text
from lunarwheel.component.design_space import compliance_violation, layer_materials, to_physical, variable_names
from lunarwheel.config import SCHEMA_DIR, ConfigError, validate_config
from lunarwheel.config_relations import run_steps
from lunarwheel.system.parameters import model_parameters

ROOT = Path(__file__).resolve().parents[2]
SOLVER = ROOT / "solver" / "build" / "wheelsim"
# enough cases that at least 250 are accepted with every schema key a mutation target (the
# terramechanics ground's soil block and scenario ground added refusable keys: 243 of 1000)
CASES = 1100
SEED = 20261218
BASES = [{}] + [yaml.safe_load(path.read_text()) for path in sorted((ROOT / "config").glob("*.yaml"))]

# Ranges of the deck parameters the component decks write (solver/src/cards.c): name of
# the card -> parameter -> (lowest, highest, lowest excluded).
CARD_RANGES = {
    "HUB": {
        "MASS": (0.0, 1e9, False),
        "LOAD": (0.0, 1e12, False),
        "OMEGA": (-1e4, 1e4, False),
        "VX": (-1e4, 1e4, False),
        "VY": (-1e4, 1e4, False),
        "RAMP": (0.0, 1e6, False),
    },
    "GROUND": {"Z": (-1e6, 1e6, False), "MU": (0.0, 10.0, False)},
    "OBSTACLE": {"X": (-1e6, 1e6, False), "HEIGHT": (0.0, 1e6, True)},
    "CONTROL": {
        "SETTLE_TIME": (0.0, 1e6, False),
        "DRIVE_TIME": (0.0, 1e6, False),
        "DAMPING": (0.0, 1e9, False),
        "DRIVE_DAMPING": (0.0, 1e9, False),
        "DT": (0.0, 1e3, True),
        "GRAVITY": (-1e4, 1e4, False),
        "ENERGY_TOL": (0.0, 1e12, True),
        "CONTACT_FACTOR": (2.0, 1e4, False),
        "MAX_STEPS": (1, 2000000000, False),
    },
    "OUTPUT": {"HISTORY_DT": (0.0, 1e6, True), "STRAIN_DT": (0.0, 1e6, True), "FRAMES": (0, 10000, False)},
    "SHELL SECTION": {"THICKNESS": (0.0, 10.0, True)},
}


def _leaves(node, path=()):
    """(path, value) of every scalar and list in a nested mapping."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _leaves(value, (*path, key))
    else:
        yield path, node


def _blocks(node, path=()):
    """Paths of every mapping inside ``node`` (itself included)."""
    if isinstance(node, dict):
        yield path
        for key, value in node.items():
            yield from _blocks(value, (*path, key))


def _get(node, path):
    for key in path:
        node = node[key]
    return node


def _set(node, path, value):
    for key in path[:-1]:
        node = node.setdefault(key, {}) if isinstance(node, dict) else node
        if not isinstance(node, dict):
            return
    if isinstance(node, dict):
        node[path[-1]] = value


def _resolves(node, dotted: str) -> bool:
    """Whether a dotted key path (list indices as numbers) names a value in ``node``."""
    for part in dotted.split("."):
        if isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            return False
    return True


FILLED_DEFAULT = validate_config({})
KNOWN_LEAVES = [path for path, _ in _leaves(FILLED_DEFAULT)]
KNOWN_BLOCKS = [path for path in _blocks(FILLED_DEFAULT) if path]


def _odd_value(rng: random.Random, value):
    """A value a user should not give, or one far from the usual."""
    kind = rng.randrange(9)
    if kind == 0:
        return rng.choice([math.nan, math.inf, -math.inf])
    if kind == 1:
        return rng.choice(["big", "", "1.0", None, True, False, [], {}, {"value": 1.0}])
    if kind == 2:
        return rng.choice([1e300, -1e300, 1e30, 10**30, -(10**12), 2**63])
    if kind == 3:
        return rng.choice([1e-300, 5e-324, -1e-300, 0.0, -0.0, 0, -1])
    if isinstance(value, bool):
        return not value
    if isinstance(value, int):
        return value + rng.choice([-value, -1, 1, value, 3 * value + 1, rng.randrange(-5, 50)])
    if isinstance(value, float):
        if kind == 4:
            return float(int(value)) if value == int(value) else value * 1.0000001
        return value * 10.0 ** rng.uniform(-3.0, 3.0) * rng.choice([1.0, 1.0, 1.0, -1.0])
    if isinstance(value, list):
        if value and rng.random() < 0.5:
            changed = list(value)
            index = rng.randrange(len(changed))
            changed[index] = _odd_value(rng, changed[index])
            return changed
        return rng.choice([[], value[:1], value + value[-1:], list(reversed(value))])
    if isinstance(value, str):
        return rng.choice([value.upper(), value + "x", "system", "explicit", "wheelsim", "zdt1", 3])
    return rng.choice([0.5, "x", [1.0]])


def _mutate(rng: random.Random, config: dict) -> None:
    """One random change of ``config`` in place."""
    kind = rng.randrange(7)
    if kind <= 2:  # a known key, an odd value
        path = rng.choice(KNOWN_LEAVES)
        _set(config, path, _odd_value(rng, _get(FILLED_DEFAULT, path)))
    elif kind == 3:  # an unknown key somewhere
        path = rng.choice([(), *KNOWN_BLOCKS])
        _set(config, (*path, rng.choice(["typo", "D_W", "vz", "loads", "seed_"])), 1.0)
    elif kind == 4:  # a partial block: a few of its keys, perhaps changed
        path = rng.choice(KNOWN_BLOCKS)
        block = _get(FILLED_DEFAULT, path)
        keys = rng.sample(sorted(block), k=rng.randint(1, max(1, len(block) // 2)))
        partial = {key: copy.deepcopy(block[key]) for key in keys}
        key = rng.choice(keys)
        if not isinstance(partial[key], dict) and rng.random() < 0.6:
            partial[key] = _odd_value(rng, partial[key]) if rng.random() < 0.5 else partial[key]
        _set(config, path, partial)
    elif kind == 5:  # a key left out (its default applies)
        paths = [path for path, _ in _leaves(config) if path]
        if paths:
            path = rng.choice(paths)
            parent = _get(config, path[:-1]) if len(path) > 1 else config
            if isinstance(parent, dict):
                parent.pop(path[-1], None)
    else:  # a whole section or block of the wrong type
        path = rng.choice(KNOWN_BLOCKS)
        _set(config, path, rng.choice([None, [], "component", 0.0]))


def _cases():
    rng = random.Random(SEED)
    for number in range(CASES):
        config = copy.deepcopy(rng.choice(BASES))
        for _ in range(rng.choice([1, 1, 2, 3])):
            _mutate(rng, config)
        yield number, config


def _all_finite(node) -> bool:
    if isinstance(node, float):
        return math.isfinite(node)
    if isinstance(node, np.ndarray):
        return node.dtype.kind not in "fc" or bool(np.all(np.isfinite(node)))
    if isinstance(node, dict):
        return all(_all_finite(value) for value in node.values())
    if isinstance(node, (list, tuple)):
        return all(_all_finite(value) for value in node)
    return True


def _named_scenario_defaults() -> dict:
    schema = yaml.safe_load((SCHEMA_DIR / "component.schema.yaml").read_text())
    return {name: sub["default"] for name, sub in schema["properties"]["scenarios"]["properties"].items()}


SCENARIO_DEFAULTS = _named_scenario_defaults()


def _design(settings: dict) -> dict:
    """A design of the design space the solver must accept: equal moduli, Poisson's ratios
    nearest 0 (a positive-definite compliance whenever the bounds allow one)."""
    space = settings["design_space"]
    x = []
    for name in variable_names(settings["layers"]):
        base = name.split("_L")[0]
        if base.startswith("nu"):
            low, high = space["poisson"]
            x.append(min(max((0.0 - low) / (high - low), 0.0), 1.0))
        else:
            x.append(0.5)
    return to_physical(np.asarray(x), space, settings["layers"])


def _cards(deck: str) -> list[tuple[str, dict]]:
    """(keyword, {parameter: text}) of every card line of a deck."""
    cards = []
    for line in deck.splitlines():
        if line.startswith("*") and not line.startswith("**"):
            keyword, *params = [part.strip() for part in line[1:].split(",")]
            cards.append((keyword, dict(param.split("=", 1) for param in params if "=" in param)))
    return cards


def _check_decks(settings: dict) -> list[str]:
    """The component decks of one design for every scenario, checked; returns their text."""
    physical = _design(settings)
    if compliance_violation(layer_materials(physical, settings["layers"])) > 0.0:
        return []  # the optimiser refuses such a design before any run (eq 6.1)
    mesh_info = {"geometry": dict(settings["geometry"]), "sha256": "0" * 64}
    decks = []
    for name, scenario in settings["scenarios"].items():
        deck = deck_text(settings, physical, name, "mesh.inp", mesh_info, strain_interval=0.01, frames=2)
        cards = _cards(deck)
        keywords = [keyword for keyword, _ in cards]
        assert ("OBSTACLE" in keywords) == (scenario["obstacle_height"] > 0.0), (name, deck)
        for keyword, params in cards:
            for param, (low, high, open_low) in CARD_RANGES.get(keyword, {}).items():
                if param not in params:
                    continue
                value = float(params[param])
                assert math.isfinite(value) and low <= value <= high, (keyword, param, value)
                assert not (open_low and value == low), (keyword, param, value)
        control = dict(cards)["CONTROL"]
        assert ("DT" in control) == (settings["simulation"]["dt"] > 0.0)
        if settings["simulation"]["dt"] > 0.0:
            assert run_steps(scenario, settings["simulation"]) <= settings["simulation"]["max_steps"]
        for line in deck.splitlines():
            if line and not line.startswith("*"):  # material constants
                assert all(math.isfinite(float(v)) and float(v) > -1.0 for v in line.split(","))
        decks.append(deck)
    return decks


def _given_values_kept(given, filled, path=()) -> None:
    if isinstance(given, dict):
        for key, value in given.items():
            _given_values_kept(value, filled[key], (*path, key))
    else:
        assert given == filled, (path, given, filled)


FAILURE = re.compile(r"^config key '([^']*)': ")


def test_fuzzed_configs_are_refused_by_key_or_trusted(tmp_path):
    outcomes = {"refused": 0, "accepted": 0, "solver_checked": 0}
    solver_budget = 6
    for number, config in _cases():
        given = copy.deepcopy(config)
        try:
            filled = validate_config(config)
        except ConfigError as error:
            message = str(error)
            match = FAILURE.match(message)
            assert match and "\n" not in message, (number, given, message)
            key = match.group(1)
            filled_given = copy.deepcopy(given)
            try:  # the defaults as far as they fill, for keys a relation names
                validate_config(filled_given)
            except ConfigError:
                pass
            assert key == "<top>" or _resolves(given, key) or _resolves(filled_given, key), (number, given, message)
            outcomes["refused"] += 1
            continue
        outcomes["accepted"] += 1
        assert _all_finite(filled), (number, given)
        _given_values_kept(given, filled)
        component = filled["component"]
        for name, scenario in component["scenarios"].items():
            written = given.get("component", {}).get("scenarios", {}).get(name, {})
            for key, value in SCENARIO_DEFAULTS[name].items():
                if key not in written:
                    assert scenario[key] == value, (number, name, key)
        decks = _check_decks(component)
        assert _all_finite(model_parameters(filled["system"])), (number, given)
        if filled["cells"]["cell_length_max"] is None:
            assert filled["cells"]["cell_length_min"] < cell_size_max(filled["cells"])
        mesh = component["mesh"]
        small = mesh["radial"] * mesh["circumferential"] * mesh["axial"] <= 600
        explicit = component["geometry"]["source"] == "explicit"
        if decks and small and explicit and solver_budget > 0 and SOLVER.exists():
            solver_budget -= 1
            _run_to_first_step(tmp_path / f"case_{number}", component, decks)
            outcomes["solver_checked"] += 1
    print(outcomes)
    assert outcomes["refused"] >= 300 and outcomes["accepted"] >= 250, outcomes
    assert outcomes["solver_checked"] >= 1 or not SOLVER.exists(), outcomes


def _run_to_first_step(folder: Path, settings: dict, decks: list[str]) -> None:
    """The solver reads each deck and sets the model up (MAX_STEPS=1 stops it there)."""
    from lunarwheel.component.mesh import write_wheel_mesh

    folder.mkdir()
    write_wheel_mesh(settings, folder / "mesh.inp", folder / "mesh.json")
    info = json.loads((folder / "mesh.json").read_text())
    for index, deck in enumerate(decks):
        deck = deck.replace("** mesh sha256 " + "0" * 64, "** mesh sha256 " + info["sha256"])
        deck = re.sub(r"MAX_STEPS=\d+", "MAX_STEPS=1", deck)
        path = folder / f"deck_{index}.inp"
        path.write_text(deck)
        out = folder / f"run_{index}"
        out.mkdir()
        result = subprocess.run([str(SOLVER), str(path), "-o", str(out)], capture_output=True, text=True, timeout=120)
        summary = out / "summary.json"
        assert summary.exists(), (deck, result.stderr)
        status = json.loads(summary.read_text())
        assert status["status"] == "ok" or status["failure"] in ("step_limit", "added_mass"), (deck, status)


@pytest.mark.parametrize("number", [0, 1, 2])
def test_fuzz_is_reproducible(number):
    """The same seed gives the same cases (a failure can be replayed by its number)."""
    first = dict(_cases())[number]
    assert first == dict(_cases())[number]
