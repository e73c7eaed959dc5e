"""A run's trajectory: its sites every `every` steps, as a LAMMPS text dump that OVITO opens and
MDAnalysis reads (format LAMMPSDUMP), the same layout for every model.

Each frame is the dump's nine header lines and one line per site, sorted by id:

    ITEM: ATOMS id type x y z vx vy vz v_wallforce

in the model's own units (model A and L: d0 and sqrt(m / kappa); model B: R and R / c); z and
vz are 0 (the disk is 2D, the readers want three components), and v_wallforce is the push of
the wall on the site (+y, the model's force unit). Model A's dump is LAMMPS' own `dump custom`
(lammps_inputs/impact_A.lmp); models B and L write theirs through DumpWriter. The first frame
is the start (step 0), then every `every` steps, and the last is the step the contact ended
(written once, also when it is a multiple of `every`).

What the sites are (the lattice's mass points, or model B's polar grid of points inside the
disk) and the rest configuration and triangles a strain analysis needs go into the record's
.npz (trajectory_reference, trajectory_triangles, trajectory_masses, trajectory_every), from a
TrajectorySites the model returns in its ImpactResult.
"""

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .models import SceneError

COLUMNS = ("id", "type", "x", "y", "z", "vx", "vy", "vz", "v_wallforce")
WALL_FORCE_COLUMN = "v_wallforce"
FLOAT_FORMAT = "%.10g"  # LAMMPS' dump_modify format float, the same in every model's dump
RERUN = "rerun its impact with --trajectory EVERY (e.g. --trajectory 200) to write one"


class TrajectoryError(SceneError):
    """A trajectory that cannot be written or read as asked; the message says why."""


@dataclass(frozen=True)
class TrajectoryRequest:
    """Write the sites every `every` steps (a multiple of the scene's sample_every) to `path`."""

    every: int
    path: Path


@dataclass
class TrajectorySites:
    """What a model's trajectory holds, kept in the record's .npz.

    reference: (N, 2) the undeformed sites in the dump's id order (id k+1 = row k), model
    length unit; triangles: (K, 3) 0-based site indices, each triangle counter-clockwise in
    the reference, over which a strain is measured; kind: what the sites are, in words;
    frames: how many frames the dump holds; every: steps between them; masses: (N,) the mass
    each site carries, in the model's mass unit (None: 1 each, the lattice's m).
    """

    reference: np.ndarray
    triangles: np.ndarray
    kind: str
    frames: int = 0
    every: int = 0
    masses: np.ndarray | None = None


def dump_beside(record, record_path):
    """The dump beside the record (an ImpactRecord) read from `record_path`; TrajectoryError,
    saying how to get one, if the record has none or its file is missing."""
    name = record.outputs.get("trajectory")
    if name is None:
        raise TrajectoryError(f"{record_path}: the record has no trajectory: {RERUN}")
    path = Path(record_path).with_name(name)
    if not path.is_file():
        raise TrajectoryError(f"{record_path}: its trajectory {path} is missing: {RERUN}")
    return path


def frame_steps(steps, every):
    """The steps at which a run of `steps` steps writes a frame: 0, every, 2 every, ..., steps."""
    written = list(range(0, steps + 1, every))
    if written[-1] != steps:
        written.append(steps)
    return written


def check_every(every, sample_every, max_steps=None):
    """Raise TrajectoryError unless `every` is a positive multiple of sample_every (the steps at
    which every model checks its state, and so may write a frame), and no more than max_steps."""
    if not (isinstance(every, int) and not isinstance(every, bool) and every >= 1):
        raise TrajectoryError(f"--trajectory must be a positive integer (steps between frames), got {every!r}")
    if max_steps is not None and every > max_steps:
        raise TrajectoryError(f"--trajectory {every} is more steps between frames than the run may take "
                              f"(max_steps = {max_steps})")
    if every % sample_every:
        raise TrajectoryError(f"--trajectory {every} must be a multiple of the sample interval "
                              f"({sample_every} steps), where every model looks at its state")


# id type x y z vx vy vz v_wallforce, with type 1 and z = vz = 0
_SITE_LINE = f"%d 1 {FLOAT_FORMAT} {FLOAT_FORMAT} 0 {FLOAT_FORMAT} {FLOAT_FORMAT} 0 {FLOAT_FORMAT}\n"


class DumpWriter:
    """Frames of one run written one by one, in COLUMNS' layout (models B and L).

    box: ((xlo, xhi), (ylo, yhi)) the box every frame reports (the readers need one; the
    boundaries are fixed, so it only frames the picture).
    """

    def __init__(self, path, box):
        self.path = Path(path)
        self.box = box
        self.frames = 0
        self._handle = self.path.open("w")
        self._last_step = None

    def write(self, step, positions, velocities, wall_force):
        """One frame: positions and velocities (N, 2), wall_force (N,), at time step `step`.
        A step written already is skipped (the last frame may fall on a multiple of every)."""
        if step == self._last_step:
            return
        n = len(positions)
        (xlo, xhi), (ylo, yhi) = self.box
        header = (f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{n}\nITEM: BOX BOUNDS ff ff pp\n"
                  f"{xlo:.10g} {xhi:.10g}\n{ylo:.10g} {yhi:.10g}\n-0.5 0.5\nITEM: ATOMS {' '.join(COLUMNS)}\n")
        values = np.column_stack((np.arange(1, n + 1), positions, velocities, wall_force)).ravel().tolist()
        self._handle.write(header + (_SITE_LINE * n) % tuple(values))  # 2x np.savetxt's speed
        self.frames += 1
        self._last_step = step

    def close(self):
        self._handle.close()


def box_around(positions, radius):
    """A box for the dump: the disk's frame-0 sites with half a radius around them, and room
    below down to the wall."""
    low, high = positions.min(axis=0), positions.max(axis=0)
    margin = 0.5 * radius
    return (float(low[0] - margin), float(high[0] + margin)), (float(min(low[1], 0.0) - margin),
                                                                float(high[1] + margin))


def read_frames(path):
    """(steps, table (frames, N, len(COLUMNS))) of a dump in COLUMNS' layout: a plain NumPy
    reader for tests and the movie (the analysis reads dumps with MDAnalysis)."""
    steps, tables = [], []
    with Path(path).open() as handle:
        while True:
            line = handle.readline()
            if not line:
                break
            if not line.startswith("ITEM: TIMESTEP"):
                raise TrajectoryError(f"{path}: expected 'ITEM: TIMESTEP', got {line.strip()!r}")
            steps.append(int(handle.readline()))
            handle.readline()
            n = int(handle.readline())
            for _ in range(4):
                handle.readline()
            columns = handle.readline().split()[2:]
            if tuple(columns) != COLUMNS:
                raise TrajectoryError(f"{path}: columns {' '.join(columns)}, expected {' '.join(COLUMNS)}")
            rows = [handle.readline() for _ in range(n)]
            tables.append(np.array(" ".join(rows).split(), dtype=float).reshape(n, len(COLUMNS)))
    if not tables:
        raise TrajectoryError(f"{path}: no frames")
    return np.array(steps), np.stack(tables)
