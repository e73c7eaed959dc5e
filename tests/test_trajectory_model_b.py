"""Model B's trajectory: the polar grid's sites written by the run, read back like models A's and L's."""

import json
import math

import numpy as np
import pytest

from diskimpact import defaults
from diskimpact.modal.modal_model import MODAL_DT
from diskimpact.cli import main
from diskimpact.modal import hamiltonian, integrate, modal_run as impact, mode_tables, modes, sites
from diskimpact.trajectory import COLUMNS, TrajectoryRequest, frame_steps, read_frames

MODES, VELOCITY, EVERY = 60, 0.1, 200
WALL_DECAY, WALL_STRENGTH = 500.0, 250.0  # model B's default a R and V0 = 0.5 a (Y R^2 per radian)
X, Y, VX, VY, PUSH = (COLUMNS.index(name) for name in ("x", "y", "vx", "vy", "v_wallforce"))


@pytest.fixture(scope="module")
def table():
    return mode_tables.select_modes(MODES, defaults.POISSON_RATIO)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """The same scene through the command line without and with --trajectory EVERY."""
    folder = tmp_path_factory.mktemp("model_b_trajectory")
    scene = ["impact", "--model", "B", "--modes", str(MODES), "--velocity", str(VELOCITY)]
    plain, traced = folder / "plain.json", folder / "traced.json"
    assert main(scene + ["--out", str(plain)]) == 0
    assert main(scene + ["--trajectory", str(EVERY), "--out", str(traced)]) == 0
    return plain, traced


def _load(path):
    return json.loads(path.read_text()), np.load(path.with_suffix(".npz"))


def _random_state(table, system, seed=1):
    generator = np.random.default_rng(seed)
    q = 1e-2 * generator.standard_normal(len(table))
    p = 1e-2 * generator.standard_normal(len(table)) * system.modal_mass
    return hamiltonian.State(1.1, -VELOCITY * system.mass, q, p)


def _kinetic_energy(masses, velocities):
    return 0.5 * float(np.sum(masses * np.sum(velocities**2, axis=1)))


def _model_kinetic_energy(state, system):
    """p0^2 / (2 M) + sum P^2 / (2 M_m): the Hamiltonian's kinetic part (Y R^2)."""
    return 0.5 * state.p0**2 / system.mass + 0.5 * float(np.sum(state.p**2 / system.modal_mass))


def test_frames_are_step_zero_every_interval_and_the_last(runs):
    record, _ = _load(runs[1])
    steps, frames = read_frames(runs[1].with_suffix(".dump"))
    expected = frame_steps(record["steps"], EVERY)
    assert record["steps"] % EVERY != 0  # the last frame is one of its own here
    assert list(steps) == expected
    assert record["specific"]["B"]["settings"]["trajectory_frames"] == len(expected) == len(frames)
    assert frames.shape[1] == len(sites.grid_coordinates()[0])


def test_record_is_bit_identical_with_and_without_trajectory(runs):
    (plain, plain_arrays), (traced, traced_arrays) = _load(runs[0]), _load(runs[1])
    for key in ("cor", "steps", "contact_time", "max_compression", "max_force", "energy_drift",
                "energy_drift_max"):
        assert plain[key] == traced[key], key
    for key in plain_arrays.files:
        assert np.array_equal(plain_arrays[key], traced_arrays[key]), key


def test_last_frame_rim_is_the_records_final_rim(runs, table):
    """The record's final rim (360 points about the centre of mass) is a trigonometric
    polynomial of degree n_max + 1 in phi: fitted there, it gives the rim at the grid's angles."""
    record, arrays = _load(runs[1])
    _, frames = read_frames(runs[1].with_suffix(".dump"))
    grid = sites.polar_grid(table)
    rim_angle = grid.angle[grid.rim]
    record_angle = np.linspace(-math.pi, math.pi, len(arrays["final_positions"]), endpoint=False)
    orders = np.arange(int(table.n.max()) + 2)

    def basis(phi):
        return np.hstack((np.cos(np.outer(phi, orders)), np.sin(np.outer(phi, orders[1:]))))

    coefficients, *_ = np.linalg.lstsq(basis(record_angle), arrays["final_positions"], rcond=None)
    final_height = 1.0 - arrays["compression"][-1]  # y0 in R (compression = (R - y0) / R)
    expected = basis(rim_angle) @ coefficients + [0.0, final_height]
    np.testing.assert_allclose(frames[-1][grid.rim][:, [X, Y]], expected, rtol=0, atol=2e-9)


def test_rim_sites_follow_the_tables_rim_shapes(table):
    """The outer ring moves by sum Q (C cos n phi e_r + S sin n phi e_phi), the table's rim values."""
    grid = sites.polar_grid(table)
    system = hamiltonian.build_system(table, WALL_DECAY, WALL_STRENGTH, math.pi / 2)
    state = _random_state(table, system)
    phi = grid.angle[grid.rim]
    u_r = (state.q * table.rim_radial) @ np.cos(np.outer(table.n, phi))
    u_phi = (state.q * table.rim_tangential) @ np.sin(np.outer(table.n, phi))
    expected = ((1.0 + u_r)[:, None] * sites.radial_direction(phi) + u_phi[:, None] * sites.angular_direction(phi)
                + [0.0, state.y0])
    np.testing.assert_allclose(sites.site_positions(state, grid)[grid.rim], expected, rtol=0, atol=1e-12)


def test_the_centre_moves_the_same_whatever_its_angle(table):
    rng = np.random.default_rng(2)
    q = rng.standard_normal(len(table))
    shifts = [np.array(sites.mode_shifts(table, np.array([phi]), np.zeros(1, dtype=int)))[:, :, 0] @ q
              for phi in (0.0, 1.0, 2.5, -2.0)]
    for shift in shifts[1:]:
        np.testing.assert_allclose(shift, shifts[0], rtol=0, atol=1e-8)


def test_site_kinetic_energy_is_the_models(table):
    """Sum m |v|^2 / 2 over the sites is a quadrature of the disk's kinetic energy."""
    grid = sites.polar_grid(table)
    system = hamiltonian.build_system(table, WALL_DECAY, WALL_STRENGTH, math.pi / 2)
    state = _random_state(table, system)
    vibration = state._replace(p0=0.0)
    assert _kinetic_energy(grid.masses, sites.site_velocities(state, grid, system)) == pytest.approx(
        _model_kinetic_energy(state, system), rel=1e-3)
    assert _kinetic_energy(grid.masses, sites.site_velocities(vibration, grid, system)) == pytest.approx(
        _model_kinetic_energy(vibration, system), rel=1e-2)


def test_first_and_last_frame_carry_the_runs_kinetic_energy(tmp_path, table):
    """model B's pieces run with the frames as an observer: the dump's kinetic energy at
    step 0 and at the end is the Hamiltonian's kinetic part of the start and the final state."""
    system = hamiltonian.build_system(table, WALL_DECAY, WALL_STRENGTH, math.pi / 2)
    stop = 1e-6 * 0.5 * system.mass * VELOCITY**2
    height = 1.0 + math.log(hamiltonian.wall_energy(1.0, np.zeros(len(table)), system) / stop) / WALL_DECAY
    start = hamiltonian.State(height, -VELOCITY * system.mass, np.zeros(len(table)), np.zeros(len(table)))
    grid = sites.polar_grid(table)
    frames = sites.SiteFrames(tmp_path / "run.dump", grid, system, start)
    run = integrate.run_impact_dynamics(system, start, MODAL_DT, stop, sample_every=20,
                                        observers=(integrate.Every(EVERY, (frames.observe,)).observe,))
    frames.close()
    steps, table_of_frames = read_frames(tmp_path / "run.dump")
    assert list(steps) == frame_steps(run.steps, EVERY)
    first, last = (_kinetic_energy(grid.masses, frame[:, [VX, VY]]) for frame in table_of_frames[[0, -1]])
    assert first == pytest.approx(_model_kinetic_energy(start, system), rel=1e-9)
    assert last == pytest.approx(_model_kinetic_energy(run.final, system), rel=1e-3)
    translation = 0.5 * run.final.p0**2 / system.mass  # the sites' masses add up to M
    vibration = run.final._replace(p0=0.0)
    assert last - translation == pytest.approx(_model_kinetic_energy(vibration, system), rel=1e-2)
    np.testing.assert_allclose(table_of_frames[-1][:, [X, Y]], sites.site_positions(run.final, grid),
                               rtol=0, atol=1e-9)


def test_wall_pushes_add_up_to_the_wall_force(runs):
    """At the frames in contact the sites' pushes are a rim quadrature of F0 = a V (the
    trapezoid rule of a smooth periodic integrand: close although 2 pi / 126 is coarse)."""
    record, arrays = _load(runs[1])
    steps, frames = read_frames(runs[1].with_suffix(".dump"))
    sample_steps = np.round(arrays["time"] / record["params"]["dt"]).astype(int)
    force = dict(zip(sample_steps, arrays["force"]))
    pushes = frames[:, :, PUSH].sum(axis=1)
    in_contact = [k for k, step in enumerate(steps) if force[step] > 0.1 * max(force.values())]
    assert len(in_contact) >= 3
    for k in in_contact:
        assert pushes[k] == pytest.approx(force[steps[k]], rel=1e-3)


def test_a_widened_window_leaves_only_the_accepted_run_in_the_dump(tmp_path, table):
    """Started on a window far too narrow, the run is redone wider: the dump is the last run's."""
    from diskimpact.scene import Scene

    scene = Scene(model="B", modes=MODES, impact_velocity=VELOCITY)
    system = hamiltonian.build_system(table, scene.wall_decay, scene.wall_strength, 0.1)
    stop = scene.gap_tolerance * 0.5 * system.mass * VELOCITY**2
    zeros = np.zeros(len(table))
    dump, grid = TrajectoryRequest(EVERY, tmp_path / "widened.dump"), sites.polar_grid(table)
    _, run, start_height, restarts, frames = impact._run_widening_window(
        scene, table, zeros, zeros, stop, 0.1, None, scene.integrator, 0.0, dump, grid)
    steps, table_of_frames = read_frames(dump.path)
    assert restarts >= 1
    assert list(steps) == frame_steps(run.steps, EVERY) and frames == len(steps)
    assert table_of_frames[0][0, Y] == pytest.approx(start_height, abs=1e-9)  # the centre at step 0
    centre_of_mass = grid.masses @ table_of_frames[-1][:, Y] / grid.masses.sum()
    assert centre_of_mass == pytest.approx(run.final.y0, abs=1e-6)


def test_reference_triangles_are_counter_clockwise_and_cover_the_disk(runs):
    _, arrays = _load(runs[1])
    points, triangles = arrays["trajectory_reference"], arrays["trajectory_triangles"]
    a, b, c = (points[triangles[:, i]] for i in range(3))
    area = 0.5 * ((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    assert area.min() > 0
    assert area.sum() == pytest.approx(math.pi, rel=1e-3)  # the inscribed 126-gon


def test_site_masses_sum_to_the_disk_mass(runs):
    _, arrays = _load(runs[1])
    assert arrays["trajectory_masses"].sum() == pytest.approx(hamiltonian.disk_mass(), rel=1e-12)
    assert arrays["trajectory_masses"].min() > 0


def test_dump_opens_in_mdanalysis(runs):
    MDAnalysis = pytest.importorskip("MDAnalysis")
    record, _ = _load(runs[1])
    universe = MDAnalysis.Universe(str(runs[1].with_suffix(".dump")), format="LAMMPSDUMP",
                                   additional_columns=["v_wallforce"])
    assert universe.atoms.n_atoms == len(sites.grid_coordinates()[0])
    assert universe.trajectory.n_frames == len(frame_steps(record["steps"], EVERY))
