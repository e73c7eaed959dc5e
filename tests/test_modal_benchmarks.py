"""Model B's benchmark scripts: --help only prints help; a tiny drift run counts its wall work."""

import json
from pathlib import Path
import subprocess
import sys

import pytest

ROOT = Path(__file__).resolve().parents[1]
DRIFT = ROOT / "benchmarks" / "integrator_drift.py"


def test_drift_benchmark_help_does_not_run_it(tmp_path):
    out = tmp_path / "drift.json"
    done = subprocess.run([sys.executable, str(DRIFT), "--help", "--out", str(out)], capture_output=True,
                          text=True, timeout=60, cwd=tmp_path)
    assert done.returncode == 0 and "usage:" in done.stdout and "--duration" in done.stdout
    assert not out.exists() and list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_drift_benchmark_compares_equal_cost_and_equal_dt(tmp_path):
    out = tmp_path / "drift.json"
    subprocess.run([sys.executable, str(DRIFT), "--modes", "10", "--duration", "3", "--out", str(out)],
                   check=True, capture_output=True, timeout=300, cwd=tmp_path)
    report = json.loads(out.read_text())
    assert out.with_suffix(".png").exists()
    equal_cost, equal_dt = report["comparisons"]["equal_wall_evaluations"], report["comparisons"]["equal_dt"]
    assert [run["wall_evaluations_per_step"] for run in equal_dt] == [1, 3, 4]  # strang, yoshida4, rk4
    evaluations = {run["wall_evaluations"] for run in equal_cost}
    assert max(evaluations) - min(evaluations) <= 1
    assert all(run["finite"] and run["contacts"] >= 1 for run in equal_cost + equal_dt)
