"""Points and bonds as a LAMMPS data file (atom_style bond): the disk that model A's deck reads, and
the final configuration beside every record (FILE.final.data, which MDAnalysis and OVITO read)."""

from pathlib import Path

import numpy as np


def write_configuration_data(path, configuration, title):
    """`configuration`'s final points and bonds as a LAMMPS data file (atom_style bond).

    configuration: a diskimpact.record.Configuration (final (N, 2), bonds (M, 2), radius);
    the box leaves room around the disk; ids are 1-based in point order.
    """
    positions = np.asarray(configuration.final, dtype=float)
    bonds = np.asarray(configuration.bonds, dtype=np.int64).reshape(-1, 2)
    write_lammps_data(path, positions, bonds, f"diskimpact {title}, {len(positions)} points",
                      configuration.radius)


def write_lammps_data(path, positions, bonds, header, radius):
    """Points (N, 2) and bonds (M, 2) as a LAMMPS data file, one atom and one bond type."""
    low = positions.min(axis=0) if len(positions) else np.zeros(2)
    high = positions.max(axis=0) if len(positions) else np.zeros(2)
    half_width = max(1.5 * radius + 5.0, float(np.max(np.abs(positions[:, 0]), initial=0.0)) + 1.0)
    lines = [
        f"LAMMPS data file: {header}",
        "",
        f"{len(positions)} atoms",
        f"{len(bonds)} bonds",
        "1 atom types",
        "1 bond types",
        "",
        f"{-half_width:.1f} {half_width:.1f} xlo xhi",
        f"{min(-2.0, float(low[1]) - 1.0):.1f} {max(2.0 * radius + 10.0, float(high[1]) + 1.0):.1f} ylo yhi",
        "-0.5 0.5 zlo zhi",
        "",
        "Masses",
        "",
        "1 1.0",
        "",
        "Atoms # bond",
        "",
    ]
    lines += [f"{n + 1} 1 1 {x:.15g} {y:.15g} 0.0" for n, (x, y) in enumerate(positions)]
    if len(bonds):
        lines += ["", "Bonds", ""]
        lines += [f"{n + 1} 1 {i + 1} {j + 1}" for n, (i, j) in enumerate(bonds)]
    Path(path).write_text("\n".join(lines) + "\n")
