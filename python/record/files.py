"""The files of a record: FILE.json (the record), FILE.npz (its series and configuration),
FILE.final.data (the final configuration as a LAMMPS data file, which MDAnalysis and OVITO
read) and, with a trajectory, FILE.dump. Each is written to a temporary name and renamed into
place at the end, the record last; load_record reads a record back and checks it.
"""

import json
import os
from pathlib import Path
import tempfile

import numpy as np

from ..lammps_data import write_configuration_data
from .side_files import DIGEST_KEY, file_sha256
from .types import SERIES_KEYS, ImpactRecord, RecordError
from .validation import cut, record_problems

READ_REASON_CHARACTERS = 120  # of the JSON reader's complaint, in the one-line message


def output_paths(record_path, trajectory=False):
    """{role: path} of the files written for a record at `record_path` (FILE.json); with
    trajectory, also the dump FILE.dump (diskimpact.trajectory)."""
    record_path = Path(record_path)
    if record_path.suffix != ".json":
        raise ValueError(f"a record path ends in .json, got {record_path}")
    stem = record_path.with_suffix("")
    paths = {"record": record_path, "series": stem.with_name(stem.name + ".npz"),
             "final_data": stem.with_name(stem.name + ".final.data")}
    if trajectory:
        paths["trajectory"] = stem.with_name(stem.name + ".dump")
    return paths


def staged_trajectory(record_path):
    """A temporary name beside the record for the dump a run writes while it runs; write_outputs
    renames it into place (or the caller removes it, if the run failed)."""
    path = output_paths(record_path, trajectory=True)["trajectory"]
    path.parent.mkdir(parents=True, exist_ok=True)
    return _temporary_beside(path)


def write_outputs(record, result, record_path, trajectory=None):
    """Write the record, its series (.npz) and its final configuration (.final.data); with
    trajectory (the staged dump the run wrote, see staged_trajectory), move it to FILE.dump.

    Each file goes to a temporary name first and is renamed into place once all are written,
    so a failed or killed write never leaves a record whose series is missing.
    """
    paths = output_paths(record_path, trajectory is not None)
    paths["record"].parent.mkdir(parents=True, exist_ok=True)
    record.outputs = {role: paths[role].name for role in paths if role != "record"}
    staged = {role: _temporary_beside(path) for role, path in paths.items() if role != "trajectory"}
    if trajectory is not None:
        staged["trajectory"] = Path(trajectory)
    try:
        arrays = series_arrays(result)
        if trajectory is not None:  # the .npz vouches for the dump, as the record for the .npz
            arrays[DIGEST_KEY] = np.str_(file_sha256(staged["trajectory"]))
        with staged["series"].open("wb") as handle:
            np.savez_compressed(handle, **arrays)
        write_configuration_data(staged["final_data"], result.configuration, record.model_label)
        staged["record"].write_text(record.to_json() + "\n")
        for role in [*(r for r in staged if r != "record"), "record"]:  # the record last: it vouches for the others
            staged[role].replace(paths[role])
    finally:
        for path in staged.values():
            path.unlink(missing_ok=True)
    return paths


def _temporary_beside(path):
    """A new, unique file name in path's folder (another process writing the same record gets another)."""
    handle, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(handle)
    return Path(name)


def series_arrays(result):
    """The .npz contents: SERIES_KEYS and CONFIGURATION_KEYS, the same for every model."""
    c = result.configuration
    arrays = {key: np.asarray(result.series[key], dtype=float) for key in SERIES_KEYS}
    arrays.update(initial_positions=np.asarray(c.initial, dtype=float),
                  final_positions=np.asarray(c.final, dtype=float),
                  bonds=np.asarray(c.bonds, dtype=np.int64).reshape(-1, 2),
                  triangles=np.asarray(c.triangles, dtype=np.int64).reshape(-1, 3),
                  disk_radius=np.float64(c.radius))
    if result.trajectory is not None:
        arrays.update(trajectory_reference=np.asarray(result.trajectory.reference, dtype=float),
                      trajectory_triangles=np.asarray(result.trajectory.triangles, dtype=np.int64).reshape(-1, 3),
                      trajectory_masses=np.ones(len(result.trajectory.reference)) if result.trajectory.masses is None
                      else np.asarray(result.trajectory.masses, dtype=float),
                      trajectory_every=np.int64(result.trajectory.every))
    return arrays


def load_record(path):
    """Read and check a record written by `write_outputs`; RecordError names the file.

    Every field is checked (diskimpact.record.validation.record_problems): the JSON Schema's
    structure and kinds, then numbers finite and in range, the model registered, params a
    valid scene of it, and the parts the tables and figures read present.
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError, RecursionError) as error:
        reason = cut(str(error) or type(error).__name__, READ_REASON_CHARACTERS)
        raise RecordError(f"{path}: not a readable impact record ({reason}); rebuild it") from None
    problems = record_problems(data)
    if problems:
        raise RecordError(f"{path}: {'; '.join(problems)}")
    return ImpactRecord(**data)
