"""Model L: model A's network with linearised springs, a third model through the registry."""

import json

import numpy as np
import pytest

from diskimpact import models
from diskimpact.cli import main
from diskimpact.errors import InstabilityError
from diskimpact.runner import run_impact
from diskimpact.network.lattice import build_disk, spring_energy
from diskimpact.linear import dynamics
from diskimpact.linear.dynamics import thermal_velocities
from diskimpact.linear.stiffness import stiffness_matrix
from diskimpact.models import SceneError
from diskimpact.network import start_gap
from diskimpact.network.start_gap import THERMAL_MARGIN, free_steps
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


@pytest.mark.slow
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
    assert "free_steps" not in first.settings   # the free-run start is off by default
    result, series, _ = dynamics.run(build_disk(5), scene(temperature=0.01, seed=3, impact_velocity=0.1))
    assert series["ycm"][-1] >= result["start_height"] and series["vcm"][-1] > 0


def test_the_free_run_start_places_the_deepest_dip_at_the_reach_and_ends_where_the_old_start_began(monkeypatch):
    """The free-run start (off by default: it biases the COR, start_gap): its deepest dip, put at
    the wall's reach, leaves the lowest site above it; the run ends once the centre is 3 sqrt(T)
    above its height with the lowest rest site at the reach."""
    monkeypatch.setattr(start_gap, "FREE_RUN_TIME", 10.0)
    first = run_impact(scene(temperature=0.01, seed=3, impact_velocity=0.1))
    again = run_impact(scene(temperature=0.01, seed=3, impact_velocity=0.1))
    other = run_impact(scene(temperature=0.01, seed=4, impact_velocity=0.1))
    assert first.cor == again.cor and first.steps == again.steps
    assert first.cor != other.cor
    settings = first.settings
    assert settings["free_steps"] == free_steps(0.01, first.params["dt"], first.params["sample_every"]) > 0
    assert settings["gap"] >= settings["reach"] > 0 and settings["excursion"] > 0
    result, series, _ = dynamics.run(build_disk(5), scene(temperature=0.01, seed=3, impact_velocity=0.1))
    assert result["cor"] == first.cor and result["excursion"] == settings["excursion"]
    rest = build_disk(5).positions[:, 1]
    clear = settings["reach"] + rest.mean() - rest.min() + THERMAL_MARGIN * 0.01 ** 0.5
    assert series["ycm"][-1] >= clear and series["vcm"][-1] > 0


def test_a_thermal_start_that_outlasts_max_steps_is_refused(monkeypatch):
    monkeypatch.setattr(start_gap, "FREE_RUN_TIME", 10.0)
    with pytest.raises(SceneError, match="runs free for"):
        scene(temperature=0.01, max_steps=100)


def test_a_thermal_disk_whose_approach_outlasts_max_steps_is_refused():
    # the default start: 3 sqrt(T) d0 of room above the reach, flown at exactly v
    approach = start_gap.approach_steps(0.04, 0.01, 0.0064)
    assert approach == pytest.approx(3 * 0.2 / (0.01 * 0.0064))
    with pytest.raises(SceneError, match="cannot be placed within max_steps = 9000: it starts 3 sqrt"):
        scene(temperature=0.04, impact_velocity=0.01, dt=0.0064, max_steps=9000)
    scene(temperature=0.04, impact_velocity=0.01, dt=0.0064, max_steps=20000)   # room enough
    assert start_gap.approach_steps(0.0, 0.01, 0.0064) == 0 == start_gap.approach_steps(0.04, 0.01, 0.0064, 10.0)


def test_a_step_beyond_the_stability_limit_stops_with_an_error():
    with pytest.raises(InstabilityError):
        run_impact(scene(dt=1.0, max_steps=2000))   # omega_max dt = 3 > 2: velocity Verlet blows up


def test_model_l_runs_through_the_command_line_and_the_record(tmp_path, capsys):
    out = tmp_path / "l.json"
    assert main(["impact", "--model", "L", "--radius", "4", "--velocity", "0.1", "--dt", "0.0064",
                 "--out", str(out)]) == 0
    record = load_record(out)
    assert record.model == "L" and record.settings["n_points"] == 61 and 0 < record.cor < 1
    assert json.loads(capsys.readouterr().out)["model_label"] == "model L"
    assert "L" in models.names() and models.get("L").plastic(record.results) is None
    assert main(["impact", "--model", "L", "--velocity", "0.1", "--modes", "437"]) == 2


@pytest.mark.slow
def test_the_two_forms_of_model_l_agree_on_the_cor():
    """Normal modes with exact free flow and wall kicks against velocity Verlet in real space."""
    from diskimpact.linear import dynamics, normal_modes as modal

    disk = build_disk(10)
    hit = scene(radius=10, impact_velocity=0.1, dt=3.2e-3)
    modal_result, modal_series, modal_final = modal.run(disk, hit, window=3.0)
    real, real_series, real_final = dynamics.run(disk, hit)
    assert abs(modal_result["cor"] - real["cor"]) < 1e-6
    assert np.max(np.abs(modal_final - real_final)) < 1e-4          # d0: the same disk at the end
    assert modal_series["ymin"].min() == pytest.approx(real_series["ymin"].min(), abs=1e-5)


def test_the_modal_form_runs_through_the_command_line_and_refuses_what_it_cannot_do(tmp_path):
    out = tmp_path / "modes.json"
    args = ["impact", "--model", "L", "--radius", "6", "--velocity", "0.1", "--dt", "0.0032"]
    assert main(args + ["--form", "modes", "--out", str(out)]) == 0
    assert main(args + ["--out", str(tmp_path / "verlet.json")]) == 0
    modes, verlet = load_record(out), load_record(tmp_path / "verlet.json")
    assert modes.params["form"] == "modes" and modes.settings["modes"] == 2 * modes.settings["n_points"] - 3
    assert abs(modes.cor - verlet.cor) < 1e-6
    assert abs(modes.contact_time - verlet.contact_time) < 1e-3 * verlet.contact_time
    assert models.get("L").curve_label(modes.curve_params) == "L R6 dt=0.0032 form=modes"
    for bad in (["--temperature", "0.01"], ["--radius", "30"], ["--lattice-angle", "10"], ["--wall-sites", "rim"]):
        assert main(args + ["--form", "modes"] + bad) == 2


def test_the_modes_integrated_are_the_hessian_eigenmodes_and_a_narrow_window_is_refused():
    from diskimpact.linear import normal_modes as modal

    disk = build_disk(4)
    omega, shapes = modal.normal_modes(disk.positions, disk.bonds)
    stiffness = stiffness_matrix(disk.positions, disk.bonds)
    assert len(omega) == 2 * disk.n_points - 3
    assert np.allclose(stiffness @ shapes, shapes * omega**2, atol=1e-10)
    assert np.allclose(shapes.T @ shapes, np.eye(len(omega)), atol=1e-10)
    with pytest.raises(InstabilityError, match="contact window"):
        modal.run(disk, scene(radius=4, impact_velocity=0.2), window=0.0)


@pytest.mark.slow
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


def test_the_static_contact_of_the_linear_lattice_balances_the_load_and_is_linear_at_small_loads():
    from diskimpact.linear.equilibrium import press

    disk = build_disk(10)
    small, double = (press(disk, force, 100.0, 50.0) for force in (1e-3, 2e-3))
    assert small["wall_force"] == pytest.approx(1e-3, rel=1e-9)
    assert small["iterations"] < 20 and small["residual"] < 1e-9
    # mirror-symmetric: the equilibrium is (x -> -x) of itself
    p = small["positions"]
    mirrored = {(round(-x, 6), round(y, 3)) for x, y in p}
    assert mirrored == {(round(x, 6), round(y, 3)) for x, y in p}
    # the disk is linear, the wall is not: on a fixed contact (the bottom facet) h grows as F
    assert double["compression"] / small["compression"] == pytest.approx(2.0, rel=2e-2)


def test_static_contact_law_models_a_and_l_agree_at_small_loads(tmp_path):
    """LAMMPS minimize on the nonlinear springs against Newton on the linear ones."""
    from diskimpact.csv_files import read_csv

    for model in ("A", "L"):
        assert main(["press", "--model", model, "--radius", "8", "--loads", "1e-4", "1e-2", "2",
                     "--out", str(tmp_path / f"{model}.csv")]) == 0
    a, l = (read_csv(tmp_path / f"{m}.csv") for m in ("A", "L"))
    assert [r["load"] for r in a] == [r["load"] for r in l] == pytest.approx([1e-4, 1e-2])
    assert a[0]["compression"] == pytest.approx(l[0]["compression"], rel=1e-3)      # strain 1e-4: linear
    assert abs(a[1]["compression"] / l[1]["compression"] - 1) < 0.05
    for row in a + l:
        assert row["wall_force_error"] < 1e-6
        assert row["log_constant"] == pytest.approx(
            np.log(4 * np.pi / row["load"]) - np.pi * row["compression"] / row["load"])
    assert json.loads((tmp_path / "A.json").read_text())["deck_sha256"]


def test_static_contact_of_model_a_runs_with_spaces_in_its_paths(tmp_path, monkeypatch):
    import tempfile


    scratch = tmp_path / "t mp"
    scratch.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(scratch))
    out = tmp_path / "my runs" / "A.csv"
    assert main(["press", "--model", "A", "--radius", "6", "--loads", "1e-3", "1e-3", "1", "--out", str(out)]) == 0
    assert out.exists() and out.with_suffix(".json").exists()
    assert list(scratch.iterdir()) == []            # the scratch folder went with the run


def test_model_l_reports_no_cor_where_its_linearised_springs_mean_nothing(tmp_path, capsys):
    """T = 1 T0 turns triangles inside out: exit 1, one line, no record; the paper's T = 0.05 runs."""
    hot = ["impact", "--model", "L", "--radius", "6", "--dt", "3.2e-3", "--velocity", "0.1",
           "--out", str(tmp_path / "hot.json")]
    assert main([*hot, "--temperature", "1"]) == 1
    line, = capsys.readouterr().err.strip().splitlines()
    assert "triangles turned inside out" in line and "no COR reported" in line, line
    assert list(tmp_path.iterdir()) == []
    assert main([*hot, "--temperature", "0.05"]) == 0


def test_the_validity_check_names_each_problem():
    from diskimpact.errors import ValidityError
    from diskimpact.linear.linear_model import check_validity

    scene = Scene(model="L", impact_velocity=0.1, radius=5)
    check_validity(scene, {"inverted_triangles": 0, "max_bond_strain": 0.74})
    with pytest.raises(ValidityError, match="a bond strain of 1.5"):
        check_validity(scene, {"inverted_triangles": 0, "max_bond_strain": 1.5})
    with pytest.raises(ValidityError, match="3 triangles turned inside out"):
        check_validity(scene, {"inverted_triangles": 3, "max_bond_strain": 0.1})
