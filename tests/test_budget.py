"""The cost budget (diskimpact.budget): a command whose runs would take more than an hour on one
core, more than 4 GB, or a dump of more than 0.2 GB is refused before any run starts, in one
line that gives the estimate and the flag that allows it; every workflow job fits it."""

from pathlib import Path

import pytest
import yaml

from diskimpact import budget
from diskimpact.cli import main
from diskimpact.job import job_scene
from diskimpact.scene import Scene
from diskimpact.sheet import build_sheet
from run_stubs import WouldRun

ROOT = Path(__file__).resolve().parents[1]


def _refusal(argv, capsys):
    assert main(argv) == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("diskimpact: error:"), captured.err
    return lines[0]


# (argv, the flag that allows it)
OVER_BUDGET = {
    "model A at R = 400": (["impact", "--model", "A", "--radius", "400", "--velocity", "0.1"], "--max-hours"),
    "model L at R = 400": (["impact", "--model", "L", "--radius", "400", "--velocity", "0.1"], "--max-hours"),
    "100 samples of model A at R = 100": (["sweep", "--model", "A", "--radius", "100", "--velocity", "0.1",
                                           "--seeds", "1-100", "--out", "r{seed}.json"], "--max-hours"),
    "a dump every 20 steps": (["impact", "--model", "A", "--radius", "20", "--velocity", "0.01",
                               "--trajectory", "20", "--out", "a.json"], "--max-dump"),
    "model A at R = 400 in 0.5 GB": (["impact", "--model", "A", "--radius", "400", "--velocity", "0.1",
                                      "--max-hours", "10", "--max-memory", "0.5"], "--max-memory"),
}


@pytest.mark.parametrize("argv, flag", OVER_BUDGET.values(), ids=OVER_BUDGET.keys())
def test_a_run_over_its_budget_is_refused_with_the_estimate_and_the_flag_that_allows_it(
        argv, flag, tmp_path, monkeypatch, stubbed_runs, capsys):
    monkeypatch.chdir(tmp_path)
    line = _refusal(argv, capsys)
    allowed = line.partition(f"{flag} ")[2].split()[0]
    assert float(allowed) > 0, line
    with pytest.raises(WouldRun):          # the value the message names lets it through
        main([*argv, flag, allowed])
    assert list(tmp_path.iterdir()) == []


def test_the_refusal_gives_the_time_and_what_it_is_made_of(stubbed_runs, capsys):
    line = _refusal(["impact", "--model", "A", "--radius", "400", "--velocity", "0.1"], capsys)
    assert "at least 9.7" in line and " h on one core" in line and "580381 points" in line, line


@pytest.mark.parametrize("value", ["0", "-1", "nan", "inf"])
@pytest.mark.parametrize("flag", ["--max-hours", "--max-memory", "--max-dump"])
def test_a_budget_that_is_no_positive_number_is_refused(flag, value, stubbed_runs, capsys):
    line = _refusal(["impact", "--model", "B", "--velocity", "0.1", flag, value], capsys)
    assert flag in line


def test_the_estimate_grows_with_the_disk_and_with_the_steps():
    small, large = (budget.estimate(Scene(model="A", impact_velocity=0.1, radius=r)) for r in (10, 20))
    assert large.work == 1459 and small.work < large.work
    assert large.seconds > 2 * small.seconds and large.memory_bytes > small.memory_bytes
    fast, slow = (budget.estimate(Scene(model="B", impact_velocity=v, modes=40)) for v in (0.1, 0.01))
    assert slow.steps > fast.steps and slow.seconds > fast.seconds


def test_the_dump_estimate_is_frames_times_sites_times_a_sites_bytes():
    scene = Scene(model="L", impact_velocity=0.1, radius=20)
    estimate = budget.estimate(scene, trajectory=200)
    frames = estimate.steps / 200 + 1
    assert estimate.dump_bytes == pytest.approx(frames * 1459 * budget.DUMP_BYTES_PER_SITE)
    assert budget.estimate(scene).dump_bytes == 0


def test_model_l_in_normal_modes_counts_its_window_and_its_dense_matrix():
    narrow, wide = (Scene(model="L", impact_velocity=0.1, radius=12, form="modes", window=w) for w in (6.0, 800.0))
    assert narrow.spec.run_work(narrow)[0] < wide.spec.run_work(wide)[0]
    assert narrow.spec.memory_bytes(narrow) == wide.spec.memory_bytes(wide)   # the matrix, not the window


def _workflow_jobs():
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    calibration = ROOT / "results" / "calibration" / "calibration.csv"
    for name, profile in config["profiles"].items():
        for row in build_sheet(profile, calibration).rows:
            job = row.job(calibration)
            yield name, row, [job_scene(job, seed) for seed in (row.seeds or (job["scene"].get("seed", 1),))]


def test_every_workflow_job_fits_the_default_budget():
    jobs = 0
    for name, row, scenes in _workflow_jobs():
        budget.check_budget(scenes, trajectory=row.trajectory)
        jobs += 1
    assert jobs > 100


def test_a_long_run_within_the_budget_says_how_long_it_will_take_at_least(stubbed_runs, capsys):
    with pytest.raises(WouldRun):
        main(["impact", "--model", "B", "--modes", "40", "--velocity", "1e-6"])
    line, = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("diskimpact: the run will take at least ") and " min on one core" in line, line
