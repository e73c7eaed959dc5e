"""The Snakemake workflow: the DAG is clean, the quick profile runs end to end, reruns are minimal."""

import csv
from pathlib import Path
import re
import shutil
import subprocess
import sys

import pytest
import yaml

from diskimpact.invalid_records import MARKS, mark_path

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"),
             "--directory", str(ROOT)]


def snakemake(*args, check=True):
    result = subprocess.run([*SNAKEMAKE, *args], capture_output=True, text=True, cwd=ROOT)
    if check and result.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{result.stdout}\n{result.stderr}")
    return result


def job_counts(dry_run_output):
    """{rule: count} from the 'Job stats' table of a dry run."""
    table = dry_run_output.split("Job stats:")[-1]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M)
            if m.group(1) != "total"}


@pytest.mark.parametrize("profile", ["quick", "paper"])
def test_dry_run_is_clean(profile, tmp_path):
    result = snakemake("-n", "--config", f"profile={profile}", f"results={tmp_path}")
    counts = job_counts(result.stdout)
    assert counts["impact"] > 0 and counts["samples"] > 0
    assert "figure_cor_vs_velocity" in counts


def test_config_entry_with_another_models_knob_is_refused_before_anything_runs(tmp_path):
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    config["profiles"]["quick"]["cor_vs_velocity"]["models"].append({"model": "B", "radius": 5})
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(config))
    result = snakemake("-n", "--configfile", str(bad), "--config", f"results={tmp_path}", check=False)
    assert result.returncode != 0
    assert "model B has no setting 'radius'" in result.stdout + result.stderr


def test_every_file_an_impact_writes_is_declared(quick_results):
    undeclared = [p for p in (quick_results / "runs").rglob("*")
                  if p.is_file() and not p.name.endswith((".json", ".npz", ".final.data"))]
    assert undeclared == []
    for record in (quick_results / "runs").rglob("*.json"):
        stem = record.with_suffix("")
        assert stem.with_name(stem.name + ".npz").exists() and stem.with_name(stem.name + ".final.data").exists()


def test_config_schema_rejects_bad_values(tmp_path):
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    config["profiles"]["quick"]["cor_vs_velocity"]["velocities"] = [-0.1]
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(config))
    result = snakemake("-n", "--configfile", str(bad), check=False)
    assert result.returncode != 0
    assert "velocities" in (result.stdout + result.stderr)


@pytest.fixture(scope="module")
def quick_results(tmp_path_factory):
    out = tmp_path_factory.mktemp("quick results")  # a space: every path in every rule must be quoted
    snakemake("-j2", "--config", "profile=quick", f"results={out}")
    return out


def read_rows(path):
    with path.open() as handle:
        return list(csv.DictReader(handle))


def test_quick_profile_builds_every_figure(quick_results):
    for name in ("fig1_cor_vs_velocity", "fig2_force_vs_compression", "fig3_contact_time"):
        for ext in ("png", "pdf"):
            assert (quick_results / "figures" / f"{name}.{ext}").stat().st_size > 1000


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
    import json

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
        assert times == sorted(times), pairs


def test_changing_one_velocity_reruns_only_its_jobs(quick_results, tmp_path):
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    quick = config["profiles"]["quick"]
    quick["cor_vs_velocity"]["velocities"][0] = 0.0123
    changed = tmp_path / "changed.yaml"
    changed.write_text(yaml.safe_dump(config))
    result = snakemake("-n", "--configfile", str(changed), "--config", f"results={quick_results}")
    counts = job_counts(result.stdout)
    assert counts["impact"] == len(quick["cor_vs_velocity"]["models"])
    for untouched in ("contact_time_table", "force_series_table", "figure_force_vs_compression"):
        assert untouched not in counts


@pytest.mark.parametrize("pattern, reruns", [
    ("runs/temperature_sweep/*/s3.json", {"samples", "sweep_table", "critical_velocity", "figure_cor_vs_scaled_velocity"}),
    ("runs/deformed_example/*.npz", {"impact", "figure_deformed_disk"}),
    ("static/L_R20.csv", {"static_contact_run", "static_contact_table", "figure_force_vs_compression"}),
])
def test_a_deleted_run_is_rebuilt_with_what_reads_it(quick_results, tmp_path, pattern, reruns):
    deleted = next(quick_results.glob(pattern))
    shutil.move(deleted, tmp_path / deleted.name)   # and back, with its time, below
    try:
        counts = job_counts(snakemake("-n", "--config", "profile=quick", f"results={quick_results}").stdout)
    finally:
        shutil.move(tmp_path / deleted.name, deleted)
    assert reruns <= set(counts), counts
    runs = {"impact", "samples", "static_contact_run"}
    assert sum(counts.get(rule, 0) for rule in runs) == 1, counts


def test_an_unreadable_record_is_rebuilt_not_read(quick_results, tmp_path):
    record = next((quick_results / "runs" / "contact_time").glob("*.json"))
    saved = tmp_path / record.name
    shutil.copy2(record, saved)
    record.write_text('{"schema": "diskimpact.impact/2", "cor": ')
    shutil.copystat(saved, record)   # the same time as before: only its content is broken
    try:
        counts = job_counts(snakemake("-n", "--config", "profile=quick", f"results={quick_results}").stdout)
        reason = mark_path(record, ROOT / MARKS).read_text()
    finally:
        shutil.copy2(saved, record)
        mark_path(record, ROOT / MARKS).unlink(missing_ok=True)   # made by the dry run, which ran nothing
    assert counts.get("impact") == 1 and "contact_time_table" in counts, counts
    assert str(record) in reason


def test_up_to_date_results_rerun_nothing(quick_results):
    result = snakemake("-n", "--config", "profile=quick", f"results={quick_results}")
    assert "Nothing to be done" in result.stdout + result.stderr


def test_report_builds_with_every_figure(quick_results, tmp_path):
    report = tmp_path / "report.html"
    snakemake("--report", str(report), "--config", "profile=quick", f"results={quick_results}")
    html = report.read_text(errors="replace")
    assert all(f"fig{k}_" in html for k in range(1, 8))
