"""The model A lattice disk: exact counts, bonds, and the elastic constants of the network."""

import math

import numpy as np
import pytest

from diskimpact.network.lattice import (SITE_AREA, build_disk, plastic_measures, signed_areas, spring_energy,
                                triangles)
from diskimpact.units import LATTICE_POISSON, LATTICE_YOUNG

PAPER_COUNTS = {20: 1459, 40: 5815, 60: 13057, 70: 17761, 80: 23233}


@pytest.mark.parametrize("radius, count", sorted(PAPER_COUNTS.items()))
def test_lattice_count_matches_paper(radius, count):
    assert build_disk(radius).n_points == count


def test_disk_has_a_site_at_the_centre_and_none_outside_radius():
    disk = build_disk(20)
    r = np.linalg.norm(disk.positions, axis=1)
    assert np.min(r) == 0.0
    assert np.max(r) <= 20 + 1e-12


def test_every_bond_joins_nearest_neighbours():
    disk = build_disk(10)
    lengths = np.linalg.norm(disk.positions[disk.bonds[:, 0]] - disk.positions[disk.bonds[:, 1]], axis=1)
    np.testing.assert_allclose(lengths, 1.0, atol=1e-12)
    assert len({tuple(sorted(b)) for b in disk.bonds.tolist()}) == len(disk.bonds)


def test_interior_points_have_six_bonds():
    disk = build_disk(20)
    r = np.linalg.norm(disk.positions, axis=1)
    coordination = disk.coordination()
    assert np.all(coordination[r <= 19] == 6)
    assert np.all(coordination <= 6) and np.all(coordination >= 2)


def test_disk_is_symmetric_about_the_vertical_axis():
    positions = build_disk(20).positions
    mirrored = positions * np.array([-1.0, 1.0])
    key = lambda p: set(map(tuple, np.round(p, 9).tolist()))  # noqa: E731
    assert key(mirrored) == key(positions)


def _energy_density(strain, radius=12):
    """Spring energy per area of the infinite network under a uniform strain (kappa/d0^0)."""
    disk = build_disk(radius)
    deformed = disk.positions @ (np.eye(2) + strain).T
    # Every bond of one direction stretches alike, and the disk's six-fold symmetry holds
    # the three directions in equal numbers, so energy per bond times 3 bonds per site
    # over the site area is the bulk energy density.
    return spring_energy(deformed, disk.bonds) / len(disk.bonds) * 3 / SITE_AREA


def test_elastic_constants_match_young_modulus_and_poisson_ratio():
    eps = 1e-5
    uniaxial = _energy_density(np.diag([eps, 0.0])) / eps**2       # (lambda + 2 mu) / 2
    dilation = _energy_density(np.diag([eps, eps])) / eps**2       # 2 (lambda + mu)
    mu = (2 * uniaxial) - dilation / 2                              # lambda + 2mu - (lambda + mu)
    lam = 2 * uniaxial - 2 * mu
    young = 4 * mu * (lam + mu) / (lam + 2 * mu)
    poisson = lam / (lam + 2 * mu)
    assert young == pytest.approx(LATTICE_YOUNG, rel=1e-4)
    assert young == pytest.approx(2 / math.sqrt(3), rel=1e-4)
    assert poisson == pytest.approx(LATTICE_POISSON, rel=1e-4)


def test_network_is_isotropic_in_the_plane():
    eps = 1e-5
    angle = math.radians(17.0)
    direction = np.array([math.cos(angle), math.sin(angle)])
    along_x = _energy_density(np.diag([eps, 0.0]))
    rotated = _energy_density(eps * np.outer(direction, direction))
    assert rotated == pytest.approx(along_x, rel=1e-4)


def test_triangles_tile_the_disk():
    disk = build_disk(20)
    tris = triangles(disk)
    assert len(tris) == len(disk.bonds) - disk.n_points + 1  # Euler: V - E + F = 1
    np.testing.assert_allclose(signed_areas(disk.positions, tris), math.sqrt(3) / 4)


def test_undeformed_disk_has_no_plastic_measure():
    disk = build_disk(10)
    angle = 0.3
    rotation = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
    moved = disk.positions @ rotation.T + np.array([2.0, 5.0])
    measures = plastic_measures(disk, moved)
    assert measures["inverted_triangles"] == 0
    assert measures["max_bond_strain"] < 1e-12 and measures["shape_residual"] < 1e-12


def test_a_point_pushed_through_its_neighbours_bond_inverts_triangles():
    disk = build_disk(6)
    moved = disk.positions.copy()
    bottom = np.argmin(moved[:, 1] + 1e-3 * np.abs(moved[:, 0]))  # a rim site on the bottom facet
    moved[bottom, 1] += 2 * math.sqrt(3) / 2  # mirrored through the row above it
    assert plastic_measures(disk, moved)["inverted_triangles"] >= 1
