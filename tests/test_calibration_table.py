"""The calibration table is checked when read (diskimpact.calibration.read_table): a missing
column, a cell that is not what its column holds, an empty table or one that is not the table a
record names is refused in one line naming the file, the line and the column; --tolerance then
exits 2 before any run, and the analysis' figures 8 and 9 too."""

import csv
import io
import json
from pathlib import Path

import pytest

from diskimpact import paths, text_cache, tolerance, verification
from diskimpact.analysis.__main__ import main as analysis
from diskimpact.calibration import COLUMNS, CalibrationTableError, _checked_rows, read_table, read_table_and_sha256
from diskimpact.cli import main
from diskimpact.record import load_record
from side_file_helpers import one_error_line

COMMITTED_TABLE = Path(__file__).resolve().parents[1] / "results" / "calibration" / "calibration.csv"


def _row(v, dt, error, seconds, status="ok"):
    done = status == "ok"
    return {"base": "B_437", "model": "B", "base_scene": json.dumps({"modes": 10}), "ladder": "dt", "knob": "dt",
            "value": dt, "settings": json.dumps({"dt": dt}), "tunable": True, "temperature": 0.0,
            "impact_velocity": v, "samples": 1, "finished": 1 if done else 0, "status": status,
            "cor": 0.99 if done else None, "cor_reference": 0.99, "cor_error": error if done else None,
            "cor_error_se": None, "cor_std": None, "contact_time_error": error if done else None,
            "max_force_error": error if done else None, "energy_excursion": 1e-6, "wall_seconds": seconds,
            "work": 1.0, "work_unit": "mode-steps", "steps": 100.0, "reference": json.dumps({"dt": 3e-4})}


ROWS = [_row(v, dt, error, seconds) for v in (0.05, 0.2)
        for dt, error, seconds in ((1.25e-3, 1e-8, 2.0), (5e-3, 2e-6, 0.5), (2e-2, 1e-3, 0.2))]
ROWS.append(_row(0.2, 4e-2, None, None, status="unstable"))


def _text(rows, columns=COLUMNS):
    handle = io.StringIO()
    writer = csv.DictWriter(handle, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows({key: "" if row.get(key) is None else row[key] for key in columns} for row in rows)
    return handle.getvalue()


@pytest.fixture
def table(tmp_path):
    path = tmp_path / "calibration.csv"
    path.write_text(_text(ROWS))
    tolerance._table.cache_clear()
    return path


def test_the_committed_table_is_read():
    rows, digest = read_table_and_sha256(COMMITTED_TABLE)
    assert len(rows) > 100 and len(digest) == 64
    assert all(isinstance(row["tunable"], bool) and isinstance(row["settings"], dict) for row in rows)


def test_a_good_table_reads_back_its_rows(table):
    rows = read_table(table)
    assert len(rows) == len(ROWS) and rows[0]["value"] == 1.25e-3 and rows[-1]["cor_error"] is None


@pytest.fixture
def text_cache_folder(tmp_path, monkeypatch):
    """diskimpact.text_cache's folder, in a checkout of the test's own."""
    monkeypatch.setattr(paths, "checkout_root", lambda: tmp_path)
    return tmp_path / text_cache.FOLDER


def test_a_table_read_again_gives_the_same_rows(text_cache_folder):
    checked = _checked_rows(COMMITTED_TABLE, COMMITTED_TABLE.read_text())
    first, digest = read_table_and_sha256(COMMITTED_TABLE)
    again, digest_again = read_table_and_sha256(COMMITTED_TABLE)   # from the cache
    assert len(list(text_cache_folder.iterdir())) == 1
    assert first == again == checked and digest == digest_again
    assert [[type(v) for v in row.values()] for row in again] == [[type(v) for v in row.values()] for row in checked]
    assert len({id(row["settings"]) for row in again}) == len(again)


def test_a_bad_table_is_refused_each_time_it_is_read(table, text_cache_folder):
    table.write_text(_cell(2, "cor_error", "abc")(ROWS))
    for _ in range(2):
        with pytest.raises(CalibrationTableError, match="line 4, cor_error"):
            read_table(table)
    assert not text_cache_folder.exists() or not list(text_cache_folder.iterdir())


def _cell(row_index, column, text):
    """The table's text with one cell replaced."""
    def change(rows):
        rows = [dict(row) for row in rows]
        rows[row_index][column] = text
        return _text(rows)
    return change


TABLE_CORRUPTIONS = {
    "a column missing": (lambda rows: _text(rows, [c for c in COLUMNS if c != "cor_error"]), "line 1: no column cor_error"),
    "the header only": (lambda rows: _text([]), "no rows"),
    "empty": (lambda rows: "", "line 1: no column base"),
    "garbage": (lambda rows: "\x00\x01garbage;;\n" * 20, "line "),
    "binary": (lambda rows: None, "not a readable calibration table"),
    "a word for a number": (_cell(2, "cor_error", "abc"), "line 4, cor_error: 'abc' is not a finite number"),
    "NaN for a number": (_cell(2, "wall_seconds", "nan"), "line 4, wall_seconds"),
    "an infinite error": (_cell(0, "max_force_error", "inf"), "line 2, max_force_error"),
    "a negative error": (_cell(1, "cor_error", "-1e-5"), "line 3, cor_error: -1e-05 is below 0"),
    "an empty temperature": (_cell(1, "temperature", ""), "line 3, temperature"),
    "a velocity of zero": (_cell(1, "impact_velocity", "0"), "line 3, impact_velocity"),
    "half a sample": (_cell(1, "samples", "1.5"), "line 3, samples: '1.5' is not a whole number"),
    "more finished than run": (_cell(1, "finished", "2"), "line 3, finished"),
    "tunable yes": (_cell(1, "tunable", "yes"), "line 3, tunable"),
    "an unknown status": (_cell(1, "status", "fine"), "line 3, status: 'fine' is none of"),
    "settings not JSON": (_cell(1, "settings", "{dt: 1"), "line 3, settings"),
    "settings with NaN": (_cell(1, "settings", '{"dt": NaN}'), "line 3, settings"),
    "reference a list": (_cell(1, "reference", "[1, 2]"), "line 3, reference"),
    "a value other than its settings'": (_cell(1, "value", "0.006"), "line 3, value: '0.006' is not the dt"),
    "a row cut short": (lambda rows: _text(rows).rsplit(",", 5)[0] + "\n", "line 8, cells"),
    "a cell too many": (lambda rows: _text(rows).replace("\n", ",extra\n", 3).replace(",extra", "", 1), "cells"),
}


@pytest.mark.parametrize("corrupt", TABLE_CORRUPTIONS.values(), ids=TABLE_CORRUPTIONS.keys())
def test_a_bad_table_is_refused_naming_the_file_line_and_column(table, corrupt):
    change, says = corrupt
    text = change(ROWS)
    if text is None:
        table.write_bytes(b"\xff\xfe\x00" * 50)
    else:
        table.write_text(text)
    with pytest.raises(CalibrationTableError) as error:
        read_table(table)
    message = str(error.value)
    assert message.startswith(f"{table}: ") and says in message and "\n" not in message, message


def test_a_table_that_is_not_the_one_a_record_names_is_refused(table):
    _, digest = read_table_and_sha256(table)
    assert read_table(table, sha256=digest)
    table.write_text(table.read_text().replace("2e-06", "3e-06", 1))
    with pytest.raises(CalibrationTableError, match="not the table its settings were chosen from"):
        read_table(table, sha256=digest)


def test_a_missing_or_folder_table_is_refused(tmp_path):
    for path in (tmp_path / "none.csv", tmp_path):
        with pytest.raises(CalibrationTableError, match="not a readable calibration table"):
            read_table(path)


@pytest.fixture
def no_runs(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("a run started although its calibration table is bad")

    monkeypatch.setattr("diskimpact.cli.run_impact", refuse)


@pytest.mark.parametrize("corrupt", ["garbage", "a column missing", "a word for a number", "the header only"])
def test_tolerance_refuses_a_bad_calibration_table_before_the_run(table, corrupt, no_runs, capsys):
    """The issue's case: a garbage --calibration table was ignored, the run going at the paper's settings."""
    table.write_text(TABLE_CORRUPTIONS[corrupt][0](ROWS))
    status = main(["impact", "--model", "B", "--modes", "10", "--velocity", "0.1", "--tolerance", "1e-4",
                   "--calibration", str(table)])
    captured = capsys.readouterr()
    line = one_error_line(captured)
    assert status == 2 and captured.out == "" and str(table) in line and "--tolerance" in line, line


def test_figures_8_and_9_refuse_a_bad_table_with_exit_2(table, tmp_path, capsys):
    table.write_text(TABLE_CORRUPTIONS["a negative error"][0](ROWS))
    status = analysis(["calibration", str(table), str(tmp_path / "figures")])
    line = one_error_line(capsys.readouterr())
    assert status == 2 and "cor_error" in line and not (tmp_path / "figures").exists()


def test_verification_gives_no_credit_from_a_table_other_than_the_records(table, tmp_path):
    """paper_error reads the table a record names only where its sha256 is the record's."""
    from diskimpact.runner import run_impact
    from diskimpact.scene import Scene

    scene, choice = tolerance.apply(Scene(model="B", modes=10, impact_velocity=0.1), "1e-4", table=table)
    assert choice.settings and not choice.fallback
    record_path = tmp_path / "tuned.json"
    run_impact(scene, out=record_path, tolerance=choice.to_dict())
    record = load_record(record_path)
    assert verification.paper_error(record) == 2e-6  # the paper's dt 5e-3: its calibrated error
    table.write_text(table.read_text().replace("2e-06", "2.5e-06"))  # recalibrated since
    tolerance._table.cache_clear()
    rows = read_table(table)
    assert max(r["cor_error"] for r in rows if r["value"] == 5e-3) == 2.5e-6
    assert verification.paper_error(record) == 0.0
