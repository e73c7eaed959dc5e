"""What the workflow reruns: nothing when every output is up to date; after a change, only the
jobs it touches; a deleted or broken run is made again with what reads it, a broken record is
never read. On the session's quick profile (conftest.quick_results), put back as it was."""

import os
from pathlib import Path
import shutil

import pytest
import yaml

from config_checks import set_key
from diskimpact.invalid_records import MARKS, mark_path
from diskimpact.record import load_record
from workflow_helpers import ROOT, dry_run_jobs, job_counts, nothing_to_do

pytestmark = pytest.mark.slow   # every test plans or runs the workflow

QUICK = ("--config", "profile=quick")


def test_up_to_date_results_rerun_nothing(workflow, quick_results):
    assert nothing_to_do(workflow.snakemake("-n", *QUICK, f"results={quick_results}"))


def test_changing_one_velocity_reruns_only_its_jobs(workflow, quick_results, tmp_path):
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    quick = config["profiles"]["quick"]
    quick["cor_vs_velocity"]["velocities"][0] = 0.0123
    changed = tmp_path / "changed.yaml"
    changed.write_text(yaml.safe_dump(config))
    result = workflow.snakemake("-n", "--configfile", str(changed), "--config", f"results={quick_results}")
    counts = job_counts(result.stdout)
    assert counts["impact"] == len(quick["cor_vs_velocity"]["models"])
    for untouched in ("contact_time_table", "force_series_table", "figure2"):
        assert untouched not in counts


@pytest.mark.parametrize("pattern, reruns", [
    ("runs/temperature_sweep/*/s2.json", {"samples", "sweep_table", "critical_velocity", "figure4"}),
    ("runs/deformed_example/*.npz", {"impact", "figure6"}),
    ("static/L_R*.csv", {"static_contact_run", "static_contact_table", "figure2"}),
    # side files no table reads: a declared output of their impact, asked for by rule all
    ("runs/cor_vs_velocity/*.npz", {"impact"}),
    ("runs/temperature_sweep/*/s1.final.data", {"samples"}),
])
def test_a_deleted_run_is_rebuilt_with_what_reads_it(workflow, quick_results, tmp_path, pattern, reruns):
    deleted = sorted(quick_results.glob(pattern))[-1]
    shutil.move(deleted, tmp_path / deleted.name)   # and back, with its time, below
    try:
        counts = job_counts(workflow.snakemake("-n", *QUICK, f"results={quick_results}").stdout)
    finally:
        shutil.move(tmp_path / deleted.name, deleted)
    assert reruns <= set(counts), counts
    runs = {"impact", "samples", "static_contact_run"}
    assert sum(counts.get(rule, 0) for rule in runs) == 1, counts


def test_an_unreadable_record_is_rebuilt_not_read(workflow, quick_results, tmp_path):
    record = sorted((quick_results / "runs" / "contact_time").glob("*.json"))[0]
    saved = tmp_path / record.name
    shutil.copy2(record, saved)
    record.write_text('{"schema": "diskimpact.impact/2", "cor": ')
    shutil.copystat(saved, record)   # the same time as before: only its content is broken
    mark = mark_path(record, workflow.folder / MARKS)
    try:
        counts = job_counts(workflow.snakemake("-n", *QUICK, f"results={quick_results}").stdout)
        reason = mark.read_text()
    finally:
        shutil.copy2(saved, record)
        mark.unlink(missing_ok=True)   # made by the dry run, which ran nothing
    assert counts.get("impact") == 1 and "contact_time_table" in counts, counts
    assert str(record) in reason


def test_an_unreadable_record_is_rebuilt_once_and_then_stands(workflow, quick_results, tmp_path):
    out = tmp_path / "contact times"   # the quick profile's contact-time runs and table, copied
    for part in ("runs/contact_time", "tables/contact_time.csv"):
        (out / part).parent.mkdir(parents=True, exist_ok=True)
        copy = shutil.copytree if (quick_results / part).is_dir() else shutil.copy2
        copy(quick_results / part, out / part)
    target = f"{out}/tables/contact_time.csv"
    record = sorted((out / "runs" / "contact_time").glob("*.json"))[0]
    table = Path(target)
    before = table.stat().st_mtime_ns
    record.write_text("{not json")
    # older than everything (1 s after the epoch: Snakemake skips a time of 0): only the broken
    # content can make it rerun, through its mark (no metadata here: the copy was made by no job)
    os.utime(record, ns=(10**9, 10**9))
    workflow.snakemake("-j2", *QUICK, f"results={out}", "--", target)
    assert load_record(record).cor > 0
    assert table.stat().st_mtime_ns > before
    assert mark_path(record, workflow.folder / MARKS).exists()   # it stays an input of the job, older than the record
    assert nothing_to_do(workflow.snakemake("-n", *QUICK, f"results={out}", "--", target))


def test_a_deleted_calibration_point_is_made_again_with_the_table(workflow, tmp_path):
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    calibration = tmp_path / "calibration"
    shutil.copytree(ROOT / "results" / "calibration", calibration)
    moved = set_key(config, ("calibration", "table"), str(calibration / "calibration.csv"))
    (tmp_path / "moved.yaml").write_text(yaml.safe_dump(moved))
    args = ("-n", "--configfile", str(tmp_path / "moved.yaml"), "--config", f"results={tmp_path / 'out'}", "--",
            "calibrate")
    assert nothing_to_do(workflow.snakemake(*args))
    sorted((calibration / "points").glob("*.json"))[0].unlink()
    counts = {rule for rule, _ in dry_run_jobs(workflow.snakemake(*args).stdout, "reason:")}
    assert {"calibration_point", "calibration_table", "calibration_figures"} <= counts
