"""Whether a workflow directory's Snakemake lock is stale: left by a run that was killed.

Snakemake locks its working directory while it runs (.snakemake/locks/) and unlocks it when
it ends; a run killed with SIGKILL, or a machine that went down, leaves the lock, and every
later run stops with "Directory cannot be locked" until `snakemake --unlock`. Unlocking while
another run is going would let two runs write the same files, so `make reproduce` unlocks
only when no Snakemake process on this machine works in the directory (its working directory,
or its --directory, is this one). It cannot see a run on another machine of a shared file
system, nor other users' processes: there, unlock by hand once you know no run is going.

    python -m diskimpact.stale_lock [DIR]   exit 0: DIR is locked and no run holds it; 1: not
                                            locked, or a run is going (or /proc cannot tell)
"""

import os
from pathlib import Path
import sys


def locked(directory):
    locks = Path(directory, ".snakemake", "locks")
    return locks.is_dir() and any(locks.iterdir())


def _is_snakemake(argv):
    names = [Path(arg).name for arg in argv[:3]]
    return "snakemake" in names or any(argv[i:i + 2] == ["-m", "snakemake"] for i in range(len(argv) - 1))


def _working_directory(pid, argv):
    """The directory a Snakemake process works in: its --directory (-d), else its own."""
    cwd = Path(os.readlink(f"/proc/{pid}/cwd"))
    for flag in ("--directory", "-d"):
        if flag in argv[:-1]:
            return (cwd / argv[argv.index(flag) + 1]).resolve()
        given = [arg for arg in argv if arg.startswith(flag + "=")]
        if given:
            return (cwd / given[-1].split("=", 1)[1]).resolve()
    return cwd.resolve()


def runs_in(directory):
    """Process ids of the Snakemake runs working in `directory`; None when /proc cannot tell."""
    proc = Path("/proc")
    if not proc.is_dir():
        return None
    target = Path(directory).resolve()
    found = []
    for entry in proc.iterdir():
        if not entry.name.isdigit() or int(entry.name) == os.getpid():
            continue
        try:
            argv = (entry / "cmdline").read_bytes().decode(errors="replace").split("\0")[:-1]
            if argv and _is_snakemake(argv) and _working_directory(entry.name, argv) == target:
                found.append(int(entry.name))
        except FileNotFoundError:
            continue          # it ended while we looked
        except PermissionError:
            return None       # another user's process: cannot tell
    return found


def is_stale(directory="."):
    """True if `directory` is locked and no Snakemake run on this machine works in it."""
    return locked(directory) and runs_in(directory) == []


def main(argv=None):
    args = sys.argv[1:] if argv is None else argv
    directory = args[0] if args else "."
    if is_stale(directory):
        print(f"{Path(directory).resolve()}: a killed run left its lock and no Snakemake run works here; unlocking")
        return 0
    return 1


if __name__ == "__main__":
    sys.exit(main())
