"""Figures 8 and 9 and their tables from a small synthetic calibration table (a toy model)."""

import csv
import json
import math
from pathlib import Path

import pytest
import yaml

from diskimpact import defaults, models, tolerance
from diskimpact.analysis import calibration_figures, calibration_tables
from diskimpact.analysis.__main__ import main
from diskimpact.csv_files import read_csv
from diskimpact.calibration import COLUMNS, read_table
from diskimpact.scene import Scene


class ToyModel(models.Model):
    name = "CalToy"
    label = "toy model"
    role = "toy"
    default_dt = 0.01
    default_wall_decay = 100.0
    knobs = (models.Knob("toy_order", 4, "", "2 or 4", int, minimum=2, maximum=4),)


# (ladder fixed settings, knob, value, tunable, T, v, status, cor_error, cor_error_se, wall_seconds)
ROWS = [
    ({}, "dt", 0.005, True, 0.0, 0.1, "ok", 1e-7, None, 4.0),
    ({}, "dt", 0.01, True, 0.0, 0.1, "ok", 2e-6, None, 2.0),       # the paper's settings
    ({}, "dt", 0.02, True, 0.0, 0.1, "ok", 5e-4, None, 1.0),
    ({}, "dt", 0.04, True, 0.0, 0.1, "unstable", None, None, None),
    ({}, "dt", 0.005, True, 0.0, 0.3, "ok", 2e-6, None, 4.0),
    ({}, "dt", 0.01, True, 0.0, 0.3, "ok", 2e-3, None, 2.0),
    ({}, "dt", 0.02, True, 0.0, 0.3, "ok", 5e-4, None, 1.0),       # within 1e-3 again, by chance
    ({}, "dt", 0.04, True, 0.0, 0.3, "not_over", None, None, None),
    ({}, "dt", 0.02, True, 0.05, 0.1, "ok", 1e-4, 5e-5, 1.1),      # T > 0: no paper dt in the ladder
    ({}, "dt", 0.04, True, 0.05, 0.1, "unstable", None, None, None),
    ({"toy_order": 2}, "dt", 0.01, True, 0.0, 0.1, "ok", 0.0, None, 1.5),
    ({"toy_order": 2}, "dt", 0.02, True, 0.0, 0.1, "ok", 8e-4, None, 0.8),
    ({"toy_order": 2}, "dt", 0.005, True, 0.0, 0.3, "ok", 1e-6, None, 3.5),  # a single value
    ({"dt": 0.04}, "toy_order", 2, False, 0.0, 0.1, "ok", 1e-6, None, 0.3),
    ({"dt": 0.04}, "toy_order", 4, False, 0.0, 0.1, "ok", 1e-7, None, 0.4),
]


def _table_row(fixed, knob, value, tunable, temperature, velocity, status, error, se, seconds):
    name = knob + "".join(f" {k}={v}" for k, v in sorted(fixed.items()))
    finished = 1 if status == "ok" else 0
    row = {"base": "toy", "model": "CalToy", "base_scene": "{}", "ladder": name, "knob": knob, "value": value,
           "settings": json.dumps(fixed | {knob: value}, sort_keys=True), "tunable": tunable,
           "temperature": temperature, "impact_velocity": velocity, "samples": 1, "finished": finished,
           "status": status, "cor_error": error, "cor_error_se": se, "wall_seconds": seconds,
           "reference": json.dumps(fixed | {"dt": 0.001}, sort_keys=True)}
    return {key: "" if row.get(key) is None else row[key] for key in COLUMNS}


@pytest.fixture(scope="module")
def toy_model():
    models.register(ToyModel())
    yield
    models.unregister(ToyModel.name)


@pytest.fixture(scope="module")
def table(tmp_path_factory, toy_model):
    path = tmp_path_factory.mktemp("calibration") / "calibration.csv"
    with path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(_table_row(*row) for row in ROWS)
    return path


@pytest.fixture(scope="module")
def outdir(table):
    out = table.parent / "figures"
    assert main(["calibration", str(table), str(out)]) == 0
    return out


@pytest.mark.slow
def test_command_writes_figures_and_tables(outdir):
    for name in calibration_figures.OUTPUTS:
        assert (outdir / name).stat().st_size > 0, name


@pytest.mark.slow
def test_stability_table_reports_boundary_and_accuracy_limits(outdir):
    got = {(r["ladder"], r["temperature"], r["impact_velocity"]): r for r in read_csv(outdir / "stability.csv")}
    assert set(got) == {("dt", 0.0, 0.1), ("dt", 0.0, 0.3), ("dt", 0.05, 0.1), ("dt toy_order=2", 0.0, 0.1),
                        ("dt toy_order=2", 0.0, 0.3)}
    columns = ("largest_stable_dt", "smallest_failing_dt", "largest_dt_within_1e-3", "largest_dt_within_1e-5")
    expected = {("dt", 0.0, 0.1): (0.02, 0.04, 0.02, 0.01),
                ("dt", 0.0, 0.3): (0.02, 0.04, 0.005, 0.005),   # 0.02 is within 1e-3, but 0.01 is not
                ("dt", 0.05, 0.1): (0.02, 0.04, 0.02, None),
                ("dt toy_order=2", 0.0, 0.1): (0.02, None, 0.02, 0.01),
                ("dt toy_order=2", 0.0, 0.3): (0.005, None, 0.005, 0.005)}
    for key, values in expected.items():
        assert tuple(got[key][c] for c in columns) == values, key


def test_paper_row_is_the_one_at_the_model_defaults(table):
    rows = read_table(table)
    paper = [(r["ladder"], r["value"], r["impact_velocity"]) for r in rows if calibration_tables.is_paper_row(r)]
    assert paper == [("dt", 0.01, 0.1), ("dt", 0.01, 0.3)]     # not toy_order 4 (at dt 0.04)
    row = rows[0] | {"settings": {"toy_order": 4}}
    assert calibration_tables.is_paper_row(row)
    assert not calibration_tables.is_paper_row(row | {"settings": {"integrator": "strang"}})


def test_speedup_is_paper_cost_over_cheapest_within_level(table):
    rows = {(r["temperature"], r["impact_velocity"], r["level"]): r
            for r in calibration_tables.speedup_rows(read_table(table)) if not r["aggregate"]}
    at = rows[(0.0, 0.1, 1e-3)]
    assert at["cheapest_tunable_settings"] == json.dumps({"dt": 0.02, "toy_order": 2}, sort_keys=True)
    assert at["paper_wall_seconds"] == 2.0
    assert at["speedup_tunable"] == pytest.approx(2.0 / 0.8)
    assert at["cheapest_ladder"] == "toy_order dt=0.04" and at["speedup"] == pytest.approx(2.0 / 0.3)
    assert rows[(0.0, 0.1, 1e-5)]["speedup_tunable"] == pytest.approx(2.0 / 1.5)   # an error of 0 counts
    assert rows[(0.0, 0.3, 1e-3)]["speedup_tunable"] == pytest.approx(2.0)
    assert rows[(0.0, 0.3, 1e-5)]["speedup_tunable"] == pytest.approx(2.0 / 3.5)
    warm = rows[(0.05, 0.1, 1e-3)]
    assert warm["cheapest_tunable_wall_seconds"] == 1.1 and warm["cheapest_tunable_cor_error_se"] == 5e-5
    assert warm["paper_wall_seconds"] is None and warm["speedup_tunable"] is None
    assert rows[(0.05, 0.1, 1e-5)]["cheapest_tunable_settings"] is None


def test_speedup_aggregate_is_geometric_mean_over_velocities(table):
    lines = {(r["temperature"], r["level"]): r for r in calibration_tables.speedup_rows(read_table(table)) if r["aggregate"]}
    assert set(lines) == {(0.0, 1e-3), (0.0, 1e-5)}          # T > 0 has no paper row: no line
    assert lines[(0.0, 1e-3)]["speedup_tunable"] == pytest.approx(math.sqrt(2.5 * 2.0))
    assert lines[(0.0, 1e-5)]["speedup_tunable"] == pytest.approx(math.sqrt(2.0 / 1.5 * 2.0 / 3.5))


def test_pareto_front_keeps_only_undominated_points():
    points = [(1, 5), (2, 3), (2, 4), (3, 3), (4, 1), (0.5, 10), (5, 0), (6, 0), (4, 1)]
    assert calibration_figures.pareto_front(points) == [(0.5, 10), (1, 5), (2, 3), (4, 1), (5, 0)]
    assert calibration_figures.pareto_front([]) == []


def test_pareto_panels_pick_representative_velocities_and_the_thermal_panel_its_nearest_point(table):
    rows = read_table(table)
    assert calibration_figures.pareto_panels(rows) == [(0.0, 0.1), (0.0, 0.3)]
    assert calibration_figures.thermal_panel(rows) == (0.05, 0.1)
    assert calibration_figures.thermal_panel([r for r in rows if r["temperature"] == 0]) is None


# ---- a thermal point's budget and paired.csv: model A at T > 0, sample means off by b (dt^2 - dt_ref^2)

def _thermal_row(v, dt, bias, se, std, seconds, temperature=0.03, status="ok", finished=3, reference=0.0032):
    shift = bias * (dt ** 2 - reference ** 2)
    row = {"base": "A_R20", "model": "A", "base_scene": json.dumps({"radius": 20}), "ladder": "dt", "knob": "dt",
           "value": dt, "settings": json.dumps({"dt": dt}), "tunable": True, "temperature": temperature,
           "impact_velocity": v, "samples": 3, "finished": finished if status == "ok" else 0, "status": status,
           "cor": 0.5 + shift, "cor_reference": 0.5, "cor_error": abs(shift), "cor_error_se": se, "cor_std": std,
           "contact_time_error": 1e-3, "max_force_error": 1e-3, "energy_excursion": 1e-4, "wall_seconds": seconds,
           "work": 1, "work_unit": "point-steps", "steps": 1, "reference": json.dumps({"dt": reference})}
    if status != "ok":
        row.update(cor=None, cor_error=None, cor_error_se=None, cor_std=None, wall_seconds=None)
    return row


@pytest.fixture
def thermal_table(tmp_path):
    """Two velocities: at 0.002c a resolved bias of 30 dt^2, the paired SE 1e-3 against a spread
    of 0.1 (0.012 of the unpaired SE); at 0.03c no bias, SE 0.005 against 0.006 (1.0 of it)."""
    rows = [_thermal_row(0.002, dt, 30.0, 1e-3, 0.1, seconds) for dt, seconds in
            ((0.0064, 12.0), (0.0128, 6.0), (0.0256, 3.0))]
    rows.append(_thermal_row(0.002, 0.0512, 30.0, None, None, None, status="unstable"))
    rows += [_thermal_row(0.03, dt, 0.0, 0.005, 0.006, seconds) for dt, seconds in ((0.0064, 8.0), (0.0128, 4.0))]
    path = tmp_path / "calibration.csv"
    with path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows({k: "" if row.get(k) is None else row[k] for k in COLUMNS} for row in rows)
    tolerance._table.cache_clear()
    return path


def test_step_options_bound_each_finished_step_and_price_the_reference_by_its_step(thermal_table):
    rows = read_table(thermal_table)
    options, spread = calibration_tables.step_options(rows, "A_R20", 0.03, 0.002)
    slope, upper = tolerance.bias_bound([r for r in rows if r["impact_velocity"] == 0.002], 2, 0.0032)
    assert spread == pytest.approx(0.1)
    assert [(o.dt, o.seconds) for o in options] == [(0.0064, 12.0), (0.0128, 6.0), (0.0256, 3.0),
                                                    (0.0032, pytest.approx(24.0))]    # 12 s x 0.0064 / 0.0032
    assert all(o.bias == pytest.approx(upper * o.dt ** 2) for o in options)
    weight = sum((dt ** 2 - 0.0032 ** 2) ** 2 / 1e-3 ** 2 for dt in (0.0064, 0.0128, 0.0256))
    assert (slope, upper) == pytest.approx((30.0, 30.0 + 2 / math.sqrt(weight)))   # an exact fit: chi^2 0


def test_budget_front_falls_as_cost_grows_and_no_point_beats_it():
    options = [calibration_tables.StepOption("dt", {"dt": dt}, dt, 30 * dt ** 2, 0.08 / dt)
               for dt in (0.0032, 0.0064, 0.0128, 0.0192, 0.0256, 0.0384)]
    points = calibration_tables.budget_points(options, 0.12, calibration_figures.SAMPLE_COUNTS)
    assert len(points) == len(options) * len(calibration_figures.SAMPLE_COUNTS)
    assert points[0][:2] == pytest.approx((25.0, 30 * 0.0032 ** 2 + 1.96 * 0.12))
    front = calibration_figures.pareto_front([(cost, error) for cost, error, _, _ in points])
    costs, errors = zip(*front)
    assert all(a < b for a, b in zip(costs, costs[1:])) and all(a > b for a, b in zip(errors, errors[1:]))
    for cost, error, _, _ in points:      # every point has a front point at most as dear and as wrong
        assert any(c <= cost and e <= error for c, e in front)


def test_least_rms_at_fixed_cost_is_the_step_where_the_bias_is_the_standard_error_over_sqrt_2p():
    # bias u dt^2, t(dt) = a / dt: at cost C, n = C dt / a and bias^2 + sigma^2 / n is least at
    # dt^5 = sigma^2 a / (4 u^2 C); u = a = sigma = 1 and C = 25000 put it at dt = 0.1, n = 2500,
    # where the bias 0.01 is half the standard error 0.02 (1 / sqrt(2 p), p = 2)
    options = [calibration_tables.StepOption("dt", {"dt": dt}, dt, dt ** 2, 1.0 / dt)
               for dt in (0.05, 0.07, 0.08, 0.09, 0.1, 0.11, 0.12, 0.15, 0.2)]
    best, samples, rms = calibration_tables.least_rms_at_cost(options, 1.0, 25000.0)
    assert (best.dt, samples) == (0.1, 2500)
    assert rms == pytest.approx(math.sqrt(1e-4 + 4e-4))
    brute = min((o.bias ** 2 + 1 / n, o.dt) for o in options for n in range(1, 3001) if n * o.seconds <= 25000)
    assert brute == (pytest.approx(rms ** 2), 0.1)
    # too little money for one sample at the dearest step: it still gets one
    best, samples, _ = calibration_tables.least_rms_at_cost(options[:1], 1.0, 1.0)
    assert samples == 1


def test_paired_ratio_is_the_paired_standard_error_over_the_unpaired_one():
    row = {"status": "ok", "finished": 4, "samples": 4, "cor_std": 0.1, "cor_error_se": 0.01}
    unpaired, ratio = calibration_tables.paired_ratio(row)
    assert unpaired == pytest.approx(math.sqrt(2) * 0.1 / 2)
    assert ratio == pytest.approx(0.01 / (math.sqrt(2) * 0.1 / 2))
    assert calibration_tables.paired_ratio(row | {"cor_std": 0.0}) == (None, None)
    assert calibration_tables.paired_ratio(row | {"status": "unstable", "finished": 3}) == (None, None)


def test_a_step_at_the_references_own_settings_is_told_apart():
    row = {"model": "B", "base_scene": {"modes": 437}, "knob": "dt", "settings": {"dt": 0.00125},
           "reference": {"dt": 0.00125, "integrator": "yoshida4"}}    # yoshida4: model B's default
    assert calibration_tables.is_reference_step(row)
    assert not calibration_tables.is_reference_step(row | {"settings": {"dt": 0.00125, "integrator": "strang"}})


def test_paired_table_gives_each_steps_ratio_and_per_point_the_median_bias_bound_and_choice(thermal_table):
    rows = read_table(thermal_table)
    lines = calibration_tables.paired_rows(rows, thermal_table)
    steps = [(l["impact_velocity"], l["dt"], l["ratio"]) for l in lines if not l["aggregate"]]
    slow, fast = (se / (math.sqrt(2) * std / math.sqrt(3)) for se, std in ((1e-3, 0.1), (0.005, 0.006)))
    assert steps == [(0.002, 0.0064, pytest.approx(slow)), (0.002, 0.0128, pytest.approx(slow)),
                     (0.002, 0.0256, pytest.approx(slow)),
                     (0.03, 0.0064, pytest.approx(fast)), (0.03, 0.0128, pytest.approx(fast))]
    summary = {l["impact_velocity"]: l for l in lines if l["aggregate"]}
    assert summary[0.002]["median_ratio"] == pytest.approx(slow) and summary[0.002]["order"] == 2
    fit = tolerance.bias_bound([r for r in rows if r["impact_velocity"] == 0.002], 2, 0.0032)
    assert (summary[0.002]["bias_slope"], summary[0.002]["bias_bound"]) == pytest.approx(fit)
    for v, line in summary.items():
        scene = Scene(model="A", radius=20, temperature=0.03, impact_velocity=v)
        choice = tolerance.choose(scene, calibration_tables.THERMAL_TOLERANCE, thermal_table,
                                  samples=defaults.SAMPLES_PER_STATE)
        assert json.loads(line["chosen_settings"]) == choice.settings and line["chosen_fallback"] == choice.fallback
        assert line["chosen_predicted_bias"] == choice.predicted_error


def test_thermal_tolerance_is_the_paper_profiles_where_it_sets_one():
    """The budget figure's tolerance is one --tolerance reads, and any relative tolerance the paper
    profile's samples use is the same; its sample count is the figure's."""
    config = yaml.safe_load((Path(__file__).resolve().parents[1] / "config.yaml").read_text())
    sweep = config["profiles"]["paper"]["temperature_sweep"]
    relative = {str(tolerance.parse_tolerance(f"{k}={v}")) for entry in sweep["models"]
                for k, v in ((entry.get("thermal") or {}).get("tolerance") or {}).items() if k == "standard_error"}
    assert tolerance.parse_tolerance(calibration_tables.THERMAL_TOLERANCE).relative
    assert relative <= {str(tolerance.parse_tolerance(calibration_tables.THERMAL_TOLERANCE))}
    assert sweep["samples"] == defaults.SAMPLES_PER_STATE


@pytest.mark.slow
def test_figure8_draws_a_thermal_budget_alone(thermal_table, tmp_path):
    rows = read_table(thermal_table)                 # T > 0 rows only: no T = 0 panel
    assert calibration_figures.pareto_panels(rows) == []
    assert calibration_figures.thermal_panel(rows) == (0.03, 0.002)
    calibration_figures.figure_pareto(rows, tmp_path / "fig8.png", thermal_table)
    assert (tmp_path / "fig8.png").stat().st_size > 0 and (tmp_path / "fig8.pdf").stat().st_size > 0
