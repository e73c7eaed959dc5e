"""A clean checkout's committed results, given one file time so that none looks stale.

git writes the files of a checkout in path order, so in a fresh clone results/figures/ is
older than results/tables/, and results/tables/critical_velocity.csv older than
temperature_sweep.csv: Snakemake would remake every figure (deleting the committed one first)
although nothing changed. Its switches do not help: without `mtime` in --rerun-triggers it
still reruns a job whose input is newer than its output when it has no checksum of that input
on record (snakemake 9.27.1, dag.py update_needrun; snakemake/snakemake#3690), and a fresh
clone has no records; ancient() on the committed inputs would also stop a rerun upstream from
reaching the tables and figures.

A checkout of a commit is consistent by construction (the committed tables were made from the
committed records). So while a results folder is exactly the committed one (git shows no
modified or untracked file in it, and no gitignored file among its runs, where the series and
final configurations that tables and figures read would be) and no Snakemake run holds the
directory's lock, every committed file in it gets the same time, the newest among them. Times
only move forward, and only inside the folder, whose files feed nothing outside it: the decks
keep theirs (git writes lammps_inputs/ before results/, and a deck edited after the checkout
is newer than every record still). Anything else, a rebuilt record, a new run, a series made
here, leaves every time as it is and Snakemake's own rule applies: the first run in a fresh
clone settles it, and the runs after it find the folder changed and touch nothing. Other
gitignored files (logs, another profile's folder such as results/quick/) feed no committed
output and do not count.
"""

import os
from pathlib import Path
import subprocess


def _git(args, cwd):
    result = subprocess.run(["git", *args], cwd=cwd, capture_output=True, check=True)
    return [Path(cwd, name.decode()) for name in result.stdout.split(b"\0") if name]


def _locked(cwd):
    """Whether a Snakemake run holds (or a killed one left) the lock of `cwd`."""
    locks = Path(cwd, ".snakemake", "locks")
    return locks.is_dir() and any(locks.iterdir())


def _status(args, cwd):
    return subprocess.run(["git", "status", "--porcelain", "-z", "--untracked-files=all", *args],
                          cwd=cwd, capture_output=True, check=True).stdout


def settle(paths, runs=None, cwd="."):
    """Give the committed files under `paths` (folders relative to `cwd`, the workflow's
    directory) one modification time, the newest of theirs, if git shows no change there and no
    ignored file under `runs`; return how many times it changed (0: left alone, nothing
    committed there, or not a git checkout)."""
    inside = [str(p) for p in paths if not Path(p).is_absolute() and ".." not in Path(p).parts]
    if not inside or _locked(cwd):
        return 0
    try:
        if _status(["--", *inside], cwd) or (runs is not None and _status(["--ignored", "--", str(runs)], cwd)):
            return 0
        committed = [path for path in _git(["ls-files", "-z", "--", *inside], cwd) if path.is_file()]
    except (OSError, subprocess.CalledProcessError):
        return 0
    times = {path: path.stat().st_mtime_ns for path in committed}
    if not times:
        return 0
    newest = max(times.values())
    changed = 0
    for path, time in times.items():
        if time != newest:
            os.utime(path, ns=(newest, newest))
            changed += 1
    return changed
