"""Model A through the LAMMPS deck: conservation, COR behaviour, determinism, failure modes."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from diskimpact.errors import ContactNotOverError, InstabilityError
from diskimpact.runner import run_impact
from diskimpact.model_a.deck import deck_variables, lammps_class
from diskimpact.model_a.lammps_model import DECK
from diskimpact.model_a.deck_files import write_disk_data, write_wall_table
from diskimpact.network.lattice import build_disk
from diskimpact.network.start_gap import free_steps

LMP = Path(sys.prefix) / "bin" / "lmp"


@pytest.mark.parametrize("velocity", [0.01, 0.1])
def test_energy_conserved_during_contact(small_scene, velocity):
    record = run_impact(small_scene(impact_velocity=velocity))
    assert record.energy_drift_max <= 1e-5
    assert abs(record.energy_drift) <= 1e-5


@pytest.mark.slow
def test_cor_below_one_and_approaches_one_as_velocity_falls(small_scene):
    # On this 127-point disk the COR is not monotonic above 0.05 c (few, coarse modes),
    # so the low-velocity limit is what is checked here.
    cors = [run_impact(small_scene(impact_velocity=v)).cor for v in (0.2, 0.03, 0.01, 0.003, 0.001)]
    assert all(0 < e < 1 for e in cors), cors
    assert cors[1:] == sorted(cors[1:]), f"COR should rise as v falls: {cors}"
    assert cors[-1] > 0.999


def test_same_seed_gives_the_same_record(small_scene):
    scene = small_scene(impact_velocity=0.05, temperature=0.01, seed=11)
    first, second = run_impact(scene), run_impact(scene)
    assert first.cor == second.cor
    assert first.steps == second.steps
    assert first.max_compression == second.max_compression
    other = run_impact(scene.with_(seed=12))
    assert other.cor != first.cor


def _deck_start(scene, tmp_path, **overrides):
    """(positions, velocities, result file) of the deck's start for `scene`: no step of the impact run."""
    write_disk_data(tmp_path / "disk.data", build_disk(scene.radius))
    write_wall_table(tmp_path / "wall.table", scene.wall_decay, scene.wall_strength)
    args = ["-nocite", "-log", "none", "-screen", "none"]
    variables = deck_variables(scene, tmp_path / "disk.data", tmp_path / "wall.table", tmp_path / "x")
    variables |= {"maxsteps": "0"} | overrides
    for name, value in variables.items():
        args += ["-var", name, value]
    lmp = lammps_class()(cmdargs=args)
    lmp.file(str(DECK))
    x = lmp.numpy.extract_atom("x")[:, :2].copy()
    v = lmp.numpy.extract_atom("v")[:, :2].copy()
    lmp.close()
    result = dict(line.split() for line in (tmp_path / "x.result.txt").read_text().splitlines())
    return x, v, {key: float(value) for key, value in result.items()}


def _internal_motion(x, v):
    """(kinetic temperature with 2N - 2 degrees of freedom, angular momentum) of the motion about the centre."""
    internal = v - v.mean(axis=0)
    relative = x - x.mean(axis=0)
    angular = np.sum(relative[:, 0] * internal[:, 1] - relative[:, 1] * internal[:, 0])
    return np.sum(internal**2) / (2 * len(x) - 2), angular


def test_old_thermal_start_has_requested_temperature_and_no_net_motion(small_scene, tmp_path):
    scene = small_scene(radius=8, impact_velocity=0.05, temperature=0.02, seed=5, max_steps=10**6)
    x, v, result = _deck_start(scene, tmp_path, thermalise="0")
    assert np.allclose(v.mean(axis=0), [0.0, -0.05], atol=1e-12)
    temperature, angular = _internal_motion(x, v)
    assert abs(angular) < 1e-10
    assert temperature == pytest.approx(0.02, rel=1e-9)
    assert result["free_steps"] == 0 and result["gap"] == pytest.approx(x[:, 1].min(), abs=1e-12)


def test_free_run_settles_the_kinetic_temperature_and_places_the_deepest_dip_at_the_reach(small_scene, tmp_path):
    """The free-run start (off by default: it biases the COR, start_gap). After the free run the kinetic temperature is near T/2 (equipartition), momentum and
    angular momentum are still zero, and the centre of mass stands the rest depth plus the
    measured excursion above the reach, so that the lowest site is out of it."""
    scene = small_scene(radius=8, impact_velocity=0.05, temperature=0.02, seed=5, max_steps=10**6)
    x, v, result = _deck_start(scene, tmp_path, thermalise="10.0")
    assert result["free_steps"] == free_steps(0.02, scene.dt, scene.sample_every, free_time=10.0) > 0
    assert np.allclose(v.mean(axis=0), [0.0, -0.05], atol=1e-12)
    temperature, angular = _internal_motion(x, v)
    assert abs(angular) < 1e-9
    assert 0.3 < temperature / 0.02 < 0.7
    rest = build_disk(8).positions
    rest_depth = rest[:, 1].mean() - rest[:, 1].min()
    assert 0 < result["excursion"] < 3 * np.sqrt(0.02)
    assert x[:, 1].mean() == pytest.approx(result["reach"] + rest_depth + result["excursion"], abs=1e-9)
    assert x[:, 1].min() >= result["reach"] - 1e-12
    assert result["gap"] == pytest.approx(x[:, 1].min(), abs=1e-12)


def test_deck_alone_and_driver_agree(small_scene, tmp_path):
    scene = small_scene(impact_velocity=0.07)
    record = run_impact(scene)
    write_disk_data(tmp_path / "disk.data", build_disk(scene.radius))
    write_wall_table(tmp_path / "wall.table", scene.wall_decay, scene.wall_strength)
    command = [str(LMP), "-in", str(DECK), "-log", "none", "-var", "v", "0.07",
               "-var", "datafile", str(tmp_path / "disk.data"),
               "-var", "tablefile", str(tmp_path / "wall.table")]
    output = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, check=True).stdout
    line = next(line for line in output.splitlines() if line.startswith("DISKIMPACT"))
    fields = line.split()
    deck_cor = float(fields[fields.index("cor") + 1])
    assert deck_cor == pytest.approx(record.cor, abs=1e-6)


@pytest.mark.slow
def test_wall_table_matches_exact_exponential(small_scene):
    table = run_impact(small_scene(impact_velocity=0.1))
    exact = run_impact(small_scene(impact_velocity=0.1, wall_form="lepton"))
    assert abs(table.cor - exact.cor) < 5e-5
    assert table.contact_time == pytest.approx(exact.contact_time, rel=1e-3)


def test_start_gap_is_far_enough(small_scene):
    default = run_impact(small_scene(impact_velocity=0.05))
    farther = run_impact(small_scene(impact_velocity=0.05, gap_tolerance=1e-10))
    assert farther.settings["gap"] > default.settings["gap"]
    assert abs(default.cor - farther.cor) < 1e-5


def test_contact_time_and_compression_grow_with_radius(small_scene):
    small = run_impact(small_scene(radius=5, impact_velocity=0.1))
    large = run_impact(small_scene(radius=9, impact_velocity=0.1))
    assert large.results["contact_time_lattice"] > small.results["contact_time_lattice"]
    assert 0 < small.max_compression < 0.5 and 0 < large.max_compression < 0.5


def test_too_large_time_step_stops_with_an_error(small_scene):
    with pytest.raises(InstabilityError):
        run_impact(small_scene(impact_velocity=0.1, dt=0.5))


def test_step_budget_exhausted_is_an_error_not_a_cor(small_scene):
    with pytest.raises(ContactNotOverError):
        run_impact(small_scene(impact_velocity=0.1, max_steps=2000))


def test_outputs_written_beside_the_record(small_scene, tmp_path):
    record = run_impact(small_scene(impact_velocity=0.1), out=tmp_path / "run.json")
    series = np.load(tmp_path / record.outputs["series"])
    assert series["final_positions"].shape == (record.settings["n_points"], 2)
    assert series["time"].shape == series["force"].shape == series["compression"].shape
    assert series["compression"].max() == pytest.approx(record.max_compression)
    assert (tmp_path / record.outputs["final_data"]).exists()


@pytest.mark.slow
def test_hot_fast_impact_deforms_plastically_and_cold_slow_one_does_not(small_scene):
    hot_fast = run_impact(small_scene(radius=8, impact_velocity=0.3, temperature=0.05, seed=1))
    cold_slow = run_impact(small_scene(radius=8, impact_velocity=0.01))
    assert hot_fast.results["inverted_triangles"] > 0
    assert hot_fast.results["shape_residual"] > 0.5
    assert cold_slow.results["inverted_triangles"] == 0
    assert cold_slow.results["shape_residual"] < 0.05
    assert hot_fast.cor < cold_slow.cor


@pytest.mark.slow
def test_thermal_contact_ends_only_back_at_the_start_height(small_scene, tmp_path):
    # A thermal rim can leave the wall and touch it again while the disk is still slow;
    # the run must not stop (and report a COR) in between.
    record = run_impact(small_scene(radius=8, impact_velocity=0.005, temperature=0.02, seed=2),
                        out=tmp_path / "hot.json")
    series = np.load(tmp_path / record.outputs["series"])
    assert series["compression"][-1] <= series["compression"][0]
    assert record.settings["gap"] == pytest.approx(record.settings["gap_formula"])
    assert record.settings["gap"] > 3 * 0.02**0.5


def test_the_static_minimiser_converges_on_a_small_disk_where_conjugate_gradients_stall(tmp_path):
    """R = 5 at F/(YR) = 1e-3 from rest: the deck's cg stops at the energy's round-off with a
    force norm 25x its tolerance; the force-only line search that follows reaches it, on the
    same equilibrium as a load 5e-7 away that cg relaxes by itself."""
    from diskimpact import units
    from diskimpact.model_a.minimize import press_disk

    disk = build_disk(5)
    results = {}
    for load in (1e-3, 1e-3 * (1 - 5e-7)):
        force = load * units.LATTICE_YOUNG * disk.radius
        scratch = tmp_path / f"{load!r}"
        scratch.mkdir()
        positions, h, _, _, wall_force = press_disk(disk, force, 100.0, 50.0, scratch, start="rest")
        assert wall_force == pytest.approx(force, rel=1e-8)
        results[load] = h
    stalled, relaxed = results.values()
    assert stalled == pytest.approx(relaxed, rel=1e-5)


def _pressed(disk, load, scratch, start, young=None):
    """press_disk at F/(YR) = load: (h, iterations, wall force / F - 1); young: the network's Y."""
    from diskimpact import units
    from diskimpact.model_a.minimize import press_disk

    force = load * (young or units.LATTICE_YOUNG) * disk.radius
    scratch.mkdir()
    _, h, iterations, _, wall_force = press_disk(disk, force, 100.0, 50.0, scratch, start=start)
    return h, iterations, wall_force / force - 1


@pytest.mark.parametrize("angle", [0, 30])
def test_newton_start_finds_the_equilibrium_minimize_finds_from_rest(tmp_path, angle):
    """R = 8, the paper's end loads: Newton's steps with the linearised network, then minimize,
    give the h of minimize alone to its own convergence (a force norm of 1e-9 F moves h by
    about 5e-9), in a few dozen iterations instead of hundreds (angle 30: one bottom site)."""
    disk = build_disk(8, angle)
    for load in (1e-4, 1e-2):
        rest, newton = (_pressed(disk, load, tmp_path / f"{start}{load}", start) for start in ("rest", "newton"))
        assert newton[0] == pytest.approx(rest[0], rel=2e-8)
        assert newton[1] <= 20 < rest[1]
        assert abs(newton[2]) < 1e-8


def test_a_newton_start_short_of_the_tolerance_is_not_taken(tmp_path, monkeypatch):
    """One Newton step (R = 6 at F/(YR) = 1e-3) leaves the force above the deck's tolerance:
    minimize relaxes from rest, to the same equilibrium, counting the step."""
    from diskimpact.model_a import minimize

    disk = build_disk(6)
    rest = _pressed(disk, 1e-3, tmp_path / "rest", "rest")
    monkeypatch.setattr(minimize, "MAX_NEWTON_STEPS", 1)
    short = _pressed(disk, 1e-3, tmp_path / "short", "newton")
    assert short[0] == rest[0] and short[1] == rest[1] + 1


def test_a_disk_without_a_mirror_axis_is_held_upright_and_both_starts_agree(tmp_path):
    """Lattice angle 15 and a random network: held at their lowest and highest site
    (pressing.pinned_sites), Newton's start and the rest start end on one equilibrium (to 2e-6 d0
    in h: the random disk's two starts stop 1.2e-6 d0 apart at every load, where the held disk's
    minimisation ends), and at a small load the nonlinear springs' h is the linearised network's
    (model L) to 1 %."""
    from diskimpact.linear.equilibrium import press
    from diskimpact.network import disks

    for name, disk, young in (("turned", build_disk(6, 15), 2 / 3 ** 0.5),
                              ("random", disks.disk({"radius": 8, "lattice": "random", "network_seed": 4}),
                               disks.RANDOM.young)):
        rest, newton = (_pressed(disk, 1e-3, tmp_path / f"{name}-{start}", start, young) for start in ("rest", "newton"))
        assert abs(newton[0] - rest[0]) < 2e-6 and newton[1] < rest[1]
        small = _pressed(disk, 1e-4, tmp_path / f"{name}-small", "rest", young)[0]
        assert small == pytest.approx(press(disk, 1e-4 * young * disk.radius, 100.0, 50.0)["compression"], rel=1e-2)


