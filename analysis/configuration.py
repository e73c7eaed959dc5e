"""The final configuration of a model A run, read through MDAnalysis from the deck's data file."""

from pathlib import Path

import numpy as np

from diskimpact.lattice import signed_areas, triangles_from_bonds
from diskimpact.record import load_record


def read_final_configuration(record_path):
    """(record, final xy (N, 2), initial xy (N, 2), bonds (M, 2)) of a model A record.

    Final positions and bonds come from the LAMMPS data file the deck wrote (MDAnalysis);
    initial positions from the .npz time series; everything ordered by atom id.
    """
    import MDAnalysis as mda

    record_path = Path(record_path)
    record = load_record(record_path)
    if record.model != "A":
        raise ValueError(f"{record_path}: only model A writes a final configuration")
    universe = mda.Universe(str(record_path.parent / record.outputs["final_data"]), format="DATA",
                            atom_style="id resid type x y z")
    order = np.argsort(universe.atoms.ids)
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    final = universe.atoms.positions[order, :2].astype(float)
    bonds = rank[universe.bonds.to_indices()]
    initial = np.load(record_path.parent / record.outputs["series"])["initial_positions"]
    return record, final, initial, bonds


def inverted_corners(initial, final, bonds):
    """Indices of the points that are corners of a triangle whose orientation flipped."""
    tris = triangles_from_bonds(bonds, initial)
    return np.unique(tris[signed_areas(final, tris) <= 0].ravel())
