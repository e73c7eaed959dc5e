"""What the workflow tests share (a helper module, not a test file): a copy of the workflow to
run Snakemake in, and the parsers of a dry run's output.

Snakemake writes into its working directory (.snakemake/: metadata, locks, logs and the marks
of diskimpact.invalid_records), and `make reproduce` into the folder it runs in, so a test runs
them in a copy of the workflow under pytest's tmp, never in the checkout."""

from pathlib import Path
import re
import shutil
import subprocess
import sys

ROOT = Path(__file__).resolve().parents[1]
# What the workflow reads, relative to the folder it runs in (the Makefile: `make reproduce`)
WORKFLOW_FILES = ("Snakefile", "config.yaml", "Makefile", "rules", "schemas", "profiles", "report",
                  "lammps_inputs", "results/calibration")


class Workflow:
    """The workflow in `folder`: Snakemake runs there, with that folder as its working directory."""

    def __init__(self, folder):
        self.folder = Path(folder)

    def snakemake(self, *args, check=True):
        """The finished `snakemake ARGS` (a CompletedProcess); with `check`, a failure fails the test."""
        command = [sys.executable, "-m", "snakemake", "--snakefile", str(self.folder / "Snakefile"),
                   "--directory", str(self.folder), *args]
        result = subprocess.run(command, capture_output=True, text=True, cwd=self.folder)
        if check and result.returncode != 0:
            raise AssertionError(f"snakemake {' '.join(args)} failed:\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}")
        return result


def copy_workflow(folder):
    """A Workflow in `folder`: the checkout's WORKFLOW_FILES copied there, file times kept (a
    committed output stays as old, against its inputs, as in the checkout)."""
    folder = Path(folder)
    for name in WORKFLOW_FILES:
        source, target = ROOT / name, folder / name
        target.parent.mkdir(parents=True, exist_ok=True)
        if source.is_dir():
            shutil.copytree(source, target, ignore=shutil.ignore_patterns("logs", "__pycache__"))
        else:
            shutil.copy2(source, target)
    return Workflow(folder)


def job_counts(dry_run_output):
    """{rule: count} from the 'Job stats' table of a dry run."""
    table = dry_run_output.split("Job stats:")[-1]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M)
            if m.group(1) != "total"}


def dry_run_jobs(dry_run_output, field):
    """[(rule, its `field` line)] of every job a dry run lists (field: "reason:", "resources:")."""
    jobs = []
    for line in dry_run_output.splitlines():
        rule = re.match(r"(?:local)?rule (\w+):$", line)
        if rule:
            jobs.append([rule.group(1), ""])
        elif jobs and line.strip().startswith(field):
            jobs[-1][1] = line.strip()
    return [tuple(job) for job in jobs]


def nothing_to_do(result):
    """Whether a (dry) run found every output up to date."""
    return "Nothing to be done" in result.stdout + result.stderr
