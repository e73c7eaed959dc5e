"""Tables as CSV files: dict rows written with their columns, read back with numbers as numbers."""

import csv
from pathlib import Path

from .output_files import staged


def write_csv(path, rows, columns=None):
    """Write dict rows to `path` (parents created), whole or not at all (diskimpact.output_files.staged)."""
    columns = columns or (list(rows[0]) if rows else [])
    with staged(path) as temporary, temporary.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns, restval="")
        writer.writeheader()
        writer.writerows(rows)


def read_csv(path):
    """Rows of a CSV written by write_csv, numbers converted back (empty -> None)."""
    with Path(path).open(newline="") as handle:
        return [{key: _number(value) for key, value in row.items()} for row in csv.DictReader(handle)]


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
