"""Tables as CSV files: dict rows written with their columns, read back with numbers as numbers."""

import csv
import io
import math
from pathlib import Path

from .output_files import staged


def write_csv(path, rows, columns=None):
    """Write dict rows to `path` (parents created), whole or not at all (diskimpact.output_files.staged)."""
    columns = columns or (list(rows[0]) if rows else [])
    with staged(path) as temporary, temporary.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns, restval="")
        writer.writeheader()
        writer.writerows(rows)


class TableError(ValueError):
    """A table that is not what write_csv wrote; the message names the file, the line and the column."""


def read_csv(path, numbers=()):
    """Rows of a CSV written by write_csv, numbers converted back (empty -> None).

    TableError if it is not a whole table: text that is no UTF-8 or holds a NUL, a row with
    more or fewer cells than the header (a cut file); and, for the columns `numbers` the
    reader needs, a table without rows, or one without the column, or a row whose cell is no
    finite number there.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as error:
        raise TableError(f"{path}: not a text table ({error.reason} at byte {error.start})") from None
    if "\0" in text:
        raise TableError(f"{path}: line {text[:text.index(chr(0))].count(chr(10)) + 1}: a NUL byte: not a text table")
    reader = csv.reader(io.StringIO(text, newline=""))
    header = next(reader, [])
    rows = []
    for cells in reader:
        if not cells:
            continue              # a blank line, as csv.DictReader skips it
        if len(cells) != len(header):
            raise TableError(f"{path}: line {reader.line_num}: {len(cells)} cells under a header of "
                             f"{len(header)}: the table is cut or not one")
        rows.append({key: _number(value) for key, value in zip(header, cells)})
    for column in numbers:
        if column not in header:
            raise TableError(f"{path}: no column {column!r} (its columns: {', '.join(header)[:120]})")
        if not rows:
            raise TableError(f"{path}: no rows")
        for line, row in enumerate(rows, 2):
            value = row[column]
            if not (isinstance(value, (int, float)) and math.isfinite(value)):
                raise TableError(f"{path}: line {line}, {column}: {value!r} is no finite number")
    return rows


def _number(text):
    if text == "":
        return None
    try:
        return int(text)
    except ValueError:
        try:
            return float(text)
        except ValueError:
            return text
