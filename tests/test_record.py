"""Record v2: one builder for every model, units on every parameter, checked when read (its
structure against schemas/record.schema.json first)."""

import importlib.resources
import json
import math
import re
from pathlib import Path

import jsonschema
from jsonschema.exceptions import best_match
import numpy as np
import pytest

from diskimpact import models
from diskimpact.errors import InstabilityError
from diskimpact.runner import run_impact
from diskimpact.record import (REQUIRED_KEYS, SCHEMA, SERIES_KEYS, Configuration, ImpactRecord, ImpactResult,
                               RecordError, load_record)
from diskimpact.scene import Scene

COMMITTED_RUNS = Path(__file__).resolve().parents[1] / "results" / "runs"


class Broken(models.Model):
    """Returns whatever result the test put in `value`."""

    name = "BROKEN"
    label = "broken"
    role = "broken"
    default_dt = 1.0
    default_wall_decay = 1.0
    value = math.nan

    def run(self, scene, verbose=False):
        series = {key: np.zeros(3) for key in SERIES_KEYS}
        return ImpactResult(cor=self.value, contact_time=1.0, max_compression=0.1, max_force=0.1,
                            energy_drift=0.0, energy_drift_max=scene.energy_drift_bound * 2 if self.value == 2 else 0.0,
                            steps=1, series=series, configuration=Configuration(np.zeros((1, 2)), np.zeros((1, 2))))


@pytest.fixture
def broken():
    model = models.register(Broken())
    yield model
    models.unregister(model.name)


@pytest.mark.parametrize("value", [math.nan, math.inf, 2])
def test_builder_never_records_an_unstable_run(broken, value, tmp_path):
    broken.value = value
    with pytest.raises(InstabilityError):
        run_impact(Scene(model="BROKEN", impact_velocity=0.1), out=tmp_path / "r.json")
    assert list(tmp_path.iterdir()) == []


@pytest.fixture(scope="module")
def model_b_record(tmp_path_factory):
    path = tmp_path_factory.mktemp("record") / "b.json"
    run_impact(Scene(model="B", impact_velocity=0.1, modes=40), out=path, tags={"study": "test"})
    return path


def test_every_parameter_has_a_unit(model_b_record):
    record = load_record(model_b_record)
    assert set(record.params) - {"model"} <= set(record.param_units)
    assert record.param_units["dt"] == "R / c" and record.param_units["wall_decay"] == "1 / R"
    assert set(record.results) <= set(record.specific["B"]["units"])


def test_series_keys_are_the_same_for_every_model(model_b_record, tmp_path):
    a = run_impact(Scene(model="A", impact_velocity=0.1, radius=4), out=tmp_path / "a.json")
    b = load_record(model_b_record)
    keys = [set(np.load(p.parent / r.outputs["series"]).files) for p, r in
            ((tmp_path / "a.json", a), (model_b_record, b))]
    assert keys[0] == keys[1]


@pytest.mark.parametrize("change, message", [
    (lambda d: d.update(cor=99.0), "coefficient of restitution"),
    (lambda d: d.update(cor=None), "cor must be a finite number"),
    (lambda d: d.update(cor="0.9"), "cor must be a finite number"),
    (lambda d: d.update(model="C"), "model must be one of"),
    (lambda d: d.update(schema="diskimpact.impact/1"), "older than this diskimpact"),
    (lambda d: d.pop("tags"), "missing tags"),
])
def test_reader_refuses_a_bad_record_and_names_the_file(model_b_record, tmp_path, change, message):
    data = json.loads(model_b_record.read_text())
    change(data)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(data))
    with pytest.raises(RecordError, match=message) as error:
        load_record(bad)
    assert str(bad) in str(error.value)


@pytest.mark.parametrize("text", ["", "{", "[1, 2]"])
def test_reader_refuses_a_truncated_record(tmp_path, text):
    bad = tmp_path / "cut.json"
    bad.write_text(text)
    with pytest.raises(RecordError, match="cut.json"):
        load_record(bad)


def test_record_params_build_the_scene_again(model_b_record):
    record = load_record(model_b_record)
    assert Scene(**record.params).to_dict() == record.params
    assert record.derived["wall_strength"] == pytest.approx(0.5 * record.params["wall_decay"])
    assert record.tags == {"study": "test"}


@pytest.mark.parametrize("field, value", [("cor", -0.5), ("cor", 12.0), ("steps", 0)])
def test_builder_refuses_what_the_reader_would_refuse(broken, field, value, tmp_path):
    broken.value = 0.9
    original = Broken.run

    def run(self, scene, verbose=False):
        result = original(self, scene, verbose)
        setattr(result, field, value)
        return result

    broken.run = run.__get__(broken)
    with pytest.raises(InstabilityError):
        run_impact(Scene(model="BROKEN", impact_velocity=0.1), out=tmp_path / "r.json")
    assert list(tmp_path.iterdir()) == []


def test_builder_refuses_a_non_finite_series_and_a_final_drift(broken, tmp_path):
    broken.value = 0.9
    original = Broken.run

    def nan_series(self, scene, verbose=False):
        result = original(self, scene, verbose)
        result.series["force"][1] = math.nan
        return result

    broken.run = nan_series.__get__(broken)
    with pytest.raises(InstabilityError, match="series"):
        run_impact(Scene(model="BROKEN", impact_velocity=0.1))

    def drifted(self, scene, verbose=False):
        result = original(self, scene, verbose)
        result.energy_drift = 1.0
        return result

    broken.run = drifted.__get__(broken)
    with pytest.raises(InstabilityError, match="drift"):
        run_impact(Scene(model="BROKEN", impact_velocity=0.1))


def test_builder_takes_numpy_numbers(broken):
    broken.value = np.float32(0.9)
    assert run_impact(Scene(model="BROKEN", impact_velocity=0.1)).cor == pytest.approx(0.9)


@pytest.mark.parametrize("change, message", [
    (lambda d: d.update(specific={"B": {}}), "settings, results and units"),
    (lambda d: d["params"].pop("impact_velocity"), "not a valid scene"),
    (lambda d: d["params"].update(radius=20), "not a valid scene"),
    (lambda d: d.update(steps=True), "steps"),
])
def test_reader_checks_the_parts_a_table_needs(model_b_record, tmp_path, change, message):
    data = json.loads(model_b_record.read_text())
    change(data)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(data))
    with pytest.raises(RecordError, match=message):
        load_record(bad)


# ---- the JSON Schema -----------------------------------------------------------------------------

def _record_schema():
    """schemas/record.schema.json as the installed package finds it."""
    return json.loads(importlib.resources.files("diskimpact.schemas").joinpath("record.schema.json").read_text())


def _write_changed(source, tmp_path, keys, value=None, delete=False):
    """A copy of the record at `source` with the value at `keys` (a key path) deleted or replaced."""
    data = json.loads(source.read_text())
    *parents, last = keys
    holder = data
    for key in parents:
        holder = holder[key]
    if delete:
        del holder[last]
    else:
        holder[last] = value
    path = tmp_path / "changed.json"
    path.write_text(json.dumps(data))
    return path


def test_record_schema_is_a_draft_2020_12_schema_of_every_record_field():
    schema = _record_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert schema["properties"]["schema"] == {"const": SCHEMA}
    assert set(schema["properties"]) == set(ImpactRecord.__dataclass_fields__)
    assert set(schema["required"]) == set(REQUIRED_KEYS) | {"schema"}


def test_every_committed_record_matches_the_schema():
    validator = jsonschema.Draft202012Validator(_record_schema())
    paths = sorted(COMMITTED_RUNS.glob("**/*.json"))
    assert paths, f"no records under {COMMITTED_RUNS}"
    records = {path: json.loads(path.read_text()) for path in paths}
    wrong = [f"{path.relative_to(COMMITTED_RUNS)}: {best_match(validator.iter_errors(data)).message}"
             for path, data in records.items() if not validator.is_valid(data)]
    assert not wrong, wrong[:5]


def test_the_record_the_builder_writes_matches_the_schema(model_b_record):
    jsonschema.validate(json.loads(model_b_record.read_text()), _record_schema(), jsonschema.Draft202012Validator)


@pytest.mark.parametrize("key", REQUIRED_KEYS)
def test_reader_refuses_a_record_missing_a_key_and_names_it(model_b_record, tmp_path, key):
    bad = _write_changed(model_b_record, tmp_path, [key], delete=True)
    with pytest.raises(RecordError, match=f"^{re.escape(str(bad))}: not an impact record, missing {key}$"):
        load_record(bad)


@pytest.mark.parametrize("keys, message", [
    (["params", "model"], "params lacks model"),
    (["derived", "wall_strength"], "derived lacks wall_strength"),
    (["specific", "B", "units"], "specific.B lacks units"),
    (["versions", "numpy"], "versions lacks numpy"),
    (["outputs", "series"], "outputs lacks series"),
])
def test_reader_refuses_a_part_missing_a_key_and_names_it(model_b_record, tmp_path, keys, message):
    bad = _write_changed(model_b_record, tmp_path, keys, delete=True)
    with pytest.raises(RecordError, match=f"^{re.escape(str(bad))}: {message}$"):
        load_record(bad)


@pytest.mark.parametrize("keys, value, message", [
    (["cor"], "0.9", "cor must be a finite number, got '0.9'"),
    (["steps"], "10", "steps must be a positive integer, got '10'"),
    (["wall_seconds"], [1.0], r"wall_seconds must be a number, got \[1.0\]"),
    (["params"], [], r"params must be an object, got \[\]"),
    (["params", "radius"], {"R": 20}, "params.radius must be a JSON scalar, got {'R': 20}"),
    (["tags", "study"], ["a"], r"tags.study must be a JSON scalar, got \['a'\]"),
    (["specific", "B", "settings"], 5, "specific.B.settings must be an object, got 5"),
    (["versions", "numpy"], 2, "versions.numpy must be a string, got 2"),
    (["commit"], 5, "commit must be a string or null, got 5"),
    (["tolerance"], "cor", "tolerance must be an object or null, got 'cor'"),
])
def test_reader_refuses_a_value_of_the_wrong_kind_and_names_its_key(model_b_record, tmp_path, keys, value, message):
    bad = _write_changed(model_b_record, tmp_path, keys, value)
    with pytest.raises(RecordError, match=f"^{re.escape(str(bad))}: {message}$"):
        load_record(bad)


def test_the_commit_is_head_and_dirty_only_for_changed_sources(tmp_path, monkeypatch):
    import subprocess

    from diskimpact import paths
    from diskimpact.record import git_commit

    def git(*args):
        return subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args], cwd=tmp_path,
                              check=True, capture_output=True, text=True).stdout.strip()

    monkeypatch.setattr(paths, "checkout_root", lambda: tmp_path)
    commit = git_commit.__wrapped__  # not the answer cached for this process
    git("init", "--quiet")
    (tmp_path / "python").mkdir()
    (tmp_path / "python" / "a.py").write_text("one")
    (tmp_path / "notes.txt").write_text("one")
    assert commit() is None  # no commit yet
    git("add", ".")
    git("commit", "--quiet", "-m", "first")
    head = git("rev-parse", "HEAD")
    assert commit() == head
    (tmp_path / "notes.txt").write_text("two")  # not a source path
    (tmp_path / "python" / "new.py").write_text("untracked")
    assert commit() == head
    (tmp_path / "python" / "a.py").write_text("two")
    assert commit() == head + "-dirty"
