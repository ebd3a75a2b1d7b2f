"""Campaign configuration: JSON Schema validation with defaults, and one-line errors.

The top-level schema ``workflow/schemas/config.schema.yaml`` ``$ref``s one schema per stage
(``system.schema.yaml``, ``component.schema.yaml``, ...). Every property carries a default,
so an empty section is a valid campaign. Snakemake's own ``validate`` does not fill defaults
through ``$ref``, hence this module: the Snakefile calls :func:`validate_config` once, before
any rule is defined, so a bad config stops the run before any job starts.

Errors are raised as :class:`ConfigError` with a message that names the key path, e.g.
``config key 'system.D_w_max': -0.6 is less than or equal to the minimum of 0``.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import jsonschema
import referencing
import referencing.jsonschema
import yaml

__all__ = ["ConfigError", "SCHEMA_DIR", "load_config", "validate_config", "validate_section"]

SCHEMA_DIR = Path(__file__).resolve().parent.parent / "schemas"
TOP_SCHEMA = "config.schema.yaml"


class ConfigError(ValueError):
    """An invalid campaign configuration; the message names the offending key."""


def _load_yaml(path: Path) -> Any:
    with open(path, encoding="utf-8") as stream:
        return yaml.safe_load(stream)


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
        contents = _without_dialect(_load_yaml(path))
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
                if "default" in subschema and name not in instance:
                    instance[name] = copy.deepcopy(subschema["default"])
        yield from validate_properties(validator, properties, instance, schema)

    return jsonschema.validators.extend(validator_class, {"properties": set_defaults})


def _key_path(error: jsonschema.ValidationError) -> str:
    path = ".".join(str(part) for part in error.absolute_path)
    if error.validator == "additionalProperties":
        # The unknown key is in the message, not in the path; name it explicitly.
        known = set(error.schema.get("properties", {}))
        unknown = sorted(set(error.instance) - known)
        if unknown:
            path = ".".join(filter(None, [path, unknown[0]]))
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
    top = _without_dialect(_load_yaml(schema_dir / TOP_SCHEMA))
    validator_class = _with_defaults(jsonschema.Draft202012Validator)
    validator = validator_class(top, registry=_registry(schema_dir))
    # Validate twice: the first pass fills defaults, the second checks the filled config,
    # so a default that violates its own schema is caught as well.
    for _ in range(2):
        errors = sorted(validator.iter_errors(config), key=lambda e: list(e.absolute_path))
        if errors:
            best = jsonschema.exceptions.best_match(errors)
            raise ConfigError(_key_path(best))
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
    schema = _without_dialect(_load_yaml(schema_dir / f"{stage}.schema.yaml"))
    validator = _with_defaults(jsonschema.Draft202012Validator)(schema)
    section = copy.deepcopy(section) if section else {}
    for _ in range(2):  # the first pass fills defaults, the second checks them
        errors = list(validator.iter_errors(section))
        if errors:
            best = jsonschema.exceptions.best_match(errors)
            best.path.appendleft(stage)
            raise ConfigError(_key_path(best))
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
