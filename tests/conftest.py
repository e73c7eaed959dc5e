"""Shared fixtures: small disks keep the suite fast; the workflow tests share one copy of the
workflow and one build of the quick profile, both under pytest's tmp."""

import os
from pathlib import Path

import pytest

from diskimpact.scene import Scene
from run_stubs import would_run
from workflow_helpers import copy_workflow

SMALL_RADIUS = 6  # 127 mass points

# Hypothesis keeps its caches and example database in .hypothesis/ of the folder pytest runs in,
# the checkout; they go beside model B's mode cache instead (diskimpact.modal.modes.cache_dir).
os.environ.setdefault("HYPOTHESIS_STORAGE_DIRECTORY",
                      str(Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "diskimpact" / "hypothesis"))


@pytest.fixture
def small_scene():
    """A model A impact on the small disk at T = 0; call with overrides."""

    def make(**changes):
        fields = dict(model="A", impact_velocity=0.1, radius=SMALL_RADIUS)
        fields.update(changes)
        return Scene(**fields)

    return make


@pytest.fixture
def stubbed_runs(monkeypatch):
    """The command line's run (and the lattice a run builds) replaced by run_stubs.would_run:
    an input every check lets through raises WouldRun instead of running. The modules that
    import build_disk by name are imported first, so that none of them keeps the stub."""
    import diskimpact.linear.linear_model  # noqa: F401
    import diskimpact.model_a.lammps_model  # noqa: F401
    import diskimpact.network.disks  # noqa: F401
    import diskimpact.network.pressing  # noqa: F401

    monkeypatch.setattr("diskimpact.cli.run_impact", would_run)
    monkeypatch.setattr("diskimpact.network.lattice.build_disk", would_run)
    monkeypatch.setattr("diskimpact.network.disks.disk", would_run)   # the disk of a scene (cached) as well


@pytest.fixture(scope="session")
def workflow(tmp_path_factory):
    """The workflow copied into a folder with a space in its name: every workflow test runs
    Snakemake there, so that its .snakemake/ lands there, not in the checkout."""
    return copy_workflow(tmp_path_factory.mktemp("work flow"))


@pytest.fixture(scope="session")
def quick_results(workflow, tmp_path_factory):
    """The quick profile, built once for the session into a folder with a space in its name (every
    path in every rule must be quoted). A test that changes its files puts them back."""
    out = tmp_path_factory.mktemp("quick results")
    workflow.snakemake("-j2", "--config", "profile=quick", f"results={out}")
    return out


# The test modules that read the quick profile's build (quick_results, above)
READS_QUICK_BUILD = ("test_quick_profile.py", "test_workflow_rerun.py")


def _reads_quick_build(nodeid):
    return Path(nodeid.split("::")[0]).name in READS_QUICK_BUILD


@pytest.hookimpl(optionalhook=True, tryfirst=True)
def pytest_xdist_make_scheduler(config, log):
    """Under pytest-xdist (`make check`, `make test`: -n), the tests of READS_QUICK_BUILD go to one
    worker as one unit, the largest, so first: it builds the quick profile once while the other
    workers take the rest, one test at a time."""
    from xdist.scheduler import LoadScopeScheduling

    class QuickBuildInOneWorker(LoadScopeScheduling):
        def _split_scope(self, nodeid):
            return "quick profile" if _reads_quick_build(nodeid) else nodeid

    return QuickBuildInOneWorker(config, log) if config.getvalue("dist") in ("load", "loadscope") else None


def pytest_collection_modifyitems(config, items):
    """Refuse a test that reads the quick profile's build from another module: under -n another
    worker would build it again."""
    strays = [item.nodeid for item in items if "quick_results" in item.fixturenames
              and not _reads_quick_build(item.nodeid)]
    if strays:
        raise pytest.UsageError(f"quick_results is read outside {READS_QUICK_BUILD} (tests/conftest.py): {strays}")
