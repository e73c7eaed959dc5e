"""Points and bonds as a LAMMPS data file (atom_style bond): the disk that model A's deck reads, and
the final configuration beside every record (FILE.final.data, which MDAnalysis and OVITO read);
read_lammps_data reads one back, every line checked."""

from dataclasses import dataclass
import math
from pathlib import Path

import numpy as np

HEADER_COUNTS = ("atoms", "bonds", "atom types", "bond types")
BOX_AXES = ("xlo xhi", "ylo yhi", "zlo zhi")
SECTION_COLUMNS = {"Masses": 2, "Bond Coeffs": 3, "Atoms": 6, "Bonds": 4}  # atom_style bond: id molecule type x y z
EXTRA_COLUMNS = {"Atoms": 3, "Bond Coeffs": 2}   # image flags; class2's r0 K2 K3 K4 against harmonic's K r0


class DataFileError(ValueError):
    """A LAMMPS data file that cannot be read as one; the message names the file and the line."""


@dataclass
class LammpsData:
    """What a data file holds: positions (N, 2) x, y in the order of the atoms' ids, bonds (M, 2)
    0-based point indices in the order of the bonds' ids, box ((xlo, xhi), (ylo, yhi), (zlo, zhi))."""

    positions: np.ndarray
    bonds: np.ndarray
    box: tuple


def write_configuration_data(path, configuration, title):
    """`configuration`'s final points and bonds as a LAMMPS data file (atom_style bond).

    configuration: a diskimpact.record.Configuration (final (N, 2), bonds (M, 2), radius);
    the box leaves room around the disk; ids are 1-based in point order.
    """
    positions = np.asarray(configuration.final, dtype=float)
    bonds = np.asarray(configuration.bonds, dtype=np.int64).reshape(-1, 2)
    write_lammps_data(path, positions, bonds, f"diskimpact {title}, {len(positions)} points",
                      configuration.radius)


def write_lammps_data(path, positions, bonds, header, radius, springs=None):
    """Points (N, 2) and bonds (M, 2) as a LAMMPS data file, one atom type; springs: see lammps_data_text."""
    Path(path).write_text(lammps_data_text(positions, bonds, header, radius, springs))


def lammps_data_text(positions, bonds, header, radius, springs=None):
    """The text of write_lammps_data's file. springs: None (one bond type, no coefficients: the
    deck or the reader sets them) or (types (M,) 1-based, the coefficients of each type, the bond
    style), written as the `Bond Coeffs # style` section that the deck's bond_style reads with the
    data file (harmonic: K r0; class2: r0 K2 K3 K4)."""
    low = positions.min(axis=0) if len(positions) else np.zeros(2)
    high = positions.max(axis=0) if len(positions) else np.zeros(2)
    half_width = max(1.5 * radius + 5.0, float(np.max(np.abs(positions[:, 0]), initial=0.0)) + 1.0)
    lines = [
        f"LAMMPS data file: {header}",
        "",
        f"{len(positions)} atoms",
        f"{len(bonds)} bonds",
        "1 atom types",
        f"{1 if springs is None else len(springs[1])} bond types",
        "",
        f"{-half_width:.1f} {half_width:.1f} xlo xhi",
        f"{min(-2.0, float(low[1]) - 1.0):.1f} {max(2.0 * radius + 10.0, float(high[1]) + 1.0):.1f} ylo yhi",
        "-0.5 0.5 zlo zhi",
        "",
        "Masses",
        "",
        "1 1.0",
        "",
    ]
    if springs is not None:
        lines += [f"Bond Coeffs # {springs[2]}", ""]
        lines += [f"{n} " + " ".join(repr(float(c)) for c in coefficients) for n, coefficients in enumerate(springs[1], 1)]
        lines += [""]
    lines += ["Atoms # bond", ""]
    # as Python numbers (tolist), which format four times faster than numpy's, to the same text
    points = np.asarray(positions, dtype=float).tolist()
    lines += [f"{n} 1 1 {x:.15g} {y:.15g} 0.0" for n, (x, y) in enumerate(points, 1)]
    if len(bonds):
        lines += ["", "Bonds", ""]
        types = [1] * len(bonds) if springs is None else np.asarray(springs[0], dtype=np.int64).tolist()
        lines += [f"{n} {t} {i} {j}" for n, (t, (i, j))
                  in enumerate(zip(types, (np.asarray(bonds, dtype=np.int64) + 1).tolist()), 1)]
    return "\n".join(lines) + "\n"


def read_lammps_data(path):
    """The LammpsData of a data file in write_lammps_data's layout (atom_style bond, one atom and
    one bond type, image flags allowed); DataFileError in one line naming the file, the line and
    what is wrong: not ASCII text, a header line or section it does not know, a count or a box
    that is none, a section whose lines do not match its count, an atom outside the box, ids not
    each of 1..N once, a bond to an atom that does not exist."""
    path = Path(path)
    try:
        lines = path.read_text(encoding="ascii").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise DataFileError(f"{path}: not a readable LAMMPS data file ({getattr(error, 'strerror', None) or error})") from None
    try:
        header, sections = _split(lines)
        return _contents(header, sections)
    except _DataProblem as problem:
        raise DataFileError(f"{path}: {problem}") from None


class _DataProblem(Exception):
    """What is wrong where in a data file (read_lammps_data adds the file's name)."""


def _split(lines):
    """({keyword: (line number, words)} of the header, {section: [(line number, words)]})."""
    header, sections, current = {}, {}, None
    for number, text in enumerate(lines[1:], 2):  # the first line is the title
        words = text.split("#", 1)[0].split()
        if not words:
            continue
        name = " ".join(words)
        if name in SECTION_COLUMNS:
            if name in sections:
                raise _DataProblem(f"line {number}: a second {name} section")
            current = sections[name] = []
        elif current is not None:
            current.append((number, words))
        else:
            keyword = _header_keyword(words)
            if keyword is None:
                raise _DataProblem(f"line {number}: {text.strip()[:40]!r} is no header line this reader knows")
            if keyword in header:
                raise _DataProblem(f"line {number}: a second '{keyword}' line")
            header[keyword] = (number, words)
    return header, sections


def _header_keyword(words):
    """The keyword of a header line ('atoms' of 'N atoms', 'xlo xhi' of 'LOW HIGH xlo xhi'), or None."""
    counts = [keyword for keyword in HEADER_COUNTS if words[1:] == keyword.split()]
    axes = [axis for axis in BOX_AXES if len(words) == 4 and words[2:] == axis.split()]
    return (counts + axes + [None])[0]


def _contents(header, sections):
    """The LammpsData of a split file, its counts, box, ids and bonds checked."""
    counts = {keyword: _integer(*header[keyword], 0) if keyword in header else 0 for keyword in HEADER_COUNTS}
    missing = [keyword for keyword in ("atoms", *BOX_AXES) if keyword not in header]
    if missing:
        raise _DataProblem(f"the header lacks its '{missing[0]}' line")
    box = tuple(_bounds(*header[axis]) for axis in BOX_AXES)
    checked = [("Atoms", counts["atoms"]), ("Bonds", counts["bonds"]), ("Masses", counts["atom types"])]
    if "Bond Coeffs" in sections:
        checked.append(("Bond Coeffs", counts["bond types"]))
    for name, count in checked:
        found = sections.get(name, [])
        if len(found) != count:
            raise _DataProblem(f"{name}: {len(found)} lines, the header says {count}")
        allowed = {SECTION_COLUMNS[name], SECTION_COLUMNS[name] + EXTRA_COLUMNS.get(name, 0)}
        for number, words in found:
            if len(words) not in allowed:
                raise _DataProblem(f"line {number}: {len(words)} fields, a line of {name} has {SECTION_COLUMNS[name]}")
    atoms = _table(sections["Atoms"], (int, int, int, float, float, float))
    bonds = _table(sections.get("Bonds", []), (int, int, int, int))
    _check_ids(atoms, "Atoms", counts["atoms"])
    _check_ids(bonds, "Bonds", counts["bonds"])
    for name, rows, column, types in (("Atoms", atoms, 2, counts["atom types"]), ("Bonds", bonds, 1, counts["bond types"]),
                                      ("Masses", _table(sections["Masses"], (int, float)), 0, counts["atom types"])):
        if any(not 1 <= row[column] <= types for row in rows):
            raise _DataProblem(f"{name}: a type that is not one of 1..{types}")
    positions = np.array([row[3:5] for row in sorted(atoms)], dtype=float).reshape(-1, 2)
    for (number, _), row in zip(sections["Atoms"], atoms):
        outside = [axis for axis, value, (low, high) in zip("xyz", row[3:6], box) if not low <= value <= high]
        if outside:
            raise _DataProblem(f"line {number}: atom {row[0]} is outside the box in {outside[0]}")
    pairs = np.array([row[2:4] for row in sorted(bonds)], dtype=np.int64).reshape(-1, 2)
    if pairs.size and not (pairs.min() >= 1 and pairs.max() <= counts["atoms"]):
        raise _DataProblem(f"Bonds: a bond joins an atom that is not one of 1..{counts['atoms']}")
    return LammpsData(positions, pairs - 1, box)


def _integer(number, words, low):
    try:
        value = int(words[0])
    except ValueError:
        value = None
    if value is None or value < low:
        raise _DataProblem(f"line {number}: {words[0][:20]!r} is not a count")
    return value


def _bounds(number, words):
    try:
        low, high = float(words[0]), float(words[1])
    except ValueError:
        low = high = math.nan
    if not (math.isfinite(low) and math.isfinite(high) and low < high):
        raise _DataProblem(f"line {number}: the box bounds must be two finite numbers low < high")
    return low, high


def _table(lines, kinds):
    """The rows of a section's lines as tuples of `kinds` (extra fields, image flags, dropped)."""
    rows = []
    for number, words in lines:
        try:
            row = tuple(kind(word) for kind, word in zip(kinds, words))
        except ValueError:
            raise _DataProblem(f"line {number}: a field is not a number of its kind") from None
        if not all(math.isfinite(value) for value in row):
            raise _DataProblem(f"line {number}: a number is not finite")
        rows.append(row)
    return rows


def _check_ids(rows, name, count):
    if sorted(row[0] for row in rows) != list(range(1, count + 1)):
        raise _DataProblem(f"{name}: the ids are not each of 1..{count} once")
