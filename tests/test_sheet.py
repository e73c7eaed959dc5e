"""The scene sheet: config.yaml's studies as one row per impact or sample group."""

import json
from pathlib import Path

import pytest
import yaml

from diskimpact import paths, tolerance
from diskimpact.cli import _read_job, _scene, build_parser
from diskimpact.scene import SceneError
from diskimpact.sheet import build_sheet, row_name

ROOT = Path(__file__).resolve().parents[1]
CALIBRATION = ROOT / paths.CALIBRATION_TABLE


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
def test_the_job_of_a_row_runs_exactly_its_scene_with_the_settings_chosen_once(profiles, tmp_path):
    sheet = build_sheet(profiles["paper"], CALIBRATION)
    for row in sheet.rows:
        job = json.loads(sheet.job_json(row.study, row.name))
        path = tmp_path / "job.json"
        path.write_text(json.dumps(job))
        command = ["sweep", "--scene", str(path), "--out", "x{seed}.json"] if row.seeds else \
            ["impact", "--scene", str(path)]
        args = build_parser().parse_args(command)
        _read_job(args)
        for seed in row.seeds or (1,):
            scene, choice = _scene(args, seed)
            if row.tolerance is None:
                assert scene == row.scene(seed) and choice is None, row
            else:   # what --tolerance chooses, chosen at the sheet
                chosen, expected = tolerance.apply(row.scene(seed), row.tolerance,
                                                   set(row.fields) - {"model", "velocity", "temperature", "seed"},
                                                   CALIBRATION, warn=False)
                assert scene == chosen and choice == expected.to_dict(), row
        assert dict(args.tag) == row.tags and args.trajectory == row.trajectory
        assert getattr(args, "seeds", None) == (list(row.seeds) if row.seeds else None)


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
    assert sorted((r.study, r.name, json.dumps(r.job(CALIBRATION), sort_keys=True)) for r in before) == \
        sorted((r.study, r.name, json.dumps(r.job(CALIBRATION), sort_keys=True)) for r in after)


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


def test_seed_parts_split_a_group_into_even_runs_of_consecutive_seeds():
    from diskimpact.sheet import seed_parts

    seeds = tuple(range(1, 11))
    assert seed_parts(seeds) == [seeds] == seed_parts(seeds, 10) == seed_parts(seeds, 12)
    assert seed_parts(seeds, 5) == [(1, 2, 3, 4, 5), (6, 7, 8, 9, 10)]
    assert seed_parts(seeds, 4) == [(1, 2, 3, 4), (5, 6, 7), (8, 9, 10)]
    assert seed_parts(seeds, 1) == [(seed,) for seed in seeds]
    with pytest.raises(SceneError, match="samples_per_job"):
        seed_parts(seeds, 0)
