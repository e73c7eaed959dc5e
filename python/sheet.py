"""The scene sheet: config.yaml's studies as one table, a row per impact or per sample group.

Each study lists model entries ({model: NAME, field or knob: value, ...}); a list value runs
each of its values. A row knows its study, its name (the record's path under runs/<study>/),
the scene fields it sets, the seeds of a sample group (None for a single impact) and the tags
its records carry, so that the analysis selects runs by tag and never by a magic value.
Every row's scene is built (and so checked against the model registry) when the sheet is.
"""

from dataclasses import dataclass, field
import itertools
import json
import math
from pathlib import Path
import shlex

from . import models
from .job import make_job
from .paths import path_number
from .scene import Scene, SceneError

# Scene fields a config entry may set beside the model's knobs; the config's `velocity` is the
# scene's impact_velocity (the one place the two names meet).
CONFIG_FIELDS = ("velocity", "angle", "temperature", "seed", "dt", "wall_decay")
SCENE_NAMES = {"velocity": "impact_velocity"}


@dataclass(frozen=True)
class Row:
    """One impact (seeds None) or one group of samples that differ only in their seed."""

    study: str
    name: str
    fields: dict
    tags: dict
    seeds: tuple | None = None
    tolerance: str | None = None   # what --tolerance gets ("cor=0.001"), None: the fields' settings
    trajectory: int | None = None  # steps between the frames of its dump (--trajectory), None: none

    @property
    def model(self):
        return self.fields["model"]

    def scene(self, seed=None):
        """The Scene this row runs (for a group: the sample with `seed`)."""
        values = {SCENE_NAMES.get(k, k): v for k, v in self.fields.items()}
        if seed is not None:
            values["seed"] = seed
        return Scene(**values)

    def job(self, calibration=None):
        """What this row's job runs, as the JSON object `diskimpact impact|sweep --scene FILE` reads:
        the scene (Scene.to_dict, for a group its first sample) with the settings --tolerance chose
        from `calibration` (the table), what it chose (None: the fields' own settings), the tags,
        the seeds of a group, the steps between trajectory frames (None: no trajectory)."""
        scene = self.scene(self.seeds[0] if self.seeds else None)
        choice = None
        if self.tolerance is not None:
            from . import tolerance

            explicit = set(self.fields) - {"model", "velocity", "temperature", "seed"}
            scene, chosen = tolerance.apply(scene, self.tolerance, explicit, calibration or tolerance.DEFAULT_TABLE,
                                            warn=False, samples=len(self.seeds) if self.seeds else 1)
            choice = chosen.to_dict()
        return make_job(scene, choice, self.tags, self.seeds, self.trajectory)

@dataclass
class Sheet:
    rows: list = field(default_factory=list)
    calibration: object = None   # the table --tolerance reads; checked when it exists
    jobs: dict = field(default_factory=dict, repr=False)   # (study, name) -> Row.job, made once

    def add(self, row):
        for other in self.rows:
            if (other.study, other.name) == (row.study, row.name):
                raise SceneError(f"config: two scenes of study {row.study} share the path {row.name} "
                                 f"({other.fields} and {row.fields}); make their numbers differ in "
                                 "the first 15 digits")
        self._check(row)
        self.rows.append(row)

    def _check(self, row):
        try:
            for seed in row.seeds or (None,):
                row.scene(seed)
            allowed = set(CONFIG_FIELDS) | {"model"} | {k.name for k in models.get(row.model).knobs}
            unknown = sorted(set(row.fields) - allowed)
            if unknown:
                raise SceneError(f"{unknown[0]!r} is a scene field the workflow does not set "
                                 f"(it sets {', '.join(CONFIG_FIELDS)} and the model's knobs)")
            if row.tolerance is None or (self.calibration is not None and Path(self.calibration).exists()):
                self.jobs[(row.study, row.name)] = row.job(self.calibration)
        except SceneError as error:
            raise SceneError(f"config, study {row.study}, entry {row.fields}: {error}") from None

    def job_json(self, study, name):
        """The job of row (study, name) as one line of JSON: what the workflow pipes to
        `diskimpact impact|sweep --scene -`. Its settings are chosen once, here."""
        key = (study, name)
        if key not in self.jobs:
            row = self.get(study, name)
            try:
                self.jobs[key] = row.job(self.calibration)
            except SceneError as error:
                raise SceneError(f"config, study {study}, entry {row.fields}: {error}") from None
        return json.dumps(self.jobs[key], sort_keys=True)

    def get(self, study, name):
        for row in self.rows:
            if row.study == study and row.name == name:
                return row
        raise KeyError(f"no scene {name} in study {study}")

    def curve(self, row):
        """The curve label the analysis will give this row's records ('A R20', 'B 437')."""
        scene = row.scene(row.seeds[0] if row.seeds else None)
        return scene.spec.curve_label(scene.to_dict())

    def require_distinct_curves(self, study):
        """Refuse two rows of `study` that the analysis could not tell apart."""
        seen = {}
        for row in self.select(study):
            key = (self.curve(row), row.fields["velocity"], row.fields.get("temperature", 0))
            if key in seen:
                raise SceneError(f"config, study {study}: entries {seen[key].fields} and {row.fields} give "
                                 f"the same curve {key[0]!r}; make them differ in a knob, dt or wall_decay")
            seen[key] = row

    def select(self, study, groups=None, **tags):
        """Rows of `study` whose tags include `tags`; groups True/False keeps only groups/impacts."""
        return [row for row in self.rows if row.study == study
                and (groups is None or (row.seeds is not None) == groups)
                and all(row.tags.get(k) == v for k, v in tags.items())]


def row_name(fields, seeds=None):
    """A path stem from a row's settings, in key order whatever the order in the config:
    A_dt0.0064_radius40_T0_v0.1_s1 (groups: no seed)."""
    parts = [fields["model"]]
    parts += [f"{k}{path_number(v)}" for k, v in sorted(fields.items()) if k not in ("model", "velocity", "temperature", "seed")]
    parts += [f"T{path_number(fields.get('temperature', 0))}", f"v{path_number(fields['velocity'])}"]
    if seeds is None:
        parts.append(f"s{fields.get('seed', 1)}")
    return "_".join(parts)


def seed_parts(seeds, per_job=None):
    """The jobs that run a sample group's seeds: runs of consecutive seeds of at most `per_job`,
    as even as their count allows (10 seeds by 4: 4, 3, 3); None: one job for all."""
    seeds = tuple(seeds)
    if per_job is None or per_job >= len(seeds):
        return [seeds]
    if per_job < 1:
        raise SceneError(f"config: samples_per_job must be at least 1, got {per_job}")
    jobs = -(-len(seeds) // per_job)
    size, extra = divmod(len(seeds), jobs)
    parts, start = [], 0
    for number in range(jobs):
        end = start + size + (number < extra)
        parts.append(seeds[start:end])
        start = end
    return parts


def expand(entry):
    """One entry -> a dict per combination of its list values (in the entry's order)."""
    plain = {k: v for k, v in entry.items() if k not in ("vary", "thermal", "tolerance", "temperatures")}
    keys = list(plain)
    choices = [v if isinstance(v, list) else [v] for v in plain.values()]
    return [dict(zip(keys, combo)) for combo in itertools.product(*choices)]


def static_name(fields):
    """The file name of a smooth_static run: A_R40_random3 (lattice random, network_seed 3),
    L_R80_circle (rim_gap circle)."""
    name = f"{fields['model']}_R{fields['radius']}"
    if fields.get("lattice", "triangular") == "random":
        name += f"_random{fields.get('network_seed', 1)}"
    if fields.get("rim_gap", "sites") == "circle":
        name += "_circle"
    return name


def press_flags(fields):
    """`diskimpact press` flags of one smooth_static run's fields (model, radius, knobs), each
    word quoted for the shell."""
    return " ".join(f"--{key.replace('_', '-')} {shlex.quote(str(value))}" for key, value in fields.items())


def tolerance_text(value):
    """A config tolerance (a number: the COR's error, or {measure: error}) as --tolerance reads it."""
    if value is None:
        return None
    if isinstance(value, dict):
        (measure, error), = value.items()
        return f"{measure}={error!r}"
    return f"cor={value!r}"


def _tolerance(section, entry):
    """An entry's own `tolerance` (null: none) or else its study's."""
    return tolerance_text(entry["tolerance"] if "tolerance" in entry else section.get("tolerance"))


def _impact(sheet, study, fields, tags, tolerance=None):
    sheet.add(Row(study, row_name(fields), fields, {"study": study, **tags}, tolerance=tolerance))


# Studies beyond the paper: optional in a profile, built by the workflow's `extended` target only.
EXTENDED_STUDIES = ("random_network", "oblique")


def build_sheet(profile, calibration=None):
    """The Sheet of one profile of config.yaml; calibration: the table --tolerance reads
    (each row with a tolerance is checked against it, when it exists)."""
    sheet = Sheet(calibration=calibration)
    simple = (("cor_vs_velocity", "models"), ("force_vs_compression", "models"), ("contact_time", "models"),
              ("random_network", "models"))
    for study, key in simple:
        if study not in profile and study in EXTENDED_STUDIES:
            continue
        section = profile[study]
        for entry in section[key]:
            _sweep_keys_only(study, entry)
            for fields in expand(entry):
                for v in section["velocities"]:
                    _impact(sheet, study, fields | {"velocity": v}, {}, _tolerance(section, entry))
        sheet.require_distinct_curves(study)
    _temperature_sweep(sheet, profile["temperature_sweep"])
    _a_vs_b(sheet, profile["a_vs_b"])
    _trajectories(sheet, profile.get("trajectories"))
    _oblique(sheet, profile.get("oblique"))
    return sheet


def _oblique(sheet, study):
    """Beyond the paper (figure 12): every entry at each tan(psi) of the study (or of the entry's own
    `tan_angles`), in two series (tag speed):
    - `total`, at the speed |v| = `velocity` (Kuninaka and Hayakawa's convention), each oblique
      impact (role oblique) beside the head-on one at its normal speed |v| cos(psi) (role
      reference): the COR falls with the normal speed, so the excess over that head-on COR is what
      an oblique impact adds;
    - `normal`, with the study's `normal_velocity` (an entry's `normal_velocity: null` skips it):
      |v| = v_n / cos(psi), every impact at the same normal speed, its own tan 0 run the reference.
    Tags: role, tan_angle, speed."""
    if study is None:
        return
    for entry in study["models"]:
        _sweep_keys_only("oblique", entry)
        entry = dict(entry)
        tangents = entry.pop("tan_angles", study["tan_angles"])
        normal = entry.pop("normal_velocity", study.get("normal_velocity"))
        tolerance = _tolerance(study, entry)
        for fields in expand(entry):
            for tangent in tangents:
                angle = math.degrees(math.atan(tangent))
                cosine = math.cos(math.radians(angle))
                tags = {"role": "oblique", "tan_angle": tangent}
                _impact(sheet, "oblique", fields | {"velocity": study["velocity"], "angle": angle},
                        tags | {"speed": "total"}, tolerance)
                if tangent > 0:
                    _impact(sheet, "oblique", fields | {"velocity": study["velocity"] * cosine},
                            tags | {"role": "reference", "speed": "total"}, tolerance)
                if normal is not None:
                    _impact(sheet, "oblique", fields | {"velocity": normal / cosine, "angle": angle},
                            tags | {"speed": "normal"}, tolerance)


def _trajectories(sheet, study):
    """One impact per scene, each writing a trajectory every `every` steps, the study's or the
    scene's own (none without the study)."""
    if study is None:
        return
    from .trajectory import check_every

    for entry in study["scenes"]:
        _sweep_keys_only("trajectories", entry)
        entry = dict(entry)
        every = entry.pop("every", study["every"])   # a scene's own interval, else the study's
        for fields in expand(entry):
            row = Row("trajectories", row_name(fields), fields, {"study": "trajectories"},
                      tolerance=_tolerance(study, entry), trajectory=every)
            try:
                check_every(row.trajectory, row.scene().sample_every)
            except SceneError as error:
                raise SceneError(f"config, study trajectories: {error}".replace("--trajectory", "every")) from None
            sheet.add(row)


def _once_each(study, keys, what):
    """Refuse a repeated key: the analysis of `study` tells its entries apart by `what`."""
    repeated = sorted({k for k in keys if keys.count(k) > 1}, key=str)
    if repeated:
        raise SceneError(f"config, study {study}: one entry per {what}, but {repeated[0]} comes twice")


def _sweep_keys_only(study, entry):
    """Refuse the temperature sweep's own entry keys in another study, where they would be ignored."""
    for key in ("thermal", "temperatures"):
        if key in entry:
            raise SceneError(f"config, study {study}: `{key}` belongs to temperature_sweep entries only")


def _temperature_sweep(sheet, sweep):
    _once_each("temperature_sweep", [e["model"] for e in sweep["models"]], "model")
    seeds = tuple(range(1, sweep["samples"] + 1))
    velocities = sorted(set(sweep["velocities"]) | set(sweep["low_velocities"]))
    for entry in sweep["models"]:
        tolerance = _tolerance(sweep, entry)
        thermal = dict(entry.get("thermal", {}))
        thermal_tolerance = tolerance_text(thermal.pop("tolerance")) if "tolerance" in thermal else tolerance
        for fields in expand(entry):
            for v in velocities:
                _impact(sheet, "temperature_sweep", fields | {"velocity": v}, {"role": "reference"}, tolerance)
                for t in entry.get("temperatures", sweep["temperatures"]):
                    group = fields | thermal | {"temperature": t, "velocity": v}
                    sheet.add(Row("temperature_sweep", row_name(group, seeds), group,
                                  {"study": "temperature_sweep", "role": "sample"}, seeds, thermal_tolerance))
    example = dict(sweep["deformed_example"])
    tolerance = _tolerance(sweep, example)
    example.pop("tolerance", None)
    _impact(sheet, "deformed_example", example, {}, tolerance)


def _a_vs_b(sheet, study):
    _once_each("a_vs_b", [(e["model"], next(iter(e.get("vary") or {"none": 0}))) for e in study["series"]],
               "(model, varied knob)")
    for number, entry in enumerate(study["series"], 1):
        _sweep_keys_only("a_vs_b", entry)
        vary = entry.get("vary") or {"none": [None]}
        (knob, values), = vary.items()
        for fields in expand(entry):
            for value in values:
                changed = fields if knob == "none" else fields | {knob: value}
                for v in study["velocities"]:
                    _impact(sheet, "a_vs_b", changed | {"velocity": v},
                            {"series": number, "knob": knob, "value": "" if value is None else value},
                            _tolerance(study, entry))
