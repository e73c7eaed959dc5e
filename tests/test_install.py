"""A non-editable install: the package finds its decks and schemas as package data and runs an
impact from a folder outside the checkout, with no checkout to ask for a commit."""

import json
import os
from pathlib import Path
import shutil
import subprocess
import sys

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(site folder of a plain `pip install .`, an empty working folder outside the checkout)."""
    base = tmp_path_factory.mktemp("installed")
    source, site, elsewhere = base / "source", base / "site", base / "elsewhere"
    elsewhere.mkdir()
    # the tree git sees (tracked and not ignored), copied: setuptools builds in the source folder (build/)
    archive = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                             check=True, capture_output=True).stdout
    for name in filter(None, archive.decode().split("\0")):
        if not name.startswith("results/") and (ROOT / name).is_file():
            (source / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, source / name)
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--target", str(site), str(source)],
                   check=True, capture_output=True, text=True)
    return site, elsewhere


def run(installed, *args):
    site, elsewhere = installed
    env = dict(os.environ, PYTHONPATH=str(site), DISKIMPACT_CACHE=str(elsewhere / "cache"))
    return subprocess.run([sys.executable, *args], cwd=elsewhere, env=env, capture_output=True, text=True)


@pytest.mark.slow
def test_the_installed_package_is_not_the_checkout(installed):
    probe = run(installed, "-c", "import diskimpact, diskimpact.paths as p; "
                                 "print(diskimpact.__file__); print(p.checkout_root()); print(p.deck('impact_A.lmp'))")
    package, root, deck = probe.stdout.split()
    assert Path(package).is_relative_to(installed[0]) and root == "None"
    assert Path(deck).is_relative_to(installed[0]) and Path(deck).read_bytes() == (ROOT / "lammps_inputs/impact_A.lmp").read_bytes()


@pytest.mark.slow
@pytest.mark.parametrize("model, knobs", [("A", ["--radius", "5"]), ("B", ["--modes", "100"])])
def test_the_installed_package_runs_an_impact_outside_the_checkout(installed, model, knobs):
    result = run(installed, "-m", "diskimpact.cli", "impact", "--model", model, *knobs, "--velocity", "0.1",
                 "--out", f"{model}.json")
    assert result.returncode == 0, result.stderr
    record = json.loads((installed[1] / f"{model}.json").read_text())
    assert 0 < record["cor"] < 1 and record["commit"] is None
    table = run(installed, "-m", "diskimpact.analysis", "table", f"{model}.csv", f"{model}.json")   # the schema, read back
    assert table.returncode == 0, table.stderr
