"""Issue 11 (faults) on the command line, the model runs and the deck: file names with spaces,
outputs that cannot be written, runs that would never finish, extreme values, leftovers of a
failed run, the deck's own checks, progress lines and one-line LAMMPS errors."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from diskimpact.cli import main
from diskimpact.lammps_driver import DECK

CLI = Path(sys.prefix) / "bin" / "diskimpact"
LMP = Path(sys.prefix) / "bin" / "lmp"
ROOT = DECK.parents[1]
FAST_A = ["--model", "A", "--radius", "5", "--dt", "0.0064", "--velocity", "0.1"]  # a run well under 1 s


def _one_error_line(captured, prefix="diskimpact: error:"):
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(prefix), captured.err
    return lines[0]


# ---- item 5: a space in a file name ----------------------------------------------------------

def test_model_a_runs_with_a_space_in_out_and_in_tmpdir(tmp_path):
    scratch = tmp_path / "tmp dir"
    scratch.mkdir()
    run = subprocess.run([str(CLI), "impact", *FAST_A, "--out", "my runs/a.json"], cwd=tmp_path,
                         env=os.environ | {"TMPDIR": str(scratch)}, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["my runs", "tmp dir"]  # no stray `my`
    assert sorted(p.name for p in (tmp_path / "my runs").iterdir()) == ["a.final.data", "a.json", "a.npz"]
    assert list(scratch.iterdir()) == []
    assert 0 < json.loads(run.stdout)["cor"] < 1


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


def test_prepare_prints_a_deck_command_that_quotes_a_spaced_folder(tmp_path, capsys):
    assert main(["prepare", "--radius", "5", "--dir", str(tmp_path / "my disk")]) == 0
    assert f"""-var datafile '"{tmp_path / 'my disk' / 'disk_R5.data'}"'""" in capsys.readouterr().out


# ---- item 13: the deck's own checks ----------------------------------------------------------

DECK_BAD_VALUES = {
    "v negative": ("v", "-0.1"), "v zero": ("v", "0"), "v at c": ("v", "1"),
    "T negative": ("T", "-0.01"), "dt zero": ("dt", "0"), "dt negative": ("dt", "-1e-3"),
    "a zero": ("a", "0"), "V0 negative": ("V0", "-1"), "eps zero": ("eps", "0"), "eps one": ("eps", "1"),
    "every zero": ("every", "0"), "every fractional": ("every", "2.5"), "maxsteps zero": ("maxsteps", "0"),
    "maxsteps fractional": ("maxsteps", "1.5"), "ntable one": ("ntable", "1"), "seed zero": ("seed", "0"),
    "margin negative": ("margin", "-1"), "driftmax zero": ("driftmax", "0"),
}


@pytest.mark.parametrize("name, value", DECK_BAD_VALUES.values(), ids=DECK_BAD_VALUES.keys())
def test_deck_refuses_a_bad_variable_naming_it_with_status_2(name, value, tmp_path):
    run = subprocess.run([str(LMP), "-in", str(DECK), "-log", "none", "-var", name, value], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    errors = [line for line in run.stdout.splitlines() if "ERROR" in line]
    assert errors == [f"ERROR: -var {name} " + errors[0].split(f"-var {name} ", 1)[1]]
    assert errors[0].endswith(f"got {value}")


def test_deck_refuses_a_run_whose_approach_outlasts_maxsteps(tmp_path):
    run = subprocess.run([str(LMP), "-in", str(DECK), "-log", "none", "-var", "v", "1e-6",
                          "-var", "seriesfile", str(tmp_path / "s.txt")],
                         cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert run.returncode == 2
    assert "ERROR: the approach alone takes 2.88e+08 steps" in run.stdout and "maxsteps 20000000" in run.stdout
    assert not (tmp_path / "s.txt").exists()
