"""Model B's integrators (symplectic compositions, RK4): order, energy conservation, failure
modes, the loop's pieces."""

from dataclasses import dataclass

import numpy as np
import pytest

from diskimpact.runner import run_impact
from diskimpact.errors import ContactNotOverError, InstabilityError
from diskimpact.modal import hamiltonian, integrate, mode_tables, modes
from diskimpact.scene import Scene

SIGMA = 1.0 / 3.0


@pytest.fixture(scope="module")
def system():
    table = mode_tables.select_modes(40, SIGMA)
    return hamiltonian.build_system(table, 500.0, 250.0, 0.8)


def _start(system, velocity=0.1, height=1.02):
    zeros = np.zeros(system.modes)
    return hamiltonian.State(height, -system.mass * velocity, zeros, zeros)


def _run(system, dt, duration, integrator):
    state = _start(system)
    for _ in range(int(round(duration / dt))):
        state = integrate.composition_step(state, dt, system, integrate.SCHEMES[integrator])
    return state


def _error(state, reference, system):
    return max(abs(state.y0 - reference.y0), abs(state.p0 - reference.p0) / system.mass,
               float(np.max(np.abs(state.q - reference.q))))


@pytest.fixture(scope="module")
def reference(system):
    """0.8 R/c into a v = 0.1 c contact, dt = 0.01/32."""
    return _run(system, 0.01 / 32, 0.8, "yoshida4")


@pytest.mark.parametrize("integrator, order", [("yoshida4", 4), ("strang", 2)])
def test_composition_error_scales_with_its_order(system, reference, integrator, order):
    errors = [_error(_run(system, dt, 0.8, integrator), reference, system)
              for dt in (0.01, 0.005, 0.0025)]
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


@pytest.mark.parametrize("integrator", ["yoshida4", "strang"])
def test_production_step_is_the_composition_step(system, integrator):
    """make_step (merged kicks, precomputed rotations) against composition_step, in contact."""
    rng = np.random.default_rng(11)
    q, p = rng.normal(0, 1e-4, system.modes), rng.normal(0, 1e-4, system.modes)
    state = hamiltonian.State(1.02, -system.mass * 0.1, q, p)
    wall = hamiltonian.wall_forces(state.y0, state.q, system)
    assert wall[1] > 0.1  # in contact
    stepped, wall_after = integrate.make_integrator_step(integrator, system, 5e-3)(state, wall)
    reference = integrate.composition_step(state, 5e-3, system, integrate.SCHEMES[integrator])
    assert stepped.y0 == pytest.approx(reference.y0, rel=1e-15)
    assert stepped.p0 == pytest.approx(reference.p0, rel=1e-14)
    for mine, theirs in ((stepped.q, reference.q), (stepped.p, reference.p)):
        np.testing.assert_allclose(mine, theirs, rtol=0, atol=1e-14 * np.max(np.abs(theirs)))
    expected = hamiltonian.wall_forces(stepped.y0, stepped.q, system)
    assert wall_after[0] == expected[0] and np.array_equal(wall_after[2], expected[2])


def test_series_sampled_at_start_every_interval_and_end(system):
    trajectory = integrate.run_impact_dynamics(system, _start(system), 5e-3,
                                               1e-6 * 0.5 * system.mass * 0.1**2, sample_every=7)
    steps = np.round(trajectory.series["time"] / 5e-3).astype(int)
    assert steps[-1] == trajectory.steps and trajectory.steps % 7 != 0
    np.testing.assert_array_equal(steps[:-1], 7 * np.arange(len(steps) - 1))
    assert set(trajectory.series) == set(integrate.SERIES)


def test_step_budget_raises_contact_not_over(system):
    with pytest.raises(ContactNotOverError, match="contact not over after 50 steps"):
        integrate.run_impact_dynamics(system, _start(system), 5e-3, 1e-8, max_steps=50)


def test_energy_guard_raises_on_drift(system):
    with pytest.raises(InstabilityError, match="energy drift .* exceeds the bound 1e-12"):
        integrate.run_impact_dynamics(system, _start(system), 5e-3, 1e-8, drift_bound=1e-12)


@dataclass(frozen=True)
class ToyWall:
    """A modal system with another wall coupling: heights y0 + offset + W Q at a few points."""

    omega: np.ndarray
    modal_mass: np.ndarray
    mass: float
    rim_matrix: np.ndarray  # W (points x modes)
    offset: np.ndarray      # heights of the undeformed points above y0
    wall_decay: float = 200.0
    wall_strength: float = 0.05


def toy_wall_forces(y0, q, toy):
    """(V, -dV/dy0, -dV/dQ, edge share) of V = V0 sum exp(-a (y0 + offset + W Q))."""
    density = np.exp(-toy.wall_decay * (y0 + toy.offset + toy.rim_matrix @ q))
    energy = toy.wall_strength * float(density.sum())
    force_q = toy.wall_decay * toy.wall_strength * (toy.rim_matrix.T @ density)
    return energy, toy.wall_decay * energy, force_q, 0.0


@pytest.fixture(scope="module")
def toy():
    rng = np.random.default_rng(2)
    modes_, points = 12, 5
    return ToyWall(omega=rng.uniform(1.0, 20.0, modes_), modal_mass=rng.uniform(0.5, 2.0, modes_),
                   mass=3.0, rim_matrix=rng.normal(0, 0.1, (points, modes_)),
                   offset=rng.uniform(0.0, 0.02, points))


def test_toy_wall_coupling_runs_through_the_same_loop(toy):
    """Another wall_forces and system, the unchanged make_step, run_until and observers."""
    state = hamiltonian.State(0.05, -toy.mass * 0.1, np.zeros(12), np.zeros(12))
    wall = toy_wall_forces(state.y0, state.q, toy)
    energy0 = integrate.total_energy(state, wall, toy)
    guard, extremes = integrate.EnergyGuard(toy, energy0, 1e-5, 1e-3), integrate.Extremes()
    stop = 1e-9 * energy0
    steps, final, final_wall = integrate.run_until(
        state, wall, integrate.make_step(toy, 1e-3, wall_forces=toy_wall_forces),
        integrate.contact_over(stop),
        (guard.observe, extremes.observe, integrate.StepBudget(10**5, 1e-3, "toy").observe))
    assert final.p0 > 0 and final_wall[0] <= stop
    assert extremes.max_force > 10 * toy_wall_forces(0.05, np.zeros(12), toy)[1]
    assert abs(guard.drift) < 1e-10 and guard.max_drift < 1e-8  # H conserved
    assert hamiltonian.internal_energy(final.q, final.p, toy) > 1e-3 * energy0  # modes excited
    again = state
    for _ in range(steps):
        again = integrate.composition_step(again, 1e-3, toy, wall_forces=toy_wall_forces)
    assert again.p0 == pytest.approx(final.p0, rel=1e-10)


@pytest.mark.parametrize("velocity", [0.1, 0.01])
def test_energy_conserved_over_whole_impact_437_modes(velocity):
    record = run_impact(Scene(model="B", impact_velocity=velocity, modes=437))
    assert abs(record.energy_drift) <= 1e-6
    assert record.energy_drift_max <= 1e-6


@pytest.mark.parametrize("velocity, during_contact", [(0.2, 1e-4), (0.003, 1e-6)])
def test_energy_conserved_over_whole_impact_few_modes(velocity, during_contact):
    """After contact the error is back to ~1e-10; during a v = 0.2 c contact it reaches 2e-5."""
    record = run_impact(Scene(model="B", impact_velocity=velocity, modes=40))
    assert abs(record.energy_drift) <= 1e-8
    assert record.energy_drift_max <= during_contact


def test_too_large_time_step_raises_instability():
    with pytest.raises(InstabilityError, match="unstable"):
        run_impact(Scene(model="B", impact_velocity=0.2, modes=40, dt=0.05))


def test_tight_drift_bound_raises_instability():
    with pytest.raises(InstabilityError, match="energy drift"):
        run_impact(Scene(model="B", impact_velocity=0.2, modes=40, energy_drift_bound=1e-9))


def test_step_budget_exhausted_raises_contact_not_over():
    with pytest.raises(ContactNotOverError, match="not over"):
        run_impact(Scene(model="B", impact_velocity=0.1, modes=40, max_steps=300))


def test_every_integrator_knob_value_has_a_stepper():
    from diskimpact.modal.schemes import INTEGRATORS

    assert set(integrate.STEPPERS) == set(INTEGRATORS)
    with pytest.raises(ValueError, match="integrator must be one of"):
        integrate.make_integrator_step("euler", None, 0.01)


def _run_stepper(integrator, system, dt, duration, state):
    step = integrate.make_integrator_step(integrator, system, dt)
    wall = hamiltonian.wall_forces(state.y0, state.q, system)
    for _ in range(int(round(duration / dt))):
        state, wall = step(state, wall)
    return state


def test_rk4_error_scales_with_fourth_order():
    """0.8 R/c of a contact (a = 100/R: the paper's a = 500/R is still pre-asymptotic here,
    halving dt there gives ratios ~30 at dt = 0.01 .. 0.0025, ~19 at 3e-4), against yoshida4
    at dt/64: the error falls 16-fold a halving."""
    soft = hamiltonian.build_system(mode_tables.select_modes(40, SIGMA), 100.0, 50.0, 0.8)
    start = _start(soft, height=1.1)
    reference = _run_stepper("yoshida4", soft, 0.02 / 64, 0.8, start)
    errors = [_error(_run_stepper("rk4", soft, dt, 0.8, start), reference, soft) for dt in (0.02, 0.01, 0.005)]
    assert reference.p0 > start.p0 + 0.01 * soft.mass  # the wall has pushed
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all(np.abs(ratios / 16 - 1) < 0.1), ratios


def test_rk4_cor_agrees_with_yoshida4_at_small_dt():
    scene = Scene(model="B", impact_velocity=0.1, modes=40, dt=1e-3)
    yoshida, rk4 = run_impact(scene), run_impact(scene.with_(integrator="rk4"))
    assert rk4.cor == pytest.approx(yoshida.cor, abs=1e-8)
    assert rk4.steps == yoshida.steps and abs(rk4.energy_drift) < 1e-8


def _rk4_gain(x):
    """|R(i x)| of RK4 on an oscillator, x = omega dt: R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24."""
    z = 1j * x
    return abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)


def test_rk4_refuses_a_step_past_the_fastest_modes_limit(system):
    limit = integrate.RK4_STABILITY / np.max(system.omega)
    assert _rk4_gain(1.001 * integrate.RK4_STABILITY) > 1 >= _rk4_gain(0.999 * integrate.RK4_STABILITY)
    with pytest.raises(InstabilityError, match="past the stability limit"):
        integrate.make_rk4_step(system, 1.001 * limit)
    rng = np.random.default_rng(4)
    state = hamiltonian.State(5.0, 0.0, rng.normal(0, 1e-3, system.modes), rng.normal(0, 1e-3, system.modes))
    later = _run_stepper("rk4", system, 0.999 * limit, 300 * limit, state)  # out of contact
    before, after = (hamiltonian.internal_energy(s.q, s.p, system) for s in (state, later))
    assert 0 < after <= before  # bounded (RK4 damps), where a step past the limit grows


def test_rk4_past_its_limit_stops_with_instability_not_a_cor():
    with pytest.raises(InstabilityError, match="past the stability limit"):
        run_impact(Scene(model="B", impact_velocity=0.1, modes=437, dt=0.1, integrator="rk4"))
    # below the modes' limit (omega_max dt = 0.27) but past the wall's: the guard stops it
    with pytest.raises(InstabilityError, match="unstable"):
        run_impact(Scene(model="B", impact_velocity=0.2, modes=40, dt=0.03, integrator="rk4"))
