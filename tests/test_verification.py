"""The verification rule: reruns a seeded share of tuned records at the paper's settings."""

import pytest

from diskimpact import verification
from diskimpact.runner import run_impact
from diskimpact.scene import Scene
from diskimpact.tolerance import Choice, Tolerance


def _tuned(folder, name, velocity, dt, error=1e-3, temperature=0.0, seed=1):
    scene = Scene(model="A", radius=4, impact_velocity=velocity, dt=dt, temperature=temperature, seed=seed)
    choice = Choice(tolerance=Tolerance("cor", error), settings={"dt": dt}, predicted_error=error / 2,
                    fallback=False, note="test")
    run_impact(scene, folder / f"{name}.json", tags={"study": folder.name}, tolerance=choice.to_dict())


@pytest.fixture
def runs(tmp_path):
    runs = tmp_path / "runs"
    (runs / "cor_vs_velocity").mkdir(parents=True)
    for k, v in enumerate((0.05, 0.1, 0.2)):
        _tuned(runs / "cor_vs_velocity", f"v{k}", v, 6.4e-3)
    run_impact(Scene(model="A", radius=4, impact_velocity=0.1), runs / "cor_vs_velocity" / "paper.json")
    return runs


def test_picks_are_seeded_per_study_and_only_among_tuned_records(runs):
    chosen, total = verification.picks(runs, 0.5, seed=3)
    assert total == 4 and len(chosen) == 2 and all("paper" not in p.name for p in chosen)
    assert verification.picks(runs, 0.5, seed=3)[0] == chosen


def test_a_difference_within_the_tolerance_passes_and_one_beyond_fails(runs, tmp_path):
    part = tmp_path / "part0.json"
    verification.run_part(runs, 1.0, 1, 0, 1, part, progress=lambda text: None)
    rows = verification.write_table([part], tmp_path / "verification.csv")
    (row,) = rows
    assert row["checked"] == 3 and row["passed"] and row["largest_difference"] < 1e-3
    assert verification.check(tmp_path / "verification.csv") == 0
    (runs / "cor_vs_velocity" / "tight").mkdir()
    _tuned(runs / "cor_vs_velocity" / "tight", "v", 0.2, 0.025, error=1e-9)   # 0.025 is off by more at 0.2 c
    verification.run_part(runs, 1.0, 1, 0, 1, part, progress=lambda text: None)
    verification.write_table([part], tmp_path / "verification.csv")
    assert verification.check(tmp_path / "verification.csv") == 1


def test_nothing_to_verify_fails_loudly(tmp_path, capsys):
    runs = tmp_path / "runs"
    (runs / "s").mkdir(parents=True)
    run_impact(Scene(model="A", radius=4, impact_velocity=0.1), runs / "s" / "paper.json")
    part = tmp_path / "p.json"
    verification.run_part(runs, 0.05, 1, 0, 1, part, progress=lambda text: None)
    verification.write_table([part], tmp_path / "v.csv")
    assert verification.check(tmp_path / "v.csv") == 1
    assert "nothing" in capsys.readouterr().err


def test_samples_under_a_standard_error_tolerance_are_held_to_the_bias_they_were_promised(tmp_path):
    """T > 0 samples chosen by standard_error=F: their paired mean difference from the paper-step
    reruns must stay within the largest predicted bias plus three standard errors."""
    runs = tmp_path / "runs"
    folder = runs / "temperature_sweep"
    folder.mkdir(parents=True)
    for seed in (1, 2, 3):
        scene = Scene(model="A", radius=4, impact_velocity=0.1, dt=6.4e-3, temperature=0.02, seed=seed)
        choice = Choice(tolerance=Tolerance("standard_error", 0.25), settings={"dt": 6.4e-3},
                        predicted_error=1e-3, fallback=False, note="test", standard_error=4e-3, samples=3)
        run_impact(scene, folder / f"s{seed}.json", tags={"study": "temperature_sweep"}, tolerance=choice.to_dict())
    part = tmp_path / "part0.json"
    verification.run_part(runs, 1.0, 1, 0, 1, part, progress=lambda text: None)
    (row,) = verification.write_table([part], tmp_path / "verification.csv")
    assert row["measure"] == "standard_error" and row["tolerance"] == 1e-3 and row["checked"] == 3
    assert row["bound"] == pytest.approx(1e-3 + 3 * row["standard_error"])
