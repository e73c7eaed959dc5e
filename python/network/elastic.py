"""Elastic constants of a spring network, measured by homogeneous strain on a periodic sample.

A periodic sample (points in an L x L box, bonds as minimum-image vectors) is strained
homogeneously by eps (Voigt: eps_xx, eps_yy, gamma_xy = 2 eps_xy). In the linear (small
strain) limit each spring of constant k stretches by s = e . (du + eps r) for bond vector r,
direction e and relative displacement du of its ends. The affine estimate sets du = 0; the
network's real response relaxes du (non-affine, periodic) to the least energy:

    C = (G^T k G - G^T k A (A^T k A)^+ A^T k G) / area

with A the bonds' incidence in the displacements and G their stretch per strain. The second
term is what relaxation gives back: a triangular lattice has none (every site is a centre of
inversion, so no site feels a net force under affine strain), a random network loses a part of
its affine stiffness. From C (isotropy: C11 = C22, C66 = (C11 - C12)/2) follow the 2D Young's
modulus, Poisson's ratio and the wave speeds, with mass m per point (tests/test_elastic.py:
the triangular lattice gives Y = 2 kappa/sqrt(3) and sigma = 1/3 exactly).
"""

from dataclasses import dataclass
import math

import numpy as np
import scipy.sparse as sparse
from scipy.sparse.linalg import splu
from scipy.spatial import Delaunay

from .random_network import (CANDIDATES, MAX_BOND, MIN_SPACING, NetworkBuildError, check_seed, grow_saturated,
                             neighbour_offsets)


@dataclass(frozen=True)
class PeriodicSample:
    """Points (N, 2) in a box (width, height), bonds (M, 2) and their minimum-image vectors (M, 2), d0."""

    positions: np.ndarray
    bonds: np.ndarray
    vectors: np.ndarray
    box: tuple

    @property
    def area(self):
        return self.box[0] * self.box[1]


@dataclass(frozen=True)
class ElasticConstants:
    """Voigt stiffness C (3, 3) per unit area (kappa), and what follows from it for mass m = 1
    per point: Y and sigma (2D, the mean of x and y), the longitudinal and transverse wave
    speeds c_l = sqrt(C11 / rho), c_t = sqrt(C66 / rho), the bar speed c = sqrt(Y / rho)."""

    stiffness: np.ndarray
    density: float

    @property
    def youngs_modulus(self):
        compliance = np.linalg.inv(self.stiffness)
        return float(0.5 * (1.0 / compliance[0, 0] + 1.0 / compliance[1, 1]))

    @property
    def poisson_ratio(self):
        compliance = np.linalg.inv(self.stiffness)
        return float(-0.5 * (compliance[0, 1] / compliance[0, 0] + compliance[1, 0] / compliance[1, 1]))

    @property
    def longitudinal_speed(self):
        return math.sqrt(0.5 * (self.stiffness[0, 0] + self.stiffness[1, 1]) / self.density)

    @property
    def transverse_speed(self):
        return math.sqrt(self.stiffness[2, 2] / self.density)

    @property
    def bar_speed(self):
        return math.sqrt(self.youngs_modulus / self.density)

    @property
    def anisotropy(self):
        """How far C is from isotropic: |C11 - C22| and |2 C66 - (C11 - C12)| over C11, the larger."""
        c = self.stiffness
        return float(max(abs(c[0, 0] - c[1, 1]), abs(2.0 * c[2, 2] - 0.5 * (c[0, 0] + c[1, 1]) + c[0, 1])) / c[0, 0])

    def to_dict(self):
        return {"youngs_modulus": self.youngs_modulus, "poisson_ratio": self.poisson_ratio,
                "longitudinal_speed": self.longitudinal_speed, "transverse_speed": self.transverse_speed,
                "bar_speed": self.bar_speed, "density": self.density, "anisotropy": self.anisotropy,
                "C11": float(self.stiffness[0, 0]), "C22": float(self.stiffness[1, 1]),
                "C12": float(self.stiffness[0, 1]), "C66": float(self.stiffness[2, 2])}


def periodic_poisson_disk(size, spacing, rng, candidates=CANDIDATES):
    """A saturated Poisson-disk sample of the periodic square box [0, size)^2 (Bridson's
    algorithm, distances by minimum image), (N, 2) in d0."""
    cells = int(size / (spacing / math.sqrt(2.0)))
    cell = size / cells
    grid = -np.ones((cells, cells), dtype=np.int64)
    points = np.zeros((cells * cells, 2))
    count = 0
    di, dj = neighbour_offsets()

    def place(p):
        nonlocal count
        points[count] = p
        grid[int(p[0] / cell) % cells, int(p[1] / cell) % cells] = count
        count += 1
        return count - 1

    def fits(trial):
        ci, cj = (trial[:, 0] / cell).astype(np.int64), (trial[:, 1] / cell).astype(np.int64)
        near = grid[(ci[:, None] + di) % cells, (cj[:, None] + dj) % cells]
        delta = points[np.maximum(near, 0)] - trial[:, None, :]
        delta -= size * np.round(delta / size)
        return np.all((near < 0) | (np.linalg.norm(delta, axis=2) >= spacing), axis=1)

    place(rng.uniform(0.0, size, 2))
    grow_saturated(count, spacing, rng, lambda n: points[n], lambda trial: np.mod(trial, size), fits, place,
                   candidates)
    return points[:count].copy()


def periodic_delaunay(positions, size, max_bond=MAX_BOND):
    """The periodic Delaunay bonds of points in the box [0, size)^2: (bonds (M, 2), vectors (M, 2)),
    each bond once, its vector from its first point to the second's nearest image."""
    n = len(positions)
    shifts = np.array([(i, j) for i in (-1, 0, 1) for j in (-1, 0, 1)], dtype=float) * size
    tiled = np.vstack([positions + shift for shift in shifts])
    simplices = Delaunay(tiled).simplices
    edges = np.vstack((simplices[:, [0, 1]], simplices[:, [1, 2]], simplices[:, [2, 0]]))
    central = slice(4 * n, 5 * n)   # the (0, 0) copy
    edges = np.vstack((edges, edges[:, ::-1]))
    edges = edges[(edges[:, 0] >= central.start) & (edges[:, 0] < central.stop)]
    first, second = edges[:, 0] - 4 * n, edges[:, 1] % n
    vectors = tiled[edges[:, 1]] - tiled[edges[:, 0]]
    keep = first < second   # each periodic bond once (the box is far wider than a bond)
    first, second, vectors = first[keep], second[keep], vectors[keep]
    key = np.round(np.column_stack((first, second, vectors)), 6)
    _, unique = np.unique(key, axis=0, return_index=True)
    first, second, vectors = first[unique], second[unique], vectors[unique]
    lengths = np.linalg.norm(vectors, axis=1)
    if lengths.max() > max_bond:
        raise NetworkBuildError(f"a periodic Delaunay bond of {lengths.max():.3g} d0 is longer than {max_bond:g} d0")
    return np.column_stack((first, second)).astype(np.int64), vectors


def random_periodic_sample(size, network_seed, spacing=MIN_SPACING):
    """The random network (the disk's rule: saturated Poisson disk, Delaunay) in a periodic box of `size` d0."""
    check_seed(network_seed)
    rng = np.random.default_rng(network_seed)
    positions = periodic_poisson_disk(size, spacing, rng)
    bonds, vectors = periodic_delaunay(positions, size)
    return PeriodicSample(positions, bonds, vectors, (float(size), float(size)))


def triangular_periodic_sample(columns, rows):
    """The triangular lattice (d0 = 1, a bond along x) in a periodic box of columns x rows sites
    (rows even, so that the offset rows repeat): site (i, j) at ((i + (j mod 2)/2), j sqrt(3)/2)."""
    if rows % 2:
        raise ValueError(f"rows must be even for a periodic triangular lattice, got {rows}")
    i, j = np.meshgrid(np.arange(columns), np.arange(rows), indexing="ij")
    i, j = i.ravel(), j.ravel()
    box = np.array([float(columns), rows * math.sqrt(3.0) / 2.0])
    positions = np.column_stack((i + 0.5 * (j % 2), (math.sqrt(3.0) / 2.0) * j))
    index = lambda a, b: (a % columns) * rows + (b % rows)   # noqa: E731 (meshgrid's order)
    odd = j % 2
    bonds = np.vstack([np.column_stack((index(i, j), index(i + 1, j))),               # along x
                       np.column_stack((index(i, j), index(i - 1 + odd, j + 1))),     # up-left
                       np.column_stack((index(i, j), index(i + odd, j + 1)))])        # up-right
    vectors = positions[bonds[:, 1]] - positions[bonds[:, 0]]
    vectors -= box * np.round(vectors / box)
    return PeriodicSample(positions, bonds.astype(np.int64), vectors, (float(box[0]), float(box[1])))


def elastic_constants(sample, spring_constant=1.0, relax=True):
    """The ElasticConstants of a periodic sample's springs (each of `spring_constant`, rest
    length its bond's length, so the sample starts stress-free); relax=False: the affine estimate."""
    n = len(sample.positions)
    lengths = np.linalg.norm(sample.vectors, axis=1)
    e = sample.vectors / lengths[:, None]
    r = sample.vectors
    # stretch per Voigt strain (eps_xx, eps_yy, gamma_xy)
    g = np.column_stack((e[:, 0] * r[:, 0], e[:, 1] * r[:, 1], 0.5 * (e[:, 0] * r[:, 1] + e[:, 1] * r[:, 0])))
    k = spring_constant
    stiffness = k * g.T @ g
    if relax:
        m = len(r)
        rows = np.repeat(np.arange(m), 4)
        first, second = sample.bonds[:, 0], sample.bonds[:, 1]
        cols = np.column_stack((2 * second, 2 * second + 1, 2 * first, 2 * first + 1)).ravel()
        vals = np.column_stack((e[:, 0], e[:, 1], -e[:, 0], -e[:, 1])).ravel()
        incidence = sparse.csr_matrix((vals, (rows, cols)), shape=(m, 2 * n))
        hessian = (k * incidence.T @ incidence).tocsc()
        free = np.arange(2, 2 * n)   # the first point pinned: periodic translations are free
        force = k * incidence.T @ g
        relaxed = np.zeros_like(force)
        relaxed[free] = splu(hessian[free][:, free]).solve(force[free])
        stiffness = stiffness - force.T @ relaxed
    return ElasticConstants(stiffness / sample.area, n / sample.area)
