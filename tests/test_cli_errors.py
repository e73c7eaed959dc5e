"""The command line's errors and the model runs' failures: file names with spaces, outputs that
cannot be written, runs that would never finish, extreme values, leftovers of a failed run,
progress lines and one-line LAMMPS errors (the deck's own checks: tests/test_deck_checks.py)."""

import collections
import json
import math
import os
import subprocess
import sys
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
import pytest
import yaml

from diskimpact import models
from diskimpact.cli import main
from diskimpact.model_a.lammps_model import DECK
from diskimpact.scene import SHARED_FIELDS, Scene, SceneError
from run_stubs import WouldRun

CLI = Path(sys.prefix) / "bin" / "diskimpact"
ROOT = DECK.parents[1]
FAST_A = ["--model", "A", "--radius", "5", "--dt", "0.0064", "--velocity", "0.1"]  # a run well under 1 s


def _one_error_line(captured, prefix="diskimpact: error:"):
    """The one line on stderr (captured: capsys' or a CompletedProcess), starting with prefix."""
    err = captured.stderr if isinstance(captured, subprocess.CompletedProcess) else captured.err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(prefix), err
    return lines[0]


# ---- a space in a file name ------------------------------------------------------------------

def test_model_a_runs_with_a_space_in_out_and_in_tmpdir(tmp_path):
    scratch = tmp_path / "tmp dir"
    scratch.mkdir()
    run = subprocess.run([str(CLI), "impact", *FAST_A, "--out", "my runs/a.json"], cwd=tmp_path,
                         env=os.environ | {"TMPDIR": str(scratch)}, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["my runs", "tmp dir"]  # no stray `my`
    assert sorted(p.name for p in (tmp_path / "my runs").iterdir()) == ["a.final.data", "a.json", "a.npz"]
    assert list(scratch.iterdir()) == []
    assert 0 < json.loads(run.stdout)["cor"] < 1


def test_prepare_prints_a_deck_command_that_quotes_a_spaced_folder(tmp_path, capsys):
    assert main(["prepare", "--radius", "5", "--dir", str(tmp_path / "my disk")]) == 0
    assert f"""-var datafile '"{tmp_path / 'my disk' / 'disk_R5.data'}"'""" in capsys.readouterr().out


# ---- an output that cannot be written is refused before the run -----------------------------

@pytest.fixture
def no_runs(monkeypatch):
    """Fail the test if the command line starts a run."""
    def refuse(*args, **kwargs):
        raise AssertionError("a run started although its input or output was refused")

    monkeypatch.setattr("diskimpact.cli.run_impact", refuse)


def _unwritable_outputs(tmp_path):
    """{case: (--out, the path the message names, what it says)}"""
    (tmp_path / "a file").write_text("not a folder")
    (tmp_path / "taken.json").mkdir()
    (tmp_path / "series.npz").mkdir()
    under_file = str(tmp_path / "a file" / "a.json")
    deep = str(tmp_path / "a file" / "x" / "y" / "a.json")
    return {
        "under /proc": ("/proc/diskimpact-test/a.json", "/proc/diskimpact-test/a", "cannot write in /proc"),
        "in read-only /sys": ("/sys/diskimpact-test.json", "/sys/diskimpact-test", "cannot write in /sys"),
        "under a file": (under_file, under_file[:-5], "is a file, not a folder"),
        "deep under a file": (deep, deep[:-5], "is a file, not a folder"),
        "a folder as the record": (str(tmp_path / "taken.json"), str(tmp_path / "taken.json"),
                                   "a folder is in the way"),
        "a folder as its series": (str(tmp_path / "series.json"), str(tmp_path / "series.npz"),
                                   "a folder is in the way"),
    }


@pytest.mark.parametrize("case", ["under /proc", "in read-only /sys", "under a file", "deep under a file",
                                  "a folder as the record", "a folder as its series"])
def test_an_output_that_cannot_be_written_exits_2_before_the_run(case, tmp_path, no_runs, capsys):
    out, named, message = _unwritable_outputs(tmp_path)[case]
    before = sorted(p.name for p in tmp_path.iterdir())
    assert main(["impact", "--model", "B", "--modes", "10", "--velocity", "0.1", "--out", out]) == 2
    line = _one_error_line(capsys.readouterr())
    assert message in line and named in line
    assert sorted(p.name for p in tmp_path.iterdir()) == before


@pytest.mark.parametrize("case", ["under /proc", "in read-only /sys", "under a file", "deep under a file"])
def test_a_sweep_whose_outputs_cannot_be_written_exits_2_before_any_run(case, tmp_path, no_runs, capsys):
    out, named, message = _unwritable_outputs(tmp_path)[case]
    before = sorted(p.name for p in tmp_path.iterdir())
    assert main(["sweep", "--model", "B", "--modes", "10", "--velocity", "0.1", "--seeds", "1-2",
                 "--out", out[:-len(".json")] + "_s{seed}.json"]) == 2
    line = _one_error_line(capsys.readouterr())
    assert message in line and f"{named}_s1.json" in line
    assert sorted(p.name for p in tmp_path.iterdir()) == before


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes in a read-only folder")
def test_a_read_only_folder_is_refused_before_the_run(tmp_path, no_runs, capsys):
    folder = tmp_path / "read only"
    folder.mkdir()
    folder.chmod(0o555)
    try:
        assert main(["impact", "--model", "B", "--modes", "10", "--velocity", "0.1",
                     "--out", str(folder / "a.json")]) == 2
        assert "cannot write in" in _one_error_line(capsys.readouterr())
    finally:
        folder.chmod(0o755)


@pytest.mark.parametrize("folder", ["/proc/diskimpact-test", "/sys/diskimpact-test", "a file/disk"])
def test_prepare_refuses_a_folder_it_cannot_write_and_creates_nothing(folder, tmp_path, capsys):
    (tmp_path / "a file").write_text("not a folder")
    folder = folder if folder.startswith("/") else str(tmp_path / folder)
    assert main(["prepare", "--radius", "5", "--dir", folder]) == 2
    assert folder in _one_error_line(capsys.readouterr())
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a file"]


# ---- a scene that cannot end within its step budget -------------------------------------------

NEVER_ENDING = {
    "model A at the smallest velocity": ["--model", "A", "--velocity", "1e-6"],
    "model A at dt 1e-300": ["--model", "A", "--velocity", "0.1", "--dt", "1e-300"],
    "model B at dt 1e-300": ["--model", "B", "--velocity", "0.1", "--dt", "1e-300"],
    "model L at dt 1e-300": ["--model", "L", "--velocity", "0.1", "--dt", "1e-300"],
    "model B, slow, at a fine step": ["--model", "B", "--velocity", "1e-5", "--dt", "1e-5"],
    "model L, a large disk, slow": ["--model", "L", "--radius", "400", "--velocity", "2e-6"],
}


@pytest.mark.parametrize("args", NEVER_ENDING.values(), ids=NEVER_ENDING.keys())
@pytest.mark.parametrize("command", ["impact", "sweep"])
def test_a_scene_beyond_its_step_budget_exits_2_saying_estimate_and_budget(args, command, tmp_path, no_runs,
                                                                            capsys):
    out = ["--out", str(tmp_path / "r.json")] if command == "impact" else [
        "--seeds", "1-3", "--out", str(tmp_path / "r{seed}.json")]
    assert main([command, *args, *out]) == 2
    line = _one_error_line(capsys.readouterr())
    assert "steps, more than its budget max_steps = 20000000" in line and "would take about" in line
    assert list(tmp_path.iterdir()) == []


def test_model_b_wall_decay_outside_its_limits_exits_2(tmp_path, no_runs, capsys):
    for decay in ("1e-300", "1", "1e300"):
        assert main(["impact", "--model", "B", "--velocity", "0.1", "--wall-decay", decay]) == 2
        assert "wall_decay (model B) must be in [10, 100000] / R" in _one_error_line(capsys.readouterr())


@pytest.mark.parametrize("scene", [
    dict(model="A", impact_velocity=0.1, radius=5, dt=0.0064),
    dict(model="A", impact_velocity=0.01, radius=5, dt=0.0064),
    dict(model="B", impact_velocity=0.1, modes=10),
    dict(model="B", impact_velocity=0.01, modes=10),
    dict(model="L", impact_velocity=0.05, radius=5, dt=0.0064),
    dict(model="A", impact_velocity=0.02, radius=5, dt=0.0064, temperature=0.03, seed=2),   # its approach through the thermal room
])
def test_the_step_estimate_stays_below_the_steps_a_run_takes(scene):
    from diskimpact.runner import run_impact

    scene = Scene(**scene)
    steps = run_impact(scene).steps
    assert 0.3 * steps < scene.spec.step_estimate(scene) < steps


def test_every_workflow_scene_is_within_its_step_budget():
    import yaml

    from diskimpact.scene import check_step_budget
    from diskimpact.sheet import build_sheet

    profiles = yaml.safe_load((ROOT / "config.yaml").read_text())["profiles"]
    for profile in profiles.values():
        for row in build_sheet(profile).rows:
            for seed in row.seeds or (None,):
                check_step_budget(row.scene(seed))


# ---- extreme values --------------------------------------------------------------------------

EXTREMES = {
    "B wall decay 1e300": ["impact", "--model", "B", "--velocity", "0.1", "--wall-decay", "1e300"],
    "B at 0.999 c": ["impact", "--model", "B", "--velocity", "0.999"],
    "B just above its Hertz limit": ["impact", "--model", "B", "--velocity", "0.32"],
    "A wall decay 1e300": ["impact", "--model", "A", "--velocity", "0.1", "--wall-decay", "1e300"],
    "temperature 1e300": ["impact", "--model", "A", "--velocity", "0.1", "--temperature", "1e300"],
    "radius 100000": ["impact", "--model", "A", "--velocity", "0.1", "--radius", "100000"],
    "B quadrature spacing 1e-6": ["impact", "--model", "B", "--velocity", "0.1", "--quadrature-spacing", "1e-6"],
    "B 20000 modes at spacing 1e-3": ["impact", "--model", "B", "--velocity", "0.1", "--modes", "20000",
                                      "--quadrature-spacing", "1e-3"],
    "two billion seeds": ["sweep", "--model", "B", "--velocity", "0.1", "--seeds", "1-2147483647",
                          "--out", "r{seed}.json"],
    "seeds past 2^31": ["sweep", "--model", "B", "--velocity", "0.1", "--seeds", "2147483647-2147483648",
                        "--out", "r{seed}.json"],
    "a backwards range": ["sweep", "--model", "B", "--velocity", "0.1", "--seeds", "1-3,9-5",
                          "--out", "r{seed}.json"],
    "prepare radius 100000": ["prepare", "--radius", "100000", "--dir", "big"],
    "prepare wall decay 1e300": ["prepare", "--wall-decay", "1e300", "--dir", "inf"],
    "prepare 1e9 table points": ["prepare", "--table-points", "1000000000", "--dir", "table"],
    "press 1e9 loads": ["press", "--model", "L", "--loads", "1e-4", "1e-2", "1e9", "--out", "s.csv"],
    "press 2.5 loads": ["press", "--model", "L", "--loads", "1e-4", "1e-2", "2.5", "--out", "s.csv"],
    "press a load of 1e3": ["press", "--model", "L", "--loads", "1e-4", "1e3", "2", "--out", "s.csv"],
    "press A at a load of 1e2": ["press", "--model", "A", "--loads", "1e-4", "1e2", "3", "--out", "s.csv"],
    "press first above last": ["press", "--model", "L", "--loads", "1e-2", "1e-4", "3", "--out", "s.csv"],
    "press NaN load": ["press", "--model", "L", "--loads", "nan", "1e-2", "3", "--out", "s.csv"],
}


def test_the_command_line_bounds_static_loads_as_the_config_schema_does():
    from diskimpact import paths, static_law

    schema = yaml.safe_load(paths.schema("config.schema.yaml").read_text())
    first, last, count = schema["$defs"]["profile"]["properties"]["static_contact"]["properties"]["loads"]["prefixItems"]
    assert first["maximum"] == last["maximum"] == static_law.MAX_LOAD
    assert count["maximum"] == static_law.MAX_LOAD_COUNT


@pytest.mark.parametrize("argv", EXTREMES.values(), ids=EXTREMES.keys())
def test_an_extreme_value_exits_2_with_one_line_and_writes_nothing(argv, tmp_path, monkeypatch, no_runs, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    _one_error_line(capsys.readouterr())
    assert list(tmp_path.iterdir()) == []


def test_model_b_velocity_limit_is_where_the_hertz_estimate_ends():
    from diskimpact.hertz import quasistatic_compression, quasistatic_velocity_limit
    from diskimpact.modal.hamiltonian import disk_mass

    limit = quasistatic_velocity_limit(disk_mass())
    assert 0.3 < limit < 0.33
    assert quasistatic_compression(0.999 * limit, disk_mass()) == pytest.approx(0.5, rel=0.01)
    with pytest.raises(ValueError):
        quasistatic_compression(1.001 * limit, disk_mass())


def test_a_wall_table_that_does_not_fit_in_floating_point_is_not_written(tmp_path):
    from diskimpact.model_a.deck_files import write_wall_table

    with pytest.raises(ValueError, match="floating point"):
        write_wall_table(tmp_path / "wall.table", 1e300, 5e299)
    assert list(tmp_path.iterdir()) == []


# ---- a failed run leaves nothing behind, and keeps the record it would replace ---------------

def _snapshot(folder):
    return {p.relative_to(folder): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_a_failed_run_leaves_the_folders_as_they_were(tmp_path):
    runs, scratch = tmp_path / "runs", tmp_path / "scratch"
    runs.mkdir()
    scratch.mkdir()
    (runs / "other.json").write_text("{}")
    run = subprocess.run([str(CLI), "impact", "--model", "A", "--radius", "5", "--velocity", "0.1", "--dt", "0.5",
                          "--out", str(runs / "a.json")], env=os.environ | {"TMPDIR": str(scratch)},
                         capture_output=True, text=True)
    assert run.returncode == 1 and run.stdout == ""
    line = _one_error_line(run, "diskimpact: run failed, no COR reported:")
    assert "went unstable" in line or "Bond atoms" in line
    assert _snapshot(runs) == {Path("other.json"): b"{}"}
    assert list(scratch.iterdir()) == []


@pytest.mark.parametrize("model, good, failing", [
    ("A", ["--radius", "5", "--dt", "0.0064"], ["--radius", "5", "--dt", "0.5"]),
    ("B", ["--modes", "10"], ["--modes", "10", "--dt", "0.5"]),
])
def test_a_failed_rerun_keeps_the_old_record_untouched(model, good, failing, tmp_path, capsys):
    out = tmp_path / "a.json"
    assert main(["impact", "--model", model, "--velocity", "0.1", *good, "--out", str(out)]) == 0
    kept = _snapshot(tmp_path)
    capsys.readouterr()
    assert main(["impact", "--model", model, "--velocity", "0.1", *failing, "--force", "--out", str(out)]) == 1
    _one_error_line(capsys.readouterr(), "diskimpact: run failed, no COR reported:")
    assert _snapshot(tmp_path) == kept


def test_an_existing_record_is_written_over_only_with_force(tmp_path, capsys):
    out = tmp_path / "a.json"
    run = ["impact", "--model", "A", "--radius", "4", "--velocity", "0.1", "--out", str(out)]
    assert main(run) == 0
    kept = _snapshot(tmp_path)
    capsys.readouterr()
    assert main([*run[:-2], "--velocity", "0.2", "--out", str(out)]) == 2
    _one_error_line(capsys.readouterr(), f"diskimpact: error: --out {out} exists already")
    assert _snapshot(tmp_path) == kept
    (tmp_path / "a.npz").unlink()            # a side file in the way counts too, and so does a lone one
    assert main([*run[:-2], "--out", str(tmp_path / "a.json")]) == 2
    assert main([*run, "--force"]) == 0 and (tmp_path / "a.npz").exists()
    capsys.readouterr()
    pattern = str(tmp_path / "s{seed}.json")
    sweep = ["sweep", "--model", "A", "--radius", "4", "--velocity", "0.1", "--temperature", "0.01", "--seeds", "1-2",
             "--out", pattern]
    (tmp_path / "s2.final.data").write_text("in the way")
    assert main(sweep) == 2 and not (tmp_path / "s1.json").exists()
    assert "s2.final.data exists already" in capsys.readouterr().err


@pytest.mark.parametrize("model, knobs", [("A", {"radius": 5}), ("B", {"modes": 10}), ("L", {"radius": 5})])
def test_a_run_out_of_steps_writes_nothing_and_keeps_the_old_record(model, knobs, tmp_path):
    from diskimpact.errors import ContactNotOverError
    from diskimpact.runner import run_impact

    out = tmp_path / "a.json"
    scene = Scene(model=model, impact_velocity=0.1, **knobs)
    run_impact(scene, out)
    kept = _snapshot(tmp_path)
    with pytest.raises(ContactNotOverError):
        run_impact(scene.with_(max_steps=50), out)
    assert _snapshot(tmp_path) == kept


# ---- LAMMPS errors in one line, progress under --verbose, the analysis help ------------------

def test_a_lammps_error_that_is_no_instability_is_one_line_with_status_1(tmp_path, monkeypatch, capsys):
    deck = tmp_path / "broken.lmp"
    deck.write_text(DECK.read_text().replace("fix             flat all enforce2d", "fix flat all no_such_style"))
    monkeypatch.setattr("diskimpact.model_a.lammps_model.DECK", deck)
    assert main(["impact", *FAST_A, "--out", str(tmp_path / "a.json")]) == 1
    line = _one_error_line(capsys.readouterr(), "diskimpact: run failed, no COR reported: model A: LAMMPS stopped:")
    assert "no_such_style" in line
    assert sorted(p.name for p in tmp_path.iterdir()) == ["broken.lmp"]


@pytest.mark.parametrize("command", ["impact", "sweep"])
@pytest.mark.parametrize("model, knobs", [("B", ["--modes", "10"]), ("L", ["--radius", "5", "--dt", "0.0064"])])
def test_verbose_shows_the_progress_of_a_numpy_model(command, model, knobs, tmp_path, capsys):
    out = ["--out", str(tmp_path / "a.json")] if command == "impact" else [
        "--seeds", "1-2", "--out", str(tmp_path / "a{seed}.json")]
    assert main([command, "--model", model, *knobs, "--velocity", "0.1", "--verbose", *out]) == 0
    progress = [line for line in capsys.readouterr().err.splitlines() if line.startswith(f"model {model}:")]
    runs = 1 if command == "impact" else 2
    assert len(progress) == 2 * runs
    assert "integrating" in progress[0] and "contact over after" in progress[1] and "COR" in progress[1]


def test_quiet_runs_print_no_progress(tmp_path, capsys):
    assert main(["impact", "--model", "B", "--modes", "10", "--velocity", "0.1"]) == 0
    assert capsys.readouterr().err == ""


@pytest.mark.slow
def test_analysis_help_keeps_its_command_list_one_to_a_line():
    run = subprocess.run([sys.executable, "-m", "diskimpact.analysis", "--help"], capture_output=True,
                         text=True, check=True)
    assert "\n    table OUT.csv RECORD.json...            one row per record\n" in run.stdout
    assert "\n    figure6 RECORD.json OUT.png" in run.stdout


# ---- property tests: many bad values at the scene and the command line ------------------------
#
# Nothing runs inside these loops: the command line's run_impact and prepare's build_disk are
# replaced by a stub that raises WouldRun, so a value that is valid ends the example there.
# Each property tries 200 inputs (derandomized, so the same 200 each run); `pytest -s` prints
# the counts. Last counted, refused with exit 2 / SceneError and one line, or valid:
#   Scene(...) with random fields and values            200: 194 refused, 6 valid
#   Scene(...) with a number field that is no number    200: 200 refused
#   impact/sweep with random flag values                200: 199 refused, 1 valid
#   impact/sweep with values known to be bad            200: 200 refused
#   sweep --seeds with random seed lists                200: 125 refused, 75 valid
#   prepare with random radius, wall decay, table size  200: 198 refused, 2 valid

PROPERTY = settings(max_examples=200, deadline=None, database=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


ANY_VALUE = st.one_of(
    st.none(), st.booleans(), st.text(max_size=10),
    st.integers(min_value=-2**70, max_value=2**70),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, 1, -1, 0.5, 1e-300, 1e300, 2**31, 2**63, math.nan, math.inf, -math.inf, "", "A"]),
    st.lists(st.integers(), max_size=2), st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
)
NOT_A_NUMBER = st.one_of(st.text(max_size=6), st.booleans(), st.sampled_from([math.nan, math.inf, -math.inf]),
                         st.lists(st.floats(), max_size=2))
MODEL_NAMES = ("A", "B", "L")


def _fields_of(model):
    """The scene fields and knobs of `model` besides impact_velocity."""
    return sorted(set(SHARED_FIELDS) - {"impact_velocity"}) + [knob.name for knob in models.get(model).knobs]


def _report(entry, outcomes):
    print(f"{entry}: {sum(outcomes.values())} inputs tried: {dict(sorted(outcomes.items()))}")


def _check_refusal(error):
    message = str(error)
    assert "\n" not in message and 0 < len(message) < 1000, message


@pytest.mark.slow
def test_scene_refuses_random_fields_with_one_line_scene_errors():
    outcomes = collections.Counter()

    @PROPERTY
    @given(st.sampled_from(MODEL_NAMES), st.data())
    def check(model, data):
        fields = data.draw(st.dictionaries(st.sampled_from(_fields_of(model) + ["colour", "radius", "modes"]),
                                           ANY_VALUE, min_size=1, max_size=3))
        velocity = data.draw(st.one_of(st.just(0.1), ANY_VALUE))
        try:
            Scene(model=model, impact_velocity=velocity, **fields)
        except SceneError as error:
            _check_refusal(error)
            outcomes["refused"] += 1
        else:
            outcomes["valid"] += 1

    check()
    _report("Scene(...)", outcomes)
    assert outcomes["refused"] > 150


def test_scene_refuses_a_number_field_that_is_no_number():
    outcomes = collections.Counter()
    numeric = {model: [name for name in _fields_of(model) if name not in ("model", "wall_form", "integrator",
                                                                         "wall_sites")]
               for model in MODEL_NAMES}

    @PROPERTY
    @given(st.sampled_from(MODEL_NAMES), st.data(), NOT_A_NUMBER)
    def check(model, data, value):
        name = data.draw(st.sampled_from(numeric[model]))
        with pytest.raises(SceneError) as error:
            Scene(model=model, impact_velocity=0.1, **{name: value})
        _check_refusal(error.value)
        outcomes["refused"] += 1

    check()
    _report("Scene(...) with a number field that is no number", outcomes)


CLI_FLAGS = ["--velocity", "--temperature", "--dt", "--wall-decay", "--seed", "--radius", "--modes",
             "--table-points", "--lattice-angle", "--quadrature-spacing", "--wall-form", "--integrator",
             "--wall-sites", "--tolerance", "--tag", "--model"]
FLAG_TEXT = st.one_of(
    st.text(max_size=12),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(min_value=-10**30, max_value=10**30).map(str),
    st.sampled_from(["nan", "inf", "-inf", "1e999", "-0", "0x10", "1_000", " 0.1", "", "None", "none", "true",
                     "1e-320", "=", "cor=", "contact_time=-1", "--", "-1", "0", "1", "A", "B", "L", "C"]),
)
# values each flag must refuse, whatever the model
BAD_FLAG_VALUES = {
    "--velocity": ["0", "-0.1", "1", "1.5", "nan", "inf", "fast", "1e-300", "1e999", ""],
    "--temperature": ["-1e-9", "nan", "inf", "2", "hot", "1e300"],
    "--dt": ["0", "-1e-3", "nan", "inf", "x", "1e-300"],
    "--wall-decay": ["0", "-1", "nan", "inf", "1e300", "1e-300", "1"],
    "--seed": ["0", "-1", "2147483648", "1.5", "x", "1e3"],
    "--model": ["C", "", "a", "AB", "none"],
    "--tag": ["novalue", "=5", ""],
}
BAD_KNOB_VALUES = {
    "A": {"--radius": ["2", "401", "1.5", "nan", "x", "100000"], "--table-points": ["9", "1e9", "10000001"],
          "--wall-form": ["hard", "", "TABLE"], "--lattice-angle": ["181", "-181", "nan", "inf"],
          "--modes": ["437"], "--wall-sites": ["rim"]},
    "B": {"--modes": ["0", "20001", "1.5", "x"], "--integrator": ["euler", "", "RK4"],
          "--quadrature-spacing": ["0", "1e-7", "2", "nan"], "--radius": ["20"]},
    "L": {"--radius": ["2", "401"], "--wall-sites": ["some", ""], "--modes": ["437"]},
}


def _refused_cleanly(argv, folder, capsys):
    """Run main(argv) in `folder` (the cwd); 'refused' (exit 2, one line, nothing written) or
    'valid' (it got as far as a run)."""
    try:
        status = main(argv)
    except WouldRun:
        for path in sorted(folder.rglob("*"), reverse=True):  # a valid `prepare` made its folder
            path.rmdir() if path.is_dir() else path.unlink()
        capsys.readouterr()
        return "valid"
    captured = capsys.readouterr()
    assert status == 2 and captured.out == "", (argv, status, captured)
    _one_error_line(captured)
    assert list(folder.iterdir()) == [], argv
    return "refused"


@pytest.mark.slow
def test_the_command_line_refuses_random_flag_values_with_one_line(tmp_path, monkeypatch, stubbed_runs, capsys):
    monkeypatch.chdir(tmp_path)
    outcomes = collections.Counter()

    @PROPERTY
    @given(st.sampled_from(["impact", "sweep"]), st.sampled_from(MODEL_NAMES),
           st.lists(st.tuples(st.sampled_from(CLI_FLAGS), FLAG_TEXT), min_size=1, max_size=3))
    def check(command, model, flags):
        out = ["--out", "runs/r.json"] if command == "impact" else ["--seeds", "1-2", "--out", "runs/r{seed}.json"]
        argv = [command, "--model", model, "--velocity", "0.1", *out]
        for flag, value in flags:
            argv += [flag, value]
        outcomes[f"{command} {_refused_cleanly(argv, tmp_path, capsys)}"] += 1

    check()
    _report("diskimpact impact/sweep, random flag values", outcomes)
    assert sum(n for key, n in outcomes.items() if key.endswith("refused")) > 100


@pytest.mark.slow
def test_the_command_line_refuses_every_known_bad_value(tmp_path, monkeypatch, stubbed_runs, capsys):
    monkeypatch.chdir(tmp_path)
    outcomes = collections.Counter()

    @PROPERTY
    @given(st.sampled_from(["impact", "sweep"]), st.sampled_from(MODEL_NAMES), st.data())
    def check(command, model, data):
        table = BAD_FLAG_VALUES | BAD_KNOB_VALUES[model]
        flag = data.draw(st.sampled_from(sorted(table)))
        value = data.draw(st.sampled_from(table[flag]))
        out = ["--out", "r.json"] if command == "impact" else ["--seeds", "1-2", "--out", "r{seed}.json"]
        argv = [command, "--model", model, "--velocity", "0.1", *out, flag, value]
        assert _refused_cleanly(argv, tmp_path, capsys) == "refused", argv
        outcomes[command] += 1

    check()
    _report("diskimpact impact/sweep, known bad values (all refused)", outcomes)


SEED_TEXT = st.one_of(
    st.text(alphabet="0123456789-,", max_size=14), st.text(max_size=8),
    st.tuples(st.integers(-5, 2**32), st.integers(-5, 2**32)).map(lambda r: f"{r[0]}-{r[1]}"),
    st.lists(st.integers(-5, 2**32), min_size=1, max_size=4).map(lambda s: ",".join(map(str, s))),
)


@pytest.mark.slow
def test_sweep_seed_lists_are_refused_or_bounded(tmp_path, monkeypatch, stubbed_runs, capsys):
    monkeypatch.chdir(tmp_path)
    outcomes = collections.Counter()

    @PROPERTY
    @given(SEED_TEXT)
    def check(seeds):
        argv = ["sweep", "--model", "B", "--velocity", "0.1", "--seeds", seeds, "--out", "r{seed}.json"]
        outcomes[_refused_cleanly(argv, tmp_path, capsys)] += 1

    check()
    _report("diskimpact sweep --seeds", outcomes)


PREPARE_VALUES = {
    "--radius": st.one_of(FLAG_TEXT, st.integers(-10, 10**6).map(str)),
    "--wall-decay": st.one_of(FLAG_TEXT, st.floats(min_value=-1e6, max_value=1e308).map(repr)),
    "--table-points": st.one_of(FLAG_TEXT, st.integers(-10, 10**9).map(str)),
}


@pytest.mark.slow
def test_prepare_refuses_random_values_and_creates_nothing(tmp_path, monkeypatch, stubbed_runs, capsys):
    monkeypatch.chdir(tmp_path)
    outcomes = collections.Counter()

    @PROPERTY
    @given(st.lists(st.sampled_from(sorted(PREPARE_VALUES)), min_size=1, max_size=3, unique=True), st.data())
    def check(flags, data):
        argv = ["prepare", "--dir", "disk"]
        for flag in flags:
            argv += [flag, data.draw(PREPARE_VALUES[flag])]
        outcomes[_refused_cleanly(argv, tmp_path, capsys)] += 1

    check()
    _report("diskimpact prepare", outcomes)
    assert outcomes["refused"] > 100
