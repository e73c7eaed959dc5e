"""The network's springs linearised about the rest lattice: the stiffness matrix K, the Hessian
of lattice.spring_energy at rest and a pure function of the rest lattice. Model L's springs are
these; model A's static law takes its Newton steps with them (pressing.ContactSolver)."""

import numpy as np
from scipy import sparse


def bond_directions(positions, bonds):
    """Unit vectors e_ij (M, 2) of the undeformed bonds i -> j."""
    vectors = positions[bonds[:, 1]] - positions[bonds[:, 0]]
    return vectors / np.linalg.norm(vectors, axis=1)[:, None]


def stiffness_matrix(positions, bonds, spring_constant=1.0):
    """K (2N x 2N, CSR, coordinates interleaved x0 y0 x1 y1 ...): the Hessian of the network's
    spring energy at rest, sum over bonds of (kappa/2) (e_ij . (u_j - u_i))^2, so that the
    linearised spring force is -K u. Its null space: the two translations and the rotation."""
    n = len(positions)
    e = bond_directions(positions, bonds)
    outer = spring_constant * e[:, :, None] * e[:, None, :]           # (M, 2, 2)
    rows, cols, values = [], [], []
    for a, b, sign in ((0, 0, 1.0), (1, 1, 1.0), (0, 1, -1.0), (1, 0, -1.0)):
        first, second = bonds[:, a], bonds[:, b]
        for p in range(2):
            for q in range(2):
                rows.append(2 * first + p)
                cols.append(2 * second + q)
                values.append(sign * outer[:, p, q])
    matrix = sparse.coo_matrix((np.concatenate(values), (np.concatenate(rows), np.concatenate(cols))),
                               shape=(2 * n, 2 * n))
    return matrix.tocsr()
