"""What a run returns (ImpactResult), and the record every model's result becomes (ImpactRecord).

A model's run returns an ImpactResult: the shared measures in reduced units (R, c, Y R), the
time series with one fixed set of keys, the configuration before and after, and its own
settings and results with their units. `build_record` turns it into the record, the same
schema for every model; `write_outputs` writes the record (FILE.json), the series and the
configuration (FILE.npz) and the final configuration as a LAMMPS data file (FILE.final.data,
which MDAnalysis and OVITO read), each to a temporary name renamed into place at the end.

Record schema diskimpact.impact/2:
    model, model_label, params (the scene: Scene(**params) runs it again), derived (wall_strength
    V0 = ratio * a), param_units (of params and derived), tags (which
    study, knob and value the workflow ran it for), the shared measures (cor, contact_time,
    max_compression, max_force, energy_drift, energy_drift_max, steps, wall_seconds) with
    their units in `units`, specific = {model: {settings, results, units}}, versions, commit,
    outputs (file names beside the record), tolerance (null, or what --tolerance chose: the
    measure and bound, the settings, the predicted error, the calibration table and its sha256).

`load_record` trusts nothing it reads: every field is checked (its type; every number finite;
the measures in their ranges, measure_problems; the model registered; params a valid scene of
it, with the units, derived wall strength, step budget and drift bound that scene implies; the
parts the tables read present), and a failure is one RecordError line naming the file. A
model's own settings and results are its business: they must be JSON scalars, each result
with a unit, and whatever the model's tables read (plastic, work) must be there.
"""

from dataclasses import asdict, dataclass, field
import functools
import json
import math
import numbers
import os
from pathlib import Path
import platform
import subprocess
import tempfile

import numpy as np

from . import models
from .errors import InstabilityError
from .lammps_data import write_configuration_data

SCHEMA = "diskimpact.impact/2"
OLD_SCHEMAS = ("diskimpact.impact/1",)
# What a run can measure (builder and reader both refuse anything outside, see measure_problems).
# COR > 1 is legitimate at T > 0 (internal energy turns into rebound; up to 1.65 is observed in
# our sweeps); a rebound ten times faster than the impact is no coefficient of restitution.
MAX_COR = 10.0
MAX_COMPRESSION = 1.0  # |h| / R: a centre of mass that moved by a radius has gone through the wall

SHARED_MEASURES = ("cor", "contact_time", "max_compression", "max_force", "energy_drift",
                   "energy_drift_max")
RECORD_UNITS = {
    "cor": "1",
    "contact_time": "R / c",
    "max_compression": "R",
    "max_force": "Y R (per unit thickness)",
    "energy_drift": "initial total energy",
    "energy_drift_max": "initial total energy",
    "steps": "time steps",
    "wall_seconds": "s",
    "impact_velocity": "c",
    "temperature": "T0 = m c^2 / k_B",
}
# The time series every model writes, in reduced units (one sample every scene.sample_every steps).
SERIES_UNITS = {
    "time": "R / c",
    "compression": "R (h = R - height of the centre of mass)",
    "indentation": "R (the disk's own compression at its lowest point)",
    "rim_gap": "R (height of the lowest point of the disk)",
    "force": "Y R",
    "velocity": "impact velocity (v_cm,y / v)",
    "energy": "initial total energy ((E - E0) / E0)",
}
SERIES_KEYS = tuple(SERIES_UNITS)
CONFIGURATION_KEYS = ("initial_positions", "final_positions", "bonds", "triangles", "disk_radius")


@dataclass
class Configuration:
    """Points of the disk before and after the impact, in the model's length unit.

    initial, final: (N, 2); bonds (M, 2) and triangles (K, 3): 0-based point indices (empty
    for a model without a network); radius: the disk radius in the same unit.
    """

    initial: np.ndarray
    final: np.ndarray
    bonds: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), dtype=np.int64))
    triangles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), dtype=np.int64))
    radius: float = 1.0


@dataclass
class Measures:
    """What every model measures, in the units of RECORD_UNITS (the fields of SHARED_MEASURES and steps)."""

    cor: float
    contact_time: float
    max_compression: float
    max_force: float
    energy_drift: float
    energy_drift_max: float
    steps: int


@dataclass
class ImpactResult(Measures):
    """What a model's run returns: the shared Measures, and

    series: {SERIES_KEYS: 1D arrays}; configuration: the points before and after; settings:
    what the model derived from the scene (gap, point count, integrator, ...); results: its
    own measures; units: of settings and results; versions: of the software it ran.
    """

    series: dict
    configuration: Configuration
    settings: dict = field(default_factory=dict)
    results: dict = field(default_factory=dict)
    units: dict = field(default_factory=dict)
    versions: dict = field(default_factory=dict)
    trajectory: object = None  # a diskimpact.trajectory.TrajectorySites when the run wrote one


class RecordError(ValueError):
    """A record file that cannot be read or does not hold a valid record; names the file."""


@dataclass
class ImpactRecord(Measures):
    """One impact, as written to JSON (see the module docstring)."""

    model: str
    model_label: str
    params: dict
    derived: dict
    param_units: dict
    tags: dict
    wall_seconds: float
    specific: dict
    versions: dict
    commit: str | None
    tolerance: dict | None = None
    outputs: dict = field(default_factory=dict)
    units: dict = field(default_factory=lambda: dict(RECORD_UNITS))
    schema: str = SCHEMA

    @property
    def curve_params(self):
        """params with the settings --tolerance chose put back to the model's defaults (what
        the scene asked for): the records of one curve share one label whatever each run's
        time step was."""
        if not self.tolerance or not self.tolerance.get("settings"):
            return self.params
        defaults = models.get(self.model).paper_settings()
        return self.params | {name: defaults[name] for name in self.tolerance["settings"] if name in defaults}

    @property
    def tolerance_text(self):
        """'cor=0.001' if --tolerance chose this run's settings, else ''."""
        if not self.tolerance:
            return ""
        return f"{self.tolerance['measure']}={self.tolerance['tolerance']:g}"

    @property
    def settings(self):
        """The model's derived settings (its part of `specific`)."""
        return self.specific[self.model]["settings"]

    @property
    def details(self):
        """The model's own results (its part of `specific`)."""
        return self.specific[self.model]["results"]

    def to_dict(self):
        return asdict(self)

    def to_json(self):
        return json.dumps(self.to_dict(), indent=2, sort_keys=True, allow_nan=False)


def measure_problems(values):
    """What is wrong with the shared measures in `values` (a dict or object), as messages.

    Each must be a finite number in its range: 0 < cor < MAX_COR, contact_time > 0,
    |max_compression| < MAX_COMPRESSION, max_force > 0, energy_drift_max >= 0, steps a positive
    integer. The record builder and the record reader both ask this, so that nothing is
    written that cannot be read back.
    """
    get = values.get if isinstance(values, dict) else lambda name: getattr(values, name, None)
    problems = [f"{name} must be a finite number, got {_shown(get(name))}" for name in SHARED_MEASURES
                if not _finite_real(get(name))]
    steps = get("steps")
    if not (isinstance(steps, numbers.Integral) and not isinstance(steps, bool) and steps >= 1):
        problems.append(f"steps must be a positive integer, got {_shown(steps)}")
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


def _finite_real(value):
    return isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)


def build_record(scene, result, wall_seconds, tags=None, tolerance=None):
    """The record of `result`, a run of `scene`; tags (str -> str/number) from the workflow;
    tolerance: what --tolerance chose (diskimpact.tolerance.Choice.to_dict()), or None."""
    check_result(scene, result)
    spec = scene.spec
    return ImpactRecord(
        model=spec.name,
        model_label=spec.label,
        params=scene.to_dict(),
        derived={"wall_strength": scene.wall_strength},
        param_units=param_units(spec),
        tags=dict(tags or {}),
        **{name: float(getattr(result, name)) for name in SHARED_MEASURES},
        steps=int(result.steps),
        wall_seconds=float(wall_seconds),
        specific={spec.name: {"settings": _plain(result.settings), "results": _plain(result.results),
                              "units": dict(result.units)}},
        versions=software_versions(result.versions),
        commit=git_commit(),
        tolerance=tolerance,
    )


def param_units(spec):
    """{field: unit} of a record of model `spec`: the shared scene fields, the model's own and derived."""
    from .scene import SHARED_FIELDS

    return {name: unit for name, (_, unit, _) in SHARED_FIELDS.items()} | spec.param_units()


def output_paths(record_path, trajectory=False):
    """{role: path} of the files written for a record at `record_path` (FILE.json); with
    trajectory, also the dump FILE.dump (diskimpact.trajectory)."""
    record_path = Path(record_path)
    if record_path.suffix != ".json":
        raise ValueError(f"a record path ends in .json, got {record_path}")
    stem = record_path.with_suffix("")
    paths = {"record": record_path, "series": stem.with_name(stem.name + ".npz"),
             "final_data": stem.with_name(stem.name + ".final.data")}
    if trajectory:
        paths["trajectory"] = stem.with_name(stem.name + ".dump")
    return paths


def staged_trajectory(record_path):
    """A temporary name beside the record for the dump a run writes while it runs; write_outputs
    renames it into place (or the caller removes it, if the run failed)."""
    path = output_paths(record_path, trajectory=True)["trajectory"]
    path.parent.mkdir(parents=True, exist_ok=True)
    return _temporary_beside(path)


def write_outputs(record, result, record_path, trajectory=None):
    """Write the record, its series (.npz) and its final configuration (.final.data); with
    trajectory (the staged dump the run wrote, see staged_trajectory), move it to FILE.dump.

    Each file goes to a temporary name first and is renamed into place once all are written,
    so a failed or killed write never leaves a record whose series is missing.
    """
    paths = output_paths(record_path, trajectory is not None)
    paths["record"].parent.mkdir(parents=True, exist_ok=True)
    record.outputs = {role: paths[role].name for role in paths if role != "record"}
    staged = {role: _temporary_beside(path) for role, path in paths.items() if role != "trajectory"}
    if trajectory is not None:
        staged["trajectory"] = Path(trajectory)
    try:
        with staged["series"].open("wb") as handle:
            np.savez_compressed(handle, **series_arrays(result))
        write_configuration_data(staged["final_data"], result.configuration, record.model_label)
        staged["record"].write_text(record.to_json() + "\n")
        for role in [*(r for r in staged if r != "record"), "record"]:  # the record last: it vouches for the others
            staged[role].replace(paths[role])
    finally:
        for path in staged.values():
            path.unlink(missing_ok=True)
    return paths


def _temporary_beside(path):
    """A new, unique file name in path's folder (another process writing the same record gets another)."""
    handle, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(handle)
    return Path(name)


def series_arrays(result):
    """The .npz contents: SERIES_KEYS and CONFIGURATION_KEYS, the same for every model."""
    c = result.configuration
    arrays = {key: np.asarray(result.series[key], dtype=float) for key in SERIES_KEYS}
    arrays.update(initial_positions=np.asarray(c.initial, dtype=float),
                  final_positions=np.asarray(c.final, dtype=float),
                  bonds=np.asarray(c.bonds, dtype=np.int64).reshape(-1, 2),
                  triangles=np.asarray(c.triangles, dtype=np.int64).reshape(-1, 3),
                  disk_radius=np.float64(c.radius))
    if result.trajectory is not None:
        arrays.update(trajectory_reference=np.asarray(result.trajectory.reference, dtype=float),
                      trajectory_triangles=np.asarray(result.trajectory.triangles, dtype=np.int64).reshape(-1, 3),
                      trajectory_masses=np.ones(len(result.trajectory.reference)) if result.trajectory.masses is None
                      else np.asarray(result.trajectory.masses, dtype=float),
                      trajectory_every=np.int64(result.trajectory.every))
    return arrays


REQUIRED_KEYS = tuple(f.name for f in ImpactRecord.__dataclass_fields__.values() if f.name not in ("schema", "tolerance"))
OBJECT_FIELDS = ("params", "derived", "param_units", "tags", "specific", "versions", "outputs", "units")
JSON_SCALARS = (str, int, float, bool, type(None))  # a tag, a model's setting or result: one table cell
VERSIONED = ("diskimpact", "python", "numpy", "scipy")  # what software_versions always names
MAX_WALL_SECONDS = 1e8  # three years: no impact of ours runs that long
SHOWN_CHARACTERS = 60  # of a bad value in a message: a message stays one short line


def load_record(path):
    """Read and check a record written by `write_outputs`; RecordError names the file.

    Every field is checked (record_problems): its type, numbers finite and in range, the model
    registered, params a valid scene of it, and the parts the tables and figures read present.
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError, RecursionError) as error:
        reason = _cut(str(error) or type(error).__name__, 120)
        raise RecordError(f"{path}: not a readable impact record ({reason}); rebuild it") from None
    if not isinstance(data, dict):
        raise RecordError(f"{path}: not an impact record (a JSON {type(data).__name__}); rebuild it")
    schema = data.get("schema")
    if schema in OLD_SCHEMAS:
        raise RecordError(f"{path}: record schema {schema} is older than this diskimpact's {SCHEMA}; "
                          "rebuild it: delete it and rerun `snakemake -j2` (the workflow's records), "
                          "or run its scene again with `diskimpact impact`")
    if schema != SCHEMA:
        raise RecordError(f"{path}: unknown record schema {_shown(schema)} (expected {SCHEMA})")
    missing = [key for key in REQUIRED_KEYS if key not in data]
    if missing:
        raise RecordError(f"{path}: not an impact record, missing {', '.join(missing)}")
    unknown = sorted(set(data) - set(ImpactRecord.__dataclass_fields__))
    if unknown:
        raise RecordError(f"{path}: not a {SCHEMA} record, unknown field {_shown(unknown[0])}")
    problems = record_problems(data)
    if problems:
        raise RecordError(f"{path}: {'; '.join(problems)}")
    return ImpactRecord(**data)


def record_problems(data):
    """What is wrong with the fields of a record (a dict with every REQUIRED_KEYS key), as messages."""
    try:
        spec = models.get(data["model"])
    except (models.SceneError, TypeError):
        return [f"model must be one of {', '.join(models.names())}, got {_shown(data['model'])}"]
    problems = [f"{name} must be an object" for name in OBJECT_FIELDS if not isinstance(data[name], dict)]
    if problems:
        return problems
    non_finite = [where for where in _non_finite(data) if where not in SHARED_MEASURES + ("wall_seconds",)]
    if non_finite:
        problems.append(f"non-finite number at {_cut(', '.join(non_finite))} (a record has none)")
    problems += measure_problems(data)
    if not (_finite_real(data["wall_seconds"]) and 0 <= data["wall_seconds"] <= MAX_WALL_SECONDS):
        problems.append(f"wall_seconds must be a number in [0, {MAX_WALL_SECONDS:g}] s, "
                        f"got {_shown(data['wall_seconds'])}")
    if data["model_label"] != spec.label:
        problems.append(f"model_label {_shown(data['model_label'])} is not model {spec.name}'s ({spec.label!r})")
    if not (data["commit"] is None or isinstance(data["commit"], str)):
        problems.append(f"commit must be a string or null, got {_shown(data['commit'])}")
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
    problems += [f"outputs.{role} {_shown(name)} is not a file name beside the record"
                 for role, name in data["outputs"].items()
                 if isinstance(name, str) and (not name or name in (".", "..") or "/" in name or "\\" in name)]
    if data["units"] != RECORD_UNITS:
        wrong = sorted(name for name in set(RECORD_UNITS) | set(data["units"])
                       if data["units"].get(name) != RECORD_UNITS.get(name))
        problems.append(f"units must be those of {SCHEMA} (differ: {_cut(', '.join(wrong))})")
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
        problems.append(f"specific.{model}.units lacks {_cut(', '.join(unitless))}")
    return problems


def _scene_problems(data, spec):
    """What is wrong with a record whose fields have the right types: its params must build
    the scene again, and its measures must be what that scene's run could have given."""
    from .scene import Scene

    params = data["params"]
    if params.get("model") != spec.name:
        return [f"params.model {_shown(params.get('model'))} is not the record's model"]
    try:
        scene = Scene(**params)
    except (models.SceneError, TypeError) as error:
        return [f"params are not a valid scene: {_cut(str(error), 200)}"]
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
                        f"({type(error).__name__}: {_cut(str(error))})")
    return problems


def _tolerance_problems(tolerance):
    """What is wrong with a record's tolerance: null, or what --tolerance chose."""
    if tolerance is None:
        return []
    if not isinstance(tolerance, dict):
        return [f"tolerance must be an object or null, got {_shown(tolerance)}"]
    problems = []
    if not isinstance(tolerance.get("measure"), str):
        problems.append(f"tolerance.measure must be a string, got {_shown(tolerance.get('measure'))}")
    if not (_finite_real(tolerance.get("tolerance")) and tolerance["tolerance"] > 0):
        problems.append(f"tolerance.tolerance must be a number > 0, got {_shown(tolerance.get('tolerance'))}")
    if not isinstance(tolerance.get("settings"), dict):
        problems.append("tolerance.settings must be an object")
    predicted = tolerance.get("predicted_error")
    if not (predicted is None or _finite_real(predicted)):
        problems.append(f"tolerance.predicted_error must be a number or null, got {_shown(predicted)}")
    return problems


def _mapping_problems(name, mapping, kinds, kind_name):
    """A message for the first entry of `mapping` whose value is not of `kinds` (JSON keys are strings)."""
    wrong = [key for key, value in mapping.items() if not isinstance(value, kinds)]
    if not wrong:
        return []
    return [f"{name}.{_cut(wrong[0])} must be {kind_name}, got {_shown(mapping[wrong[0]])}"]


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


def _shown(value):
    """repr of a value, cut to one short line."""
    return _cut(repr(value))


def _cut(text, limit=SHOWN_CHARACTERS):
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _plain(values):
    """JSON-able copy: numpy scalars to Python numbers."""
    return {key: (value.item() if isinstance(value, np.generic) else value) for key, value in values.items()}


def software_versions(extra=None):
    """Versions of what produced a record."""
    import numpy
    import scipy

    from . import __version__

    versions = {"diskimpact": __version__, "python": platform.python_version(),
                "numpy": numpy.__version__, "scipy": scipy.__version__}
    versions.update(extra or {})
    return versions


# What a record's commit vouches for: the code and the inputs of a run, not the results a run
# rewrites (a paper rerun in a checkout changes committed results, not what made them).
SOURCE_PATHS = ("python", "modal", "linear", "analysis", "lammps_inputs", "rules", "Snakefile", "config.yaml",
                "schemas", "pyproject.toml")


@functools.cache
def git_commit():
    """The commit of the source tree, with '-dirty' if its code or inputs (SOURCE_PATHS) have
    uncommitted changes; None outside git. Asked once per process."""
    root = Path(__file__).resolve().parents[1]
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True,
                              text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", *SOURCE_PATHS],
                               cwd=root, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None
    return head + ("-dirty" if dirty else "")
