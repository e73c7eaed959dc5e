"""Generated corruptions of real side files (a record's .npz, its dump and its .final.data) and
of a real calibration table: each is refused by its reader with its one error class
(SideFileError, CalibrationTableError), in one line naming the file, or it reads back exactly
what the good file holds: never another number.

Derandomized, so the same cases each run (-s prints the counts):
    .npz         300: cut at a byte, bytes flipped, a key dropped, a NaN or infinity put in, a
                 shape changed (an axis, a row of an array whose length the record or the .npz
                 ties), a kind changed; of model L's and model B's records
    dump         200 with its sha256 in the .npz (every change refused): cut, flipped, a number
                 made NaN or a word, a line dropped, doubled or two swapped; 150 of a record made
                 before the sha256 (its layout, ids and counts checked), the same but flipped bytes
                 and lines swapped with their own site's in another frame
    .final.data  200: cut, flipped, a line dropped, a number made NaN or a word
    calibration  150 as a record names it (with its sha256: every change refused), 200 cells
                 and columns (a column dropped, a number made NaN, infinite or a word, a required
                 cell emptied, a JSON cell broken, the file cut)
What a reader cannot tell, and so is no case here: a finite number changed to another in a
file without a checksum (a dump of an older record, the data file, a calibration table no
record names), and a triangle dropped from the .npz (no count to check it against).
"""

import collections
import csv
import io
import math
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
import numpy as np
import pytest

from diskimpact.calibration import COLUMNS, NUMBER_COLUMNS, REQUIRED_COLUMNS, CalibrationTableError, read_table
from diskimpact.lammps_data import read_lammps_data
from diskimpact.record import load_record
from diskimpact.record.side_files import DIGEST_KEY, SideFileError, check_final_data, read_dump, read_series
from side_file_helpers import copy_record, make_records, rewrite_npz, side

COMMITTED_TABLE = Path(__file__).resolve().parents[1] / "results" / "calibration" / "calibration.csv"


def _property(examples):
    return settings(max_examples=examples, deadline=None, database=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    return make_records(tmp_path_factory.mktemp("faults"), models=("L", "B"))


@pytest.fixture(scope="module")
def good(records):
    """{model: (record, {key: array} of its .npz, its dump's (steps, table), its data file's bytes)}"""
    found = {}
    for model, path in records.items():
        record = load_record(path)
        series = read_series(path, record)
        found[model] = (record, series, read_dump(path, record, series), side(path, ".final.data").read_bytes())
    return found


def _refused_or_same(read, same, tried, kind):
    """Count the outcome of `read()`: refused with SideFileError (one line) or what it read is
    `same(result)`; anything else fails. Whether it was refused."""
    try:
        result = read()
    except (SideFileError, CalibrationTableError) as error:
        message = str(error)
        assert "\n" not in message and len(message) < 500, message
        tried[f"{kind} refused"] += 1
        return True
    assert same(result), f"{kind}: read a file that is not the good one"
    tried[f"{kind} read whole"] += 1
    return False


def _byte_edits(size):
    """A cut at a byte, or 1..8 bytes flipped (XOR with a non-zero byte)."""
    cut = st.tuples(st.just("cut"), st.integers(0, size - 1))
    flip = st.tuples(st.just("flip"), st.lists(st.tuples(st.integers(0, size - 1), st.integers(1, 255)),
                                               min_size=1, max_size=8, unique_by=lambda pair: pair[0]))
    return st.one_of(cut, flip)


def _apply_bytes(data, edit):
    if edit[0] == "cut":
        return data[:edit[1]]
    changed = bytearray(data)
    for where, mask in edit[1]:
        changed[where] ^= mask
    return bytes(changed)


def _report(name, tried, examples):
    print(f"{name}: {sum(tried.values())} corrupted files tried: {dict(sorted(tried.items()))}")
    assert sum(tried.values()) == examples


# ---- the .npz -----------------------------------------------------------------------------------

RESHAPES = ("an axis more", "an axis less", "a row less", "a row more", "transposed")


def _npz_edits(series):
    keys = sorted(series)
    floats = sorted(key for key in keys if series[key].dtype.kind == "f" and series[key].size)
    tied_rows = sorted(key for key in keys if series[key].ndim >= 1 and len(series[key])
                       and key not in ("triangles", "trajectory_triangles"))  # no count ties a triangle
    numbers = sorted(key for key in keys if series[key].dtype.kind in "fi")
    return st.one_of(
        st.tuples(st.just("drop"), st.sampled_from(keys)),
        st.tuples(st.just("non-finite"), st.sampled_from(floats), st.floats(0, 1),
                  st.sampled_from([math.nan, math.inf, -math.inf])),
        st.tuples(st.just("reshape"), st.sampled_from(tied_rows), st.sampled_from(RESHAPES)),
        st.tuples(st.just("retype"), st.sampled_from(numbers)),
    )


def _reshaped(array, how):
    if how == "an axis more":
        return array[..., None]
    if how == "an axis less":
        return array.reshape(-1) if array.ndim > 1 else array[:0].reshape(0, 0) if array.ndim == 1 else array
    if how == "a row less":
        return array[1:]
    if how == "a row more":
        return np.concatenate([array, array[-1:]])
    return array.T.copy() if array.ndim > 1 and array.shape[0] != array.shape[1] else array[..., None]


def _edit_arrays(arrays, edit):
    kind, key = edit[0], edit[1]
    if kind == "drop":
        del arrays[key]
    elif kind == "non-finite":
        arrays[key] = arrays[key].copy()
        arrays[key].flat[min(int(edit[2] * arrays[key].size), arrays[key].size - 1)] = edit[3]
    elif kind == "reshape":
        arrays[key] = _reshaped(arrays[key], edit[2])
    else:
        arrays[key] = arrays[key].astype(np.int64 if arrays[key].dtype.kind == "f" else float)


def _same_arrays(read, good, allowed_missing=()):
    return (sorted(read) == sorted(key for key in good if key not in allowed_missing)
            and all(np.array_equal(read[key], good[key]) for key in read))


@pytest.mark.slow
def test_corrupted_npz_files_are_refused_or_read_whole(records, good, tmp_path):
    tried = collections.Counter()
    examples = 300
    copies = {model: copy_record(path, tmp_path / model) for model, path in records.items()}
    originals = {model: side(path, ".npz").read_bytes() for model, path in records.items()}

    @_property(examples)
    @given(st.data())
    def check(data):
        model = data.draw(st.sampled_from(sorted(records)))
        copy, (record, series, _, _) = copies[model], good[model]
        npz = side(copy, ".npz")
        if data.draw(st.booleans()):
            edit = data.draw(_byte_edits(len(originals[model])))
            npz.write_bytes(_apply_bytes(originals[model], edit))
            kind, missing = f"bytes {edit[0]}", ()
        else:
            edit = data.draw(_npz_edits(series))
            npz.write_bytes(originals[model])
            rewrite_npz(npz, lambda arrays: _edit_arrays(arrays, edit))
            kind, missing = edit[0], (DIGEST_KEY,) if edit[:2] == ("drop", DIGEST_KEY) else ()
        refused = _refused_or_same(lambda: read_series(copy, record),
                                   lambda read: _same_arrays(read, series, missing), tried, kind)
        if kind in ("bytes cut", "non-finite", "reshape", "retype") or (kind == "drop" and not missing):
            assert refused, f"{kind} {edit} was read"

    check()
    _report(".npz", tried, examples)


# ---- the dump -----------------------------------------------------------------------------------

def _dump_edits(text, farthest_swap=None):
    """Edits of a dump's (or a data file's) text; a swap of two lines at most `farthest_swap` apart."""
    lines = text.splitlines(keepends=True)
    return st.one_of(
        _byte_edits(len(text)).map(lambda edit: ("bytes",) + edit),
        st.tuples(st.just("a number made NaN"), st.integers(9, len(lines) - 1), st.integers(0, 8),
                  st.sampled_from(["nan", "inf", "-inf", "x", "1e999", ""])),
        st.tuples(st.just("a line dropped"), st.integers(0, len(lines) - 1)),
        st.tuples(st.just("a line doubled"), st.integers(0, len(lines) - 1)),
        st.tuples(st.just("two lines swapped"), st.integers(0, len(lines) - 1),
                  st.integers(1, farthest_swap or len(lines))),
    )


def _apply_text_edit(text, edit):
    if edit[0] == "bytes":
        return _apply_bytes(text.encode(), edit[1:])
    lines = text.splitlines(keepends=True)
    k = edit[1]
    if edit[0] == "a number made NaN":
        fields = lines[k].split()
        if edit[2] < len(fields):
            fields[edit[2]] = edit[3]
        lines[k] = " ".join(fields) + "\n"
    elif edit[0] == "a line dropped":
        del lines[k]
    elif edit[0] == "a line doubled":
        lines.insert(k, lines[k])
    else:
        j = (k + edit[2]) % len(lines)
        lines[k], lines[j] = lines[j], lines[k]
    return "".join(lines).encode()


def _dump_property(records, good, tmp_path, with_digest, examples):
    tried = collections.Counter()
    copy = copy_record(records["L"], tmp_path / "L")
    record, series, (steps, table), _ = good["L"]
    if not with_digest:
        rewrite_npz(side(copy, ".npz"), lambda arrays: arrays.pop(DIGEST_KEY))
    series = read_series(copy, record)
    text = side(records["L"], ".dump").read_text()

    # Without the sha256 a flipped digit, or a site's line swapped with its own in another frame,
    # is another finite number: only the layout, the ids and the counts are checked
    edits = _dump_edits(text, farthest_swap=None if with_digest else len(table[0]) - 1)
    if not with_digest:
        edits = edits.filter(lambda edit: edit[:2] != ("bytes", "flip"))

    @_property(examples)
    @given(edits)
    def check(edit):
        changed = _apply_text_edit(text, edit)
        side(copy, ".dump").write_bytes(changed)
        kind = " ".join(str(part) for part in edit[:2]) if edit[0] == "bytes" else edit[0]
        refused = _refused_or_same(lambda: read_dump(copy, record, series),
                                   lambda read: np.array_equal(read[0], steps) and np.array_equal(read[1], table),
                                   tried, kind)
        if with_digest and changed != text.encode():
            assert refused, f"{edit} was read"

    check()
    return tried


@pytest.mark.slow
def test_corrupted_dumps_are_refused_by_their_sha256(records, good, tmp_path):
    tried = _dump_property(records, good, tmp_path, with_digest=True, examples=200)
    _report("dump (with its sha256)", tried, 200)


@pytest.mark.slow
def test_corrupted_dumps_of_an_older_record_are_refused_or_read_whole(records, good, tmp_path):
    tried = _dump_property(records, good, tmp_path, with_digest=False, examples=150)
    _report("dump (no sha256: layout and counts)", tried, 150)


# ---- the final configuration -------------------------------------------------------------------

@pytest.mark.slow
def test_corrupted_final_data_files_are_refused_or_read_whole(records, good, tmp_path):
    tried = collections.Counter()
    examples = 200
    copy = copy_record(records["L"], tmp_path / "L")
    record, series, _, data = good["L"]
    expected = read_lammps_data(side(records["L"], ".final.data"))
    text = data.decode()

    @_property(examples)
    @given(_dump_edits(text).filter(lambda edit: edit[0] not in ("a line doubled", "two lines swapped")))
    def check(edit):
        side(copy, ".final.data").write_bytes(_apply_text_edit(text, edit))
        kind = " ".join(str(part) for part in edit[:2]) if edit[0] == "bytes" else edit[0]

        def read():
            check_final_data(copy, record, series)
            return read_lammps_data(side(copy, ".final.data"))

        _refused_or_same(read, lambda got: (np.array_equal(got.positions, expected.positions)
                                            and np.array_equal(got.bonds, expected.bonds)), tried, kind)

    check()
    _report(".final.data", tried, examples)


# ---- the calibration table ---------------------------------------------------------------------

@pytest.fixture(scope="module")
def small_table(tmp_path_factory):
    """The committed table's first 30 rows (real rows), (its text, its rows, its sha256)."""
    import hashlib

    text = "".join(COMMITTED_TABLE.read_text().splitlines(keepends=True)[:31])
    path = tmp_path_factory.mktemp("table") / "calibration.csv"
    path.write_text(text)
    return text, read_table(path), hashlib.sha256(text.encode()).hexdigest()


@pytest.mark.slow
def test_a_changed_calibration_table_a_record_names_is_refused(small_table, tmp_path):
    text, _, digest = small_table
    tried = collections.Counter()
    examples = 150
    path = tmp_path / "calibration.csv"

    @_property(examples)
    @given(_byte_edits(len(text)))
    def check(edit):
        path.write_bytes(_apply_bytes(text.encode(), edit))
        with pytest.raises(CalibrationTableError):
            read_table(path, sha256=digest)
        tried[f"bytes {edit[0]} refused"] += 1

    check()
    _report("calibration table (with the sha256 a record names)", tried, examples)


JSON_BREAKS = ("{", "[1, 2]", '{"dt": NaN}', '{"dt": [1]}', "null", "")


def _cell_edits(rows):
    row = st.integers(0, len(rows) - 1)
    return st.one_of(
        st.tuples(st.just("a column dropped"), st.sampled_from(COLUMNS)),
        st.tuples(st.just("a number broken"), row, st.sampled_from(NUMBER_COLUMNS),
                  st.sampled_from(["nan", "inf", "-inf", "abc", "1e999", "0x10"])),
        st.tuples(st.just("a required cell emptied"), row, st.sampled_from(REQUIRED_COLUMNS)),
        st.tuples(st.just("a JSON cell broken"), row, st.sampled_from(["settings", "reference", "base_scene"]),
                  st.sampled_from(JSON_BREAKS)),
        st.tuples(st.just("cut"), st.floats(0, 1)),
    )


def _table_text(rows, columns):
    handle = io.StringIO()
    writer = csv.DictWriter(handle, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return handle.getvalue()


@pytest.mark.slow
def test_broken_cells_and_columns_of_a_calibration_table_are_refused(small_table, tmp_path):
    text, good_rows, _ = small_table
    raw = list(csv.DictReader(io.StringIO(text)))
    tried = collections.Counter()
    examples = 200
    path = tmp_path / "calibration.csv"

    @_property(examples)
    @given(_cell_edits(raw))
    def check(edit):
        rows = [dict(row) for row in raw]
        columns = list(COLUMNS)
        if edit[0] == "a column dropped":
            columns.remove(edit[1])
        elif edit[0] == "cut":
            changed = text[:int(edit[1] * (len(text) - 1))]
        else:
            rows[edit[1]][edit[2]] = edit[3] if edit[0] != "a required cell emptied" else ""
        path.write_text(changed if edit[0] == "cut" else _table_text(rows, columns))
        try:
            read = read_table(path)
        except CalibrationTableError as error:
            assert str(error).startswith(f"{path}: ") and "\n" not in str(error)
            tried[f"{edit[0]} refused"] += 1
            return
        # only a cut at the end of a row leaves a table: the good table's first rows
        assert edit[0] == "cut" and read == good_rows[:len(read)], f"{edit} was read"
        tried["cut at a row's end, read as the first rows"] += 1

    check()
    _report("calibration table (cells and columns)", tried, examples)
