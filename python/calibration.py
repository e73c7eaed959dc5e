"""Calibration: every numerical knob of a model against a converged reference, over (v, T).

config.yaml's `calibration:` section lists bases (a model and its fixed scene, e.g. model A
at R = 20), each with velocities, an optional thermal block (temperatures, velocities, samples)
and ladders. A ladder varies one knob through its values, with other settings fixed, and
names the knob's converged reference value (or reference settings, e.g. the exact wall
form). The plan turns this into points, one job each: one base at one (T, v). A point runs
each ladder's reference and each of its values and reports, per value,

    cor_error            |COR - COR_ref| (T > 0: of the sample means, with its standard error)
    contact_time_error   |t_c / t_c,ref - 1|
    max_force_error      |F_max / F_max,ref - 1|
    energy_excursion     the largest |E - E0| / E0 of the run (T > 0: of all samples)
    wall_seconds, work   cost per impact: seconds, and steps x points (or modes)
    status               ok, or what stopped the run (unstable, not_over): a row that stopped
                         reports no error, never a number

At T > 0 the hot network is chaotic: a changed time step changes every sample's trajectory,
so per-sample differences are noise of the size of the sample spread, and the comparison is
of sample means (paired by seed) with their standard error. Only tunable ladders (the ones
--tolerance may pick from) run at T > 0.

    python -m diskimpact.calibration point 'JSON' --out FILE.json   # one point (the workflow)
    python -m diskimpact.calibration table FILE.json ... --out calibration.csv
"""

import argparse
import csv
from dataclasses import dataclass
import hashlib
import io
import json
import math
from pathlib import Path
import sys
import time

from .errors import ContactNotOverError, InstabilityError
from .runner import run_impact
from .models import get
from .paths import path_number
from .record import git_commit, software_versions
from .scene import Scene, SceneError
from .text_cache import cached_text

COLUMNS = ("base", "model", "base_scene", "ladder", "knob", "value", "settings", "tunable", "temperature",
           "impact_velocity", "samples", "finished", "status", "cor", "cor_reference", "cor_error",
           "cor_error_se", "cor_std", "contact_time_error", "max_force_error", "energy_excursion",
           "wall_seconds", "work", "work_unit", "steps", "reference")
MEASURES = ("cor", "contact_time", "max_force")
ERROR_COLUMNS = {"cor": "cor_error", "contact_time": "contact_time_error", "max_force": "max_force_error"}


@dataclass(frozen=True)
class Ladder:
    """One knob through its values; fixed: other settings of every run of the ladder;
    reference: the converged settings the values are compared with (a dict)."""

    knob: str
    values: tuple
    reference: dict
    fixed: dict
    tunable: bool

    @property
    def name(self):
        extra = "".join(f" {k}={v}" for k, v in sorted(self.fixed.items()))
        return self.knob + extra

    def settings(self, value):
        return self.fixed | {self.knob: value}

    def to_dict(self):
        return {"knob": self.knob, "values": list(self.values), "reference": self.reference,
                "fixed": self.fixed, "tunable": self.tunable}


def ladder_from_config(entry):
    reference = entry["reference"]
    fixed = dict(entry.get("with", {}))
    reference = fixed | (reference if isinstance(reference, dict) else {entry["knob"]: reference})
    return Ladder(entry["knob"], tuple(entry["values"]), reference, fixed, bool(entry.get("tunable", False)))


@dataclass(frozen=True)
class Point:
    """One calibration job: a base scene at one (T, v), its ladders and sample seeds."""

    base: str
    scene: dict          # model and fixed fields and knobs of the base
    temperature: float
    impact_velocity: float
    seeds: tuple
    ladders: tuple

    @property
    def name(self):
        return f"{self.base}_T{path_number(self.temperature)}_v{path_number(self.impact_velocity)}"

    def to_json(self):
        return json.dumps({"base": self.base, "scene": self.scene, "temperature": self.temperature,
                           "impact_velocity": self.impact_velocity, "seeds": list(self.seeds),
                           "ladders": [ladder.to_dict() for ladder in self.ladders]}, sort_keys=True)

    @classmethod
    def from_json(cls, text):
        data = json.loads(text)
        ladders = tuple(Ladder(d["knob"], tuple(d["values"]), d["reference"], d["fixed"], d["tunable"])
                        for d in data["ladders"])
        return cls(data["base"], data["scene"], float(data["temperature"]), float(data["impact_velocity"]),
                   tuple(data["seeds"]), ladders)

    def scene_of(self, settings, seed=1):
        return Scene(**(self.scene | settings), impact_velocity=self.impact_velocity,
                     temperature=self.temperature, seed=seed)


def build_plan(section):
    """The Points of config.yaml's calibration section; every scene is checked on the way."""
    points = []
    names = set()
    for base in section["bases"]:
        if base["name"] in names:
            raise SceneError(f"config, calibration: two bases are called {base['name']}")
        names.add(base["name"])
        ladders = [(ladder_from_config(entry), entry.get("velocities")) for entry in base["ladders"]]
        runs = [(0.0, v, (1,), tuple(ladder for ladder, only in ladders if only is None or v in only))
                for v in base["velocities"]]
        thermal = base.get("thermal")
        if thermal:
            # at T > 0: the tunable ladders, against the thermal reference, with the thermal values
            tunable = tuple(Ladder(l.knob, tuple(thermal.get("values", {}).get(l.knob, l.values)),
                                   l.fixed | thermal.get("reference", {}) if thermal.get("reference") else l.reference,
                                   l.fixed, l.tunable) for l, _ in ladders if l.tunable)
            seeds = tuple(range(1, thermal["samples"] + 1))
            runs += [(float(t), v, seeds, tunable) for t in thermal["temperatures"] for v in thermal["velocities"]]
        for temperature, velocity, seeds, chosen in runs:
            point = Point(base["name"], dict(base["scene"]), float(temperature), float(velocity), seeds, chosen)
            try:
                for ladder in chosen:
                    for settings in [ladder.reference] + [ladder.settings(v) for v in ladder.values]:
                        point.scene_of(settings)
            except SceneError as error:
                raise SceneError(f"config, calibration base {base['name']}: {error}") from None
            points.append(point)
    return points


def _run(scene):
    """A record, or the reason the run stopped (a string)."""
    try:
        return run_impact(scene)
    except InstabilityError:
        return "unstable"
    except ContactNotOverError:
        return "not_over"


def _ensemble(point, settings, progress):
    runs = []
    for seed in point.seeds:
        scene = point.scene_of(settings, seed)
        runs.append(_run(scene))
        progress(f"{point.name} {settings}: seed {seed}: "
                 + (runs[-1] if isinstance(runs[-1], str) else f"COR {runs[-1].cor:.6f} ({runs[-1].wall_seconds:.2f} s)"))
    return runs


def _mean(values):
    import statistics  # here: --tolerance reads this module's table, and need not import it (5 ms)

    return statistics.fmean(values)


def _row(point, ladder, value, runs, reference_runs):
    spec = get(point.scene["model"])
    finished = [r for r in runs if not isinstance(r, str)]
    stopped = [r for r in runs if isinstance(r, str)]
    base_scene = {k: v for k, v in point.scene.items() if k != "model"}
    row = dict.fromkeys(COLUMNS) | {"base": point.base, "model": spec.name, "base_scene": json.dumps(base_scene, sort_keys=True),
           "ladder": ladder.name, "knob": ladder.knob,
           "value": value, "settings": json.dumps(ladder.settings(value), sort_keys=True),
           "tunable": ladder.tunable, "temperature": point.temperature,
           "impact_velocity": point.impact_velocity, "samples": len(runs), "finished": len(finished),
           "status": stopped[0] if stopped else "ok", "reference": json.dumps(ladder.reference, sort_keys=True)}
    if finished:
        row |= {"wall_seconds": _mean([r.wall_seconds for r in finished]),
                "steps": _mean([r.steps for r in finished]),
                "energy_excursion": max(max(abs(r.energy_drift_max), abs(r.energy_drift)) for r in finished)}
        count, unit = spec.work(finished[0])
        row |= {"work": row["steps"] * count, "work_unit": unit}
    good_reference = all(not isinstance(r, str) for r in reference_runs)
    if stopped or not good_reference:
        if not good_reference:
            row["status"] = "reference_failed"
        return row
    cors = [r.cor for r in runs]
    reference_cors = [r.cor for r in reference_runs]
    row["cor"] = _mean(cors)
    row["cor_reference"] = _mean(reference_cors)
    row["cor_error"] = abs(row["cor"] - row["cor_reference"])
    if len(runs) > 1:
        import statistics

        differences = [a - b for a, b in zip(cors, reference_cors)]
        row["cor_error_se"] = statistics.stdev(differences) / math.sqrt(len(runs))
        row["cor_std"] = statistics.stdev(cors)
    for measure in ("contact_time", "max_force"):
        mine = _mean([getattr(r, measure) for r in runs])
        theirs = _mean([getattr(r, measure) for r in reference_runs])
        row[ERROR_COLUMNS[measure]] = abs(mine / theirs - 1)
    return row


def run_point(point, progress=lambda text: None):
    """Every row of one calibration point, as dicts with COLUMNS."""
    rows = []
    references = {}
    for ladder in point.ladders:
        key = json.dumps(ladder.reference, sort_keys=True)
        if key not in references:
            references[key] = _ensemble(point, ladder.reference, progress)
        for value in ladder.values:
            runs = _ensemble(point, ladder.settings(value), progress)
            rows.append(_row(point, ladder, value, runs, references[key]))
    return rows


def write_point(point, path, progress):
    started = time.perf_counter()
    rows = run_point(point, progress)
    data = {"schema": "diskimpact.calibration-point/1", "point": json.loads(point.to_json()), "rows": rows,
            "wall_seconds": time.perf_counter() - started, "versions": software_versions(), "commit": git_commit()}
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(path.name + ".partial")
    temporary.write_text(json.dumps(data, indent=1, sort_keys=True, allow_nan=False) + "\n")
    temporary.replace(path)


def write_table(point_files, out):
    """Merge point files into one CSV (sorted), with a JSON beside it saying what made it."""
    rows, meta = [], []
    for name in point_files:
        data = json.loads(Path(name).read_text())
        rows += data["rows"]
        meta.append({"point": data["point"]["base"] + f" T={data['point']['temperature']} "
                     f"v={data['point']['impact_velocity']}", "wall_seconds": data["wall_seconds"],
                     "commit": data["commit"], "versions": data["versions"]})
    rows.sort(key=lambda r: (r["base"], r["ladder"], r["temperature"], r["impact_velocity"], r["value"]))
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        writer.writeheader()
        for row in rows:
            writer.writerow({key: _cell(row.get(key)) for key in COLUMNS})
    out.with_suffix(".json").write_text(json.dumps({"points": meta, "rows": len(rows)}, indent=1) + "\n")


def _cell(value):
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)
    return value


class CalibrationTableError(ValueError):
    """A calibration table that cannot be used; the message names the file, the line and the column."""


# What read_table asks of each column: numbers (finite; None where empty, unless required),
# lower bounds, the texts a column may hold, the columns holding a JSON object.
NUMBER_COLUMNS = ("value", "temperature", "impact_velocity", "samples", "finished", "cor", "cor_reference",
                  "cor_error", "cor_error_se", "cor_std", "contact_time_error", "max_force_error",
                  "energy_excursion", "wall_seconds", "work", "steps")
REQUIRED_COLUMNS = ("base", "model", "ladder", "knob", "value", "settings", "tunable", "temperature",
                    "impact_velocity", "samples", "finished", "status", "reference", "base_scene")
LOWER_BOUNDS = {"temperature": 0, "samples": 1, "finished": 0, "cor_error": 0, "cor_error_se": 0, "cor_std": 0,
                "contact_time_error": 0, "max_force_error": 0, "energy_excursion": 0, "wall_seconds": 0,
                "work": 0, "steps": 0}
POSITIVE_COLUMNS = ("impact_velocity",)
INTEGER_COLUMNS = ("samples", "finished")
JSON_COLUMNS = ("settings", "reference", "base_scene")
_NUMBER_COLUMNS, _JSON_COLUMNS = frozenset(NUMBER_COLUMNS), frozenset(JSON_COLUMNS)  # asked of every cell
STATUSES = ("ok", "unstable", "not_over", "reference_failed")
TUNABLE = {"True": True, "False": False}


def read_table(path, sha256=None):
    """Rows of a calibration CSV with numbers as numbers (missing: None), every cell checked
    (read_table_and_sha256); with sha256 (the digest a record names, calibration_sha256), also
    CalibrationTableError unless the file is that table."""
    rows, digest = read_table_and_sha256(path)
    if sha256 is not None and digest != sha256:
        raise CalibrationTableError(f"{path}: sha256 {digest[:12]}..., the record names {str(sha256)[:12]}...: "
                                    "not the table its settings were chosen from")
    return rows


def read_table_and_sha256(path):
    """(rows, the file's sha256 in hex) of a calibration CSV; CalibrationTableError, one line naming
    the file, the line and the column, unless it is one: UTF-8 text, every column of COLUMNS, a
    cell per column in each row, numbers finite and within LOWER_BOUNDS (integers where counted),
    tunable True or False, a known status, settings, reference and base_scene JSON objects, the
    ladder's value its settings' own, and at least one row. A table read before (the same sha256)
    is read back from its rows kept as JSON (diskimpact.text_cache), about three times faster."""
    path = Path(path)
    try:
        data = path.read_bytes()
        text = data.decode("utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise CalibrationTableError(f"{path}: not a readable calibration table "
                                    f"({getattr(error, 'strerror', None) or error})") from None
    digest = hashlib.sha256(data).hexdigest()
    rows = cached_text("calibration-rows", [digest], lambda: json.dumps(_checked_rows(path, text)), __file__)
    return json.loads(rows), digest


def _checked_rows(path, text):
    """The rows of the table `text` (read from `path`), each checked (read_table_and_sha256)."""
    reader = csv.DictReader(io.StringIO(text, newline=""))
    try:
        missing = [column for column in COLUMNS if column not in (reader.fieldnames or ())]
        if missing:
            raise CalibrationTableError(f"{path}: line 1: no column {missing[0]}"
                                        + (f" (and {len(missing) - 1} more)" if len(missing) > 1 else ""))
        objects = {}  # the JSON cells' texts, parsed once each: a table repeats a few hundred of them
        rows = [_checked_row(path, reader.line_num, raw, objects) for raw in reader]
    except csv.Error as error:
        raise CalibrationTableError(f"{path}: line {reader.line_num}: not CSV ({error})") from None
    if not rows:
        raise CalibrationTableError(f"{path}: no rows")
    return rows


def _checked_row(path, line, raw, objects):
    """The row `raw` of the table with its cells as values; CalibrationTableError naming the cell.
    objects: {text: its _json_object} of the JSON cells read so far (each row gets its own copy)."""
    def bad(column, what):
        return CalibrationTableError(f"{path}: line {line}, {column}: {what}")

    if None in raw or None in raw.values():
        raise bad("cells", "not one cell per column")
    row = {}
    for key, text in raw.items():
        if key in _NUMBER_COLUMNS:
            row[key] = None if text == "" else _number(text)
        elif key == "tunable":
            row[key] = TUNABLE.get(text)
        elif key in _JSON_COLUMNS:
            if text not in objects:
                objects[text] = _json_object(text)
            if objects[text] is None:
                raise bad(key, f"{text[:30]!r} is not a JSON object of numbers, texts, true/false and null")
            row[key] = dict(objects[text])  # flat (values are scalars): a copy is the row's own
        else:
            row[key] = text
    for column in REQUIRED_COLUMNS:
        if row[column] is None or row[column] == "":
            raise bad(column, f"{raw[column][:20]!r} where a value is needed")
    for column in NUMBER_COLUMNS:
        value = row[column]
        if column != "value" and value is not None and not _is_real(value):
            raise bad(column, f"{raw[column][:20]!r} is not a finite number")
        if column in INTEGER_COLUMNS and not isinstance(value, int):
            raise bad(column, f"{raw[column][:20]!r} is not a whole number")
        if column in LOWER_BOUNDS and value is not None and value < LOWER_BOUNDS[column]:
            raise bad(column, f"{value!r} is below {LOWER_BOUNDS[column]:g}")
        if column in POSITIVE_COLUMNS and not value > 0:
            raise bad(column, f"{value!r} is not above 0")
    if row["finished"] > row["samples"]:
        raise bad("finished", f"{row['finished']} of {row['samples']} samples")
    if row["status"] not in STATUSES:
        raise bad("status", f"{raw['status'][:20]!r} is none of {', '.join(STATUSES)}")
    if row["settings"].get(row["knob"]) != row["value"]:
        raise bad("value", f"{raw['value'][:20]!r} is not the {row['knob'][:20]} of its settings")
    return row


def _number(text):
    """int, else float, else the text itself (int never reads a '.' or an exponent: not tried then)."""
    kinds = (float,) if "." in text or "e" in text or "E" in text else (int, float)
    for kind in kinds:
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def _is_real(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _json_object(text):
    """The JSON object (of finite numbers, texts, true/false and null) in `text`, or None."""
    try:
        value = json.loads(text, parse_constant=lambda name: math.nan)
    except (ValueError, RecursionError):
        return None
    if not isinstance(value, dict) or not all(item is None or isinstance(item, (str, bool)) or _is_real(item)
                                              for item in value.values()):
        return None
    return value


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m diskimpact.calibration", description=__doc__.split("\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    point = commands.add_parser("point", help="run one calibration point (JSON as the workflow writes it)")
    point.add_argument("spec")
    point.add_argument("--out", required=True)
    table = commands.add_parser("table", help="merge point files into the calibration CSV")
    table.add_argument("points", nargs="+")
    table.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    if args.command == "point":
        write_point(Point.from_json(args.spec), args.out, lambda text: print(text, file=sys.stderr, flush=True))
    else:
        write_table(args.points, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
