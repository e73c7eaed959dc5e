"""Model B's symplectic integrator: order, energy conservation, failure modes."""

import numpy as np
import pytest

import diskimpact.modal as modal
from diskimpact.errors import ContactNotOverError, InstabilityError
from diskimpact.modal import hamiltonian, integrate, modes
from diskimpact.scene import Scene

SIGMA = 1.0 / 3.0


@pytest.fixture(scope="module")
def system():
    table = modes.select_modes(40, SIGMA)
    return hamiltonian.build_system(table, 500.0, 250.0, 0.8)


def _start(system, velocity=0.1, height=1.02):
    zeros = np.zeros(system.modes)
    return hamiltonian.State(height, -system.mass * velocity, zeros, zeros)


def _run(system, dt, duration, order):
    state = _start(system)
    for _ in range(int(round(duration / dt))):
        state = integrate.composition_step(state, dt, system, integrate.SCHEMES[order])
    return state


def _error(state, reference, system):
    return max(abs(state.y0 - reference.y0), abs(state.p0 - reference.p0) / system.mass,
               float(np.max(np.abs(state.q - reference.q))))


@pytest.fixture(scope="module")
def reference(system):
    """0.8 R/c into a v = 0.1 c contact, dt = 0.01/32."""
    return _run(system, 0.01 / 32, 0.8, order=4)


@pytest.mark.parametrize("order", [4, 2])
def test_composition_error_scales_with_its_order(system, reference, order):
    errors = [_error(_run(system, dt, 0.8, order), reference, system) for dt in (0.01, 0.005, 0.0025)]
    slopes = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(slopes > order - 0.3), slopes
    assert np.all(slopes < order + 0.5), slopes


def test_free_flow_is_exact_harmonic_motion(system):
    rng = np.random.default_rng(5)
    q, p = rng.normal(0, 1e-3, system.modes), rng.normal(0, 1e-3, system.modes)
    state = hamiltonian.State(2.0, -0.3, q, p)
    later = integrate.free_flow(integrate.free_flow(state, 0.3, system), 0.45, system)
    direct = integrate.free_flow(state, 0.75, system)
    np.testing.assert_allclose(later.q, direct.q, atol=1e-15)
    assert hamiltonian.internal_energy(direct.q, direct.p, system) == pytest.approx(
        hamiltonian.internal_energy(state.q, state.p, system), rel=1e-13)
    assert direct.y0 == pytest.approx(2.0 - 0.75 * 0.3 / system.mass, rel=1e-15)


def test_production_loop_matches_pure_steps(system):
    state = _start(system)
    stop = 1e-6 * 0.5 * system.mass * 0.1**2
    trajectory = integrate.run_impact_dynamics(system, state, 5e-3, stop, sample_every=7)
    for _ in range(trajectory.steps):
        state = integrate.composition_step(state, 5e-3, system)
    assert trajectory.final.y0 == pytest.approx(state.y0, abs=1e-12)
    assert trajectory.final.p0 == pytest.approx(state.p0, abs=1e-12)
    np.testing.assert_allclose(trajectory.final.q, state.q, atol=1e-12)
    assert trajectory.series["time"][-1] == pytest.approx(trajectory.steps * 5e-3)


@pytest.mark.parametrize("velocity", [0.1, 0.01])
def test_energy_conserved_over_whole_impact_437_modes(velocity):
    record = modal.run_impact(Scene(model="B", impact_velocity=velocity, modes=437))
    assert abs(record.energy_drift) <= 1e-6
    assert record.energy_drift_max <= 1e-6


@pytest.mark.parametrize("velocity, during_contact", [(0.2, 1e-4), (0.003, 1e-6)])
def test_energy_conserved_over_whole_impact_few_modes(velocity, during_contact):
    """After contact the error is back to ~1e-10; during a v = 0.2 c contact it reaches 2e-5."""
    record = modal.run_impact(Scene(model="B", impact_velocity=velocity, modes=40))
    assert abs(record.energy_drift) <= 1e-8
    assert record.energy_drift_max <= during_contact


def test_too_large_time_step_raises_instability():
    with pytest.raises(InstabilityError, match="unstable"):
        modal.run_impact(Scene(model="B", impact_velocity=0.2, modes=40, dt=0.05))


def test_tight_drift_bound_raises_instability():
    with pytest.raises(InstabilityError, match="energy drift"):
        modal.run_impact(Scene(model="B", impact_velocity=0.2, modes=40, energy_drift_bound=1e-9))


def test_step_budget_exhausted_raises_contact_not_over():
    with pytest.raises(ContactNotOverError, match="not over"):
        modal.run_impact(Scene(model="B", impact_velocity=0.1, modes=40, max_steps=300))
