"""Model B's poisson_ratio knob: its range, the plane-stress modes at another sigma (0.289, the
random network's), a run that takes it, and a calibration at 1/3 that does not cover it."""

import csv
import json
import math
from pathlib import Path
import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import jv

from diskimpact import defaults, hertz, models, tolerance
from diskimpact.calibration import COLUMNS
from diskimpact.cli import main
from diskimpact.modal import mode_tables, modes
from diskimpact.modal.modal_model import POISSON_RATIO_LIMITS
from diskimpact.record import load_record
from diskimpact.runner import run_impact
from diskimpact.scene import Scene, SceneError
from run_stubs import WouldRun

RANDOM_NETWORK = 0.289   # the random isotropic network's Poisson ratio (docs/models.md)
LATTICE = 1.0 / 3.0      # the triangular lattice's
CLI = Path(sys.prefix) / "bin" / "diskimpact"
COMMITTED_B = Path(__file__).resolve().parents[1] / "results" / "runs" / "cor_vs_velocity" / "B_modes437_T0_v0.1_s1.json"


# ---- the knob ---------------------------------------------------------------------------------

def test_poisson_ratio_knob_defaults_to_the_lattice_value():
    knob = models.get("B").knob("poisson_ratio")
    assert knob.default == defaults.POISSON_RATIO == LATTICE and knob.type is float and knob.unit == "1"
    assert (knob.minimum, knob.maximum) == POISSON_RATIO_LIMITS
    assert Scene(model="B", impact_velocity=0.1).poisson_ratio == LATTICE
    assert Scene(model="B", impact_velocity=0.1, poisson_ratio=RANDOM_NETWORK).poisson_ratio == RANDOM_NETWORK


@pytest.mark.parametrize("sigma", [-1.0, -0.51, 0.41, 0.5, 1.0, 2.0, math.nan])
def test_poisson_ratio_outside_its_limits_is_refused(sigma):
    with pytest.raises(SceneError, match=r"poisson_ratio \(model B\) must be"):
        Scene(model="B", impact_velocity=0.1, poisson_ratio=sigma)


def test_the_command_line_refuses_an_out_of_range_poisson_ratio_in_one_line(tmp_path):
    run = subprocess.run([str(CLI), "impact", "--model", "B", "--poisson-ratio", "2", "--velocity", "0.1"],
                         cwd=tmp_path, capture_output=True, text=True)
    lines = run.stderr.strip().splitlines()
    assert run.returncode == 2 and len(lines) == 1, run.stderr
    assert lines[0].startswith("diskimpact: error:") and "poisson_ratio (model B) must be in [-0.5, 0.4]" in lines[0]
    assert list(tmp_path.iterdir()) == []


def test_the_command_line_takes_the_random_networks_poisson_ratio(stubbed_runs):
    with pytest.raises(WouldRun):
        main(["impact", "--model", "B", "--modes", "40", "--poisson-ratio", str(RANDOM_NETWORK), "--velocity", "0.1"])


def test_the_velocity_limit_is_the_hertz_estimates_at_the_scenes_poisson_ratio():
    """The contact window's estimate ends where the Hertz work up to R/2 is M v^2 / 2 (M = pi)."""
    soft = hertz.quasistatic_velocity_limit(math.pi, 0.4)
    assert soft < 0.315 < hertz.quasistatic_velocity_limit(math.pi, LATTICE)
    Scene(model="B", impact_velocity=0.315)
    with pytest.raises(SceneError, match=f"must be below {soft:.3f} c"):
        Scene(model="B", impact_velocity=0.315, poisson_ratio=0.4)


# ---- the modes at sigma = 0.289 -----------------------------------------------------------------

@pytest.fixture(scope="module")
def table():
    """Every symmetric mode with n <= 6, kR <= 9 at the random network's sigma."""
    return modes.build_table(RANDOM_NETWORK, 6, 9.0)


def _field(one, x, y):
    """Cartesian displacement of the one-mode table `one` at points (x, y), phi from the downward vertical."""
    r, phi = np.hypot(x, y), np.arctan2(x, -y)
    u_r, u_phi = one.shapes(np.atleast_1d(r))
    n = one.n[0]
    ur, up = u_r[0] * np.cos(n * phi), u_phi[0] * np.sin(n * phi)
    return np.array([ur * np.sin(phi) + up * np.cos(phi), -ur * np.cos(phi) + up * np.sin(phi)])


def test_modes_at_another_sigma_solve_the_plane_stress_navier_equation(table):
    """mu lap u + (lambda' + mu) grad div u = -rho omega^2 u with the plane-stress moduli at
    sigma = 0.289 (Y = rho = 1: mu = 1/(2 (1 + sigma)), lambda' + mu = 1/(2 (1 - sigma))): the
    table's omega and its k'/k = sqrt(2/(1 - sigma)) are the continuum's at that sigma."""
    mu, bulk = 1 / (2 * (1 + RANDOM_NETWORK)), 1 / (2 * (1 - RANDOM_NETWORK))
    h = 3e-4
    chosen = [int(np.flatnonzero(table.n == n)[0]) for n in (0, 2, 5)] + [len(table) - 1]
    for index in chosen:
        one = table.subset([index])
        for x, y in ((0.3, -0.2), (-0.1, 0.5), (0.45, 0.4)):
            u = _field(one, x, y)
            fxp, fxm, fyp, fym = (_field(one, x + h, y), _field(one, x - h, y), _field(one, x, y + h),
                                  _field(one, x, y - h))
            lap = (fxp + fxm + fyp + fym - 4 * u) / h**2
            cross = (_field(one, x + h, y + h) - _field(one, x + h, y - h) - _field(one, x - h, y + h)
                     + _field(one, x - h, y - h)) / (4 * h * h)
            grad_div = np.array([(fxp[0] - 2 * u[0] + fxm[0]) / h**2 + cross[1],
                                 cross[0] + (fyp[1] - 2 * u[1] + fym[1]) / h**2])
            residual = mu * lap + bulk * grad_div + one.omega[0] ** 2 * u
            assert np.max(np.abs(residual)) < 1e-4 * one.omega[0] ** 2 * np.max(np.abs(u)) + 1e-9


def test_modes_at_another_sigma_leave_the_rim_traction_free(table):
    """sigma_rr = (u_r' + sigma (u_r + n u_phi) / r) / (1 - sigma^2) and
    sigma_rphi = (u_phi' + (-n u_r - u_phi) / r) / (2 (1 + sigma)) vanish at r = R (Y = 1)."""
    step, s = 1e-5, RANDOM_NETWORK
    u_r, u_phi = table.shapes(np.array([1.0 - step, 1.0, 1.0 + step]))
    n = table.n
    radial = ((u_r[:, 2] - u_r[:, 0]) / (2 * step) + s * (u_r[:, 1] + n * u_phi[:, 1])) / (1 - s**2)
    shear = ((u_phi[:, 2] - u_phi[:, 0]) / (2 * step) - n * u_r[:, 1] - u_phi[:, 1]) / (2 * (1 + s))
    scale = table.kr * np.max(np.hypot(*table.shapes(np.linspace(0.05, 1.0, 200))), axis=1)
    assert np.max(np.abs(radial) / scale) < 1e-7 and np.max(np.abs(shear) / scale) < 1e-7


def _breathing_roots(sigma, kr_max):
    """Roots of x J_0(x) = (1 - sigma) J_1(x): u_r = J_1(k r) with
    sigma_rr ~ u_r' + sigma u_r / r = k J_0(k R) - (1 - sigma) J_1(k R) / R = 0 (plane stress)."""
    def radial(x):
        return x * jv(0, x) - (1 - sigma) * jv(1, x)

    grid = np.arange(0.5, kr_max, 0.01)
    f = radial(grid)
    return np.array([brentq(radial, grid[i], grid[i + 1], xtol=1e-15)
                     for i in np.flatnonzero(np.sign(f[:-1]) != np.sign(f[1:]))])


def test_breathing_frequencies_follow_the_radial_equation_at_each_sigma(table):
    """The n = 0 modes: kR from x J_0(x) = (1 - sigma) J_1(x), omega = kR c_L with
    c_L = c / sqrt(1 - sigma^2); at 0.289 they differ from 1/3's by more than the tolerance."""
    lattice = modes.build_table(LATTICE, 0, 9.0)
    for sigma, modes_ in ((RANDOM_NETWORK, table), (LATTICE, lattice)):
        roots = _breathing_roots(sigma, 9.0)
        np.testing.assert_allclose(modes_.kr[modes_.n == 0], roots, rtol=1e-12)
        np.testing.assert_allclose(modes_.omega[modes_.n == 0], roots / math.sqrt(1 - sigma**2), rtol=1e-12)
    assert np.all(np.abs(table.omega[table.n == 0] / lattice.omega[lattice.n == 0] - 1) > 1e-3)


def _rayleigh_speed_ratio(sigma):
    """c_L / c_R of a plane-stress half plane: xi = c_R / c_T solves
    (2 - xi^2)^2 = 4 sqrt(1 - xi^2) sqrt(1 - kappa^2 xi^2), kappa = c_T / c_L = sqrt((1 - sigma)/2)."""
    kappa = math.sqrt((1 - sigma) / 2)
    xi = brentq(lambda v: (2 - v * v) ** 2 - 4 * math.sqrt(1 - v * v) * math.sqrt(1 - kappa**2 * v * v),
                1e-6, 1 - 1e-12, xtol=1e-15)
    return 1 / (kappa * xi)


@pytest.mark.parametrize("sigma", [RANDOM_NETWORK, LATTICE])
def test_high_orders_run_at_the_rayleigh_speed_of_their_sigma(sigma):
    """The lowest mode of order n is a rim wave: omega -> n c_R / R, so n / kR -> c_L / c_R as
    n grows, with a 1/n correction (the rim's curvature) that the two orders 80 and 160 remove
    (Richardson). c_L / c_R is 1.833 at 0.289 and 1.884 at 1/3, 2.7 % apart."""
    ratio = {n: n / modes.find_roots(n, 0.75 * n, sigma)[0] for n in (80, 160)}
    extrapolated = 2 * ratio[160] - ratio[80]
    assert extrapolated == pytest.approx(_rayleigh_speed_ratio(sigma), rel=2e-3)


# ---- a run at sigma = 0.289 ----------------------------------------------------------------------

def _scene(**changes):
    return Scene(**({"model": "B", "impact_velocity": 0.1, "modes": 40, "temperature": 0.01, "seed": 3}
                    | changes))


def test_a_run_at_another_sigma_differs_and_repeats_to_the_bit(tmp_path):
    record = run_impact(_scene(poisson_ratio=RANDOM_NETWORK), out=tmp_path / "b.json")
    again = run_impact(_scene(poisson_ratio=RANDOM_NETWORK))
    lattice = run_impact(_scene())
    assert (record.cor, record.steps, record.contact_time) == (again.cor, again.steps, again.contact_time)
    assert record.cor != lattice.cor and record.contact_time != lattice.contact_time
    assert record.params["poisson_ratio"] == record.settings["poisson_ratio"] == RANDOM_NETWORK
    assert lattice.settings["poisson_ratio"] == LATTICE
    # the contact window's Hertz estimate takes the same sigma
    assert record.settings["compression_estimate"] == pytest.approx(
        hertz.quasistatic_compression(0.1, math.pi, RANDOM_NETWORK), rel=1e-12)
    loaded = load_record(tmp_path / "b.json")
    assert loaded.params["poisson_ratio"] == RANDOM_NETWORK
    assert models.get("B").curve_label(loaded.curve_params) == "B 40 poisson_ratio=0.289"


def test_a_given_table_of_another_sigma_is_refused():
    table = mode_tables.select_modes(40, LATTICE)
    with pytest.raises(ValueError, match="sigma"):
        models.get("B").run(_scene(poisson_ratio=RANDOM_NETWORK), table=table)


def test_a_record_made_before_the_knob_loads_and_ran_the_default():
    record = load_record(COMMITTED_B)
    assert "poisson_ratio" not in record.params and record.settings["poisson_ratio"] == LATTICE
    assert Scene(**record.params).poisson_ratio == LATTICE
    assert models.get("B").curve_label(record.curve_params) == "B 437"


@pytest.mark.slow
def test_the_default_reruns_a_committed_record_to_the_bit():
    record = load_record(COMMITTED_B)
    again = run_impact(Scene(**record.params))
    for measure in ("cor", "steps", "contact_time", "max_compression", "max_force", "energy_drift",
                    "energy_drift_max"):
        assert getattr(again, measure) == getattr(record, measure), measure
    assert again.specific == record.specific


# ---- --tolerance --------------------------------------------------------------------------------

def _calibration_row(v, dt, error, seconds):
    """A model B calibration row made at the default sigma (its base scene names only modes)."""
    return {"base": "B_437", "model": "B", "base_scene": json.dumps({"modes": 437}), "ladder": "dt",
            "knob": "dt", "value": dt, "settings": json.dumps({"dt": dt}), "tunable": True,
            "temperature": 0.0, "impact_velocity": v, "samples": 1, "finished": 1, "status": "ok",
            "cor": 0.95, "cor_reference": 0.95, "cor_error": error, "contact_time_error": error,
            "max_force_error": error, "energy_excursion": 1e-8, "wall_seconds": seconds, "work": 437,
            "work_unit": "mode-steps", "steps": 1000, "reference": json.dumps({"dt": 3.125e-4})}


@pytest.fixture
def calibration(tmp_path):
    path = tmp_path / "calibration.csv"
    with path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        writer.writeheader()
        for v in (0.01, 0.1):
            for dt, error, seconds in ((5e-3, 1e-8, 1.0), (1e-2, 1e-7, 0.5)):
                row = _calibration_row(v, dt, error, seconds)
                writer.writerow({k: ("" if row.get(k) is None else row[k]) for k in COLUMNS})
    tolerance._table.cache_clear()
    yield path
    tolerance._table.cache_clear()


def test_a_calibration_at_one_third_does_not_cover_another_sigma(calibration, capsys):
    lattice = Scene(model="B", impact_velocity=0.05)
    assert tolerance.choose(lattice, "1e-5", calibration).settings == {"dt": 1e-2}
    other = Scene(model="B", impact_velocity=0.05, poisson_ratio=RANDOM_NETWORK)
    tuned, choice = tolerance.apply(other, "1e-5", (), calibration)
    assert choice.fallback and choice.settings == {} and tuned == other
    assert "B_437 is calibrated for other settings" in choice.note
    assert "paper's settings" in capsys.readouterr().err
