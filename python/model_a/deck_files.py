"""Files the model A deck reads: the disk as a LAMMPS data file, and the wall potential table."""

import hashlib
from pathlib import Path
import shlex

import numpy as np

from .. import defaults, lammps_data, units
from ..text_cache import cached_text
from .deck import deck_word

WALL_TABLE_POINTS = 8001            # linear table on [0, WALL_TABLE_RANGE] d0 (see write_wall_table)
WALL_TABLE_RANGE = 1.0              # d0; also the wall cutoff


def write_disk_data(path, disk, quartic=0.0):
    """Write `disk` (a LatticeDisk) as a LAMMPS data file (atom_style bond), its springs with the
    quartic coefficient k_b = `quartic` (kappa / d0^2; disk_springs).

    The disk sits with its lowest site on y = 0; the deck lifts it to its start gap. The box
    leaves room for a flattened disk (x) and for the rebound (y); boundaries are fixed, so a
    point that leaves it stops the run with "Lost atoms". The text is made once per checkout
    and disk (diskimpact.text_cache).
    """
    positions = disk.positions + np.array([0.0, disk.rim_depth])
    header = f"diskimpact model A disk, R = {disk.radius} d0, {disk.n_points} mass points"
    springs = disk_springs(disk, quartic)
    text = cached_text("disk-data", [_digest(positions), _digest(disk.bonds), _digest(springs[0]),
                                     repr(springs[1]), header, disk.radius],
                       lambda: lammps_data.lammps_data_text(positions, disk.bonds, header, disk.radius, springs),
                       lammps_data.__file__)
    Path(path).write_text(text)


def disk_springs(disk, quartic=0.0):
    """(bond types (M,), the coefficients of each type, the LAMMPS bond style) of `disk`'s springs
    V = kappa x^2/2 + k_b x^4/4 in the stretch x = r - r0, k_b = `quartic` (kappa / d0^2): one type
    at d0 for the triangular lattice, one per distinct rest length otherwise (disk.rest_lengths).

    k_b = 0: bond_style harmonic, E = K (r - r0)^2, coefficients (K, r0) with K = kappa/2.
    k_b > 0: bond_style class2, E = K2 x^2 + K3 x^3 + K4 x^4, coefficients (r0, K2, K3, K4) =
    (r0, kappa/2, 0, k_b/4)."""
    return spring_types(disk.rest_lengths, len(disk.bonds), units.LAMMPS_BOND_K, quartic)


def spring_types(rest_lengths, count, k, quartic):
    """(bond types (count,) from 1, the coefficients of each type, the bond style) of `count`
    springs of LAMMPS K = `k` (kappa/2) and quartic coefficient k_b = `quartic`, one type per
    distinct rest length (rest_lengths None: every spring at d0); see disk_springs."""
    if rest_lengths is None:
        types, lengths = np.ones(count, dtype=np.int64), [1.0]
    else:
        unique, inverse = np.unique(np.asarray(rest_lengths, dtype=float), return_inverse=True)
        types, lengths = inverse.astype(np.int64) + 1, [float(r0) for r0 in unique]
    if quartic == 0:
        return types, [(k, r0) for r0 in lengths], "harmonic"
    return types, [(r0, k, 0.0, quartic / 4.0) for r0 in lengths], BOND_STYLES[1]


BOND_STYLES = ("harmonic", "class2")   # the deck's -var bonds: harmonic springs, or with the quartic term


def _digest(array):
    """What tells `array` from any other: the sha256 of its bytes, its shape and its dtype."""
    array = np.ascontiguousarray(array)
    return [hashlib.sha256(array.tobytes()).hexdigest(), array.shape, array.dtype.str]


def target_data_text(disk, lift, block, stiffness_ratio, quartic=0.0, upstream=0.0, absorbing=None):
    """The data file of impact_target_A.lmp: the disk (atom type 1, molecule 1) with its lowest site
    `lift` d0 above the block's surface (y = 0), its centre at x = `upstream`, and the block (type 2, type 3 for its held
    sites and type 4 for its damped ones, `absorbing` (N,) bool; molecule 2); the disk's bond types (disk_springs) and the block's after them, its
    spring constant k_w = stiffness_ratio kappa, one type per rest length (d0 for the triangular block)."""
    absorbing = np.zeros(block.n_points, bool) if absorbing is None else absorbing
    disk_types, coefficients, style = disk_springs(disk, quartic)
    block_types, block_coefficients, _ = spring_types(block.rest_lengths, len(block.bonds),
                                                      stiffness_ratio * units.LAMMPS_BOND_K, stiffness_ratio * quartic)
    block_type = len(coefficients) + block_types
    points = disk.positions + np.array([upstream, disk.rim_depth + lift])
    everything = np.vstack((points, block.positions))
    low, high = everything.min(axis=0), everything.max(axis=0)
    lines = [f"LAMMPS data file: diskimpact model A disk, R = {disk.radius} d0, on a block "
             f"{block.width:g} x {block.thickness:g} d0, k_w/k_d = {stiffness_ratio:g}", "",
             f"{len(everything)} atoms", f"{len(disk.bonds) + len(block.bonds)} bonds", "4 atom types",
             f"{len(coefficients) + len(block_coefficients)} bond types", "",
             f"{low[0] - 1.0:.6f} {high[0] + 1.0:.6f} xlo xhi", f"{low[1] - 1.0:.6f} {high[1] + 10.0:.6f} ylo yhi",
             "-0.5 0.5 zlo zhi", "", "Masses", "", "1 1.0", "2 1.0", "3 1.0", "4 1.0", "",
             f"Bond Coeffs # {style}", ""]
    lines += [f"{n} " + " ".join(repr(float(c)) for c in values)
              for n, values in enumerate(list(coefficients) + block_coefficients, 1)]
    lines += ["", "Atoms # bond", ""]
    lines += [f"{n} 1 1 {x:.15g} {y:.15g} 0.0" for n, (x, y) in enumerate(points.tolist(), 1)]
    first = disk.n_points + 1
    lines += [f"{first + k} 2 {3 if held else 4 if damped else 2} {x:.15g} {y:.15g} 0.0"
              for k, ((x, y), held, damped) in enumerate(zip(block.positions.tolist(), block.held.tolist(),
                                                             absorbing.tolist()))]
    lines += ["", "Bonds", ""]
    bonds = [(int(t), int(i) + 1, int(j) + 1) for t, (i, j) in zip(disk_types, disk.bonds)]
    bonds += [(int(t), int(i) + first, int(j) + first) for t, (i, j) in zip(block_type, block.bonds)]
    lines += [f"{n} {t} {i} {j}" for n, (t, i, j) in enumerate(bonds, 1)]
    return "\n".join(lines) + "\n"


def wall_table_keyword(wall_decay, wall_strength):
    """Section name of the table for V0 exp(-a y); the deck builds the same name from -var a, V0."""
    return f"EXP_a{wall_decay:.6g}_V{wall_strength:.6g}"


def write_wall_table(path, wall_decay, wall_strength,
                     points=WALL_TABLE_POINTS, cutoff=WALL_TABLE_RANGE):
    """Write V0 exp(-a r) and its force a V0 exp(-a r) on `points` distances r in [0, cutoff] d0.

    LAMMPS shifts the energy to zero at the cutoff; at a = 100/d0 the shift is V0 e^-100.
    LAMMPS interpolates energy and force linearly and separately, so the energy it reports is
    off by about (a dr)^2 / 8 of the local wall energy (dr = cutoff / points): 3e-4 at 2001
    points, which showed as a 2.6e-5 energy "drift" of a small disk although the COR agreed
    with the exact exponential to 4e-7. At 8001 points both errors are 16 times smaller and
    the run costs the same. The text is made once per checkout (diskimpact.text_cache).
    """
    text = cached_text("wall-table", [wall_decay, wall_strength, points, cutoff],
                       lambda: _wall_table_text(wall_decay, wall_strength, points, cutoff), __file__)
    Path(path).write_text(text)


def _wall_table_text(wall_decay, wall_strength, points, cutoff):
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
    return "\n".join(header + rows) + "\n"


def prepare(settings, data, table):
    """Write the disk of `settings` (radius, lattice_angle, lattice, network_seed, wall_decay,
    table_points) to `data` and its wall to `table`; the lines that say so and how to run the deck
    on them with plain lmp (its -var v in lattice units: v/c times the network's c)."""
    from ..network import disks

    disk = disks.disk(settings)
    velocity = 0.1 * disks.constants(settings).sound_speed
    quartic = float(settings.get("bond_quartic", 0.0))
    write_disk_data(data, disk, quartic)
    wall_decay = settings["wall_decay"]
    write_wall_table(table, wall_decay, defaults.WALL_STRENGTH_RATIO * wall_decay, settings["table_points"])
    return [f"wrote {data} ({disk.n_points} points, {len(disk.bonds)} bonds) and {table}",
            f"run: lmp -in lammps_inputs/impact_A.lmp -var datafile {_deck_argument(data)} "
            f"-var tablefile {_deck_argument(table)} -var a {wall_decay!r} -var ntable {settings['table_points']} "
            + (f"-var bonds {BOND_STYLES[1]} " if quartic else "") +
            f"-var v {velocity!r}   # 0.1 c"]


def _deck_argument(path):
    """`path` as a shell word that the deck reads as one file name (quoted twice if it has a space)."""
    text = str(path)
    return shlex.quote(deck_word(text) if any(c.isspace() or c == '"' for c in text) else text)
