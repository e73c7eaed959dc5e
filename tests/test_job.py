"""A job file (diskimpact.job): what the sheet writes and `impact|sweep --scene` reads; a bad one is
refused with one line and exit status 2 before anything runs."""

import io
import json

import pytest

from diskimpact.cli import main
from diskimpact.job import make_job, read_job
from diskimpact.record import load_record
from diskimpact.scene import Scene, SceneError

SCENE = Scene(model="A", impact_velocity=0.1, radius=4)


def test_a_job_reads_back_what_was_written():
    job = make_job(SCENE, None, {"study": "s"}, (1, 2), None)
    assert read_job(json.dumps(job), "x") == job
    assert Scene(**job["scene"]) == SCENE


def test_impact_runs_the_job_from_stdin_with_its_tags(tmp_path, monkeypatch, capsys):
    job = make_job(SCENE.with_(seed=7), None, {"study": "piped", "value": 3})
    monkeypatch.setattr("sys.stdin", io.StringIO(json.dumps(job)))
    assert main(["impact", "--scene", "-", "--out", str(tmp_path / "r.json")]) == 0
    record = load_record(tmp_path / "r.json")
    assert record.params == SCENE.with_(seed=7).to_dict() and record.tags == {"study": "piped", "value": 3}


def test_sweep_runs_the_seeds_of_the_job(tmp_path, capsys):
    path = tmp_path / "job.json"
    path.write_text(json.dumps(make_job(SCENE.with_(temperature=0.01), None, {"study": "s"}, (2, 3))))
    assert main(["sweep", "--scene", str(path), "--out", str(tmp_path / "s{seed}.json")]) == 0
    assert [load_record(tmp_path / f"s{seed}.json").params["seed"] for seed in (2, 3)] == [2, 3]


@pytest.mark.parametrize("text, message", [
    ("{", "not a JSON job"),
    ("[]", 'a job is a JSON object with a "scene" object'),
    ('{"scene": {"model": "A", "impact_velocity": 0.1}, "extra": 1}', "unknown key 'extra'"),
    ('{"scene": {"model": "A", "impact_velocity": -0.1}}', "impact_velocity must be a finite number > 0"),
    ('{"scene": {"model": "A"}}', "the job's scene"),
    ('{"scene": {"model": "Z", "impact_velocity": 0.1}}', "model must be one of"),
    ('{"scene": {"model": "A", "impact_velocity": 0.1}, "seeds": [1, 1]}', "distinct integers"),
    ('{"scene": {"model": "A", "impact_velocity": 0.1}, "tags": [1]}', "tags must be an object"),
    ('{"scene": {"model": "A", "impact_velocity": 0.1}, "trajectory": "x"}', "trajectory must be an integer"),
])
def test_a_bad_job_is_refused_with_one_line(tmp_path, capsys, text, message):
    path = tmp_path / "job.json"
    path.write_text(text)
    assert main(["impact", "--scene", str(path), "--out", str(tmp_path / "r.json")]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["job.json"]


def test_a_scene_flag_beside_the_job_is_refused(tmp_path, capsys):
    path = tmp_path / "job.json"
    path.write_text(json.dumps(make_job(SCENE)))
    assert main(["impact", "--scene", str(path), "--radius", "6"]) == 2
    assert "do not give --radius" in capsys.readouterr().err
    with pytest.raises(SceneError):
        read_job('{"scene": 1}', "x")


def test_the_command_line_bounds_dt_and_the_trajectory_as_the_config_does(tmp_path, capsys):
    assert main(["impact", "--model", "A", "--radius", "4", "--velocity", "0.1", "--dt", "2"]) == 2
    assert "dt must be a number in (0, 1]" in capsys.readouterr().err
    assert main(["impact", "--model", "A", "--radius", "4", "--velocity", "0.1", "--trajectory", "1000000000000",
                 "--out", str(tmp_path / "t.json")]) == 2
    assert "more steps between frames than the run may take (max_steps = 20000000)" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []
