"""Faults of the workflow (issue 11): a hostile or broken config stops before anything runs,
with its key named; every shell argument is quoted; a broken record is rebuilt, not read; a
fresh clone reruns nothing it has and changes no committed file; `make reproduce` picks up a
killed run."""

import ast
import os
from pathlib import Path
import re
import shutil
import signal
import subprocess
import sys
import time

import pytest
import yaml

from config_checks import ROOT, SCHEMA, check_like_the_workflow, set_key
from diskimpact import workflow_config
from diskimpact.checkout import settle
from diskimpact.invalid_records import MARKS, mark_path
from diskimpact.record import load_record
from diskimpact.scene import MIN_VELOCITY, SceneError
from diskimpact.stale_lock import is_stale, locked, runs_in
from diskimpact.workflow_config import ConfigError

SNAKEMAKE = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(ROOT)]


def snakemake(*args):
    return subprocess.run([*SNAKEMAKE, *args], capture_output=True, text=True, cwd=ROOT)


@pytest.fixture(scope="module")
def config():
    return yaml.safe_load((ROOT / "config.yaml").read_text())


QUICK = ("profiles", "quick")
# Values that passed the schema and failed later (a TypeError, a missing input, a job that
# could never run), each with the key the message must name.
LATE_FAILURES = [
    (QUICK + ("cor_vs_velocity", "velocities", 0), float("nan"), r"cor_vs_velocity\.velocities\[0\]"),
    (QUICK + ("temperature_sweep", "temperatures", 1), float("inf"), r"temperatures\[1\]"),
    (QUICK + ("cor_vs_velocity", "tolerance"), float("nan"), r"cor_vs_velocity\.tolerance"),
    (QUICK + ("static_contact", "models", 0, "radius"), [10.0], r"models\[0\]\.radius\[0\].*integer"),
    (QUICK + ("temperature_sweep", "samples"), 3.0, r"temperature_sweep\.samples.*integer"),
    (QUICK + ("cor_vs_velocity", "velocities"), [MIN_VELOCITY / 10, 0.1], r"velocities\[0\]"),
    (QUICK + ("temperature_sweep", "low_velocities"), [MIN_VELOCITY / 10], r"low_velocities\[0\]"),
    (QUICK + ("temperature_sweep", "deformed_example", "seed"), 2**31, r"deformed_example\.seed"),
    (QUICK + ("cor_vs_velocity", "models", 0, "seed"), 2**31, r"models\[0\]\.seed"),
    (QUICK + ("cor_vs_velocity", "models", 0, "dt"), 1e6, r"models\[0\]\.dt"),
    (QUICK + ("temperature_sweep", "models", 0, "thermal", "dt"), 1e6, r"thermal\.dt"),
    (QUICK + ("static_contact", "loads"), [1e-4, float("nan"), 3], r"loads\[1\]"),
    (QUICK + ("static_contact", "loads"), [1e-4, 1e-2, 3.0], r"loads\[2\].*integer"),
    (("verification", "parts"), 2.0, r"verification\.parts.*integer"),
    (("calibration", "bases", 0, "thermal", "samples"), 3.0, r"bases\[0\]\.thermal\.samples"),
    (("results",), "", r"results: is empty"),
    (QUICK + ("results",), " ", r"profiles\.quick\.results.*white space"),
    (QUICK + ("cor_vs_velocity", "velocities"), [0.1, 0.10000000000000003], "share the path"),
    (QUICK + ("cor_vs_velocity", "models", 0, "radius"), 6.0, r"radius \(model A\) must be an integer"),
]


@pytest.mark.parametrize("path, value, message", LATE_FAILURES, ids=lambda x: None)
def test_a_value_that_failed_late_is_refused_naming_its_key(config, path, value, message):
    with pytest.raises((ConfigError, SceneError), match=message):
        check_like_the_workflow(set_key(config, path, value))


def test_the_quick_and_paper_profiles_pass(config):
    check_like_the_workflow(config)
    check_like_the_workflow(set_key(config, ("profile",), "paper"))


def test_the_schema_velocity_floor_is_the_scenes():
    assert SCHEMA["$defs"]["velocity"]["minimum"] == MIN_VELOCITY


@pytest.mark.parametrize("path, value, key", [
    (QUICK + ("temperature_sweep", "samples"), 3.0, "temperature_sweep.samples"),   # was a TypeError
    (QUICK + ("static_contact", "models", 0, "radius"), [10.0], "radius[0]"),       # was a MissingInputException
    (QUICK + ("temperature_sweep", "models", 0, "thermal", "dt"), 1e6, "thermal.dt"),  # was a clean dry run
])
def test_snakemake_stops_on_a_bad_value_before_anything_runs(config, tmp_path, path, value, key):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(set_key(config, path, value)))
    result = snakemake("-n", "--configfile", str(bad), "--config", f"results={tmp_path / 'out'}")
    output = result.stdout + result.stderr
    assert result.returncode != 0
    assert "ConfigError" in output and key in output
    assert not (tmp_path / "out").exists()


HOSTILE_RESULTS = ["out;touch hacked;z", "out$(touch hacked)", "out`touch hacked`", "out'x", 'out"x', "a{b}c",
                   "out\nx", "out\0x", "out|tee hacked", "out&&touch hacked", "-rf", "~/out", " out", "out ", "", "/"]


@pytest.mark.parametrize("value", HOSTILE_RESULTS, ids=repr)
def test_a_results_folder_a_shell_or_snakemake_could_misread_is_refused(config, value):
    with pytest.raises(ConfigError, match="^config: results: "):
        check_like_the_workflow(set_key(config, ("results",), value))


@pytest.mark.parametrize("value", ["out folder", "résultats/run 1", "./-x", "a+b=c,d:e@f%g#h~i", "/tmp/x.y_z-1"])
def test_a_plain_results_folder_is_taken_as_it_is(config, value):
    assert workflow_config.results_folder(set_key(config, ("results",), value), "quick") == value


@pytest.mark.parametrize("value", ["{tmp}/out;touch hacked;z", "{tmp}/a{{b}}c", "-{tmp}"])
def test_snakemake_refuses_a_hostile_results_folder_before_anything_runs(tmp_path, value):
    results = value.format(tmp=tmp_path)
    target = f"{results}/tables/theory_contact_time.csv"   # the cheapest job
    result = snakemake("-j1", "--config", f"results={results}", "--", target)
    output = result.stdout + result.stderr
    assert result.returncode != 0
    assert "ConfigError" in output and "config: results:" in output
    assert not (ROOT / "hacked").exists() and list(tmp_path.iterdir()) == []


# The placeholders a rule's shell may use unquoted, and why each is safe.
SAFE_UNQUOTED = {
    "PYTHON": "shlex.quote(sys.executable) in rules/common.smk",
    "DISKIMPACT": "{PYTHON} -m diskimpact.cli",
    "ANALYSIS": "{PYTHON} -m diskimpact.analysis",
    "params.velocities": "numbers the strict schema checked",
    "params.high": "numbers the strict schema checked",
    "params.low": "numbers the strict schema checked",
    "params.loads": "repr of numbers the strict schema checked",
    "params.fraction": "a number the strict schema checked",
    "params.seed": "an integer the strict schema checked",
    "params.parts": "an integer the strict schema checked",
    "wildcards.model": "constrained to the models that press (the registry)",
    "wildcards.radius": "constrained to digits",
    "wildcards.part": "constrained to digits",
}


def shell_commands():
    """(rule file, command) of every shell: in rules/*.smk, its string pieces joined."""
    for path in sorted((ROOT / "rules").glob("*.smk")):
        lines = path.read_text().splitlines()
        for number, line in enumerate(lines):
            if line.strip() == "shell:":
                pieces = []
                for following in lines[number + 1:]:
                    if not re.match(r'\s+[rf]?"', following):
                        break
                    pieces.append(ast.literal_eval(following.strip()))
                assert pieces, f"{path.name}:{number + 1}: a shell: that is not a plain string"
                yield path.name, "".join(pieces)


def test_every_shell_argument_is_quoted_or_known_safe():
    commands = list(shell_commands())
    assert len(commands) >= 20
    for name, command in commands:
        for field in re.findall(r"(?<!\{)\{([^{}]+)\}(?!\})", command):
            if field.endswith(":q"):
                continue
            assert field in SAFE_UNQUOTED, f"{name}: {{{field}}} in {command!r} is not quoted"


@pytest.fixture(scope="module")
def contact_times(tmp_path_factory):
    """The quick profile's contact-time table (nine small model A runs) in a folder of its own."""
    out = tmp_path_factory.mktemp("contact times")
    target = f"{out}/tables/contact_time.csv"
    result = snakemake("-j2", "--config", "profile=quick", f"results={out}", "--", target)
    assert result.returncode == 0, result.stdout + result.stderr
    return out, target


def test_an_unreadable_record_is_rebuilt_once_and_then_stands(contact_times):
    out, target = contact_times
    record = sorted((out / "runs" / "contact_time").glob("*.json"))[0]
    table = Path(target)
    before = table.stat().st_mtime_ns
    record.write_text("{not json")
    os.utime(record, ns=(0, 0))   # older than everything: only the broken content can make it rerun
    result = snakemake("-j2", "--config", "profile=quick", f"results={out}", "--", target)
    assert result.returncode == 0, result.stdout + result.stderr
    assert load_record(record).cor > 0
    assert table.stat().st_mtime_ns > before
    assert mark_path(record, ROOT / MARKS).exists()   # it stays an input of the job, older than the record
    again = snakemake("-n", "--config", "profile=quick", f"results={out}", "--", target)
    assert "Nothing to be done" in again.stdout + again.stderr


def test_a_deleted_calibration_point_is_made_again_with_the_table(config, tmp_path):
    calibration = tmp_path / "calibration"
    shutil.copytree(ROOT / "results" / "calibration", calibration)
    moved = set_key(config, ("calibration", "table"), str(calibration / "calibration.csv"))
    (tmp_path / "moved.yaml").write_text(yaml.safe_dump(moved))
    args = ("-n", "--configfile", str(tmp_path / "moved.yaml"), "--config", f"results={tmp_path / 'out'}", "--", "calibrate")
    before = snakemake(*args)
    assert "Nothing to be done" in before.stdout + before.stderr
    sorted((calibration / "points").glob("*.json"))[0].unlink()
    counts = {rule for rule, _ in dry_run_jobs(snakemake(*args).stdout, "reason:")}
    assert {"calibration_point", "calibration_table", "calibration_figures"} <= counts


# A fresh clone: checkout order must not make committed outputs look stale (diskimpact.checkout).

def git(*args, cwd):
    return subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, check=True).stdout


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
    run = [sys.executable, "-m", "snakemake"]
    paper = subprocess.run([*run, "-n", "--config", "profile=paper"], cwd=clone, capture_output=True, text=True)
    assert paper.returncode == 0, paper.stdout + paper.stderr
    jobs = dry_run_jobs(paper.stdout, "reason:")
    stale = [job for job in jobs if "Updated input files" in job[1]]
    assert stale == [], stale
    # what does run, runs because something the commit lacks is missing (or reads it)
    assert all("Missing output files" in reason or "Input files updated by another job" in reason
               for rule, reason in jobs), jobs
    assert not {"impact", "samples", "calibration_point"} & {rule for rule, _ in jobs}, jobs
    quick = subprocess.run([*run, "-j2", "--config", "profile=quick"], cwd=clone, capture_output=True, text=True)
    assert quick.returncode == 0, quick.stdout[-3000:] + quick.stderr[-3000:]
    assert (clone / "results" / "quick" / "figures" / "fig7_a_vs_b.png").stat().st_size > 1000
    changed = [line for line in git("status", "--porcelain", "--untracked-files=all", cwd=clone).splitlines()
               if not line.startswith("?? results/quick/")]
    assert changed == [], changed


# After a kill: `make reproduce` clears a stale lock (diskimpact.stale_lock) and reruns what was cut off.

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


def test_make_reproduce_resumes_a_killed_run(tmp_path):
    out = tmp_path / "killed"
    target = f"{out}/tables/contact_time.csv"
    bin_folder = Path(sys.executable).parent
    # what `make reproduce` runs, killed (with its jobs) once the first record is written
    command = [str(bin_folder / "snakemake"), "--profile", "profiles/local", "-j2", target,
               "--config", "profile=quick", f"results={out}"]
    run = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           start_new_session=True)
    deadline = time.monotonic() + 300
    while run.poll() is None and time.monotonic() < deadline and not list(out.glob("runs/*/*.json")):
        time.sleep(0.1)
    os.killpg(run.pid, signal.SIGKILL)
    run.wait()
    assert locked(ROOT) and not Path(target).exists()
    resumed = subprocess.run(["make", "-C", str(ROOT), "-o", "env", f"BIN={bin_folder}", "reproduce", "PROFILE=quick",
                              f"RESULTS={out}", f"TARGETS={target}"], capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stdout[-3000:] + resumed.stderr[-3000:]
    records = sorted((out / "runs" / "contact_time").glob("*.json"))
    assert len(records) == 9 and all(load_record(record).cor > 0 for record in records)
    with open(target) as table:
        assert len(table.readlines()) == 1 + len(records)
    again = snakemake("-n", "--config", "profile=quick", f"results={out}", "--", target)
    assert "Nothing to be done" in again.stdout + again.stderr


# The cluster path: the slurm profile plans every rule with a runtime and a memory, and the
# deck runs under MPI unchanged.

def test_the_slurm_profile_plans_every_rule_with_a_runtime_and_a_memory(tmp_path):
    pytest.importorskip("snakemake_executor_plugin_slurm", reason="pip install -e .[slurm]")
    result = snakemake("--profile", str(ROOT / "profiles" / "slurm"), "-n", "--forceall", "all", "calibrate", "verify",
                       "--config", "profile=quick", f"results={tmp_path}")
    output = result.stdout + result.stderr
    assert result.returncode == 0, output[-3000:]
    jobs = dry_run_jobs(result.stdout, "resources:")
    rules = snakemake("--list-rules").stdout.split()
    assert {rule for rule, _ in jobs} == set(rules)
    missing = sorted({rule for rule, resources in jobs if not ("runtime=" in resources and "mem_mb=" in resources)})
    assert missing == []


@pytest.mark.parametrize("temperature", ["0", "0.01"])
def test_the_deck_under_mpi_gives_the_serial_cor(tmp_path, temperature):
    from diskimpact.model_a.lammps_model import DECK

    bin_folder = Path(sys.executable).parent
    subprocess.run([str(bin_folder / "diskimpact"), "prepare", "--radius", "6", "--dir", str(tmp_path)],
                   check=True, capture_output=True)
    deck = [str(bin_folder / "lmp"), "-in", str(DECK), "-log", "none", "-var", "datafile", str(tmp_path / "disk_R6.data"),
            "-var", "tablefile", str(tmp_path / "wall.table"), "-var", "dt", "0.0064", "-var", "v", "0.1",
            "-var", "T", temperature, "-var", "seed", "7"]
    results = {}
    for name, command in (("serial", deck), ("mpi", [str(bin_folder / "mpirun"), "-np", "2", *deck])):
        folder = tmp_path / name
        folder.mkdir()
        output = subprocess.run(command, cwd=folder, capture_output=True, text=True, check=True, timeout=300).stdout
        line = next(line for line in output.splitlines() if line.startswith("DISKIMPACT cor"))
        words = line.split()
        results[name] = (float(words[2]), int(words[words.index("steps") + 1]))
        if name == "mpi":
            assert "2 by 1 by 1 MPI processor grid" in output
    assert results["mpi"][1] == results["serial"][1]
    assert results["mpi"][0] == pytest.approx(results["serial"][0], abs=1e-8)
