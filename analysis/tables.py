"""Impact records -> one CSV table, a row per record.

    python -m diskimpact.analysis.tables OUT.csv RECORD.json [RECORD.json ...]
"""

import csv
from pathlib import Path
import sys

from diskimpact.record import load_record

COLUMNS = ("model", "radius", "modes", "impact_velocity", "temperature", "seed", "dt", "cor",
           "contact_time", "contact_time_lattice", "max_compression", "max_force",
           "energy_drift", "energy_drift_max", "steps", "wall_seconds")
PARAM_COLUMNS = ("radius", "modes", "impact_velocity", "temperature", "seed", "dt")


def record_row(record):
    """One table row (a dict keyed by COLUMNS) from an ImpactRecord."""
    row = {name: record.params.get(name) for name in PARAM_COLUMNS}
    row.update({name: getattr(record, name) for name in COLUMNS if name not in PARAM_COLUMNS})
    return row


def records_table(paths):
    """Rows for the records at `paths`, sorted by model, temperature, velocity, seed."""
    rows = [record_row(load_record(path)) for path in paths]
    return sorted(rows, key=lambda r: (r["model"], r["temperature"], r["impact_velocity"], r["seed"]))


def write_table(path, rows):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) < 2:
        print("usage: python -m diskimpact.analysis.tables OUT.csv RECORD.json [...]", file=sys.stderr)
        return 2
    write_table(argv[0], records_table(argv[1:]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
