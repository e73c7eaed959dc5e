"""`diskimpact movie`: a run's trajectory drawn as a GIF, any model's from its record alone;
bad input refused with one line and exit status 2 before anything is drawn."""

import json

from hypothesis import given, strategies as st
import numpy as np
from PIL import Image
import pytest

from diskimpact import movie
from diskimpact.cli import main
from diskimpact.trajectory import read_frames

SMALL = ["--velocity", "0.1", "--radius", "5"]
FAST = ["--max-frames", "5", "--dpi", "20"]  # a few tiny frames keep each movie under a second or two


def _impact(folder, name, *args):
    out = folder / f"{name}.json"
    assert main(["impact", *args, "--out", str(out)]) == 0
    return out


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    """Small model L and model A runs with trajectories, and one without."""
    folder = tmp_path_factory.mktemp("runs")
    return {"L": _impact(folder, "l", "--model", "L", *SMALL, "--trajectory", "200"),
            "L sparse": _impact(folder, "l_sparse", "--model", "L", *SMALL, "--trajectory", "2000"),
            "A": _impact(folder, "a", "--model", "A", "--velocity", "0.1", "--radius", "6", "--trajectory", "200"),
            "none": _impact(folder, "plain", "--model", "L", *SMALL)}


def _dump_frames(record):
    steps, _ = read_frames(record.with_suffix(".dump"))
    return len(steps)


def _gif_frames(path):
    with Image.open(path) as image:
        return image.n_frames


def _refused(capsys, args, tmp_path):
    status = main(["movie", *args])
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert status == 2 and captured.out == ""
    assert len(lines) == 1 and lines[0].startswith("diskimpact: error:")
    assert not list(tmp_path.glob("*.gif")) and not list(tmp_path.glob("*.mp4"))
    return lines[0]


@pytest.mark.slow
@pytest.mark.parametrize("model", ["L", "A"])
def test_gif_holds_max_frames_of_the_dump(model, records, tmp_path, capsys):
    out = tmp_path / "impact.gif"
    assert main(["movie", str(records[model]), "--out", str(out), *FAST]) == 0
    assert _gif_frames(out) == min(5, _dump_frames(records[model]))
    assert capsys.readouterr().out.startswith(f"wrote {out}: {_gif_frames(out)} frames, ")


@pytest.mark.slow
def test_gif_of_a_short_dump_holds_every_frame(records, tmp_path):
    count = _dump_frames(records["L sparse"])
    assert 2 <= count < 40
    summary = movie.render(records["L sparse"], tmp_path / "all.gif", max_frames=40, dpi=20)
    assert summary.frames == count == _gif_frames(tmp_path / "all.gif")
    assert summary.bytes == (tmp_path / "all.gif").stat().st_size


@pytest.mark.slow
@pytest.mark.parametrize("color", sorted(movie.COLOURINGS))
def test_every_colouring_draws(color, records, tmp_path):
    out = tmp_path / f"{color}.gif"
    assert main(["movie", str(records["L"]), "--out", str(out), "--color", color, *FAST]) == 0
    assert _gif_frames(out) == 5


def test_movie_frames_keep_the_first_and_last_of_the_run(records):
    frames = movie.load_frames(records["L"], 5)
    record = json.loads(records["L"].read_text())
    radius = record["params"]["radius"]
    assert len(frames.times) == 5
    assert frames.times[0] == 0
    assert frames.times[-1] == pytest.approx(record["steps"] * record["params"]["dt"] / radius)
    steps, table = read_frames(records["L"].with_suffix(".dump"))
    np.testing.assert_allclose(frames.positions[-1], table[-1][:, 2:4] / radius)


@given(count=st.integers(1, 5000), max_frames=st.integers(2, 300))
def test_chosen_frames_are_evenly_spread_with_first_and_last(count, max_frames):
    chosen = movie.chosen_frames(count, max_frames)
    assert len(chosen) == min(count, max_frames)
    assert chosen[0] == 0 and chosen[-1] == count - 1
    assert np.all(np.diff(chosen) > 0)
    if count > max_frames:
        gaps = np.diff(chosen)
        assert gaps.max() - gaps.min() <= 1


def test_strain_colours_are_symmetric_about_zero(records):
    frames = movie.load_frames(records["L"], 5)
    values = movie.area_change(frames)
    low, high = movie.colour_limits(values, movie.COLOURINGS["strain"])
    assert low == -high and high == pytest.approx(np.abs(values).max())
    assert np.abs(values[0]).max() < 1e-9  # T = 0: the disk starts at rest shape


def test_mp4_without_ffmpeg_is_refused_before_drawing(records, tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(movie, "ffmpeg_available", lambda: False)
    line = _refused(capsys, [str(records["L"]), "--out", str(tmp_path / "impact.mp4")], tmp_path)
    assert movie.FFMPEG_MISSING in line


@pytest.mark.parametrize("name", ["impact.png", "impact.avi", "impact"])
def test_other_suffixes_are_refused(name, records, tmp_path, capsys):
    line = _refused(capsys, [str(records["L"]), "--out", str(tmp_path / name)], tmp_path)
    assert ".gif or .mp4" in line


def test_record_without_trajectory_is_refused_saying_how_to_get_one(records, tmp_path, capsys):
    line = _refused(capsys, [str(records["none"]), "--out", str(tmp_path / "impact.gif")], tmp_path)
    assert "--trajectory EVERY" in line


def test_record_whose_dump_is_missing_is_refused(records, tmp_path, capsys):
    copy = tmp_path / "moved.json"
    copy.write_text(records["L"].read_text().replace('"l.dump"', '"moved.dump"').replace('"l.npz"', '"moved.npz"'))
    (tmp_path / "moved.npz").write_bytes(records["L"].with_suffix(".npz").read_bytes())
    line = _refused(capsys, [str(copy), "--out", str(tmp_path / "impact.gif")], tmp_path)
    assert "missing" in line and "--trajectory EVERY" in line


@pytest.mark.parametrize("option", [["--max-frames", "1"], ["--fps", "0"], ["--dpi", "0"], ["--color", "heat"]])
def test_options_out_of_range_are_refused(option, records, tmp_path, capsys):
    _refused(capsys, [str(records["L"]), "--out", str(tmp_path / "impact.gif"), *option], tmp_path)
