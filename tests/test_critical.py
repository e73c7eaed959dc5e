"""The critical-velocity analysis on synthetic data with known answers."""

import math

import numpy as np
import pytest

from diskimpact.analysis import critical


def synthetic_cor(velocities, v_cr, x=1.2, elastic=0.95):
    """An elastic plateau that breaks into e ~ (v/v_cr)^-x above v_cr."""
    v = np.asarray(velocities)
    return np.where(v < v_cr, elastic, elastic * (v / v_cr) ** -x)


def test_crossing_velocity_interpolates_in_log_velocity():
    v = np.array([0.1, 0.2])
    assert critical.crossing_velocity(v, [0.0, 0.2], margin=0.1) == pytest.approx(math.sqrt(0.02))
    assert math.isnan(critical.crossing_velocity(v, [0.0, 0.05]))
    assert math.isnan(critical.crossing_velocity(v, [0.3, 0.4]))  # below the grid


def test_critical_velocity_found_with_bootstrap_interval():
    velocities = np.geomspace(0.03, 0.4, 25)
    reference = np.full_like(velocities, 0.95)
    rng = np.random.default_rng(1)
    samples = synthetic_cor(velocities, 0.12)[:, None] + rng.normal(0, 0.01, (25, 10))
    result = critical.critical_velocity(velocities, reference, samples, replicas=300)
    expected = 0.12 * ((0.95 - critical.MARGIN) / 0.95) ** (-1 / 1.2)
    assert result["v_cr"] == pytest.approx(expected, rel=0.03)
    assert result["low"] <= result["v_cr"] <= result["high"]


def test_linear_fit_recovers_slope_and_intercept():
    temperatures = np.array([0.02, 0.03, 0.04, 0.05])
    values = -2.0 * temperatures + 0.2
    rng = np.random.default_rng(2)
    replicas = values[:, None] + rng.normal(0, 1e-3, (4, 500))
    fit = critical.linear_fit_with_bootstrap(temperatures, values, replicas)
    assert fit["a"] == pytest.approx(-2.0) and fit["b"] == pytest.approx(0.2)
    assert fit["a_95"][0] < -2.0 < fit["a_95"][1]


def test_power_law_exponent_recovered():
    s = np.geomspace(1.1, 3.0, 12)
    result = critical.power_law_exponent(s, 0.8 * s**-1.2)
    assert result["x"] == pytest.approx(1.2)


def test_tasaki_ratio_scales_with_square_root_of_mass_and_temperature():
    assert critical.tasaki_ratio(1.0, 0.01, 0.02, 1459) == 0.0
    ratio = critical.tasaki_ratio(1.01, 0.002, 0.02, 1459)
    assert ratio == pytest.approx(1459 * 0.01 * 0.002 / math.sqrt(1459 * 0.02))


def test_the_step_bias_check_holds_each_relative_bound_against_the_standard_error_its_samples_show():
    """Only samples chosen by standard_error=F are checked: their bias bound against F x the
    standard error of their own mean (here 0.0145: 1e-3 is within 0.25 of it, 5e-3 is not)."""
    from diskimpact.analysis import temperature

    def samples(velocity, bias, tolerance="standard_error=0.25"):
        return [{"model": "A", "temperature": 0.03, "impact_velocity": velocity, "tag_role": "sample",
                 "tolerance": tolerance, "cor": cor, "predicted_error": bias, "dt": 0.0064,
                 "standard_error_predicted": 4e-3} for cor in (0.9, 0.95, 0.93)]

    rows = samples(0.1, 1e-3) + samples(0.2, 5e-3) + samples(0.3, 1e-3, tolerance="cor=0.001")
    rows.append({"model": "A", "temperature": 0.0, "impact_velocity": 0.1, "tag_role": "reference",
                 "tolerance": "cor=0.001", "cor": 0.96, "predicted_error": 1e-4, "dt": 0.01})
    check = temperature.step_bias_check(rows)
    assert check["count"] == 2 and check["within"] == 1
    first, second = check["points"]
    assert first["standard_error"] == pytest.approx(np.std([0.9, 0.95, 0.93], ddof=1) / math.sqrt(3))
    assert first["within"] and not second["within"] and first["fraction"] == 0.25
    assert check["largest_bias_over_standard_error"] == pytest.approx(5e-3 / first["standard_error"])
