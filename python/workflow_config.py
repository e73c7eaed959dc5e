"""config.yaml, checked before the workflow builds a path or a job from it.

Two checks run in the Snakefile before the scene sheet is built (the sheet then checks every
scene against its model):

- ``validate``: the schema (schemas/config.schema.yaml) with strict numbers. jsonschema's own
  types, which ``snakemake.utils.validate`` uses, take 6.0 for an integer and NaN or infinity
  for a number, and NaN passes every bound (it compares false with all of them); here an
  integer is an int and a number is finite, so `samples: 3.0`, `radius: [10.0]` or `.nan`
  stop with the key named instead of failing later as a missing input or a TypeError.
- ``results_folder``: the folder every output path starts with. It goes into Snakemake's path
  patterns (where braces are wildcards) and, quoted, into every rule's shell command; a value
  that could mean something to either is refused rather than trusted to the quoting.
"""

import math
from pathlib import Path

import jsonschema
import yaml


class ConfigError(ValueError):
    """A config value the workflow cannot run; the message names its key."""


def _is_integer(checker, value):
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(checker, value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


_STRICT_TYPES = jsonschema.Draft202012Validator.TYPE_CHECKER.redefine_many(
    {"integer": _is_integer, "number": _is_number})
StrictValidator = jsonschema.validators.extend(jsonschema.Draft202012Validator, type_checker=_STRICT_TYPES)


def load_schema(path):
    return yaml.safe_load(Path(path).read_text())


def key_name(path):
    """A key path as config.yaml reads: profiles.quick.cor_vs_velocity.velocities[0]."""
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "(the whole config)"


def validate(config, schema):
    """Raise ConfigError naming the first bad key of `config` (a dict) under `schema` (a dict or
    the path of a YAML or JSON schema)."""
    if not isinstance(schema, dict):
        schema = load_schema(schema)
    errors = list(StrictValidator(schema).iter_errors(config))
    if errors:
        error = jsonschema.exceptions.best_match(errors)
        raise ConfigError(f"config: {key_name(error.absolute_path)}: {_explain(error)}")
    _check_loads(config)


def _check_loads(config):
    """What a schema cannot say of a static law's loads [first, last, count]: first <= last, as
    `diskimpact press` requires."""
    for name, profile in config.get("profiles", {}).items():
        loads = profile.get("static_contact", {}).get("loads")
        if loads and loads[0] > loads[1]:
            raise ConfigError(f"config: profiles.{name}.static_contact.loads: the first load {loads[0]!r} is above "
                              f"the last {loads[1]!r} (they are [first, last, count], log-spaced)")


def _explain(error):
    value = error.instance
    if isinstance(value, float) and not math.isfinite(value):
        return f"must be a finite number, got {value!r}"
    if error.validator == "type" and isinstance(value, float) and value.is_integer() and "integer" in _types(error):
        return f"must be an integer, got {value!r} (write {int(value)})"
    return error.message


def _types(error):
    types = error.validator_value
    return [types] if isinstance(types, str) else list(types)


# What a results folder may not contain: braces (Snakemake's wildcards), characters a shell
# reads, and control characters (a newline or NUL ends a path or a command line).
RESERVED_CHARACTERS = set("{}\"'`$\\;&|<>()*?[]!")


def check_folder(value, key):
    """`value` if it is a usable output folder, else ConfigError naming `key`."""
    if not isinstance(value, str):
        raise ConfigError(f"config: {key}: must be a folder name, got {value!r}")
    if not value:
        raise ConfigError(f"config: {key}: is empty; give a folder (results: null takes the profile's own)")
    bad = sorted({c for c in value if c in RESERVED_CHARACTERS or ord(c) < 32 or ord(c) == 127})
    if bad:
        raise ConfigError(f"config: {key}: {value!r} contains {' '.join(repr(c) for c in bad)}; "
                          "an output path may hold letters, digits, spaces and / . _ - + = , : @ % # ~")
    if value != value.strip():
        raise ConfigError(f"config: {key}: {value!r} starts or ends with white space")
    if value.startswith(("-", "~")):
        raise ConfigError(f"config: {key}: {value!r} starts with {value[0]!r} (an option to a command, or a home "
                          "folder no shell expands here); write ./ before it or the full path")
    if Path(value).resolve() == Path(Path(value).resolve().anchor):
        raise ConfigError(f"config: {key}: {value!r} is the root of the file system")
    return value


def results_folder(config, profile):
    """The folder the workflow writes to: the config's `results`, or else the profile's own."""
    if config.get("results") is not None:
        return check_folder(config["results"], "results")
    return check_folder(config["profiles"][profile]["results"], f"profiles.{profile}.results")
