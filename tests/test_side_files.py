"""The files beside a record (diskimpact.record.side_files) are checked before use: a .npz, a
dump or a .final.data that is missing, cut, garbled or not what its record says is refused
with SideFileError, one line naming the file and the field; every good file is read as before."""

import json
from pathlib import Path

import numpy as np
import pytest

from diskimpact.lammps_data import DataFileError, read_lammps_data
from diskimpact.record import load_record
from diskimpact.record.side_files import DIGEST_KEY, SideFileError, check_final_data, read_dump, read_series
from diskimpact.trajectory import TrajectoryError, frame_steps, read_frames
from side_file_helpers import copy_record, make_records, one_error_line, rewrite_npz, side

COMMITTED_RUNS = Path(__file__).resolve().parents[1] / "results" / "runs"


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    return make_records(tmp_path_factory.mktemp("side files"))


@pytest.fixture
def l_copy(records, tmp_path):
    """A copy of the model L record and its side files, to corrupt."""
    return copy_record(records["L"], tmp_path / "copy")


def _refused(record_path, read, match):
    """The SideFileError `read(record_path, record)` raises: one line naming the file and `match`."""
    record = load_record(record_path)
    with pytest.raises(SideFileError) as error:
        read(record_path, record)
    message = str(error.value)
    assert "\n" not in message and len(message) < 400, message
    assert str(record_path.parent) in message and match in message, message
    return message


def _series(record_path, record):
    return read_series(record_path, record)


def _dump(record_path, record):
    return read_dump(record_path, record, read_series(record_path, record))


def _final_data(record_path, record):
    return check_final_data(record_path, record, read_series(record_path, record))


# ---- every good file is read -------------------------------------------------------------------

@pytest.mark.parametrize("model", ["L", "A", "B"])
def test_good_side_files_of_every_model_are_read_as_written(records, model):
    path = records[model]
    record = load_record(path)
    series = read_series(path, record)
    with np.load(side(path, ".npz")) as written:
        assert sorted(series) == sorted(written.files)
        for key in written.files:
            assert np.array_equal(series[key], written[key]), key
    steps, table = read_dump(path, record, series)
    assert list(steps) == frame_steps(record.steps, record.settings["trajectory_every"])
    assert table.shape == (record.settings["trajectory_frames"], len(series["trajectory_reference"]), 9)
    assert check_final_data(path, record, series) == side(path, ".final.data")


def test_every_committed_series_and_final_configuration_is_read():
    found = sorted(COMMITTED_RUNS.rglob("*.npz"))
    assert found
    for npz in found:
        path = npz.with_suffix(".json")
        record = load_record(path)
        check_final_data(path, record, read_series(path, record))


def test_a_run_keeps_the_dumps_sha256_in_its_series(records):
    from diskimpact.record.side_files import file_sha256

    series = read_series(records["L"], load_record(records["L"]))
    assert str(series[DIGEST_KEY]) == file_sha256(side(records["L"], ".dump"))


# ---- the .npz -----------------------------------------------------------------------------------

NPZ_BYTES = {
    "cut to half": lambda data: data[:len(data) // 2],
    "cut to its first byte": lambda data: data[:1],
    "empty": lambda data: b"",
    "garbage": lambda data: bytes(range(256)) * 8,
    "a damaged member": lambda data: data[:200] + bytes(b ^ 0x5A for b in data[200:210]) + data[210:],
    "text": lambda data: b"time,force\n0,1\n",
}


@pytest.mark.parametrize("corrupt", NPZ_BYTES.values(), ids=NPZ_BYTES.keys())
def test_a_cut_or_garbled_npz_is_refused(l_copy, corrupt):
    npz = side(l_copy, ".npz")
    npz.write_bytes(corrupt(npz.read_bytes()))
    _refused(l_copy, _series, "l.npz: ")


def _nan_at(key, value=np.nan):
    def change(arrays):
        arrays[key] = arrays[key].astype(float)
        arrays[key].flat[len(arrays[key].flat) // 2] = value
    return change


NPZ_EDITS = {
    "force NaN": (_nan_at("force"), "force: 1 non-finite"),
    "force infinite": (_nan_at("force", np.inf), "force: 1 non-finite"),
    "trajectory_reference NaN": (_nan_at("trajectory_reference"), "trajectory_reference: 1 non-finite"),
    "trajectory_reference -inf": (_nan_at("trajectory_reference", -np.inf), "trajectory_reference: 1 non-finite"),
    "final_positions NaN": (_nan_at("final_positions"), "final_positions: 1 non-finite"),
    "disk_radius NaN": (_nan_at("disk_radius"), "disk_radius: 1 non-finite"),
    "no force": (lambda a: a.pop("force"), "force: missing"),
    "no trajectory_reference": (lambda a: a.pop("trajectory_reference"), "trajectory_reference: missing"),
    "no disk_radius": (lambda a: a.pop("disk_radius"), "disk_radius: missing"),
    "force a row short": (lambda a: a.update(force=a["force"][:-1]), "force: shape"),
    "force two-dimensional": (lambda a: a.update(force=a["force"].reshape(-1, 1)), "force: shape"),
    "time a row short": (lambda a: a.update(time=a["time"][:-1]), "compression: shape"),
    "positions in 3D": (lambda a: a.update(initial_positions=np.zeros((len(a["initial_positions"]), 3))),
                        "initial_positions: shape"),
    "a point fewer than the record's": (lambda a: a.update(initial_positions=a["initial_positions"][1:],
                                                           final_positions=a["final_positions"][1:]),
                                        "initial_positions: shape"),
    "final positions a point short": (lambda a: a.update(final_positions=a["final_positions"][1:]),
                                      "final_positions: shape"),
    "a bond fewer than the record's": (lambda a: a.update(bonds=a["bonds"][1:]), "bonds: shape"),
    "bonds as floats": (lambda a: a.update(bonds=a["bonds"].astype(float)), "bonds: holds float64"),
    "force as integers": (lambda a: a.update(force=a["force"].astype(np.int64)), "force: holds int64"),
    "a bond to no point": (lambda a: a["bonds"].__setitem__((0, 0), 10_000), "bonds: an index outside"),
    "a negative triangle corner": (lambda a: a["triangles"].__setitem__((0, 1), -1), "triangles: an index outside"),
    "masses a site short": (lambda a: a.update(trajectory_masses=a["trajectory_masses"][1:]),
                            "trajectory_masses: shape"),
    "a mass of zero": (lambda a: a["trajectory_masses"].__setitem__(0, 0.0), "trajectory_masses: a mass"),
    "a trajectory triangle to no site": (lambda a: a["trajectory_triangles"].__setitem__((0, 2), 91),
                                         "trajectory_triangles: an index outside"),
    "another trajectory_every": (lambda a: a.update(trajectory_every=np.int64(200)), "trajectory_every: 200"),
    "another disk radius": (lambda a: a.update(disk_radius=np.float64(6.0)), "disk_radius: 6"),
    "time backwards": (lambda a: a.update(time=a["time"][::-1].copy()), "time: not increasing"),
    "a digest of no dump": (lambda a: a.update({DIGEST_KEY: np.str_("0" * 10)}), f"{DIGEST_KEY}: not a sha256"),
}


@pytest.mark.parametrize("edit", NPZ_EDITS.values(), ids=NPZ_EDITS.keys())
def test_an_npz_edited_out_of_shape_is_refused_naming_the_key(l_copy, edit):
    change, says = edit
    rewrite_npz(side(l_copy, ".npz"), change)
    _refused(l_copy, _series, f"l.npz: {says}")


def test_a_pickled_array_is_refused_not_unpickled(l_copy):
    rewrite_npz(side(l_copy, ".npz"), lambda a: a.update(force=np.array([{"a": 1}] * len(a["time"]), dtype=object)))
    _refused(l_copy, _series, "not a readable .npz")


def test_a_missing_npz_is_refused(l_copy):
    side(l_copy, ".npz").unlink()
    message = _refused(l_copy, _series, "l.npz: missing")
    assert "rerun its impact" in message


# ---- the dump -----------------------------------------------------------------------------------

def _split(text):
    """A dump's frames, each as its text."""
    return ["ITEM: TIMESTEP" + part for part in text.split("ITEM: TIMESTEP")[1:]]


def _drop_a_site(frame):
    """The frame with its last site gone and its count one less."""
    lines = frame.splitlines(keepends=True)
    lines[3] = f"{int(lines[3]) - 1}\n"
    return "".join(lines[:-1])


def _set_field(text, site, column, value):
    """The dump with field `column` of site `site`'s line in frame 0 set to `value`."""
    head, sep, rest = text.partition(f"\n{site} 1 ")
    line, newline, tail = rest.partition("\n")
    fields = f"{site} 1 {line}".split()
    fields[column] = value
    return head + "\n" + " ".join(fields) + newline + tail


DUMP_EDITS = {
    "cut to half": (lambda t: t[:len(t) // 2], "frame"),
    "cut to half its frames": (lambda t: "".join(_split(t)[:len(_split(t)) // 2]), "frames: "),
    "a frame dropped": (lambda t: "".join(f for k, f in enumerate(_split(t)) if k != 2), "frames: "),
    "a site fewer in every frame": (lambda t: "".join(_drop_a_site(f) for f in _split(t)), "sites: 90"),
    "a site fewer in one frame": (lambda t: "".join(_drop_a_site(f) if k == 1 else f for k, f in enumerate(_split(t))),
                                  "frame 1: "),
    "a NaN position": (lambda t: _set_field(t, 5, 2, "nan"), "frame 0: a site's x is not finite"),
    "an infinite velocity": (lambda t: _set_field(t, 6, 6, "-inf"), "frame 0: a site's vy is not finite"),
    "a word for a number": (lambda t: _set_field(t, 7, 3, "x"), "frame 0: site line 7"),
    "ids out of order": (lambda t: t.replace("\n1 1 ", "\n2 1 ", 1), "frame 0: the ids"),
    "another column": (lambda t: t.replace("v_wallforce", "v_other", 1), "frame 0: columns"),
    "no box": (lambda t: t.replace("ITEM: BOX BOUNDS ff ff pp", "ITEM: BOUNDS", 1), "frame 0: expected"),
    "a box of NaN": (lambda t: t.replace("-0.5 0.5", "nan 0.5", 1), "frame 0: the box's z bounds"),
    "a count that is no number": (lambda t: t.replace("ITEM: NUMBER OF ATOMS\n91", "ITEM: NUMBER OF ATOMS\nx", 1),
                                  "frame 0: the number of atoms"),
    "a digit changed": (lambda t: t[:-40] + ("1" if t[-40] != "1" else "2") + t[-39:], "sha256"),
    "empty": (lambda t: "", "no frames"),
    "garbage": (lambda t: "\x00\x01 garbage\n" * 50, "frame 0: expected"),
}


@pytest.mark.parametrize("edit", DUMP_EDITS.values(), ids=DUMP_EDITS.keys())
def test_a_cut_or_edited_dump_is_refused_naming_the_frame_or_field(l_copy, edit):
    change, says = edit
    dump = side(l_copy, ".dump")
    dump.write_text(change(dump.read_text()))
    message = _refused(l_copy, _dump, f"l.dump: ")
    assert says in message and "--trajectory EVERY" in message, message


def test_a_dump_of_non_ascii_bytes_is_refused(l_copy):
    dump = side(l_copy, ".dump")
    dump.write_bytes(dump.read_bytes()[:500] + b"\xff\xfe" + dump.read_bytes()[502:])
    _refused(l_copy, _dump, "l.dump: not a readable dump")


def test_the_dump_of_another_run_is_refused(records, l_copy):
    side(l_copy, ".dump").write_bytes(side(records["A"], ".dump").read_bytes())
    _refused(l_copy, _dump, "l.dump: ")


def test_a_record_made_before_the_digest_gets_the_layout_and_count_checks(l_copy):
    rewrite_npz(side(l_copy, ".npz"), lambda a: a.pop(DIGEST_KEY))
    record = load_record(l_copy)
    read_dump(l_copy, record, read_series(l_copy, record))  # the dump as written: read
    dump = side(l_copy, ".dump")
    dump.write_text("".join(_split(dump.read_text())[:-1]))
    _refused(l_copy, _dump, "frames: ")


def test_a_missing_dump_is_refused_saying_how_to_write_one(l_copy):
    side(l_copy, ".dump").unlink()
    _refused(l_copy, _dump, "--trajectory EVERY")


def test_the_dump_reader_names_the_frame_where_a_file_is_cut(records, tmp_path):
    text = side(records["L"], ".dump").read_text()
    cut = tmp_path / "cut.dump"
    cut.write_text(text[:len(text) * 3 // 4])
    with pytest.raises(TrajectoryError, match=r"cut.dump: frame \d+: cut short"):
        read_frames(cut)


# ---- the final configuration (.final.data) -------------------------------------------------------

def _set_data_field(text, section, number, column, change):
    """The data file with field `column` of line `number` (its id) of `section` changed by `change`."""
    head, keyword, rest = text.partition(f"\n{section}")
    lines = rest.split("\n")
    k = next(k for k, line in enumerate(lines) if line.split()[:1] == [str(number)])
    fields = lines[k].split()
    fields[column] = change(fields[column])
    lines[k] = " ".join(fields)
    return head + keyword + "\n".join(lines)


DATA_EDITS = {
    "cut to half": (lambda t: t[:len(t) // 2], "final.data: "),
    "empty": (lambda t: "", "lacks its 'atoms' line"),
    "garbage": (lambda t: "garbage 12\n" * 40, "no header line"),
    "an atom fewer in the header": (lambda t: t.replace("\n91 atoms\n", "\n90 atoms\n", 1), "Atoms: 91 lines"),
    "an atom line gone": (lambda t: t.replace("\n45 1 1 ", "\n#", 1), "Atoms: 90 lines"),
    "an atom moved": (lambda t: _set_data_field(t, "Atoms", 45, 3, lambda x: f"{float(x) + 1e-6!r}"),
                      "positions other than"),
    "a bond changed": (lambda t: _set_data_field(t, "Bonds", 5, 3, lambda j: str(int(j) % 91 + 1)),
                       "bonds: other than"),
    "an atom of another type": (lambda t: _set_data_field(t, "Atoms", 7, 2, lambda _: "2"), "a type that is not"),
    "a box of NaN": (lambda t: t.replace("xlo xhi", "xlo xhi").replace("-12.5 12.5 xlo", "nan 12.5 xlo", 1),
                     "box bounds"),
    "a narrow box": (lambda t: t.replace("-12.5 12.5 xlo", "-1.0 1.0 xlo", 1), "outside the box"),
    "an id twice": (lambda t: t.replace("\n2 1 1 ", "\n1 1 1 ", 1), "the ids are not each"),
    "an unknown section": (lambda t: t.replace("Masses", "Velocity", 1), "no header line"),
    "a word for a number": (lambda t: t.replace("\n3 1 1 ", "\n3 1 1 x", 1), "not a number"),
}


@pytest.mark.parametrize("edit", DATA_EDITS.values(), ids=DATA_EDITS.keys())
def test_a_cut_or_edited_final_data_is_refused(l_copy, edit):
    change, says = edit
    data = side(l_copy, ".final.data")
    data.write_text(change(data.read_text()))
    _refused(l_copy, _final_data, says)


def test_a_missing_final_data_is_refused(l_copy):
    side(l_copy, ".final.data").unlink()
    _refused(l_copy, _final_data, "l.final.data: missing")


def test_the_final_data_of_another_run_is_refused(records, tmp_path):
    """Model A's and L's small disks have the same points and bonds: the positions tell them apart."""
    copy = copy_record(records["L"], tmp_path / "copy")
    side(copy, ".final.data").write_bytes(side(records["A"], ".final.data").read_bytes())
    _refused(copy, _final_data, "positions other than")


def test_the_data_reader_reads_the_decks_disk():
    from diskimpact import paths

    disk = read_lammps_data(paths.deck("data/disk_R20.data"))
    assert disk.positions.shape == (1459, 2) and disk.bonds.shape == (4236, 2)


def test_the_data_reader_refuses_non_ascii_text(tmp_path):
    bad = tmp_path / "bad.data"
    bad.write_bytes(b"LAMMPS \xff data\n")
    with pytest.raises(DataFileError, match="bad.data: not a readable"):
        read_lammps_data(bad)


# ---- every tool that reads a side file refuses a bad one: one line, exit 2, nothing written --------

def _analysis(capsys, *args):
    from diskimpact.analysis.__main__ import main as analysis

    status = analysis([str(arg) for arg in args])
    return status, capsys.readouterr()


def _cut_dump_to_half_its_frames(record_path):
    dump = side(record_path, ".dump")
    frames = _split(dump.read_text())
    dump.write_text("".join(frames[:len(frames) // 2]))


TOOL_CORRUPTIONS = {
    "dump cut to half its frames": (_cut_dump_to_half_its_frames, "frames: "),
    "NaN in force": (lambda r: rewrite_npz(side(r, ".npz"), _nan_at("force")), "force: 1 non-finite"),
    "NaN in trajectory_reference": (lambda r: rewrite_npz(side(r, ".npz"), _nan_at("trajectory_reference")),
                                    "trajectory_reference: 1 non-finite"),
    "npz cut to half": (lambda r: side(r, ".npz").write_bytes(side(r, ".npz").read_bytes()[:3000]),
                        "not a readable .npz"),
    "garbage dump": (lambda r: side(r, ".dump").write_bytes(b"\x89garbage" * 100), "l.dump: "),
    "no final.data": (lambda r: side(r, ".final.data").unlink(), "l.final.data: missing"),
    "garbage final.data": (lambda r: side(r, ".final.data").write_bytes(b"\x00\x01" * 300), "l.final.data: "),
}
# what each tool reads: the trajectory table and the movie the .npz and the dump, figure 6 the
# .npz and the .final.data, the force series the .npz
TOOL_CASES = {
    "trajectory": ("dump cut to half its frames", "garbage dump", "NaN in trajectory_reference", "npz cut to half"),
    "movie": ("dump cut to half its frames", "garbage dump", "NaN in force", "NaN in trajectory_reference",
              "npz cut to half"),
    "figure6": ("NaN in force", "npz cut to half", "no final.data", "garbage final.data"),
    "force-series": ("NaN in force", "npz cut to half"),
}


def _tool_cases():
    for tool, names in TOOL_CASES.items():
        for name in names:
            yield pytest.param(tool, *TOOL_CORRUPTIONS[name], id=f"{tool}: {name}")


@pytest.mark.parametrize("tool, corrupt, says", _tool_cases())
def test_each_tool_refuses_a_bad_side_file_in_one_line_with_exit_2(l_copy, tool, corrupt, says, capsys):
    from diskimpact.cli import main as diskimpact

    corrupt(l_copy)
    out = l_copy.parent / "out"
    before = sorted(p.name for p in l_copy.parent.iterdir())
    if tool == "movie":
        status, captured = diskimpact(["movie", str(l_copy), "--out", str(out / "m.gif")]), capsys.readouterr()
    elif tool == "trajectory":
        status, captured = _analysis(capsys, "trajectory", l_copy, out / "t.csv", out / "t.json")
    elif tool == "figure6":
        status, captured = _analysis(capsys, "figure6", l_copy, out / "fig6.png")
    else:
        status, captured = _analysis(capsys, "force-series", out / "f.csv", l_copy)
    line = one_error_line(captured)
    assert status == 2 and captured.out == "" and says in line and str(l_copy.parent) in line, line
    assert sorted(p.name for p in l_copy.parent.iterdir()) == before


@pytest.mark.slow
def test_the_trajectory_command_refuses_a_dump_cut_to_half_from_the_shell(l_copy):
    """The issue's case: half a dump made a table of half the rows, exit 0."""
    import subprocess
    import sys

    _cut_dump_to_half_its_frames(l_copy)
    done = subprocess.run([sys.executable, "-m", "diskimpact.analysis", "trajectory", str(l_copy),
                           str(l_copy.parent / "t.csv"), str(l_copy.parent / "t.json")],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and "frames: " in done.stderr
    assert not (l_copy.parent / "t.csv").exists()
