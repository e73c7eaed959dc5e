"""The workflow's config checks: a hostile or broken config stops before anything runs, with its
key named, in process (as the Snakefile checks it) and under Snakemake."""

import pytest
import yaml

from config_checks import ROOT, SCHEMA, check_like_the_workflow, set_key
from diskimpact import workflow_config
from diskimpact.scene import MIN_VELOCITY, SceneError
from diskimpact.workflow_config import ConfigError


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
    (QUICK + ("static_contact", "loads"), [1e-2, 1e-4, 3], r"static_contact\.loads: the first load 0\.01 is above the last"),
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
@pytest.mark.slow
def test_snakemake_stops_on_a_bad_value_before_anything_runs(workflow, config, tmp_path, path, value, key):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(set_key(config, path, value)))
    result = workflow.snakemake("-n", "--configfile", str(bad), "--config", f"results={tmp_path / 'out'}",
                                check=False)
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


@pytest.mark.slow
@pytest.mark.parametrize("value", ["{tmp}/out;touch hacked;z", "{tmp}/a{{b}}c", "-{tmp}"])
def test_snakemake_refuses_a_hostile_results_folder_before_anything_runs(workflow, tmp_path, value):
    results = value.format(tmp=tmp_path)
    target = f"{results}/tables/theory_contact_time.csv"   # the cheapest job
    result = workflow.snakemake("-j1", "--config", f"results={results}", "--", target, check=False)
    output = result.stdout + result.stderr
    assert result.returncode != 0
    assert "ConfigError" in output and "config: results:" in output
    assert not (workflow.folder / "hacked").exists() and list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_an_entry_with_another_models_knob_is_refused_before_anything_runs(workflow, config, tmp_path):
    entries = config["profiles"]["quick"]["cor_vs_velocity"]["models"] + [{"model": "B", "radius": 5}]
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(set_key(config, QUICK + ("cor_vs_velocity", "models"), entries)))
    result = workflow.snakemake("-n", "--configfile", str(bad), "--config", f"results={tmp_path}", check=False)
    assert result.returncode != 0
    assert "model B has no setting 'radius'" in result.stdout + result.stderr


@pytest.mark.slow
def test_snakemake_refuses_a_value_the_schema_rejects(workflow, config, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(set_key(config, QUICK + ("cor_vs_velocity", "velocities"), [-0.1])))
    result = workflow.snakemake("-n", "--configfile", str(bad), "--config", f"results={tmp_path}", check=False)
    assert result.returncode != 0
    assert "velocities" in result.stdout + result.stderr
