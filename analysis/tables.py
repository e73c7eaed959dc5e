"""Impact records -> one CSV table, a row per record."""

import csv
from pathlib import Path

from .base import RecordAnalysis

COLUMNS = ("model", "radius", "modes", "impact_velocity", "temperature", "seed", "dt",
           "wall_decay", "lattice_angle", "cor",
           "contact_time", "contact_time_lattice", "max_compression", "max_force",
           "energy_drift", "energy_drift_max", "steps", "wall_seconds",
           "inverted_triangles", "max_bond_strain", "shape_residual", "n_points")
PARAM_COLUMNS = ("radius", "modes", "impact_velocity", "temperature", "seed", "dt", "wall_decay",
                 "lattice_angle")
EXTRA_COLUMNS = ("inverted_triangles", "max_bond_strain", "shape_residual")


class RecordTable(RecordAnalysis):
    """results["rows"]: one dict per record keyed by COLUMNS, sorted by model, T, v, seed."""

    def _prepare(self):
        self.results["rows"] = []

    def _single_record(self, record, path):
        row = {name: record.params.get(name) for name in PARAM_COLUMNS}
        row.update({name: record.extra.get(name) for name in EXTRA_COLUMNS})
        row["n_points"] = record.params.get("n_points")
        row.update({name: getattr(record, name) for name in COLUMNS if name not in row})
        self.results["rows"].append(row)

    def _conclude(self):
        self.results["rows"].sort(key=lambda r: (r["model"], r["modes"] or 0, r["radius"] or 0,
                                                 r["temperature"], r["impact_velocity"], r["seed"]))


def write_csv(path, rows, columns=None):
    """Write dict rows to `path` (parents created)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    columns = columns or (list(rows[0]) if rows else [])
    with path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns)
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
