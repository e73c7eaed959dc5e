"""Which software and which source produced a record: its versions and its git commit."""

import functools
import platform
import subprocess
import sys

from .. import paths

# What a record's commit vouches for: the code and the inputs of a run, not the results a run
# rewrites (a paper rerun in a checkout changes committed results, not what made them).
SOURCE_PATHS = ("python", "modal", "linear", "analysis", "lammps_inputs", "rules", "Snakefile", "config.yaml",
                "schemas", "pyproject.toml")


def software_versions(extra=None):
    """Versions of what produced a record."""
    import numpy

    from .. import __version__

    versions = {"diskimpact": __version__, "python": platform.python_version(),
                "numpy": numpy.__version__, "scipy": _scipy_version()}
    versions.update(extra or {})
    return versions


def _scipy_version():
    """scipy.__version__, from the module if a model imported it, else from its installed
    distribution (the same text): a run of model A never imports scipy, which costs 20 ms."""
    if "scipy" not in sys.modules:
        import importlib.metadata

        try:
            return importlib.metadata.version("scipy")
        except importlib.metadata.PackageNotFoundError:
            pass
    import scipy

    return scipy.__version__


@functools.cache
def git_commit():
    """The commit of the source tree, with '-dirty' if its code or inputs (SOURCE_PATHS) have
    uncommitted changes; None outside git or outside a checkout (an installed package), or before
    a first commit. Asked once per process, of one git command (its status names the commit)."""
    root = paths.checkout_root()
    if root is None:
        return None
    try:
        status = subprocess.run(["git", "status", "--porcelain=v2", "--branch", "--untracked-files=no", "--",
                                 *SOURCE_PATHS], cwd=root, capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    lines = status.splitlines()
    head = next((line.split()[2] for line in lines if line.startswith("# branch.oid ")), "(initial)")
    if head == "(initial)":
        return None
    dirty = any(not line.startswith("#") for line in lines)
    return head + ("-dirty" if dirty else "")
