"""Model B impacts end to end: the record, the series, Hertz at low v, finite temperature."""

import json
import math

import numpy as np
import pytest

from diskimpact import hertz
from diskimpact.runner import run_impact
from diskimpact.modal import hamiltonian, mode_tables, modes, thermal
from diskimpact.record import REQUIRED_KEYS, load_record
from diskimpact.scene import Scene, SceneError

SIGMA = 1.0 / 3.0


@pytest.fixture(scope="module")
def impact_437(tmp_path_factory):
    prefix = tmp_path_factory.mktemp("modal") / "impact"
    record = run_impact(Scene(model="B", impact_velocity=0.01, modes=437), out=prefix.with_suffix(".json"))
    return record, prefix


def test_record_has_shared_schema(impact_437):
    record, prefix = impact_437
    data = json.loads(record.to_json())
    assert all(key in data for key in REQUIRED_KEYS)
    assert record.model == "B" and "contact_time_lattice" not in record.results
    assert record.settings["mode_count"] == 424 and record.settings["n_max"] == 30
    assert record.settings["gap"] > 0 and record.settings["quadrature_points"] > 10
    assert 0.9 < record.cor < 1.0
    assert record.contact_time > 0 and record.max_force > 0 and record.steps > 0
    assert load_record(prefix.with_suffix(".json")).cor == record.cor


def test_series_file_written_with_units(impact_437):
    record, prefix = impact_437
    assert record.outputs == {"series": prefix.name + ".npz", "final_data": prefix.name + ".final.data"}
    with np.load(prefix.with_name(prefix.name + ".npz")) as series:
        for name in ("time", "compression", "force", "energy", "velocity", "indentation", "rim_gap"):
            assert series[name].shape == series["time"].shape
        assert series["velocity"][0] == pytest.approx(-1.0)
        assert series["velocity"][-1] == pytest.approx(record.cor)
        assert np.max(series["force"]) <= record.max_force
        # h = R - y0 = indentation - rim height at the contact point
        np.testing.assert_allclose(series["compression"], series["indentation"] - series["rim_gap"],
                                   atol=2e-3)


def test_start_gap_makes_wall_energy_negligible():
    scene = Scene(model="B", impact_velocity=0.05, modes=40)
    record = run_impact(scene)
    table = mode_tables.select_modes(40, SIGMA)
    system = hamiltonian.build_system(table, scene.wall_decay, scene.wall_strength,
                                      record.settings["window_half_width"])
    start = hamiltonian.wall_energy(record.settings["start_height"], np.zeros(40), system)
    kinetic = 0.5 * system.mass * scene.impact_velocity**2
    assert start / kinetic == pytest.approx(scene.gap_tolerance, rel=1e-9)


def test_cor_below_one_and_falls_with_velocity():
    cors = [run_impact(Scene(model="B", impact_velocity=v, modes=60)).cor for v in (0.01, 0.1, 0.2)]
    assert 1.0 > cors[0] > cors[1] > cors[2] > 0.8


def _peak_ratio(velocity, wall_decay=None, modes_=437):
    """Indentation -u_r(R, 0) at the peak force over the seed's Hertz compression at that force."""
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as scratch:
        prefix = Path(scratch) / "s"
        run_impact(Scene(model="B", impact_velocity=velocity, modes=modes_, wall_decay=wall_decay),
                   out=prefix.with_suffix(".json"))
        with np.load(prefix.with_name("s.npz")) as series:
            force, indentation = series["force"], series["indentation"]
    peak = int(np.argmax(force))
    return indentation[peak] / hertz.hertz_compression(force[peak], SIGMA)


def test_indentation_near_seed_hertz_law_at_peak():
    """v = 0.01 c, 437 modes: -u_r(R,0) is 0.82 of the seed's Hertz h at the peak force.

    The seed's law lacks a factor 1 - sigma^2 = 8/9 against Johnson's cylinder result
    (h = F (1 - sigma^2) / (pi Y) (ln(...) - 1)); with it the ratio is 0.93. Tolerances: 25 %
    against the seed's form, 10 % against the corrected one.
    """
    ratio = _peak_ratio(0.01)
    assert abs(ratio - 1) < 0.25
    assert abs(ratio / (1 - SIGMA**2) - 1) < 0.10


def test_stiffer_wall_moves_indentation_toward_hertz():
    """At v = 0.003 c the a = 500/R wall is as soft as the disk and spreads the load; a = 2000/R less."""
    soft, stiff = _peak_ratio(0.003), _peak_ratio(0.003, wall_decay=2000.0)
    assert stiff > soft + 0.05
    assert abs(stiff / (1 - SIGMA**2) - 1) < 0.10


def test_thermal_modes_have_equipartition_energy():
    table = mode_tables.select_modes(60, SIGMA)
    system = hamiltonian.build_system(table, 500.0, 250.0, 0.5)
    q, p = thermal.thermal_modes(0.03, system, seed=7)
    energy = thermal.thermal_energy(0.03, system.mass)
    assert energy == pytest.approx(0.03 * math.pi / thermal.MODEL_A_POINTS)
    np.testing.assert_allclose(hamiltonian.mode_energies(q, p, system), energy, rtol=1e-12)
    q2, _ = thermal.thermal_modes(0.03, system, seed=8)
    assert not np.allclose(q, q2)
    assert np.all(thermal.thermal_modes(0.0, system, seed=7)[0] == 0)


def test_same_seed_same_result_at_finite_temperature():
    scene = Scene(model="B", impact_velocity=0.05, modes=60, temperature=0.02, seed=11)
    first, again = run_impact(scene), run_impact(scene)
    other = run_impact(scene.with_(seed=12))
    assert first.cor == again.cor and first.steps == again.steps
    assert other.cor != first.cor
    assert first.settings["thermal_energy_per_mode"] == pytest.approx(0.02 * math.pi / 1459)


def test_model_a_knob_rejected():
    with pytest.raises(SceneError, match="model B has no setting 'radius'"):
        Scene(model="B", impact_velocity=0.1, radius=20)


def test_unsupported_mode_count_rejected_before_the_run():
    with pytest.raises(SceneError, match="modes"):
        Scene(model="B", impact_velocity=0.1, modes=10**6)


def test_thermal_contact_ends_only_back_at_the_start_height(tmp_path):
    record = run_impact(Scene(model="B", modes=60, impact_velocity=0.005, temperature=0.02, seed=2),
                        out=tmp_path / "hot.json")
    series = np.load(tmp_path / record.outputs["series"])
    assert series["compression"][-1] <= series["compression"][0] + 1e-12


# COR of v = 0.1 c, 437 modes, computed with the int knob integrator_order (4, 2) before it
# became the str knob integrator: the same steps, so the same numbers (bit-identical on the
# machine that made them; the tolerance leaves room for another BLAS's last digits)
COR_BEFORE_KNOB = {("yoshida4", 0.01): 0.9491470157673287, ("strang", 0.01): 0.9490963966158474,
                   ("yoshida4", 0.02): 0.9491274709448909, ("strang", 0.02): 0.9490281946064425}


@pytest.mark.parametrize("integrator, dt", sorted(COR_BEFORE_KNOB))
def test_integrator_knob_keeps_the_cor_of_integrator_order(integrator, dt):
    record = run_impact(Scene(model="B", impact_velocity=0.1, modes=437, dt=dt, integrator=integrator))
    assert record.cor == pytest.approx(COR_BEFORE_KNOB[integrator, dt], rel=1e-12, abs=0)


def test_integrator_knob_names_its_scheme_in_the_record():
    from diskimpact.modal.schemes import INTEGRATORS

    record = run_impact(Scene(model="B", impact_velocity=0.1, modes=40, integrator="strang"))
    assert record.settings["integrator"] == INTEGRATORS["strang"]
    assert record.params["integrator"] == "strang"
    assert Scene(model="B", impact_velocity=0.1).integrator == "yoshida4"


def test_unknown_integrator_rejected_before_the_run():
    with pytest.raises(SceneError, match="integrator .*must be one of yoshida4, strang"):
        Scene(model="B", impact_velocity=0.1, integrator="euler")
    with pytest.raises(SceneError, match="no setting 'integrator_order'"):
        Scene(model="B", impact_velocity=0.1, integrator_order=4)
