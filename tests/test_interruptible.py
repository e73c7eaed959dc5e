"""diskimpact.interruptible: a stop signal, or the wrapper's own end, ends the command's jobs at
once (never the command itself: Snakemake), what outlives the grace is killed, and nothing
temporary stays behind."""

from pathlib import Path
import shlex
import signal
import subprocess
import sys
import time

import pytest

from diskimpact.interruptible import run

WRAPPER = [sys.executable, "-m", "diskimpact.interruptible"]


def started(command, folder, runner=WRAPPER):
    """`command` run by `runner` (the wrapper, or a keeper alone), once its job has written
    folder/job.pid."""
    wrapper = subprocess.Popen(runner + command, cwd=folder)
    for _ in range(100):
        if (folder / "job.pid").exists() and (folder / "job.pid").read_text().strip():
            break
        time.sleep(0.05)
    return wrapper


def alive(pid):
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


@pytest.mark.parametrize("stop", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP], ids=lambda stop: stop.name)
def test_a_stop_signal_ends_the_jobs_and_the_command_ends_by_itself(tmp_path, stop):
    # the command, like Snakemake, ends when its job does; a TERM to itself would be noted
    leader = 'trap "echo signalled > leader" TERM INT HUP; sleep 60 & echo $! > job.pid; wait'
    wrapper = started(["sh", "-c", leader], tmp_path)
    job = int((tmp_path / "job.pid").read_text())
    begun = time.monotonic()
    wrapper.send_signal(stop)
    assert wrapper.wait(timeout=10) == -stop        # it ends by the signal it was sent
    assert time.monotonic() - begun < 2 and not alive(job)
    assert not (tmp_path / "leader").exists()


def test_a_job_that_ignores_sigterm_is_killed_after_the_grace(tmp_path):
    keeper = [sys.executable, "-c", "import sys; from diskimpact.interruptible import keep; "
                                    "sys.exit(keep(sys.argv[1:], grace=1))"]
    wrapper = started(["sh", "-c", 'trap "" TERM; sleep 60 & echo $! > job.pid; wait'], tmp_path, keeper)
    begun = time.monotonic()
    wrapper.send_signal(signal.SIGTERM)
    assert wrapper.wait(timeout=10) == 128 + signal.SIGKILL   # the command too: SIGKILL ended it
    assert 1 <= time.monotonic() - begun < 4 and not alive(int((tmp_path / "job.pid").read_text()))


@pytest.mark.parametrize("killed", ["the wrapper", "its parent"])
def test_the_jobs_stop_when_the_wrapper_or_its_parent_is_killed(tmp_path, killed):
    job = "sleep 60 & echo $! > job.pid; wait"
    if killed == "the wrapper":
        process = started(["sh", "-c", job], tmp_path)
    else:                            # make, killed with SIGKILL: its shell stands in for it here
        process = started(["sh", "-c", f"{shlex.join(WRAPPER)} sh -c {shlex.quote(job)}; true"], tmp_path, runner=[])
    process.kill()
    process.wait()
    job = int((tmp_path / "job.pid").read_text())
    begun = time.monotonic()
    while alive(job) and time.monotonic() < begun + 10:
        time.sleep(0.05)
    assert time.monotonic() - begun < 2 and not alive(job)


@pytest.mark.parametrize("name", [".A_radius6_T0_v0.1_s1.dump.k2x9q7.tmp",   # a record's dump (record.files)
                                  ".A_radius6.4242.partial.gif"])           # a movie (output_files.staged)
def test_staged_files_the_killed_jobs_held_open_are_removed_and_nothing_else(tmp_path, name):
    staged, log = tmp_path / name, tmp_path / "job.log"
    job = f'sleep 60 3> "{staged}" 2> "{log}" & echo $! > job.pid; wait'
    wrapper = started(["sh", "-c", job], tmp_path)
    for _ in range(100):       # the background job opens the file after its pid is written
        if staged.exists():
            break
        time.sleep(0.05)
    assert staged.exists()
    wrapper.send_signal(signal.SIGTERM)
    wrapper.wait(timeout=10)
    assert not staged.exists() and log.exists()


def test_the_command_gets_a_tmpdir_of_its_own_removed_when_it_ends(tmp_path):
    status, received = run(["sh", "-c", f'touch "$TMPDIR/left"; echo "$TMPDIR" > "{tmp_path}/tmpdir"; exit 3'])
    folder = Path((tmp_path / "tmpdir").read_text().strip())
    assert (status, received) == (3, []) and folder.name.startswith("diskimpact-run-") and not folder.exists()


def test_a_missing_command_gets_one_line_and_exit_127():
    missing = subprocess.run(WRAPPER + ["no-such-command-here"], capture_output=True, text=True)
    assert missing.returncode == 127 and missing.stderr.count("\n") == 1 and "no-such-command-here" in missing.stderr
