"""The final configuration of a run, read through MDAnalysis from the record's LAMMPS data file."""

from pathlib import Path

import numpy as np

from diskimpact.record.side_files import check_final_data, read_series

from .base import read_record


def read_final_configuration(record_path):
    """(record, final xy (N, 2), initial xy (N, 2), triangles (K, 3), radius) of a record.

    Final positions come from the LAMMPS data file written beside the record (MDAnalysis),
    initial positions, the network's triangles and the disk radius from its .npz; lengths in
    the model's length unit, points in the order of their ids. Both files are checked first
    (diskimpact.record.side_files): a bad one raises SideFileError, naming it and the field.
    """
    import MDAnalysis as mda

    record_path = Path(record_path)
    record = read_record(record_path)
    series = read_series(record_path, record)
    universe = mda.Universe(str(check_final_data(record_path, record, series)), format="DATA",
                            atom_style="id resid type x y z")
    order = np.argsort(universe.atoms.ids)
    final = universe.atoms.positions[order, :2].astype(float)
    return record, final, series["initial_positions"], series["triangles"], float(series["disk_radius"])


def signed_areas(positions, triangles):
    """Signed area of each triangle (positive when its corners run counter-clockwise)."""
    a, b, c = (positions[triangles[:, k]] for k in range(3))
    ab, ac = b - a, c - a
    return 0.5 * (ab[:, 0] * ac[:, 1] - ab[:, 1] * ac[:, 0])


def inverted_corners(final, triangles):
    """Indices of the points that are corners of a triangle whose orientation flipped.

    The triangles are stored counter-clockwise in the initial configuration."""
    return np.unique(triangles[signed_areas(final, triangles) <= 0].ravel())
