"""The model A deck run by hand with plain `lmp`: its own checks of every variable, names with
spaces, and the same COR under MPI (the cluster path)."""

from pathlib import Path
import shutil
import re
import subprocess
import sys

import numpy as np
import pytest

from diskimpact.cli import main
from diskimpact.model_a.lammps_model import DECK

LMP = Path(sys.prefix) / "bin" / "lmp"


@pytest.fixture(scope="module")
def deck_folder(tmp_path_factory):
    """A folder to run the deck in with its default files (lammps_inputs/data/...) beside it,
    so that nothing it might write lands in the checkout."""
    folder = tmp_path_factory.mktemp("deck")
    shutil.copytree(DECK.parent, folder / DECK.parent.name)
    return folder


def test_deck_by_hand_reads_and_writes_quoted_names_with_spaces(tmp_path):
    folder = tmp_path / "my disks"
    assert main(["prepare", "--radius", "5", "--dir", str(folder)]) == 0
    names = {"datafile": folder / "disk_R5.data", "tablefile": folder / "wall.table",
             "seriesfile": folder / "a.series.txt", "resultfile": folder / "a.result.txt",
             "finaldata": folder / "a.final.data"}
    command = [str(LMP), "-in", str(DECK), "-log", "none", "-var", "v", "0.1", "-var", "dt", "0.0064"]
    for name, path in names.items():
        command += ["-var", name, f'"{path}"']
    run = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-2000:]
    assert all(path.exists() for path in names.values())
    assert sorted(p.name for p in tmp_path.iterdir()) == ["my disks"]


DECK_BAD_VALUES = {
    "v negative": ("v", "-0.1"), "v zero": ("v", "0"), "v at c": ("v", "1"),
    "T negative": ("T", "-0.01"), "dt zero": ("dt", "0"), "dt negative": ("dt", "-1e-3"),
    "a zero": ("a", "0"), "V0 negative": ("V0", "-1"), "eps zero": ("eps", "0"), "eps one": ("eps", "1"),
    "every zero": ("every", "0"), "every fractional": ("every", "2.5"), "maxsteps zero": ("maxsteps", "0"),
    "maxsteps fractional": ("maxsteps", "1.5"), "ntable one": ("ntable", "1"), "seed zero": ("seed", "0"),
    "margin negative": ("margin", "-1"), "thermalise negative": ("thermalise", "-1"), "driftmax zero": ("driftmax", "0"),
    "trajectory negative": ("trajectory", "-200"), "trajectory fractional": ("trajectory", "2.5"),
}


@pytest.mark.parametrize("name, value", DECK_BAD_VALUES.values(), ids=DECK_BAD_VALUES.keys())
def test_deck_refuses_a_bad_variable_naming_it_with_status_2(name, value, deck_folder):
    run = subprocess.run([str(LMP), "-in", str(DECK), "-log", "none", "-var", name, value], cwd=deck_folder,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    errors = [line for line in run.stdout.splitlines() if "ERROR" in line]
    assert errors == [f"ERROR: -var {name} " + errors[0].split(f"-var {name} ", 1)[1]]
    assert errors[0].endswith(f"got {value}")


def test_deck_refuses_a_run_whose_approach_outlasts_maxsteps(deck_folder, tmp_path):
    run = subprocess.run([str(LMP), "-in", str(DECK), "-log", "none", "-var", "v", "1e-6",
                          "-var", "seriesfile", str(tmp_path / "s.txt")],
                         cwd=deck_folder, capture_output=True, text=True, timeout=120)
    assert run.returncode == 2
    assert "ERROR: the approach alone takes 2.88e+08 steps" in run.stdout and "maxsteps 20000000" in run.stdout
    assert not (tmp_path / "s.txt").exists()


@pytest.mark.slow
@pytest.mark.parametrize("temperature", ["0", "0.01"])
def test_the_deck_under_mpi_gives_the_serial_cor(tmp_path, temperature):
    bin_folder = Path(sys.executable).parent
    subprocess.run([str(bin_folder / "diskimpact"), "prepare", "--radius", "6", "--dir", str(tmp_path)],
                   check=True, capture_output=True)
    deck = [str(bin_folder / "lmp"), "-in", str(DECK), "-log", "none", "-var", "datafile", str(tmp_path / "disk_R6.data"),
            "-var", "tablefile", str(tmp_path / "wall.table"), "-var", "dt", "0.0064", "-var", "v", "0.1",
            "-var", "T", temperature, "-var", "seed", "7"]
    results = {}
    for name, command in (("serial", deck), ("mpi", [str(bin_folder / "mpirun"), "-np", "2", *deck])):
        folder = tmp_path / name
        folder.mkdir()
        output = subprocess.run(command, cwd=folder, capture_output=True, text=True, check=True, timeout=300).stdout
        line = next(line for line in output.splitlines() if line.startswith("DISKIMPACT cor"))
        words = line.split()
        results[name] = (float(words[2]), int(words[words.index("steps") + 1]))
        if name == "mpi":
            assert "2 by 1 by 1 MPI processor grid" in output
    assert results["mpi"][1] == results["serial"][1]
    assert results["mpi"][0] == pytest.approx(results["serial"][0], abs=1e-8)


def test_a_random_networks_data_file_gives_each_spring_its_rest_length(tmp_path):
    # the deck's data file carries K and r0 per bond type: the random disk starts stress-free
    from diskimpact.model_a.deck_files import disk_springs, write_disk_data
    from diskimpact.network.random_network import build_random_disk

    disk = build_random_disk(6, 3)
    types, coefficients, style = disk_springs(disk)
    assert style == "harmonic" and len(coefficients) == len(np.unique(disk.rest_lengths)) > 1
    assert np.array_equal(np.array([r0 for _, r0 in coefficients])[types - 1], disk.rest_lengths)
    write_disk_data(tmp_path / "random.data", disk)
    from diskimpact.lammps_data import read_lammps_data

    assert np.array_equal(read_lammps_data(tmp_path / "random.data").bonds, disk.bonds)
    assert abs(_bond_energy(tmp_path / "random.data", "harmonic", tmp_path)) < 1e-20


def _bond_energy(datafile, style, folder):
    """LAMMPS' total bond energy (kappa d0^2, not per atom) of `datafile` with bond_style `style`."""
    commands = (f"units lj\ndimension 2\natom_style bond\nboundary f f p\nbond_style {style}\n"
                f"read_data {datafile}\ncomm_modify cutoff 3.0\nthermo_modify norm no\n"
                "variable e equal ebond\nrun 0\nprint \"EBOND $(v_e:%.17g)\"\n")
    (folder / "in.check").write_text(commands)
    run = subprocess.run([str(LMP), "-in", str(folder / "in.check"), "-log", "none"], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    return float(re.search(r"EBOND (\S+)", run.stdout).group(1))


@pytest.mark.parametrize("lattice", ["triangular", "random"])
def test_quartic_springs_in_lammps_are_the_exact_form(lattice, tmp_path):
    """bond_style class2 with the data file's (r0, kappa/2, 0, k_b/4) is V = kappa x^2/2 + k_b x^4/4
    in the stretch x = r - r0, bond by bond: LAMMPS' bond energy of a randomly strained disk
    against the form summed here (x up to 0.3 d0, where the quartic term is k_b x^2 / 2 of the
    harmonic one), and k_b = 0 stays harmonic."""
    from diskimpact.model_a.deck_files import disk_springs, write_disk_data
    from diskimpact.network import disks
    from diskimpact.network.lattice import bond_lengths

    disk = disks.disk({"radius": 5, "lattice": lattice, "network_seed": 2})
    quartic = 100.0
    types, coefficients, style = disk_springs(disk, quartic)
    assert style == "class2" and all(c[1:] == (0.5, 0.0, quartic / 4) for c in coefficients)
    strained = disk.positions + np.random.default_rng(5).uniform(-0.1, 0.1, disk.positions.shape)
    # the strained positions with the disk's own springs, as the deck reads them
    write_disk_data(tmp_path / "disk.data", type(disk)(disk.radius, strained, disk.bonds, disk.rest_lengths), quartic)
    rest = np.ones(len(disk.bonds)) if disk.rest_lengths is None else disk.rest_lengths
    x = bond_lengths(strained, disk.bonds) - rest
    exact = float(np.sum(0.5 * x**2 + 0.25 * quartic * x**4))
    assert 0.1 < float(np.sum(0.25 * quartic * x**4)) / exact   # the quartic term matters
    assert _bond_energy(tmp_path / "disk.data", "class2", tmp_path) == pytest.approx(exact, rel=1e-12)
    assert disk_springs(disk, 0.0)[2] == "harmonic"
