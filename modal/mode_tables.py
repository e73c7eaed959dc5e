"""The mode tables a scene uses: built by diskimpact.modal.modes, kept in an on-disk cache keyed by
every input and the solver's source, and selected by a scene's mode count (the paper's boxes
437 and 1189, or the N lowest-frequency modes)."""

import functools
import hashlib
import json
import math
import os
from pathlib import Path
import tempfile
import zipfile

import numpy as np

from ..scene import SceneError
from . import modes as solver
from .modes import _ARRAY_FIELDS, MAX_MODES, SCAN_STEP, ModeTable, build_table

# The paper's truncations: mode count -> (n_max, kR_max).
PAPER_TRUNCATIONS = {437: (30, 30), 1189: (50, 50)}


def cache_dir():
    """Where mode tables are kept: $DISKIMPACT_CACHE, else $XDG_CACHE_HOME/diskimpact, else
    ~/.cache/diskimpact."""
    if os.environ.get("DISKIMPACT_CACHE"):
        return Path(os.environ["DISKIMPACT_CACHE"])
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "diskimpact"


@functools.cache
def code_version():
    """What a table depends on besides its inputs: TABLE_VERSION, the source of modes.py (the
    solver and its constants) and the NumPy and SciPy that ran it (SciPy's from its installed
    metadata: no import)."""
    from importlib.metadata import version

    source = hashlib.sha256(Path(solver.__file__).read_bytes()).hexdigest()[:16]
    return f"v{solver.TABLE_VERSION}-src{source}-numpy{np.__version__}-scipy{version('scipy')}"


def cache_key(sigma, n_max, kr_max, step=SCAN_STEP):
    """Every input of build_table and the code version, as one string."""
    return (f"{code_version()}-sigma{float(sigma)!r}-n{int(n_max)}-kR{float(kr_max)!r}"
            f"-step{float(step)!r}")


def cache_path(sigma, n_max, kr_max, step=SCAN_STEP):
    digest = hashlib.sha256(cache_key(sigma, n_max, kr_max, step).encode()).hexdigest()[:16]
    return cache_dir() / f"modes-n{n_max}-kR{float(kr_max):g}-{digest}.npz"


def mode_table(sigma, n_max, kr_max, step=SCAN_STEP, use_cache=True):
    """The table of `build_table`, read from or written to the on-disk cache.

    An entry is trusted only if it holds this exact cache key and its arrays match the digest
    stored with them; an unreadable, stale or damaged one is rebuilt and replaced (written to a scratch file
    in the same folder, then renamed over it: a reader never sees a partial file). A cache
    folder that cannot be written only costs the rebuild.
    """
    if not use_cache:
        return build_table(sigma, n_max, kr_max, step)
    key = cache_key(sigma, n_max, kr_max, step)
    path = cache_path(sigma, n_max, kr_max, step)
    table = _read_cached(path, key)
    if table is None:
        table = build_table(sigma, n_max, kr_max, step)
        _write_cached(path, key, table)
    return table


def _read_cached(path, key):
    """The ModeTable at `path` if it is a sound entry for `key`, else None."""
    try:
        with np.load(path, allow_pickle=False) as data:
            if str(data["key"]) != key:
                return None
            header = json.loads(str(data["header"]))
            table = ModeTable(float(header["sigma"]), int(header["n_max"]), float(header["kr_max"]),
                              **{name: data[name] for name in _ARRAY_FIELDS})
            digest = str(data["digest"])
    except (OSError, KeyError, ValueError, TypeError, EOFError, zipfile.BadZipFile):
        return None  # missing, unreadable or incomplete entry: rebuild it
    return table if digest == _digest(key, table) else None


def _digest(key, table):
    """sha256 of the key, the header fields and every array (dtype, shape, bytes)."""
    digest = hashlib.sha256(key.encode())
    digest.update(repr((table.sigma, table.n_max, table.kr_max)).encode())
    for name in _ARRAY_FIELDS:
        array = np.ascontiguousarray(getattr(table, name))
        digest.update(f"{name}:{array.dtype.str}:{array.shape}".encode())
        digest.update(array.tobytes())
    return digest.hexdigest()


def _write_cached(path, key, table):
    """Store `table` under `key` at `path` atomically; give up quietly if the folder is not
    writable."""
    header = json.dumps({"sigma": table.sigma, "n_max": table.n_max, "kr_max": table.kr_max})
    scratch = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle, scratch = tempfile.mkstemp(prefix=path.stem + ".", suffix=".tmp", dir=path.parent)
        with os.fdopen(handle, "wb") as stream:
            np.savez(stream, key=np.array(key), header=np.array(header),
                     digest=np.array(_digest(key, table)),
                     **{name: getattr(table, name) for name in _ARRAY_FIELDS})
        os.replace(scratch, path)
    except OSError:
        if scratch is not None and os.path.exists(scratch):
            os.unlink(scratch)


def lowest_modes(count, sigma, use_cache=True):
    """The `count` lowest-frequency symmetric modes, any n.

    A box (n <= n_max, kR <= K) holds all modes below K once n_max is past the largest n
    with a root below K (Rayleigh-like modes reach n ~ 1.9 K for sigma = 1/3); we take
    n_max = 2K + 4 and check that its last orders are empty.
    """
    kr_max = 1.1 * math.sqrt(2.0 * count) + 2.0
    while True:
        n_max = int(math.ceil(2.0 * kr_max)) + 4
        table = mode_table(sigma, n_max, round(kr_max, 6), use_cache=use_cache)
        if np.any(table.n >= n_max - 2):
            raise RuntimeError(f"mode box n <= {n_max} too small for kR <= {kr_max:.3g}")
        if len(table) >= count:
            order = np.argsort(table.kr, kind="stable")[:count]
            return table.subset(order)
        kr_max *= 1.25


def paper_truncation(modes):
    """(n_max, kR_max) for the paper's mode counts, None for any other count."""
    return PAPER_TRUNCATIONS.get(modes)


def select_modes(modes, sigma, use_cache=True):
    """The mode table a scene's `modes` asks for (see the module docstring); with use_cache,
    the same read-only table for the rest of the process."""
    if not isinstance(modes, (int, np.integer)) or isinstance(modes, bool) or modes < 1:
        raise SceneError(f"modes must be a positive integer, got {modes!r}")
    if modes > MAX_MODES:
        raise SceneError(f"modes = {modes} is not supported: model B takes 437 or 1189 (the paper's "
                         f"truncations) or any N <= {MAX_MODES} (the N lowest-frequency modes)")
    if use_cache:
        return _kept_table(int(modes), float(sigma), str(cache_dir()))
    return _select(int(modes), sigma, use_cache=False)


def _select(modes, sigma, use_cache):
    box = paper_truncation(modes)
    if box is not None:
        return mode_table(sigma, box[0], float(box[1]), use_cache=use_cache)
    return lowest_modes(modes, sigma, use_cache=use_cache)


@functools.lru_cache(maxsize=16)
def _kept_table(modes, sigma, folder):
    """_select's table, kept for the rest of the process with its arrays read-only (every
    impact of a sweep shares it); folder, the cache folder, is part of the key."""
    table = _select(modes, sigma, use_cache=True)
    for name in _ARRAY_FIELDS:
        getattr(table, name).setflags(write=False)
    return table
