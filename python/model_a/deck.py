"""Model A's LAMMPS side: the `lammps` module loaded in-process, a scene as the deck's -var
settings, and one run of a deck with its errors sorted into instabilities and the rest."""

import ctypes
from pathlib import Path
import sys

import numpy as np

from ..errors import InstabilityError, ModelError
from ..network import disks, start_gap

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


def deck_variables(scene, datafile, tablefile, out_prefix, trajectory=None):
    """The -var settings that make the deck run `scene`, its outputs named out_prefix.series.txt,
    .result.txt and .final.data; every file name quoted (deck_word), so a space in it is safe.
    trajectory: a diskimpact.trajectory.TrajectoryRequest (the dump's interval and file) or None."""
    out_prefix = str(out_prefix)
    dump = {} if trajectory is None else {"trajectory": str(trajectory.every),
                                          "trajectoryfile": deck_word(trajectory.path)}
    return dump | {
        "v": repr(float(disks.lattice_velocity(scene))),     # lattice units: the network's c times v/c (normal)
        "vt": repr(float(disks.lattice_tangential_velocity(scene))),   # along the wall, +x (0: head-on)
        "T": repr(float(disks.lattice_temperature(scene))),
        "seed": str(scene.seed),
        "dt": repr(float(scene.dt)),
        "a": repr(float(scene.wall_decay)),
        "V0": repr(float(scene.wall_strength)),
        "wall": scene.wall_form,
        "bonds": "harmonic" if scene.bond_quartic == 0 else "class2",   # deck_files.disk_springs
        "ntable": str(scene.table_points),
        "datafile": deck_word(datafile),
        "tablefile": deck_word(tablefile),
        "eps": repr(float(scene.gap_tolerance)),
        "margin": repr(start_gap.THERMAL_MARGIN),
        "thermalise": repr(start_gap.FREE_RUN_TIME),
        "every": str(scene.sample_every),
        "maxsteps": str(scene.max_steps),
        "driftmax": repr(float(scene.energy_drift_bound)),
        "seriesfile": deck_word(out_prefix + ".series.txt"),
        "resultfile": deck_word(out_prefix + ".result.txt"),
        "finaldata": deck_word(out_prefix + ".final.data"),
        "standalone": "0",
    }


# The sampled series of impact_A.lmp (impact_target_A.lmp adds the disk's x and its tangential force).
SERIES_COLUMNS = ("step", "time", "ycm", "vcm", "ymin", "force", "wall_energy", "drift")
INTEGER_RESULTS = ("steps", "contact_over", "free_steps")


def read_result(path):
    """{name: value} of a deck's result file (lines `name value`; steps and flags as integers)."""
    values = dict(line.split() for line in Path(path).read_text().splitlines() if line.strip())
    return {key: (int(v) if key in INTEGER_RESULTS else float(v)) for key, v in values.items()}


def read_series(path, columns=SERIES_COLUMNS):
    """{column: 1D array} of a deck's sampled series file."""
    data = np.loadtxt(path, comments="#", ndmin=2)
    return {name: data[:, k] for k, name in enumerate(columns)}


def deck_word(path):
    """`path` as one word of a LAMMPS command, whatever spaces it holds.

    LAMMPS substitutes ${name} before it splits a line into words and keeps a quoted word
    whole, but it substitutes nothing inside quotes: so the quotes go into the value, and the
    deck writes plain `read_data ${datafile}`. Triple quotes for a name with a double quote.
    """
    text = str(path)
    if '"""' in text:
        raise ValueError(f"a file name the LAMMPS deck reads cannot hold three double quotes: {text!r}")
    return f'"""{text}"""' if '"' in text else f'"{text}"'


def run_deck(deck, variables, log, verbose, velocity):
    """Run `deck` in-process with `variables` (-var name value); (positions (N, 2) sorted by id,
    LAMMPS version). A LAMMPS error of the dynamics raises InstabilityError, any other ModelError."""
    args = ["-nocite", "-log", str(log), "-screen", "/dev/stderr" if verbose else "none"]
    for name, value in variables.items():
        args += ["-var", name, value]
    lmp = lammps_class()(cmdargs=args)
    try:
        lmp.file(str(deck))
        ids = lmp.numpy.extract_atom("id").copy()
        x = lmp.numpy.extract_atom("x")[:, :2].copy()
        version = lmp.version()
    except Exception as error:  # the lammps module raises a bare Exception
        message = " ".join(str(error).split())  # LAMMPS' two lines (error, where to read more) as one
        if any(marker.lower() in message.lower() for marker in INSTABILITY_MARKERS):
            raise InstabilityError(f"model A, v = {velocity} c: {message}") from None
        raise ModelError(f"model A: LAMMPS stopped: {message}") from None
    finally:
        lmp.close()
    return x[np.argsort(ids)], version
