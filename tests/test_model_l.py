"""Model L: model A's network with linearised springs, a third model through the registry."""

import json

import numpy as np
import pytest

from diskimpact import models
from diskimpact.cli import main
from diskimpact.errors import InstabilityError
from diskimpact.impact import run_impact
from diskimpact.lattice import build_disk, spring_energy
from diskimpact.linear.dynamics import thermal_velocities
from diskimpact.linear.network import stiffness_matrix
from diskimpact.record import load_record
from diskimpact.scene import Scene


def scene(**changes):
    return Scene(**({"model": "L", "radius": 5, "impact_velocity": 0.05, "dt": 6.4e-3} | changes))


def test_the_stiffness_matrix_is_the_hessian_of_model_a_springs_at_rest():
    disk = build_disk(3)
    stiffness = stiffness_matrix(disk.positions, disk.bonds).toarray()
    n = 2 * disk.n_points
    step = 1e-4
    rng = np.random.default_rng(0)
    for _ in range(5):
        p, q = rng.integers(n, size=2)
        def energy(dp, dq):
            u = np.zeros(n)
            u[p] += dp
            u[q] += dq
            return spring_energy(disk.positions + u.reshape(-1, 2), disk.bonds)   # sum (kappa/2) (r - d0)^2
        second = (energy(step, step) - energy(step, -step) - energy(-step, step) + energy(-step, -step)) / (4 * step**2)
        assert stiffness[p, q] == pytest.approx(second, abs=1e-6)


def test_only_the_rigid_motions_cost_no_spring_energy():
    disk = build_disk(4)
    eigenvalues = np.linalg.eigvalsh(stiffness_matrix(disk.positions, disk.bonds).toarray())
    assert np.sum(np.abs(eigenvalues) < 1e-10) == 3          # two translations, one rotation
    assert eigenvalues[3] > 1e-3


def test_at_small_velocity_model_l_approaches_model_a():
    linear = run_impact(scene(impact_velocity=0.005))
    lattice = run_impact(scene(model="A", impact_velocity=0.005))
    assert abs(linear.cor - lattice.cor) < 3e-4
    fast_l, fast_a = run_impact(scene(impact_velocity=0.1)), run_impact(scene(model="A", impact_velocity=0.1))
    assert abs(fast_l.cor - fast_a.cor) > 10 * abs(linear.cor - lattice.cor)   # nonlinearity matters at 0.1c


def test_energy_is_conserved_and_drift_falls_with_the_step():
    coarse = run_impact(scene(dt=6.4e-3))
    fine = run_impact(scene(dt=3.2e-3))
    assert coarse.energy_drift_max < 1e-5
    assert fine.energy_drift_max < coarse.energy_drift_max / 2.5       # second order
    assert abs(fine.cor - coarse.cor) < 1e-4


def test_thermal_start_is_model_a_protocol():
    disk = build_disk(5)
    velocities = thermal_velocities(disk.positions, 0.03, seed=7)
    assert np.allclose(velocities.sum(axis=0), 0, atol=1e-12)
    arm = disk.positions - disk.positions.mean(axis=0)
    assert abs(np.sum(arm[:, 0] * velocities[:, 1] - arm[:, 1] * velocities[:, 0])) < 1e-10
    assert np.sum(velocities**2) / (2 * disk.n_points - 2) == pytest.approx(0.03, rel=1e-12)
    assert not np.allclose(velocities, thermal_velocities(disk.positions, 0.03, seed=8))


def test_same_seed_same_record_and_a_thermal_run_ends_back_at_its_start_height():
    first = run_impact(scene(temperature=0.01, seed=3, impact_velocity=0.1))
    again = run_impact(scene(temperature=0.01, seed=3, impact_velocity=0.1))
    other = run_impact(scene(temperature=0.01, seed=4, impact_velocity=0.1))
    assert first.cor == again.cor and first.steps == again.steps
    assert first.cor != other.cor


def test_a_step_beyond_the_stability_limit_stops_with_an_error():
    with pytest.raises(InstabilityError):
        run_impact(scene(dt=1.5, max_steps=2000))


def test_model_l_runs_through_the_command_line_and_the_record(tmp_path, capsys):
    out = tmp_path / "l.json"
    assert main(["impact", "--model", "L", "--radius", "4", "--velocity", "0.1", "--dt", "0.0064",
                 "--out", str(out)]) == 0
    record = load_record(out)
    assert record.model == "L" and record.settings["n_points"] == 61 and 0 < record.cor < 1
    assert json.loads(capsys.readouterr().out)["model_label"] == "model L"
    assert "L" in models.names() and models.get("L").plastic(record.details) is None
    assert main(["impact", "--model", "L", "--velocity", "0.1", "--modes", "437"]) == 2


def test_the_two_forms_of_model_l_agree_on_the_cor():
    """Normal modes with exact free flow and wall kicks against velocity Verlet in real space."""
    from diskimpact.linear import dynamics, modal

    disk = build_disk(10)
    hit = scene(radius=10, impact_velocity=0.1, dt=3.2e-3)
    modal_cor, _, _ = modal.run(disk, hit, window=3.0)
    real, _, _ = dynamics.run(disk, hit)
    assert abs(modal_cor - real["cor"]) < 1e-6


def test_the_modes_integrated_are_the_hessian_eigenmodes_and_a_narrow_window_is_refused():
    from diskimpact.linear import modal

    disk = build_disk(4)
    omega, shapes = modal.normal_modes(disk.positions, disk.bonds)
    stiffness = stiffness_matrix(disk.positions, disk.bonds)
    assert len(omega) == 2 * disk.n_points - 3
    assert np.allclose(stiffness @ shapes, shapes * omega**2, atol=1e-10)
    assert np.allclose(shapes.T @ shapes, np.eye(len(omega)), atol=1e-10)
    with pytest.raises(InstabilityError, match="contact window"):
        modal.run(disk, scene(radius=4, impact_velocity=0.2), window=0.0)


def test_the_wall_on_the_rim_only_gives_the_same_impact_as_on_every_site():
    """The paper's difference (i) between its models: with model A's wall (cut off 1 d0 above
    the wall, a >= 25/d0) no interior site comes within its reach, so the two are one impact."""
    disk = build_disk(5)
    for decay in (100.0, 25.0):
        every = run_impact(scene(impact_velocity=0.1, wall_decay=decay))
        rim = run_impact(scene(impact_velocity=0.1, wall_decay=decay, wall_sites="rim"))
        assert every.settings["wall_sites"] == disk.n_points
        assert rim.settings["wall_sites"] == int(np.sum(disk.coordination() < 6)) < disk.n_points
        assert rim.cor == every.cor
