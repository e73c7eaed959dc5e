"""Small records with every side file (a .npz, a dump, a .final.data) to corrupt, and copies of
them: the side files' tests (test_side_files, test_faults_files) share them."""

import shutil

import numpy as np

from diskimpact.cli import main
from diskimpact.record import load_record

# Each under a second: model L and A at R = 5 (91 points), model B at 10 modes (1321 dump sites).
SMALL_RUNS = {
    "L": ["--model", "L", "--radius", "5", "--trajectory", "2000"],
    "A": ["--model", "A", "--radius", "5", "--trajectory", "2000"],
    "B": ["--model", "B", "--modes", "10", "--trajectory", "400"],
}


def make_records(folder, models=tuple(SMALL_RUNS)):
    """{model: record path} of a small impact at 0.1 c of each model, with its trajectory."""
    records = {}
    for model in models:
        out = folder / f"{model.lower()}.json"
        assert main(["impact", *SMALL_RUNS[model], "--velocity", "0.1", "--out", str(out)]) == 0
        records[model] = out
    return records


def copy_record(record_path, folder, name=None):
    """A copy of the record at `record_path` and of its side files in `folder` (under the same
    names, or `name`.json with its outputs renamed to match); the copy's record path."""
    record = load_record(record_path)
    folder.mkdir(parents=True, exist_ok=True)
    text = record_path.read_text()
    stem = record_path.stem if name is None else name
    for role, file_name in record.outputs.items():
        target = file_name.replace(record_path.stem, stem, 1)
        text = text.replace(f'"{file_name}"', f'"{target}"')
        shutil.copyfile(record_path.with_name(file_name), folder / target)
    copy = folder / f"{stem}.json"
    copy.write_text(text)
    return copy


def side(record_path, suffix):
    """The side file of `record_path` with `suffix` (.npz, .dump, .final.data)."""
    return record_path.with_name(record_path.stem + suffix)


def rewrite_npz(path, change):
    """Apply `change` ({key: array} -> None, in place) to the arrays of the .npz at `path`."""
    with np.load(path) as members:
        arrays = {key: members[key] for key in members.files}
    change(arrays)
    with path.open("wb") as handle:
        np.savez_compressed(handle, **arrays)


def one_error_line(captured):
    """The one line the command wrote on stderr (nothing on stdout, no traceback)."""
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in captured.err, captured.err
    return lines[0]
