"""The scene sheet: config.yaml's studies as one row per impact or sample group."""

from pathlib import Path
import shlex

import pytest
import yaml

from diskimpact.cli import _scene, build_parser
from diskimpact.scene import SceneError
from diskimpact.sheet import build_sheet, row_name

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def profiles():
    return yaml.safe_load((ROOT / "config.yaml").read_text())["profiles"]


@pytest.mark.parametrize("profile", ["quick", "paper"])
def test_every_row_has_its_own_path(profiles, profile):
    rows = build_sheet(profiles[profile]).rows
    keys = [(row.study, row.name) for row in rows]
    assert len(keys) == len(set(keys))


def test_quick_sheet_counts(profiles):
    quick = profiles["quick"]
    sheet = build_sheet(quick)
    cor = quick["cor_vs_velocity"]
    assert len(sheet.select("cor_vs_velocity")) == len(cor["models"]) * len(cor["velocities"])
    sweep = quick["temperature_sweep"]
    velocities = set(sweep["velocities"]) | set(sweep["low_velocities"])
    groups = sheet.select("temperature_sweep", groups=True)
    temperatures = sum(len(entry.get("temperatures", sweep["temperatures"])) for entry in sweep["models"])
    assert len(groups) == temperatures * len(velocities)
    assert all(row.seeds == tuple(range(1, sweep["samples"] + 1)) for row in groups)
    assert all(row.tags["role"] == "sample" for row in groups)
    assert len(sheet.select("temperature_sweep", role="reference")) == len(sweep["models"]) * len(velocities)


def test_thermal_settings_apply_to_samples_only(profiles):
    sheet = build_sheet(profiles["quick"])
    thermal_dt = profiles["quick"]["temperature_sweep"]["models"][0]["thermal"]["dt"]
    lattice = [r for r in sheet.select("temperature_sweep") if r.model == "A"]
    assert {r.scene(1).dt for r in lattice if r.seeds} == {thermal_dt}
    assert {r.scene().dt for r in lattice if not r.seeds} == {lattice[0].scene(1).spec.default_dt}


def test_a_sweep_entry_may_run_its_own_temperatures(profiles):
    profile = yaml.safe_load(yaml.safe_dump(profiles["quick"]))
    profile["temperature_sweep"]["models"][0]["temperatures"] = [0.04]
    profile["temperature_sweep"]["models"][1].pop("temperatures", None)   # this one runs the study's
    rows = build_sheet(profile).select("temperature_sweep", groups=True)
    model = profile["temperature_sweep"]["models"][0]["model"]
    assert {r.scene(1).temperature for r in rows if r.model == model} == {0.04}
    other = profile["temperature_sweep"]["models"][1]["model"]
    assert {r.scene(1).temperature for r in rows if r.model == other} == set(profile["temperature_sweep"]["temperatures"])


@pytest.mark.parametrize("study, key", [("cor_vs_velocity", "models"), ("a_vs_b", "series")])
@pytest.mark.parametrize("extra", [{"temperatures": [0.03]}, {"thermal": {"dt": 1e-3}}])
def test_sweep_only_keys_are_refused_elsewhere(profiles, study, key, extra):
    profile = yaml.safe_load(yaml.safe_dump(profiles["quick"]))
    profile[study][key][0].update(extra)
    with pytest.raises(SceneError, match="temperature_sweep entries only"):
        build_sheet(profile)


@pytest.mark.slow
def test_command_line_of_a_row_runs_exactly_its_scene(profiles):
    sheet = build_sheet(profiles["paper"])
    for row in sheet.rows:
        words = shlex.split(row.cli_args())
        command = "sweep" if row.seeds else "impact"
        if row.seeds:
            words += ["--out", "x{seed}.json"]
        args = build_parser().parse_args([command, *words])
        seed = row.seeds[0] if row.seeds else args.seed
        assert args.tolerance == row.tolerance
        args.tolerance = None  # the scene before --tolerance chooses its step (tests/test_tolerance.py)
        assert _scene(args, seed)[0] == row.scene(seed), row
        assert dict(args.tag) == row.tags


def test_a_vs_b_rows_carry_knob_and_value(profiles):
    sheet = build_sheet(profiles["paper"])
    walls = sheet.select("a_vs_b", knob="wall_decay")
    assert {(r.model, r.scene().wall_decay) for r in walls} >= {("A", 25.0), ("B", 2000.0)}
    assert all(r.tags["value"] == r.fields["wall_decay"] for r in walls)


def test_entry_with_a_knob_of_another_model_is_refused(profiles):
    quick = yaml.safe_load(yaml.safe_dump(profiles["quick"]))
    quick["force_vs_compression"]["models"] = [{"model": "B", "radius": 20}]
    with pytest.raises(SceneError, match="force_vs_compression.*has no setting 'radius'"):
        build_sheet(quick)


def test_velocities_equal_to_15_digits_are_refused(profiles):
    quick = yaml.safe_load(yaml.safe_dump(profiles["quick"]))
    quick["cor_vs_velocity"]["velocities"] = [0.1, 0.1 + 1e-17 * 3, 0.2]
    quick["cor_vs_velocity"]["velocities"][1] = 0.10000000000000003
    with pytest.raises(SceneError, match="share the path"):
        build_sheet(quick)


def test_row_name_says_the_settings():
    assert row_name({"model": "A", "radius": 20, "velocity": 0.1}) == "A_radius20_T0_v0.1_s1"
    assert row_name({"model": "B", "modes": 437, "temperature": 0.02, "velocity": 0.03}, seeds=(1, 2)) == \
        "B_modes437_T0.02_v0.03"


def test_names_and_commands_do_not_depend_on_the_order_of_keys(profiles):
    quick = profiles["quick"]
    shuffled = yaml.safe_load(yaml.safe_dump(quick, sort_keys=True))
    before, after = build_sheet(quick).rows, build_sheet(shuffled).rows
    assert sorted((r.study, r.name, r.cli_args()) for r in before) == \
        sorted((r.study, r.name, r.cli_args()) for r in after)


@pytest.mark.parametrize("study, key, entries, message", [
    ("cor_vs_velocity", "models", [{"model": "A", "radius": 6}, {"model": "A", "radius": 6, "seed": 2}],
     "same curve"),
    ("temperature_sweep", "models", [{"model": "A", "radius": 6}, {"model": "A", "radius": 8}],
     "one entry per model"),
    ("a_vs_b", "series", [{"model": "B", "vary": {"wall_decay": [500]}},
                          {"model": "B", "dt": 1e-3, "vary": {"wall_decay": [400]}}], "one entry per"),
])
def test_entries_the_analysis_could_not_tell_apart_are_refused(profiles, study, key, entries, message):
    quick = yaml.safe_load(yaml.safe_dump(profiles["quick"]))
    quick[study][key] = entries
    with pytest.raises(SceneError, match=message):
        build_sheet(quick)


def test_compared_curves_come_from_the_sheet(profiles):
    assert build_sheet(profiles["paper"]).compared_curves("cor_vs_velocity") == ("A R20", "B 1189")
    quick = yaml.safe_load(yaml.safe_dump(profiles["quick"]))
    quick["cor_vs_velocity"]["models"][0] = {"model": "A", "radius": [5, 6]}
    assert build_sheet(quick).compared_curves("cor_vs_velocity") == ("A R5", "B 437")
