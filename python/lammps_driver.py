"""Model A: run one impact of the lattice disk through the LAMMPS deck lammps_inputs/impact_A.lmp.

The driver writes the data file and the wall table into a scratch folder, runs the deck
in-process through the `lammps` Python module (the same deck a person runs with plain
`lmp`), and turns what the deck wrote into an ImpactResult. MODEL is the registry's entry.
"""

import atexit
import ctypes
import functools
import hashlib
import importlib.metadata
from pathlib import Path
import shutil
import sys
import tempfile

import numpy as np

from . import defaults
from .errors import ContactNotOverError, InstabilityError, ModelError
from .lammps_files import THERMAL_MARGIN, gap_for, write_disk_data, write_wall_table
from .lattice import build_disk
from .models import Knob
from .spring_network import LATTICE_ANGLE, RADIUS, SpringNetworkModel, lattice_trajectory, network_result
from .trajectory import frame_steps

DECK = Path(__file__).resolve().parents[1] / "lammps_inputs" / "impact_A.lmp"
WALL_FORMS = ("table", "lepton")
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


def deck_variables(scene, datafile, tablefile, out_prefix, trajectory=None):
    """The -var settings that make the deck run `scene`, its outputs named out_prefix.series.txt,
    .result.txt and .final.data; every file name quoted (deck_word), so a space in it is safe.
    trajectory: a diskimpact.trajectory.TrajectoryRequest (the dump's interval and file) or None."""
    out_prefix = str(out_prefix)
    dump = {} if trajectory is None else {"trajectory": str(trajectory.every),
                                          "trajectoryfile": deck_word(trajectory.path)}
    return dump | {
        "v": repr(float(scene.impact_velocity)),
        "T": repr(float(scene.temperature)),
        "seed": str(scene.seed),
        "dt": repr(float(scene.dt)),
        "a": repr(float(scene.wall_decay)),
        "V0": repr(float(scene.wall_strength)),
        "wall": scene.wall_form,
        "ntable": str(scene.table_points),
        "datafile": deck_word(datafile),
        "tablefile": deck_word(tablefile),
        "eps": repr(float(scene.gap_tolerance)),
        "margin": repr(THERMAL_MARGIN),
        "every": str(scene.sample_every),
        "maxsteps": str(scene.max_steps),
        "driftmax": repr(float(scene.energy_drift_bound)),
        "seriesfile": deck_word(out_prefix + ".series.txt"),
        "resultfile": deck_word(out_prefix + ".result.txt"),
        "finaldata": deck_word(out_prefix + ".final.data"),
        "standalone": "0",
    }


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


class LatticeModel(SpringNetworkModel):
    """Model A: the triangular spring-network disk, integrated by LAMMPS (velocity Verlet)."""

    name = "A"
    label = "model A"
    description = "triangular spring-network disk in LAMMPS (lammps_inputs/impact_A.lmp)"
    knobs = (
        RADIUS,
        Knob("wall_form", "table", "", "fix wall/table or the exact exponential (lepton)", str,
             choices=WALL_FORMS),
        Knob("table_points", defaults.WALL_TABLE_POINTS, "points", "linear wall table on [0, 1] d0", int,
             minimum=10, maximum=10**7),
        LATTICE_ANGLE,
    )
    inputs = (str(DECK.relative_to(DECK.parents[1])),)

    def calibration_covers(self, name, calibrated, value):
        """A time step calibrated at radius R is taken to hold for larger disks (the bond and wall
        frequencies that limit it do not depend on R); the nearest calibrated radius below is
        used (calibration_distance). This is an assumption, and it failed once: the contact time
        at R = 60 moved by 2e-3 with a step whose R = 20 error was 2e-4, so figure 3's disks have
        their own calibration at R = 40, and the verification rule checks the rest."""
        if name == "radius":
            return value >= calibrated
        return super().calibration_covers(name, calibrated, value)

    def calibration_distance(self, calibrated, params):
        return params["radius"] - calibrated["radius"]

    def plastic(self, results):
        """Inverted lattice triangles: a point went through the opposite bond."""
        return results["inverted_triangles"] > 0

    def run(self, scene, verbose=False, trajectory=None):
        """Run one impact; raises InstabilityError or ContactNotOverError (no COR then).
        trajectory: a TrajectoryRequest, the deck's own dump of every site (see the deck)."""
        disk, datafile = _disk_file(scene.radius, float(scene.lattice_angle))
        tablefile = _table_file(scene.wall_decay, scene.wall_strength, scene.table_points)
        with tempfile.TemporaryDirectory(prefix="diskimpact-A-") as scratch:
            work = Path(scratch)
            prefix = work / "impact"
            positions, lammps_version = _run_deck(scene, datafile, tablefile, prefix, work / "log.lammps",
                                                  verbose, trajectory)
            result = _read_result(work / "impact.result.txt")
            series = _read_series(work / "impact.series.txt")
        if result["contact_over"] != 1:
            raise ContactNotOverError(
                f"model A, v = {scene.impact_velocity} c: contact not over after {scene.max_steps} steps")
        impact = _impact_result(scene, disk, result, series, positions, lammps_version)
        if trajectory is not None:
            impact.trajectory = lattice_trajectory(impact, len(frame_steps(result["steps"], trajectory.every)),
                                                   trajectory.every)
        return impact


MODEL = LatticeModel()


@functools.cache
def _disk_file(radius, angle):
    """(LatticeDisk, its data file): built and written once per process and disk."""
    disk = build_disk(radius, angle)
    path = _input_folder() / f"disk_R{radius}_rot{angle!r}.data"
    write_disk_data(path, disk)
    return disk, path


@functools.cache
def _table_file(wall_decay, wall_strength, points):
    """The wall table file, written once per process and wall."""
    path = _input_folder() / f"wall_a{wall_decay!r}_V{wall_strength!r}_N{points}.table"
    write_wall_table(path, wall_decay, wall_strength, points)
    return path


@functools.cache
def _input_folder():
    """A folder for this process's deck inputs, removed when the process ends."""
    folder = Path(tempfile.mkdtemp(prefix="diskimpact-A-inputs-"))
    atexit.register(shutil.rmtree, folder, ignore_errors=True)
    return folder


def _run_deck(scene, datafile, tablefile, prefix, log, verbose, trajectory=None):
    lammps = lammps_class()
    args = ["-nocite", "-log", str(log), "-screen", "/dev/stderr" if verbose else "none"]
    for name, value in deck_variables(scene, datafile, tablefile, prefix, trajectory).items():
        args += ["-var", name, value]
    lmp = lammps(cmdargs=args)
    try:
        lmp.file(str(DECK))
        ids = lmp.numpy.extract_atom("id").copy()
        x = lmp.numpy.extract_atom("x")[:, :2].copy()
        version = lmp.version()
    except Exception as error:  # the lammps module raises a bare Exception
        message = " ".join(str(error).split())  # LAMMPS' two lines (error, where to read more) as one
        if any(marker.lower() in message.lower() for marker in INSTABILITY_MARKERS):
            raise InstabilityError(f"model A, v = {scene.impact_velocity} c: {message}") from None
        raise ModelError(f"model A: LAMMPS stopped: {message}") from None
    finally:
        lmp.close()
    return x[np.argsort(ids)], version


def _read_result(path):
    values = dict(line.split() for line in Path(path).read_text().splitlines() if line.strip())
    return {key: (int(v) if key in ("steps", "contact_over") else float(v)) for key, v in values.items()}


def _read_series(path):
    data = np.loadtxt(path, comments="#", ndmin=2)
    return {name: data[:, k] for k, name in enumerate(SERIES_COLUMNS)}


def _impact_result(scene, disk, result, series, positions, lammps_version):
    settings = {
        "gap": result["gap"],
        "gap_formula": gap_for(scene.impact_velocity, scene.wall_decay, scene.wall_strength,
                               scene.gap_tolerance, scene.temperature),
        "contact_over": "v_cm > 0, wall energy below its start level"
                        + (", centre of mass back at its start height" if scene.temperature > 0 else ""),
        "integrator": "velocity Verlet (LAMMPS fix nve)",
        "deck": DECK.name,
        "deck_sha256": hashlib.sha256(DECK.read_bytes()).hexdigest(),
    }
    return network_result(scene, disk, result, series, positions, settings,
                          {"gap": "d0", "gap_formula": "d0"},
                          {"lammps": str(lammps_version), "lammps_wheel": importlib.metadata.version("lammps")})
