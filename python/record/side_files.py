"""The files beside a record, read back and checked before use: its series and configuration
(FILE.npz), its trajectory dump (FILE.dump) and its final configuration (FILE.final.data).

A reader trusts none of them. Each check compares a file with its own layout and with the record
(and the .npz) that vouches for it, and a bad file raises SideFileError, one line that names the
file and the field: nothing is computed from it.

    read_series       the .npz (numpy's own zip, no pickles): every member's checksum, every key
                      the record implies, each of its shape and kind (the series one length, the
                      configuration's points of the record's count, indices of existing points),
                      every number finite, the disk radius the scene's
    read_dump         the dump: its layout line by line (diskimpact.trajectory.read_frames), the
                      steps of its frames those the run wrote, its sites the .npz's, its sha256 the
                      one the .npz keeps
    check_final_data  the LAMMPS data file: its layout (diskimpact.lammps_data.read_lammps_data),
                      its atoms and bonds those of the .npz, position by position
"""

import hashlib
from pathlib import Path
import zipfile
import zlib

import numpy as np

from .. import models
from ..lammps_data import DataFileError, read_lammps_data
from ..trajectory import RERUN, TrajectoryError, frame_steps, read_frames
from .types import CONFIGURATION_KEYS, SERIES_KEYS, RecordError

TRAJECTORY_KEYS = ("trajectory_reference", "trajectory_triangles", "trajectory_masses", "trajectory_every")
DIGEST_KEY = "trajectory_sha256"  # the dump's sha256, kept in the .npz by write_outputs (older records lack it)
REBUILD = "rerun its impact (diskimpact impact --scene, or snakemake) to write it again"
POSITION_DIGITS = 1e-12  # relative: the data file holds 15 significant digits of the .npz's positions
RADIUS_TOLERANCE = 1e-9  # relative: disk_radius against the scene's
KIND_NAMES = {"f": "floats", "i": "integers", "U": "text"}


class SideFileError(RecordError):
    """A file beside a record that is missing, unreadable or not what its record says; the
    message names the file and the field."""


def side_path(record_path, record, role, remedy=REBUILD):
    """The file of `role` (series, final_data, trajectory) beside the record at `record_path`;
    SideFileError, saying `remedy`, if the record names none or it is not there."""
    record_path = Path(record_path)
    name = record.outputs.get(role)
    if name is None:
        raise SideFileError(f"{record_path}: outputs: the record names no {role} file; {remedy}")
    path = record_path.with_name(name)
    if not path.is_file():
        raise SideFileError(f"{path}: missing (its record {record_path.name} names it); {remedy}")
    return path


def read_series(record_path, record):
    """{key: array} of the record's .npz (SERIES_KEYS, CONFIGURATION_KEYS and, with a
    trajectory, TRAJECTORY_KEYS and its digest), every key checked; SideFileError otherwise."""
    path = side_path(record_path, record, "series")
    arrays = _load(path)
    problem = _series_problem(arrays, record)
    if problem:
        raise SideFileError(f"{path}: {problem}; {REBUILD}")
    return arrays


def _load(path):
    """Every member of the .npz at `path`, its zip checksums tested first (np.load alone reads a
    member's bytes without them)."""
    try:
        with zipfile.ZipFile(path) as archive:
            damaged = archive.testzip()
        if damaged is None:
            with np.load(path, allow_pickle=False) as members:
                return {key: members[key] for key in members.files}
    except (OSError, EOFError, ValueError, KeyError, MemoryError, OverflowError, NotImplementedError, RuntimeError,
            zipfile.BadZipFile, zlib.error) as error:  # a damaged zip's header can claim any of these
        reason = " ".join(str(error).split())[:80] or type(error).__name__
        raise SideFileError(f"{path}: not a readable .npz ({reason}); {REBUILD}") from None
    raise SideFileError(f"{path}: {damaged.removesuffix('.npy')}: damaged (its checksum fails); {REBUILD}")


def _series_problem(arrays, record):
    """The first thing wrong with the .npz `arrays` of `record`, in words, or None."""
    trajectory = "trajectory" in record.outputs
    keys = (*SERIES_KEYS, *CONFIGURATION_KEYS, *(TRAJECTORY_KEYS if trajectory else ()))
    missing = [key for key in keys if key not in arrays]
    if missing:
        return f"{missing[0]}: missing" + (f" (and {len(missing) - 1} more)" if len(missing) > 1 else "")
    samples = len(arrays["time"]) if arrays["time"].ndim == 1 else None
    points = len(arrays["initial_positions"]) if arrays["initial_positions"].ndim == 2 else None
    settings = record.settings
    expected = {key: ("f", (samples,)) for key in SERIES_KEYS}
    expected |= {"initial_positions": ("f", (settings.get("n_points", points), 2)),
                 "final_positions": ("f", (points, 2)),
                 "bonds": ("i", (settings.get("n_bonds"), 2)), "triangles": ("i", (None, 3)),
                 "disk_radius": ("f", ())}
    if trajectory or "trajectory_reference" in arrays:
        sites = arrays["trajectory_reference"].shape[0] if arrays["trajectory_reference"].ndim == 2 else None
        expected |= {"trajectory_reference": ("f", (sites, 2)), "trajectory_triangles": ("i", (None, 3)),
                     "trajectory_masses": ("f", (sites,)), "trajectory_every": ("i", ())}
    if DIGEST_KEY in arrays:
        expected[DIGEST_KEY] = ("U", ())
    for key, (kind, shape) in expected.items():
        problem = _array_problem(arrays.get(key), kind, shape)
        if problem:
            return f"{key}: {problem}"
    return _value_problem(arrays, record, trajectory)


def _array_problem(array, kind, shape):
    """What is wrong with `array` against its kind (f: floats, i: integers) and shape (None: any length)."""
    if array is None:
        return "missing"
    if array.dtype.kind != kind and not (kind == "i" and array.dtype.kind == "u"):
        return f"holds {array.dtype}, not {KIND_NAMES[kind]}"
    if array.ndim != len(shape) or any(want is not None and got != want for got, want in zip(array.shape, shape)):
        return f"shape {array.shape}, expected ({', '.join('any' if n is None else str(n) for n in shape)})"
    if kind == "f" and not np.all(np.isfinite(array)):
        return f"{int(np.sum(~np.isfinite(array)))} non-finite values"
    return None


def _value_problem(arrays, record, trajectory):
    """What is wrong with the values of well-shaped `arrays`, or None."""
    if len(arrays["time"]) < 2 or not np.all(np.diff(arrays["time"]) > 0):
        return "time: not increasing over at least two samples"
    radius = models.get(record.model).disk_radius(record.params)
    if abs(float(arrays["disk_radius"]) - radius) > RADIUS_TOLERANCE * radius:
        return f"disk_radius: {float(arrays['disk_radius']):g}, its scene's is {radius:g}"
    points = len(arrays["initial_positions"])
    for key in ("bonds", "triangles"):
        if not _indices_within(arrays[key], points):
            return f"{key}: an index outside the {points} points"
    if trajectory or "trajectory_reference" in arrays:
        sites = len(arrays["trajectory_reference"])
        if not _indices_within(arrays["trajectory_triangles"], sites):
            return f"trajectory_triangles: an index outside the {sites} sites"
        if not np.all(arrays["trajectory_masses"] > 0):
            return "trajectory_masses: a mass that is not positive"
        every = int(arrays["trajectory_every"])
        if every < 1 or (trajectory and every != record.settings.get("trajectory_every")):
            return f"trajectory_every: {every}, its record says {record.settings.get('trajectory_every')}"
    if DIGEST_KEY in arrays and len(str(arrays[DIGEST_KEY])) != 64:
        return f"{DIGEST_KEY}: not a sha256 in hex"
    return None


def _indices_within(indices, count):
    return indices.size == 0 or (int(indices.min()) >= 0 and int(indices.max()) < count)


def read_dump(record_path, record, series):
    """(steps, table (frames, sites, len(COLUMNS))) of the record's dump (diskimpact.trajectory),
    `series` its checked .npz (read_series); SideFileError unless the dump is one the run wrote:
    its layout, its frames at the steps the run wrote them (frame_steps of the record's steps
    and trajectory_every), its sites those of trajectory_reference, its sha256 the .npz's."""
    path = side_path(record_path, record, "trajectory", RERUN)
    try:
        steps, table = read_frames(path)
    except TrajectoryError as error:
        raise SideFileError(f"{error}: {RERUN}") from None
    expected = frame_steps(record.steps, int(series["trajectory_every"]))
    if list(steps) != expected:
        raise SideFileError(f"{path}: frames: {len(steps)} at steps {_steps_text(steps)}, the run wrote "
                            f"{len(expected)} at steps {_steps_text(expected)}: {RERUN}")
    sites = len(series["trajectory_reference"])
    if table.shape[1] != sites:
        raise SideFileError(f"{path}: sites: {table.shape[1]}, the record's trajectory_reference has {sites}: {RERUN}")
    digest = str(series[DIGEST_KEY]) if DIGEST_KEY in series else None
    if digest is not None and file_sha256(path) != digest:
        raise SideFileError(f"{path}: sha256: not the dump the run wrote (its .npz's {DIGEST_KEY} differs): {RERUN}")
    return steps, table


def _steps_text(steps):
    steps = list(steps)
    return f"{steps[0]}..{steps[-1]}" if len(steps) > 1 else str(steps)


def file_sha256(path):
    """The sha256 of the file at `path`, in hex (read in chunks: a dump may be hundreds of MB)."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for chunk in iter(lambda: handle.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def check_final_data(record_path, record, series):
    """The path of the record's final configuration (FILE.final.data), `series` its checked .npz
    (read_series); SideFileError unless the file is a LAMMPS data file holding the .npz's final
    positions (to its 15 digits) and bonds."""
    path = side_path(record_path, record, "final_data")
    try:
        data = read_lammps_data(path)
    except DataFileError as error:
        raise SideFileError(f"{error}; {REBUILD}") from None
    final, bonds = series["final_positions"], series["bonds"]
    if len(data.positions) != len(final):
        raise SideFileError(f"{path}: atoms: {len(data.positions)}, the record's final_positions has {len(final)}; {REBUILD}")
    if len(data.bonds) != len(bonds):
        raise SideFileError(f"{path}: bonds: {len(data.bonds)}, the record's .npz has {len(bonds)}; {REBUILD}")
    if np.any(np.abs(data.positions - final) > POSITION_DIGITS * np.maximum(1.0, np.abs(final))):
        raise SideFileError(f"{path}: atoms: positions other than the record's final_positions; {REBUILD}")
    if not np.array_equal(data.bonds, bonds):
        raise SideFileError(f"{path}: bonds: other than the record's .npz; {REBUILD}")
    return path
