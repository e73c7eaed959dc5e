"""The static law's shared part (diskimpact.network.pressing): the factored solve of the
network's stiffness plus the wall's curvature that models A and L take their Newton steps with."""

import numpy as np
from scipy import sparse
from scipy.sparse.linalg import spsolve

from diskimpact.network.lattice import build_disk
from diskimpact.network.pressing import ContactSolver, mirror_symmetric


def test_the_factored_contact_solve_is_the_direct_solve_of_the_hessian():
    """ContactSolver (one LU of K plus bottom springs, Woodbury on the contact) against a
    direct sparse solve of K + the wall's curvature, for curvatures on and off the bottom row."""
    disk = build_disk(8)
    solver = ContactSolver(disk)
    rng = np.random.default_rng(3)
    heights = disk.positions[:, 1] - disk.positions[:, 1].min()
    for reach in (0.0, 0.9, 2.0):          # bottom row only, the next row, three rows
        curvature = np.where(heights <= reach, rng.uniform(0.1, 500.0, disk.n_points), 0.0)
        rhs = rng.normal(size=solver.free.size)
        full = solver.stiffness + sparse.diags(np.ravel(np.column_stack((np.zeros(disk.n_points), curvature))))
        direct = spsolve(full.tocsr()[solver.free][:, solver.free].tocsc(), rhs)
        assert np.allclose(solver.solve(curvature, rhs), direct, rtol=1e-9, atol=1e-12 * np.abs(direct).max())


def test_the_disk_is_its_own_mirror_image_where_a_bond_or_its_normal_is_vertical():
    assert [mirror_symmetric(build_disk(8, angle).positions) for angle in (0, 15, 30, 45, 90)] == [
        True, False, True, False, True]
