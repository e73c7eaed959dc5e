"""Continuum theory: the 2D Hertz law, the quasi-static impact, contact-time formulas."""

import math

import numpy as np
import pytest

from diskimpact import hertz
from diskimpact.analysis import theory


def test_theory_hertz_law_is_the_hertz_module():
    """analysis calls theory.hertz_force(array): the law of diskimpact.hertz, at sigma = 1/3."""
    compressions = np.array([1e-5, 1e-3, 0.02, 0.2])
    np.testing.assert_array_equal(theory.hertz_force(compressions),
                                  hertz.hertz_force(compressions, 1 / 3))
    assert theory.hertz_compression is hertz.hertz_compression


def test_hertz_force_approaches_its_small_compression_limit():
    # F ~ pi Y h / ln(4R/h) as h -> 0: the ratio tends to 1 with logarithmic corrections.
    ratios = [theory.hertz_force(h) / float(theory.quasistatic_force(h)) for h in (1e-3, 1e-6, 1e-12)]
    deviations = [abs(r - 1) for r in ratios]
    assert deviations == sorted(deviations, reverse=True)
    assert deviations[-1] < 0.1  # 0.92 at h = 1e-12 R: the corrections are ln(ln) slow


def test_elastic_quasistatic_impact_returns_all_energy():
    impact = theory.quasistatic_impact(0.01, damping=0.0)
    assert impact.cor == pytest.approx(1.0, abs=1e-8)


def test_quasistatic_cor_falls_with_velocity():
    cors = [theory.quasistatic_impact(v, damping=0.05).cor for v in (0.001, 0.01, 0.1)]
    assert all(0 < e < 1 for e in cors)
    assert cors == sorted(cors, reverse=True)


def test_quasistatic_dissipative_force_vanishes_at_the_turning_point():
    impact = theory.quasistatic_impact(0.01, damping=0.1)
    turn = np.argmax(impact.compression)
    elastic = theory.quasistatic_force(impact.compression[turn])
    assert impact.force[turn] == pytest.approx(float(elastic), rel=1e-3)


def test_damping_for_cor_roundtrips():
    damping = theory.damping_for_cor(0.01, 0.95)
    assert theory.quasistatic_impact(0.01, damping).cor == pytest.approx(0.95, abs=1e-8)


@pytest.mark.parametrize("velocity", [1e-3, 1e-2, 1e-1])
def test_contact_times_agree_with_gerl_zippelius_formula(velocity):
    formula = float(theory.gerl_zippelius_contact_time(velocity))
    assert formula == pytest.approx(math.pi * math.sqrt(math.log(4 / velocity)))
    assert theory.quasistatic_impact(velocity).contact_time == pytest.approx(formula, rel=0.07)
    assert theory.hertz_contact_time(velocity) == pytest.approx(formula, rel=0.03)
