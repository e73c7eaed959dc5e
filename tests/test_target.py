"""The deformable target's block (diskimpact.network.target): its lattice, its held sites, the
time a wave takes to come back, and the disk-target interaction's energy and forces."""

import math

import numpy as np
import pytest

from diskimpact.models import SceneError
from diskimpact.network.lattice import bond_lengths, build_disk
from diskimpact.network.target import build_target, interaction, start_lift, wave_return_time


def test_the_block_is_the_triangular_lattice_at_rest_with_its_sides_and_bottom_held():
    block = build_target(20, 6)
    rows = int(6 / (math.sqrt(3) / 2)) + 1
    assert rows == 7 and block.n_points == 4 * 21 + 3 * 20   # 21 sites in the even rows, 20 in the odd
    assert np.allclose(bond_lengths(block.positions, block.bonds), 1.0)
    coordination = np.bincount(block.bonds.ravel(), minlength=block.n_points)
    inner = (np.abs(block.positions[:, 0]) < 9) & (block.positions[:, 1] < -0.5) & (block.positions[:, 1] > -5)
    assert np.all(coordination[inner] == 6)
    assert np.all(block.positions[block.surface(), 1] == 0) and len(block.surface()) == 21
    held = block.positions[block.held]
    assert np.all((held[:, 1] == block.positions[:, 1].min()) | (np.abs(held[:, 0]) >= 9.5))
    assert not block.held[block.surface()[1:-1]].any()


def test_a_block_under_three_spacings_is_refused():
    with pytest.raises(SceneError, match="width and thickness >= 3 d0"):
        build_target(2, 10)


def test_a_wave_returns_after_twice_the_distance_to_the_nearest_held_edge():
    block = build_target(160, 40)
    bottom = -block.positions[:, 1].min()
    assert wave_return_time(block, 1.0) == pytest.approx(2 * min(80.0, bottom))
    assert wave_return_time(block, 1.0, contact_x=70.0) == pytest.approx(2 * 10.0)


def test_the_interaction_is_the_sum_of_shifted_exponentials_and_its_forces_its_gradient():
    disk = build_disk(4)
    block = build_target(16, 4)
    a, v0, cut = 3.0, 1.5, 5.0
    lifted = disk.positions + np.array([0.0, disk.rim_depth + 1.2])
    energy, forces = interaction(lifted, block.positions, a, v0, cut)
    r = np.linalg.norm(lifted[:, None, :] - block.positions[None, :, :], axis=2)
    exact = np.sum(np.where(r < cut, v0 * (np.exp(-a * r) - math.exp(-a * cut)), 0.0))
    assert energy == pytest.approx(exact, rel=1e-12)
    h = 1e-6
    shifted = lifted.copy()
    shifted[3, 1] += h
    assert forces[3, 1] == pytest.approx(-(interaction(shifted, block.positions, a, v0, cut)[0] - energy) / h, rel=1e-4)
    assert forces[:, 1].sum() > 0   # the block pushes the disk up


def test_the_start_lift_puts_the_interaction_at_the_asked_energy():
    disk = build_disk(4)
    block = build_target(16, 4)
    resting = disk.positions + np.array([0.0, disk.rim_depth])
    lift = start_lift(resting, block.positions, 3.0, 1.5, 6.0, 1e-6)
    assert 1.0 < lift < 6.0
    assert interaction(resting + np.array([0.0, lift]), block.positions, 3.0, 1.5, 6.0)[0] == pytest.approx(1e-6, rel=1e-6)


# ---- model A on the block (lammps_inputs/impact_target_A.lmp) ---------------------------------

from diskimpact.scene import Scene  # noqa: E402

FAST_BLOCK = dict(model="A", radius=4, dt=6.4e-3)   # R = 4 on a 32 x 8 d0 block: about a second


def _on(target, angle, normal=0.1, **fields):
    scene = Scene(impact_velocity=normal / math.cos(math.radians(angle)), angle=angle, target=target,
                  **(FAST_BLOCK | fields))
    return scene, scene.spec.run(scene)


def test_an_impact_on_the_block_conserves_energy_and_leaves_some_in_it():
    _, held = _on("held_block", 0.0)
    _, block = _on("block", 0.0)
    for run in (held, block):
        assert run.energy_drift_max < 1e-6 and 0.9 < run.cor < 1.0
    assert held.results["target_energy_after"] < 1e-20            # every site held: nothing moves
    assert block.results["target_energy_after"] > 0.01            # 1.8 % of the kinetic energy
    assert block.cor < held.cor                                    # what the block keeps, the disk loses
    assert block.settings["target_sites"] == held.settings["target_sites"] == 5 * 33 + 5 * 32   # 10 rows
    for run in (held, block):   # the start's energy, accounted for after the impact
        parts = ("disk_translation_after", "disk_spin_after", "disk_internal_after", "target_energy_after",
                 "interaction_energy_after", "absorbed_energy_after")
        assert run.results["absorbed_energy_after"] == pytest.approx(0.0, abs=1e-9)   # no absorber
        assert sum(run.results[k] for k in parts) == pytest.approx(1.0, abs=1e-6)
        assert run.results["disk_translation_after"] == pytest.approx(run.cor ** 2, rel=1e-12)
        assert abs(run.results["energy_balance"]) < 1e-6 and run.results["disk_internal_after"] > 0


def test_an_oblique_impact_on_the_block_spins_the_disk_and_its_energy_still_adds_up():
    _, run = _on("block", 60.0)
    parts = ("disk_translation_after", "disk_spin_after", "disk_internal_after", "target_energy_after",
             "interaction_energy_after")
    assert sum(run.results[k] for k in parts) == pytest.approx(1.0, abs=1e-6)
    assert run.results["disk_spin_after"] > 0 and run.results["disk_spin_after"] < 1e-3


def test_on_the_held_block_the_angle_changes_e_little_and_keeps_the_slip():
    """The held block is the rigid limit of the same interface: its surface is the summed
    exponentials' (corrugated by 1e-4 d0 here), so at one normal speed e moves by 1.6e-3 from
    head-on to 60 degrees and the slip is kept to 1e-3."""
    _, head_on = _on("held_block", 0.0)
    scene, oblique = _on("held_block", 60.0)
    assert abs(oblique.cor - head_on.cor) < 2e-3
    assert oblique.results["tangential_after"] == pytest.approx(1.0, abs=1e-3)
    assert oblique.results["tangential_cor"] == pytest.approx(-1.0, abs=1e-3)


@pytest.mark.slow
def test_a_block_too_thin_gives_the_waves_energy_back():
    """R = 4, 0.1c head-on, k_w = k_d: on a 20R x 12R block no reflected wave is back before the
    contact's end and 43 % of the energy stays in the block (e = 0.751); on the published 8R x 2R
    one the waves return from the held bottom within a fifth of the contact and e is 0.990. The
    record flags it."""
    _, thin = _on("block", 0.0)
    _, large = _on("block", 0.0, target_width=20.0, target_thickness=12.0)
    assert thin.results["waves_returned"] == 1
    assert large.results["target_energy_after"] > 0.4 and thin.results["target_energy_after"] < 0.05
    assert large.cor < thin.cor - 0.2


def test_the_record_says_when_a_reflected_wave_came_back_during_the_contact():
    scene, run = _on("block", 0.0)
    # the held bottom row lies 9 rows (7.79 d0) below the surface: back in 14.7 at c_l = sqrt(9/8)
    assert run.settings["wave_return_time"] == pytest.approx(2 * 9 * math.sqrt(3) / 2 / math.sqrt(9 / 8), rel=1e-12)
    assert run.results["waves_returned"] == int(run.results["contact_time_lattice"] > run.settings["wave_return_time"])


@pytest.mark.parametrize("fields, message", [
    (dict(model="A", target="block", temperature=0.01), "takes T = 0"),
    (dict(model="A", target="block", target_width=2.0), "wider than the disk"),
    (dict(model="A", target="block", target_thickness=0.1), r"target_thickness \(model A\) must be in"),
    (dict(model="A", target="block", target_thickness=0.5), r"0.5 R thick\) is thinner than its contact: at v_n = 0.1 c "
     r"the Hertz contact reaches 0.629 R"),
    (dict(model="A", target="block", target_decay=50.0), r"target_decay \(model A\) must be in"),
    (dict(model="B", target="block"), "model B has no setting 'target'"),
])
def test_an_impossible_target_is_refused(fields, message):
    with pytest.raises(SceneError, match=message):
        Scene(impact_velocity=0.1, **({"radius": 4} if fields.get("model") == "A" else {}) | fields)


def test_the_blocks_surface_tilts_back_under_an_oblique_disk_and_not_under_a_head_on_one():
    """The surface's slope under the disk's centre at its peak force: 0 by symmetry head-on, rising
    along the disk's motion at 60 degrees (the contact plane leans back against it); the block
    pushes along the wall 4 times as hard as the held block, whose push is its surface's
    corrugation alone (1.4e-3 against 3.6e-4 Y R)."""
    _, head_on = _on("block", 0.0)
    _, oblique = _on("block", 60.0)
    _, held = _on("held_block", 60.0)
    assert abs(head_on.results["surface_tilt_at_peak_force"]) < 1e-6
    assert oblique.results["surface_tilt_at_peak_force"] > 0.1 and oblique.results["max_surface_tilt"] > 1.0
    assert held.results["max_surface_tilt"] == 0.0
    assert oblique.results["max_tangential_force"] > 3 * held.results["max_tangential_force"]


def test_an_oblique_disk_lands_over_the_blocks_middle_or_is_refused_before_it_runs():
    """It starts upstream by v_t lift / v_n; at tan(psi) = 10 on the 8R-wide block that start lies
    past the block's edge, which is refused (exit 2 on the command line) before anything runs."""
    from diskimpact.cli import main

    scene, run = _on("block", 60.0)
    assert 0.9 < run.cor < 1.1 and run.results["tangential_after"] == pytest.approx(1.0, abs=0.02)
    with pytest.raises(SceneError, match="past the block's edge"):
        _on("block", math.degrees(math.atan(10.0)), normal=0.05)


def test_a_random_block_is_seeded_smooth_edged_and_starts_stress_free():
    from diskimpact.network.random_network import smallest_angles
    from diskimpact.network.target import build_random_target

    block = build_random_target(32, 8, 1)
    again = build_random_target(32, 8, 1)
    assert np.array_equal(block.positions, again.positions) and np.array_equal(block.bonds, again.bonds)
    assert not np.array_equal(build_random_target(32, 8, 2).positions[-10:], block.positions[-10:])   # its interior
    assert np.allclose(bond_lengths(block.positions, block.bonds), block.rest_lengths)
    assert block.rest_lengths.max() < 2.0 and smallest_angles(block.positions, block.bonds).min() > 20
    surface = block.positions[block.surface()]
    assert np.allclose(np.diff(surface[:, 0]), 1.0) and np.all(surface[:, 1] == 0)   # a row 1 d0 apart
    assert 0.95 < block.n_points / build_target(32, 8).n_points < 1.05               # the same mass


def test_a_disk_on_a_random_block_conserves_energy():
    scene, run = _on("block", 0.0, target_lattice="random", target_seed=3, target_width=8.0, target_thickness=2.0)
    assert run.energy_drift_max < 1e-6 and 0.8 < run.cor < 1.0
    assert run.settings["target_sites"] != _on("block", 0.0)[1].settings["target_sites"]


def test_a_disk_site_through_the_blocks_surface_stops_the_deck_with_a_clear_error(tmp_path):
    """The deck stops (fix halt torn_through) once a disk site comes closer to a block site than
    -var torn (0.5 d0 by default, where the pair alone pushes with V0 a e^-1.5, far past any
    contact's): asked to stop at 3 d0, a distance every contact reaches, it does, and reports no COR."""
    import subprocess
    from pathlib import Path
    import sys

    from diskimpact.model_a.block_run import DECK, interaction_cutoff
    from diskimpact.model_a.deck_files import target_data_text

    disk, block = build_disk(4), build_target(32, 8)
    cut = interaction_cutoff(3.0)
    resting = disk.positions + np.array([0.0, disk.rim_depth])
    lift = start_lift(resting, block.positions, 3.0, 1.5, cut, 1e-6 * 0.5 * 0.01 * disk.n_points)
    (tmp_path / "data").write_text(target_data_text(disk, lift, block, 1.0))
    lmp = Path(sys.prefix) / "bin" / "lmp"
    run = subprocess.run([str(lmp), "-in", str(DECK), "-var", "datafile", str(tmp_path / "data"), "-var", "v", "0.1",
                          "-var", "dt", "0.0064", "-var", "cut", repr(cut), "-var", "torn", "3.0",
                          "-var", "out", str(tmp_path / "o"), "-log", "none"], capture_output=True, text=True)
    assert run.returncode != 0 and "torn_through" in run.stdout + run.stderr
    assert not (tmp_path / "o.result.txt").exists()


def test_a_trajectory_on_the_block_holds_both_bodies_and_changes_nothing(tmp_path):
    """The dump holds the disk's sites, then the block's; the .npz each body's triangles; the
    movie shows both and the strain table is the disk's alone. The run is the same to the bit."""
    import json

    from diskimpact.analysis.strain_table import trajectory_table
    from diskimpact.cli import main
    from diskimpact.movie import render
    from diskimpact.trajectory import read_frames

    flags = ["impact", "--model", "A", "--radius", "4", "--dt", "6.4e-3", "--velocity", "0.1", "--angle", "45",
             "--target", "block", "--target-width", "6", "--target-thickness", "2"]
    assert main(flags + ["--out", str(tmp_path / "plain.json")]) == 0
    record = tmp_path / "block.json"
    assert main(flags + ["--trajectory", "2000", "--out", str(record)]) == 0
    plain, traced = (json.loads((tmp_path / f"{name}.json").read_text()) for name in ("plain", "block"))
    assert traced["cor"] == plain["cor"] and traced["specific"] and traced["steps"] == plain["steps"]
    settings = plain["specific"]["A"]["settings"]
    disk, block = settings["n_points"], settings["target_sites"]
    arrays = np.load(tmp_path / "block.npz")
    triangles = arrays["trajectory_triangles"]
    assert len(arrays["trajectory_reference"]) == disk + block
    in_disk = np.all(triangles < disk, axis=1)
    assert np.all(np.all(triangles >= disk, axis=1) | in_disk)   # no triangle joins the two bodies
    assert (~in_disk).sum() == 9 * (24 + 23)   # the 24 x 8 d0 block: 10 rows of 25 and 24 sites, 47 cells between two
    steps, table = read_frames(tmp_path / "block.dump")
    assert table.shape[1] == disk + block and steps[0] == 0
    pushes = table[:, :disk, 8].sum(axis=1)
    assert pushes.max() > 0 and np.allclose(table[:, disk:, 8].sum(axis=1), -pushes, atol=1e-6 * pushes.max())
    rows, summary = trajectory_table(record)
    assert len(rows) == len(steps) and summary["largest_compression"]["min_strain"] < 0
    assert render(record, tmp_path / "block.gif", max_frames=4).frames == 4


def test_an_absorber_takes_the_waves_energy_and_keeps_it_in_the_balance():
    """A damped zone 1R wide inside the held sides and bottom of a 8R x 3R block: the energy it
    takes is in the balance (fix langevin at T = 0, tally yes), and what it takes is the waves'."""
    _, plain = _on("block", 0.0, target_thickness=3.0)
    scene, damped = _on("block", 0.0, target_thickness=3.0, target_absorber=1.0)
    parts = ("disk_translation_after", "disk_spin_after", "disk_internal_after", "target_energy_after",
             "interaction_energy_after", "absorbed_energy_after")
    assert sum(damped.results[k] for k in parts) == pytest.approx(1.0, abs=1e-6)
    assert abs(damped.energy_drift_max) < 1e-6
    assert damped.results["absorbed_energy_after"] > 1e-3 and damped.settings["target_absorber_sites"] > 0
    assert plain.settings["target_absorber_sites"] == 0
    with pytest.raises(SceneError, match="leaves no undamped block under the contact"):
        Scene(impact_velocity=0.1, target="block", target_absorber=2.0, **FAST_BLOCK)
