"""The quick profile, built once for the session (conftest.quick_results): every figure, the
movie and the report, every file an impact writes declared, and the physics its tables show."""

import csv
import json

import pytest
import yaml

from workflow_helpers import ROOT

pytestmark = pytest.mark.slow   # each test reads the quick profile's build

FIGURES = ("fig1_cor_vs_velocity", "fig2_force_vs_compression", "fig3_contact_time", "fig4_cor_vs_scaled_velocity",
           "fig5_critical_velocity", "fig6_deformed_disk", "fig7_a_vs_b")


def read_rows(path):
    with path.open() as handle:
        return list(csv.DictReader(handle))


def test_quick_profile_builds_every_figure_and_the_movie(quick_results):
    for name in FIGURES:
        for ext in ("png", "pdf"):
            assert (quick_results / "figures" / f"{name}.{ext}").stat().st_size > 1000
    movies = list((quick_results / "movies" / "trajectories").glob("*.gif"))
    assert len(movies) == 1 and movies[0].stat().st_size > 1000
    strain = read_rows(next((quick_results / "tables" / "trajectories").glob("*.csv")))
    assert len(strain) >= 10   # frames enough to see the contact


def test_quick_cor_table_is_physical(quick_results):
    rows = read_rows(quick_results / "tables" / "cor_T0.csv")
    assert {row["model"] for row in rows} == {"A", "B", "L"}
    assert all(0 < float(row["cor"]) <= 1 for row in rows)
    # model L (A's network, linearised) lies with A at the lowest velocity
    low = min(float(row["impact_velocity"]) for row in rows)
    cor = {row["model"]: float(row["cor"]) for row in rows if float(row["impact_velocity"]) == low
           and row["model"] in ("A", "L")}
    assert abs(cor["A"] - cor["L"]) < 2e-3
    assert all(abs(float(row["energy_drift"])) < 1e-5 for row in rows)


def test_quick_profile_measures_the_static_law_and_the_decomposition(quick_results):
    config = yaml.safe_load((ROOT / "config.yaml").read_text())["profiles"]["quick"]["static_contact"]
    rows = read_rows(quick_results / "tables" / "static_contact.csv")
    runs = sum(len(entry["radius"]) for entry in config["models"])
    assert len(rows) == runs * config["loads"][2]
    assert all(float(row["wall_force_error"]) < 1e-6 and float(row["compression"]) > 0 for row in rows)
    summary = json.loads((quick_results / "tables" / "static_contact.json").read_text())
    assert len(summary["runs"]) == runs
    decomposition = json.loads((quick_results / "tables" / "summary.json").read_text())["decomposition"]
    assert decomposition["curves"][1].startswith("L ")
    for entry in decomposition["by_velocity"].values():
        assert entry["lattice_minus_linearised"] + entry["linearised_minus_continuum"] == pytest.approx(
            entry["lattice_minus_continuum"])
    sweep = read_rows(quick_results / "tables" / "temperature_sweep.csv")
    assert {row["model"] for row in sweep} == {"A", "B", "L"}


def test_quick_contact_times_grow_with_radius(quick_results):
    rows = read_rows(quick_results / "tables" / "contact_time.csv")
    by_velocity = {}
    for row in rows:
        by_velocity.setdefault(row["impact_velocity"], []).append(
            (int(row["radius"]), float(row["contact_time_lattice"])))
    for pairs in by_velocity.values():
        times = [tau for _, tau in sorted(pairs)]
        assert len(times) >= 2 and times == sorted(times), pairs


def test_quick_sweep_finds_model_a_critical_velocity_at_each_temperature(quick_results):
    critical = [row for row in read_rows(quick_results / "tables" / "critical_velocity.csv") if row["model"] == "A"]
    assert len(critical) >= 2
    assert all(0 < float(row["v_cr"]) < 1 for row in critical), critical
    law = json.loads((quick_results / "tables" / "critical_velocity.json").read_text())["linear_law_lattice"]
    assert law is not None and law["a"] < 0   # a hotter disk yields at a lower velocity


def test_every_file_an_impact_writes_is_declared(quick_results):
    undeclared = [p for p in (quick_results / "runs").rglob("*")
                  if p.is_file() and not p.name.endswith((".json", ".npz", ".final.data"))]
    assert undeclared == []
    for record in (quick_results / "runs").rglob("*.json"):
        stem = record.with_suffix("")
        assert stem.with_name(stem.name + ".npz").exists() and stem.with_name(stem.name + ".final.data").exists()


def test_report_builds_with_every_figure(workflow, quick_results, tmp_path):
    report = tmp_path / "report.html"
    workflow.snakemake("--report", str(report), "--config", "profile=quick", f"results={quick_results}")
    html = report.read_text(errors="replace")
    assert all(f"fig{k}_" in html for k in range(1, 8))
