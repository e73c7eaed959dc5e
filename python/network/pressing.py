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

from .. import defaults, units
from .lattice import build_disk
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


class ContactSolver:
    """Solves (K + diag(curvature on the y-coordinates)) s = r on the free coordinates of one
    disk: A = K + 1 on each bottom-row y-coordinate is factored once (sparse LU), and the
    difference from the wall's curvature, nonzero on the few coordinates within its reach and
    the bottom row, is a low-rank correction (Woodbury): s = z - W (I + E W_S)^-1 E z_S, with
    z = A^-1 r, W = A^-1 P the columns of those coordinates (kept) and E the difference.

    The horizontal translation and the rotation are K's null space; the load and the disk are
    mirror-symmetric about x = 0, so the solution has u_x = 0 on that axis, and pinning u_x of
    two sites on it (not free) removes both."""

    def __init__(self, disk):
        n = disk.n_points
        self.stiffness = stiffness_matrix(disk.positions, disk.bonds)   # the same at every height
        pinned = 2 * np.array(axis_sites(disk.positions))                # their x-coordinates
        self.free = np.setdiff1d(np.arange(2 * n), pinned)
        where = np.full(2 * n, -1)
        where[self.free] = np.arange(self.free.size)
        self.y_index = where[1::2]                                       # site -> its y in the free vector
        lowest = disk.positions[:, 1].min()
        self.spring = np.zeros(n)
        self.spring[disk.positions[:, 1] < lowest + 1e-9] = 1.0          # kappa / d0^2 under the bottom row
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


def pressings(press_disk, settings, loads):
    """Per load F/(Y R) the equilibrium's columns of the static law's table, in load order.

    press_disk(disk, force, wall_decay, wall_strength, scratch) -> (positions, h (d0),
    iterations, residual (kappa d0), wall force (kappa d0)) is the model's own solver;
    settings: radius, lattice_angle, wall_decay."""
    radius, angle, wall_decay = settings["radius"], float(settings["lattice_angle"]), settings["wall_decay"]
    disk = build_disk(radius, angle)
    wall_strength = defaults.WALL_STRENGTH_RATIO * wall_decay
    with tempfile.TemporaryDirectory(prefix="diskimpact-static-") as scratch:
        for load in loads:
            force = load * units.LATTICE_YOUNG * radius
            positions, h, iterations, residual, wall_force = press_disk(disk, force, wall_decay, wall_strength,
                                                                        scratch)
            sites, width = contact(positions, wall_decay)
            yield {"radius": radius, "lattice_angle": angle, "wall_decay": wall_decay, "compression": h / radius,
                   "contact_sites": sites, "contact_width": width, "facet_width": facet_width(disk),
                   "iterations": iterations, "residual": residual, "wall_force_error": abs(wall_force / force - 1.0)}
