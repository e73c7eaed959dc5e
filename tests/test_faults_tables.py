"""The tables the figures and summaries read (csv_files.read_csv): a cut, garbled or emptied
table, or one whose needed column holds no finite number, is refused in one line, exit 2,
nothing drawn; every committed table reads as before."""

import csv
import io
from pathlib import Path

import pytest

from diskimpact.analysis.__main__ import main
from diskimpact.csv_files import TableError, _number, read_csv

ROOT = Path(__file__).resolve().parents[1]
COR_TABLE = ROOT / "results" / "tables" / "cor_T0.csv"


def _corrupt(text, how):
    rows = list(csv.reader(io.StringIO(text, newline="")))
    column = rows[0].index("cor")
    if how == "cut in a row":
        return text[: len(text) // 2]
    if how == "a NUL byte":
        return text[:100] + "\0" + text[100:]
    if how == "no column cor":
        rows = [[cell for i, cell in enumerate(row) if i != column] for row in rows]
    elif how == "header only":
        rows = rows[:1]
    else:
        rows[2][column] = {"cor NaN": "nan", "cor a word": "abc", "cor empty": ""}[how]
    written = io.StringIO()
    csv.writer(written).writerows(rows)
    return written.getvalue()


CASES = ["cut in a row", "a NUL byte", "no column cor", "header only", "cor NaN", "cor a word", "cor empty"]


@pytest.mark.parametrize("how", CASES)
def test_a_bad_table_is_refused_by_its_figure_in_one_line(how, tmp_path, capsys):
    table = tmp_path / "cor_T0.csv"
    table.write_text(_corrupt(COR_TABLE.read_text(), how))
    out = tmp_path / "fig1.png"
    assert main(["figure1", str(table), str(out)]) == 2
    line, = capsys.readouterr().err.strip().splitlines()
    assert line.startswith(f"diskimpact.analysis: error: {table}") and "Traceback" not in line, line
    assert not out.exists() and not out.with_suffix(".pdf").exists()


def test_bytes_that_are_no_text_are_refused(tmp_path):
    table = tmp_path / "t.csv"
    table.write_bytes(b"model,cor\nA,\xff\xfe\n")
    with pytest.raises(TableError, match="not a text table"):
        read_csv(table)


def test_every_committed_table_reads_as_the_plain_csv_reader_reads_it():
    tables = sorted((ROOT / "results").rglob("*.csv"))
    assert len(tables) > 10
    for path in tables:
        with path.open(newline="") as handle:
            plain = [{k: _number(v) for k, v in row.items()} for row in csv.DictReader(handle)]
        assert repr(read_csv(path)) == repr(plain), path   # repr: NaN cells compare equal
