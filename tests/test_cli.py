"""The `diskimpact` command line: one JSON record out, bad input refused with exit status 2."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from diskimpact.cli import main
from diskimpact.record import REQUIRED_KEYS

CLI = Path(sys.prefix) / "bin" / "diskimpact"

BAD_INPUTS = {
    "zero velocity": ["--model", "A", "--velocity", "0"],
    "negative velocity": ["--model", "A", "--velocity", "-0.1"],
    "negative temperature": ["--model", "A", "--velocity", "0.1", "--temperature", "-0.01"],
    "disk too small": ["--model", "A", "--velocity", "0.1", "--radius", "2"],
    "zero time step": ["--model", "A", "--velocity", "0.1", "--dt", "0"],
    "negative time step": ["--model", "A", "--velocity", "0.1", "--dt", "-1e-3"],
    "unknown model": ["--model", "C", "--velocity", "0.1"],
    "velocity not a number": ["--model", "A", "--velocity", "fast"],
    "unknown wall": ["--model", "A", "--velocity", "0.1", "--wall-form", "hard"],
    "infinite time step": ["--model", "A", "--velocity", "0.1", "--dt", "inf"],
    "infinite temperature": ["--model", "B", "--velocity", "0.1", "--temperature", "inf"],
    "infinite wall decay": ["--model", "A", "--velocity", "0.1", "--wall-decay", "inf"],
    "vanishing velocity": ["--model", "A", "--velocity", "1e-300"],
    "another model's knob": ["--model", "B", "--velocity", "0.1", "--radius", "40"],
}


@pytest.mark.parametrize("args", BAD_INPUTS.values(), ids=BAD_INPUTS.keys())
def test_bad_input_exits_2_with_one_message_and_writes_nothing(args, tmp_path, capsys):
    out = tmp_path / "record.json"
    status = main(["impact", *args, "--out", str(out)])
    captured = capsys.readouterr()
    assert status == 2
    assert captured.out == ""
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("diskimpact: error:")
    assert list(tmp_path.iterdir()) == []


def test_impact_prints_and_writes_one_record(tmp_path):
    out = tmp_path / "run.json"
    result = subprocess.run([str(CLI), "impact", "--model", "A", "--radius", "5", "--velocity", "0.1",
                             "--out", str(out)], capture_output=True, text=True, check=True)
    printed = json.loads(result.stdout)
    written = json.loads(out.read_text())
    assert printed == written
    assert all(key in written for key in REQUIRED_KEYS)
    assert written["model"] == "A" and written["params"]["radius"] == 5
    assert 0 < written["cor"] < 1
    assert (tmp_path / written["outputs"]["series"]).exists()


def test_a_model_a_impact_imports_no_scipy_matplotlib_jsonschema_or_mdanalysis(tmp_path):
    """What its own run does not use it does not import (each costs tens of ms of the command)."""
    check = ("import sys; from diskimpact.cli import main; "
             f"status = main(['impact', '--model', 'A', '--radius', '5', '--velocity', '0.1', "
             f"'--tolerance', '1e-3', '--out', {str(tmp_path / 'a.json')!r}]); "
             "print(status, sorted(m for m in ('scipy', 'matplotlib', 'jsonschema', 'MDAnalysis') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", check], capture_output=True, text=True)
    assert done.stdout.splitlines()[-1] == "0 []", done.stderr


def test_prepare_writes_files_the_deck_reads(tmp_path, capsys):
    assert main(["prepare", "--radius", "7", "--dir", str(tmp_path)]) == 0
    assert (tmp_path / "disk_R7.data").exists() and (tmp_path / "wall.table").exists()
    assert "lmp -in lammps_inputs/impact_A.lmp" in capsys.readouterr().out


def test_sweep_writes_one_record_per_seed(tmp_path, capsys):
    pattern = str(tmp_path / "v0.1_s{seed}.json")
    assert main(["sweep", "--model", "A", "--radius", "4", "--velocity", "0.1", "--temperature", "0.01",
                 "--seeds", "1-3", "--out", pattern]) == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [line["seed"] for line in lines] == [1, 2, 3]
    records = [json.loads((tmp_path / f"v0.1_s{seed}.json").read_text()) for seed in (1, 2, 3)]
    assert [r["params"]["seed"] for r in records] == [1, 2, 3]
    assert len({r["cor"] for r in records}) == 3


@pytest.mark.parametrize("args", [["--seeds", "1-3", "--out", "x.json"],
                                  ["--seeds", "x", "--out", "x{seed}.json"],
                                  ["--seeds", "1,1", "--out", "x{seed}.json"],
                                  ["--seeds", "1-2", "--out", "x{seed}.json", "--temperature", "-1"]],
                         ids=["no seed in pattern", "bad seeds", "repeated seed", "bad temperature"])
def test_bad_sweep_input_exits_2_and_writes_nothing(args, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["sweep", "--model", "A", "--velocity", "0.1", *args]) == 2
    assert capsys.readouterr().err.startswith("diskimpact: error:")
    assert list(tmp_path.iterdir()) == []


def test_prepare_refuses_an_infinite_wall(tmp_path, capsys):
    assert main(["prepare", "--wall-decay", "inf", "--dir", str(tmp_path / "out")]) == 2
    assert not (tmp_path / "out").exists()


def test_out_without_json_suffix_is_refused(tmp_path, capsys):
    assert main(["impact", "--model", "B", "--modes", "10", "--velocity", "0.1",
                 "--out", str(tmp_path / "run_v0.1")]) == 2
    assert "ending in .json" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_tags_keep_their_type(tmp_path, capsys):
    out = tmp_path / "r.json"
    assert main(["impact", "--model", "B", "--modes", "10", "--velocity", "0.1", "--tag", "value=25",
                 "--tag", "knob=wall_decay", "--tag", "series=2", "--tag", "empty=", "--out", str(out)]) == 0
    assert json.loads(out.read_text())["tags"] == {"value": 25, "knob": "wall_decay", "series": 2, "empty": ""}
