"""After a kill: `make reproduce` clears the stale lock the run left (diskimpact.stale_lock) and
reruns the jobs that were cut off; after a SIGTERM or SIGINT it has stopped, jobs and all,
within seconds (diskimpact.interruptible), and runs again without a hand --unlock."""

import glob
import os
from pathlib import Path
import signal
import subprocess
import sys
import time
import uuid

import pytest
import yaml

from diskimpact.record import load_record
from diskimpact.stale_lock import is_stale, locked, runs_in
from workflow_helpers import copy_workflow, nothing_to_do

# Two jobs, one on each core, each of which outlives the signal by far (R = 36: 10 to 14 s of CPU)
STOPPED_STUDY = {"velocities": [0.01, 0.02], "models": [{"model": "A", "radius": [36], "dt": 6.4e-3}]}
STOPPED_WITHIN_SECONDS = 5    # measured: 1 to 2.2 s on 2 loaded cores, the jobs killed and Snakemake ended
MARK = "DISKIMPACT_TEST_RUN"  # in the environment of every process of one test's run


def make_reproduce(workflow, out, target):
    """The `make reproduce` command line that builds `target` in `workflow` into `out`."""
    return ["make", "-C", str(workflow.folder), "-o", "env", f"BIN={Path(sys.executable).parent}", "reproduce",
            "PROFILE=quick", f"RESULTS={out}", f"TARGETS={target}"]


def processes_marked(mark):
    """The command lines of the processes whose environment holds MARK=`mark`: whatever a command
    started, in whichever session or process group."""
    found = []
    for entry in Path("/proc").iterdir():
        try:
            if entry.name.isdigit() and f"{MARK}={mark}".encode() in (entry / "environ").read_bytes().split(b"\0"):
                found.append((entry / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace"))
        except OSError:
            continue          # it ended while we looked, or is not ours
    return found


def seconds_until(condition, limit):
    """How long until condition() holds, polled every 0.1 s; `limit` at most."""
    start = time.monotonic()
    while not condition() and time.monotonic() < start + limit:
        time.sleep(0.1)
    return time.monotonic() - start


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
    resumed = subprocess.run(make_reproduce(workflow, out, target), capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stdout[-3000:] + resumed.stderr[-3000:]
    study = yaml.safe_load((workflow.folder / "config.yaml").read_text())["profiles"]["quick"]["contact_time"]
    runs = len(study["velocities"]) * sum(len(entry["radius"]) for entry in study["models"])
    records = sorted((out / "runs" / "contact_time").glob("*.json"))
    assert len(records) == runs and all(load_record(record).cor > 0 for record in records)
    with open(target) as table:
        assert len(table.readlines()) == 1 + len(records)
    assert nothing_to_do(workflow.snakemake("-n", "--config", "profile=quick", f"results={out}", "--", target))


@pytest.mark.slow
@pytest.mark.parametrize("signal_to, stop", [
    # SIGTERM to make alone (kill, timeout --foreground) reaches the wrapper as these do: its
    # fast tests (test_interruptible.py) cover it, and each of these costs 35-45 s
    ("group", signal.SIGINT),        # Ctrl-C in a terminal
    ("group", signal.SIGTERM),       # timeout, the case that hung
], ids=["SIGINT to its group", "SIGTERM to its group"])
def test_make_reproduce_stops_on_a_signal_and_resumes(tmp_path, signal_to, stop):
    workflow = copy_workflow(tmp_path / "work flow")
    config = yaml.safe_load((workflow.folder / "config.yaml").read_text())
    config["profiles"]["quick"]["contact_time"] = STOPPED_STUDY
    (workflow.folder / "config.yaml").write_text(yaml.safe_dump(config))
    out, scratch, mark = tmp_path / "stopped", tmp_path / "tmp", uuid.uuid4().hex
    scratch.mkdir()
    target = f"{out}/tables/contact_time.csv"
    command = make_reproduce(workflow, out, target)
    run = subprocess.Popen(command, env=os.environ | {"TMPDIR": str(scratch), MARK: mark},
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    # both jobs inside their LAMMPS run (a SIGINT stops Python code at once, not LAMMPS): model A's
    # deck logs to log.lammps in a scratch folder under the jobs' TMPDIR
    seconds_until(lambda: len(glob.glob(f"{scratch}/**/log.lammps", recursive=True)) == 2, 120)
    time.sleep(0.5)
    (os.kill if signal_to == "make" else os.killpg)(run.pid, stop)
    assert seconds_until(lambda: not processes_marked(mark), 30) < STOPPED_WITHIN_SECONDS, processes_marked(mark)
    assert run.wait() != 0 and not locked(workflow.folder)                # Snakemake unlocked, as it ended
    assert not Path(target).exists() and not list(out.rglob("*.json"))   # no job finished, none began
    assert not list(out.rglob(".*.tmp")) and not list(scratch.iterdir())  # no staged file, no TMPDIR left
    resumed = subprocess.run(command, env=os.environ | {"TMPDIR": str(scratch)}, capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stdout[-3000:] + resumed.stderr[-3000:]
    records = sorted((out / "runs" / "contact_time").glob("*.json"))
    assert len(records) == len(STOPPED_STUDY["velocities"]) and all(load_record(record).cor > 0 for record in records)
    with open(target) as table:
        assert len(table.readlines()) == 1 + len(records)
    assert nothing_to_do(workflow.snakemake("-n", "--config", "profile=quick", f"results={out}", "--", target))
