"""What checks a run's result before it becomes a record, and a record when it is read back.

The reader trusts nothing it reads. First the JSON Schema schemas/record.schema.json: the
structure and the kind of every value (every key there, none unknown; numbers, strings,
objects of JSON scalars or of strings, the model's part). Then what a schema cannot say: every
number finite; the measures in their ranges (measure_problems); the model registered; params
a valid scene of it, with the units, derived wall strength, step budget and drift bound that
scene implies; the parts the tables read present. Each problem is one short message; the
reader names the file. A model's own settings and results are its business: they must be
JSON scalars, each result with a unit, and whatever the model's tables read (plastic, work)
must be there.
"""

import functools
import json
import math
import numbers

import numpy as np

from .. import models, paths
from ..errors import InstabilityError
from ..scene import NEWER_FIELDS, Scene
from .types import OLD_SCHEMAS, RECORD_UNITS, SCHEMA, SERIES_KEYS, SHARED_MEASURES, ImpactRecord, param_units

SCHEMA_FILE = "record.schema.json"  # schemas/, shipped as package data (diskimpact.paths.schema)
# What a run can measure (builder and reader both refuse anything outside, see measure_problems).
# COR > 1 is legitimate at T > 0 (internal energy turns into rebound; up to 1.65 is observed in
# our sweeps); a rebound ten times faster than the impact is no coefficient of restitution.
MAX_COR = 10.0
MAX_COMPRESSION = 1.0  # |h| / R: a centre of mass that moved by a radius has gone through the wall
MAX_WALL_SECONDS = 1e8  # three years: no impact of ours runs that long
SHOWN_CHARACTERS = 60  # of a bad value in a message: a message stays one short line
SHOWN_SCHEMA_PROBLEMS = 3  # the rest is counted
TYPE_NAMES = {"object": "an object", "array": "an array", "string": "a string", "number": "a number",
              "integer": "an integer", "boolean": "true or false", "null": "null"}


def measure_problems(values):
    """What is wrong with the shared measures in `values` (a dict or object), as messages.

    Each must be a finite number in its range: 0 < cor < MAX_COR, contact_time > 0,
    |max_compression| < MAX_COMPRESSION, max_force > 0, energy_drift_max >= 0, steps a positive
    integer. The record builder and the record reader both ask this, so that nothing is
    written that cannot be read back.
    """
    get = values.get if isinstance(values, dict) else lambda name: getattr(values, name, None)
    problems = [f"{name} must be a finite number, got {shown(get(name))}" for name in SHARED_MEASURES
                if not _finite_real(get(name))]
    steps = get("steps")
    if not (isinstance(steps, numbers.Integral) and not isinstance(steps, bool) and steps >= 1):
        problems.append(f"steps must be a positive integer, got {shown(steps)}")
    if problems:
        return problems
    ranges = (
        ("cor", 0 < get("cor") < MAX_COR, f"is not a coefficient of restitution (0 < e < {MAX_COR:g})"),
        ("contact_time", get("contact_time") > 0, "must be > 0 (R / c)"),
        ("max_compression", abs(get("max_compression")) < MAX_COMPRESSION,
         f"must be within +-{MAX_COMPRESSION:g} R"),
        ("max_force", get("max_force") > 0, "must be > 0 (a contact pushes)"),
        ("energy_drift_max", get("energy_drift_max") >= 0, "must be >= 0 (it is a largest |drift|)"),
    )
    return [f"{name} {get(name)!r} {rule}" for name, inside, rule in ranges if not inside]


def check_result(scene, result):
    """Raise InstabilityError unless every number of `result` is finite, its COR one, and its
    energy within the scene's drift bound; TypeError if its series lack a key."""
    problems = measure_problems(result)
    bad_series = [key for key in SERIES_KEYS if key in result.series
                  and not np.all(np.isfinite(np.asarray(result.series[key], dtype=float)))]
    bad_numbers = [key for key, value in {**result.settings, **result.results}.items()
                   if isinstance(value, numbers.Real) and not _finite_real(value)]
    if bad_series:
        problems.append(f"non-finite series ({', '.join(bad_series)})")
    if bad_numbers:
        problems.append(f"non-finite results ({', '.join(bad_numbers)})")
    if problems:
        raise InstabilityError(f"model {scene.model}: {'; '.join(problems)}: the run went unstable")
    drift = max(abs(result.energy_drift), abs(result.energy_drift_max))
    if drift > scene.energy_drift_bound:
        raise InstabilityError(f"model {scene.model}: energy drift {drift:.3g} exceeds "
                               f"{scene.energy_drift_bound:g}: the run went unstable")
    missing = [key for key in SERIES_KEYS if key not in result.series]
    if missing:
        raise TypeError(f"model {scene.model}: its series lack {', '.join(missing)}")


def record_problems(data):
    """What is wrong with a parsed record (any JSON value), as one-line messages; [] if nothing.

    Each step runs only if the one before found nothing: the schema name, the JSON Schema
    (structure and kinds), the values (finite, in range, named as the model names them), the
    scene they build.
    """
    return _schema_name_problems(data) or schema_problems(data) or _value_problems(data)


def _schema_name_problems(data):
    """A message if `data` is no record of this diskimpact's schema at all."""
    if not isinstance(data, dict):
        return [f"not an impact record (a JSON {type(data).__name__}); rebuild it"]
    schema = data.get("schema")
    if schema in OLD_SCHEMAS:
        return [f"record schema {schema} is older than this diskimpact's {SCHEMA}; "
                "rebuild it: delete it and rerun `snakemake -j2` (the workflow's records), "
                "or run its scene again with `diskimpact impact`"]
    if schema != SCHEMA:
        return [f"unknown record schema {shown(schema)} (expected {SCHEMA})"]
    return []


# ---- the JSON Schema ------------------------------------------------------------------------------

def record_schema():
    """The JSON Schema of a record (schemas/record.schema.json), parsed."""
    return json.loads(paths.schema(SCHEMA_FILE).read_text())


def schema_problems(data):
    """What the JSON Schema finds wrong with `data`, as messages naming the key: a missing
    top-level key alone (the rest follows from it), else the first SHOWN_SCHEMA_PROBLEMS."""
    errors = list(_validator().iter_errors(data))
    missing = [error for error in errors if error.validator == "required" and not error.absolute_path]
    if missing:
        return [_schema_message(missing[0])]
    messages = list(dict.fromkeys(_schema_message(error) for error in errors))  # one per missing key: once
    if len(messages) > SHOWN_SCHEMA_PROBLEMS:
        messages[SHOWN_SCHEMA_PROBLEMS:] = [f"and {len(messages) - SHOWN_SCHEMA_PROBLEMS} more"]
    return messages


@functools.cache
def _validator():
    """A validator of record_schema(), its $refs replaced by their definitions: jsonschema looks
    a $ref up at every use, which made checking a record 2.5 times slower. Imported here: a run
    that writes a record never reads one, and does not pay for jsonschema's import."""
    import jsonschema

    schema = record_schema()
    return jsonschema.Draft202012Validator(_inlined(schema, schema["$defs"]))


def _inlined(node, definitions):
    """`node` with each {"$ref": "#/$defs/NAME", ...} replaced by that definition and the
    keywords beside the $ref (the record schema's definitions refer to no other)."""
    if isinstance(node, list):
        return [_inlined(item, definitions) for item in node]
    if not isinstance(node, dict):
        return node
    if "$ref" in node:
        beside = {key: value for key, value in node.items() if key != "$ref"}
        definition = definitions[node["$ref"].removeprefix("#/$defs/")]
        if (set(beside) & set(definition)) - {"title", "description"}:
            raise ValueError(f"record schema: {node['$ref']} and a keyword beside it say the same thing")
        node = definition | beside
    return {key: _inlined(value, definitions) for key, value in node.items() if key != "$defs"}


def _schema_message(error):
    """One jsonschema ValidationError as a message that names the key."""
    where = _where(error.absolute_path)
    if error.validator == "required":
        missing = _listed([key for key in error.validator_value if key not in error.instance])
        return f"{where} lacks {missing}" if where else f"not an impact record, missing {missing}"
    if error.validator == "additionalProperties":
        unknown = shown(sorted(set(error.instance) - set(error.schema.get("properties", {})))[0])
        return f"{where} has an unknown field {unknown}" if where else f"not a {SCHEMA} record, unknown field {unknown}"
    if error.validator == "type":
        kinds = [error.validator_value] if isinstance(error.validator_value, str) else error.validator_value
        wanted = error.schema.get("title") or _listed([TYPE_NAMES[kind] for kind in kinds], "or")
        return f"{where} must be {wanted}, got {shown(error.instance)}"
    return f"{where or 'the record'}: {cut(error.message)}"


def _where(path):
    """A key path as messages write it: specific.B.units, tolerance.calibrated_velocities[0]."""
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else f".{part}" if text else str(part)
    return cut(text)


def _listed(names, last="and"):
    """'a', 'a and b', 'a, b and c'."""
    return names[0] if len(names) == 1 else f"{', '.join(names[:-1])} {last} {names[-1]}"


# ---- what a schema cannot say ---------------------------------------------------------------------

def _value_problems(data):
    """What is wrong with the values of a record the JSON Schema passed."""
    try:
        spec = models.get(data["model"])
    except models.SceneError:
        return [f"model must be one of {', '.join(models.names())}, got {shown(data['model'])}"]
    problems = (_number_problems(data) + _naming_problems(data, spec)
                + _specific_problems(data["specific"], spec.name))
    return problems or _scene_problems(data, spec)


def _number_problems(data):
    """Every number finite, the measures and the wall time in their ranges, the tolerance's bound > 0."""
    problems = []
    non_finite = [where for where in _non_finite(data) if where not in SHARED_MEASURES + ("wall_seconds",)]
    if non_finite:
        problems.append(f"non-finite number at {cut(', '.join(non_finite))} (a record has none)")
    problems += measure_problems(data)
    if not (_finite_real(data["wall_seconds"]) and 0 <= data["wall_seconds"] <= MAX_WALL_SECONDS):
        problems.append(f"wall_seconds must be a number in [0, {MAX_WALL_SECONDS:g}] s, "
                        f"got {shown(data['wall_seconds'])}")
    tolerance = data.get("tolerance")
    if tolerance is not None and not (_finite_real(tolerance["tolerance"]) and tolerance["tolerance"] > 0):
        problems.append(f"tolerance.tolerance must be a number > 0, got {shown(tolerance['tolerance'])}")
    return problems


def _naming_problems(data, spec):
    """The names a record gives must be its model's: the label, the units of its params and
    of the measures; its outputs must be file names beside it."""
    problems = []
    if data["model_label"] != spec.label:
        problems.append(f"model_label {shown(data['model_label'])} is not model {spec.name}'s ({spec.label!r})")
    units_now = param_units(spec)
    # a record made before a knob existed has neither the knob nor its unit: it ran the default
    if not (all(units_now.get(name) == unit for name, unit in data["param_units"].items())
            and all(name in data["param_units"] for name in data["params"] if name in units_now)):
        problems.append(f"param_units must be model {spec.name}'s units of its params")
    problems += [f"outputs.{role} {shown(name)} is not a file name beside the record"
                 for role, name in data["outputs"].items()
                 if not name or name in (".", "..") or "/" in name or "\\" in name]
    if data["units"] != RECORD_UNITS:
        wrong = sorted(name for name in set(RECORD_UNITS) | set(data["units"])
                       if data["units"].get(name) != RECORD_UNITS.get(name))
        problems.append(f"units must be those of {SCHEMA} (differ: {cut(', '.join(wrong))})")
    return problems


def _specific_problems(specific, model):
    """A record's `specific` must hold its model's part only (its shape is the schema's), and
    every result must have its unit."""
    if set(specific) != {model}:
        return [f"specific must hold model {model}'s part only, with settings, results and units"]
    unitless = sorted(set(specific[model]["results"]) - set(specific[model]["units"]))
    return [f"specific.{model}.units lacks {cut(', '.join(unitless))}"] if unitless else []


def _scene_problems(data, spec):
    """What is wrong with a record whose fields have the right values: its params must build
    the scene again, and its measures must be what that scene's run could have given."""
    params = data["params"]
    if params["model"] != spec.name:
        return [f"params.model {shown(params['model'])} is not the record's model"]
    try:
        scene = Scene(**params)
    except (models.SceneError, TypeError) as error:
        return [f"params are not a valid scene: {cut(str(error), 200)}"]
    problems = []
    rebuilt = scene.to_dict()
    # knobs newer than the record ran at their defaults; the size knob names the curve, it is never newer
    newer = ({knob.name for knob in spec.knobs if knob.name != spec.size_knob} | set(NEWER_FIELDS)) - set(params)
    if {k: v for k, v in rebuilt.items() if k not in newer} != params:
        problems.append("params are not those of the scene they build (a field changed type)")
    if not math.isclose(_number_or_nan(data["derived"]["wall_strength"]), scene.wall_strength, rel_tol=1e-12):
        problems.append(f"derived.wall_strength must be wall_strength_ratio * wall_decay = {scene.wall_strength!r}")
    if data["steps"] > scene.max_steps:
        problems.append(f"steps {data['steps']} exceed the scene's max_steps {scene.max_steps}")
    drift = max(abs(data["energy_drift"]), data["energy_drift_max"])
    if drift > scene.energy_drift_bound:
        problems.append(f"energy drift {drift:.3g} exceeds the scene's bound {scene.energy_drift_bound:g} "
                        "(such a run stops as unstable)")
    return problems or _table_part_problems(ImpactRecord(**data), spec)


def _table_part_problems(record, spec):
    """What the tables read of the model's own part must be there."""
    try:
        spec.plastic(record.results)
        spec.work(record)
    except (KeyError, TypeError, ValueError) as error:
        return [f"specific.{spec.name} lacks what model {spec.name} reads "
                f"({type(error).__name__}: {cut(str(error))})"]
    return []


def _non_finite(value):
    """Dotted paths of the NaN and infinite numbers in a parsed JSON value (JSON has neither:
    Python's reader takes NaN, Infinity and 1e999 all the same). Iterative: a record may nest deep."""
    found, pending = [], [("", value)]
    while pending:
        where, item = pending.pop()
        if isinstance(item, float) and not math.isfinite(item):
            found.append(where or "top level")
        elif isinstance(item, dict):
            pending += [(f"{where}.{key}" if where else str(key), inner) for key, inner in item.items()]
        elif isinstance(item, list):
            pending += [(f"{where}[{k}]", inner) for k, inner in enumerate(item)]
    return sorted(found)


def _finite_real(value):
    return isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)


def _number_or_nan(value):
    return float(value) if _finite_real(value) else math.nan


def shown(value):
    """repr of a value, cut to one short line."""
    return cut(repr(value))


def cut(text, limit=SHOWN_CHARACTERS):
    return text if len(text) <= limit else text[:limit - 3] + "..."
