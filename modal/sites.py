"""Model B's trajectory sites: a polar grid of material points inside the disk, moved by the modes.

The grid (units R): the centre and rings j = 1 .. GRID_RINGS at r = j / GRID_RINGS, ring j with
round(2 pi j) points phi_k = 2 pi k / round(2 pi j), k = 0, 1, ... (1321 points for 20 rings,
about model A's R = 20 lattice). phi is the material angle from the downward vertical, as in
rim.py: the undeformed point is r (sin phi, -cos phi), and the modes move it by
u = u_r e_r + u_phi e_phi with

    u_r = sum_m Q_m u_r^m(r) cos(n_m phi),   u_phi = sum_m Q_m u_phi^m(r) sin(n_m phi),

the radial shapes u^m(r) of modes.ModeTable.shapes (the rim values r = 1 are the table's C and
S). A site's position is the centre of mass (0, y0) plus r e_r + u; its velocity is (0, p0 / M)
plus the same sum with dQ/dt = P / M_m (M_m the modal mass) in place of Q. Each site carries
the mass rho dA of the area it stands for: the centre the disk r < 1 / (2 GRID_RINGS), ring j
the annulus (j -+ 1/2) / GRID_RINGS (the outer ring's ends at the rim), split equally among
its points; together they are the disk's mass M.
"""

from dataclasses import dataclass
import math

import numpy as np

from ..trajectory import DumpWriter, TrajectorySites, box_around
from .hamiltonian import DENSITY

GRID_RINGS = 20      # rings of the polar grid (20: 1321 points, like model A's R = 20 lattice)
# R: where the centre's mode shapes are evaluated (they need r > 0). Only n = 1 moves the
# centre, by (0, -u_r(0)) at any phi since u_phi(0) = -u_r(0) (here to ~r^2); the other modes'
# shapes vanish like r: at most 4e-10 Q each there (kR <= 50), below the dump's 10 digits.
CENTRE_RADIUS = 1e-12


@dataclass(frozen=True)
class PolarGrid:
    """The sites of model B's trajectory (see the module docstring), in dump order.

    rings: how many rings surround the centre; radius, angle: (N,) material polar
    coordinates (R, rad); masses: (N,) (rho R^2);
    rim: indices of the outer ring's sites; shift_x, shift_y: (modes, N) the displacement of
    each site per unit of each mode coordinate (R per R), so that u = Q @ shift.
    """

    rings: int
    radius: np.ndarray
    angle: np.ndarray
    masses: np.ndarray
    rim: np.ndarray
    shift_x: np.ndarray
    shift_y: np.ndarray

    @property
    def reference(self):
        """(N, 2) the undeformed sites relative to the centre of mass (R)."""
        return self.radius[:, None] * radial_direction(self.angle)


def ring_sizes(rings=GRID_RINGS):
    """Points on rings 1 .. rings: round(2 pi j) each (ring spacing ~ point spacing)."""
    return [round(2 * math.pi * j) for j in range(1, rings + 1)]


def grid_coordinates(rings=GRID_RINGS):
    """(radius, angle, ring index) of the centre (ring 0) and the rings' points, centre first."""
    radius, angle, ring = [np.zeros(1)], [np.zeros(1)], [np.zeros(1, dtype=int)]
    for j, count in enumerate(ring_sizes(rings), start=1):
        radius.append(np.full(count, j / rings))
        angle.append(2 * math.pi * np.arange(count) / count)
        ring.append(np.full(count, j))
    return np.concatenate(radius), np.concatenate(angle), np.concatenate(ring)


def ring_masses(rings=GRID_RINGS):
    """(rings + 1,) mass of the centre disk and of each ring's annulus (rho R^2): edges at
    (j + 1/2) / rings, the last at the rim."""
    edges = np.append((np.arange(rings) + 0.5) / rings, 1.0)
    return DENSITY * math.pi * np.diff(edges**2, prepend=0.0)


def radial_direction(angle):
    """e_r = (sin phi, -cos phi), (N, 2)."""
    return np.column_stack((np.sin(angle), -np.cos(angle)))


def angular_direction(angle):
    """e_phi = (cos phi, sin phi), (N, 2)."""
    return np.column_stack((np.cos(angle), np.sin(angle)))


def mode_shifts(table, angle, ring, rings=GRID_RINGS):
    """(shift_x, shift_y), each (modes, N): the displacement of each site per unit Q of each mode."""
    ring_radii = np.maximum(np.arange(rings + 1) / rings, CENTRE_RADIUS)
    u_r, u_phi = (shape[:, ring] for shape in table.shapes(ring_radii))
    cos_n, sin_n = np.cos(np.outer(table.n, angle)), np.sin(np.outer(table.n, angle))
    e_r, e_phi = radial_direction(angle), angular_direction(angle)
    radial, tangential = u_r * cos_n, u_phi * sin_n
    return radial * e_r[:, 0] + tangential * e_phi[:, 0], radial * e_r[:, 1] + tangential * e_phi[:, 1]


def polar_grid(table, rings=GRID_RINGS):
    """The PolarGrid of `rings` rings for the modes of `table` (a modes.ModeTable)."""
    radius, angle, ring = grid_coordinates(rings)
    counts = np.bincount(ring)
    masses = ring_masses(rings)[ring] / counts[ring]
    shift_x, shift_y = mode_shifts(table, angle, ring, rings)
    return PolarGrid(rings, radius, angle, masses, np.flatnonzero(ring == rings), shift_x, shift_y)


def counter_clockwise_triangles(points):
    """(K, 3) Delaunay triangles of `points` (N, 2), each ordered counter-clockwise."""
    from scipy.spatial import Delaunay

    triangles = Delaunay(points).simplices.copy()
    a, b, c = (points[triangles[:, i]] for i in range(3))
    area = (b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]
    triangles[area < 0] = triangles[area < 0][:, [0, 2, 1]]
    return triangles


def site_positions(state, grid):
    """(N, 2) the sites at `state` (R): (0, y0) + r e_r + sum Q shift."""
    return grid.reference + np.column_stack((state.q @ grid.shift_x, state.y0 + state.q @ grid.shift_y))


def site_velocities(state, grid, system):
    """(N, 2) the sites' velocities at `state` (c): (0, p0 / M) + sum (P / M_m) shift."""
    rate = state.p / system.modal_mass
    return np.column_stack((rate @ grid.shift_x, state.p0 / system.mass + rate @ grid.shift_y))


def wall_pushes(heights, grid, system):
    """(N,) the wall's push (+y, Y R) on each site at site heights `heights` (R).

    The wall energy is V0 int exp(-a y(phi)) dphi over the lower rim |phi| <= pi/2 (its
    strength V0 per radian of rim), so a rim site on the lower half gets -dV/dy of its share
    2 pi / (rim points) of rim angle: a V0 exp(-a y) 2 pi / (rim points); every other site
    (the inside, the upper rim) gets 0. Their sum is the trapezoid rule of the disk's wall
    force F0 = a V on the rim sites' angles (within 1e-4 of F0 at a R = 500).
    """
    share = 2 * math.pi / len(grid.rim)
    lower = grid.rim[np.cos(grid.angle[grid.rim]) >= 0]
    push = np.zeros(len(heights))
    with np.errstate(over="ignore"):  # a blown-up run: the integrator's guard reports it
        push[lower] = system.wall_decay * system.wall_strength * share * np.exp(-system.wall_decay * heights[lower])
    return push


def grid_kind(grid):
    """What the sites are, in words (a record's trajectory_sites)."""
    return f"model B's polar grid: 1 + {grid.rings} rings, {len(grid.radius)} points (triangles: its Delaunay triangulation)"


def trajectory_sites(grid, frames, every):
    """The TrajectorySites a record keeps of a run that wrote `frames` frames every `every` steps."""
    reference = grid.reference
    return TrajectorySites(reference, counter_clockwise_triangles(reference), grid_kind(grid),
                           frames, every, grid.masses)


class SiteFrames:
    """Observer (observe(index, state, wall, last), see integrate.run_until) that writes the
    grid's sites of every state it sees to a dump (diskimpact.trajectory.DumpWriter); wrap it
    in integrate.Every to see step 0, every `every` steps and the last. Opening it truncates
    the file: a run redone starts its dump afresh."""

    def __init__(self, path, grid, system, start):
        self.grid, self.system = grid, system
        self.writer = DumpWriter(path, box_around(site_positions(start, grid), system.radius))

    @property
    def frames(self):
        return self.writer.frames

    def observe(self, index, state, wall, last):
        positions = site_positions(state, self.grid)
        self.writer.write(index, positions, site_velocities(state, self.grid, self.system),
                          wall_pushes(positions[:, 1], self.grid, self.system))

    def close(self):
        self.writer.close()
