"""Run Snakemake so that a SIGTERM, SIGINT or SIGHUP ends it and every job within seconds, and
leaves no temporary file behind.

`make reproduce` runs Snakemake through it, because Snakemake 9.27 does not stop that way by
itself. A signal to make alone (`kill`, `timeout --foreground`) ends make and its shell, and
Snakemake goes on through the whole workflow, holding its lock. A SIGTERM to Snakemake lets the
running jobs finish first, and if it comes while Snakemake selects jobs it hangs for ever (its
handler waits for a lock that the interrupted main thread holds), still holding the lock. A
SIGINT (Ctrl-C) does not stop a model A job before its LAMMPS run ends (one call into C).

So Snakemake runs in a session of its own, where no signal to make's process group (a
terminal's Ctrl-C, `timeout`) reaches it, under a keeper, the session's leader. This process
stays in make's group and passes a stop signal, or make's end, on to the keeper; the keeper, on
that or once this process is gone (even by SIGKILL), sends SIGTERM to every job, never Snakemake:
the jobs end at once, and Snakemake, as after any failed job, removes their outputs, unlocks
its directory and exits, in about 2 s. What is left after GRACE_SECONDS gets SIGKILL (a lock
left then, diskimpact.stale_lock clears at the next start). A killed job cannot clean up after
itself, so the session gets a TMPDIR of its own, removed once every process of it is gone, and
the staged files (.NAME.XXXX.tmp beside an output) that the jobs held open are removed.
Linux only (/proc).

    python -m diskimpact.interruptible COMMAND [ARG...]   exit: COMMAND's status; after a stop
                                                           signal, this process ends by it
"""

import contextlib
import os
from pathlib import Path
import signal
import subprocess
import sys
import tempfile
import time

STOP_SIGNALS = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)
GRACE_SECONDS = 10    # Snakemake needs about 2 s to end its jobs, clean their outputs and unlock
RESEND_SECONDS = 1    # a job Snakemake started just as the signal came gets its own SIGTERM
POLL_SECONDS = 0.1
KEEPER = "--keeper"   # how this module starts itself as the keeper: an internal flag


def run(command):
    """Run `command` (a list) in a session of its own under a keeper (`keep`), passing on to it
    any stop signal, and the end of this process's parent (make); (its exit status, the stop
    signals this process received), once it ended."""
    parent, received, passed_on = os.getppid(), [], False
    with _catching(received):
        keeper = subprocess.Popen([sys.executable, "-m", __spec__.name, KEEPER, *command], start_new_session=True)
        while keeper.poll() is None:
            if (received or os.getppid() != parent) and not passed_on:   # a signal, or make is gone
                keeper.send_signal(signal.SIGTERM)
                passed_on = True
            time.sleep(POLL_SECONDS)
    return keeper.returncode, received


def keep(command, grace=GRACE_SECONDS):
    """Run `command` as this process's child, with this process the leader of its own session
    and the command's TMPDIR a folder of its own; its exit status (128 + N for signal N). On a
    stop signal, or once this process's parent is gone, the jobs are stopped (`_wait`)."""
    if os.getsid(0) != os.getpid():
        os.setsid()
    parent, received = os.getppid(), []
    with _catching(received), tempfile.TemporaryDirectory(prefix="diskimpact-run-") as scratch:
        child = subprocess.Popen(command, env=os.environ | {"TMPDIR": scratch})
        staged = _wait(child.pid, lambda: received or os.getppid() != parent, grace)
        _send(session() - {os.getpid()}, signal.SIGKILL)   # what outlived the command, before its TMPDIR goes
        status = child.wait()
    for path in staged:
        path.unlink(missing_ok=True)
    return 128 - status if status < 0 else status


def _wait(command, stopping, grace):
    """Until process `command` has ended (not reaped: its id stays its own). Once stopping(),
    the other processes of the session (the jobs) get SIGTERM every RESEND_SECONDS, and all
    SIGKILL after `grace` seconds. The command gets no SIGTERM: Snakemake 9.27's handler takes a
    lock that its main thread may hold (while it selects jobs) and then waits for ever; a failed
    job ends it cleanly. Returns the staged files that the signalled processes held open."""
    deadline = sent = None
    staged = set()
    while os.waitid(os.P_PID, command, os.WEXITED | os.WNOWAIT | os.WNOHANG) is None:
        time.sleep(POLL_SECONDS)
        now = time.monotonic()
        if stopping() and (sent is None or now >= sent + RESEND_SECONDS):
            deadline = deadline or now + grace
            jobs = session() - {os.getpid(), command}
            staged |= staged_files(jobs)
            if now < deadline:
                _send(jobs, signal.SIGTERM)
            else:
                _send(jobs | {command}, signal.SIGKILL)
            sent = now
    return staged


def session():
    """The ids of the processes in this process's session (from /proc: Linux)."""
    own, members = os.getsid(0), set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue          # it ended while we looked
            if int(fields[3]) == own:   # state, parent, process group, session
                members.add(int(entry.name))
    return members


def staged_files(pids):
    """The files that processes `pids` hold open under a staged name, .NAME.XXXX.tmp (a record's
    files: diskimpact.record.files) or .NAME.PID.partial.EXT (a table, figure or movie:
    diskimpact.output_files.staged), which only their renaming ends."""
    staged = set()
    for pid in pids:
        try:
            targets = [Path(os.readlink(fd)) for fd in Path(f"/proc/{pid}/fd").iterdir()]
        except OSError:
            continue              # it ended, or is not ours to look at
        staged.update(path for path in targets if _is_staged(path.name))
    return staged


def _is_staged(name):
    return name.startswith(".") and (name.endswith(".tmp") or ".partial." in name)


def _send(pids, sig):
    for pid in pids:
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass                  # it ended meanwhile


@contextlib.contextmanager
def _catching(received):
    """The stop signals, while in the block, only noted in `received`."""
    previous = {sig: signal.signal(sig, lambda signum, frame: received.append(signum)) for sig in STOP_SIGNALS}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def main(argv=None):
    args = sys.argv[1:] if argv is None else argv
    if args[:1] == [KEEPER]:
        try:
            return keep(args[1:])
        except OSError as error:
            print(f"diskimpact.interruptible: cannot run {args[1]}: {error.strerror}", file=sys.stderr)
            return 127
    if not args:
        print("usage: python -m diskimpact.interruptible COMMAND [ARG...]", file=sys.stderr)
        return 2
    status, received = run(args)
    if received:          # end as the signal would have ended us, so that make and the shell say so
        signal.signal(received[0], signal.SIG_DFL)
        os.kill(os.getpid(), received[0])
    return status


if __name__ == "__main__":
    sys.exit(main())
