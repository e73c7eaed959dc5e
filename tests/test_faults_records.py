"""A record is checked field by field when read, and the analysis refuses a bad one with one
line naming the file.

The property test throws corrupted records (field deletions, type swaps, NaN, infinities,
huge numbers, truncated and garbled JSON) at load_record: each either raises RecordError
naming the file in one line, or is a valid record the table reads. It tries 200 corrupted
records (derandomized: the same 200 each run; -s prints the counts). Last counted: 175
refused (78 of 103 field edits, 49 garbled, 48 truncated), 25 edits still valid records (a
model's own free-form settings deleted or retyped, a null commit: what a record may hold).
"""

import collections
import copy
import json
import math
import subprocess
import sys

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
import pytest

from diskimpact.analysis.base import UnreadableRecord
from diskimpact.analysis.tables import RecordTable
from diskimpact.runner import run_impact
from diskimpact.record import RecordError, load_record
from diskimpact.scene import Scene

PROPERTY = settings(max_examples=200, deadline=None, database=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])


@pytest.fixture(scope="module")
def good_record(tmp_path_factory):
    path = tmp_path_factory.mktemp("good") / "b.json"
    run_impact(Scene(model="B", impact_velocity=0.1, modes=10), out=path, tags={"study": "test"})
    return path


@pytest.fixture
def good_data(good_record):
    return json.loads(good_record.read_text())


def _write(path, data):
    path.write_text(json.dumps(data))  # allow_nan: a corrupted record may hold NaN
    return path


CORRUPTIONS = {
    "cor 99": lambda d: d.update(cor=99.0),
    "cor NaN": lambda d: d.update(cor=math.nan),
    "cor null": lambda d: d.update(cor=None),
    "cor a string": lambda d: d.update(cor="0.9"),
    "cor negative": lambda d: d.update(cor=-0.1),
    "model C": lambda d: d.update(model="C"),
    "model a list": lambda d: d.update(model=["B"]),
    "contact time zero": lambda d: d.update(contact_time=0.0),
    "compression beyond the radius": lambda d: d.update(max_compression=1.5),
    "force negative": lambda d: d.update(max_force=-1.0),
    "steps zero": lambda d: d.update(steps=0),
    "steps a float": lambda d: d.update(steps=10.0),
    "steps beyond max_steps": lambda d: d.update(steps=d["params"]["max_steps"] + 1),
    "drift beyond its bound": lambda d: d.update(energy_drift_max=0.5),
    "wall seconds negative": lambda d: d.update(wall_seconds=-1.0),
    "wall seconds infinite": lambda d: d.update(wall_seconds=math.inf),
    "another schema": lambda d: d.update(schema="diskimpact.impact/3"),
    "an unknown field": lambda d: d.update(colour="red"),
    "params not a scene": lambda d: d["params"].update(impact_velocity=2.0),
    "params of another model": lambda d: d["params"].update(model="A"),
    "params seed a float": lambda d: d["params"].update(seed=1.5),
    "wall strength not the scene's": lambda d: d["derived"].update(wall_strength=1.0),
    "a parameter without a unit": lambda d: d["param_units"].pop("dt"),
    "a unit changed": lambda d: d["param_units"].update(dt="s"),
    "a version gone": lambda d: d["versions"].pop("numpy"),
    "wall seconds of centuries": lambda d: d.update(wall_seconds=5e302),
    "a tag that is a list": lambda d: d["tags"].update(study=[1, 2]),
    "a version that is a number": lambda d: d["versions"].update(numpy=2),
    "units changed": lambda d: d["units"].update(cor="percent"),
    "an output outside the folder": lambda d: d["outputs"].update(series="../elsewhere.npz"),
    "tolerance a number": lambda d: d.update(tolerance=5),
    "tolerance without its bound": lambda d: d.update(tolerance={"measure": "cor", "settings": {}}),
    "model label swapped": lambda d: d.update(model_label="model A"),
    "commit a number": lambda d: d.update(commit=5),
    "a result that is NaN": lambda d: d["specific"]["B"]["results"].update(min_rim_gap=math.nan),
    "a result that is a list": lambda d: d["specific"]["B"]["results"].update(min_rim_gap=[0.1]),
    "a result without a unit": lambda d: d["specific"]["B"]["units"].pop("min_rim_gap"),
    "a setting the table reads gone": lambda d: d["specific"]["B"]["settings"].pop("mode_count"),
    "another model's part": lambda d: d["specific"].update(A=d["specific"]["B"]),
}


@pytest.mark.parametrize("corrupt", CORRUPTIONS.values(), ids=CORRUPTIONS.keys())
def test_reader_refuses_each_corrupted_field_and_names_the_file(good_data, tmp_path, corrupt):
    corrupt(good_data)
    bad = _write(tmp_path / "bad.json", good_data)
    with pytest.raises(RecordError) as error:
        load_record(bad)
    message = str(error.value)
    assert message.startswith(f"{bad}: ") and "\n" not in message


@pytest.mark.parametrize("text", ["", " ", "{", "nul", '{"schema": "diskimpact.impact/2"', "[" * 100_000],
                         ids=["empty", "blank", "an open brace", "a cut literal", "cut after a field",
                              "nested too deep"])
def test_reader_refuses_a_truncated_or_empty_record_naming_the_file(tmp_path, text):
    bad = tmp_path / "cut.json"
    bad.write_text(text)
    with pytest.raises(RecordError, match="cut.json: ") as error:
        load_record(bad)
    assert "\n" not in str(error.value)


def test_reader_refuses_a_cut_copy_of_a_good_record(good_record, tmp_path):
    text = good_record.read_text()
    for end in range(0, len(text) - 2, max(1, len(text) // 40)):
        bad = tmp_path / "cut.json"
        bad.write_text(text[:end])
        with pytest.raises(RecordError, match="cut.json: "):
            load_record(bad)


def test_reader_refuses_a_folder_and_a_binary_file(tmp_path):
    folder = tmp_path / "folder.json"
    folder.mkdir()
    binary = tmp_path / "binary.json"
    binary.write_bytes(b"\xff\xfe\x00\x01")
    for path in (folder, binary):
        with pytest.raises(RecordError, match=path.name):
            load_record(path)


def test_reader_takes_the_good_record(good_record):
    assert load_record(good_record).cor == json.loads(good_record.read_text())["cor"]


@pytest.mark.slow
def test_analysis_refuses_a_bad_record_with_one_line_naming_it(good_data, tmp_path):
    good_data["cor"] = 99.0
    bad = _write(tmp_path / "edited.json", good_data)
    for command in (["table", str(tmp_path / "t.csv"), str(bad)],
                    ["force-series", str(tmp_path / "f.csv"), str(bad)],
                    ["figure6", str(bad), str(tmp_path / "f6.png")]):
        run = subprocess.run([sys.executable, "-m", "diskimpact.analysis", *command],
                             capture_output=True, text=True)
        assert run.returncode == 2
        lines = run.stderr.strip().splitlines()
        assert len(lines) == 1 and str(bad) in lines[0] and "coefficient of restitution" in lines[0], run.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["edited.json"]


def test_a_table_of_a_bad_record_raises_a_record_error(good_data, tmp_path):
    good_data["cor"] = None
    bad = _write(tmp_path / "null.json", good_data)
    with pytest.raises(RecordError, match="null.json") as error:
        RecordTable([bad])
    assert isinstance(error.value, UnreadableRecord)


# ---- property: corrupted records --------------------------------------------------------------

def _paths(value, prefix=()):
    """Every key path in a parsed record, down to the model's settings and results."""
    if isinstance(value, dict):
        for key, item in value.items():
            yield prefix + (key,)
            yield from _paths(item, prefix + (key,))


BAD_VALUES = st.one_of(
    st.none(), st.booleans(), st.text(max_size=8),
    st.integers(min_value=-2**70, max_value=2**70),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([math.nan, math.inf, -math.inf, 1e308, -1e308, 1e-320, 0, -1, 2**63, 10**300, "", "NaN"]),
    st.lists(st.integers(), max_size=3),
    st.dictionaries(st.text(max_size=4), st.integers(), max_size=3),
)


def _corruptions(good):
    paths = sorted(_paths(good))
    delete = st.tuples(st.just("delete"), st.sampled_from(paths))
    swap = st.tuples(st.just("swap"), st.sampled_from(paths), BAD_VALUES)
    edits = st.lists(st.one_of(delete, swap), min_size=1, max_size=3)
    text = json.dumps(good)
    truncate = st.tuples(st.just("truncate"), st.integers(min_value=0, max_value=len(text) - 2))
    garble = st.tuples(st.just("garble"), st.integers(min_value=0, max_value=len(text) - 1),
                       st.binary(min_size=1, max_size=8))
    return st.one_of(st.tuples(st.just("edit"), edits), truncate, garble)


def _apply(good, corruption):
    """The bytes of `good` after `corruption`, and the kind of corruption."""
    kind = corruption[0]
    text = json.dumps(good)
    if kind == "truncate":
        return text[:corruption[1]].encode(), kind
    if kind == "garble":
        _, where, junk = corruption
        return text[:where].encode() + junk + text[where + len(junk):].encode(), kind
    data = copy.deepcopy(good)
    for edit in corruption[1]:
        *parents, key = edit[1]
        holder = data
        for parent in parents:
            holder = holder.get(parent) if isinstance(holder, dict) else None
        if not isinstance(holder, dict) or key not in holder:
            continue  # an earlier edit removed or replaced this path
        if edit[0] == "delete":
            del holder[key]
        else:
            holder[key] = edit[2]
    return json.dumps(data).encode(), "edit"


@pytest.mark.slow
def test_corrupted_records_are_refused_naming_the_file_or_read_whole(good_data, tmp_path):
    tried = collections.Counter()
    bad = tmp_path / "corrupted.json"

    @PROPERTY
    @given(_corruptions(good_data))
    def check(corruption):
        content, kind = _apply(good_data, corruption)
        bad.write_bytes(content)
        try:
            record = load_record(bad)
        except RecordError as error:
            message = str(error)
            assert message.startswith(f"{bad}: ") and "\n" not in message and len(message) < 1000
            tried[f"{kind} refused"] += 1
            return
        RecordTable([record]).run()  # what was not refused is a record the tables read
        tried[f"{kind} still valid"] += 1

    check()
    print(f"load_record: {sum(tried.values())} corrupted records tried: {dict(sorted(tried.items()))}")
    assert sum(tried.values()) == PROPERTY.max_examples
    assert sum(n for outcome, n in tried.items() if outcome.endswith("refused")) > PROPERTY.max_examples // 2


def test_a_record_made_before_a_knob_existed_is_read_with_the_knob_at_its_default(tmp_path):
    """Model L's knobs form and window came after its first records: those ran the defaults."""
    path = tmp_path / "old.json"
    run_impact(Scene("L", 0.1, radius=4, dt=6.4e-3), out=path)
    data = json.loads(path.read_text())
    for knob in ("form", "window"):
        del data["params"][knob], data["param_units"][knob]
    _write(path, data)
    record = load_record(path)
    assert record.cor == data["cor"] and "form" not in record.params
    data["param_units"]["radius"] = "m"                     # a unit that is not the model's is still refused
    _write(path, data)
    with pytest.raises(RecordError, match="param_units"):
        load_record(path)


@pytest.mark.parametrize("argv, message", [
    (["trajectory", "r.json", "o.csv", "o.csv"], "two outputs on one path: o.csv and o.csv"),
    (["trajectory", "r.json", "sub/../o.csv", "o.csv"], "two outputs on one path"),
    (["table", "a.json", "a.json", "b.json"], "the output a.json is one of the inputs"),
    (["critical", "sweep.csv", "sweep.csv", "s.json", "--high", "0.1", "--low", "0.01"], "is one of the inputs"),
    (["figure1", "t.pdf", "t.png"], "the output t.pdf is one of the inputs"),
    (["figure7", "t.csv", "f.png", "--summary", "f.png"], "the output f.png is one of the inputs"),
    (["calibration", "out/speedup.csv", "out"], "the output out/speedup.csv is one of the inputs"),
])
def test_an_analysis_command_never_writes_over_its_own_input_or_output(argv, message, tmp_path, monkeypatch, capsys):
    from diskimpact.analysis.__main__ import main as analysis_main

    monkeypatch.chdir(tmp_path)
    (tmp_path / "sub").mkdir()
    assert analysis_main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sub"]
