"""Texts made once per checkout (diskimpact.text_cache): a text is made once for its parameters and
read back whole, made anew when a parameter or the code that makes it changes, and never kept in
a folder that another user could write in, nor without a checkout; model A's wall table and disk
data file read the same made or cached."""

import pytest

from diskimpact import paths, text_cache
from diskimpact.model_a import deck_files


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """The cache folder of a checkout of this test's own."""
    checkout = tmp_path / "checkout"
    checkout.mkdir()
    monkeypatch.setattr(paths, "checkout_root", lambda: checkout)
    return checkout / text_cache.FOLDER


def _counted(texts):
    """make() for cached_text that returns `texts` in turn and counts its calls."""
    made = []

    def make():
        made.append(texts[len(made)])
        return made[-1]
    return make, made


def test_a_text_is_made_once_and_read_back(cache, tmp_path):
    source = tmp_path / "maker.py"
    source.write_text("one version")
    make, made = _counted(["first", "second"])
    assert text_cache.cached_text("t", [1.0, 2], make, source) == "first"
    assert text_cache.cached_text("t", [1.0, 2], make, source) == "first"
    assert made == ["first"]
    assert [path.read_text() for path in cache.iterdir()] == ["first"]   # no temporary file left
    assert cache.stat().st_mode & 0o777 == 0o700


def test_other_parameters_or_edited_code_make_the_text_anew(cache, tmp_path):
    source = tmp_path / "maker.py"
    source.write_text("one version")
    make, made = _counted(["a", "b", "c", "d"])
    text_cache.cached_text("t", [100.0, 8001], make, source)
    assert text_cache.cached_text("t", [100.0, 2001], make, source) == "b"
    assert text_cache.cached_text("t", [50.0, 8001], make, source) == "c"
    other = tmp_path / "other.py"
    other.write_text("another version")
    assert text_cache.cached_text("t", [100.0, 8001], make, other) == "d"
    assert text_cache.cached_text("t", [100.0, 8001], make, source) == "a"
    assert made == ["a", "b", "c", "d"]


def test_a_cache_folder_others_can_write_in_is_not_used(cache, tmp_path):
    cache.mkdir()
    cache.chmod(0o777)
    source = tmp_path / "maker.py"
    source.write_text("one version")
    make, made = _counted(["a", "b"])
    text_cache.cached_text("t", [1], make, source)
    assert text_cache.cached_text("t", [1], make, source) == "b"
    assert list(cache.iterdir()) == []


def test_nothing_is_cached_without_a_checkout(monkeypatch, tmp_path):
    monkeypatch.setattr(paths, "checkout_root", lambda: None)
    make, made = _counted(["a", "b"])
    text_cache.cached_text("t", [1], make, __file__)
    assert text_cache.cached_text("t", [1], make, __file__) == "b"


def test_the_wall_table_is_the_same_made_or_cached(cache, tmp_path):
    made = deck_files._wall_table_text(100.0, 50.0, 2001, deck_files.WALL_TABLE_RANGE)
    deck_files.write_wall_table(tmp_path / "first.table", 100.0, 50.0, 2001)
    deck_files.write_wall_table(tmp_path / "second.table", 100.0, 50.0, 2001)
    assert (tmp_path / "first.table").read_text() == made == (tmp_path / "second.table").read_text()
    deck_files.write_wall_table(tmp_path / "other.table", 100.0, 25.0, 2001)
    assert (tmp_path / "other.table").read_text() != made


def test_the_disk_data_file_is_the_same_made_or_cached(cache, tmp_path):
    from diskimpact.lammps_data import write_lammps_data
    from diskimpact.network.lattice import build_disk

    disk = build_disk(5, 0.0)
    made = tmp_path / "made.data"
    write_lammps_data(made, disk.positions + [0.0, disk.rim_depth], disk.bonds,
                      f"diskimpact model A disk, R = 5 d0, {disk.n_points} mass points", 5,
                      deck_files.disk_springs(disk))
    for name in ("first.data", "second.data"):
        deck_files.write_disk_data(tmp_path / name, disk)
        assert (tmp_path / name).read_bytes() == made.read_bytes()
    deck_files.write_disk_data(tmp_path / "turned.data", build_disk(5, 30.0))
    assert (tmp_path / "turned.data").read_bytes() != made.read_bytes()
    assert len(list(cache.iterdir())) == 2
