"""The random isotropic network disk (`lattice: random`): no facets, no preferred direction.

A rim of points on the circle |r| = R itself at RIM_SPACING, turned by a seeded random angle,
so that the rim is smooth to about d0; then interior points with a minimum spacing, a saturated
Poisson-disk sample grown around the rim (Bridson's algorithm; scipy.stats.qmc.PoissonDisk
samples a box only and cannot start from the rim's points). Bonds are the
edges of the points' Delaunay triangulation (scipy.spatial.Delaunay), each with its initial
length as its rest length, so that the network starts stress-free.

No sliver is removed, because none forms (tested): the rim points lie on one circle, which holds
every interior point, so no triangle of three rim points is Delaunay; and a saturated sample
leaves no empty circle wider than MIN_SPACING, so every Delaunay edge is shorter than
2 MIN_SPACING and every triangle's smallest angle stays well above zero. An edge longer than
MAX_BOND is a build error (NetworkBuildError), never a silent long spring.

MIN_SPACING is chosen so that the disk has the triangular lattice's number density 2/sqrt(3) d0^-2,
so the same mass at the same R (how close: tests/test_random_network.py, docs/models.md).
"""

import math

import numpy as np

from ..models import SceneError
from .lattice import LatticeDisk, triangles_from_bonds

MIN_SPACING = 0.7375   # d0: the interior's minimum distance (the lattice's density, 2/sqrt(3) d0^-2)
RIM_SPACING = 1.0      # d0: the rim points' arc spacing, the lattice's spacing at the same density
MAX_BOND = 2.0         # d0: a longer Delaunay edge stops the build (a saturated sample has < 2 MIN_SPACING)
MAX_SEED = 2**31 - 1
CANDIDATES = 30        # Bridson's candidates per active point


class NetworkBuildError(SceneError):
    """A random network that cannot be built as asked (a long bond, a disk too small): bad input,
    so the command line answers it as it answers any impossible scene (one line, exit 2)."""


def check_seed(network_seed):
    if not isinstance(network_seed, (int, np.integer)) or isinstance(network_seed, bool) \
            or not 1 <= network_seed <= MAX_SEED:
        raise NetworkBuildError(f"network_seed must be an integer in 1 .. {MAX_SEED}, got {network_seed!r}")


def grow_saturated(first, spacing, rng, point, propose, fits, place, candidates=CANDIDATES):
    """Bridson's loop, shared by every sample: the points 0 .. first - 1 are active; from a
    random active point draw `candidates` at distances spacing .. 2 spacing (uniform in area);
    propose(trial) keeps those in the domain (or wraps them into it), fits(trial) says which keep
    the spacing from every point, place(p) adds the first that does and returns its index; a
    point with none is retired. Ends when none is active: the sample is saturated."""
    active = list(range(first))
    while active:
        pick = int(rng.integers(len(active)))
        distance = spacing * np.sqrt(rng.uniform(1.0, 4.0, candidates))
        angle = rng.uniform(0.0, 2.0 * math.pi, candidates)
        trial = propose(point(active[pick]) + np.column_stack((distance * np.cos(angle), distance * np.sin(angle))))
        fitting = fits(trial)
        if fitting.any():
            active.append(place(trial[int(np.argmax(fitting))]))
        else:
            active[pick] = active[-1]
            active.pop()


def neighbour_offsets():
    """The 5 x 5 cells around a cell of side spacing/sqrt(2): all that can hold a point closer than spacing."""
    di, dj = np.meshgrid(np.arange(-2, 3), np.arange(-2, 3), indexing="ij")
    return di.ravel(), dj.ravel()


def poisson_disk_in_circle(radius, fixed, spacing, rng, candidates=CANDIDATES):
    """Bridson's algorithm inside the circle |r| <= radius - spacing / 2 around the points
    `fixed` (K, 2) already placed: new points, each at least `spacing` from every other point,
    until no candidate fits (saturated). (N, 2) in d0; deterministic for a seeded rng."""
    limit = radius - 0.5 * spacing
    return poisson_disk_around(fixed, spacing, rng, (-radius, -radius), 2.0 * radius,
                               lambda trial: trial[np.hypot(trial[:, 0], trial[:, 1]) <= limit], candidates)


def poisson_disk_around(fixed, spacing, rng, origin, extent, inside, candidates=CANDIDATES):
    """Bridson's algorithm in the square of side `extent` from `origin` (its lower left corner),
    keeping the candidates inside(trial) keeps, around the points `fixed` already placed: the new
    points (N, 2), each at least `spacing` from every other."""
    cell = spacing / math.sqrt(2.0)   # at most one point per cell
    cells = int(math.ceil(extent / cell)) + 5
    grid = -np.ones((cells, cells), dtype=np.int64)
    points = np.zeros((len(fixed) + int(extent**2 / cell**2) + 1, 2))
    count = 0
    di, dj = neighbour_offsets()

    def cells_of(p):
        return (((p[..., 0] - origin[0]) / cell).astype(np.int64) + 2,
                ((p[..., 1] - origin[1]) / cell).astype(np.int64) + 2)

    def place(p):
        nonlocal count
        points[count] = p
        grid[cells_of(p)] = count
        count += 1
        return count - 1

    def fits(trial):
        ci, cj = cells_of(trial)
        near = grid[ci[:, None] + di, cj[:, None] + dj]                      # (k, 25)
        gaps = np.linalg.norm(points[np.maximum(near, 0)] - trial[:, None, :], axis=2)
        return np.all((near < 0) | (gaps >= spacing), axis=1)

    for p in np.asarray(fixed, dtype=float):
        place(p)
    grow_saturated(count, spacing, rng, lambda n: points[n], inside, fits, place, candidates)
    return points[len(fixed):count].copy()


def disk_points(radius, network_seed):
    """The random disk's points, (N, 2) in d0 about its centre: the rim first (on |r| = R,
    counter-clockwise from a seeded angle), then the interior, filled around the rim."""
    check_seed(network_seed)
    rng = np.random.default_rng(network_seed)
    rim_count = max(3, round(2.0 * math.pi * radius / RIM_SPACING))
    phase = rng.uniform(0.0, 2.0 * math.pi)
    angles = phase + 2.0 * math.pi * np.arange(rim_count) / rim_count
    rim = radius * np.column_stack((np.cos(angles), np.sin(angles)))
    interior = poisson_disk_in_circle(radius, rim, MIN_SPACING, rng)
    return np.vstack((rim, interior))


def delaunay_bonds(positions, max_bond=MAX_BOND):
    """The Delaunay edges (M, 2), each once (i < j, sorted), and their lengths (M,), d0;
    NetworkBuildError if one is longer than max_bond."""
    from scipy.spatial import Delaunay   # here: a run of the triangular lattice loads no SciPy

    triangulation = Delaunay(positions)
    simplices = triangulation.simplices
    edges = np.vstack((simplices[:, [0, 1]], simplices[:, [1, 2]], simplices[:, [2, 0]]))
    edges = np.unique(np.sort(edges, axis=1), axis=0)
    lengths = np.linalg.norm(positions[edges[:, 0]] - positions[edges[:, 1]], axis=1)
    if lengths.max() > max_bond:
        longest = int(np.argmax(lengths))
        raise NetworkBuildError(f"a Delaunay bond of {lengths[longest]:.3g} d0 (points {edges[longest].tolist()}) "
                                f"is longer than the {max_bond:g} d0 allowed: the sample left a hole")
    return edges.astype(np.int64), lengths


def build_random_disk(radius, network_seed):
    """The random network disk of `radius` (d0) for `network_seed`: a LatticeDisk with its
    Delaunay bonds' rest lengths, its points about the disk's centre. NetworkBuildError for a
    radius that leaves no interior."""
    if not isinstance(radius, (int, np.integer)) or radius < 3:
        raise NetworkBuildError(f"a random disk needs radius >= 3 d0 (an integer), got {radius!r}")
    positions = disk_points(int(radius), network_seed)
    bonds, lengths = delaunay_bonds(positions)
    return LatticeDisk(int(radius), positions, bonds, lengths)


def smallest_angles(positions, bonds):
    """The smallest angle of each triangle of the network's bonds, degrees (the sliver check)."""
    corners = positions[triangles_from_bonds(bonds, positions)]
    angles = []
    for k in range(3):
        a, b, c = corners[:, k], corners[:, (k + 1) % 3], corners[:, (k + 2) % 3]
        u, w = b - a, c - a
        cosine = np.sum(u * w, axis=1) / (np.linalg.norm(u, axis=1) * np.linalg.norm(w, axis=1))
        angles.append(np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0))))
    return np.min(angles, axis=0)
