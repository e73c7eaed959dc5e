"""A checkout's committed results (diskimpact.checkout): the order git wrote them in must not
make one look stale, so a fresh clone reruns nothing it has and changes no committed file."""

import os
import subprocess
import sys

import pytest

from diskimpact.checkout import settle
from workflow_helpers import ROOT, dry_run_jobs, job_counts


def git(*args, cwd):
    return subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, check=True).stdout


@pytest.fixture
def committed_results(tmp_path):
    """A git checkout with results/{runs,tables,figures}, each file committed at another time."""
    repo = tmp_path / "repo"
    for number, name in enumerate(["figures/f.png", "runs/s/r.json", "tables/t.csv"]):
        path = repo / "results" / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(name)
        os.utime(path, ns=(10**18 + number, 10**18 + number))
    (repo / ".gitignore").write_text("*.npz\nlogs/\n")
    git("init", "--quiet", cwd=repo)
    git("add", ".", cwd=repo)
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "--quiet", "-m", "results", cwd=repo)
    return repo


def times(repo):
    return {p.relative_to(repo).as_posix(): p.stat().st_mtime_ns for p in (repo / "results").rglob("*") if p.is_file()}


def test_a_clean_checkout_gets_one_time_the_newest(committed_results):
    assert settle(["results"], runs="results/runs", cwd=committed_results) == 2
    assert set(times(committed_results).values()) == {10**18 + 2}


@pytest.mark.parametrize("change", ["modified", "untracked", "series among the runs"])
def test_a_changed_results_folder_keeps_every_time(committed_results, change):
    results = committed_results / "results"
    path = {"modified": results / "tables/t.csv", "untracked": results / "tables/new.csv",
            "series among the runs": results / "runs/s/r.npz"}[change]
    path.write_text("changed")
    before = times(committed_results)
    assert settle(["results"], runs="results/runs", cwd=committed_results) == 0
    assert times(committed_results) == before


def test_an_ignored_log_does_not_stop_settling(committed_results):
    (committed_results / "results" / "logs").mkdir()
    (committed_results / "results" / "logs" / "x.log").write_text("log")
    assert settle(["results"], runs="results/runs", cwd=committed_results) == 2


def test_a_held_lock_or_no_git_leaves_every_time(committed_results, tmp_path):
    (committed_results / ".snakemake" / "locks").mkdir(parents=True)
    (committed_results / ".snakemake" / "locks" / "0.input.lock").write_text("")
    assert settle(["results"], runs="results/runs", cwd=committed_results) == 0
    plain = tmp_path / "plain" / "results"
    plain.mkdir(parents=True)
    (plain / "t.csv").write_text("x")
    assert settle(["results"], cwd=plain.parent) == 0
    assert settle(["/abs/results", "../up"], cwd=committed_results) == 0


@pytest.mark.slow
def test_a_fresh_clone_reruns_nothing_committed_and_changes_no_committed_file(tmp_path):
    clone = tmp_path / "fresh clone"
    git("clone", "--quiet", "--no-checkout", str(ROOT), str(clone), cwd=tmp_path)
    git("checkout", "--quiet", git("rev-parse", "HEAD", cwd=ROOT).strip(), cwd=clone)

    def snakemake(*args):
        result = subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=clone, capture_output=True, text=True)
        assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
        return result

    jobs = dry_run_jobs(snakemake("-n", "--config", "profile=paper").stdout, "reason:")
    stale = [job for job in jobs if "Updated input files" in job[1]]
    assert stale == [], stale
    # what does run, runs because something the commit lacks is missing (or reads it)
    assert all("Missing output files" in reason or "Input files updated by another job" in reason
               for rule, reason in jobs), jobs
    assert not {"impact", "samples", "calibration_point"} & {rule for rule, _ in jobs}, jobs
    # the quick profile: planned whole, one figure built (its runs, tables and theory curves)
    counts = job_counts(snakemake("-n", "--config", "profile=quick").stdout)
    assert counts["impact"] > 0 and counts["samples"] > 0
    assert {"figure1", "figure3", "figure7"} <= set(counts)
    figure = "results/quick/figures/fig3_contact_time.png"
    snakemake("-j2", "--config", "profile=quick", "--", figure)
    assert (clone / figure).stat().st_size > 1000
    changed = [line for line in git("status", "--porcelain", "--untracked-files=all", cwd=clone).splitlines()
               if not line.startswith("?? results/quick/")]
    assert changed == [], changed
