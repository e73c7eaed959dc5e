"""The model A lattice's lowest normal modes approach model B's continuum frequencies.

R = 20 disk of diskimpact.lattice (1459 points), m = kappa = d0 = 1. Lattice omega is in
sqrt(kappa/m); continuum omega in c/R with c = d0 sqrt(kappa/m), R = 20 d0, so
omega_lattice * 20 should match omega_continuum. The lattice has both parities: every n >= 1
continuum frequency appears twice (cos and sin patterns; n = 3 splits slightly, six-fold
symmetry), n = 0 has the breathing modes (model B) and the torsional ones (J_2(k'R) = 0, the
antisymmetric family). Modes are matched by their dominant angular order n.
"""

import numpy as np
import pytest
import scipy.sparse as sparse
from scipy.sparse.linalg import eigsh

from diskimpact.lattice import build_disk
from diskimpact.modal import modes

RADIUS = 20
SIGMA = 1.0 / 3.0
LOWEST = 11          # lattice modes compared (after the three rigid ones): n = 2, 1, 0, 3, 2, 4
FIRST_FEW = 7        # the four lowest continuum frequencies (n = 2, 1, 0, 3) with multiplicity
TOLERANCE = 0.03     # relative frequency difference for those, R = 20


def spring_hessian(disk):
    """Hessian of sum kappa/2 (|r_i - r_j| - 1)^2 at rest (kappa = 1): sum e e^T blocks."""
    i, j = disk.bonds[:, 0], disk.bonds[:, 1]
    e = disk.positions[j] - disk.positions[i]
    e /= np.linalg.norm(e, axis=1)[:, None]
    rows, cols, vals = [], [], []
    for a in range(2):
        for b in range(2):
            k = e[:, a] * e[:, b]
            rows += [2 * i + a, 2 * j + a, 2 * i + a, 2 * j + a]
            cols += [2 * i + b, 2 * j + b, 2 * j + b, 2 * i + b]
            vals += [k, k, -k, -k]
    size = 2 * disk.n_points
    return sparse.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                             shape=(size, size)).tocsc()


def dominant_order(disk, vector, orders=13):
    theta = np.arctan2(disk.positions[:, 1], disk.positions[:, 0])
    r = np.hypot(disk.positions[:, 0], disk.positions[:, 1])
    u = vector.reshape(-1, 2)
    u_r = u[:, 0] * np.cos(theta) + u[:, 1] * np.sin(theta)
    u_phi = -u[:, 0] * np.sin(theta) + u[:, 1] * np.cos(theta)
    power = [sum(abs(np.sum(r * part * np.exp(s * 1j * n * theta))) ** 2
                 for part in (u_r, u_phi) for s in ((1,) if n == 0 else (1, -1)))
             for n in range(orders)]
    return int(np.argmax(power))


def lowest_lattice_modes(radius):
    """(omega * radius, dominant n) of the LOWEST non-rigid modes of the lattice disk."""
    disk = build_disk(radius)
    values, vectors = eigsh(spring_hessian(disk), k=LOWEST + 3, sigma=-1e-4, which="LM")
    order = np.argsort(values)
    values, vectors = values[order], vectors[:, order]
    assert np.all(np.abs(values[:3]) < 1e-10)  # two translations and a rotation
    omega = np.sqrt(values[3:]) * radius
    orders = [dominant_order(disk, vectors[:, k]) for k in range(3, LOWEST + 3)]
    return omega, orders


@pytest.fixture(scope="module")
def lattice_modes():
    assert build_disk(RADIUS).n_points == 1459
    return lowest_lattice_modes(RADIUS)


def continuum_frequencies(n):
    table = modes.build_table(SIGMA, n, 10.0)
    omega = list(table.omega[table.n == n])
    if n == 0:
        omega += list(modes.torsional_roots(SIGMA, 10.0) * modes.longitudinal_speed(SIGMA))
    return np.sort(omega)


def matched_pairs(lattice_modes):
    """(n, lattice omega, continuum omega): the k-th lattice mode of order n against the
    k-th continuum mode of order n counted with multiplicity (2 for n >= 1)."""
    omega, orders = lattice_modes
    seen = {}
    pairs = []
    for value, n in zip(omega, orders):
        k = seen.get(n, 0)
        seen[n] = k + 1
        continuum = continuum_frequencies(n)
        pairs.append((n, value, continuum[k if n == 0 else k // 2]))
    return pairs


def test_lattice_rigid_modes_are_three(lattice_modes):
    omega, _ = lattice_modes
    assert omega[0] > 1.0


def test_lowest_lattice_modes_match_continuum_frequencies(lattice_modes):
    pairs = matched_pairs(lattice_modes)
    for n, lattice, continuum in pairs[:FIRST_FEW]:
        assert abs(lattice / continuum - 1) < TOLERANCE, (n, lattice, continuum)
    # the next ones (second n = 2 pair at -3.2 %, n = 4 pair) stay within 4 %
    for n, lattice, continuum in pairs[FIRST_FEW:]:
        assert abs(lattice / continuum - 1) < 0.04, (n, lattice, continuum)


@pytest.mark.slow
def test_lattice_frequencies_converge_with_disk_size(lattice_modes):
    """Doubling R to 40 d0 (5815 points) at least halves every difference."""
    small = matched_pairs(lattice_modes)
    large = matched_pairs(lowest_lattice_modes(2 * RADIUS))
    assert [n for n, _, _ in small] == [n for n, _, _ in large]
    for (n, lattice20, continuum), (_, lattice40, _) in zip(small, large):
        assert abs(lattice40 / continuum - 1) < 0.5 * abs(lattice20 / continuum - 1), n


def test_lowest_lattice_mode_is_the_n2_pair(lattice_modes):
    omega, orders = lattice_modes
    assert orders[:2] == [2, 2]
    assert abs(omega[0] - omega[1]) < 1e-8
