"""Where a tool writes (diskimpact.output_files): an output it cannot write is refused in one
line with exit 2 before anything is read, a missing folder is made, and a write that fails (a
full disk) ends in one line with exit 1, the file that was there kept and no partial file left.
Shown for the tools that read a record's side files: `python -m diskimpact.analysis trajectory`
and `figure6`, and `diskimpact movie`."""

import errno

import pytest

from diskimpact.analysis.__main__ import main as analysis
from diskimpact.cli import main as diskimpact
from diskimpact.output_files import staged, unwritable
from side_file_helpers import make_records, one_error_line


@pytest.fixture(scope="module")
def record(tmp_path_factory):
    return make_records(tmp_path_factory.mktemp("outputs"), models=("L",))["L"]


def _command(tool, record, out):
    """The argument list of `tool` on `record` writing `out` (its second output beside it)."""
    if tool == "trajectory":
        return ["trajectory", str(record), str(out), str(out.with_suffix(".json"))]
    if tool == "figure6":
        return ["figure6", str(record), str(out)]
    return ["movie", str(record), "--out", str(out), "--max-frames", "3", "--dpi", "20"]


def _run(tool, record, out, capsys):
    status = (diskimpact if tool == "movie" else analysis)(_command(tool, record, out))
    return status, capsys.readouterr()


SUFFIX = {"trajectory": ".csv", "figure6": ".png", "movie": ".gif"}
TOOLS = list(SUFFIX)


def _unwritable_outputs(tmp_path, suffix):
    """{case: (output path, what the message says)}"""
    (tmp_path / "a file").write_text("not a folder")
    (tmp_path / f"taken{suffix}").mkdir()
    return {
        "a folder in the way": (tmp_path / f"taken{suffix}", "a folder is in the way"),
        "under a file": (tmp_path / "a file" / f"x{suffix}", "is a file, not a folder"),
        "deep under a file": (tmp_path / "a file" / "x" / "y" / f"x{suffix}", "is a file, not a folder"),
        "under /proc": (f"/proc/diskimpact-test/x{suffix}", "cannot write in /proc"),
        "in read-only /sys": (f"/sys/diskimpact-test{suffix}", "cannot write in /sys"),
    }


@pytest.mark.parametrize("case", ["a folder in the way", "under a file", "deep under a file", "under /proc",
                                  "in read-only /sys"])
@pytest.mark.parametrize("tool", TOOLS)
def test_an_output_that_cannot_be_written_is_refused_in_one_line_with_exit_2(tool, case, record, tmp_path, capsys):
    from pathlib import Path

    out, says = _unwritable_outputs(tmp_path, SUFFIX[tool])[case]
    before = sorted(p.name for p in tmp_path.iterdir())
    status, captured = _run(tool, record, Path(out), capsys)
    line = one_error_line(captured)
    assert status == 2 and says in line and str(out).split("/x")[0] in line, line
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_the_trajectory_table_makes_a_missing_folder(record, tmp_path, capsys):
    out = tmp_path / "new" / "folder" / "t.csv"
    status, _ = _run("trajectory", record, out, capsys)
    assert status == 0 and out.is_file() and out.with_suffix(".json").is_file()


@pytest.mark.slow
@pytest.mark.parametrize("tool", ["figure6", "movie"])
def test_a_figure_and_a_movie_make_a_missing_folder(tool, record, tmp_path, capsys):
    out = tmp_path / "new" / "folder" / f"x{SUFFIX[tool]}"
    status, captured = _run(tool, record, out, capsys)
    assert status == 0 and out.is_file(), captured.err


def _fill_the_disk(monkeypatch, tool):
    """Make the tool's write fail as on a full disk (ENOSPC), where it writes its file's bytes."""
    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    if tool == "trajectory":
        monkeypatch.setattr("csv.DictWriter.writerows", full)
    elif tool == "figure6":
        monkeypatch.setattr("matplotlib.figure.Figure.savefig", full)
    else:
        monkeypatch.setattr("PIL.Image.Image.save", full)


@pytest.mark.parametrize("tool", [pytest.param(tool, marks=pytest.mark.slow) if tool == "movie" else tool
                                  for tool in TOOLS])
def test_a_full_disk_ends_in_one_line_with_exit_1_keeping_the_file_there_was(tool, record, tmp_path, capsys,
                                                                              monkeypatch):
    out = tmp_path / f"x{SUFFIX[tool]}"
    out.write_bytes(b"the file there was")
    _fill_the_disk(monkeypatch, tool)
    status, captured = _run(tool, record, out, capsys)
    line = one_error_line(captured)
    assert status == 1 and "No space left on device" in line and str(tmp_path) in line, line
    assert out.read_bytes() == b"the file there was"
    assert sorted(p.name for p in tmp_path.iterdir()) == [out.name]


def test_unwritable_says_nothing_of_a_folder_the_writer_will_make(tmp_path):
    assert unwritable(tmp_path / "new" / "deeper" / "x.csv") is None
    assert not (tmp_path / "new").exists()


def test_a_staged_file_appears_whole_or_not_at_all(tmp_path):
    out = tmp_path / "sub" / "t.csv"
    with staged(out) as temporary:
        temporary.write_text("whole")
        assert not out.exists() and temporary.suffix == ".csv"
    assert out.read_text() == "whole"
    with pytest.raises(OSError, match="t.csv"):
        with staged(out) as temporary:
            temporary.write_text("cut")
            raise OSError(errno.ENOSPC, "No space left on device")
    assert out.read_text() == "whole" and sorted(p.name for p in out.parent.iterdir()) == ["t.csv"]
