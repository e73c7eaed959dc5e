"""The model A disk: triangular-lattice sites with |r| <= R d0 and nearest-neighbour bonds.

A site (i, j) sits at x = (i + j/2) d0, y = (sqrt(3)/2) j d0, so |r|^2 = (i^2 + i j + j^2) d0^2
is an integer and the disk is cut without rounding. One bond direction lies along x: the
rows of the lattice are parallel to the wall, and the lowest row is a short flat facet.
"""

from dataclasses import dataclass
import math

import numpy as np

# The three bond directions (the other three are their negatives).
BOND_STEPS = ((1, 0), (0, 1), (-1, 1))
SITE_AREA = math.sqrt(3.0) / 2.0  # d0^2 per site


@dataclass(frozen=True)
class LatticeDisk:
    """Sites (N, 2) in d0 centred on a site at the origin, bonds (M, 2) as 0-based index pairs;
    rest_lengths (M,) in d0, or None: every bond's rest length is d0 (the triangular lattice)."""

    radius: int
    positions: np.ndarray
    bonds: np.ndarray
    rest_lengths: np.ndarray | None = None

    @property
    def n_points(self):
        return len(self.positions)

    @property
    def rim_depth(self):
        """Distance from the centre down to the lowest site, d0."""
        return -float(self.positions[:, 1].min())

    @property
    def centre_height(self):
        """Height of the centre of mass above the lowest site at rest, d0, from which compressions
        are measured: rim_depth on the triangular lattice (its centre site is its centre of mass,
        to round-off), the mean height minus the lowest otherwise (a random network's centre of
        mass lies up to a few hundredths of d0 off the centre of its circle)."""
        if self.rest_lengths is None:
            return self.rim_depth
        return float(self.positions[:, 1].mean() - self.positions[:, 1].min())

    def coordination(self):
        """Bonds per site."""
        return np.bincount(self.bonds.ravel(), minlength=self.n_points)


def lattice_indices(radius):
    """Integer lattice coordinates (i, j) of every site with i^2 + i j + j^2 <= radius^2."""
    span = int(math.ceil(2 * radius / math.sqrt(3))) + 1
    i, j = np.meshgrid(np.arange(-2 * span, 2 * span + 1), np.arange(-span, span + 1), indexing="ij")
    inside = i * i + i * j + j * j <= radius * radius
    order = np.lexsort((i[inside], j[inside]))  # row by row, bottom to top
    return np.column_stack((i[inside][order], j[inside][order]))


def build_disk(radius, angle=0.0):
    """The model A disk of integer `radius` (d0), its lattice turned by `angle` degrees.

    angle = 0 puts a bond direction along the wall (a flat facet of 4 sites at the bottom
    for R = 20); angle = 30 puts a single site at the bottom. Counts and bonds do not change.
    """
    if not isinstance(radius, (int, np.integer)) or radius < 1:
        raise ValueError(f"radius must be a positive integer (d0), got {radius!r}")
    ij = lattice_indices(int(radius))
    index = {tuple(site): n for n, site in enumerate(ij.tolist())}
    bonds = [
        (n, index[(i + di, j + dj)])
        for n, (i, j) in enumerate(ij.tolist())
        for di, dj in BOND_STEPS
        if (i + di, j + dj) in index
    ]
    positions = np.column_stack((ij[:, 0] + 0.5 * ij[:, 1], (math.sqrt(3.0) / 2.0) * ij[:, 1]))
    if angle:
        turn = math.radians(angle)
        rotation = np.array([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]])
        positions = positions @ rotation.T
    return LatticeDisk(int(radius), positions, np.asarray(bonds, dtype=np.int64).reshape(-1, 2))


def bond_lengths(positions, bonds):
    """|r_i - r_j| of every bond, d0."""
    return np.linalg.norm(positions[bonds[:, 0]] - positions[bonds[:, 1]], axis=1)


def spring_energy(positions, bonds, spring_constant=1.0, rest_length=1.0):
    """Total spring energy sum kappa/2 (|r_i - r_j| - d0)^2, in kappa d0^2."""
    stretch = bond_lengths(positions, bonds) - rest_length
    return 0.5 * spring_constant * float(np.sum(stretch**2))


def triangles(disk):
    """Elementary triangles (T, 3) of the disk's network, each listed counter-clockwise."""
    return triangles_from_bonds(disk.bonds, disk.positions)


def triangles_from_bonds(bonds, positions):
    """Every three mutually bonded points (T, 3), ordered counter-clockwise at `positions`.

    A simply connected network of V points and E bonds has E - V + 1 of them.
    """
    pairs = np.asarray(bonds).tolist()
    neighbours = [set() for _ in range(len(positions))]
    for a, b in pairs:
        neighbours[a].add(b)
        neighbours[b].add(a)
    found = sorted({tuple(sorted((a, b, c))) for a, b in pairs for c in neighbours[a] & neighbours[b]})
    tris = np.asarray(found, dtype=np.int64).reshape(-1, 3)
    clockwise = signed_areas(positions, tris) < 0
    tris[clockwise] = tris[clockwise][:, [0, 2, 1]]
    return tris


def signed_areas(positions, tris):
    """Signed area of each triangle (positive when its corners run counter-clockwise)."""
    a, b, c = (positions[tris[:, k]] for k in range(3))
    ab, ac = b - a, c - a
    return 0.5 * (ab[:, 0] * ac[:, 1] - ab[:, 1] * ac[:, 0])


def rigid_residual(initial, final):
    """RMS distance (d0) of `final` from `initial` after the best rigid motion (Kabsch, 2D)."""
    p = initial - initial.mean(axis=0)
    q = final - final.mean(axis=0)
    u, _, vt = np.linalg.svd(q.T @ p)
    d = np.sign(np.linalg.det(u @ vt))
    rotation = u @ np.diag([1.0, d]) @ vt
    return float(np.sqrt(np.mean(np.sum((q - p @ rotation.T) ** 2, axis=1))))


def rigid_centre(initial, final):
    """Where the best rigid motion of `initial` onto `final` (Kabsch, 2D) takes the origin, (2,) d0:
    the centre of a deformed disk built about its centre, whatever it rolled or slid."""
    p_mean, q_mean = initial.mean(axis=0), final.mean(axis=0)
    u, _, vt = np.linalg.svd((final - q_mean).T @ (initial - p_mean))
    rotation = u @ np.diag([1.0, np.sign(np.linalg.det(u @ vt))]) @ vt
    return q_mean - rotation @ p_mean


def static_compression(disk, positions, seen_heights):
    """h (d0) of a disk pressed onto the wall in equilibrium at `positions`, `seen_heights` its
    sites' heights as the wall sees them: the rest distance from the centre down to the lowest
    site minus the loaded one. The triangular lattice's centre is its centre of mass and its
    centre site; a random network's is its circle's centre (which its rim points lie on), carried
    by the best rigid motion (rigid_centre): its centre of mass lies a few hundredths of d0 off
    it, so under a vertical load the disk rolls until that offset hangs below, and a distance
    from the centre of mass would count the roll as compression. The rolling circle keeps its
    centre R above the wall."""
    centre = rigid_centre(disk.positions, positions)
    return disk.rim_depth - (float(centre[1]) - float(np.min(seen_heights)))


def plastic_measures(disk, final_positions, tris=None):
    """How far the final network is from the undeformed disk.

    inverted_triangles  elementary triangles whose orientation flipped: a mass point went
                        through the opposite bond, a change the springs do not undo (the
                        flipped triangle has the same spring energy)
    max_bond_strain     largest |r - r0| / r0 over the bonds at the end of the run (r0: the
                        bond's rest length, d0 on the triangular lattice)
    shape_residual      RMS distance from the initial disk after the best rigid motion, d0
    tris: the disk's triangles(disk), if already known
    """
    tris = triangles(disk) if tris is None else tris
    flipped = int(np.sum(signed_areas(final_positions, tris) <= 0))
    lengths = bond_lengths(final_positions, disk.bonds)
    strain = np.abs(lengths - 1.0) if disk.rest_lengths is None else np.abs(lengths / disk.rest_lengths - 1.0)
    return {
        "inverted_triangles": flipped,
        "max_bond_strain": float(np.max(strain)),
        "shape_residual": rigid_residual(disk.positions, final_positions),
    }
