"""Records that exist but do not load, marked so that the workflow makes them again.

diskimpact.record.load_record refuses a record it cannot trust (unreadable JSON, an old
schema, a non-finite measure, params that build no scene), so a table would stop on it. Each
impact job of the workflow takes ``marks(its records)`` among its inputs: for a record that
does not load, a mark is written, a small file in .snakemake/diskimpact/invalid/ that names
what is wrong and is newer than the record, and from then on the mark stays an input of that
job. Snakemake reruns a job whose input is newer than its output; the rebuilt record is newer
than its mark; and the job's set of inputs does not change with the rebuild (Snakemake would
take that for a reason to run it once more). Deleting .snakemake deletes the marks with the
metadata that remembers them.

It costs one load_record per existing record each time the workflow is planned (0.75 s for
the paper profile's 2205 records on this machine).
"""

import hashlib
import os
from pathlib import Path
import time

from .record import RecordError, load_record

MARKS = Path(".snakemake", "diskimpact", "invalid")


def mark_path(record, folder=MARKS):
    """Where the mark of `record` lives (one per record, whatever folder it is in)."""
    digest = hashlib.sha1(str(Path(record).resolve()).encode()).hexdigest()
    return Path(folder, f"{digest}.txt")


def problem(record):
    """Why `record` does not load, or None when it does (or does not exist)."""
    if not Path(record).exists():
        return None
    try:
        load_record(record)
    except (RecordError, ValueError, OSError, KeyError, TypeError) as error:
        return f"{type(error).__name__}: {error}"
    return None


def marks(records, folder=MARKS):
    """The marks among `records`' job inputs: written now for a record that does not load
    (unless its mark is newer already), kept for every record that had one."""
    found = []
    for record in map(Path, records):
        mark = mark_path(record, folder)
        reason = problem(record)
        if reason is not None and not (mark.exists() and mark.stat().st_mtime_ns > record.stat().st_mtime_ns):
            mark.parent.mkdir(parents=True, exist_ok=True)
            # the time makes every mark new content (Snakemake also compares checksums)
            mark.write_text(f"{record}\n{reason}\nmarked {time.time_ns()}\n")
            later = max(time.time_ns(), record.stat().st_mtime_ns + 1_000_000_000)
            os.utime(mark, ns=(later, later))
        if mark.exists():
            found.append(str(mark))
    return found
