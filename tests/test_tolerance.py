"""Calibration and --tolerance: the cheapest calibrated settings under a bound, or a clear no."""

import csv
import json

import pytest

from diskimpact import calibration, tolerance
from diskimpact.calibration import COLUMNS, Ladder, Point, run_point
from diskimpact.cli import main
from diskimpact.runner import run_impact
from diskimpact.record import load_record
from diskimpact.scene import Scene, SceneError


def _row(v, dt, error, seconds, temperature=0.0, status="ok", excursion=1e-6, se=None, ladder="dt",
         settings=None, radius=20):
    settings = settings or {"dt": dt}
    return {"base": f"A_R{radius}", "model": "A", "base_scene": json.dumps({"radius": radius}), "ladder": ladder,
            "knob": "dt", "value": dt, "settings": json.dumps(settings), "tunable": True,
            "temperature": temperature, "impact_velocity": v, "samples": 1, "finished": 1, "status": status,
            "cor": None if status != "ok" else 0.9, "cor_reference": 0.9,
            "cor_error": None if status != "ok" else error, "cor_error_se": se,
            "contact_time_error": None if status != "ok" else error * 10,
            "max_force_error": None if status != "ok" else error, "energy_excursion": excursion,
            "wall_seconds": seconds, "work": 1, "work_unit": "point-steps", "steps": 1,
            "reference": json.dumps({"dt": 8e-4})}


def _thermal(v, dt, bias, se, seconds, reference=8e-4, temperature=0.03):
    row = _row(v, dt, 0.0, seconds, temperature=temperature, se=se)
    shift = bias * (dt ** 2 - reference ** 2)
    row.update(cor=0.9 + shift, cor_reference=0.9, cor_error=abs(shift), samples=3, finished=3)
    return row


def _write(path, rows):
    with path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: ("" if row.get(k) is None else row[k]) for k in COLUMNS})
    tolerance._table.cache_clear()
    return path


@pytest.fixture
def table(tmp_path):
    rows = []
    for v in (0.01, 0.1):
        rows += [_row(v, 1.6e-3, 1e-8, 4.0), _row(v, 6.4e-3, 1e-6, 1.0), _row(v, 2.56e-2, 2e-4, 0.3),
                 _row(v, 5.12e-2, 3e-3 if v == 0.1 else 1e-4, 0.2)]
    rows.append(_row(0.01, 0.08, None, 0.1, status="unstable"))
    rows.append(_row(0.1, 0.08, 1e-4, 0.1))
    for v in (0.01, 0.1):  # T > 0: sample means off by exactly 1 x (dt^2 - dt_ref^2), SE 1e-4
        rows += [_thermal(v, dt, bias=1.0, se=1e-4, seconds=cost)
                 for dt, cost in ((6.4e-3, 1.5), (2.56e-2, 0.5), (5.12e-2, 0.3))]
    return _write(tmp_path / "calibration.csv", rows)


def scene(**changes):
    return Scene(**({"model": "A", "radius": 20, "impact_velocity": 0.05} | changes))


def test_parse_tolerance_reads_a_bare_error_as_the_cor():
    assert tolerance.parse_tolerance("1e-3") == tolerance.Tolerance("cor", 1e-3)
    assert tolerance.parse_tolerance("contact_time=2e-3") == tolerance.Tolerance("contact_time", 2e-3)
    for bad in ("0", "-1e-3", "nan", "2", "speed=1e-3", "cor=", "x"):
        with pytest.raises(SceneError):
            tolerance.parse_tolerance(bad)


def test_the_cheapest_setting_whose_doubled_error_at_both_neighbours_fits_is_chosen(table):
    # at 0.05 c the neighbours are 0.01 and 0.1: dt 0.0512 is off by 3e-3 at 0.1 c, so 0.0256
    choice = tolerance.choose(scene(), "1e-3", table)
    assert choice.settings == {"dt": 2.56e-2} and not choice.fallback
    assert choice.predicted_error == pytest.approx(4e-4)
    assert choice.calibrated_velocities == [0.01, 0.1]
    # tighter: the safety factor 2 excludes 0.0256 (2 x 2e-4 > 1e-4)
    assert tolerance.choose(scene(), "1e-4", table).settings == {"dt": 6.4e-3}
    # another measure: contact-time errors are ten times larger in this table
    assert tolerance.choose(scene(), "contact_time=1e-4", table).settings == {"dt": 6.4e-3}
    assert tolerance.choose(scene(), "contact_time=1e-5", table).settings == {"dt": 1.6e-3}


def test_a_setting_that_stopped_at_a_neighbouring_velocity_is_never_chosen(table):
    # dt 0.08 has the smallest cost and error 1e-4 at 0.1 c but went unstable at 0.01 c
    assert tolerance.choose(scene(), "1e-2", table).settings == {"dt": 5.12e-2}
    assert tolerance.choose(scene(impact_velocity=0.1), "1e-2", table).settings == {"dt": 0.08}


def test_at_finite_temperature_the_fitted_step_bias_bounds_the_error(table):
    rows = [r for r in tolerance.read_table(table) if r["temperature"] > 0 and r["impact_velocity"] == 0.1]
    b, upper = tolerance.bias_bound(rows, 2, 8e-4)
    assert b == pytest.approx(1.0) and 1.0 < upper < 1.1
    # 2 x upper x dt^2: 0.0256 gives 1.4e-3 > 1e-3, so 0.0064
    choice = tolerance.choose(scene(temperature=0.02, seed=3), "1e-3", table)
    assert choice.settings == {"dt": 6.4e-3} and choice.calibrated_temperature == 0.03
    assert choice.predicted_error == pytest.approx(2 * upper * 6.4e-3 ** 2)
    assert tolerance.choose(scene(temperature=0.02), "5e-3", table).settings == {"dt": 2.56e-2}
    # below every ladder value's bound: the thermal reference itself (it costs 8x the 0.0064 run)
    assert tolerance.choose(scene(temperature=0.02), "1e-5", table).settings == {"dt": 8e-4}


def test_a_noisy_calibration_admits_only_small_steps(tmp_path):
    rows = [_row(0.1, dt, 1e-6, cost) for dt, cost in ((6.4e-3, 1.0), (2.56e-2, 0.3))]
    rows += [_thermal(0.1, dt, bias=0.0, se=0.05, seconds=cost) for dt, cost in ((6.4e-3, 1.0), (2.56e-2, 0.3))]
    table = _write(tmp_path / "c.csv", rows)
    hot = scene(impact_velocity=0.1, temperature=0.03)
    # no bias seen, but sigma_b = 76 allows a bias of 152 dt^2: 2 x 152 x 0.0064^2 = 1.25e-2
    assert tolerance.choose(hot, "3e-2", table).settings == {"dt": 6.4e-3}
    assert tolerance.choose(hot, "1e-2", table).settings == {"dt": 8e-4}
    assert tolerance.choose(hot, "1e-4", table).fallback


def test_outside_the_calibrated_range_the_paper_settings_run_and_say_so(table, capsys):
    for outside in (scene(impact_velocity=0.3), scene(temperature=0.05), scene(radius=10)):
        tuned, choice = tolerance.apply(outside, "1e-3", (), table)
        assert choice.fallback and choice.settings == {} and tuned == outside
        assert "paper's settings" in capsys.readouterr().err
    # a larger disk than the calibrated one is covered (model A's rule)
    assert not tolerance.choose(scene(radius=40), "1e-3", table).fallback


def test_an_unreachable_tolerance_runs_the_paper_settings_and_a_hand_set_step_is_refused(table, capsys):
    tuned, choice = tolerance.apply(scene(), "1e-12", (), table)
    assert choice.fallback and tuned == scene() and choice.predicted_error == pytest.approx(2e-8)
    assert "no calibrated setting reaches cor=1e-12" in capsys.readouterr().err
    with pytest.raises(SceneError, match="do not set it as well"):
        tolerance.apply(scene(dt=3.2e-3), "1e-3", {"dt"}, table)


def test_the_record_keeps_the_choice_and_the_curve_label_ignores_it(table, tmp_path):
    tuned, choice = tolerance.apply(scene(), "1e-4", (), table)
    assert tuned.dt == 6.4e-3
    record = run_impact(Scene(model="A", radius=4, impact_velocity=0.05, dt=tuned.dt), tmp_path / "r.json",
                        tolerance=choice.to_dict())
    back = load_record(tmp_path / "r.json")
    assert back.tolerance["settings"] == choice.settings
    assert back.tolerance["predicted_error"] == choice.predicted_error
    assert back.tolerance["calibration_sha256"] == choice.table_sha256
    assert back.params["dt"] == tuned.dt
    assert back.curve_params["dt"] == Scene(model="A", impact_velocity=0.1).dt
    assert back.tolerance_text == "cor=0.0001"
    assert record.cor == back.cor


def test_the_command_line_refuses_dt_with_tolerance(table, capsys):
    code = main(["impact", "--model", "A", "--radius", "4", "--velocity", "0.1", "--dt", "0.01",
                 "--tolerance", "1e-3", "--calibration", str(table)])
    assert code == 2 and "do not set it as well" in capsys.readouterr().err
    code = main(["impact", "--model", "A", "--radius", "4", "--velocity", "0.1", "--calibration", str(table)])
    assert code == 2


def test_a_calibration_point_measures_errors_and_reports_a_stopped_run_as_stopped():
    ladder = Ladder("dt", (0.0064, 0.5), {"dt": 0.0016}, {}, True)
    point = Point("A_R4", {"model": "A", "radius": 4}, 0.0, 0.1, (1,), (ladder,))
    ok, blown = run_point(point)
    assert ok["status"] == "ok" and 0 <= ok["cor_error"] < 1e-3 and ok["work_unit"] == "point-steps"
    assert ok["work"] == ok["steps"] * 61 and ok["wall_seconds"] > 0
    assert blown["status"] in ("unstable", "not_over") and blown["cor_error"] is None


def test_the_plan_of_the_config_checks_every_scene():
    section = {"bases": [{"name": "A4", "scene": {"model": "A", "radius": 4}, "velocities": [0.1],
                          "thermal": {"temperatures": [0.03], "velocities": [0.1], "samples": 2,
                                      "reference": {"dt": 3.2e-3}, "values": {"dt": [6.4e-3]}},
                          "ladders": [{"knob": "dt", "reference": 8e-4, "values": [1.6e-3], "tunable": True},
                                      {"knob": "table_points", "reference": {"wall_form": "lepton"},
                                       "values": [501]}]}]}
    plan = calibration.build_plan(section)
    assert [p.name for p in plan] == ["A4_T0_v0.1", "A4_T0.03_v0.1"]
    cold, warm = plan
    assert len(cold.ladders) == 2 and len(warm.ladders) == 1 and warm.seeds == (1, 2)
    assert warm.ladders[0].values == (6.4e-3,) and warm.ladders[0].reference == {"dt": 3.2e-3}
    assert Point.from_json(warm.to_json()) == warm
    section["bases"][0]["ladders"][0]["values"] = [-1.0]
    with pytest.raises(SceneError, match="calibration base A4"):
        calibration.build_plan(section)


def test_of_two_covering_calibrations_the_nearest_radius_decides(tmp_path):
    rows = [_row(v, dt, error, cost) for v in (0.01, 0.1) for dt, error, cost in ((1.6e-3, 1e-8, 4.0), (2.56e-2, 1e-5, 0.3))]
    rows += [_row(v, dt, error, cost, radius=40) for v in (0.01, 0.1)
             for dt, error, cost in ((1.6e-3, 1e-8, 16.0), (2.56e-2, 1e-2, 1.2))]
    table = _write(tmp_path / "c.csv", rows)
    assert tolerance.choose(scene(radius=30), "1e-3", table).settings == {"dt": 2.56e-2}
    at_60 = tolerance.choose(scene(radius=60), "1e-3", table)
    assert at_60.settings == {"dt": 1.6e-3} and at_60.base == "A_R40"


def _spread_table(tmp_path, spread):
    """T > 0 rows as the `table` fixture's (bias 1 x (dt^2 - dt_ref^2)), each sample set with this COR spread."""
    rows = [_row(v, 6.4e-3, 1e-6, 1.0) for v in (0.01, 0.1)]
    for v in (0.01, 0.1):
        for dt, cost in ((6.4e-3, 1.5), (2.56e-2, 0.5), (5.12e-2, 0.3)):
            rows.append(_thermal(v, dt, bias=1.0, se=1e-4, seconds=cost) | {"cor_std": spread})
    return _write(tmp_path / "spread.csv", rows)


def test_a_standard_error_tolerance_reads_a_fraction_in_0_1_and_only_at_finite_temperature(tmp_path):
    assert tolerance.parse_tolerance("standard_error=0.25") == tolerance.Tolerance("standard_error", 0.25)
    for bad in ("standard_error=0", "standard_error=1.5", "standard_error=-0.1", "standard_error=x"):
        with pytest.raises(SceneError, match=r"fraction of the standard error must be in \(0, 1\]"):
            tolerance.parse_tolerance(bad)
    with pytest.raises(SceneError, match="T > 0 only"):
        tolerance.choose(scene(), "standard_error=0.25", _spread_table(tmp_path, 0.01))


def test_the_bias_may_be_a_fraction_of_the_predicted_standard_error_of_the_study_mean(tmp_path):
    """Bound 2 x ~1.05 x dt^2 against F x spread x sqrt(T / T_cal) / sqrt(samples): one sample
    (standard error 0.01) admits dt = 0.0256 (1.4e-3 <= 2.5e-3), ten samples (0.0032) only 0.0064,
    and a quarter of the calibrated temperature halves the spread."""
    table = _spread_table(tmp_path, 0.01)
    hot = scene(impact_velocity=0.1, temperature=0.03)
    one = tolerance.choose(hot, "standard_error=0.25", table, samples=1)
    assert one.settings == {"dt": 2.56e-2} and one.standard_error == pytest.approx(0.01)
    ten = tolerance.choose(hot, "standard_error=0.25", table, samples=10)
    assert ten.settings == {"dt": 6.4e-3} and ten.standard_error == pytest.approx(0.01 / 10 ** 0.5)
    assert ten.predicted_error <= 0.25 * ten.standard_error
    assert ten.to_dict()["standard_error_predicted"] == ten.standard_error and ten.to_dict()["samples"] == 10
    cool = tolerance.choose(scene(impact_velocity=0.1, temperature=0.0075), "standard_error=0.25", table)
    assert cool.standard_error == pytest.approx(0.005) and cool.settings == {"dt": 6.4e-3}
    # a looser fraction never picks a smaller step
    assert tolerance.choose(hot, "standard_error=1", table, samples=10).settings["dt"] >= 6.4e-3


def test_a_standard_error_tolerance_without_a_calibrated_spread_runs_the_paper_settings(tmp_path):
    choice = tolerance.choose(scene(impact_velocity=0.1, temperature=0.03), "standard_error=0.25",
                              _spread_table(tmp_path, None), samples=10)
    assert choice.fallback and choice.settings == {} and "no sample spread" in choice.note


def test_a_sample_group_of_the_sheet_predicts_the_standard_error_of_its_own_mean(tmp_path):
    from diskimpact.sheet import Row

    row = Row("temperature_sweep", "A_radius20_T0.03_v0.1", {"model": "A", "radius": 20, "temperature": 0.03,
                                                             "velocity": 0.1}, {"study": "temperature_sweep"},
              seeds=tuple(range(1, 11)), tolerance="standard_error=0.25")
    job = row.job(_spread_table(tmp_path, 0.01))
    assert job["tolerance"]["samples"] == 10 and job["scene"]["dt"] == 6.4e-3


def test_the_random_networks_calibration_covers_every_network_and_only_random_ones():
    """The committed table's A_random_R20 (network 1) chooses the step of a random disk of any
    network_seed and R >= 20; a triangular disk keeps A_R20's choice, a smaller random disk has none."""
    random = Scene(model="A", impact_velocity=0.01, radius=20, lattice="random", network_seed=4)
    choice = tolerance.choose(random, tolerance.parse_tolerance("1e-4"))
    assert choice.base == "A_random_R20" and not choice.fallback and choice.settings["dt"] > 0.0016
    triangular = tolerance.choose(random.with_(lattice="triangular", network_seed=1), tolerance.parse_tolerance("1e-4"))
    assert triangular.base == "A_R20"
    assert tolerance.choose(random.with_(radius=10), tolerance.parse_tolerance("1e-4")).fallback


def test_an_oblique_scene_is_calibrated_at_its_normal_speed(table):
    """A base is calibrated head-on: an oblique scene takes its step at v_n = |v| cos(psi). At
    |v| = 0.2c and 60 degrees v_n is 0.1c, where dt 0.0512 is off by 3e-3, so a bound of 1e-2 takes
    0.08 (1e-4 there); head-on at 0.2c is outside the calibrated velocities."""
    oblique = tolerance.choose(scene(impact_velocity=0.2, angle=60.0), "1e-2", table)
    assert oblique.calibrated_velocities == [0.1] and oblique.settings == {"dt": 0.08}
    assert tolerance.choose(scene(impact_velocity=0.2), "1e-2", table).fallback


def test_a_block_calibration_covers_other_block_sizes_and_softer_blocks_only(tmp_path):
    rows = [_row(v, dt, 1e-7, 0.1 if dt > 0.01 else 1.0, radius=4) | {"base": "A_block_R4",
                                                  "base_scene": json.dumps({"radius": 4, "target": "block",
                                                                            "target_stiffness": 2.0})}
            for v in (0.01, 0.1) for dt in (1.6e-3, 0.08)]
    table = _write(tmp_path / "calibration.csv", rows)
    block = dict(model="A", radius=4, impact_velocity=0.05, target="block")
    wide = tolerance.choose(Scene(**block, target_width=45.0, target_thickness=12.0, target_stiffness=0.5), "1e-3", table)
    assert wide.settings == {"dt": 0.08} and wide.base == "A_block_R4"
    assert tolerance.choose(Scene(**block, target_stiffness=3.0), "1e-3", table).fallback      # stiffer than calibrated
    assert tolerance.choose(Scene(**block | {"target": "held_block"}), "1e-3", table).fallback
    assert tolerance.choose(Scene(model="A", radius=4, impact_velocity=0.05), "1e-3", table).fallback   # the flat wall
