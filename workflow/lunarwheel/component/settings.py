"""The component section of a campaign config: defaults, validation and its fingerprint.

``config["component"]`` is validated by ``lunarwheel.config`` for the whole campaign; the
functions here fill and check that section alone (so the component stage also runs from
its own CLIs and tests) and derive what the rules need: the number of generations and the
*fingerprint* that binds a results folder to the settings that define its optimisation.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
from pathlib import Path

from lunarwheel.config import ConfigError, validate_section

__all__ = [
    "SCHEMA_PATH",
    "ComponentConfigError",
    "component_settings",
    "SYSTEM_SOIL_KEYS",
    "with_system_soil",
    "n_generations",
    "defining_settings",
    "fingerprint",
    "NON_DEFINING_KEYS",
    "write_campaign_file",
    "load_campaign",
    "add_override_options",
]

SCHEMA_PATH = Path(__file__).resolve().parents[2] / "schemas" / "component.schema.yaml"

# Keys that do not change any evaluation or any generation of the optimiser: the budget
# (a larger budget extends a campaign, a smaller one stops it earlier, both with the same
# first generations), the per-run timeout, the trade-off weights and the progress
# reference point, all applied after the loop; and how the evaluations are cut into jobs.
NON_DEFINING_KEYS = (
    ("evaluations_per_job",),
    ("algorithm", "evaluations"),
    ("simulation", "timeout"),
    ("tradeoffs",),
    ("hypervolume_reference",),
)


class ComponentConfigError(ConfigError):
    """An invalid ``component`` section; the message names the key."""


def component_settings(section: dict | None) -> dict:
    """Return a validated copy of the component section with every default filled.

    Raises
    ------
    ComponentConfigError
        Naming the key path, e.g. ``component.mesh.radial: 0 is less than the minimum of 1``.
    """
    try:
        # the schema, finite numbers and the relations between keys (lunarwheel.config_relations)
        return validate_section(section, "component")
    except ConfigError as error:
        raise ComponentConfigError(str(error)) from None


#: The keys of ``component.soil`` that are the system level's soil (Table 4-5), copied
#: from ``system.environment`` of the same config by :func:`with_system_soil`.
SYSTEM_SOIL_KEYS = ("cohesion", "friction_angle_deg", "sinkage_exponent", "k_c", "k_phi", "shear_modulus_k")


def with_system_soil(section: dict | None, environment: dict) -> dict:
    """The component section with ``soil``'s Table 4-5 values from the system level.

    Parameters
    ----------
    section : dict or None
        The config's ``component`` section (as given, or with its defaults filled).
    environment : dict
        The filled ``system.environment`` section of the same config.

    Raises
    ------
    ComponentConfigError
        If ``component.soil`` sets one of :data:`SYSTEM_SOIL_KEYS` to a value other than
        its default and the system level's: the terramechanics ground is the soil the
        system level designs the wheel for, set in ``system.environment``.
    """
    defaults = validate_section({}, "component")["soil"]
    section = copy.deepcopy(section) if section else {}
    soil = section.setdefault("soil", {})
    for key in SYSTEM_SOIL_KEYS:
        if key in soil and soil[key] != defaults[key] and soil[key] != environment[key]:
            raise ComponentConfigError(
                f"config key 'component.soil.{key}': {soil[key]} differs from system.environment.{key} = "
                f"{environment[key]}; the terramechanics ground takes the system level's soil, set it there"
            )
        soil[key] = environment[key]
    return section


def n_generations(settings: dict) -> int:
    """Generations of the campaign: the evaluation budget in whole populations."""
    algorithm = settings["algorithm"]
    return max(1, math.ceil(algorithm["evaluations"] / algorithm["population"]))


def defining_settings(settings: dict) -> dict:
    """A copy of the settings without the :data:`NON_DEFINING_KEYS`."""
    defining = copy.deepcopy(settings)
    for path in NON_DEFINING_KEYS:
        node = defining
        for key in path[:-1]:
            node = node.get(key, {})
        node.pop(path[-1], None)
    return defining


def fingerprint(settings: dict) -> str:
    """SHA-256 of the settings that define the optimisation (canonical JSON).

    Every generation records it; a results folder whose generations carry another
    fingerprint belongs to another campaign and is never silently continued.
    """
    text = json.dumps(defining_settings(settings), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def write_campaign_file(settings: dict, path) -> None:
    """Write ``campaign.json``: the filled settings and their fingerprint (atomically).

    ``settings`` may lack the :data:`NON_DEFINING_KEYS` (the workflow passes only the
    defining ones, so that a new budget does not rewrite the file); they are filled with
    the schema's defaults, and every step that uses one takes it as an option.
    """
    from ..atomic_io import write_json_atomic

    settings = component_settings(settings)
    write_json_atomic(path, {"settings": settings, "fingerprint": fingerprint(settings)})


def add_override_options(parser) -> None:
    """CLI options for the settings that do not define the optimisation (NON_DEFINING_KEYS).

    The rules pass them from the current config on every call, so changing one of them never
    rewrites ``campaign.json`` (which would make every later job out of date); the value in
    ``campaign.json`` is only a fallback for calls by hand.
    """
    parser.add_argument("--evaluations", type=int, help="evaluation budget (-)")
    parser.add_argument("--timeout", type=float, help="wall-clock limit of one evaluation (s)")
    parser.add_argument("--hv-reference", type=float, nargs="+", help="hypervolume reference point (objective units)")
    parser.add_argument(
        "--tradeoff-settings",
        type=json.loads,
        metavar="JSON",
        help="the component.tradeoffs section as JSON: TO-1..3 weights, strain_interval (s), frames",
    )


def load_campaign(path, args=None) -> dict:
    """The settings of ``campaign.json``, with the override options of ``args`` applied."""
    with open(path, encoding="utf-8") as stream:
        settings = json.load(stream)["settings"]
    if args is not None:
        if getattr(args, "evaluations", None) is not None:
            settings["algorithm"]["evaluations"] = args.evaluations
        if getattr(args, "timeout", None) is not None:
            settings["simulation"]["timeout"] = args.timeout
        if getattr(args, "hv_reference", None) is not None:
            settings["hypervolume_reference"] = list(args.hv_reference)
        if getattr(args, "tradeoff_settings", None) is not None:
            settings["tradeoffs"] = args.tradeoff_settings
    return component_settings(settings)
