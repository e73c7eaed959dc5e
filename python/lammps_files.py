"""Files the model A deck reads: the disk as a LAMMPS data file, and the wall potential table."""

import math
from pathlib import Path

import numpy as np

from . import defaults
from .lammps_data import write_lammps_data


def write_disk_data(path, disk):
    """Write `disk` (a LatticeDisk) as a LAMMPS data file (atom_style bond).

    The disk sits with its lowest site on y = 0; the deck lifts it to its start gap. The box
    leaves room for a flattened disk (x) and for the rebound (y); boundaries are fixed, so a
    point that leaves it stops the run with "Lost atoms".
    """
    positions = disk.positions + np.array([0.0, disk.rim_depth])
    write_lammps_data(path, positions, disk.bonds,
                      f"diskimpact model A disk, R = {disk.radius} d0, {disk.n_points} mass points", disk.radius)


def wall_table_keyword(wall_decay, wall_strength):
    """Section name of the table for V0 exp(-a y); the deck builds the same name from -var a, V0."""
    return f"EXP_a{wall_decay:.6g}_V{wall_strength:.6g}"


def write_wall_table(path, wall_decay, wall_strength,
                     points=defaults.WALL_TABLE_POINTS, cutoff=defaults.WALL_TABLE_RANGE):
    """Write V0 exp(-a r) and its force a V0 exp(-a r) on `points` distances r in [0, cutoff] d0.

    LAMMPS shifts the energy to zero at the cutoff; at a = 100/d0 the shift is V0 e^-100.
    LAMMPS interpolates energy and force linearly and separately, so the energy it reports is
    off by about (a dr)^2 / 8 of the local wall energy (dr = cutoff / points): 3e-4 at 2001
    points, which showed as a 2.6e-5 energy "drift" of a small disk although the COR agreed
    with the exact exponential to 4e-7. At 8001 points both errors are 16 times smaller and
    the run costs the same.
    """
    r = np.linspace(0.0, cutoff, points)
    with np.errstate(over="ignore"):
        energy = wall_strength * np.exp(-wall_decay * r)
        force = wall_decay * energy
        slopes = -wall_decay * force[[0, -1]]
    if not (np.all(np.isfinite(force)) and np.all(np.isfinite(slopes))):
        raise ValueError(f"the wall table of a = {wall_decay:g} / d0, V0 = {wall_strength:g} does not fit "
                         "in floating point")
    header = [
        f"# diskimpact wall potential V0 exp(-a r), V0 = {wall_strength:g}, a = {wall_decay:g} / d0",
        "",
        wall_table_keyword(wall_decay, wall_strength),
        f"N {points} FP {slopes[0]:.17g} {slopes[1]:.17g}",
        "",
    ]
    rows = [f"{n + 1} {ri:.17g} {ei:.17g} {fi:.17g}" for n, (ri, ei, fi) in enumerate(zip(r, energy, force))]
    Path(path).write_text("\n".join(header + rows) + "\n")


THERMAL_MARGIN = 3.0  # d0 per sqrt(T/T0); a rim point's thermal dips reach about 2 sqrt(T) d0


def gap_for(impact_velocity, wall_decay, wall_strength, tolerance, temperature=0.0):
    """Start gap g (d0): V0 exp(-a g) = tolerance * m v^2 / 2 per mass point (m = 1), plus
    THERMAL_MARGIN sqrt(T) so that no thermal excursion reaches the wall before the impact."""
    return (math.log(wall_strength / (tolerance * 0.5 * impact_velocity**2)) / wall_decay
            + THERMAL_MARGIN * math.sqrt(temperature))
