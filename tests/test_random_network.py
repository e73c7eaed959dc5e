"""The random isotropic network disk: a saturated minimum spacing, a rim on the circle, Delaunay
bonds at their initial lengths, the triangular lattice's mass, and the same network for a seed."""

import hashlib

import numpy as np
import pytest
from scipy.spatial import ConvexHull, cKDTree

from diskimpact.network import random_network as rn
from diskimpact.network.lattice import build_disk, signed_areas


@pytest.fixture(scope="module")
def disk():
    return rn.build_random_disk(12, 7)


def test_the_same_seed_builds_the_same_network_and_another_seed_another():
    first, again, other = rn.build_random_disk(10, 1), rn.build_random_disk(10, 1), rn.build_random_disk(10, 2)
    assert np.array_equal(first.positions, again.positions) and np.array_equal(first.bonds, again.bonds)
    assert len(other.positions) != len(first.positions) or not np.allclose(other.positions, first.positions)
    # on every machine: the points to 1e-8 d0 and the bonds, as built here on 2026-12-22
    digest = hashlib.sha256(np.round(first.positions, 8).tobytes() + first.bonds.tobytes()).hexdigest()
    assert (len(first.positions), len(first.bonds)) == (393, 1113)
    assert digest == "558afc37ccb172c41898de7b1d1fba0653f4cad20314beb683512e65d56cec7e"


def test_no_two_points_are_closer_than_the_minimum_spacing(disk):
    distances, _ = cKDTree(disk.positions).query(disk.positions, k=2)
    assert distances[:, 1].min() >= rn.MIN_SPACING * (1 - 1e-12)


def test_the_rim_lies_on_the_circle_at_its_spacing_and_is_the_hull(disk):
    radius = 12
    rim_count = round(2 * np.pi * radius / rn.RIM_SPACING)
    rim = disk.positions[:rim_count]
    assert np.allclose(np.hypot(rim[:, 0], rim[:, 1]), radius, atol=1e-12)
    assert np.all(np.hypot(*disk.positions[rim_count:].T) <= radius - 0.5 * rn.MIN_SPACING)
    assert sorted(ConvexHull(disk.positions).vertices) == list(range(rim_count))


def test_the_bonds_triangulate_the_disk_without_slivers_or_long_springs(disk):
    n, hull = len(disk.positions), round(2 * np.pi * 12 / rn.RIM_SPACING)
    assert len(disk.bonds) == 3 * n - 3 - hull   # Euler: a triangulated disk with `hull` boundary points
    assert disk.rest_lengths.max() < rn.MAX_BOND and disk.rest_lengths.min() >= rn.MIN_SPACING * (1 - 1e-12)
    assert rn.smallest_angles(disk.positions, disk.bonds).min() > 20.0


def test_the_network_starts_stress_free(disk):
    lengths = np.linalg.norm(disk.positions[disk.bonds[:, 0]] - disk.positions[disk.bonds[:, 1]], axis=1)
    assert np.array_equal(lengths, disk.rest_lengths)


@pytest.mark.parametrize("radius", [20, 40])
def test_the_random_disk_has_the_triangular_lattices_mass_within_two_percent(radius):
    lattice = build_disk(radius).n_points
    ratios = [len(rn.build_random_disk(radius, seed).positions) / lattice for seed in (1, 2, 3)]
    assert all(abs(ratio - 1) < 0.02 for ratio in ratios), ratios


def test_a_long_delaunay_bond_is_a_build_error_not_a_silent_spring(disk):
    with pytest.raises(rn.NetworkBuildError, match="longer than the 1 d0 allowed"):
        rn.delaunay_bonds(disk.positions, max_bond=1.0)


@pytest.mark.parametrize("seed", [0, -1, 2**31, 1.5, True, "1"])
def test_a_seed_out_of_range_is_refused(seed):
    with pytest.raises(rn.NetworkBuildError, match="network_seed must be an integer in 1 .. 2147483647"):
        rn.build_random_disk(10, seed)


def test_a_radius_too_small_for_an_interior_is_refused():
    with pytest.raises(rn.NetworkBuildError, match="radius >= 3"):
        rn.build_random_disk(2, 1)


def test_every_triangle_starts_counter_clockwise_once_ordered(disk):
    from diskimpact.network.lattice import triangles_from_bonds

    tris = triangles_from_bonds(disk.bonds, disk.positions)
    assert len(tris) == len(disk.bonds) - len(disk.positions) + 1 and np.all(signed_areas(disk.positions, tris) > 0)
