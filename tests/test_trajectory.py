"""Trajectories (diskimpact.trajectory): the dump a run writes with --trajectory, read by
MDAnalysis, and the per-frame strain table over it (analysis/trajectory.py)."""

import json
import subprocess
import sys
import warnings

import MDAnalysis
import numpy as np
import pytest

from diskimpact import units
from diskimpact.strain import edge_strains, triangle_edges, triangle_strains
from diskimpact.analysis.strain_table import COLUMNS, RINGS, trajectory_table
from diskimpact.cli import main
from diskimpact.network.lattice import build_disk, triangles
from diskimpact.record import load_record
from diskimpact.trajectory import COLUMNS as DUMP_COLUMNS, frame_steps, read_frames

EVERY = 200


def run(tmp_path, model, *extra, name="run"):
    """(record, its path) of a small impact at 0.1 c written with --trajectory EVERY."""
    out = tmp_path / f"{name}.json"
    size = ["--radius", "5"]
    assert main(["impact", "--model", model, "--velocity", "0.1", *size, *extra,
                 "--trajectory", str(EVERY), "--out", str(out)]) == 0
    return load_record(out), out


@pytest.fixture(scope="module")
def model_a(tmp_path_factory):
    return run(tmp_path_factory.mktemp("traj_a"), "A")


@pytest.fixture(scope="module")
def model_l(tmp_path_factory):
    return run(tmp_path_factory.mktemp("traj_l"), "L")


def universe(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return MDAnalysis.Universe(str(path), topology_format="LAMMPSDUMP", format="LAMMPSDUMP",
                                   additional_columns=["v_wallforce"], dt=1.0)


def test_model_a_dump_opens_in_mdanalysis_with_every_frame_and_site(model_a):
    record, path = model_a
    u = universe(path.with_suffix(".dump"))
    steps = frame_steps(record.steps, EVERY)
    assert u.atoms.n_atoms == record.settings["n_points"] == build_disk(5).n_points
    assert u.trajectory.n_frames == len(steps) == record.settings["trajectory_frames"]
    assert [ts.data["step"] for ts in u.trajectory] == steps
    assert steps[-1] == record.steps and record.steps % EVERY != 0  # the last frame is the end, not a multiple


def test_model_a_last_frame_is_the_records_final_configuration(model_a):
    record, path = model_a
    u = universe(path.with_suffix(".dump"))
    u.trajectory[-1]
    final = np.load(path.with_suffix(".npz"))["final_positions"]
    # MDAnalysis puts the box's lower corner at its origin and keeps single precision (1e-5 d0
    # at ~10 d0 from it); the dump itself holds ten digits
    lower = [float(line.split()[0]) for line in path.with_suffix(".dump").read_text().splitlines()[-len(final) - 4:][:2]]
    np.testing.assert_allclose(u.atoms.positions[:, :2] + lower, final, atol=1e-5, rtol=0)
    assert np.all(u.atoms.positions[:, 2] == u.atoms.positions[0, 2]) and np.all(u.atoms.velocities[:, 2] == 0)
    np.testing.assert_allclose(read_frames(path.with_suffix(".dump"))[1][-1][:, 2:4], final, atol=1e-8, rtol=0)


def test_model_a_first_frame_moves_at_the_impact_velocity(model_a):
    record, path = model_a
    u = universe(path.with_suffix(".dump"))
    u.trajectory[0]
    np.testing.assert_allclose(u.atoms.velocities[:, :2], [[0.0, -0.1]] * u.atoms.n_atoms, atol=1e-7)


@pytest.mark.parametrize("fixture", ["model_a", "model_l"])
def test_wall_force_column_sums_to_the_wall_force_of_the_series(fixture, request):
    """v_wallforce is each site's push from the wall; at each frame they add up to the force the
    run sampled (model A's table interpolates the exponential the column evaluates: 1e-4)."""
    record, path = request.getfixturevalue(fixture)
    steps, table = read_frames(path.with_suffix(".dump"))
    series = np.load(path.with_suffix(".npz"))
    frame_force = units.lattice_force_to_reduced(table[:, :, DUMP_COLUMNS.index("v_wallforce")].sum(axis=1), 5.0)
    sampled = np.interp(steps * record.params["dt"] / 5.0, series["time"], series["force"])
    strong = sampled > 1e-2 * sampled.max()
    assert strong.sum() >= 5
    np.testing.assert_allclose(frame_force[strong], sampled[strong], rtol=2e-4)


def test_models_a_and_l_write_one_layout(model_a, model_l):
    """The same nine header lines and columns, so one reader serves both (and model B)."""
    heads = []
    for _, path in (model_a, model_l):
        lines = path.with_suffix(".dump").read_text().splitlines()[:9]
        heads.append([line if line.startswith("ITEM") else len(line.split()) for line in lines])
    assert heads[0] == heads[1]
    assert heads[0][-1] == "ITEM: ATOMS " + " ".join(DUMP_COLUMNS)


@pytest.mark.parametrize("model", ["A", "L"])
def test_a_trajectory_leaves_the_run_and_its_record_unchanged(model, tmp_path, request):
    record, path = request.getfixturevalue({"A": "model_a", "L": "model_l"}[model])
    plain = tmp_path / "plain.json"
    assert main(["impact", "--model", model, "--velocity", "0.1", "--radius", "5", "--out", str(plain)]) == 0
    without = load_record(plain)
    assert (without.cor, without.steps, without.contact_time) == (record.cor, record.steps, record.contact_time)
    for key in ("time", "force", "compression", "final_positions"):
        np.testing.assert_array_equal(np.load(plain.with_suffix(".npz"))[key], np.load(path.with_suffix(".npz"))[key])
    assert "trajectory" not in without.outputs and not plain.with_suffix(".dump").exists()
    assert "trajectory_every" not in without.settings
    assert record.outputs["trajectory"] == path.with_suffix(".dump").name


def test_strain_table_has_a_row_per_frame_and_ends_at_the_records_bond_strain(model_a):
    record, path = model_a
    rows, summary = trajectory_table(path)
    assert [row["step"] for row in rows] == frame_steps(record.steps, EVERY)
    assert list(rows[0]) == list(COLUMNS)
    # the last frame is the record's final network: its largest bond strain, to single precision
    assert summary["final_edge_strain"] == pytest.approx(record.results["max_bond_strain"], abs=2e-6)
    # during the impact the triangles compress far more than what is left at the end
    assert summary["largest_compression"]["min_strain"] < -summary["final_edge_strain"]
    assert summary["largest_edge_strain"] >= summary["final_edge_strain"]
    for row in rows:
        rings = sum(row[f"kinetic_ring_{k}"] for k in range(RINGS))
        assert rings == pytest.approx(row["kinetic_internal"], rel=1e-9, abs=1e-12)
    assert rows[0]["kinetic_internal"] == pytest.approx(0, abs=1e-9)  # T = 0: no internal motion at the start
    assert max(row["contact_sites"] for row in rows) >= 3 and summary["widest_contact"] > 0


@pytest.mark.slow
def test_strain_table_cli_writes_table_and_summary(model_l, tmp_path):
    _, path = model_l
    table, summary = tmp_path / "t.csv", tmp_path / "t.json"
    done = subprocess.run([sys.executable, "-m", "diskimpact.analysis", "trajectory", str(path), str(table),
                           str(summary)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert table.read_text().splitlines()[0] == ",".join(COLUMNS)
    assert json.loads(summary.read_text())["model"] == "L"


@pytest.mark.slow
def test_strain_table_refuses_a_record_without_trajectory(tmp_path):
    out = tmp_path / "plain.json"
    assert main(["impact", "--model", "L", "--velocity", "0.1", "--radius", "5", "--out", str(out)]) == 0
    done = subprocess.run([sys.executable, "-m", "diskimpact.analysis", "trajectory", str(out),
                           str(tmp_path / "t.csv"), str(tmp_path / "t.json")], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 2 and "--trajectory EVERY" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("args, says", [
    (["--trajectory", "30"], "multiple of the sample interval"),
    (["--trajectory", "0"], "positive integer"),
    (["--trajectory", "-20"], "positive integer"),
    (["--trajectory", "200", "--form", "modes"], "form verlet only"),
])
def test_cli_refuses_a_trajectory_it_cannot_write(args, says, tmp_path, capsys):
    out = tmp_path / "x.json"
    assert main(["impact", "--model", "L", "--velocity", "0.1", "--radius", "5", *args, "--out", str(out)]) == 2
    assert says in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_cli_refuses_a_trajectory_without_out(capsys):
    assert main(["impact", "--model", "L", "--velocity", "0.1", "--radius", "5", "--trajectory", "200"]) == 2
    assert "give --out" in capsys.readouterr().err


def test_triangle_strain_is_zero_for_a_rigid_motion_and_exact_for_a_uniform_squeeze():
    disk = build_disk(5)
    tris, rest = triangles(disk), disk.positions
    turn = 0.4
    rotation = np.array([[np.cos(turn), -np.sin(turn)], [np.sin(turn), np.cos(turn)]])
    moved = triangle_strains(rest, tris, rest @ rotation.T + [3.0, -2.0])
    for name in ("min_strain", "max_strain", "shear", "area_change"):
        assert np.abs(moved[name]).max() < 1e-12
    squeezed = triangle_strains(rest, tris, rest * [1.0, 0.9])  # 10 % shorter along y
    np.testing.assert_allclose(squeezed["min_strain"], -0.1, atol=1e-12)
    np.testing.assert_allclose(squeezed["max_strain"], 0.0, atol=1e-12)
    np.testing.assert_allclose(squeezed["shear"], 0.05, atol=1e-12)
    np.testing.assert_allclose(squeezed["area_change"], -0.1, atol=1e-12)
    assert len(triangle_edges(tris)) == len(disk.bonds)  # every bond is a triangle's edge
    np.testing.assert_allclose(edge_strains(rest, triangle_edges(tris), rest), 0.0, atol=1e-12)


def test_a_flipped_triangle_counts_as_inverted():
    rest = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 0.8]])
    flipped = rest * [1.0, -1.0]  # the apex went through the opposite edge
    strains = triangle_strains(rest, np.array([[0, 1, 2]]), flipped)
    assert strains["inverted"][0] and strains["area_change"][0] == pytest.approx(-2.0)
