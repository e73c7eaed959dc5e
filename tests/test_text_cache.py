"""Texts made once per machine (diskimpact.text_cache): a text is made once for its parameters and
read back whole, made anew when a parameter or the code that makes it changes, and never kept in
a folder that another user could write in; model A's wall table reads the same made or cached."""

import os
import tempfile

import pytest

from diskimpact import text_cache
from diskimpact.model_a import deck_files


@pytest.fixture
def temp_folder(tmp_path, monkeypatch):
    """A temp folder of this test's own, where the cache folder goes."""
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    return tmp_path


def _counted(texts):
    """make() for cached_text that returns `texts` in turn and counts its calls."""
    made = []

    def make():
        made.append(texts[len(made)])
        return made[-1]
    return make, made


def test_a_text_is_made_once_and_read_back(temp_folder, tmp_path):
    source = tmp_path / "maker.py"
    source.write_text("one version")
    make, made = _counted(["first", "second"])
    assert text_cache.cached_text("t", [1.0, 2], make, source) == "first"
    assert text_cache.cached_text("t", [1.0, 2], make, source) == "first"
    assert made == ["first"]
    cache = temp_folder / f"diskimpact-{os.getuid()}-cache"
    assert [path.read_text() for path in cache.iterdir()] == ["first"]   # no temporary file left
    assert cache.stat().st_mode & 0o777 == 0o700


def test_other_parameters_or_edited_code_make_the_text_anew(temp_folder, tmp_path):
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


def test_a_cache_folder_others_can_write_in_is_not_used(temp_folder, tmp_path):
    cache = temp_folder / f"diskimpact-{os.getuid()}-cache"
    cache.mkdir()
    cache.chmod(0o777)
    source = tmp_path / "maker.py"
    source.write_text("one version")
    make, made = _counted(["a", "b"])
    text_cache.cached_text("t", [1], make, source)
    assert text_cache.cached_text("t", [1], make, source) == "b"
    assert list(cache.iterdir()) == []


def test_the_wall_table_is_the_same_made_or_cached(temp_folder, tmp_path):
    made = deck_files._wall_table_text(100.0, 50.0, 2001, deck_files.WALL_TABLE_RANGE)
    deck_files.write_wall_table(tmp_path / "first.table", 100.0, 50.0, 2001)
    deck_files.write_wall_table(tmp_path / "second.table", 100.0, 50.0, 2001)
    assert (tmp_path / "first.table").read_text() == made == (tmp_path / "second.table").read_text()
    deck_files.write_wall_table(tmp_path / "other.table", 100.0, 25.0, 2001)
    assert (tmp_path / "other.table").read_text() != made
