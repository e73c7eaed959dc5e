"""The numbers results/README.md quotes, computed from small synthetic tables."""

import pytest

from diskimpact import models
from diskimpact.analysis import summary


def row(model, v, cor, knob=None, **fields):
    """A table row as analysis.tables writes it (curve from the registry, tags as tag_*)."""
    base = {"model": model, "impact_velocity": v, "cor": cor, "radius": None, "modes": None,
            "wall_decay": 100.0 if model in ("A", "L") else 500.0, "lattice_angle": 0.0 if model in ("A", "L") else None,
            "dt": 1.6e-3 if model in ("A", "L") else 5e-3, "temperature": 0.0, "seed": 1, "tag_knob": knob}
    base |= fields
    spec = models.get(model)
    base["curve"] = spec.curve_label(base)
    base["disk_radius"] = spec.disk_radius(base)
    return base


def test_cor_summary_compares_the_largest_lattice_with_the_largest_continuum():
    rows = [row("A", 0.1, 0.96, radius=20), row("A", 0.2, 0.92, radius=20),
            row("A", 0.1, 0.90, radius=10), row("L", 0.1, 0.95, radius=20),
            row("B", 0.1, 0.949, modes=437), row("B", 0.2, 0.887, modes=437),
            row("B", 0.1, 0.950, modes=1189), row("B", 0.2, 0.889, modes=1189)]
    for order in (rows, rows[::-1]):   # whatever the order of the config
        result = summary.cor_summary(order)
        assert result["lattice_continuum_compared"] == ["A R20", "B 1189"]
        assert result["max_abs_lattice_minus_continuum_high_velocity"] == pytest.approx(0.031)
        assert result["max_abs_continuum_mode_count_difference"] == pytest.approx(0.002)
        assert result["max_abs_lattice_radius_difference"] == pytest.approx(0.06)


def test_a_vs_b_extrapolates_model_a_linearly_in_inverse_radius():
    rows = [row("A", 0.1, 0.95 + 0.4 / r, "radius", radius=r) for r in (10, 20, 40)]
    rows += [row("A", 0.1, 0.97, "wall_decay", radius=20, wall_decay=25.0),
             row("A", 0.1, 0.95 + 0.4 / 20, "wall_decay", radius=20),
             row("A", 0.1, 0.975, "lattice_angle", radius=20, lattice_angle=30.0),
             row("A", 0.1, 0.95 + 0.4 / 20, "lattice_angle", radius=20),
             row("B", 0.1, 0.949, "none", modes=1189)]
    result = summary.a_vs_b_summary(rows)[0.1]
    assert result["lattice_extrapolated_R_to_infinity"] == pytest.approx(0.95)
    assert result["lattice_gap_extrapolated"] == pytest.approx(0.001)
    assert result["continuum"] == 0.949
    assert result["variant_radius"] == 20
    assert result["lattice_by_wall_aR"] == {500.0: 0.97, 2000.0: 0.95 + 0.4 / 20}
    assert result["lattice_by_lattice_angle"] == {0.0: 0.95 + 0.4 / 20, 30.0: 0.975}


def test_a_vs_b_keeps_each_lattice_model_radius_series_apart():
    rows = [row("A", 0.1, 0.95 + 0.4 / r, "radius", radius=r) for r in (10, 20, 40)]
    rows += [row("L", 0.1, 0.94 + 0.2 / r, "radius", radius=r) for r in (10, 20, 40)]
    rows += [row("B", 0.1, 0.949, "none", modes=1189)]
    for r in rows:
        r["tag_series"] = {"A": 1, "B": 2, "L": 3}[r["model"]]
    result = summary.a_vs_b_summary(rows)[0.1]
    assert result["lattice_extrapolated_R_to_infinity"] == pytest.approx(0.95)
    assert result["linearised_extrapolated_R_to_infinity"] == pytest.approx(0.94)
    assert result["lattice_gap_extrapolated"] == pytest.approx(0.001)
    assert result["linearised_gap_extrapolated"] == pytest.approx(-0.009)
    assert result["linearised_by_radius"][40] == pytest.approx(0.945)


def test_contact_time_summary_fits_every_radius():
    import math

    rows = [{"disk_radius": float(r), "impact_velocity": v, "plastic": 0,
             "contact_time": 1.02 * math.pi * math.sqrt(math.log(4 / v)) * (1 + 0.01 * r / 40)}
            for r in (40, 80) for v in (0.01, 0.1)]
    rows.append({"disk_radius": 80.0, "impact_velocity": 0.2, "plastic": 1, "contact_time": 5.3,
                 "cor": 0.5})
    result = summary.contact_time_summary(rows)
    assert result["all_radii"]["alpha"] == pytest.approx(1.02 * 1.015, rel=1e-6)
    assert result["all_radii"]["points"] == 4  # the plastic run is left out
    assert result["plastic_runs_left_out"][0]["radius"] == 80
    assert result["per_radius"][40]["increases_as_velocity_falls"]
    assert result["lattice_time_increases_with_radius"]


def test_decomposition_splits_a_minus_b_into_nonlinearity_and_discreteness():
    rows = [row("A", 0.1, 0.966, radius=20), row("A", 0.25, 0.38, radius=20, plastic=1),
            row("L", 0.1, 0.959, radius=20), row("L", 0.25, 0.864, radius=20),
            row("L", 0.1, 0.93, radius=10),
            row("B", 0.1, 0.951, modes=1189), row("B", 0.25, 0.863, modes=1189)]
    result = summary.decomposition(rows)
    assert result["curves"] == ["A R20", "L R20", "B 1189"]
    at = result["by_velocity"][0.1]
    assert at["lattice_minus_linearised"] + at["linearised_minus_continuum"] == pytest.approx(
        at["lattice_minus_continuum"])
    assert at["nonlinear_share"] == pytest.approx(0.007 / 0.015)
    assert result["by_velocity"][0.25]["lattice_plastic"] is True
    assert summary.decomposition([r for r in rows if r["model"] != "L"]) is None


def test_two_models_of_one_role_are_refused_naming_both():
    class Twin(type(models.get("B"))):
        name = "TWIN"
        label = "model B's twin"

    models.register(Twin())
    try:
        rows = [row("A", 0.1, 0.96, radius=20), row("B", 0.1, 0.95, modes=437), row("TWIN", 0.1, 0.95, modes=437)]
        with pytest.raises(ValueError, match="models B and TWIN both have the role 'continuum'"):
            summary.cor_summary(rows)
    finally:
        models.unregister("TWIN")
