"""Record v2: one builder for every model, units on every parameter, checked when read."""

import json
import math

import numpy as np
import pytest

from diskimpact import models
from diskimpact.errors import InstabilityError
from diskimpact.runner import run_impact
from diskimpact.record import SERIES_KEYS, Configuration, ImpactResult, RecordError, load_record
from diskimpact.scene import Scene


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
    assert set(record.details) <= set(record.specific["B"]["units"])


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
