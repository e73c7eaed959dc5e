"""Texts made once per checkout rather than once per process: model A's deck inputs (its wall
table, 8001 lines, 30 ms to format; its disk's data file, 6 ms at R = 20) and the checked rows
of a calibration table (as JSON, 25 ms to check against 8 to read back), against 0.2 s of
LAMMPS for a whole impact at a calibrated step, are kept in the checkout's .cache/ (ignored by
git) and read back by the next process.

A text is found by what makes it: its parameters (a calibration table's are its sha256), the
code that makes it (the sha256 of its source file, so that an edit makes every text anew) and
numpy's version (whose exp it may call). It is written to a temporary name and renamed into
place, so that processes running side by side each read a whole text or make their own. The
folder is the user's own (mode 700): one that another user owns or can write in is not used,
and nothing is cached then, nor by an installed package (no checkout); the temp folder is
not used, as a run leaves its TMPDIR as it found it.
"""

import functools
import hashlib
import json
import os
from pathlib import Path
import stat

import numpy as np

from . import paths
from .output_files import staged

FOLDER = ".cache"  # in the checkout; .gitignore names it
MAX_CHARACTERS = 16_000_000  # a longer text (a wall table of 10^7 points) is made each time, not kept


def cached_text(name, parameters, make, source):
    """The text `make()` returns for `parameters` (JSON-able), read from the cache if a process
    made it before; `name` starts its file's name, `source` is the file of the code that makes it."""
    folder = _folder()
    if folder is None:
        return make()
    key = json.dumps([parameters, _digest(str(source)), np.__version__], default=repr)
    path = folder / f"{name}-{hashlib.sha256(key.encode()).hexdigest()}.txt"
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        pass
    text = make()
    if len(text) <= MAX_CHARACTERS:
        _store(path, text)
    return text


def _folder():
    """The checkout's cache folder, made if missing; None without a checkout, or unless it is a
    folder of this user's that no one else may write in."""
    root = paths.checkout_root()
    if root is None:
        return None
    folder = root / FOLDER
    try:
        folder.mkdir(mode=0o700, exist_ok=True)
        status = folder.lstat()
    except OSError:
        return None
    if not stat.S_ISDIR(status.st_mode) or status.st_uid != os.getuid() or status.st_mode & 0o022:
        return None
    return folder


@functools.cache
def _digest(source):
    return hashlib.sha256(Path(source).read_bytes()).hexdigest()


def _store(path, text):
    """Write `text` to `path` whole (output_files.staged); a failure keeps nothing."""
    try:
        with staged(path) as temporary:
            temporary.write_text(text, encoding="utf-8")
    except OSError:
        pass
