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
import math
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


def disk_sites(record, sites):
    """How many of a trajectory's `sites` (its dump's, in id order) are the disk's: all of them, or
    on a target block the first n_points (the block's follow them,
    diskimpact.network.network_model.block_trajectory)."""
    if record.params.get("target", "wall") == "wall":
        return sites
    return int(record.settings["n_points"])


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
    """(steps, table (frames, N, len(COLUMNS))) of a dump in COLUMNS' layout, every line checked
    (a plain NumPy reader for tests and the movie; the analysis reads dumps with MDAnalysis).

    TrajectoryError, in one line naming the file, the frame and what is wrong, for anything
    else: a file that cannot be read as text, a frame cut short, a header out of place, a count
    or a number that is none, a non-finite number, ids not 1..N in order, frames of different
    sizes or with steps that do not increase.
    """
    steps, tables = [], []
    try:
        with Path(path).open(encoding="ascii") as handle:  # LAMMPS' text dump, ours too
            while True:
                line = handle.readline()
                if not line:
                    break
                step, table = _frame(handle, line, len(steps))
                if tables and table.shape != tables[0].shape:
                    raise _DumpProblem(f"frame {len(steps)}: {len(table)} sites, frame 0 has {len(tables[0])}")
                if steps and step <= steps[-1]:
                    raise _DumpProblem(f"frame {len(steps)}: step {step} after step {steps[-1]}")
                steps.append(step)
                tables.append(table)
    except (OSError, UnicodeDecodeError) as error:
        raise TrajectoryError(f"{path}: not a readable dump ({getattr(error, 'strerror', None) or error})") from None
    except _DumpProblem as problem:
        raise TrajectoryError(f"{path}: {problem}") from None
    if not tables:
        raise TrajectoryError(f"{path}: no frames")
    return np.array(steps), np.stack(tables)


class _DumpProblem(Exception):
    """What is wrong where in a dump (read_frames adds the file's name)."""


def _frame(handle, first, number):
    """(step, table (N, len(COLUMNS))) of the frame whose first line is `first`; _DumpProblem
    naming the frame (its index `number`) and the line unless it is in COLUMNS' layout."""
    where = f"frame {number}"

    def line(what):
        text = handle.readline()
        if not text:
            raise _DumpProblem(f"{where}: cut short before {what}")
        return text.strip()

    def expect(text, header, whole=True):
        if not (text == header if whole else text.startswith(header + " ")):
            raise _DumpProblem(f"{where}: expected '{header}', got {text[:40]!r}")

    expect(first.strip(), "ITEM: TIMESTEP")
    step = _count(line("its step"), f"{where}: the step", 0)
    expect(line("its number of atoms"), "ITEM: NUMBER OF ATOMS")
    n = _count(line("its number of atoms"), f"{where}: the number of atoms", 1)
    expect(line("its box"), "ITEM: BOX BOUNDS", whole=False)
    for axis in "xyz":
        _bounds(line(f"its {axis} bounds"), f"{where}: the box's {axis} bounds")
    header = line("its columns")
    expect(header, "ITEM: ATOMS", whole=False)
    if tuple(header.split()[2:]) != COLUMNS:
        raise _DumpProblem(f"{where}: columns {header[12:60]!r}, expected {' '.join(COLUMNS)}")
    rows = [line(f"site {k + 1} of {n}").split() for k in range(n)]
    if any(len(row) != len(COLUMNS) for row in rows):
        k = next(k for k, row in enumerate(rows) if len(row) != len(COLUMNS))
        raise _DumpProblem(f"{where}: site line {k + 1} has {len(rows[k])} numbers, not {len(COLUMNS)}")
    try:
        table = np.array(rows, dtype=float)
    except ValueError:
        k = next(k for k, row in enumerate(rows) if not all(_is_number(word) for word in row))
        raise _DumpProblem(f"{where}: site line {k + 1} holds something that is not a number") from None
    if not np.all(np.isfinite(table)):
        raise _DumpProblem(f"{where}: a site's {COLUMNS[int(np.argwhere(~np.isfinite(table))[0][1])]} is not finite")
    if not np.array_equal(table[:, 0], np.arange(1, n + 1)):
        raise _DumpProblem(f"{where}: the ids are not 1..{n} in order")
    return step, table


def _count(text, what, low):
    """The integer `text` (>= low); _DumpProblem saying `what` it should be otherwise."""
    try:
        value = int(text)
    except ValueError:
        value = None
    if value is None or value < low:
        raise _DumpProblem(f"{what} must be an integer >= {low}, got {text[:40]!r}")
    return value


def _is_number(word):
    try:
        float(word)
    except ValueError:
        return False
    return True


def _bounds(text, what):
    """(low, high) of a box line 'low high'; _DumpProblem saying `what` they should be otherwise."""
    try:
        low, high = (float(word) for word in text.split())
    except ValueError:
        low = high = math.nan
    if not (math.isfinite(low) and math.isfinite(high) and low < high):
        raise _DumpProblem(f"{what} must be two finite numbers low < high, got {text[:40]!r}")
    return low, high
