"""What checks a run's result before it becomes a record, and a record when it is read back.

The reader trusts nothing it reads: every field is checked (its type; every number finite;
the measures in their ranges, measure_problems; the model registered; params a valid scene of
it, with the units, derived wall strength, step budget and drift bound that scene implies; the
parts the tables read present), and a failure is one short message; the reader names the
file. A model's own settings and results are its business: they must be JSON scalars, each
result with a unit, and whatever the model's tables read (plastic, work) must be there.
"""

import math
import numbers

import numpy as np

from .. import models
from ..errors import InstabilityError
from ..scene import Scene
from .types import (OLD_SCHEMAS, RECORD_UNITS, REQUIRED_KEYS, SCHEMA, SERIES_KEYS, SHARED_MEASURES, ImpactRecord,
                    param_units)

# What a run can measure (builder and reader both refuse anything outside, see measure_problems).
# COR > 1 is legitimate at T > 0 (internal energy turns into rebound; up to 1.65 is observed in
# our sweeps); a rebound ten times faster than the impact is no coefficient of restitution.
MAX_COR = 10.0
MAX_COMPRESSION = 1.0  # |h| / R: a centre of mass that moved by a radius has gone through the wall
MAX_WALL_SECONDS = 1e8  # three years: no impact of ours runs that long
SHOWN_CHARACTERS = 60  # of a bad value in a message: a message stays one short line
OBJECT_FIELDS = ("params", "derived", "param_units", "tags", "specific", "versions", "outputs", "units")
JSON_SCALARS = (str, int, float, bool, type(None))  # a tag, a model's setting or result: one table cell
VERSIONED = ("diskimpact", "python", "numpy", "scipy")  # what software_versions always names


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
    """What is wrong with a parsed record (any JSON value), as one-line messages; [] if nothing."""
    if not isinstance(data, dict):
        return [f"not an impact record (a JSON {type(data).__name__}); rebuild it"]
    schema = data.get("schema")
    if schema in OLD_SCHEMAS:
        return [f"record schema {schema} is older than this diskimpact's {SCHEMA}; "
                "rebuild it: delete it and rerun `snakemake -j2` (the workflow's records), "
                "or run its scene again with `diskimpact impact`"]
    if schema != SCHEMA:
        return [f"unknown record schema {shown(schema)} (expected {SCHEMA})"]
    missing = [key for key in REQUIRED_KEYS if key not in data]
    if missing:
        return [f"not an impact record, missing {', '.join(missing)}"]
    unknown = sorted(set(data) - set(ImpactRecord.__dataclass_fields__))
    if unknown:
        return [f"not a {SCHEMA} record, unknown field {shown(unknown[0])}"]
    return _field_problems(data)


def _field_problems(data):
    """What is wrong with the fields of a record (a dict with every REQUIRED_KEYS key), as messages."""
    try:
        spec = models.get(data["model"])
    except (models.SceneError, TypeError):
        return [f"model must be one of {', '.join(models.names())}, got {shown(data['model'])}"]
    problems = [f"{name} must be an object" for name in OBJECT_FIELDS if not isinstance(data[name], dict)]
    if problems:
        return problems
    non_finite = [where for where in _non_finite(data) if where not in SHARED_MEASURES + ("wall_seconds",)]
    if non_finite:
        problems.append(f"non-finite number at {cut(', '.join(non_finite))} (a record has none)")
    problems += measure_problems(data)
    if not (_finite_real(data["wall_seconds"]) and 0 <= data["wall_seconds"] <= MAX_WALL_SECONDS):
        problems.append(f"wall_seconds must be a number in [0, {MAX_WALL_SECONDS:g}] s, "
                        f"got {shown(data['wall_seconds'])}")
    if data["model_label"] != spec.label:
        problems.append(f"model_label {shown(data['model_label'])} is not model {spec.name}'s ({spec.label!r})")
    if not (data["commit"] is None or isinstance(data["commit"], str)):
        problems.append(f"commit must be a string or null, got {shown(data['commit'])}")
    problems += _mapping_problems("versions", data["versions"], str, "a string")
    problems += _mapping_problems("tags", data["tags"], JSON_SCALARS, "a JSON scalar")
    units_now = param_units(spec)
    # a record made before a knob existed has neither the knob nor its unit: it ran the default
    if not (isinstance(data["param_units"], dict)
            and all(units_now.get(name) == unit for name, unit in data["param_units"].items())
            and all(name in data["param_units"] for name in data["params"] if name in units_now)):
        problems.append(f"param_units must be model {spec.name}'s units of its params")
    absent = [name for name in VERSIONED if name not in data["versions"]]
    if absent:
        problems.append(f"versions lacks {', '.join(absent)}")
    problems += _mapping_problems("outputs", data["outputs"], str, "a string")
    problems += [f"outputs.{role} {shown(name)} is not a file name beside the record"
                 for role, name in data["outputs"].items()
                 if isinstance(name, str) and (not name or name in (".", "..") or "/" in name or "\\" in name)]
    if data["units"] != RECORD_UNITS:
        wrong = sorted(name for name in set(RECORD_UNITS) | set(data["units"])
                       if data["units"].get(name) != RECORD_UNITS.get(name))
        problems.append(f"units must be those of {SCHEMA} (differ: {cut(', '.join(wrong))})")
    problems += _tolerance_problems(data.get("tolerance"))
    problems += _specific_problems(data["specific"], spec.name)
    return problems or _scene_problems(data, spec)


def _specific_problems(specific, model):
    """What is wrong with a record's `specific`: {model: {settings, results, units}}, every
    setting and result a table cell (a JSON scalar), every result with its unit."""
    section = specific.get(model)
    if set(specific) != {model} or not (
            isinstance(section, dict) and all(isinstance(section.get(k), dict) for k in ("settings", "results", "units"))):
        return [f"specific must hold model {model}'s part only, with settings, results and units"]
    problems = []
    for part in ("settings", "results"):
        problems += _mapping_problems(f"specific.{model}.{part}", section[part], JSON_SCALARS, "a JSON scalar")
    problems += _mapping_problems(f"specific.{model}.units", section["units"], str, "a string")
    unitless = sorted(set(section["results"]) - set(section["units"]))
    if unitless:
        problems.append(f"specific.{model}.units lacks {cut(', '.join(unitless))}")
    return problems


def _scene_problems(data, spec):
    """What is wrong with a record whose fields have the right types: its params must build
    the scene again, and its measures must be what that scene's run could have given."""
    params = data["params"]
    if params.get("model") != spec.name:
        return [f"params.model {shown(params.get('model'))} is not the record's model"]
    try:
        scene = Scene(**params)
    except (models.SceneError, TypeError) as error:
        return [f"params are not a valid scene: {cut(str(error), 200)}"]
    problems = []
    rebuilt = scene.to_dict()
    # knobs newer than the record ran at their defaults; the size knob names the curve, it is never newer
    newer = {knob.name for knob in spec.knobs if knob.name != spec.size_knob} - set(params)
    if {k: v for k, v in rebuilt.items() if k not in newer} != params:
        problems.append("params are not those of the scene they build (a field changed type)")
    if not math.isclose(_number_or_nan(data["derived"].get("wall_strength")), scene.wall_strength,
                        rel_tol=1e-12):
        problems.append(f"derived.wall_strength must be wall_strength_ratio * wall_decay = {scene.wall_strength!r}")
    if data["steps"] > scene.max_steps:
        problems.append(f"steps {data['steps']} exceed the scene's max_steps {scene.max_steps}")
    drift = max(abs(data["energy_drift"]), data["energy_drift_max"])
    if drift > scene.energy_drift_bound:
        problems.append(f"energy drift {drift:.3g} exceeds the scene's bound {scene.energy_drift_bound:g} "
                        "(such a run stops as unstable)")
    if problems:
        return problems
    record = ImpactRecord(**data)
    try:  # what the tables read of the model's own part
        spec.plastic(record.details)
        spec.work(record)
    except (KeyError, TypeError, ValueError) as error:
        problems.append(f"specific.{spec.name} lacks what model {spec.name} reads "
                        f"({type(error).__name__}: {cut(str(error))})")
    return problems


def _tolerance_problems(tolerance):
    """What is wrong with a record's tolerance: null, or what --tolerance chose."""
    if tolerance is None:
        return []
    if not isinstance(tolerance, dict):
        return [f"tolerance must be an object or null, got {shown(tolerance)}"]
    problems = []
    if not isinstance(tolerance.get("measure"), str):
        problems.append(f"tolerance.measure must be a string, got {shown(tolerance.get('measure'))}")
    if not (_finite_real(tolerance.get("tolerance")) and tolerance["tolerance"] > 0):
        problems.append(f"tolerance.tolerance must be a number > 0, got {shown(tolerance.get('tolerance'))}")
    if not isinstance(tolerance.get("settings"), dict):
        problems.append("tolerance.settings must be an object")
    predicted = tolerance.get("predicted_error")
    if not (predicted is None or _finite_real(predicted)):
        problems.append(f"tolerance.predicted_error must be a number or null, got {shown(predicted)}")
    return problems


def _mapping_problems(name, mapping, kinds, kind_name):
    """A message for the first entry of `mapping` whose value is not of `kinds` (JSON keys are strings)."""
    wrong = [key for key, value in mapping.items() if not isinstance(value, kinds)]
    if not wrong:
        return []
    return [f"{name}.{cut(wrong[0])} must be {kind_name}, got {shown(mapping[wrong[0]])}"]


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


def _number_or_nan(value):
    return float(value) if _finite_real(value) else math.nan


def shown(value):
    """repr of a value, cut to one short line."""
    return cut(repr(value))


def cut(text, limit=SHOWN_CHARACTERS):
    return text if len(text) <= limit else text[:limit - 3] + "..."




def _finite_real(value):
    return isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)
