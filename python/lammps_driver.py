"""Model A: run one impact of the lattice disk through the LAMMPS deck lammps_inputs/impact_A.lmp.

The driver writes the data file and the wall table, runs the deck in-process through the
`lammps` Python module (the same deck a person runs with plain `lmp`), and turns what the
deck wrote into an ImpactRecord.
"""

import ctypes
import hashlib
import importlib.metadata
from pathlib import Path
import sys
import tempfile
import time

import numpy as np

from . import contact, units
from .errors import ContactNotOverError, InstabilityError
from .lammps_files import THERMAL_MARGIN, gap_for, write_disk_data, write_wall_table
from .lattice import build_disk, plastic_measures
from .record import ImpactRecord, git_commit, require_finite, software_versions

DECK = Path(__file__).resolve().parents[1] / "lammps_inputs" / "impact_A.lmp"
SERIES_COLUMNS = ("step", "time", "ycm", "vcm", "ymin", "force", "wall_energy", "drift")
# LAMMPS errors that mean the dynamics failed rather than the input.
INSTABILITY_MARKERS = ("inside fix wall", "Lost atoms", "Out of range", "halt condition",
                       "Bond atoms", "Non-numeric")

_lammps_class = None


def lammps_class():
    """The `lammps` class, loaded once with the mpich wheel's libmpi preloaded.

    The wheel's liblammps.so needs libmpi.so.12 from <venv>/lib, which the loader does not
    search; loading it first with RTLD_GLOBAL satisfies the dependency.
    """
    global _lammps_class
    if _lammps_class is None:
        libmpi = Path(sys.prefix) / "lib" / "libmpi.so.12"
        if libmpi.exists():
            ctypes.CDLL(str(libmpi), mode=ctypes.RTLD_GLOBAL)
        from lammps import lammps

        _lammps_class = lammps
    return _lammps_class


def deck_variables(scene, datafile, tablefile, out_prefix):
    """The -var settings that make the deck run `scene`."""
    return {
        "v": repr(float(scene.impact_velocity)),
        "T": repr(float(scene.temperature)),
        "seed": str(scene.seed),
        "dt": repr(float(scene.dt)),
        "a": repr(float(scene.wall_decay)),
        "V0": repr(float(scene.wall_strength)),
        "wall": scene.wall_form,
        "ntable": str(scene.table_points),
        "datafile": str(datafile),
        "tablefile": str(tablefile),
        "eps": repr(float(scene.gap_tolerance)),
        "margin": repr(THERMAL_MARGIN),
        "every": str(scene.sample_every),
        "maxsteps": str(scene.max_steps),
        "driftmax": repr(float(scene.energy_drift_bound)),
        "out": str(out_prefix),
        "standalone": "0",
    }


def run_impact(scene, out_prefix=None, verbose=False):
    """Run one model A impact; return its ImpactRecord.

    out_prefix: where to keep the outputs (<prefix>.npz series and final positions,
    <prefix>.final.data for MDAnalysis, <prefix>.log); None keeps nothing.
    verbose: show LAMMPS' thermo output on stderr as the run goes.
    Raises InstabilityError if the run goes unstable, ContactNotOverError if the disk is
    still in contact after scene.max_steps.
    """
    if scene.model != "A":
        raise ValueError(f"lammps_driver runs model A, got model {scene.model!r}")
    started = time.perf_counter()
    disk = build_disk(scene.radius, scene.lattice_angle)
    with tempfile.TemporaryDirectory(prefix="diskimpact-A-") as scratch:
        work = Path(scratch)
        prefix = Path(out_prefix) if out_prefix is not None else work / "impact"
        prefix.parent.mkdir(parents=True, exist_ok=True)
        datafile, tablefile = work / "disk.data", work / "wall.table"
        write_disk_data(datafile, disk)
        write_wall_table(tablefile, scene.wall_decay, scene.wall_strength, scene.table_points)
        log = prefix.with_name(prefix.name + ".log")
        positions, lammps_version = _run_deck(scene, datafile, tablefile, prefix, log, verbose)
        result = _read_result(prefix.with_name(prefix.name + ".result.txt"))
        series = _read_series(prefix.with_name(prefix.name + ".series.txt"))
        for name in ("result.txt", "series.txt"):
            prefix.with_name(f"{prefix.name}.{name}").unlink()
    wall_seconds = time.perf_counter() - started
    if result["contact_over"] != 1:
        raise ContactNotOverError(
            f"model A, v = {scene.impact_velocity} c: contact not over after {scene.max_steps} steps")
    record = _build_record(scene, disk, result, series, wall_seconds, lammps_version)
    record.extra = plastic_measures(disk, positions)
    if out_prefix is not None:
        record.outputs = _save_series(prefix, series, positions, disk, record)
    return record


def _run_deck(scene, datafile, tablefile, prefix, log, verbose):
    lammps = lammps_class()
    args = ["-nocite", "-log", str(log), "-screen", "/dev/stderr" if verbose else "none"]
    for name, value in deck_variables(scene, datafile, tablefile, prefix).items():
        args += ["-var", name, value]
    lmp = lammps(cmdargs=args)
    try:
        lmp.file(str(DECK))
        ids = lmp.numpy.extract_atom("id").copy()
        x = lmp.numpy.extract_atom("x")[:, :2].copy()
        version = lmp.version()
    except Exception as error:  # the lammps module raises a bare Exception
        message = str(error).strip()
        if any(marker.lower() in message.lower() for marker in INSTABILITY_MARKERS):
            raise InstabilityError(f"model A, v = {scene.impact_velocity} c: {message}") from None
        raise RuntimeError(f"LAMMPS failed: {message}") from None
    finally:
        lmp.close()
    return x[np.argsort(ids)], version


def _read_result(path):
    values = dict(line.split() for line in Path(path).read_text().splitlines() if line.strip())
    return {key: (int(v) if key in ("steps", "contact_over") else float(v)) for key, v in values.items()}


def _read_series(path):
    data = np.loadtxt(path, comments="#", ndmin=2)
    return {name: data[:, k] for k, name in enumerate(SERIES_COLUMNS)}


def _build_record(scene, disk, result, series, wall_seconds, lammps_version):
    radius = scene.radius
    drift_max = float(np.max(np.abs(series["drift"])))
    require_finite(cor=result["cor"], drift=result["drift"], drift_max=drift_max)
    if drift_max > scene.energy_drift_bound:
        raise InstabilityError(f"model A: energy drift {drift_max:.3g} exceeds {scene.energy_drift_bound:g}")
    lattice_contact = contact.contact_time(series["time"], series["force"])
    compression = disk.rim_depth - series["ycm"]
    params = scene.to_dict() | {
        "wall_strength": scene.wall_strength,
        "n_points": disk.n_points,
        "n_bonds": int(len(disk.bonds)),
        "rim_depth": disk.rim_depth,
        "gap": result["gap"],
        "gap_formula": gap_for(scene.impact_velocity, scene.wall_decay, scene.wall_strength,
                               scene.gap_tolerance, scene.temperature),
        "contact_over": "v_cm > 0, wall energy below its start level"
                        + (", centre of mass back at its start height" if scene.temperature > 0 else ""),
        "integrator": "velocity Verlet (LAMMPS fix nve)",
        "contact_force_fraction": contact.CONTACT_FORCE_FRACTION,
        "deck": DECK.name,
        "deck_sha256": hashlib.sha256(DECK.read_bytes()).hexdigest(),
    }
    return ImpactRecord(
        model="A",
        params=params,
        cor=result["cor"],
        contact_time=units.lattice_time_to_reduced(lattice_contact, radius),
        contact_time_lattice=lattice_contact,
        max_compression=float(compression.max()) / radius,
        max_force=units.lattice_force_to_reduced(float(series["force"].max()), radius),
        energy_drift=result["drift"],
        energy_drift_max=drift_max,
        steps=result["steps"],
        wall_seconds=wall_seconds,
        versions=software_versions({"lammps": str(lammps_version),
                                    "lammps_wheel": importlib.metadata.version("lammps")}),
        commit=git_commit(),
    )


def _save_series(prefix, series, positions, disk, record):
    radius = disk.radius
    path = prefix.with_name(prefix.name + ".npz")
    np.savez_compressed(
        path,
        time=units.lattice_time_to_reduced(series["time"], radius),
        compression=(disk.rim_depth - series["ycm"]) / radius,
        force=units.lattice_force_to_reduced(series["force"], radius),
        velocity=series["vcm"] / record.params["impact_velocity"],
        energy=series["drift"],
        initial_positions=disk.positions,
        final_positions=positions,
    )
    return {"series": path.name, "final_data": prefix.name + ".final.data", "log": prefix.name + ".log"}
