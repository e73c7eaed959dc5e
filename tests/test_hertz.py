"""The seed's 2D Hertz law, stated once in diskimpact.hertz, and its users."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from diskimpact import hertz
from diskimpact.analysis import theory
from diskimpact.modal import rim

SIGMA = 1.0 / 3.0


def test_hertz_force_inverts_the_seed_law():
    for h in (1e-8, 1e-4, 1e-3, 1e-2, 0.1, 0.6):
        force = hertz.hertz_force(h, SIGMA)
        seed = force / math.pi * (math.log(4 * math.pi / (force * (1 - SIGMA**2))) - 1)
        assert seed == pytest.approx(h, rel=1e-12)


def test_hertz_force_keeps_the_shape_of_its_argument():
    compressions = np.array([[1e-5, 1e-3], [0.02, 0.2]])
    forces = hertz.hertz_force(compressions)
    assert forces.shape == (2, 2)
    np.testing.assert_allclose(hertz.hertz_compression(forces), compressions, rtol=1e-12)
    assert np.all(np.diff(forces.ravel()) > 0)
    assert isinstance(hertz.hertz_force(0.01), float)
    assert isinstance(hertz.hertz_compression(0.1), float)
    assert hertz.hertz_force(np.array([0.01]))[0] == hertz.hertz_force(0.01)


def test_hertz_force_vanishes_without_compression():
    assert hertz.hertz_force(0.0) == 0.0 and hertz.hertz_force(-0.1) == 0.0
    np.testing.assert_array_equal(hertz.hertz_force(np.array([-1.0, 0.0])), [0.0, 0.0])


def test_force_limit_is_where_the_compression_turns_over():
    limit = hertz.force_limit(SIGMA)
    assert limit == pytest.approx(4 * math.pi * math.exp(-2) / (1 - SIGMA**2), rel=1e-15)
    top = hertz.hertz_compression(limit, SIGMA)
    assert top == pytest.approx(hertz.max_compression(SIGMA), rel=1e-15)
    assert top == pytest.approx(limit / math.pi, rel=1e-15)  # ln(...) = 2 there
    assert hertz.hertz_compression(0.99 * limit) < top > hertz.hertz_compression(1.01 * limit)


def test_hertz_force_refuses_compressions_beyond_the_law():
    for compression in (hertz.max_compression(SIGMA), 0.7, np.array([0.1, 0.7])):
        with pytest.raises(ValueError, match="must stay below 0.609"):
            hertz.hertz_force(compression, SIGMA)


def test_law_scales_with_young_and_radius():
    young, radius = 3.0, 0.5
    for force in (1e-4, 0.1):
        assert hertz.hertz_compression(force, SIGMA, young, radius) == pytest.approx(
            radius * hertz.hertz_compression(force / (young * radius), SIGMA), rel=1e-14)
    assert hertz.hertz_force(0.01, SIGMA, young, radius) == pytest.approx(
        young * radius * hertz.hertz_force(0.01 / radius, SIGMA), rel=1e-13)


def test_hertz_numbers_unchanged():
    """The values model B's window estimate had before the law moved here."""
    assert hertz.hertz_force(1e-3, SIGMA) == pytest.approx(3.2447387384161304e-04, rel=1e-14)
    assert hertz.quasistatic_compression(0.1, math.pi, SIGMA) == pytest.approx(
        0.1978528395648422, rel=1e-14)


@pytest.mark.parametrize("velocity", [0.001, 0.01, 0.2])
def test_quasistatic_compression_takes_up_the_kinetic_energy(velocity):
    compression = hertz.quasistatic_compression(velocity, math.pi, SIGMA)
    work = quad(lambda h: hertz.hertz_force(h, SIGMA), 0.0, compression, epsabs=0, limit=200)[0]
    assert work == pytest.approx(0.5 * math.pi * velocity**2, rel=1e-6)  # 24-point sum: 5e-8


def test_quasistatic_compression_refuses_too_fast_impacts():
    with pytest.raises(ValueError, match="too fast"):
        hertz.quasistatic_compression(0.4, math.pi, SIGMA)


def test_theory_and_model_b_use_this_law():
    assert theory.hertz_force is hertz.hertz_force
    assert theory.hertz_compression is hertz.hertz_compression
    assert rim.quasistatic_compression is hertz.quasistatic_compression


def test_gerl_zippelius_differs_from_the_seed_law_by_its_constant_only():
    from diskimpact.hertz import gerl_zippelius_compression

    f = np.array([1e-4, 1e-3, 1e-2])
    gap = (hertz.hertz_compression(f) - gerl_zippelius_compression(f)) * math.pi / f
    assert gap == pytest.approx(np.full(3, math.log(1 / (1 - 1 / 9)) + 1 / 3))
    assert gerl_zippelius_compression(1e-3) == pytest.approx(float(gerl_zippelius_compression(f)[1]))
