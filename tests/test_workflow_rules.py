"""The workflow's rules: every shell argument quoted, a clean plan of the paper profile, and the
cluster profile's resources for every rule (every file an impact writes declared:
tests/test_quick_profile.py)."""

import ast
import collections
import re

import pytest

from workflow_helpers import ROOT, dry_run_jobs, job_counts


# The placeholders a rule's shell may use unquoted, and why each is safe.
SAFE_UNQUOTED = {
    "PYTHON": "shlex.quote(sys.executable) in rules/common.smk",
    "DISKIMPACT": "{PYTHON} -m diskimpact.cli",
    "ANALYSIS": "{PYTHON} -m diskimpact.analysis",
    "params.velocities": "numbers the strict schema checked",
    "params.high": "numbers the strict schema checked",
    "params.low": "numbers the strict schema checked",
    "params.loads": "repr of numbers the strict schema checked",
    "params.flags": "diskimpact.sheet.press_flags: each word shlex.quote'd, values the strict schema checked",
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


def rule_names():
    """Every rule the Snakefile and rules/*.smk declare (what `snakemake --list-rules` lists); a
    rule made in a loop (`rule:` with `name: f"samples{suffix}"`) once, by its stem."""
    for path in [ROOT / "Snakefile", *sorted((ROOT / "rules").glob("*.smk"))]:
        text = path.read_text()
        yield from re.findall(r"^(?:local)?rule (\w+):", text, re.M)
        yield from re.findall(r'^\s+rule:\s+name:\s+f"(\w+)\{suffix\}"', text, re.M)


def rule_stem(name):
    """A job's rule by its stem: samples_s1_5 (one part of a sample group's seeds) is samples."""
    return re.sub(r"_s\d+_\d+$", "", name)


def test_every_shell_argument_is_quoted_or_known_safe():
    commands = list(shell_commands())
    assert len(commands) >= 20
    for name, command in commands:
        for field in re.findall(r"(?<!\{)\{([^{}]+)\}(?!\})", command):
            if field.endswith(":q"):
                continue
            assert field in SAFE_UNQUOTED, f"{name}: {{{field}}} in {command!r} is not quoted"


@pytest.mark.slow
def test_the_paper_profile_plans_every_impact_and_figure(workflow, tmp_path):
    # the quick profile's plan: tests/test_checkout.py (a fresh clone's), conftest.quick_results (run)
    counts = job_counts(workflow.snakemake("-n", "--config", "profile=paper", f"results={tmp_path}").stdout)
    assert counts["impact"] > 0 and "figure1" in counts
    # config.yaml: samples_per_job 5, so each group of 10 samples runs as two jobs
    assert counts["samples_s1_5"] == counts["samples_s6_10"] > 0 and "samples" not in counts


# The cluster path: the slurm profile plans every rule with a runtime and a memory (the deck
# under MPI: tests/test_deck_checks.py).

@pytest.mark.slow
def test_the_slurm_profile_plans_every_rule_with_a_runtime_and_a_memory(workflow, tmp_path):
    pytest.importorskip("snakemake_executor_plugin_slurm", reason="pip install -e .[slurm]")
    result = workflow.snakemake("--profile", str(workflow.folder / "profiles" / "slurm"), "-n", "--forceall", "all", "extended",
                                "calibrate", "verify", "--config", "profile=quick", f"results={tmp_path}")
    jobs = dry_run_jobs(result.stdout, "resources:")
    names = list(rule_names())
    assert len(names) == len(set(names)) >= 20
    assert {rule_stem(rule) for rule, _ in jobs} == set(names)
    missing = sorted({rule for rule, resources in jobs if not ("runtime=" in resources and "mem_mb=" in resources)})
    assert missing == []


def test_the_extended_target_plans_the_studies_beyond_the_paper_and_all_does_not(workflow, tmp_path):
    """`snakemake extended` (quick profile): figures 10 and 11 with their impacts and static laws;
    rule all plans none of them. (Planned with --forceall and counted from each job's `rule NAME:`
    line: a checkout whose deck is newer than its calibration plans only calibration points first.)"""
    def planned(*args):
        return collections.Counter(re.findall(r"^rule (\w+):$", workflow.snakemake("-n", *args).stdout, re.M))

    extended = planned("--forceall", "extended", "--config", f"results={tmp_path}")
    assert extended["figure10"] == extended["figure11"] == 1 and extended["smooth_static_run"] == 4
    assert extended["smooth_static_table"] == extended["random_network_table"] == 1
    everything = planned("--forceall", "--config", f"results={tmp_path / 'all'}")
    assert everything["figure1"] == 1
    assert not {"figure10", "figure11", "smooth_static_run", "random_network_table"} & set(everything)
