"""A network disk pressed quasi-statically onto the wall: what models A and L share of the static
contact law (diskimpact.static_law). Lattice units: m = kappa = d0 = 1.

Each load is an equilibrium of the disk under a uniform body force of total F (each site
carries F/N downward, the inertial load of a disk decelerated by the wall) balanced by the wall
V0 exp(-a y), V0 = a/2. The compression h is the rest distance from the centre of mass down to
the lowest site minus the loaded one (the seed's -u_r(R, 0), the centre of mass fixed), so the
wall's own softness is left out.

A Newton step solves the network's stiffness K plus the wall's curvature: K plus a unit spring
under each bottom-row site (positive definite) is factored once per disk (ContactSolver), and
a solve with the wall's curvature is that factor corrected on the coordinates within the
wall's reach (Woodbury). Model L's equilibrium (diskimpact.linear.equilibrium) is Newton's
method with it; model A's (diskimpact.model_a.minimize) takes Newton steps with it on its
nonlinear springs' forces, and LAMMPS minimize finishes.
"""

import tempfile

import numpy as np
from scipy import sparse
from scipy.sparse.linalg import splu
from scipy.spatial import cKDTree

from .. import defaults
from . import disks
from .springs import stiffness_matrix

CONTACT_SHARE = 1e-3  # a site is in contact while it carries this share of the largest site's wall force


def mirror_symmetric(positions):
    """Whether the sites (N, 2) are their own mirror image about x = 0 (to 1e-6 d0)."""
    distance, _ = cKDTree(positions).query(positions * np.array([-1.0, 1.0]))
    return bool(distance.max() < 1e-6)


def axis_sites(positions):
    """Two sites on the mirror axis x = 0, as far apart as the disk allows (lowest and highest)."""
    on_axis = np.flatnonzero(np.abs(positions[:, 0]) < 1e-9)
    if on_axis.size < 2:
        raise ValueError("the static solve needs a disk that is mirror-symmetric about x = 0 (lattice angle 0 or 30)")
    heights = positions[on_axis, 1]
    return on_axis[np.argmin(heights)], on_axis[np.argmax(heights)]


def pinned_sites(disk):
    """The two sites whose x the static law holds (0-based): on a mirror-symmetric disk the axis
    sites, whose u_x the symmetry makes zero anyway; otherwise (a random network, a turned
    lattice) its lowest and its highest site. A disk without that symmetry has its centre of mass
    off its rim's centre, so a vertical load on a frictionless wall would roll it until that offset
    hangs below (a finite rotation, to another contact); held at its top and bottom it is pressed
    as it stands, as an impact meets it, the two horizontal reactions balancing the load's small
    torque."""
    if mirror_symmetric(disk.positions):
        return axis_sites(disk.positions)
    heights = disk.positions[:, 1]
    return int(np.argmin(heights)), int(np.argmax(heights))


class ContactSolver:
    """Solves (K + diag(curvature on the y-coordinates)) s = r on the free coordinates of one
    disk: A = K + 1 on each bottom-row y-coordinate is factored once (sparse LU), and the
    difference from the wall's curvature, nonzero on the few coordinates within its reach and
    the bottom row, is a low-rank correction (Woodbury): s = z - W (I + E W_S)^-1 E z_S, with
    z = A^-1 r, W = A^-1 P the columns of those coordinates (kept) and E the difference.

    The horizontal translation and the rotation are K's null space; pinning u_x of two sites
    (pinned_sites: on a mirror-symmetric disk its axis sites, where the symmetry makes u_x zero;
    otherwise its lowest and highest, which hold it upright) removes both."""

    def __init__(self, disk):
        n = disk.n_points
        self.stiffness = stiffness_matrix(disk.positions, disk.bonds)   # the same at every height
        pinned = 2 * np.array(pinned_sites(disk))                         # their x-coordinates
        lowest = disk.positions[:, 1].min()
        self.spring = np.zeros(n)
        self.spring[disk.positions[:, 1] < lowest + 1e-9] = 1.0          # kappa / d0^2 under the bottom row
        self.free = np.setdiff1d(np.arange(2 * n), pinned)
        where = np.full(2 * n, -1)
        where[self.free] = np.arange(self.free.size)
        self.y_index = where[1::2]                                       # site -> its y in the free vector
        springs = np.zeros(2 * n)
        springs[1::2] = self.spring
        matrix = (self.stiffness + sparse.diags(springs)).tocsr()[self.free][:, self.free]
        self.factor = splu(matrix.tocsc())
        self.columns = {}

    def _column(self, index):
        if index not in self.columns:
            unit = np.zeros(self.free.size)
            unit[index] = 1.0
            self.columns[index] = self.factor.solve(unit)
        return self.columns[index]

    def solve(self, curvature, rhs):
        """s of (K + diag(curvature) on the sites' y) s = rhs, on the free coordinates."""
        difference = curvature - self.spring
        sites = np.flatnonzero(difference != 0)
        z = self.factor.solve(rhs)
        if sites.size == 0:
            return z
        coordinates = self.y_index[sites]
        w = np.column_stack([self._column(i) for i in coordinates])
        e = difference[sites]
        inner = np.eye(sites.size) + e[:, None] * w[coordinates]
        return z - w @ np.linalg.solve(inner, e * z[coordinates])


_SOLVERS = {}


def contact_solver(disk):
    """The ContactSolver of `disk`, kept for the next load of the same disk (the last two disks)."""
    key = (disk.n_points, hash(disk.positions.tobytes()), hash(disk.bonds.tobytes()))
    if key not in _SOLVERS:
        if len(_SOLVERS) >= 2:
            _SOLVERS.pop(next(iter(_SOLVERS)))
        _SOLVERS[key] = ContactSolver(disk)
    return _SOLVERS[key]


def facet_width(disk):
    """Width (d0) of the disk's lowest row of sites."""
    bottom = disk.positions[disk.positions[:, 1] < disk.positions[:, 1].min() + 1e-9, 0]
    return float(bottom.max() - bottom.min())


def contact(positions, wall_decay):
    """(sites in contact, their width d0) of an equilibrium."""
    y = positions[:, 1]
    push = np.where(y < 1.0, np.exp(-wall_decay * np.minimum(y, 1.0)), 0.0)
    touching = push > CONTACT_SHARE * push.max()
    x = positions[touching, 0]
    return int(touching.sum()), float(x.max() - x.min())


def circle_offsets(disk):
    """What the wall sees of each site of a triangular disk given a smooth rim (model L's rim_gap
    circle): a surface site (fewer than 6 bonds) is offset in height so that its gap above the
    lowest is that of the circle of radius R at its x, R -+ sqrt(R^2 - x^2) below and above the
    centre; the interior as it is.
    (N,) d0, added to a site's height in the wall's energy only. It separates the lattice's
    elasticity from its facets: the bottom facet's sites no longer share one height."""
    x, y = disk.positions[:, 0], disk.positions[:, 1]
    radius = float(disk.radius)
    surface = disk.coordination() < 6
    below = y < 0.0   # the circle's lower branch under the centre, its upper one above
    circle_gap = radius + np.where(below, -1.0, 1.0) * np.sqrt(np.maximum(radius**2 - x**2, 0.0))
    offsets = np.zeros(disk.n_points)
    offsets[surface] = circle_gap[surface] - (y[surface] - y.min())
    return offsets


def pressings(press_disk, settings, loads):
    """Per load F/(Y R) the equilibrium's columns of the static law's table, in load order.

    press_disk(disk, force, wall_decay, wall_strength, scratch[, offsets]) -> (positions, h (d0),
    iterations, residual (kappa d0), wall force (kappa d0)) is the model's own solver (offsets:
    circle_offsets, given only for rim_gap circle); settings: radius, lattice_angle, lattice,
    network_seed, rim_gap, wall_decay (the network's own Y sets the load's unit, disks.constants).
    A random network's rows say which network (lattice, network_seed), a circular rim says so."""
    radius, angle, wall_decay = settings["radius"], float(settings["lattice_angle"]), settings["wall_decay"]
    disk = disks.disk(settings)
    young = disks.constants(settings).young
    wall_strength = defaults.WALL_STRENGTH_RATIO * wall_decay
    offsets = circle_offsets(disk) if settings.get("rim_gap", "sites") == "circle" else None
    which = {} if disks.lattice_of(settings) == "triangular" else {"lattice": settings["lattice"],
                                                                    "network_seed": settings["network_seed"]}
    if offsets is not None:
        which["rim_gap"] = "circle"
    with tempfile.TemporaryDirectory(prefix="diskimpact-static-") as scratch:
        for load in loads:
            force = load * young * radius
            extra = {} if offsets is None else {"offsets": offsets}
            positions, h, iterations, residual, wall_force = press_disk(disk, force, wall_decay, wall_strength,
                                                                        scratch, **extra)
            sites, width = contact(positions if offsets is None else positions + np.column_stack(
                (np.zeros(disk.n_points), offsets)), wall_decay)
            yield {"radius": radius, "lattice_angle": angle, "wall_decay": wall_decay, "compression": h / radius,
                   "contact_sites": sites, "contact_width": width,
                   "facet_width": facet_width(disk) if offsets is None else 0.0,
                   "iterations": iterations, "residual": residual,
                   "wall_force_error": abs(wall_force / force - 1.0)} | which
