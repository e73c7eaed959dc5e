"""Figures 8 and 9 and their tables from a small synthetic calibration table (a toy model)."""

import csv
import json
import math

import pytest

from diskimpact import models
from diskimpact.analysis import calibration
from diskimpact.analysis.__main__ import main
from diskimpact.analysis.tables import read_csv
from diskimpact.calibration import COLUMNS, read_table


class ToyModel(models.Model):
    name = "CalToy"
    label = "toy model"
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
    for name in calibration.OUTPUTS:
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
    paper = [(r["ladder"], r["value"], r["impact_velocity"]) for r in rows if calibration.is_paper_row(r)]
    assert paper == [("dt", 0.01, 0.1), ("dt", 0.01, 0.3)]     # not toy_order 4 (at dt 0.04)
    row = rows[0] | {"settings": {"toy_order": 4}}
    assert calibration.is_paper_row(row)
    assert not calibration.is_paper_row(row | {"settings": {"integrator": "strang"}})


def test_speedup_is_paper_cost_over_cheapest_within_level(table):
    rows = {(r["temperature"], r["impact_velocity"], r["level"]): r
            for r in calibration.speedup_rows(read_table(table)) if not r["aggregate"]}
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
    lines = {(r["temperature"], r["level"]): r for r in calibration.speedup_rows(read_table(table)) if r["aggregate"]}
    assert set(lines) == {(0.0, 1e-3), (0.0, 1e-5)}          # T > 0 has no paper row: no line
    assert lines[(0.0, 1e-3)]["speedup_tunable"] == pytest.approx(math.sqrt(2.5 * 2.0))
    assert lines[(0.0, 1e-5)]["speedup_tunable"] == pytest.approx(math.sqrt(2.0 / 1.5 * 2.0 / 3.5))


def test_pareto_front_keeps_only_undominated_points():
    points = [(1, 5), (2, 3), (2, 4), (3, 3), (4, 1), (0.5, 10), (5, 0), (6, 0), (4, 1)]
    assert calibration.pareto_front(points) == [(0.5, 10), (1, 5), (2, 3), (4, 1), (5, 0)]
    assert calibration.pareto_front([]) == []


def test_pareto_panels_pick_representative_velocities_and_one_warm_panel(table):
    assert calibration.pareto_panels(read_table(table)) == [(0.0, 0.1), (0.0, 0.3), (0.05, 0.1)]
