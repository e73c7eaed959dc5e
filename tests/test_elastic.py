"""Elastic constants by homogeneous strain on periodic networks: the triangular lattice's exact
Y = 2 kappa/sqrt(3), sigma = 1/3 with no relaxation, and a random network softer than affine."""

import math

import numpy as np
import pytest

from diskimpact.network import elastic


def test_the_triangular_lattice_has_its_exact_constants_and_relaxes_nothing():
    sample = elastic.triangular_periodic_sample(12, 10)
    for relax in (False, True):
        constants = elastic.elastic_constants(sample, relax=relax)
        assert constants.youngs_modulus == pytest.approx(2 / math.sqrt(3), rel=1e-12)
        assert constants.poisson_ratio == pytest.approx(1 / 3, rel=1e-12)
        assert constants.density == pytest.approx(2 / math.sqrt(3), rel=1e-12)
        assert constants.bar_speed == pytest.approx(1.0, rel=1e-12)
        assert constants.longitudinal_speed == pytest.approx(math.sqrt(9 / 8), rel=1e-12)
        assert constants.transverse_speed == pytest.approx(math.sqrt(3 / 8), rel=1e-12)
        assert constants.anisotropy < 1e-12


def test_the_stiffness_scales_with_the_spring_constant():
    sample = elastic.triangular_periodic_sample(6, 6)
    assert elastic.elastic_constants(sample, spring_constant=3.0).youngs_modulus == \
        pytest.approx(3 * 2 / math.sqrt(3), rel=1e-12)


@pytest.fixture(scope="module")
def random_sample():
    return elastic.random_periodic_sample(30, 4)


def test_a_random_periodic_network_is_a_full_triangulation(random_sample):
    assert len(random_sample.bonds) == 3 * len(random_sample.positions)   # Euler on the torus
    assert np.linalg.norm(random_sample.vectors, axis=1).min() >= elastic.MIN_SPACING * (1 - 1e-12)


def test_the_random_network_is_softer_than_affine_and_isotropic(random_sample):
    affine = elastic.elastic_constants(random_sample, relax=False)
    relaxed = elastic.elastic_constants(random_sample)
    # central forces, affine: the Cauchy relation C12 = C66, so sigma = 1/3 in 2D
    assert affine.poisson_ratio == pytest.approx(1 / 3, abs=0.01)
    assert relaxed.youngs_modulus < 0.9 * affine.youngs_modulus
    assert relaxed.poisson_ratio < affine.poisson_ratio - 0.02
    assert relaxed.anisotropy < 0.06 and affine.anisotropy < 0.06
    assert 1.0 < relaxed.youngs_modulus < 1.2 and 0.26 < relaxed.poisson_ratio < 0.31


def test_the_relaxed_energy_is_the_least_over_displacements(random_sample):
    # C relaxed is affine minus a positive semi-definite part: no strain gets stiffer
    difference = (elastic.elastic_constants(random_sample, relax=False).stiffness
                  - elastic.elastic_constants(random_sample).stiffness)
    assert np.linalg.eigvalsh(0.5 * (difference + difference.T)).min() > -1e-12
