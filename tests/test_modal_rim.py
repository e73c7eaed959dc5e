"""Rim height, wall energy and forces, and the convergence of the rim quadrature."""

import numpy as np
import pytest

from diskimpact.runner import run_impact
from diskimpact.modal import hamiltonian, integrate, mode_tables, modes, rim
from diskimpact.scene import Scene

SIGMA = 1.0 / 3.0
WALL_DECAY, WALL_STRENGTH = 500.0, 250.0


@pytest.fixture(scope="module")
def table():
    return mode_tables.select_modes(60, SIGMA)


@pytest.fixture(scope="module")
def contact_state(table):
    """A state near maximum compression of a v = 0.1 c impact (pure steps)."""
    system = hamiltonian.build_system(table, WALL_DECAY, WALL_STRENGTH, 1.0)
    state = hamiltonian.State(1.03, -system.mass * 0.1, np.zeros(len(table)), np.zeros(len(table)))
    while state.p0 < 0:  # run to the turning point of the centre of mass
        state = integrate.composition_step(state, 5e-3, system)
    assert hamiltonian.wall_forces(state.y0, state.q, system)[1] > 0.1
    return state


def test_rim_height_from_displacement_field(table):
    """y(phi) = y0 - (R + u_r) cos phi + u_phi sin phi with u from the mode shapes."""
    system = hamiltonian.build_system(table, WALL_DECAY, WALL_STRENGTH, 0.7)
    q = np.random.default_rng(3).normal(0, 1e-3, len(table))
    phi = system.quadrature.phi
    u_r = (q * table.rim_radial) @ np.cos(np.outer(table.n, phi))
    u_phi = (q * table.rim_tangential) @ np.sin(np.outer(table.n, phi))
    expected = 0.9 - (1.0 + u_r) * np.cos(phi) + u_phi * np.sin(phi)
    np.testing.assert_allclose(hamiltonian.rim_height(0.9, q, system), expected, atol=1e-14)
    assert hamiltonian.rim_indentation(q, system) == pytest.approx(-float(q @ table.rim_radial), rel=1e-14)


def test_wall_forces_are_minus_energy_gradient(table, contact_state):
    system = hamiltonian.build_system(table, WALL_DECAY, WALL_STRENGTH, 1.0)
    y0, q = contact_state.y0, contact_state.q
    energy, force_y, force_q, _ = hamiltonian.wall_forces(y0, q, system)
    assert energy == pytest.approx(hamiltonian.wall_energy(y0, q, system), rel=1e-14)
    assert force_y == pytest.approx(WALL_DECAY * energy, rel=1e-14)
    step = 1e-7
    for m in (0, 7, 33, 59):
        dq = np.zeros_like(q)
        dq[m] = step
        numeric = -(hamiltonian.wall_energy(y0, q + dq, system)
                    - hamiltonian.wall_energy(y0, q - dq, system)) / (2 * step)
        assert force_q[m] == pytest.approx(numeric, rel=1e-5, abs=1e-9 * abs(force_y))


def test_rim_quadrature_converged_at_contact(table, contact_state):
    """Wall energy and forces at maximum compression: default spacing against half of it."""
    values = []
    for factor in (1.0, 0.5, 4.0):
        spacing = factor * rim.default_spacing(WALL_DECAY, table.n.max() + 2)
        system = hamiltonian.build_system(table, WALL_DECAY, WALL_STRENGTH, 1.0, spacing)
        values.append(hamiltonian.wall_forces(contact_state.y0, contact_state.q, system))
    (energy, _, force_q, _), (energy_fine, _, force_q_fine, _), (energy_coarse, _, _, _) = values
    assert abs(energy / energy_fine - 1) < 1e-12
    assert np.max(np.abs(force_q - force_q_fine)) < 1e-11 * np.max(np.abs(force_q_fine))
    assert abs(energy_coarse / energy_fine - 1) < 1e-6  # even 4x coarser is close


def test_cor_converged_in_quadrature_spacing():
    scene = Scene(model="B", impact_velocity=0.1, modes=60)
    default = run_impact(scene)
    finer = run_impact(scene.with_(quadrature_spacing=0.5 * default.settings["quadrature_spacing"]))
    assert finer.settings["quadrature_points"] > 1.9 * default.settings["quadrature_points"]
    assert abs(finer.cor - default.cor) < 1e-12
    assert abs(finer.max_force / default.max_force - 1) < 1e-10


def test_window_wide_enough_in_default_run():
    record = run_impact(Scene(model="B", impact_velocity=0.2, modes=60))
    assert record.settings["window_restarts"] == 0
    assert record.settings["window_edge_share"] < rim.EDGE_TOLERANCE


def test_too_narrow_window_is_widened(monkeypatch):
    scene = Scene(model="B", impact_velocity=0.1, modes=60)
    reference = run_impact(scene)
    monkeypatch.setattr(rim, "window_half_width", lambda *args: 0.08)
    widened = run_impact(scene)
    assert widened.settings["window_restarts"] >= 1
    assert widened.settings["window_edge_share"] < rim.EDGE_TOLERANCE
    assert widened.cor == pytest.approx(reference.cor, abs=1e-10)


@pytest.mark.parametrize("half_width", [0.7, 0.7 + 0.5 * rim.default_spacing(WALL_DECAY, 32)])
def test_wall_forces_on_the_mirrored_points_equal_the_whole_window(table, contact_state, half_width):
    """wall_forces uses the points phi >= 0 (the rim is even in phi): against every point
    of the window, summed directly, for an even and an odd point count."""
    system = hamiltonian.build_system(table, WALL_DECAY, WALL_STRENGTH, half_width)
    quad = system.quadrature
    y0, q = contact_state.y0, contact_state.q
    density = np.exp(-WALL_DECAY * hamiltonian.rim_height(y0, q, system))
    force_q = -WALL_DECAY * WALL_STRENGTH * quad.weight * (system.coupling.T @ (quad.cosines.T @ density))
    energy, force_y, forces, edge = hamiltonian.wall_forces(y0, q, system)
    assert energy == pytest.approx(WALL_STRENGTH * quad.weight * density.sum(), rel=1e-13)
    np.testing.assert_allclose(forces, force_q, rtol=1e-12, atol=1e-13 * np.max(np.abs(force_q)))
    assert edge == pytest.approx((density[0] + density[-1]) / density.sum(), rel=1e-12)
    assert len(quad.mirrored) == (quad.points + 1) // 2
    np.testing.assert_allclose(quad.phi[quad.points // 2:], -quad.phi[: (quad.points + 1) // 2][::-1],
                               atol=1e-15)


def test_quadrature_point_counts_even_and_odd():
    counts = {rim.rim_quadrature(w, 8, 0.01).points % 2 for w in (0.5, 0.505)}
    assert counts == {0, 1}


def test_compression_estimate_is_hertz_kept_per_velocity():
    from diskimpact import hertz

    rim.compression_estimate.cache_clear()
    first = rim.compression_estimate(0.07, np.pi, SIGMA)
    assert first == hertz.quasistatic_compression(0.07, np.pi, SIGMA)
    assert rim.compression_estimate(0.07, np.pi, SIGMA) == first
    assert rim.compression_estimate.cache_info().hits == 1
