"""The deformable target of an oblique impact (issue 22): a block of the spring network under the
disk, its surface at y = 0, its sides and bottom held.

A triangular block: rows at y = -k sqrt(3)/2 (k = 0 the surface, one bond direction along it, as
the disk's lowest row), each shifted by d0/2 from the one above, every site with |x| <= W/2, and
nearest-neighbour bonds at d0; the same density and spacing as the disk, so the same mass per
area. Its held sites: the outermost column on each side and the bottom row (they do not move;
their bonds to the rest hold the block). The disk meets every target site through V0 exp(-a r)
(diskimpact.network.target's interaction, benchmarks/target_surface.py for its decay a).
"""

from dataclasses import dataclass
import math

import numpy as np
from scipy.spatial import cKDTree

from ..models import SceneError

ROW = math.sqrt(3.0) / 2.0


@dataclass(frozen=True)
class TargetBlock:
    """Sites (N, 2) in d0 with the surface row at y = 0 and x centred on 0, bonds (M, 2) at rest
    lengths rest_lengths (None: d0), held (N,) bool: the sides' outermost sites and the bottom row."""

    width: float
    thickness: float
    positions: np.ndarray
    bonds: np.ndarray
    held: np.ndarray
    rest_lengths: np.ndarray | None = None   # None: every bond at d0 (the triangular block)

    @property
    def n_points(self):
        return len(self.positions)

    def absorbing(self, width):
        """(N,) bool: the moving sites within `width` (d0) of the held sides or bottom, a damped
        zone that takes the waves before they come back (none for width 0)."""
        x, y = self.positions.T
        near = (x - x.min() <= width) | (x.max() - x <= width) | (y - y.min() <= width)
        return near & ~self.held & (width > 0)

    def triangles(self):
        """(K, 3) site indices of the block's triangles, counter-clockwise: its Delaunay triangles
        whose three edges are all bonds (the triangular lattice's every cell; the random block's
        Delaunay triangulation is its bonds)."""
        from scipy.spatial import Delaunay

        cells = Delaunay(self.positions).simplices
        bonded = {tuple(b) for b in np.sort(self.bonds, axis=1).tolist()}
        keep = [all(tuple(sorted((int(c[i]), int(c[(i + 1) % 3])))) in bonded for i in range(3)) for c in cells]
        cells = cells[np.array(keep, bool)]
        a, b, c = (self.positions[cells[:, k]] for k in range(3))
        clockwise = (b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0] < 0
        cells[clockwise] = cells[clockwise][:, [0, 2, 1]]
        return cells.astype(np.int64)

    def surface(self):
        """Indices of the surface row (y = 0), left to right."""
        top = np.flatnonzero(self.positions[:, 1] > -1e-9)
        return top[np.argsort(self.positions[top, 0])]


def build_target(width, thickness):
    """The triangular block `width` x `thickness` (d0); SceneError for a block under 3 d0 either way."""
    if not (width >= 3 and thickness >= 3):
        raise SceneError(f"a target block needs width and thickness >= 3 d0, got {width:g} x {thickness:g}")
    rows = int(math.floor(thickness / ROW)) + 1
    half = 0.5 * width
    sites = []
    for k in range(rows):
        shift = 0.5 * (k % 2)
        first = math.ceil(-half - shift - 1e-9)
        last = math.floor(half - shift + 1e-9)
        sites += [(i + shift, -k * ROW) for i in range(first, last + 1)]
    positions = np.array(sites, dtype=float)
    pairs = cKDTree(positions).query_pairs(1.0 + 1e-9, output_type="ndarray")
    bonds = np.sort(pairs, axis=1)
    bonds = bonds[np.lexsort((bonds[:, 1], bonds[:, 0]))].astype(np.int64)
    x, y = positions.T
    held = (y < y.min() + 1e-9) | (x < x.min() + 1.0 - 1e-9) | (x > x.max() - 1.0 + 1e-9)
    return TargetBlock(float(width), float(thickness), positions, bonds, held)


def build_random_target(width, thickness, network_seed):
    """The random network's block (the random disk's rule, docs/models.md): rows of points 1 d0
    apart on its four edges (the surface y = 0, the bottom, the sides: smooth and sliver-free edges,
    as the disk's rim), a saturated Poisson-disk interior at least MIN_SPACING / 2 inside them, its
    Delaunay bonds at their initial lengths; its side columns and bottom row held. The same seed
    gives the same block. SceneError for a block under 3 d0 either way."""
    from .random_network import MIN_SPACING, check_seed, delaunay_bonds, poisson_disk_around

    if not (width >= 3 and thickness >= 3):
        raise SceneError(f"a target block needs width and thickness >= 3 d0, got {width:g} x {thickness:g}")
    check_seed(network_seed)
    rng = np.random.default_rng(network_seed)
    half = 0.5 * width
    across = np.arange(math.ceil(-half - 1e-9), math.floor(half + 1e-9) + 1, dtype=float)
    depth = np.arange(1, int(math.floor(thickness + 1e-9)), dtype=float)
    bottom = -depth[-1] - 1.0 if len(depth) else -thickness
    surface = np.column_stack((across, np.zeros_like(across)))
    floor = np.column_stack((across, np.full_like(across, bottom)))
    sides = np.vstack([np.column_stack((np.full_like(depth, x), -depth)) for x in (across[0], across[-1])])
    fixed = np.vstack((surface, floor, sides))
    inset = 0.5 * MIN_SPACING
    low, high = (across[0] + inset, bottom + inset), (across[-1] - inset, -inset)
    extent = max(across[-1] - across[0], -bottom)

    def inside(trial):
        keep = (trial[:, 0] >= low[0]) & (trial[:, 0] <= high[0]) & (trial[:, 1] >= low[1]) & (trial[:, 1] <= high[1])
        return trial[keep]

    interior = poisson_disk_around(fixed, MIN_SPACING, rng, (across[0], bottom), extent, inside)
    positions = np.vstack((fixed, interior))
    bonds, lengths = delaunay_bonds(positions)
    x, y = positions.T
    held = (y < bottom + 1e-9) | (x < across[0] + 1e-9) | (x > across[-1] - 1e-9)
    return TargetBlock(float(width), float(thickness), positions, bonds, held, lengths)


def wave_return_time(block, longitudinal_speed, contact_x=0.0):
    """The soonest a wave from the contact at (contact_x, 0) comes back there after reflecting at the
    block's held sides or bottom, at the longitudinal speed (d0 per lattice time): twice the
    distance to the nearest of them."""
    x, y = block.positions.T
    nearest = min(x.max() - contact_x, contact_x - x.min(), -y.min())
    return 2.0 * nearest / longitudinal_speed


def interaction(disk_positions, target_positions, decay, strength, cutoff, tree=None):
    """(energy, forces (N, 2) on the disk's sites) of sum V0 (exp(-a r) - exp(-a r_c)) over every
    disk-target pair closer than the cutoff r_c (shifted to zero there, as LAMMPS' pair_modify
    shift yes makes it); kappa d0^2 and kappa d0. tree: cKDTree(target_positions), if made already."""
    tree = cKDTree(target_positions) if tree is None else tree
    pairs = cKDTree(disk_positions).query_ball_tree(tree, cutoff)
    forces = np.zeros_like(disk_positions)
    energy = 0.0
    for i, near in enumerate(pairs):
        if not near:
            continue
        d = disk_positions[i] - target_positions[near]
        r = np.hypot(d[:, 0], d[:, 1])
        boltzmann = strength * np.exp(-decay * r)
        energy += float(np.sum(boltzmann - strength * math.exp(-decay * cutoff)))
        forces[i] = np.sum((decay * boltzmann / r)[:, None] * d, axis=0)
    return energy, forces


def start_lift(disk_positions, target_positions, decay, strength, cutoff, energy):
    """The height (d0) of the disk's lowest site above the surface where the interaction energy of
    the disk with the block is `energy` (kappa d0^2; the flat wall's gap_tolerance m v^2/2 per
    site, summed), by bisection; `disk_positions` with the lowest site at y = 0."""
    low, high = 0.0, cutoff
    tree = cKDTree(target_positions)
    for _ in range(60):
        middle = 0.5 * (low + high)
        lifted = disk_positions + np.array([0.0, middle])
        if interaction(lifted, target_positions, decay, strength, cutoff, tree)[0] > energy:
            low = middle
        else:
            high = middle
    return high
