"""Campaign configuration: JSON Schema validation with defaults, and one-line errors.

The top-level schema ``workflow/schemas/config.schema.yaml`` ``$ref``s one schema per stage
(``system.schema.yaml``, ``component.schema.yaml``, ...). Every property carries a default,
so an empty section is a valid campaign. Snakemake's own ``validate`` does not fill defaults
through ``$ref``, hence this module: the Snakefile calls :func:`validate_config` once, before
any rule is defined, so a bad config stops the run before any job starts.

Errors are raised as :class:`ConfigError` with a message that names the key path, e.g.
``config key 'system.D_w_max': -0.6 is less than or equal to the minimum of 0``.

Beyond JSON Schema, three rules make a config that validates one that can be trusted:

- every number is finite: ``.nan`` and ``.inf`` pass JSON Schema's ``minimum`` and
  ``maximum`` (every comparison with NaN is false), so they are refused here, by key;
- an ``integer`` is an int: JSON Schema also accepts ``3.0`` and would hand a float to
  code that counts with it;
- a partial block inherits the default of the thing it names: a property whose default is
  an object (``component.scenarios.obstacle``) fills the keys the config leaves out from
  that object before the generic defaults of its sub-schema, so
  ``obstacle: {load: 300.0}`` keeps the obstacle's own step height and speed.

After the schema, the relations between keys of each stage
(:mod:`lunarwheel.config_relations`) are checked, so the workflow refuses, when it loads,
what every job would otherwise fail on (or, worse, run).
"""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import jsonschema
import referencing
import referencing.jsonschema
import yaml

from .config_relations import MOVED_KEYS, relation_violations

__all__ = ["ConfigError", "SCHEMA_DIR", "load_config", "validate_config", "validate_section"]

SCHEMA_DIR = Path(__file__).resolve().parent.parent / "schemas"
TOP_SCHEMA = "config.schema.yaml"


class ConfigError(ValueError):
    """An invalid campaign configuration; the message names the offending key."""


def _load_yaml(path: Path) -> Any:
    with open(path, encoding="utf-8") as stream:
        return yaml.safe_load(stream)


_SCHEMA_CACHE: dict[tuple, Any] = {}


def _load_schema(path: Path) -> Any:
    """A schema file, parsed once per version of the file (read only, never modified).

    Parsing the four stage schemas costs about 0.1 s; the workflow, its CLIs and the
    config fuzz validate many configs in one process.
    """
    stat = path.stat()
    key = (str(path), stat.st_mtime_ns, stat.st_size)
    if key not in _SCHEMA_CACHE:
        _SCHEMA_CACHE[key] = _load_yaml(path)
    return _SCHEMA_CACHE[key]


def _without_dialect(schema: dict) -> dict:
    """The schema less its ``$schema`` key.

    jsonschema re-selects the validator class from ``$schema`` whenever it enters a
    sub-schema that declares one, which would drop the default-filling extension below;
    all our schemas are draft 2020-12, so the dialect is fixed here instead.
    """
    return {key: value for key, value in schema.items() if key != "$schema"}


def _registry(schema_dir: Path) -> referencing.Registry:
    """All stage schemas, addressable by file name from ``$ref``."""
    resources = []
    for path in sorted(schema_dir.glob("*.schema.yaml")):
        contents = _without_dialect(_load_schema(path))
        resource = referencing.jsonschema.DRAFT202012.create_resource(contents)
        resources.append((path.name, resource))
    return referencing.Registry().with_resources(resources)


def _with_defaults(validator_class):
    """A validator class that also writes each property's default into the instance.

    Defaults are filled top-down, so a section missing from the config is first created from
    its own default (``{}``) and then filled from its sub-schema.
    """
    validate_properties = validator_class.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for name, subschema in properties.items():
                if "default" not in subschema:
                    continue
                if name not in instance:
                    instance[name] = copy.deepcopy(subschema["default"])
                else:
                    _inherit(instance[name], subschema["default"])
        yield from validate_properties(validator, properties, instance, schema)

    # An integer is an int (not a bool, not 3.0), so every count reaches the code as one.
    type_checker = validator_class.TYPE_CHECKER.redefine(
        "integer", lambda checker, instance: isinstance(instance, int) and not isinstance(instance, bool)
    )
    return jsonschema.validators.extend(validator_class, {"properties": set_defaults}, type_checker=type_checker)


def _inherit(given: Any, default: Any) -> None:
    """Fill the keys a partial block leaves out from its own default, recursively.

    Only mappings merge; a given list or scalar replaces its default whole.
    """
    if not (isinstance(given, dict) and isinstance(default, dict)):
        return
    for key, value in default.items():
        if key not in given:
            given[key] = copy.deepcopy(value)
        else:
            _inherit(given[key], value)


def _non_finite(instance: Any, path: tuple = ()) -> tuple[tuple, float] | None:
    """The path and value of the first NaN or infinite number in ``instance`` (or None)."""
    if isinstance(instance, float) and not math.isfinite(instance):
        return path, instance
    if isinstance(instance, dict):
        items = instance.items()
    elif isinstance(instance, list):
        items = enumerate(instance)
    else:
        return None
    for key, value in items:
        found = _non_finite(value, (*path, key))
        if found:
            return found
    return None


def _check_finite(instance: Any, prefix: tuple = ()) -> None:
    found = _non_finite(instance, prefix)
    if found:
        path, value = found
        name = ".".join(str(part) for part in path) or "<top>"
        raise ConfigError(f"config key '{name}': {value} is not a finite number")


def _check_relations(stage: str, section: Any) -> None:
    """Raise the first violated relation between the keys of one stage's filled section."""
    if not isinstance(section, dict):
        return
    violations = relation_violations(stage, section)
    if violations:
        key, message = violations[0]
        raise ConfigError(f"config key '{stage}.{key}': {message}")


def _key_path(error: jsonschema.ValidationError) -> str:
    path = ".".join(str(part) for part in error.absolute_path)
    if error.validator == "additionalProperties":
        # The unknown key is in the message, not in the path; name it explicitly.
        known = set(error.schema.get("properties", {}))
        unknown = sorted(set(error.instance) - known)
        if unknown:
            moved = MOVED_KEYS.get(tuple(str(part) for part in error.absolute_path) + (unknown[0],))
            path = ".".join(filter(None, [path, unknown[0]]))
            if moved:
                return f"config key '{path}': no longer read; set {moved} instead"
            return f"config key '{path}': unknown key (allowed: {', '.join(sorted(known))})"
    return f"config key '{path or '<top>'}': {error.message}"


def validate_config(config: dict, schema_dir: Path | None = None) -> dict:
    """Validate a campaign config in place, filling defaults; return it.

    Parameters
    ----------
    config : dict
        The parsed YAML (Snakemake's ``config``). Modified in place: defaults are added.
    schema_dir : Path, optional
        Folder holding the schemas (default: the package's ``workflow/schemas``).

    Raises
    ------
    ConfigError
        On the first violation, naming the key path (for an unknown key, the key itself).
    """
    schema_dir = Path(schema_dir) if schema_dir is not None else SCHEMA_DIR
    top = _without_dialect(_load_schema(schema_dir / TOP_SCHEMA))
    validator_class = _with_defaults(jsonschema.Draft202012Validator)
    validator = validator_class(top, registry=_registry(schema_dir))
    _check_finite(config)
    # Validate twice: the first pass fills defaults, the second checks the filled config,
    # so a default that violates its own schema is caught as well.
    for _ in range(2):
        errors = sorted(validator.iter_errors(config), key=lambda e: list(e.absolute_path))
        if errors:
            best = jsonschema.exceptions.best_match(errors)
            raise ConfigError(_key_path(best))
    _check_finite(config)
    if schema_dir == SCHEMA_DIR:  # the relations are those of the shipped schemas
        for stage, section in config.items():
            _check_relations(stage, section)
    return config


def validate_section(section: dict | None, stage: str, schema_dir: Path | None = None) -> dict:
    """Validate one stage's section against ``<stage>.schema.yaml``; return a filled copy.

    For a stage called without Snakemake (its CLI, its tests): the same defaults and the
    same one-line errors as :func:`validate_config`, with key paths starting at ``stage``.

    Raises
    ------
    ConfigError
        Naming the key path, e.g. ``config key 'component.mesh.radial': 0 is less than ...``.
    """
    schema_dir = Path(schema_dir) if schema_dir is not None else SCHEMA_DIR
    schema = _without_dialect(_load_schema(schema_dir / f"{stage}.schema.yaml"))
    validator = _with_defaults(jsonschema.Draft202012Validator)(schema)
    section = copy.deepcopy(section) if section else {}
    _check_finite(section, (stage,))
    for _ in range(2):  # the first pass fills defaults, the second checks them
        errors = list(validator.iter_errors(section))
        if errors:
            best = jsonschema.exceptions.best_match(errors)
            best.path.appendleft(stage)
            raise ConfigError(_key_path(best))
    _check_finite(section, (stage,))
    if schema_dir == SCHEMA_DIR:  # the relations are those of the shipped schemas
        _check_relations(stage, section)
    return section


def load_config(path: str | Path) -> dict:
    """Read a campaign YAML file and validate it (defaults filled).

    Raises
    ------
    ConfigError
        If the file is not a YAML mapping or fails validation; the message names the file.
    """
    path = Path(path)
    try:
        config = _load_yaml(path)
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f"{path}: cannot read config: {exc}") from None
    if config is None:
        config = {}
    if not isinstance(config, dict):
        raise ConfigError(f"{path}: a campaign config must be a mapping of keys")
    try:
        return validate_config(config)
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None
