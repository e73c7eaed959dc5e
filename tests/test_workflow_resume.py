"""After a kill: `make reproduce` clears the stale lock the run left (diskimpact.stale_lock) and
reruns the jobs that were cut off."""

import os
from pathlib import Path
import signal
import subprocess
import sys
import time

import pytest
import yaml

from diskimpact.record import load_record
from diskimpact.stale_lock import is_stale, locked, runs_in
from workflow_helpers import copy_workflow, nothing_to_do


def test_a_lock_is_stale_only_when_no_snakemake_works_in_the_directory(tmp_path):
    assert not is_stale(tmp_path)                       # no lock at all
    (tmp_path / ".snakemake" / "locks").mkdir(parents=True)
    (tmp_path / ".snakemake" / "locks" / "0.output.lock").write_text("")
    running = subprocess.Popen(["bash", "-c", "exec -a snakemake sleep 60"], cwd=tmp_path)
    try:
        for _ in range(100):   # until exec has renamed it
            if running.pid in (runs_in(tmp_path) or []):
                break
            time.sleep(0.05)
        assert running.pid in runs_in(tmp_path)
        assert not is_stale(tmp_path)
        assert runs_in(tmp_path.parent) == [] or running.pid not in runs_in(tmp_path.parent)
    finally:
        running.kill()
        running.wait()
    assert is_stale(tmp_path)


@pytest.mark.slow
def test_make_reproduce_resumes_a_killed_run(tmp_path):
    workflow = copy_workflow(tmp_path / "work flow")   # its own: the kill leaves a lock there
    out = tmp_path / "killed"
    target = f"{out}/tables/contact_time.csv"
    bin_folder = Path(sys.executable).parent
    # what `make reproduce` runs, killed (with its jobs) once the first record is written
    command = [str(bin_folder / "snakemake"), "--profile", "profiles/local", "-j2", target,
               "--config", "profile=quick", f"results={out}"]
    run = subprocess.Popen(command, cwd=workflow.folder, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           start_new_session=True)
    deadline = time.monotonic() + 300
    while run.poll() is None and time.monotonic() < deadline and not list(out.glob("runs/*/*.json")):
        time.sleep(0.1)
    os.killpg(run.pid, signal.SIGKILL)
    run.wait()
    assert locked(workflow.folder) and not Path(target).exists()
    resumed = subprocess.run(["make", "-C", str(workflow.folder), "-o", "env", f"BIN={bin_folder}", "reproduce",
                              "PROFILE=quick", f"RESULTS={out}", f"TARGETS={target}"], capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stdout[-3000:] + resumed.stderr[-3000:]
    study = yaml.safe_load((workflow.folder / "config.yaml").read_text())["profiles"]["quick"]["contact_time"]
    runs = len(study["velocities"]) * sum(len(entry["radius"]) for entry in study["models"])
    records = sorted((out / "runs" / "contact_time").glob("*.json"))
    assert len(records) == runs and all(load_record(record).cor > 0 for record in records)
    with open(target) as table:
        assert len(table.readlines()) == 1 + len(records)
    assert nothing_to_do(workflow.snakemake("-n", "--config", "profile=quick", f"results={out}", "--", target))
